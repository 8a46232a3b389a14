"""`adapters.livekit`: the avatar worker driven through livekit-agents' own avatar types
in-process (`QueueAudioOutput` is both the agent's `AudioOutput` and the worker's
`AudioReceiver`: capture_frame / flush / clear_buffer on one side, audio frames,
`AudioSegmentEnd` and the ``clear_buffer`` event on the other). No LiveKit server runs
here; the room-level check is documented in docs/integrations.md."""

from __future__ import annotations

import asyncio
import base64
import json

import pytest
from livekit import api, rtc
from livekit.agents.voice.avatar import AudioReceiver, QueueAudioOutput
from livekit.agents.voice.io import PlaybackFinishedEvent

from adapters._playout import DEFAULT_LEAD
from adapters.livekit import (
    ATTRIBUTE_PUBLISH_ON_BEHALF,
    AvatarWorker,
    MemoryOutput,
    worker_token,
)
from echoagent.avatar.stream import validate_message
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.testing import FakeGenerator, tone

PACKET_S = 6400 / 24_000  # one packet's audio

JAW = ARKIT_BLENDSHAPES.index("jawOpen")


async def say(out: QueueAudioOutput, seconds: float, rate: int = 48_000, frame_ms: int = 10) -> None:
    """What the agent's TTS does: 10 ms frames into the audio output, then flush."""
    pcm = (tone(seconds, sample_rate=rate) * 32767).round().astype("<i2")
    n = rate * frame_ms // 1000
    for i in range(0, pcm.size, n):
        chunk = pcm[i:i + n]
        await out.capture_frame(rtc.AudioFrame(chunk.tobytes(), rate, 1, chunk.size))
    out.flush()


class Running:
    def __init__(self, worker: AvatarWorker) -> None:
        self.worker = worker

    async def __aenter__(self) -> AvatarWorker:
        self.task = asyncio.ensure_future(self.worker.run())
        await asyncio.sleep(0.05)
        return self.worker

    async def __aexit__(self, *exc: object) -> None:
        await self.worker.aclose()
        await asyncio.wait_for(self.task, 5)


@pytest.mark.anyio
async def test_audio_in_packets_out_and_playback_finished():
    out = QueueAudioOutput(sample_rate=48_000)
    assert isinstance(out, AudioReceiver)
    output = MemoryOutput()
    started: list[object] = []
    out.on("playback_started", started.append)
    async with Running(AvatarWorker(out, FakeGenerator(), output=output)) as worker:
        await say(out, 1.0)
        ev = await asyncio.wait_for(out.wait_for_playout(), 5.0)
    assert isinstance(ev, PlaybackFinishedEvent)
    assert ev.interrupted is False and abs(ev.playback_position - 1.0) < 0.01
    assert started and output.closed

    msgs = output.messages
    assert msgs[0]["type"] == "hello"
    packets = [m for m in msgs if m["type"] == "packet"]
    for m in msgs:
        validate_message(json.dumps(m))
    assert [p["seq"] for p in packets] == list(range(len(packets)))
    # each audio frame follows its packet's message and carries the same samples
    for i, item in enumerate(output.items):
        if isinstance(item, rtc.AudioFrame):
            message = output.items[i - 1]
            assert isinstance(message, dict) and message["type"] == "packet"
            assert base64.b64decode(message["audio"]) == bytes(item.data)
            assert item.sample_rate == 24_000 and item.num_channels == 1
    played = sum(f.samples_per_channel for f in output.frames) / 24_000
    assert 1.0 <= played <= 1.0 + 2 * 6400 / 24_000  # whole packets, silence-padded
    assert worker.stats.segments_finished == 1 and worker.stats.packets_out == len(packets)


@pytest.mark.anyio
async def test_clear_buffer_answers_playback_finished_interrupted_within_2s():
    out = QueueAudioOutput(sample_rate=48_000)
    output = MemoryOutput()
    async with Running(AvatarWorker(out, FakeGenerator(), output=output)) as worker:
        await say(out, 4.0)
        await asyncio.sleep(1.2)
        before = len(output.frames)
        out.clear_buffer()
        # LiveKit's DataStreamAudioOutput gives the worker 2 s before it gives up waiting
        ev = await asyncio.wait_for(out.wait_for_playout(), 2.0)
        await asyncio.sleep(0.8)  # the avatar goes on, idle
    assert ev.interrupted is True
    handed_out = before * PACKET_S
    assert 0.3 < ev.playback_position < 2.0
    # The playhead is inside the last packet handed out (each goes out DEFAULT_LEAD
    # early), or one later if it went out while the clear was on its way.
    assert handed_out - PACKET_S - DEFAULT_LEAD - 0.02 < ev.playback_position
    assert ev.playback_position < handed_out + PACKET_S
    assert output.clears == 1
    flush = next(i for i, m in enumerate(output.items) if isinstance(m, dict) and m["type"] == "flush")
    after = output.items[flush + 1:]
    assert not any(isinstance(f, rtc.AudioFrame) for f in after)  # no stale audio
    later = [m for m in after if isinstance(m, dict) and m["type"] == "packet"]
    assert len(later) >= 2 and later[0]["events"][0]["kind"] == "flush"
    assert all(max(f[JAW] for f in p["face"]) == 0 for p in later)  # idle face
    assert worker.stats.segments_interrupted == 1


@pytest.mark.anyio
async def test_two_segments_each_finish_and_an_empty_clear_is_harmless():
    out = QueueAudioOutput(sample_rate=16_000)
    output = MemoryOutput()
    async with Running(AvatarWorker(out, FakeGenerator(), output=output)) as worker:
        assert await worker.clear_buffer() is None  # nothing pending: nothing to answer
        await say(out, 0.5, rate=16_000)
        await say(out, 0.7, rate=16_000)
        ev = await asyncio.wait_for(out.wait_for_playout(), 5.0)
    assert ev.interrupted is False and abs(ev.playback_position - 0.7) < 0.01
    assert [round(p, 2) for p, _ in worker.stats.playback_finished] == [0.5, 0.7]
    assert worker.avatar.barge_ins == []


def test_worker_token_joins_as_an_agent_publishing_on_behalf():
    token = worker_token("room-1", "agent-7", api_key="key", api_secret="s" * 32)
    claims = api.TokenVerifier("key", "s" * 32).verify(token)
    assert claims.identity == "echoagent-avatar" and claims.kind == "agent"
    assert claims.video.room == "room-1" and claims.video.room_join
    assert claims.attributes == {ATTRIBUTE_PUBLISH_ON_BEHALF: "agent-7"}


@pytest.mark.anyio
async def test_avatar_session_redirects_the_agent_audio_to_the_worker(monkeypatch):
    for name in ("LIVEKIT_URL", "LIVEKIT_API_KEY", "LIVEKIT_API_SECRET"):
        monkeypatch.delenv(name, raising=False)
    from livekit.agents import AgentSession
    from livekit.agents.voice.avatar import DataStreamAudioOutput

    from adapters.livekit import AvatarConnectionInfo, EchoAvatarSession

    room, session = rtc.Room(), AgentSession()
    avatar = EchoAvatarSession(avatar_identity="my-avatar")  # the worker is started by hand
    try:
        await avatar.start(session, room)
        output = session.output.audio
        assert isinstance(output, DataStreamAudioOutput) and output is avatar.audio_output
        assert output._destination_identity == "my-avatar"
        # no video track to wait for: the avatar publishes audio (and data)
        assert output._wait_remote_track == rtc.TrackKind.KIND_AUDIO
    finally:
        await avatar.aclose()

    launched: list[AvatarConnectionInfo] = []

    async def launcher(info: AvatarConnectionInfo) -> None:
        launched.append(info)

    with pytest.raises(ValueError, match="api_key"):
        await EchoAvatarSession(launcher=launcher).start(AgentSession(), rtc.Room())
    with pytest.raises(RuntimeError, match="connect the room"):
        await EchoAvatarSession(launcher=launcher).start(
            AgentSession(), rtc.Room(), livekit_url="ws://127.0.0.1:7880", api_key="key",
            api_secret="s" * 32)
    assert launched == []


@pytest.mark.anyio
async def test_agent_tools_reach_the_worker_and_its_dispatch():
    """The agent's LLM calls a raw-schema function tool; its RPC payload is answered by the
    worker's dispatch (here the RPC hop is a direct call: no server)."""
    from livekit.agents.llm.tool_context import is_raw_function_tool

    from adapters.livekit import EchoAvatarSession

    out = QueueAudioOutput(sample_rate=24_000)
    output = MemoryOutput()
    async with Running(AvatarWorker(out, FakeGenerator(), output=output)) as worker:
        session = EchoAvatarSession()

        async def rpc(payload: str) -> str:
            return await worker.answer_tool_call(payload)

        session._rpc = rpc  # type: ignore[method-assign]
        tools = {t.info.name: t for t in session.function_tools()}
        assert set(tools) == {"play_music", "stop_music", "send_action"}
        assert all(is_raw_function_tool(t) for t in tools.values())
        params = tools["send_action"].info.raw_schema["parameters"]
        assert params["required"] == ["action"] and "$defs" not in json.dumps(params)

        ok = json.loads(await tools["send_action"](raw_arguments={"action": "thinking"}))
        assert ok["status"] == "started" and ok["action"] == "thinking"
        bad = await tools["send_action"](raw_arguments={"action": "moonwalk"})
        assert "moonwalk" in bad and "thinking" in bad
        assert "bad tool call request" in json.loads(await worker.answer_tool_call("nope"))["content"]
        await asyncio.sleep(0.8)
    kinds = [e["kind"] for m in output.messages if m["type"] == "packet" for e in m["events"]]
    assert "action_started" in kinds and kinds.count("tool_result") == 2


@pytest.mark.anyio
async def test_agent_tool_without_a_worker_answers_with_an_error_text():
    from adapters.livekit import EchoAvatarSession

    text = await EchoAvatarSession().call_tool("stop_music", {})
    assert text.startswith("tool stop_music failed: the avatar worker did not answer")


@pytest.mark.anyio
async def test_the_user_state_reaches_the_worker_and_the_avatar_listens():
    """The agent session's ``user_state_changed`` goes to the worker (the RPC hop is a
    direct call here, as above) and its avatar listens until the user stops."""
    from types import SimpleNamespace

    from adapters.livekit import EchoAvatarSession

    gen = FakeGenerator(listens=True)
    out = QueueAudioOutput(sample_rate=24_000)
    async with Running(AvatarWorker(out, gen, output=MemoryOutput())) as worker:
        session = EchoAvatarSession()
        sent: list[tuple[str, str]] = []

        async def rpc(payload: str, method: str = "") -> str:
            sent.append((method, payload))
            return worker.answer_user_speech(payload)

        session._rpc = rpc  # type: ignore[method-assign]
        await asyncio.sleep(0.3)
        session._on_user_state(SimpleNamespace(old_state="listening", new_state="speaking"))
        await asyncio.sleep(1.2)
        session._on_user_state(SimpleNamespace(old_state="speaking", new_state="away"))
        session._on_user_state(SimpleNamespace(old_state="away", new_state="listening"))
        await asyncio.sleep(0.8)
        assert json.loads(worker.answer_user_speech('{"speaking": "yes"}'))["ok"] is False
    assert sent == [("echoagent.user_speech", '{"speaking": true}'),
                    ("echoagent.user_speech", '{"speaking": false}')]  # away -> listening: none
    names = [c.exemplar.name if c and c.exemplar else None for c in gen.sessions[0].controls]
    first = names.index("listen")
    last = len(names) - 1 - names[::-1].index("listen")
    assert first > 0 and last < len(names) - 1 and last + 1 - first >= 3
    assert names[first : last + 1] == ["listen"] * (last + 1 - first)
