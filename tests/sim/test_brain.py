from __future__ import annotations

import json

import anyio
import pytest

from echoagent.sim.brain import ActionInfo, ScriptedBrain

BUILTIN = [ActionInfo(n) for n in (
    "raise_up_left_hand", "raise_up_right_hand", "raise_up_both_hands", "look_around", "thinking",
    "disagree", "give_up", "point_to_left", "point_to_right", "angry", "sad", "neutral")]


def respond(brain, text):
    return anyio.run(brain.respond, text)


@pytest.mark.parametrize(
    ("line", "action"),
    [
        ("Can you raise both hands?", "raise_up_both_hands"),
        ("raise your left hand", "raise_up_left_hand"),
        ("Point to the right!", "point_to_right"),
        ("please look around", "look_around"),
        ("I give up", "give_up"),
        ("why are you so angry", "angry"),
    ],
)
def test_action_phrases_become_send_action(line, action):
    turn = respond(ScriptedBrain(BUILTIN), line)
    assert [(c.name, c.arguments) for c in turn.tool_calls] == [("send_action", {"action": action})]
    assert turn.text


def test_plugin_actions_match_by_name():
    brain = ScriptedBrain([*BUILTIN, ActionInfo("wave", "wave hello")])
    turn = respond(brain, "Can you wave at me?")
    assert turn.tool_calls[0].arguments == {"action": "wave"}
    # without the plugin, nothing claims "wave"
    assert all(c.name != "send_action" or c.arguments != {"action": "wave"}
               for c in respond(ScriptedBrain(BUILTIN), "Can you wave at me?").tool_calls)


def test_music_requests():
    brain = ScriptedBrain(BUILTIN)
    any_track = respond(brain, "Play some music, let's dance!")
    assert [(c.name, c.arguments) for c in any_track.tool_calls] == [("play_music", {})]
    named = respond(brain, 'Play "Midnight Drive" please')
    assert named.tool_calls[0].arguments == {"title": "Midnight Drive"}
    keyword = respond(brain, "play funky house")
    assert keyword.tool_calls[0].arguments == {"title": "funky house"}
    stop = respond(brain, "Stop the music please")
    assert [c.name for c in stop.tool_calls] == ["stop_music"]


def test_small_talk_is_speech_only():
    turn = respond(ScriptedBrain(BUILTIN), "What's the weather like on your side?")
    assert turn.tool_calls == ()
    assert len(turn.text.split()) > 5


def test_llm_brain_against_a_local_endpoint():
    """LLMBrain posts the tools and turns the completion's tool calls into planned calls."""
    import httpx

    from echoagent.sim.brain import LLMBrain

    seen: list[dict] = []

    def handler(request: httpx.Request) -> httpx.Response:
        body = json.loads(request.content)
        seen.append(body)
        assert request.url.path == "/v1/chat/completions"
        return httpx.Response(200, json={"choices": [{"message": {
            "role": "assistant", "content": "Here you go!",
            "tool_calls": [{"id": "call_1", "type": "function", "function": {
                "name": "send_action", "arguments": json.dumps({"action": "sad"})}}]}}]})

    tools = [{"type": "function", "function": {"name": "send_action", "parameters": {"type": "object"}}}]
    brain = LLMBrain("http://127.0.0.1:9/v1", tools=tools)
    brain._http = httpx.AsyncClient(transport=httpx.MockTransport(handler))

    async def go():
        turn = await brain.respond("be sad")
        brain.add_tool_result("call_1", '{"status": "started"}')
        await brain.aclose()
        return turn

    turn = anyio.run(go)
    assert turn.text == "Here you go!"
    assert turn.tool_calls[0].name == "send_action" and turn.tool_calls[0].call_id == "call_1"
    assert seen[0]["tools"] == tools
    assert brain.messages[-1] == {"role": "tool", "tool_call_id": "call_1", "content": '{"status": "started"}'}
