"""The ElevenLabs SDK bridge, with the official `elevenlabs` SDK itself talking over a real
loopback websocket to our fake server (no patching: the client's ``base_url`` points the
SDK at the fake)."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path
from typing import Any

import anyio
import numpy as np
import pytest
from elevenlabs.client import ElevenLabs
from elevenlabs.conversational_ai.conversation import (
    AsyncAudioInterface,
    AsyncConversation,
    AudioInterface,
    Conversation,
)

from adapters.elevenlabs_sdk import AsyncAvatarAudioInterface, AvatarAudioInterface
from adapters.testing import FakeElevenLabsServer, Script, ScriptedToolCall, Turn, synth_speech
from echoagent.audio.wav import read_wav
from echoagent.constants import STEP_SECONDS
from echoagent.errors import ConfigurationError
from echoagent.events import ToolCall
from echoagent.motion.bvh import read_bvh
from echoagent.sinks.recorder import Recorder
from echoagent.testing import FakeGenerator
from echoagent.tools import HeadlessAvatar, ToolContext, dispatch

pytestmark = pytest.mark.anyio


class SpeakerAndMic(AudioInterface):
    """The user's own interface: a mic that sends 250 ms of silence, a speaker that keeps
    what it is given."""

    def __init__(self) -> None:
        self.played = bytearray()
        self.interrupts = 0
        self.threads: set[str] = set()
        self.stopped = False

    def start(self, input_callback: Any) -> None:
        input_callback(b"\0\0" * 4000)

    def stop(self) -> None:
        self.stopped = True

    def output(self, audio: bytes) -> None:
        self.threads.add(threading.current_thread().name)
        self.played += audio

    def interrupt(self) -> None:
        self.interrupts += 1


class AsyncSpeakerAndMic(AsyncAudioInterface):
    def __init__(self) -> None:
        self.played = bytearray()
        self.interrupts = 0

    async def start(self, input_callback: Any) -> None:
        await input_callback(b"\0\0" * 4000)

    async def stop(self) -> None:
        pass

    async def output(self, audio: bytes) -> None:
        self.played += audio

    async def interrupt(self) -> None:
        self.interrupts += 1


def _script() -> Script:
    greeting = Turn(
        synth_speech(3.0, seed=3), "Hello! Let me show you something while I talk.",
        tool_calls=[
            ScriptedToolCall("send_action", {"action": "thinking"}, at_ms=100, expect_ok=True,
                             expect_result=lambda r: json.loads(r)["action"] == "thinking"),
            ScriptedToolCall("send_action", {"action": "moonwalk"}, at_ms=200, expect_ok=False,
                             expect_result=lambda r: "moonwalk" in r),
        ],
        interrupt_at_ms=1200,  # the user barges in 1.2 s into the greeting
    )
    return Script(greeting=greeting, turns=[Turn(synth_speech(0.8, seed=4), "Sure, go ahead.")])


def _durations(out: Path) -> tuple[float, float]:
    audio, rate = read_wav(out / "audio.wav")
    clip = read_bvh(out / "motion.bvh")
    return audio.size / rate, clip.num_frames / clip.fps


async def test_sync_conversation_drives_the_avatar(tmp_path: Path) -> None:
    speaker = SpeakerAndMic()
    audio = AvatarAudioInterface(speaker, FakeGenerator(), sinks=[Recorder(tmp_path)])
    async with FakeElevenLabsServer(_script(), speed=2.0) as fake:
        client = ElevenLabs(api_key="unused-for-a-public-agent", base_url=fake.base_url)
        conversation = Conversation(client, fake.agent_id, requires_auth=False,
                                    audio_interface=audio,
                                    client_tools=audio.register_tools())
        conversation.start_session()
        try:
            await fake.wait_until(lambda: fake.turns_completed == 1 and len(fake.tool_results) == 2,
                                  timeout=20)
            # the follow-up plays out on the avatar's clock before the session ends
            await fake.wait_until(lambda: audio.avatar.client.queued_seconds == 0, timeout=10)
            await anyio.sleep(0.6)
        finally:
            conversation.end_session()
            await anyio.to_thread.run_sync(conversation.wait_for_session_end)
    assert fake.initiations[0]["source_info"]["source"] == "python_sdk"
    assert fake.user_audio_bytes == 8000  # the microphone passed through unchanged
    assert speaker.stopped

    # tools: through the SDK's ClientTools, validated by the avatar's dispatch
    results = {m["tool_call_id"]: m for m in fake.tool_results.values()}
    ok = [m for m in results.values() if not m["is_error"]]
    bad = [m for m in results.values() if m["is_error"]]
    assert len(ok) == 1 and len(bad) == 1
    registry = audio.avatar.tools
    expected = await dispatch(registry, ToolCall("x", "send_action", {"action": "moonwalk"}),
                             context=ToolContext(avatar=HeadlessAvatar(registry.actions)))
    assert bad[0]["result"] == expected.content  # the same text as dispatch gives
    assert audio.avatar.tool_failures == 1

    # barge-in: the avatar was flushed and knows how much of the greeting was heard
    assert speaker.interrupts == 1
    (barge,) = audio.avatar.barge_ins
    assert barge.result.dropped_samples > 0
    assert barge.result.audio_end_ms is not None and 0 < barge.result.audio_end_ms < 1200
    # the speaker got the packets' audio (not the SDK's raw chunks), from the avatar's thread
    assert audio.speaker is not None and audio.speaker.bytes_out == len(speaker.played) > 0
    assert speaker.threads == {"echoagent-avatar"}
    heard = np.frombuffer(bytes(speaker.played), "<i2").astype(np.float32) / 32768
    assert np.abs(heard).max() > 0.05
    # ... the heard part of the greeting and the whole follow-up, never the interrupted rest
    # (packets are heard whole: the one playing at the barge-in, plus the resampler's edge)
    heard_s = heard.size / 16_000
    assert 0.8 <= heard_s <= barge.result.audio_end_ms / 1000 + 0.8 + 2 * STEP_SECONDS

    wav_s, bvh_s = _durations(tmp_path)
    assert wav_s > 1.0
    assert abs(wav_s - bvh_s) < 1 / 30


async def test_async_conversation_drives_the_avatar(tmp_path: Path) -> None:
    speaker = AsyncSpeakerAndMic()
    audio = AsyncAvatarAudioInterface(speaker, FakeGenerator(), sinks=[Recorder(tmp_path)])
    async with FakeElevenLabsServer(_script(), speed=2.0) as fake:
        client = ElevenLabs(api_key="unused-for-a-public-agent", base_url=fake.base_url)
        tools = audio.register_tools()
        conversation = AsyncConversation(client, fake.agent_id, requires_auth=False,
                                         audio_interface=audio, client_tools=tools)
        await conversation.start_session()
        try:
            await fake.wait_until(lambda: fake.active is not None and fake.initiations, timeout=10)
            # a message type nobody knows yet: the SDK skips it, the conversation goes on
            assert fake.active is not None
            await fake.send_json(fake.active, {"type": "brand_new_event", "data": {"x": 1}})
            await fake.wait_until(lambda: fake.turns_completed == 1 and len(fake.tool_results) == 2,
                                  timeout=20)
            await anyio.sleep(0.3)
            # bad input from the SDK side: a chunk of the wrong width is skipped, logged
            await audio.output(b"\x01\x02\x03")
            assert audio.chunks_skipped == 1
        finally:
            await conversation.end_session()
            await conversation.wait_for_session_end()
    assert speaker.interrupts == 1
    assert len(audio.avatar.barge_ins) == 1
    assert len(speaker.played) > 0
    assert audio.avatar.late_audio_dropped == 0  # the SDK itself drops the stale chunk
    wav_s, bvh_s = _durations(tmp_path)
    assert abs(wav_s - bvh_s) < 1 / 30


def test_an_output_format_elevenlabs_does_not_have_is_refused() -> None:
    with pytest.raises(ConfigurationError, match="pcm_16000"):
        AvatarAudioInterface(SpeakerAndMic(), FakeGenerator(), output_format="pcm_12345")


def test_tools_registered_on_client_tools_strip_the_call_id(tmp_path: Path) -> None:
    audio = AvatarAudioInterface(SpeakerAndMic(), FakeGenerator(), realtime=False)
    tools = audio.register_tools()
    try:
        assert set(tools.tools) == set(audio.avatar.tools.names())
        handler, is_async = tools.tools["stop_music"]
        assert is_async is False
        with pytest.raises(Exception, match="not running"):
            handler({"tool_call_id": "c0"})
        audio.start(lambda _chunk: None)
        try:
            # the SDK adds tool_call_id to the parameters; the schema forbids extra keys
            assert json.loads(handler({"tool_call_id": "c1"}))["status"] == "not_playing"
            with pytest.raises(Exception, match="title"):
                handler({"tool_call_id": "c2", "title": 5})
        finally:
            audio.stop()
    finally:
        tools.stop()


def test_on_start_runs_on_the_avatars_loop_and_a_live_viewer_serves_from_there() -> None:
    from echoagent.sinks.viewer import LiveViewer

    viewer = LiveViewer(port=0)
    started_on: list[str] = []

    async def on_start(_avatar: Any) -> None:
        started_on.append(threading.current_thread().name)
        await viewer.start()

    speaker = SpeakerAndMic()
    audio = AvatarAudioInterface(speaker, FakeGenerator(), sinks=[viewer], on_start=on_start)
    audio.start(lambda _chunk: None)
    try:
        assert started_on == ["echoagent-avatar"]
        assert viewer.port != 0  # serving, on the avatar's loop
        audio.output((np.full(4000, 3000, "<i2")).tobytes())  # 250 ms at 16 kHz
        deadline = time.monotonic() + 5
        while audio.speaker is not None and audio.speaker.packets_out == 0:
            assert time.monotonic() < deadline, "the speech never reached the speaker"
            time.sleep(0.01)
    finally:
        audio.stop()
    assert len(speaker.played) > 0
