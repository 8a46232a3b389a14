"""The renderer stream: every message of a real simulated run validates, decodes back to
the motion our FK gives, and bad messages get clear errors."""

from __future__ import annotations

import base64
import json
import struct
from typing import Any

import anyio
import numpy as np
import pytest

import echoagent.sinks.recorder as recorder_module
from echoagent.avatar.axes import convert_positions, convert_quaternions
from echoagent.avatar.stream import (
    AvatarStreamSink,
    StreamEncoder,
    StreamFormatError,
    StreamPacket,
    decode_message,
    hello_message,
    packet_frame,
    packet_message,
    stream_schema,
    validate_message,
    wxyz_to_xyzw,
)
from echoagent.constants import FRAMES_PER_STEP, SAMPLES_PER_STEP
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.skeleton import JOINT_NAMES, NUM_JOINTS, OFFSETS, PARENTS, Skeleton
from echoagent.packets import ActionStarted, AnyPacketEvent, LateStep, Packet
from echoagent.sim import ScriptLine, SimulationOptions, run_simulation
from echoagent.testing import FakeGenerator


class _Streams:
    """Both encodings of one session, message by message, as a renderer would get them."""

    def __init__(self) -> None:
        self.messages: dict[str, list[str | bytes]] = {"json": [], "binary": []}
        self.sinks = [AvatarStreamSink(self._sender(k), k) for k in ("json", "binary")]  # type: ignore[arg-type]
        self.packets: list[Packet] = []  # what was finally played

    def _sender(self, kind: str) -> Any:
        async def send(message: str | bytes) -> None:
            self.messages[kind].append(message)

        return send


@pytest.fixture(scope="module")
def simulated_run(tmp_path_factory) -> _Streams:
    """A real `run_simulation` (the reference model, a gesture, a barge-in) whose
    recorder also feeds two stream sinks."""
    streams = _Streams()
    original = recorder_module.Recorder

    class TeeRecorder(original):  # type: ignore[misc, valid-type]
        async def on_packet(self, packet: Packet) -> None:
            await super().on_packet(packet)
            for sink in streams.sinks:
                await sink.on_packet(packet)

        async def on_flush(self, from_seq: int) -> None:
            await super().on_flush(from_seq)
            for sink in streams.sinks:
                await sink.on_flush(from_seq)

        async def close(self) -> None:
            streams.packets = self.played_packets()
            await super().close()
            for sink in streams.sinks:
                await sink.close()

    mp = pytest.MonkeyPatch()
    mp.setattr(recorder_module, "Recorder", TeeRecorder)
    try:
        script = [ScriptLine("Hello! Please wave at me.", after=0.2),
                  ScriptLine("Tell me a long story please.", after=0.5),
                  ScriptLine("Sorry, stop!", barge_in=1.2)]
        options = SimulationOptions(script=script, generator="local", seed=1, tail_seconds=0.5,
                                    out=tmp_path_factory.mktemp("rec"))
        result = anyio.run(lambda: run_simulation(options))
    finally:
        mp.undo()
    assert not result.fallback, "the reference model's weights are missing"
    assert result.interruptions == 1
    return streams


def _kinds(messages: list[str | bytes]) -> list[str]:
    return [validate_message(m)["type"] for m in messages]


@pytest.mark.slow
@pytest.mark.parametrize("encoding", ["json", "binary"])
def test_every_message_of_a_simulated_run_validates(simulated_run: _Streams, encoding: str) -> None:
    messages = simulated_run.messages[encoding]
    kinds = _kinds(messages)  # validate_message raises on the first invalid one
    assert kinds[0] == "hello" and kinds[-1] == "end"
    assert kinds.count("hello") == 1 and kinds.count("flush") >= 1
    assert kinds.count("packet") >= len(simulated_run.packets)
    hello = json.loads(messages[0])
    assert hello["encoding"] == encoding
    packet_types = {type(m) for m, k in zip(messages, kinds, strict=True) if k == "packet"}
    assert packet_types == ({bytes} if encoding == "binary" else {str})
    events = [e["kind"] for m in messages if isinstance(d := decode_message(m), StreamPacket)
              for e in d.events]
    assert {"user_transcript", "agent_transcript", "tool_call", "flush"} <= set(events)


def _played(messages: list[str | bytes]) -> list[StreamPacket]:
    """Apply the stream as a renderer does: flushes drop packets from their seq on."""
    kept: dict[int, StreamPacket] = {}
    for m in messages:
        d = decode_message(m)
        if isinstance(d, StreamPacket):
            kept[d.seq] = d
        elif d["type"] == "flush":
            kept = {s: p for s, p in kept.items() if s < d["from_seq"]}
    return [kept[s] for s in sorted(kept)]


@pytest.mark.slow
@pytest.mark.parametrize(("encoding", "tol_m"), [("json", 2e-4), ("binary", 2e-4)])
def test_streamed_rotations_reproduce_our_fk(simulated_run: _Streams, encoding: str, tol_m: float) -> None:
    played = _played(simulated_run.messages[encoding])
    truth = simulated_run.packets
    assert [p.seq for p in played] == [p.seq for p in truth]
    got_root = np.concatenate([p.root_pos for p in played])
    got_rot = np.concatenate([p.rotations for p in played])
    want_root = np.concatenate([p.motion.root_pos for p in truth]).astype(np.float64)
    want_rot = np.concatenate([p.motion.rotations for p in truth]).astype(np.float64)
    assert np.ptp(want_rot, axis=0).max() > 0.3, "the motion should move"
    err = np.linalg.norm(forward_kinematics(got_root, got_rot) - forward_kinematics(want_root, want_rot), axis=-1)
    assert err.max() < tol_m, f"max joint error {err.max() * 1000:.3f} mm"
    got_face = np.concatenate([p.face for p in played])
    want_face = np.concatenate([p.motion.face for p in truth])
    np.testing.assert_allclose(got_face, want_face, atol=6e-4)
    got_audio = np.concatenate([p.audio for p in played])
    want_audio = np.concatenate([p.audio for p in truth])
    np.testing.assert_allclose(got_audio, want_audio, atol=1.0 / 32767)


def _packet(seq: int = 0, events: tuple[AnyPacketEvent, ...] = ()) -> Packet:
    gen = FakeGenerator()

    async def one() -> Any:
        session = await gen.open()
        return await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))

    chunk = anyio.run(one)
    audio = np.linspace(-1.2, 1.2, SAMPLES_PER_STEP).astype(np.float32)  # clipped on encode
    return Packet(seq, seq * SAMPLES_PER_STEP / 24000, audio, chunk, events)


def test_hello_describes_the_skeleton_and_the_face() -> None:
    hello = hello_message("json", actions=["wave"])
    validate_message(hello)
    sk = hello["skeleton"]
    assert sk["joints"] == list(JOINT_NAMES) and sk["parents"] == list(PARENTS)
    np.testing.assert_allclose(sk["offsets"], OFFSETS, atol=1e-9)
    assert hello["blendshapes"] == list(ARKIT_BLENDSHAPES)
    assert (hello["fps"], hello["frames_per_packet"], hello["samples_per_packet"]) == (30, 8, 6400)


def test_the_hello_says_the_step_size_of_the_packets() -> None:
    """A 4-frame session's stream: the hello (sent with the first packet) says 4 frames and
    3200 samples per packet."""
    from echoagent.avatar.stream import AvatarStreamSink
    from echoagent.generator.base import MotionChunk
    from echoagent.packets import Packet

    sent: list[str | bytes] = []

    async def send(m: str | bytes) -> None:
        sent.append(m)

    rot = np.zeros((4, len(JOINT_NAMES), 4), np.float32)
    rot[..., 0] = 1.0
    chunk = MotionChunk(np.zeros((4, 3), np.float32), rot, np.zeros((4, 52), np.float32))
    sink = AvatarStreamSink(send)
    anyio.run(sink.on_packet, Packet(0, 0.0, np.zeros(3200, np.float32), chunk))
    hello = json.loads(sent[0])
    validate_message(hello)
    assert (hello["frames_per_packet"], hello["samples_per_packet"]) == (4, 3200)
    assert json.loads(sent[1])["frames"] == 4


def test_packet_layout_and_quaternion_order() -> None:
    ev = (ActionStarted(action="wave", action_kind="gesture", seq=3, until_seq=40),
          LateStep(seq=3, late_ms=float("nan")))
    p = _packet(3, ev)
    msg = packet_message(p)
    validate_message(msg)
    np.testing.assert_allclose(msg["rot"], wxyz_to_xyzw(p.motion.rotations), atol=5e-6)
    q = np.asarray(msg["rot"])[0, JOINT_NAMES.index("leftUpperArm")]
    w, x, y, z = p.motion.rotations[0, JOINT_NAMES.index("leftUpperArm")]
    np.testing.assert_allclose(q, [x, y, z, w], atol=5e-6)  # w last
    assert msg["events"] == [
        {"kind": "action_started", "text": "action started: wave",
         "data": {"action": "wave", "action_kind": "gesture", "seq": 3, "until_seq": 40}},
        {"kind": "late_step", "text": "late step 3: nan ms",
         "data": {"seq": 3, "late_ms": None}},  # non-finite floats are not JSON
    ]
    pcm = np.frombuffer(base64.b64decode(msg["audio"]), "<i2")
    assert pcm.min() == -32767 and pcm.max() == 32767 and pcm.size == SAMPLES_PER_STEP
    frame = packet_frame(p)
    (n,) = struct.unpack_from("<I", frame)
    body = len(frame) - 4 - n - (-(4 + n) % 4)
    assert body == FRAMES_PER_STEP * (3 * 4 + NUM_JOINTS * 8 + 52 * 2) + SAMPLES_PER_STEP * 2
    a, b = decode_message(frame), decode_message(json.dumps(msg))
    assert isinstance(a, StreamPacket) and isinstance(b, StreamPacket)
    assert (a.seq, a.pts, a.events) == (b.seq, b.pts, b.events) == (3, msg["pts"], msg["events"])
    np.testing.assert_allclose(a.rotations_xyzw, b.rotations_xyzw, atol=3e-5)
    np.testing.assert_array_equal(a.audio, b.audio)


@pytest.mark.parametrize(("mutate", "match"), [
    (lambda m: m.update(v=2), "v"),
    (lambda m: m["face"][0].__setitem__(5, 1.5), "face/0/5"),
    (lambda m: m["rot"][1][2].pop(), "rot/1/2"),
    (lambda m: m.pop("seq"), "seq"),
    (lambda m: m.update(extra=1), "extra"),
    (lambda m: m.update(type="paket"), "type"),
])
def test_bad_json_messages_name_the_problem(mutate: Any, match: str) -> None:
    msg = packet_message(_packet())
    mutate(msg)
    with pytest.raises(StreamFormatError, match=match):
        validate_message(json.dumps(msg))


def test_bad_binary_frames_and_text_are_refused() -> None:
    frame = packet_frame(_packet())
    with pytest.raises(StreamFormatError, match="body has"):
        validate_message(frame[:-2])  # truncated
    with pytest.raises(StreamFormatError, match="too short"):
        validate_message(b"\x01")
    with pytest.raises(StreamFormatError, match="header has"):
        validate_message(struct.pack("<I", 10_000) + frame[4:100])
    with pytest.raises(StreamFormatError, match="not JSON"):
        validate_message("{nope")
    with pytest.raises(StreamFormatError, match="JSON object"):
        validate_message("[1, 2]")
    msg = packet_message(_packet())
    msg["samples"] = 10
    with pytest.raises(StreamFormatError, match="audio samples"):
        decode_message(json.dumps(msg))


def test_encoder_and_sink_speak_the_schema() -> None:
    sent: list[str | bytes] = []

    async def send(m: str | bytes) -> None:
        sent.append(m)

    p0, p1 = _packet(0), _packet(1)

    async def run() -> None:
        sink = AvatarStreamSink(send, "binary", actions=["wave"])
        await sink.on_packet(p0)
        await sink.on_packet(p1)
        await sink.on_flush(1)
        await sink.close()
        await sink.close()

    anyio.run(run)
    assert _kinds(sent) == ["hello", "packet", "packet", "flush", "end"]
    assert json.loads(sent[-1])["last_seq"] == 0
    enc = StreamEncoder("json")
    assert [validate_message(m)["type"] for m in (enc.reset(), enc.result(True, "ok"))] == ["reset", "result"]
    with pytest.raises(ValueError, match="encoding"):
        StreamEncoder("xml")  # type: ignore[arg-type]


def test_schema_is_valid_draft_2020_12() -> None:
    from jsonschema import Draft202012Validator

    Draft202012Validator.check_schema(stream_schema())


@pytest.mark.parametrize("engine", ["three", "unity", "unreal"])
def test_axis_conversions_commute_with_fk(engine: str) -> None:
    """FK in the engine's axes, from converted offsets and converted local rotations,
    lands on the converted joint positions: the quaternion formula is right."""
    rng = np.random.default_rng(4)
    q = rng.normal(size=(5, NUM_JOINTS, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    root = rng.normal(size=(5, 3))
    world = forward_kinematics(root, q)
    sk = Skeleton(JOINT_NAMES, PARENTS, convert_positions(OFFSETS, engine))  # type: ignore[arg-type]
    q_engine = convert_quaternions(wxyz_to_xyzw(q), engine)  # type: ignore[arg-type]
    q_engine_wxyz = np.concatenate([q_engine[..., 3:], q_engine[..., :3]], axis=-1)
    got = forward_kinematics(convert_positions(root, engine), q_engine_wxyz, sk)  # type: ignore[arg-type]
    np.testing.assert_allclose(got, convert_positions(world, engine), atol=1e-9)  # type: ignore[arg-type]
    if engine == "unity":  # the documented closed forms
        np.testing.assert_allclose(convert_quaternions([[0.1, 0.2, 0.3, 0.9]], "unity"), [[0.1, -0.2, -0.3, 0.9]])
        np.testing.assert_allclose(convert_positions([[1, 2, 3]], "unity"), [[-1, 2, 3]])
    if engine == "unreal":
        np.testing.assert_allclose(convert_quaternions([[0.1, 0.2, 0.3, 0.9]], "unreal"), [[-0.3, 0.1, -0.2, 0.9]])
        np.testing.assert_allclose(convert_positions([[1, 2, 3]], "unreal"), [[300, -100, 200]])
    with pytest.raises(ValueError, match="unknown engine"):
        convert_positions(root, "godot")  # type: ignore[arg-type]
