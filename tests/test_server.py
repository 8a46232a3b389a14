"""The motion server and RemoteGenerator over real loopback websockets."""

from __future__ import annotations

import json

import anyio
import numpy as np
import pytest
from websockets.asyncio.client import connect

from echoagent import protocol as p
from echoagent.client import MotionClient
from echoagent.constants import SAMPLES_PER_STEP
from echoagent.errors import AuthenticationError, ConfigurationError, GeneratorError
from echoagent.generator.base import Control, Exemplar, GeneratorConfig
from echoagent.generator.remote import RemoteGenerator
from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import NUM_JOINTS
from echoagent.packets import ActionStarted, Packet
from echoagent.server import MotionServer, ServerLimits, check_bind
from echoagent.testing import FakeGenerator, tone

pytestmark = pytest.mark.anyio


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


def _steps(n: int) -> list[np.ndarray]:
    audio = np.concatenate([tone(1.0), np.zeros(SAMPLES_PER_STEP * n, np.float32)])
    return [audio[i * SAMPLES_PER_STEP : (i + 1) * SAMPLES_PER_STEP] for i in range(n)]


def _clip(frames: int = 16) -> MotionClip:
    rot = np.zeros((frames, NUM_JOINTS, 4), np.float32)
    rot[..., 0] = 1.0
    rot[:, 7] = (0.9, 0.0, 0.0, 0.43)
    return MotionClip(np.zeros((frames, 3), np.float32), rot)


async def test_remote_equals_local_for_the_same_seed() -> None:
    local = FakeGenerator()
    async with MotionServer(FakeGenerator(), port=0) as server, RemoteGenerator(server.url) as remote:
        assert remote.info.joint_names == local.info.joint_names
        assert remote.info.blendshape_names == local.info.blendshape_names
        assert remote.info.listens is False  # as the generator behind it says
        ex_l = await local.encode_exemplar("raise_up_left_hand", _clip())
        ex_r = await remote.encode_exemplar("raise_up_left_hand", _clip())
        np.testing.assert_array_equal(ex_l.tokens, ex_r.tokens)
        sl = await local.open(GeneratorConfig(seed=3))
        sr = await remote.open(GeneratorConfig(seed=3))
        for i, audio in enumerate(_steps(8)):
            control = Control(exemplar=ex_r) if 2 <= i < 5 else None
            a, b = await sl.step(audio, control), await sr.step(audio, control)
            np.testing.assert_array_equal(a.rotations, b.rotations)
            np.testing.assert_array_equal(a.root_pos, b.root_pos)
            np.testing.assert_array_equal(a.face, b.face)
        await sl.rollback(3)
        await sr.rollback(3)
        assert sr.steps_done == sl.steps_done == 5
        a, b = await sl.step(_steps(1)[0]), await sr.step(_steps(1)[0])
        np.testing.assert_array_equal(a.rotations, b.rotations)


async def _client_packets(gen: object, config: GeneratorConfig, last_seq: int,
                          action_at: int | None = None) -> list[Packet]:
    """A fast-mode client's packets 0..last_seq for 0.8 s of speech (``action_at``: the
    seq at which it sends an action)."""
    out = []
    async with MotionClient(gen, realtime=False, config=config,  # type: ignore[arg-type]
                            exemplar_loader=lambda ref: _clip()) as client:
        client.push_audio(tone(0.8), response_id="r")
        async for packet in client:
            if packet.seq == action_at:
                await client.send_action("raise_up_right_hand")
            out.append(packet)
            if packet.seq == last_seq:
                break
    return out


def _wire_bytes(packets: list[Packet]) -> list[bytes]:
    return [p.motion.rotations.tobytes() + p.audio.tobytes() for p in packets]


async def test_whole_client_gives_identical_packets_remote_and_local() -> None:
    cfg = GeneratorConfig(seed=5)
    local = _wire_bytes(await _client_packets(FakeGenerator(), cfg, 6, action_at=1))
    async with MotionServer(FakeGenerator(), port=0) as server, RemoteGenerator(server.url) as remote:
        assert _wire_bytes(await _client_packets(remote, cfg, 6, action_at=1)) == local


async def test_token_missing_or_wrong_is_an_authentication_error() -> None:
    async with MotionServer(FakeGenerator(), port=0, token="s3cret") as server:
        with pytest.raises(AuthenticationError, match="no token"):
            await RemoteGenerator(server.url).connect()
        with pytest.raises(AuthenticationError, match="refused"):
            await RemoteGenerator(server.url, token="wrong").connect()
        async with RemoteGenerator(server.url, token="s3cret") as ok:
            s = await ok.open()
            await s.step(np.zeros(SAMPLES_PER_STEP, np.float32))
            assert s.steps_done == 1


async def test_token_from_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ECHOAGENT_TOKEN", "envtoken")
    async with MotionServer(FakeGenerator(), port=0, token="envtoken") as server, RemoteGenerator(server.url) as gen:
        assert gen.info.name == "fake"


def test_non_loopback_bind_needs_a_token() -> None:
    with pytest.raises(ConfigurationError, match="without a token"):
        check_bind("0.0.0.0", None)
    with pytest.raises(ConfigurationError):
        MotionServer(FakeGenerator(), host="192.168.1.20")
    check_bind("0.0.0.0", "tok")
    check_bind("127.0.0.1", None)
    check_bind("::1", None)
    check_bind("localhost", None)


async def test_bad_messages_get_error_frames_and_the_session_lives() -> None:
    limits = ServerLimits(max_message_bytes=64 * 1024)
    async with MotionServer(FakeGenerator(), port=0, limits=limits) as server, RemoteGenerator(server.url) as good_gen:
        good = await good_gen.open(GeneratorConfig(seed=1))
        async with connect(server.url, compression=None, max_size=None) as ws:
            hello = json.loads(await ws.recv())
            assert hello["type"] == "hello" and hello["versions"] == [1]
            assert len(hello["joint_names"]) == NUM_JOINTS
            assert len(hello["blendshape_names"]) == 52

            async def ask(message: str | bytes) -> dict:
                await ws.send(message)
                reply = await ws.recv()
                assert isinstance(reply, str)
                return json.loads(reply)

            assert (await ask("not json"))["code"] == p.BAD_MESSAGE
            assert (await ask('{"type": "dance"}'))["code"] == p.BAD_MESSAGE
            assert (await ask(b"\x00\x01"))["code"] == p.BAD_MESSAGE
            assert (await ask(b"XXXX\x00\x00\x00\x00"))["code"] == p.BAD_MESSAGE
            step = p.encode_step(0, np.zeros(SAMPLES_PER_STEP, np.float32), None)
            assert (await ask(step))["code"] == p.NOT_OPEN
            assert (await ask('{"type":"open","version":99}'))["code"] == p.UNSUPPORTED_VERSION
            assert (await ask('{"type":"open","config":{"bogus":1}}'))["code"] == p.BAD_MESSAGE
            for bad in ('{"temperature": null}', '{"exemplar_guidance": -1}', '{"seed": 1.5}',
                        '{"ik": "yes"}', '{"context_seconds": 0}'):
                err = await ask(json.dumps({"type": "open", "config": json.loads(bad)}))
                assert err["code"] == p.BAD_MESSAGE
                assert json.loads(bad).popitem()[0] in err["message"]  # names the field
            assert (await ask('{"type":"open","version":1}'))["type"] == "opened"
            short = p.encode_step(0, np.zeros(100, np.float32), None)
            assert (await ask(short))["code"] == p.BAD_MESSAGE
            assert (await ask(b"STEP" + b"\x00" * (100 * 1024)))["code"] == p.TOO_LARGE
            assert (await ask('{"type":"rollback","n":5}'))["code"] == p.BAD_ROLLBACK
            # still alive: a good step works on the same connection
            await ws.send(step)
            kind, header, _ = p.decode_binary(await ws.recv())  # type: ignore[arg-type]
            assert kind == p.KIND_MOTION and header["seq"] == 0
        # the other session never noticed
        chunk = await good.step(np.zeros(SAMPLES_PER_STEP, np.float32))
        assert chunk.rotations.shape == (8, NUM_JOINTS, 4)
        assert server.errors_sent >= 10


async def test_rate_limit_and_idle_timeout() -> None:
    limits = ServerLimits(max_steps_per_second=2.0, idle_timeout=0.3)
    async with MotionServer(FakeGenerator(), port=0, limits=limits) as server, connect(server.url, compression=None) as ws:
        await ws.recv()
        await ws.send('{"type":"open"}')
        await ws.recv()
        codes = []
        for seq in range(4):
            await ws.send(p.encode_step(seq, np.zeros(SAMPLES_PER_STEP, np.float32), None))
            reply = await ws.recv()
            codes.append(json.loads(reply)["code"] if isinstance(reply, str) else "ok")
        assert codes[:2] == ["ok", "ok"] and p.RATE_LIMITED in codes[2:]
        msg = json.loads(await ws.recv())  # nothing sent: the idle timeout fires
        assert msg["code"] == p.IDLE_TIMEOUT


async def test_idle_connections_are_turned_away_at_the_limit_and_timed_out() -> None:
    """Websockets that never speak hold a session slot only until the idle timeout; the
    ones over ``max_sessions`` get ``too_many_sessions`` and a close (1013), and a
    well-behaved client gets a slot again once the idle ones are gone."""
    from websockets.exceptions import ConnectionClosed

    limits = ServerLimits(max_sessions=3, idle_timeout=1.0)
    async with MotionServer(FakeGenerator(), port=0, limits=limits) as server:
        idle = [await connect(server.url, compression=None) for _ in range(3)]
        for ws in idle:
            assert json.loads(await ws.recv())["type"] == "hello"
        assert server.sessions == 3
        async with connect(server.url, compression=None) as extra:
            assert json.loads(await extra.recv())["code"] == p.TOO_MANY_SESSIONS
            with pytest.raises(ConnectionClosed) as closed:
                await extra.recv()
            assert closed.value.rcvd is not None and closed.value.rcvd.code == 1013
        for ws in idle:  # each one: idle_timeout, then a close
            assert json.loads(await ws.recv())["code"] == p.IDLE_TIMEOUT
            with pytest.raises(ConnectionClosed):
                await ws.recv()
        with anyio.fail_after(10):  # the handlers finish just after the close
            while server.sessions:
                await anyio.sleep(0.01)
        async with RemoteGenerator(server.url) as remote:
            session = await remote.open()
            assert (await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))).rotations.shape[0] == 8
            await session.close()


async def test_client_reconnects_after_server_restart() -> None:
    server = MotionServer(FakeGenerator(), port=0)
    await server.start()
    port = server.port
    gen = RemoteGenerator(server.url, reconnect_backoff=0.05)
    session = await gen.open()
    await session.step(tone(SAMPLES_PER_STEP / 24000))
    await server.shutdown()
    restarted = MotionServer(FakeGenerator(), port=port)
    await restarted.start()
    try:
        chunk = await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))
        assert chunk.rotations.shape == (8, NUM_JOINTS, 4)
        assert session.reconnects == 1 and session.steps_done == 2
        # the fresh server session can only roll back what it has seen
        await session.rollback(2)
        assert session.steps_done == 0
    finally:
        await gen.aclose()
        await restarted.shutdown()


async def test_unreachable_server_is_a_generator_error() -> None:
    server = MotionServer(FakeGenerator(), port=0)
    await server.start()
    gen = RemoteGenerator(server.url, reconnect_attempts=2, reconnect_backoff=0.01)
    session = await gen.open()
    await server.shutdown()
    with pytest.raises(GeneratorError, match="unreachable"):
        await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))
    await gen.aclose()


def _reference_model(shipped: bool):  # type: ignore[no-untyped-def]
    from echoagent.errors import WeightsError
    from echoagent.generator.local import LocalGenerator

    if not shipped:
        return LocalGenerator.random_init("tiny", seed=0)
    gen = LocalGenerator()
    try:
        gen.load()
    except WeightsError as err:
        pytest.skip(f"the shipped reference weights are not built yet: {err}")
    return gen


async def test_what_the_fuzzer_found_is_refused_not_an_internal_error() -> None:
    """Found by benchmarks/bench_fuzz.py: each was an ``internal`` error (or quietly
    accepted) before; now a protocol error, and the real model's session lives on."""
    async with MotionServer(_reference_model(shipped=False), port=0) as server, \
            connect(server.url, compression=None, max_size=None) as ws:
        await ws.recv()

        async def ask(message: str | bytes) -> dict:
            await ws.send(message)
            reply = await ws.recv()
            assert isinstance(reply, str), "a motion frame for a bad request"
            return json.loads(reply)

        for version in ("1.0", "true", '"1"'):
            assert (await ask(f'{{"type":"open","version":{version}}}'))["code"] == p.UNSUPPORTED_VERSION
        for config in ('{"seed": 100000000000000000000}', '{"seed": -1}',
                       '{"max_rollback_steps": 1000000000}'):
            err = await ask(json.dumps({"type": "open", "config": json.loads(config)}))
            assert err["code"] == p.BAD_MESSAGE and json.loads(config).popitem()[0] in err["message"]
        assert (await ask('{"type":"open"}'))["type"] == "opened"
        assert (await ask('{"type":"rollback","n":true}'))["code"] == p.BAD_ROLLBACK
        audio = np.zeros(SAMPLES_PER_STEP, np.float32)

        def step(control: object) -> bytes:
            return p.encode_binary(p.KIND_STEP, {"seq": 3, "control": control}, audio)

        for control in ({"reset": "yes"}, {"exemplar": {"name": "a", "tokens": [[1e30, 1, 1]]}},
                        {"exemplar": {"name": "a", "tokens": [[-5, 1, 1]]}},
                        {"exemplar": {"name": "a", "tokens": [[]]}}):
            assert (await ask(step(control)))["code"] == p.BAD_MESSAGE, control
        err = await ask(step({"exemplar": {"name": "a", "tokens": [[99999, 1, 1]]}}))
        assert err["code"] == p.GENERATOR_ERROR and "exemplar codes" in err["message"]
        await ws.send(step(None))
        kind, header, _ = p.decode_binary(await ws.recv())  # type: ignore[arg-type]
        assert kind == p.KIND_MOTION and header["seq"] == 3


async def test_reference_model_remote_equals_local() -> None:
    """The real model architecture (random init, same seed) served over the wire."""
    local = _reference_model(shipped=False)
    async with MotionServer(_reference_model(shipped=False), port=0) as server, RemoteGenerator(server.url) as remote:
        ex_l = await local.encode_exemplar("thinking", _clip(32))
        ex_r = await remote.encode_exemplar("thinking", _clip(32))
        np.testing.assert_array_equal(ex_l.tokens, ex_r.tokens)
        sl = await local.open(GeneratorConfig(seed=7))
        sr = await remote.open(GeneratorConfig(seed=7))
        for i, audio in enumerate(_steps(4)):
            control = Control(exemplar=ex_l) if i >= 2 else None
            a, b = await sl.step(audio, control), await sr.step(audio, control)
            np.testing.assert_array_equal(a.rotations, b.rotations)
            np.testing.assert_array_equal(a.face, b.face)
        await sl.rollback(1)
        await sr.rollback(1)
        a, b = await sl.step(_steps(1)[0]), await sr.step(_steps(1)[0])
        np.testing.assert_array_equal(a.rotations, b.rotations)
    await local.aclose()


async def test_session_with_the_shipped_reference_model() -> None:
    from echoagent.events import AgentAudio, ToolCall, TurnEnded
    from echoagent.session import AvatarSession
    from echoagent.testing import FakeVoiceAgent

    gen = _reference_model(shipped=True)
    agent = FakeVoiceAgent([
        AgentAudio(tone(1.0), response_id="r1"),
        ToolCall("c1", "send_action", {"action": "raise_up_right_hand"}),
        AgentAudio(tone(0.5), response_id="r1"),
        TurnEnded("r1"),
    ])
    async with AvatarSession(agent, gen, realtime=False, tail_seconds=0.5) as s:
        packets = [p async for p in s]
    assert [p.seq for p in packets] == list(range(len(packets)))
    assert agent.tool_results and agent.tool_results[0][1]
    assert any(isinstance(e, ActionStarted) for p in packets for e in p.events)


def test_cli_serve_refuses_public_bind_without_token() -> None:
    import subprocess
    import sys

    out = subprocess.run(
        [sys.executable, "-m", "echoagent.cli", "serve", "--host", "0.0.0.0", "--generator", "fake"],
        capture_output=True, text=True, env={"PATH": "/usr/bin:/bin"}, timeout=60,
    )
    assert out.returncode == 2
    assert "without a token" in out.stderr and "Traceback" not in out.stderr


async def test_cli_serve_runs_and_shuts_down_on_sigterm() -> None:
    import signal
    import subprocess
    import sys

    import anyio

    proc = subprocess.Popen(
        [sys.executable, "-m", "echoagent.cli", "serve", "--port", "0", "--generator", "fake",
         "--token", "t0k"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    try:
        assert proc.stdout is not None
        line = await anyio.to_thread.run_sync(proc.stdout.readline)
        url = line.split(" on ")[1].split(" ")[0]
        async with RemoteGenerator(url, token="t0k") as gen:
            s = await gen.open()
            chunk = await s.step(np.zeros(SAMPLES_PER_STEP, np.float32))
            assert chunk.face.shape == (8, 52)
        with pytest.raises(AuthenticationError):
            await RemoteGenerator(url, token="nope").connect()
        proc.send_signal(signal.SIGTERM)
        rc = await anyio.to_thread.run_sync(lambda: proc.wait(timeout=30))
        assert rc == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        for stream in (proc.stdout, proc.stderr):
            if stream is not None:
                stream.close()


async def test_graceful_shutdown_finishes_the_in_flight_step() -> None:
    import anyio

    server = MotionServer(FakeGenerator(compute_seconds=0.3), port=0)
    await server.start()
    gen = RemoteGenerator(server.url, reconnect_attempts=1, reconnect_backoff=0.01)
    session = await gen.open()
    got = {}

    async def stepper() -> None:
        got["chunk"] = await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))

    async with anyio.create_task_group() as tg:
        tg.start_soon(stepper)
        await anyio.sleep(0.1)  # the step is running on the server
        await server.shutdown()
    assert got["chunk"].rotations.shape == (8, NUM_JOINTS, 4)
    assert server.steps_served == 1
    await gen.aclose()


async def test_motion_client_streams_through_a_server_restart() -> None:
    server = MotionServer(FakeGenerator(), port=0)
    await server.start()
    port = server.port
    restarted: list[MotionServer] = []
    gen = RemoteGenerator(server.url, reconnect_backoff=0.05)
    seqs = []
    async with MotionClient(gen, realtime=False, exemplar_loader=lambda ref: _clip()) as client:
        client.push_audio(tone(1.0))
        async for packet in client:
            seqs.append(packet.seq)
            if packet.seq == 3:
                await server.shutdown()
                new = MotionServer(FakeGenerator(), port=port)
                await new.start()
                restarted.append(new)
            if packet.seq == 9:
                break
        sessions = gen._sessions
        assert sessions[0].reconnects == 1
        assert client.stats.generator_errors == 0
    assert seqs == list(range(10))
    await gen.aclose()
    await restarted[0].shutdown()


async def test_a_long_running_fake_server_keeps_nothing_of_closed_sessions() -> None:
    """`echoagent serve --generator fake` runs for hours (the soak): the fake it serves must
    not keep a session, a step's control or an exemplar name once the session is gone."""
    import gc
    import weakref

    gen = FakeGenerator(record=False)
    opened: list[weakref.ref[object]] = []
    real_open = gen.open

    async def open_and_watch(config: GeneratorConfig | None = None) -> object:
        session = await real_open(config)
        opened.append(weakref.ref(session))
        return session

    gen.open = open_and_watch  # type: ignore[method-assign]
    async with MotionServer(gen, port=0) as server:
        for _ in range(3):
            async with RemoteGenerator(server.url) as remote:
                ex = await remote.encode_exemplar("raise_up_left_hand", _clip())
                session = await remote.open(GeneratorConfig(seed=1))
                for audio in _steps(6):
                    await session.step(audio, Control(exemplar=ex))
                await session.rollback(2)  # rollback still works without the record
                assert session.steps_done == 4
                await session.close()
        with anyio.fail_after(5):
            while server.sessions:
                await anyio.sleep(0.01)
    gc.collect()
    assert len(opened) == 3
    assert [ref() for ref in opened] == [None, None, None]
    assert gen.sessions == [] and gen.exemplars_encoded == []


async def test_a_recording_fake_keeps_what_tests_inspect() -> None:
    gen = FakeGenerator()
    session = await gen.open(GeneratorConfig())
    for i, audio in enumerate(_steps(4)):
        await session.step(audio, Control(reset=True) if i == 1 else None)
    await session.rollback(1)
    assert gen.sessions == [session]
    assert [c is not None and c.reset for c in session.controls] == [False, True, False]


async def test_a_long_lived_remote_generator_keeps_only_its_open_sessions() -> None:
    """An operator's process keeps one RemoteGenerator for many user sessions over a day:
    a closed session must not stay referenced by it."""
    import gc
    import weakref

    async with MotionServer(FakeGenerator(record=False), port=0) as server, \
            RemoteGenerator(server.url) as remote:
        refs = []
        for _ in range(3):
            session = await remote.open(GeneratorConfig())
            await session.step(_steps(1)[0])
            await session.close()
            refs.append(weakref.ref(session))
            del session
        still_open = await remote.open(GeneratorConfig())
        gc.collect()
        assert [r() for r in refs] == [None, None, None]
        assert remote._sessions == [still_open]
    assert still_open._closed  # closed by the generator's aclose


async def test_four_frame_sessions_over_the_server_equal_local_ones() -> None:
    """The session's step size travels in its config: the server steps 3200-sample audio
    into 4-frame motion, refuses an 8-frame step for that session with the reason, and a
    remote client's packets equal a local client's."""
    cfg = GeneratorConfig(seed=5, step_frames=4)
    local = await _client_packets(FakeGenerator(), cfg, 8)
    assert all(p.motion.num_frames == 4 and p.audio.size == 3200 for p in local)
    async with MotionServer(FakeGenerator(), port=0) as server, RemoteGenerator(server.url) as remote:
        assert _wire_bytes(await _client_packets(remote, cfg, 8)) == _wire_bytes(local)
        async with connect(server.url, compression=None) as ws:
            await ws.recv()  # hello
            await ws.send(p.encode_json({"type": "open", "version": 1,
                                         "config": p.config_to_json(cfg)}))
            assert json.loads(await ws.recv())["type"] == "opened"
            await ws.send(p.encode_step(0, np.zeros(6400, np.float32), None))
            err = json.loads(await ws.recv())
            assert err["code"] == p.BAD_MESSAGE and "expected 3200" in err["message"]
            await ws.send(p.encode_step(0, np.zeros(3200, np.float32), None))
            kind, header, payload = p.decode_binary(await ws.recv())
            assert kind == p.KIND_MOTION
            assert p.decode_motion(header, payload, 52, 52, frames=4).num_frames == 4


async def test_the_hello_says_whether_the_generator_listens() -> None:
    from echoagent.protocol import hello, info_from_hello

    async with MotionServer(FakeGenerator(listens=True), port=0) as server, \
            RemoteGenerator(server.url) as remote:
        assert remote.info.listens is True
    older = hello(FakeGenerator().info, "0.1.0", {})
    del older["generator"]["listens"]  # a server from before the field
    assert info_from_hello(older).listens is False


async def test_a_step_control_carries_its_guidance_to_the_generator() -> None:
    from echoagent.errors import RemoteProtocolError
    from echoagent.protocol import control_from_json, control_to_json

    ex = Exemplar("listen", np.zeros((4, 3), np.int64))
    assert "guidance" not in control_to_json(Control(exemplar=ex))  # what older servers read
    back = control_from_json(control_to_json(Control(exemplar=ex, guidance=1.0)))
    assert back is not None and back.guidance == 1.0 and back.exemplar is not None
    for bad in (-1, "high", True):
        with pytest.raises(RemoteProtocolError, match="guidance"):
            control_from_json({"exemplar": None, "guidance": bad})
    gen = FakeGenerator()
    async with MotionServer(gen, port=0) as server, RemoteGenerator(server.url) as remote:
        s = await remote.open()
        await s.step(np.zeros(SAMPLES_PER_STEP, np.float32), Control(exemplar=ex, guidance=1.0))
        await s.step(np.zeros(SAMPLES_PER_STEP, np.float32), Control(exemplar=ex))
    got = gen.sessions[0].controls
    assert got[0] is not None and got[0].guidance == 1.0
    assert got[1] is not None and got[1].guidance is None


def test_a_config_travels_as_its_changed_fields_and_comes_back_whole() -> None:
    """A client sends only the fields that differ from their defaults, so a config that
    leaves a newer field (`quiet_temperature`, ...) alone opens on a server from before
    that field existed, which refuses unknown fields."""
    cfg = GeneratorConfig(seed=5, temperature=0.7, step_frames=4)
    wire = p.config_to_json(cfg)
    assert wire == {"seed": 5, "temperature": 0.7, "step_frames": 4}
    assert p.config_from_json(wire) == cfg
    assert p.config_to_json(GeneratorConfig()) == {}
    assert p.config_from_json({}) == GeneratorConfig()
    calm = GeneratorConfig(quiet_temperature=0.5)
    assert p.config_from_json(json.loads(json.dumps(p.config_to_json(calm)))) == calm
    with pytest.raises(p.RemoteProtocolError, match="unknown config fields: quiet"):
        p.config_from_json({"quiet": 1})
