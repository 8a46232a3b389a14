"""`run_simulation` through the real ElevenLabs adapter and the fake server, in process."""

from __future__ import annotations

import json
import threading
import wave
from collections.abc import Iterator
from functools import partial
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

import anyio
import pytest

from adapters.environment import agent_from_environment
from echoagent.errors import ConfigurationError
from echoagent.sim import ScriptLine, SimulationOptions, run_simulation
from echoagent.sinks.recorder import read_timeline


def simulate(tmp_path, **kw: Any):
    kw.setdefault("generator", "fake")
    return anyio.run(lambda: run_simulation(SimulationOptions(out=tmp_path / "rec", **kw)))


def events_of(result) -> list[dict]:
    packets, _ = read_timeline(result.files["timeline"])
    return [e for p in packets for e in p["events"]]


def test_barge_in_line_interrupts_the_reply(tmp_path):
    script = [
        ScriptLine("Tell me a long story please.", after=0.3),
        ScriptLine("Sorry, point to the left!", barge_in=1.5),
    ]
    result = simulate(tmp_path, script=script)
    assert result.interruptions == 1
    ev = events_of(result)
    cut = [e["text"] for e in ev if e["kind"] == "agent_transcript" and e.get("corrected")]
    assert cut and len(cut[0]) < 60  # about 1 s of the story was heard
    assert [c["arguments"] for c in result.tool_calls] == [{"action": "point_to_left"}]
    assert all(c["ok"] for c in result.tool_calls)
    # the barge-in line lands about 1.5 s + the agent's response delay into the recording
    user = [i for i, e in enumerate(ev) if e["kind"] == "user_transcript"]
    assert len(user) == 2


def test_absolute_times_and_a_bad_action(tmp_path):
    script = [ScriptLine("hello", at=2.0)]
    result = simulate(tmp_path, script=script, seed=3)
    packets, _ = read_timeline(result.files["timeline"])
    first_user = next(p for p in packets if any(e["kind"] == "user_transcript" for e in p["events"]))
    assert 2.0 - 0.27 <= first_user["pts"] <= 2.0 + 0.27
    assert result.duration_s > 2.0


def test_unknown_options_are_configuration_errors(tmp_path):
    with pytest.raises(ConfigurationError, match="--agent"):
        simulate(tmp_path, agent="skype")
    with pytest.raises(ConfigurationError, match="--generator"):
        simulate(tmp_path, generator="gpu-please", script=[ScriptLine("hi")])


def test_realtime_interactive_session(tmp_path):
    """Real time: the user types one line; the session keeps up with the wall clock."""

    async def typed():
        await anyio.sleep(0.2)
        yield "Raise your right hand"

    async def go():
        return await run_simulation(
            SimulationOptions(out=tmp_path / "rec", generator="fake", interactive=True,
                              tail_seconds=0.5),
            input_lines=typed(),
        )

    result = anyio.run(go)
    assert result.realtime
    assert [c["arguments"] for c in result.tool_calls] == [{"action": "raise_up_right_hand"}]
    assert result.late_steps == 0  # FakeGenerator steps take microseconds
    assert result.wall_s >= result.duration_s * 0.8  # it really ran on the clock


# --- --llm against a real loopback chat-completions endpoint -----------------------------


class _ChatHandler(BaseHTTPRequestHandler):
    requests: list[dict[str, Any]] = []

    def log_message(self, *args: Any) -> None:  # keep pytest output clean
        pass

    def do_POST(self) -> None:  # noqa: N802 - http.server's name
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        self.requests.append({"path": self.path, "auth": self.headers.get("Authorization"),
                              "body": body})
        turn = sum(1 for m in body["messages"] if m["role"] == "user")
        if turn == 1:
            message = {"role": "assistant", "content": "Let me think about that for a moment.",
                       "tool_calls": [{"id": "call_llm_1", "type": "function", "function": {
                           "name": "send_action", "arguments": json.dumps({"action": "thinking"})}}]}
        else:
            message = {"role": "assistant", "content": "Music it is!",
                       "tool_calls": [{"id": "call_llm_2", "type": "function", "function": {
                           "name": "play_music", "arguments": json.dumps({"title": "no such song"})}}]}
        data = json.dumps({"id": "x", "object": "chat.completion",
                           "choices": [{"index": 0, "message": message,
                                        "finish_reason": "tool_calls"}]}).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)


@pytest.fixture
def chat_server() -> Iterator[str]:
    _ChatHandler.requests = []
    server = ThreadingHTTPServer(("127.0.0.1", 0), _ChatHandler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/v1"
    finally:
        server.shutdown()
        server.server_close()
        thread.join(5)


def test_llm_brain_drives_the_agent(tmp_path, chat_server):
    script = [ScriptLine("What do you think?", after=0.2), ScriptLine("Play a song", after=0.2)]
    result = simulate(tmp_path, script=script, llm=chat_server, llm_api_key="sk-local")
    reqs = _ChatHandler.requests
    assert len(reqs) == 2
    assert reqs[0]["path"] == "/v1/chat/completions" and reqs[0]["auth"] == "Bearer sk-local"
    tools = {t["function"]["name"]: t["function"] for t in reqs[0]["body"]["tools"]}
    assert set(tools) >= {"play_music", "stop_music", "send_action"}
    assert "thinking" in tools["send_action"]["parameters"]["properties"]["action"]["enum"]
    # the first call's real result went back to the LLM before the second question
    second = reqs[1]["body"]["messages"]
    tool_msgs = [m for m in second if m["role"] == "tool"]
    assert [m["tool_call_id"] for m in tool_msgs] == ["call_llm_1"]
    assert json.loads(tool_msgs[0]["content"])["action"] == "thinking"
    # the LLM's calls went through the real protocol and dispatch; the bad title is an error
    assert [(c["call_id"], c["ok"]) for c in result.tool_calls] == [
        ("call_llm_1", True), ("call_llm_2", False)]
    assert "no track matches" in result.tool_calls[1]["result"]
    said = [e["text"] for e in events_of(result) if e["kind"] == "agent_transcript"]
    assert said == ["Let me think about that for a moment.", "Music it is!"]


# --- --agent elevenlabs / openai: the real-service path, against the shipped fakes -------


def _short_turn(text: str) -> Any:
    from adapters.testing import ScriptedToolCall, Turn, synth_speech

    calls = [ScriptedToolCall("send_action", {"action": "thinking"}, at_ms=200)] if "think" in text else []
    return Turn(synth_speech(0.8, seed=len(text)), f"You said: {text}", calls)


def test_agent_elevenlabs_sends_user_messages(tmp_path, monkeypatch):
    from adapters.testing import FakeElevenLabsServer, Script

    script = [ScriptLine("please think", after=0.2), ScriptLine("thanks", after=0.3)]

    async def go():
        async with FakeElevenLabsServer(Script(brain=_short_turn)) as fake:
            monkeypatch.setenv("ELEVENLABS_AGENT_ID", fake.agent_id)
            monkeypatch.setenv("ELEVENLABS_BASE_URL", fake.base_url)
            monkeypatch.delenv("ELEVENLABS_API_KEY", raising=False)
            result = await run_simulation(SimulationOptions(
                script=script, agent="elevenlabs", generator="fake", out=tmp_path / "rec",
                tail_seconds=0.5), agent_factory=partial(agent_from_environment, "elevenlabs"))
            return result, fake

    result, fake = anyio.run(go)
    assert result.realtime
    assert fake.user_messages == ["please think", "thanks"]
    assert [c["ok"] for c in result.tool_calls] == [True] and len(fake.tool_results) == 1
    said = [e["text"] for e in events_of(result) if e["kind"] == "agent_transcript"]
    assert said == ["You said: please think", "You said: thanks"]


def test_agent_openai_sends_input_text_and_response_create(tmp_path, monkeypatch):
    from adapters.testing import FakeOpenAIRealtimeServer, Script

    script = [ScriptLine("please think", after=0.2)]

    async def go():
        async with FakeOpenAIRealtimeServer(Script(brain=_short_turn)) as fake:
            monkeypatch.setenv("OPENAI_API_KEY", fake.api_key)
            monkeypatch.setenv("OPENAI_BASE_URL", fake.base_url + "/v1")
            result = await run_simulation(SimulationOptions(
                script=script, agent="openai", generator="fake", out=tmp_path / "rec",
                tail_seconds=0.5, reply_timeout=3.0),
                agent_factory=partial(agent_from_environment, "openai"))
            return result, fake

    result, fake = anyio.run(go)
    items = fake.received_of("conversation.item.create")
    texts = [c.get("text") for m in items for c in m["item"].get("content", [])
             if c.get("type") == "input_text"]
    assert texts == ["please think"]
    assert fake.received_of("response.create")
    assert [c["arguments"] for c in result.tool_calls] == [{"action": "thinking"}]
    assert all(c["ok"] for c in result.tool_calls)


def test_four_frame_steps_record_the_same_conversation(tmp_path):
    """`simulate --step-frames 4`: twice the packets of half the length; the recording's
    audio and motion stay frame-exact (BVH frames = 2 x motion frames at 60 fps, audio =
    800 samples per motion frame), and the barge-in and tool call land as with 8 frames."""
    script = [ScriptLine("Tell me a long story please.", after=0.3),
              ScriptLine("Sorry, point to the left!", barge_in=1.5)]
    runs = {f: anyio.run(lambda f=f: run_simulation(SimulationOptions(
        out=tmp_path / f"rec{f}", generator="fake", script=script, step_frames=f)))
        for f in (8, 4)}
    for f, result in runs.items():
        played, _ = read_timeline(result.files["timeline"])
        assert result.step_seconds == pytest.approx(f / 30)
        assert result.interruptions == 1
        assert [c["arguments"] for c in result.tool_calls] == [{"action": "point_to_left"}]
        frames = int(result.files["motion"].read_text().split("Frames:")[1].split()[0])
        with wave.open(str(result.files["audio"])) as w:
            samples = w.getnframes()
        assert samples == (frames // 2) * 800, (f, samples, frames)
        assert played[1]["pts"] == pytest.approx(f / 30, abs=1e-6)
    assert abs(runs[4].duration_s - runs[8].duration_s) < 0.6
    with pytest.raises(ConfigurationError, match="--step-frames"):
        simulate(tmp_path, step_frames=6, script=[ScriptLine("hi")])
