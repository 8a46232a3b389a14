"""The OpenAI Agents SDK bridge, with `agents.realtime` itself talking over a real loopback
websocket to our fake Realtime server (no patching: the runner's model config takes the
URL)."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import anyio
import pytest
from agents.realtime import RealtimeAgent, RealtimeRunner

from adapters.openai_agents import AgentsAvatar, wire_format
from adapters.testing import FakeOpenAIRealtimeServer, Script, ScriptedToolCall, Turn, synth_speech
from echoagent.audio.wav import read_wav
from echoagent.errors import AudioFormatError
from echoagent.events import AudioFormat
from echoagent.motion.bvh import read_bvh
from echoagent.sinks.recorder import Recorder
from echoagent.testing import FakeGenerator

pytestmark = pytest.mark.anyio

# server VAD with its two switches said out loud (what the fake on this branch asks for)
SETTINGS: Any = {"turn_detection": {"type": "server_vad", "create_response": True,
                                    "interrupt_response": True}}


def _script() -> Script:
    story = Turn(synth_speech(3.0, seed=6), "Here is a long story about dancing robots.",
                 interrupt_at_ms=1500)  # the user barges in 1.5 s into it
    call = ScriptedToolCall("send_action", {"action": "thinking"}, at_ms=300,
                            expect_result=lambda r: json.loads(r)["action"] == "thinking",
                            followup=story)
    bad = ScriptedToolCall("play_music", {"title": 7}, at_ms=300,
                           expect_result=lambda r: "title" in r and "string" in r)
    greeting = Turn(synth_speech(0.6, seed=5), "Hi! Let me think.", tool_calls=[call, bad])
    return Script(greeting=greeting, turns=[Turn(synth_speech(0.5, seed=7), "Okay, stopping.")])


async def _session(avatar: AgentsAvatar, fake: FakeOpenAIRealtimeServer) -> Any:
    """The SDK's realtime session of an agent with the avatar's tools, on the fake."""
    agent = RealtimeAgent(name="guide", instructions="Be brief.", tools=avatar.function_tools())
    url = f"ws://127.0.0.1:{fake.port}/v1/realtime?model=gpt-realtime"
    config = avatar.model_config({"api_key": fake.api_key, "url": url,
                                  "initial_model_settings": SETTINGS})
    return await RealtimeRunner(agent).run(model_config=config)


async def test_realtime_session_drives_the_avatar(tmp_path: Path) -> None:
    avatar = AgentsAvatar(FakeGenerator(), sinks=[Recorder(tmp_path)])
    kinds: list[str] = []
    # The fake at real time: at twice that, on a loaded machine the barge-in could come
    # before the avatar had begun to play the story, and the SDK then (rightly) finds
    # only the fully heard greeting playing and sends no truncate (the bridge deletes the
    # unheard story instead: `test_a_barge_in_deletes_the_reply_the_user_never_heard`).
    async with FakeOpenAIRealtimeServer(_script(), speed=1.0) as fake:
        session = await _session(avatar, fake)
        async with avatar, session:
            with anyio.fail_after(30):
                async for event in avatar.watch(session):
                    kinds.append(event.type)
                    if len(fake.responses_done) >= 3 and event.type == "audio_end":
                        break
            await fake.wait_until(lambda: avatar.avatar.client.queued_seconds == 0, timeout=10)
            await anyio.sleep(0.4)
    assert {"audio", "audio_end", "audio_interrupted", "tool_start", "tool_end"} <= set(kinds)
    assert avatar.user_speech[:2] == [True, False]  # the barge-in's VAD: the user talked
    assert avatar.avatar.client._state.user_speaking is False

    # tools: the SDK ran the avatar's function tools; the invalid call got dispatch's error
    outputs = [m["output"] for m in fake.tool_outputs.values()]
    assert len(outputs) == 2
    assert avatar.avatar.tool_failures == 1

    # barge-in: the avatar flushed, and the SDK truncated at what the avatar played
    (barge,) = avatar.barge_ins
    assert barge.result.dropped_samples > 0
    assert avatar.late_audio_dropped == 1  # the fake's stale chunk after the barge-in
    (truncate,) = fake.truncates
    played = barge.result.audio_end_ms
    assert played is not None and played < 1500  # not what was received (1.5 s)
    assert 0 < truncate["audio_end_ms"] < 1500
    if truncate["item_id"] == barge.result.item_id:
        assert truncate["audio_end_ms"] <= played
    else:
        # The SDK read the tracker a moment before the bridge saw `audio_interrupted`; on
        # a loaded machine a step boundary can fall between the two, and the avatar was
        # then still playing the previous item (the fake numbers its items in order).
        def number(item: str) -> int:
            return int(item.rsplit("_", 1)[1])

        assert number(truncate["item_id"]) < number(str(barge.result.item_id))
        assert truncate["audio_end_ms"] > 0

    audio, rate = read_wav(tmp_path / "audio.wav")
    clip = read_bvh(tmp_path / "motion.bvh")
    assert audio.size / rate > 1.0
    assert abs(audio.size / rate - clip.num_frames / clip.fps) < 1 / 30


async def test_unknown_events_and_bad_audio_are_skipped_and_logged(
        caplog: pytest.LogCaptureFixture) -> None:
    avatar = AgentsAvatar(FakeGenerator(), realtime=False)
    async with avatar:
        with caplog.at_level(logging.INFO, logger="echoagent.openai_agents"):
            await avatar.handle(SimpleNamespace(type="brand_new_event"))
            await avatar.handle(SimpleNamespace(type="brand_new_event"))
            odd = SimpleNamespace(data=b"\x01\x02\x03", response_id="r1")
            await avatar.handle(SimpleNamespace(type="audio", audio=odd, item_id="i1",
                                                content_index=0))
        good = SimpleNamespace(data=b"\x00\x10" * 2400, response_id="r1")
        await avatar.handle(SimpleNamespace(type="audio", audio=good, item_id="i1",
                                            content_index=0))
    assert avatar.events_skipped == {"brand_new_event": 2}
    assert avatar.audio_skipped == 1
    assert avatar.avatar.client.queued_seconds == pytest.approx(0.1)  # the good chunk went in
    assert sum("brand_new_event" in r.getMessage() for r in caplog.records) == 1  # once per type
    assert any("skipped an audio event" in r.getMessage() for r in caplog.records)


def test_play_music_title_stays_optional() -> None:
    tools = {t.name: t for t in AgentsAvatar(FakeGenerator()).function_tools()}
    assert {"play_music", "stop_music", "send_action"} <= set(tools)
    music = tools["play_music"]
    assert music.strict_json_schema is False
    assert music.params_json_schema.get("required", []) == []


def test_realtime_audio_formats() -> None:
    assert wire_format(None) == AudioFormat("pcm16", 24_000)
    assert wire_format("g711_ulaw") == AudioFormat("ulaw", 8_000)
    assert wire_format({"type": "audio/pcm", "rate": 24000}) == AudioFormat("pcm16", 24_000)
    assert wire_format(SimpleNamespace(type="audio/pcma")) == AudioFormat("alaw", 8_000)
    with pytest.raises(AudioFormatError, match="opus"):
        wire_format("opus")


async def test_the_playback_tracker_answers_from_the_avatars_clock(
        caplog: pytest.LogCaptureFixture) -> None:
    from contextlib import aclosing

    bridge = AgentsAvatar(FakeGenerator(), realtime=False, drive=False)
    tracker = bridge.playback_tracker
    async with bridge:
        assert tracker.get_state()["current_item_id"] is None  # nothing heard yet
        half_second = SimpleNamespace(data=b"\x00\x10" * 12_000, response_id="r1")
        await bridge.handle(SimpleNamespace(type="audio", audio=half_second, item_id="i1",
                                            content_index=0))
        async with aclosing(bridge.avatar.packets()) as packets:
            await packets.__anext__()  # packet 0 is playing (consumer-paced: heard whole)
            assert tracker.get_state() == {"current_item_id": "i1",
                                           "current_item_content_index": 0,
                                           "elapsed_ms": 266.0}
            tracker.on_interrupted()  # the SDK handled a barge-in of i1
            assert tracker.get_state()["current_item_id"] is None
    with caplog.at_level(logging.WARNING, logger="echoagent.openai_agents"):
        tracker.set_audio_format("opus")
    assert tracker.format == AudioFormat("pcm16", 24_000)
    assert any("opus" in r.getMessage() for r in caplog.records)
    tracker.set_audio_format("g711_ulaw")
    assert tracker.format == AudioFormat("ulaw", 8_000)


class _StubModel:
    def __init__(self) -> None:
        self.sent: list[Any] = []

    async def send_event(self, event: Any) -> None:
        self.sent.append(event)


class _StubSession:
    """What `AgentsAvatar.watch` reads of a `RealtimeSession`: its events and its model."""

    def __init__(self, model: _StubModel, events: list[Any]) -> None:
        self.model, self.events = model, events

    async def __aiter__(self) -> Any:
        for e in self.events:
            yield e


def _audio(item: str, response: str, seconds: float) -> SimpleNamespace:
    chunk = SimpleNamespace(data=b"\x00\x10" * int(24_000 * seconds), response_id=response)
    return SimpleNamespace(type="audio", audio=chunk, item_id=item, content_index=0)


@pytest.mark.parametrize(("heard_packets", "deleted"), [(3, ["i2"]), (1, ["i2"]),
                                                       (0, ["i1", "i2"])])
async def test_items_queued_unheard_at_a_barge_in_are_deleted(
        heard_packets: int, deleted: list[str]) -> None:
    """A barge-in while item i2 is queued behind i1: the SDK truncates i1 at what was
    heard (or skips it, heard in full), and the bridge deletes i2, of which the user heard
    nothing (a 0 ms truncate is refused). With nothing heard yet, both go."""
    from contextlib import aclosing

    from agents.realtime.openai_realtime import _ConversionHelper

    bridge = AgentsAvatar(FakeGenerator(), realtime=False, drive=False)
    model = _StubModel()
    interrupted = SimpleNamespace(type="audio_interrupted", item_id="i2", content_index=0)
    async with bridge, aclosing(bridge.avatar.packets()) as packets:
        async for _ in bridge.watch(_StubSession(model, [_audio("i1", "r1", 0.5)])):
            pass
        for _ in range(heard_packets):  # consumer-paced: a packet taken is heard whole
            await packets.__anext__()
        events = [_audio("i2", "r2", 0.5), interrupted]
        async for _ in bridge.watch(_StubSession(model, events)):
            pass
    (barge,) = bridge.barge_ins
    assert barge.result.item_id == "i1"
    assert (barge.result.audio_end_ms == 0) == (heard_packets == 0)
    assert bridge.unheard_deleted == deleted
    assert [m.message for m in model.sent] == [
        {"type": "conversation.item.delete", "other_data": {"item_id": i}} for i in deleted]
    for m in model.sent:  # what the SDK sends: a valid client event
        converted = _ConversionHelper.try_convert_raw_message(m)
        assert converted is not None and converted.type == "conversation.item.delete"


async def test_a_barge_in_deletes_the_reply_the_user_never_heard() -> None:
    """Through the SDK over a real socket. The fake sends 8x faster than real time, so
    when the user barges in the avatar is still playing the greeting's first item (the
    audio before its tool call); the rest of the greeting (an item of its own after the
    call) and the story are queued, unheard. The SDK truncates the playing item at what
    the avatar played; the bridge deletes the two unheard ones (the service refuses a 0 ms
    truncate), and the fake sees the deletes."""
    story = Turn(synth_speech(3.0, seed=6), "A story nobody hears.", interrupt_at_ms=1500)
    # the greeting's first item is 2 s long: the barge-in comes about 0.5 s into it
    call = ScriptedToolCall("send_action", {"action": "thinking"}, at_ms=2000,
                            expect_result=lambda r: json.loads(r)["action"] == "thinking",
                            followup=story)
    greeting = Turn(synth_speech(2.5, seed=5), "Hi! Let me think about it.", tool_calls=[call])
    script = Script(greeting=greeting, turns=[Turn(synth_speech(0.5, seed=7), "Okay.")])
    avatar = AgentsAvatar(FakeGenerator())
    async with FakeOpenAIRealtimeServer(script, speed=8.0) as fake:
        session = await _session(avatar, fake)
        async with avatar, session:
            with anyio.fail_after(30):
                async for _ in avatar.watch(session):
                    if avatar.unheard_deleted:
                        break
            await fake.wait_until(lambda: bool(fake.deletes), timeout=10)
    greeting_item, *queued = list(avatar._responses)
    (barge,) = avatar.barge_ins
    assert barge.result.item_id == greeting_item  # still playing when the user spoke
    assert len(queued) == 2 and avatar.unheard_deleted == queued  # greeting's rest, story
    assert fake.deletes == queued
    # what was heard of the item at the playhead is the SDK's truncate, as before
    (truncate,) = fake.truncates
    assert truncate["item_id"] == greeting_item
    assert barge.result.audio_end_ms is not None
    assert 0 < truncate["audio_end_ms"] <= barge.result.audio_end_ms
