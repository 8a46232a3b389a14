"""`adapters.pipecat.EchoAvatarService` inside real Pipecat pipelines (Pipecat's own
`run_test`: a pipeline worker and runner, frames in at the source, recorded at the sink)."""

from __future__ import annotations

import base64
import json
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest
from pipecat.frames.frames import (
    DataFrame,
    Frame,
    FunctionCallFromLLM,
    FunctionCallResultFrame,
    InterruptionFrame,
    LLMContextFrame,
    OutputAudioRawFrame,
    OutputTransportMessageFrame,
    OutputTransportMessageUrgentFrame,
    SystemFrame,
    TextFrame,
    TTSAudioRawFrame,
    TTSStartedFrame,
    TTSStoppedFrame,
    UserStartedSpeakingFrame,
    UserStoppedSpeakingFrame,
)
from pipecat.pipeline.pipeline import Pipeline
from pipecat.processors.aggregators.llm_context import LLMContext
from pipecat.processors.frame_processor import FrameDirection
from pipecat.services.llm_service import LLMService
from pipecat.tests.utils import SleepFrame, run_test

from adapters.pipecat import EchoAvatarService
from echoagent.audio.resample import resample
from echoagent.avatar.stream import validate_message
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.testing import FakeGenerator, motion_energy, tone

JAW = ARKIT_BLENDSHAPES.index("jawOpen")


def speech_frames(seconds: float, context_id: str | None = "c1", rate: int = 16_000,
                  chunk_ms: int = 20) -> tuple[list[Frame], np.ndarray]:
    """A TTS response as Pipecat's TTS services push it: started, int16 chunks, (no stop)."""
    audio = tone(seconds, sample_rate=rate)
    pcm = (audio * 32767).round().astype("<i2").tobytes()
    step = rate * chunk_ms // 1000 * 2
    frames: list[Frame] = [TTSStartedFrame(context_id=context_id)]
    for i in range(0, len(pcm), step):
        frames.append(TTSAudioRawFrame(audio=pcm[i:i + step], sample_rate=rate, num_channels=1,
                                       context_id=context_id))
    return frames, audio


def messages(frames: list[Frame]) -> list[dict[str, Any]]:
    return [f.message for f in frames
            if isinstance(f, (OutputTransportMessageFrame, OutputTransportMessageUrgentFrame))]


def packets_of(frames: list[Frame]) -> list[dict[str, Any]]:
    return [m for m in messages(frames) if m["type"] == "packet"]


def index_of(frames: list[Frame], kind: type, start: int = 0) -> int:
    return next(i for i, f in enumerate(frames) if i >= start and isinstance(f, kind))


def audio_of(message: dict[str, Any]) -> bytes:
    return base64.b64decode(message["audio"])


def service() -> EchoAvatarService:
    return EchoAvatarService(FakeGenerator())


@pytest.mark.anyio
async def test_speech_in_gives_audio_and_motion_out_in_order():
    svc = service()
    frames, audio = speech_frames(1.0)
    text = TextFrame("Hello there.")  # after all the audio, before the stop
    frames += [text, TTSStoppedFrame(context_id="c1"), SleepFrame(1.2)]
    down, _ = await run_test(svc, frames_to_send=frames)

    msgs = messages(down)
    assert msgs[0]["type"] == "hello" and msgs[-1]["type"] == "end"
    for m in msgs:
        validate_message(json.dumps(m))  # the renderer-stream schema (issue 16)
    packets = packets_of(down)
    assert [p["seq"] for p in packets] == list(range(len(packets)))

    # each audio frame is the audio of the packet message right before it
    audio_frames = [i for i, f in enumerate(down) if isinstance(f, OutputAudioRawFrame)]
    assert audio_frames
    for i in audio_frames:
        frame, message = down[i], down[i - 1]
        assert isinstance(frame, TTSAudioRawFrame) and frame.context_id == "c1"
        assert frame.sample_rate == 24_000
        assert isinstance(message, OutputTransportMessageFrame)
        assert message.message["type"] == "packet" and audio_of(message.message) == frame.audio
    # silent packets send no audio (no continuous silence as bot speech)
    with_sound = [p for p in packets if np.any(np.frombuffer(audio_of(p), "<i2"))]
    assert len(with_sound) == len(audio_frames) < len(packets)

    # the transport gets all of the speech, resampled to 24 kHz, and nothing else
    played = np.concatenate([np.frombuffer(down[i].audio, "<i2") for i in audio_frames]) / 32767
    expected = resample(audio, 16_000, 24_000)
    assert abs(np.sum(played**2) / np.sum(expected**2) - 1) < 0.02
    assert len(audio_frames) == int(np.ceil(expected.size / 6400)) or \
        len(audio_frames) == int(np.ceil(expected.size / 6400)) + 1

    # started before the first audio; the text and the stop after the last audio
    first, last = audio_frames[0], audio_frames[-1]
    assert index_of(down, TTSStartedFrame) < first
    assert down.index(text) > last
    assert index_of(down, TTSStoppedFrame) > last


@pytest.mark.anyio
async def test_stop_frame_is_held_until_the_speech_has_played():
    svc = service()
    frames, _ = speech_frames(1.5)
    frames += [TTSStoppedFrame(context_id="c1"), SleepFrame(2.3)]
    down, _ = await run_test(svc, frames_to_send=frames)
    stop = index_of(down, TTSStoppedFrame)
    before = [f for f in down[:stop] if isinstance(f, TTSAudioRawFrame)]
    after = [f for f in down[stop:] if isinstance(f, OutputAudioRawFrame)]
    assert len(before) >= 6 and after == []  # 1.5 s = 5.6 packets, all before the stop
    assert svc.frames_held >= 1


@pytest.mark.anyio
async def test_interruption_flushes_and_the_avatar_returns_to_idle():
    svc = service()
    frames, audio = speech_frames(3.0)
    frames += [TTSStoppedFrame(context_id="c1"), SleepFrame(1.0), InterruptionFrame(),
               SleepFrame(1.6)]
    down, _ = await run_test(svc, frames_to_send=frames)

    cut = index_of(down, InterruptionFrame)
    assert not any(isinstance(f, OutputAudioRawFrame) for f in down[cut:])  # nothing stale
    assert not any(isinstance(f, TTSStoppedFrame) for f in down)  # dropped, as Pipecat does
    heard = sum(f.num_frames for f in down[:cut] if isinstance(f, TTSAudioRawFrame))
    assert 0 < heard < 0.6 * 3.0 * 24_000  # the rest of the 3 s was taken back

    after = messages(down[cut:])
    assert after[0] == {"type": "flush", "v": 1, "from_seq": after[0]["from_seq"]}
    flush_from = after[0]["from_seq"]
    later = [m for m in after if m["type"] == "packet"]
    assert later[0]["seq"] == flush_from and later[0]["events"][0]["kind"] == "flush"
    assert [p["seq"] for p in later] == list(range(flush_from, flush_from + len(later)))
    # idle: the jaw closes at once, and the body settles below its speaking motion
    assert all(max(frame[JAW] for frame in p["face"]) == 0 for p in later)
    speaking = [p for p in packets_of(down[:cut]) if np.any(np.frombuffer(audio_of(p), "<i2"))]
    assert energy(later[-1]) < 0.5 * np.mean([energy(p) for p in speaking[1:]])

    (barge,) = svc.avatar.barge_ins
    assert barge.result.flushed_packets >= 1 and barge.result.audio_end_ms is not None
    assert abs(barge.result.audio_end_ms - heard / 24) < 300  # what was heard, within a packet


def energy(message: dict[str, Any]) -> float:
    from echoagent.generator.base import MotionChunk

    rot = np.asarray(message["rot"], dtype=np.float32)[..., [3, 0, 1, 2]]  # xyzw -> wxyz
    return motion_energy(MotionChunk(np.asarray(message["root"], np.float32), rot,
                                     np.asarray(message["face"], np.float32)))


class ToolCallingLLM(LLMService):  # type: ignore[misc]
    """An LLM service whose "inference" asks for the given function calls: the rest is
    Pipecat's own function-call path (registry, FunctionCallParams, result frames)."""

    def __init__(self, calls: list[tuple[str, str, dict[str, Any]]]) -> None:
        super().__init__()
        self.calls = calls

    async def process_frame(self, frame: Frame, direction: FrameDirection) -> None:
        await super().process_frame(frame, direction)
        if isinstance(frame, LLMContextFrame):
            await self.run_function_calls([
                FunctionCallFromLLM(function_name=name, tool_call_id=call_id,
                                    arguments=args, context=frame.context)
                for call_id, name, args in self.calls
            ])
        else:
            await self.push_frame(frame, direction)


@pytest.mark.anyio
async def test_tool_calls_through_the_llm_function_call_path():
    svc = service()
    llm = ToolCallingLLM([("call_1", "send_action", {"action": "raise_up_both_hands"}),
                          ("call_2", "send_action", {"action": "moonwalk"})])
    assert svc.register_tools(llm) == ["play_music", "stop_music", "send_action"]
    context = LLMContext(messages=[{"role": "user", "content": "wave!"}], tools=svc.tools_schema())
    down, up = await run_test(Pipeline([llm, svc]),
                              frames_to_send=[SleepFrame(0.3), LLMContextFrame(context),
                                              SleepFrame(1.5)])
    results = {f.tool_call_id: f for f in down if isinstance(f, FunctionCallResultFrame)}
    assert set(results) == {"call_1", "call_2"}
    ok = json.loads(results["call_1"].result)
    assert ok["status"] == "started" and ok["action"] == "raise_up_both_hands"
    assert "moonwalk" in results["call_2"].result and "raise_up_both_hands" in results["call_2"].result
    assert any(isinstance(f, FunctionCallResultFrame) for f in up)  # broadcast both ways
    kinds = [e["kind"] for p in packets_of(down) for e in p["events"]]
    assert "action_started" in kinds and kinds.count("tool_result") == 2
    assert svc.avatar.tool_failures == 1


def test_tools_schema_is_the_registry_in_pipecat_form():
    svc = service()
    schemas = {s.name: s for s in svc.tools_schema().standard_tools}
    assert set(schemas) == set(svc.registry.names())
    action = schemas["send_action"].to_default_dict()["parameters"]
    assert action["required"] == ["action"]
    assert "raise_up_both_hands" in json.dumps(action["properties"])


@dataclass
class Custom(DataFrame):
    payload: str = ""


@dataclass
class CustomSystem(SystemFrame):
    payload: str = ""


@pytest.mark.anyio
async def test_frames_it_does_not_know_pass_through_untouched():
    svc = service()
    sent = [Custom(payload="a"), CustomSystem(payload="b"), TextFrame("c"),
            OutputAudioRawFrame(audio=b"\x01\x00" * 160, sample_rate=16_000, num_channels=1)]
    down, _ = await run_test(svc, frames_to_send=[*sent, SleepFrame(0.3)])
    passed = [f for f in down if not isinstance(f, (OutputTransportMessageFrame,
                                                     OutputTransportMessageUrgentFrame))]
    # the same objects; system frames may overtake data frames (Pipecat's own priority)
    assert sorted(map(id, passed)) == sorted(map(id, sent))
    data = [f for f in sent if not isinstance(f, SystemFrame)]
    assert [f for f in passed if not isinstance(f, SystemFrame)] == data
    assert passed[sent.index(sent[-1])].audio == b"\x01\x00" * 160  # not the avatar's audio

    up_sent = [Custom(payload="up"), TTSStoppedFrame(context_id="x"), InterruptionFrame()]
    upstream = service()
    _, up = await run_test(upstream, frames_to_send=up_sent,
                           frames_to_send_direction=FrameDirection.UPSTREAM)
    assert sorted(id(f) for f in up if any(f is s for s in up_sent)) == sorted(map(id, up_sent))
    assert upstream.avatar.barge_ins == [] and upstream.frames_held == 0


@pytest.mark.anyio
async def test_end_frame_closes_the_avatar_and_its_sinks():
    from echoagent.sinks.base import CollectingSink

    sink = CollectingSink()
    svc = EchoAvatarService(FakeGenerator(), sinks=[sink])
    frames, _ = speech_frames(0.5)
    down, _ = await run_test(svc, frames_to_send=[*frames, TTSStoppedFrame(context_id="c1")])
    assert sink.closed and sink.packets
    played = [f for f in down if isinstance(f, TTSAudioRawFrame)]
    assert len(played) >= 2  # the EndFrame waited for the queued speech
    assert messages(down)[-1] == {"type": "end", "v": 1, "last_seq": packets_of(down)[-1]["seq"]}


@pytest.mark.anyio
async def test_rtvi_message_format_wraps_each_stream_message():
    svc = EchoAvatarService(FakeGenerator(), message_format="rtvi")
    frames, _ = speech_frames(0.3)
    down, _ = await run_test(svc, frames_to_send=[*frames, TTSStoppedFrame(context_id="c1")])
    wrapped = messages(down)
    assert wrapped and all(m["label"] == "rtvi-ai" and m["type"] == "server-message"
                           for m in wrapped)
    inner = [m["data"] for m in wrapped]
    assert inner[0]["type"] == "hello" and inner[-1]["type"] == "end"
    assert any(m["type"] == "packet" for m in inner)


def test_options_are_checked():
    with pytest.raises(ValueError, match="lead"):
        EchoAvatarService(FakeGenerator(), lead=-1)
    with pytest.raises(ValueError, match="real time"):
        EchoAvatarService(FakeGenerator(), avatar_options={"realtime": False})
    with pytest.raises(ValueError, match="message_format"):
        EchoAvatarService(FakeGenerator(), message_format="xml")  # type: ignore[arg-type]
    from echoagent.embed import Avatar

    with pytest.raises(ValueError, match="either"):
        EchoAvatarService(FakeGenerator(), avatar=Avatar(FakeGenerator()))


@pytest.mark.anyio
async def test_interruption_after_the_speech_played_leaves_the_avatar_alone():
    svc = service()
    frames, _ = speech_frames(0.4)
    frames += [TTSStoppedFrame(context_id="c1"), SleepFrame(1.4), InterruptionFrame(),
               SleepFrame(0.3)]
    down, _ = await run_test(svc, frames_to_send=frames)
    assert svc.avatar.barge_ins == []  # nothing to take back: gestures and music go on
    assert any(isinstance(f, InterruptionFrame) for f in down)
    assert not any(m["type"] == "flush" for m in messages(down))


class BrokenGenerator(FakeGenerator):
    async def open(self, config=None):  # type: ignore[no-untyped-def]
        raise RuntimeError("no model here")


@pytest.mark.anyio
async def test_a_failing_avatar_reports_an_error_and_lets_speech_through():
    from pipecat.frames.frames import ErrorFrame

    svc = EchoAvatarService(BrokenGenerator())
    frames, _ = speech_frames(0.2)
    down, up = await run_test(svc, frames_to_send=[*frames, TTSStoppedFrame(context_id="c1")])
    errors = [f for f in up if isinstance(f, ErrorFrame)]
    assert len(errors) == 1 and "no model here" in errors[0].error
    sent_audio = [f for f in frames if isinstance(f, TTSAudioRawFrame)]
    assert [f for f in down if isinstance(f, TTSAudioRawFrame)] == sent_audio  # unchanged


@pytest.mark.anyio
async def test_the_avatar_listens_between_the_user_speaking_frames():
    gen = FakeGenerator(listens=True)
    svc = EchoAvatarService(gen)
    started, stopped = UserStartedSpeakingFrame(), UserStoppedSpeakingFrame()
    down, _ = await run_test(svc, frames_to_send=[SleepFrame(0.3), started, SleepFrame(1.2),
                                                  stopped, SleepFrame(0.8)])
    assert any(f is started for f in down) and any(f is stopped for f in down)  # they go on
    names = [c.exemplar.name if c and c.exemplar else None for c in gen.sessions[0].controls]
    first = names.index("listen")
    last = len(names) - 1 - names[::-1].index("listen")
    assert first > 0 and last < len(names) - 1  # quiet before, and again after it stopped
    assert names[first : last + 1] == ["listen"] * (last + 1 - first)
    assert last + 1 - first >= 3  # ~1.2 s of the user talking, at 266.7 ms a step
