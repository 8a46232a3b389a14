"""The motion server on Ray Serve (``echoagent.serve_ray``), on a local Ray instance.

One Ray instance (2 CPUs) and one Serve instance for the module, with two applications:
``/`` runs one replica of the shipped model with a token, ``/fake`` two replicas of the
fake generator (cheap processes for the fault and capacity tests). Starting it takes about
20 s on the 2-core build machine; the whole file one to two minutes. Marked ``ray``: CI runs it
(the test extra installs ``ray[serve]``).
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import anyio
import numpy as np
import pytest

ray = pytest.importorskip("ray", reason="needs the ray extra: pip install 'echoagent[ray]'")
serve = pytest.importorskip("ray.serve")

from websockets.asyncio.client import connect  # noqa: E402

from echoagent import protocol as p  # noqa: E402
from echoagent.client import MotionClient  # noqa: E402
from echoagent.constants import SAMPLES_PER_STEP  # noqa: E402
from echoagent.errors import AuthenticationError, ConfigurationError  # noqa: E402
from echoagent.generator.base import GeneratorConfig  # noqa: E402
from echoagent.generator.local import LocalGenerator  # noqa: E402
from echoagent.generator.remote import RemoteGenerator, RemoteGeneratorSession  # noqa: E402
from echoagent.motion.clip import MotionClip  # noqa: E402
from echoagent.motion.skeleton import NUM_JOINTS  # noqa: E402
from echoagent.packets import ActionStarted  # noqa: E402
from echoagent.serve_ray import (  # noqa: E402
    DEPLOYMENT_NAME,
    REPLICA_HEADER,
    RayServeConfig,
    deployment_options,
    motion_app,
    origin_refusal,
    parse_autoscale,
)
from echoagent.testing import tone  # noqa: E402

pytestmark = [pytest.mark.ray, pytest.mark.anyio]
TOKEN = "ray-s3cret"
FAKE_SESSIONS = 3  # connections per fake replica


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


# Ports a local Ray instance binds itself by default (GCS, dashboard and its agent,
# client server, metrics export, Serve's own HTTP): a free port picked before Ray starts
# must not be one of them, or Ray takes it first (seen: the dashboard agent on 52365).
_RAY_DEFAULT_PORTS = {6379, 8000, 8076, 8265, 10001, 44217, 44227, 52365}


def _free_port() -> int:
    while True:
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = int(s.getsockname()[1])
        if port not in _RAY_DEFAULT_PORTS:
            return port


@pytest.fixture(scope="module")
def cluster() -> Iterator[dict[str, str]]:
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False,
             configure_logging=False)
    try:
        port = _free_port()
        serve.start(http_options={"host": "127.0.0.1", "port": port})
        serve.run(motion_app(RayServeConfig(host="127.0.0.1", token=TOKEN, replicas=1)),
                  name="local", route_prefix="/")
        serve.run(motion_app(RayServeConfig(generator="fake", host="127.0.0.1", replicas=2,
                                            sessions=FAKE_SESSIONS, waiting=1, num_cpus=0.5)),
                  name="fake", route_prefix="/fake")
        yield {"local": f"ws://127.0.0.1:{port}/", "fake": f"ws://127.0.0.1:{port}/fake/"}
    finally:
        serve.shutdown()
        ray.shutdown()


def _steps(n: int) -> list[np.ndarray]:
    audio = np.concatenate([tone(1.0), np.zeros(SAMPLES_PER_STEP * n, np.float32)])
    return [audio[i * SAMPLES_PER_STEP : (i + 1) * SAMPLES_PER_STEP] for i in range(n)]


def _clip(frames: int = 16) -> MotionClip:
    rot = np.zeros((frames, NUM_JOINTS, 4), np.float32)
    rot[..., 0] = 1.0
    rot[:, 7] = (0.9, 0.0, 0.0, 0.43)
    return MotionClip(np.zeros((frames, 3), np.float32), rot)


def _replica_of(session: RemoteGeneratorSession) -> str:
    assert session._channel is not None
    response = session._channel.ws.response
    assert response is not None
    return str(response.headers[REPLICA_HEADER])


def _replica_actors(app: str) -> dict[str, Any]:
    """replica id -> actor handle of the app's live replicas."""
    out = {}
    for entry in ray.util.list_named_actors(all_namespaces=True):
        prefix = f"SERVE_REPLICA::{app}#{DEPLOYMENT_NAME}#"
        if entry["name"].startswith(prefix):
            out[entry["name"][len(prefix):]] = ray.get_actor(entry["name"],
                                                            namespace=entry["namespace"])
    return out


def _kill_process_of(app: str, replica_id: str) -> int:
    actor = _replica_actors(app)[replica_id]
    pid = int(ray.get(actor.__ray_call__.remote(lambda _self: os.getpid())))
    os.kill(pid, signal.SIGKILL)
    return pid


def _wait_for_idle_replicas(app: str, n: int, timeout: float = 120.0) -> None:
    """Until the app has ``n`` running replicas and none holds a connection (earlier
    tests' connections are closed)."""
    deadline = time.monotonic() + timeout
    while True:
        actors = _replica_actors(app)
        ongoing = [ray.get(a.get_num_ongoing_requests.remote()) for a in actors.values()]
        if _running_replicas(app) == n and len(actors) == n and not any(ongoing):
            return
        assert time.monotonic() < deadline, f"replicas of {app}: {ongoing}"
        time.sleep(0.5)


def _running_replicas(app: str) -> int:
    status = serve.status().applications[app].deployments[DEPLOYMENT_NAME]
    return int(status.replica_states.get("RUNNING", 0))


# --- the application and its configuration (no Ray instance needed) ------------------


def test_the_config_maps_onto_serve_options() -> None:
    fixed = deployment_options(RayServeConfig(sessions=6, waiting=2, replicas=3, num_gpus=0.5))
    assert fixed["max_ongoing_requests"] == 6 and fixed["max_queued_requests"] == 2
    assert fixed["num_replicas"] == 3 and "autoscaling_config" not in fixed
    assert fixed["ray_actor_options"] == {"num_cpus": 1.0, "num_gpus": 0.5}
    assert RayServeConfig(num_gpus=0.5).resolved_device == "cuda"
    assert RayServeConfig().resolved_device == "cpu"
    scaled = deployment_options(RayServeConfig(sessions=8, autoscale=parse_autoscale("1:4")))
    assert "num_replicas" not in scaled
    assert scaled["autoscaling_config"]["min_replicas"] == 1
    assert scaled["autoscaling_config"]["max_replicas"] == 4
    assert scaled["autoscaling_config"]["target_ongoing_requests"] == 6.0
    assert RayServeConfig.from_args({"autoscale": [0, 2]}).autoscale == (0, 2)


def test_bad_configs_and_an_exposed_app_without_a_token_are_refused(
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("ECHOAGENT_TOKEN", raising=False)
    with pytest.raises(ConfigurationError, match="without a token"):
        motion_app(RayServeConfig(host="0.0.0.0"))
    with pytest.raises(ConfigurationError, match="unknown echoagent Serve args: replica\\b"):
        RayServeConfig.from_args({"replica": 2})
    with pytest.raises(ConfigurationError, match="MIN:MAX"):
        parse_autoscale("4")
    with pytest.raises(ConfigurationError, match="autoscale"):
        RayServeConfig(autoscale=(3, 1))
    with pytest.raises(ConfigurationError, match="generator"):
        RayServeConfig(generator="gpt")
    monkeypatch.setenv("ECHOAGENT_TOKEN", "from-env")
    motion_app(RayServeConfig(host="0.0.0.0"))  # the environment's token counts


ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", ["serve.yaml", "rayservice.yaml"])
def test_the_example_configs_are_valid_serve_configs_of_this_app(
        name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    import yaml
    from ray.serve.schema import ServeDeploySchema

    doc = yaml.safe_load((ROOT / "examples" / "ray" / name).read_text())
    if doc.get("kind") == "RayService":
        assert doc["apiVersion"] == "ray.io/v1"
        doc = yaml.safe_load(doc["spec"]["serveConfigV2"])
    schema = ServeDeploySchema.model_validate(doc)
    (app,) = schema.applications
    assert app.import_path == "echoagent.serve_ray:build_app" and app.route_prefix == "/"
    config = RayServeConfig.from_args(app.args)
    assert config.autoscale is not None and config.target is not None
    assert config.target <= config.sessions
    monkeypatch.delenv("ECHOAGENT_TOKEN", raising=False)
    with pytest.raises(ConfigurationError, match="without a token"):
        motion_app(config)  # host 0.0.0.0: only with a token


def _cli(*args: str, **kwargs: Any) -> subprocess.Popen[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("ECHOAGENT_TOKEN", "RAY_ADDRESS")}
    return subprocess.Popen([sys.executable, "-m", "echoagent.cli", "serve", *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kwargs)


def test_serve_ray_options_are_checked_before_ray_starts() -> None:
    out, _ = _cli("--replicas", "2").communicate(timeout=60)
    assert "need --ray" in out
    out, _ = _cli("--ray", "--host", "0.0.0.0").communicate(timeout=60)
    assert "without a token" in out
    proc = _cli("--ray", "--replicas", "2", "--autoscale", "1:3")
    assert "not both" in proc.communicate(timeout=60)[0] and proc.returncode == 2


async def test_echoagent_serve_ray_serves_and_stops_on_sigint() -> None:
    """The one command: a local Ray instance, the app on the given port, a session
    served, Ctrl-C shuts the app and Ray down (exit 0). Runs before the module's
    instance starts (one Ray instance at a time on a small machine)."""
    port = _free_port()
    proc = _cli("--ray", "--generator", "fake", "--replicas", "1", "--num-cpus", "0.5",
                "--port", str(port))
    lines: list[str] = []
    try:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(line)
            if "Ctrl-C to stop" in line:
                break
        assert any(f"ws://127.0.0.1:{port}/" in line for line in lines), "".join(lines)
        async with RemoteGenerator(f"ws://127.0.0.1:{port}/") as gen:
            session = await gen.open()
            chunk = await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))
            assert chunk.rotations.shape == (8, NUM_JOINTS, 4)
        proc.send_signal(signal.SIGINT)
        rest, _ = proc.communicate(timeout=120)
        assert proc.returncode == 0, "".join(lines) + rest
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


# --- on the local Ray instance --------------------------------------------------------


async def test_a_session_through_ray_serve_equals_the_model_in_process(
        cluster: dict[str, str]) -> None:
    local = LocalGenerator(threads=1)
    async with RemoteGenerator(cluster["local"], token=TOKEN) as remote:
        assert remote.info.name == local.info.name
        assert remote.info.joint_names == local.info.joint_names
        sl = await local.open(GeneratorConfig(seed=4))
        sr = await remote.open(GeneratorConfig(seed=4))
        for audio in _steps(6):
            a, b = await sl.step(audio), await sr.step(audio)
            np.testing.assert_allclose(a.rotations, b.rotations, atol=1e-5)
            np.testing.assert_allclose(a.root_pos, b.root_pos, atol=1e-5)
            np.testing.assert_allclose(a.face, b.face, atol=1e-5)
        await sl.rollback(2)
        await sr.rollback(2)
        assert sr.steps_done == sl.steps_done == 4
        a, b = await sl.step(_steps(1)[0]), await sr.step(_steps(1)[0])
        np.testing.assert_allclose(a.rotations, b.rotations, atol=1e-5)
        ex_l = await local.encode_exemplar("raise_up_left_hand", _clip())
        ex_r = await remote.encode_exemplar("raise_up_left_hand", _clip())
        np.testing.assert_array_equal(ex_l.tokens, ex_r.tokens)


async def test_the_token_is_checked_before_the_websocket_opens(cluster: dict[str, str]) -> None:
    with pytest.raises(AuthenticationError, match="no token"):
        await RemoteGenerator(cluster["local"]).connect()
    with pytest.raises(AuthenticationError, match="refused"):
        await RemoteGenerator(cluster["local"], token="wrong").connect()


async def test_a_web_page_may_connect_only_from_an_allowed_origin(
        cluster: dict[str, str]) -> None:
    from websockets.exceptions import InvalidStatus

    with pytest.raises(InvalidStatus, match="403"):
        await connect(cluster["fake"], origin="https://evil.example")  # type: ignore[arg-type]
    assert origin_refusal("https://evil.example", ()) is not None
    assert origin_refusal("https://app.example:443", ("https://APP.example",)) is None
    assert origin_refusal("not an origin", ("https://app.example",)) is not None
    assert origin_refusal(None, ()) is None  # not a browser: the token decides
    async with connect(cluster["fake"]) as ws:  # no Origin: served
        assert p.decode_json(str(await ws.recv()))["type"] == "hello"


async def test_protocol_errors_behind_ray_are_those_of_echoagent_serve(
        cluster: dict[str, str]) -> None:
    async with connect(cluster["fake"], compression=None) as ws:
        hello = p.decode_json(str(await ws.recv()))
        assert hello["type"] == "hello" and hello["limits"]["max_sessions"] == FAKE_SESSIONS
        await ws.send(p.encode_step(0, np.zeros(SAMPLES_PER_STEP, np.float32), None))
        assert p.decode_json(str(await ws.recv()))["code"] == p.NOT_OPEN
        await ws.send("{not json")
        assert p.decode_json(str(await ws.recv()))["code"] == p.BAD_MESSAGE
        await ws.send(p.encode_json({"type": "ping", "t": 7}))
        assert p.decode_json(str(await ws.recv())) == {"type": "pong", "t": 7}


async def test_a_killed_replica_costs_one_reconnect_and_the_session_goes_on(
        cluster: dict[str, str]) -> None:
    """Kill the process of the replica that holds the session, mid-run: the client sees
    the dropped connection, reconnects through the same address onto the live replica and
    the motion goes on from silence; the tool call made just before the kill still starts
    its action (its step is resent to the new replica), and Serve replaces the dead
    replica."""
    async with RemoteGenerator(cluster["fake"]) as remote, MotionClient(
        remote, realtime=False, config=GeneratorConfig(seed=2), exemplar_loader=lambda _: _clip()
    ) as client:
        client.push_audio(tone(6.0), response_id="r")
        seqs: list[int] = []
        killed = started = None
        async for packet in client:
            seqs.append(packet.seq)
            if packet.seq == 4:
                session = client._session  # the RemoteGeneratorSession the client steps
                assert isinstance(session, RemoteGeneratorSession)
                killed = _replica_of(session)
                # A tool call whose first step goes to the replica about to die.
                await client.send_action("raise_up_right_hand")
                _kill_process_of("fake", killed)
            if any(isinstance(e, ActionStarted) for e in packet.events):
                started = packet.seq
            if packet.seq == 16:
                break
        assert seqs == list(range(17))  # no packet lost or repeated
        assert started is not None and started > 4  # the action was not lost
        assert session.reconnects == 1
        assert _replica_of(session) != killed  # placed on the live replica
        assert session._server_steps < session.steps_done  # the server side began anew
    deadline = time.monotonic() + 120
    while _running_replicas("fake") < 2 or killed in _replica_actors("fake"):
        assert time.monotonic() < deadline, "Serve did not replace the killed replica"
        time.sleep(0.5)


async def test_beyond_capacity_a_session_waits_for_a_free_place(
        cluster: dict[str, str]) -> None:
    """Ray routes a connection only to a replica below ``max_ongoing_requests``: with every
    place taken the next one waits in Ray's queue (never a too_many_sessions error from an
    overfull replica), and is served once a place frees up."""
    _wait_for_idle_replicas("fake", 2)
    held = [await connect(cluster["fake"], compression=None, open_timeout=30)
            for _ in range(2 * FAKE_SESSIONS)]
    try:
        for ws in held:
            assert p.decode_json(str(await ws.recv()))["type"] == "hello"
        # Every place is taken: the next session waits in Ray's queue, and is served as
        # soon as another one ends.
        served: list[str] = []

        async def wait_for_a_place() -> None:
            async with RemoteGenerator(cluster["fake"], connect_timeout=60.0) as gen:
                served.append(gen.info.name)

        async with anyio.create_task_group() as tg:
            tg.start_soon(wait_for_a_place)
            await anyio.sleep(1.0)
            assert not served  # every place is still taken
            await held.pop().close()
        assert served == ["fake"]
    finally:
        for ws in held:
            await ws.close()



async def test_a_redeploy_moves_open_sessions_onto_the_new_replicas(
        cluster: dict[str, str]) -> None:
    """Serve replaces replicas on a redeploy (and a downscale) by draining them: it waits up
    to graceful_shutdown_timeout_s for their connections to end, then stops them. An open
    session loses its connection then and goes on on a new replica. (Last in the module:
    it changes the fake app's config.)"""
    _wait_for_idle_replicas("fake", 2)
    async with RemoteGenerator(cluster["fake"]) as remote:
        session = await remote.open(GeneratorConfig(seed=1))
        for audio in _steps(3):
            await session.step(audio)
        before = _replica_of(session)
        config = RayServeConfig(generator="fake", host="127.0.0.1", replicas=2,
                                sessions=FAKE_SESSIONS, waiting=1, num_cpus=0.5,
                                graceful_shutdown_timeout_s=2.0)
        await anyio.to_thread.run_sync(
            lambda: serve.run(motion_app(config), name="fake", route_prefix="/fake"))
        deadline = time.monotonic() + 120
        while before in _replica_actors("fake"):  # the old replica is stopped
            assert time.monotonic() < deadline, "the redeploy kept the old replica"
            await anyio.sleep(0.5)
        for audio in _steps(3):
            await session.step(audio)
        assert session.reconnects == 1 and session.steps_done == 6
        assert _replica_of(session) != before
