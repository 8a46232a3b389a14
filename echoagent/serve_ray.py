"""The motion server on Ray Serve: many replicas behind one websocket address.

Needs the ``ray`` extra (``pip install 'echoagent[ray]'``); ``import echoagent`` never
loads this module. Clients do not change: ``RemoteGenerator("ws://host:8000/")`` speaks
the protocol of ``docs/protocol.md`` to it exactly as to ``echoagent serve``.

    echoagent serve --ray --replicas 2                    # a local Ray instance
    serve run examples/ray/serve.yaml                     # a Serve config (a cluster)

What runs where (``docs/deploy.md``): Ray Serve's proxy (one per node) accepts the
websocket and forwards it to one replica of the `MotionReplica` deployment, which holds it
for the connection's whole life: a websocket is one long Serve request, so a generator
session (its KV cache) stays on the replica that opened it. Each replica owns one
generator (`LocalGenerator`, whose concurrent sessions step as one batch) and runs the
same per-connection loop as ``echoagent serve`` (`MotionServer.serve_connection`: hello,
limits, errors, rate limit, idle timeout). ``max_ongoing_requests`` is the replica's
capacity in websocket connections; Ray routes a new connection only to a replica below it,
queues up to ``max_queued_requests`` more while every replica is full, and answers the
handshake of any beyond that with HTTP 503.

If a replica dies, its connections close; `RemoteGenerator` reconnects through the same
address, Ray places the new connection on a live replica and the session goes on from
silence (``session.reconnects`` counts it). A replica that is shut down (a downscale, a
redeploy) is drained by Serve, which waits up to ``graceful_shutdown_timeout_s`` for its
connections to end and then kills it: the sessions still open reconnect the same way.
"""

# No `from __future__ import annotations`: Serve rebuilds the ingress methods' signatures
# and FastAPI must see `WebSocket` itself, not a string, to inject the connection.

import contextlib
import logging
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, fields, replace
from typing import Any

from fastapi import FastAPI, WebSocket
from ray import serve
from ray.serve.deployment import Application, Deployment
from starlette.responses import PlainTextResponse
from starlette.websockets import WebSocketDisconnect
from websockets.exceptions import ConnectionClosed
from websockets.frames import Close

from echoagent.errors import ConfigurationError
from echoagent.generator.base import MotionGenerator
from echoagent.handshake import normalize_origin
from echoagent.server import TOKEN_ENV, MotionServer, ServerLimits, bearer_refusal, check_bind

log = logging.getLogger("echoagent.serve_ray")

APP_NAME = "echoagent"
DEPLOYMENT_NAME = "MotionReplica"
REPLICA_HEADER = "x-echoagent-replica"  # names the replica in the handshake's response


@dataclass(frozen=True)
class RayServeConfig:
    """How the application is built: what each replica runs and how many there are.

    generator:   ``local`` (the shipped model, or ``weights``) or ``fake`` (tests, no torch);
    sessions:    connections one replica takes (``max_ongoing_requests``; a
                 `RemoteGenerator` holds one for hello and exemplars plus one per open
                 session). The replica's `MotionServer` gets the same ``max_sessions``;
    waiting:     connections Ray holds while every replica is full (``max_queued_requests``);
                 beyond them the handshake gets HTTP 503. The client's connect timeout
                 bounds each wait;
    replicas:    a fixed count, or ``autoscale=(min, max)``: Serve scales on ongoing
                 connections per replica, aiming at ``target`` (default 0.75 × sessions);
    num_cpus / num_gpus: what each replica reserves (a GPU replica runs on ``cuda``);
    host:        the address Ray's proxy listens on; anything but loopback needs a token
                 (the same rule as ``echoagent serve``);
    token:       bearer token (default ``ECHOAGENT_TOKEN`` in the replica's environment);
    allow_origins: a handshake with an ``Origin`` header (a web page) is refused unless its
                 origin is listed (the motion server has no page of its own).
    """

    generator: str = "local"
    weights: str | None = None
    device: str | None = None  # default: "cuda" when num_gpus > 0, else "cpu"
    sessions: int = 8
    waiting: int = 8
    replicas: int = 1
    autoscale: tuple[int, int] | None = None
    target: float | None = None
    upscale_delay_s: float = 5.0
    downscale_delay_s: float = 60.0
    num_cpus: float = 1.0
    num_gpus: float = 0.0
    host: str = "0.0.0.0"
    token: str | None = None
    idle_timeout: float = 120.0
    allow_origins: tuple[str, ...] = ()  # browser origins that may connect ("*": any)
    graceful_shutdown_timeout_s: float = 20.0
    batch: bool = True
    extra: dict[str, Any] = field(default_factory=dict)  # more Serve deployment options

    def __post_init__(self) -> None:
        if self.generator not in ("local", "fake"):
            raise ConfigurationError(f"unknown generator {self.generator!r}; use 'local' or 'fake'")
        if self.sessions < 1:
            raise ConfigurationError(f"sessions per replica must be >= 1, got {self.sessions}")
        if self.waiting < -1:
            raise ConfigurationError(f"waiting must be >= 0 (or -1: no bound), got {self.waiting}")
        if self.replicas < 1:
            raise ConfigurationError(f"replicas must be >= 1, got {self.replicas}")
        if self.autoscale is not None:
            low, high = self.autoscale
            if not 0 <= low <= high or high < 1:
                raise ConfigurationError(
                    f"autoscale needs 0 <= MIN <= MAX and MAX >= 1, got {low}:{high}")
        if self.num_cpus < 0 or self.num_gpus < 0:
            raise ConfigurationError("num_cpus and num_gpus must be >= 0")

    @property
    def resolved_device(self) -> str:
        return self.device or ("cuda" if self.num_gpus > 0 else "cpu")

    @classmethod
    def from_args(cls, args: Mapping[str, Any] | None) -> "RayServeConfig":
        """From a Serve config's ``args:`` (``examples/ray/serve.yaml``): the field names
        above; ``autoscale`` as ``"MIN:MAX"`` or a two-item list. Unknown keys are an error."""
        data = dict(args or {})
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ConfigurationError(f"unknown echoagent Serve args: {', '.join(unknown)}; "
                                     f"known: {', '.join(sorted(known))}")
        if "autoscale" in data and data["autoscale"] is not None:
            data["autoscale"] = parse_autoscale(data["autoscale"])
        if isinstance(data.get("allow_origins"), (list, tuple)):
            data["allow_origins"] = tuple(str(o) for o in data["allow_origins"])
        return cls(**data)


def parse_autoscale(value: str | tuple[int, int] | list[int]) -> tuple[int, int]:
    """``"1:4"`` (the CLI's ``--autoscale``) or ``[1, 4]`` -> ``(1, 4)``."""
    try:
        if isinstance(value, str):
            low, high = value.split(":")
            return int(low), int(high)
        low_i, high_i = value
        return int(low_i), int(high_i)
    except (TypeError, ValueError) as err:
        raise ConfigurationError(f"autoscale is MIN:MAX (e.g. 1:4), got {value!r}") from err


class _StarletteConnection:
    """`echoagent.server.Connection` over an accepted Starlette websocket."""

    def __init__(self, ws: WebSocket) -> None:
        self._ws = ws

    async def recv(self) -> str | bytes:
        message = await self._ws.receive()
        if message["type"] == "websocket.disconnect":
            raise ConnectionClosed(Close(int(message.get("code", 1005)),
                                         str(message.get("reason") or "")), None)
        if message.get("bytes") is not None:
            return bytes(message["bytes"])
        return str(message.get("text") or "")

    async def send(self, message: str | bytes) -> None:
        try:
            if isinstance(message, str):
                await self._ws.send_text(message)
            else:
                await self._ws.send_bytes(message)
        except (WebSocketDisconnect, RuntimeError, OSError) as err:
            # the peer is gone (Starlette raises RuntimeError for a send after the close)
            raise ConnectionClosed(None, None) from err

    async def close(self, code: int = 1000, reason: str = "") -> None:
        with contextlib.suppress(RuntimeError, OSError):
            await self._ws.close(code, reason)


def make_generator(config: RayServeConfig) -> MotionGenerator:
    """The replica's generator, loaded (so a bad weights directory fails the replica's
    start, not its first session)."""
    if config.generator == "fake":
        from echoagent.testing import FakeGenerator

        return FakeGenerator(record=False)  # a replica runs for days
    from echoagent.generator.local import LocalGenerator

    gen = LocalGenerator(config.weights, device=config.resolved_device, threads=1,
                         batch=config.batch)  # the replica's process is ours
    gen.load()
    return gen


def origin_refusal(origin: str | None, allow_origins: tuple[str, ...]) -> str | None:
    """Why a handshake with this ``Origin`` is refused, or None. No ``Origin``: not a
    browser, the token rules decide. A browser page must be in ``allow_origins``."""
    if origin is None or "*" in allow_origins:
        return None
    try:
        if normalize_origin(origin) in {normalize_origin(o) for o in allow_origins}:
            return None
    except ValueError:
        return f"malformed Origin header {origin!r}"
    return f"origin {origin} is not allowed (no web page by default; allow it in allow_origins)"


async def _deny(websocket: WebSocket, status: int) -> None:
    """Refuse the handshake with ``status`` (401/403) where the server can send an HTTP
    response; otherwise close before accepting, which the ASGI server answers with 403."""
    if "websocket.http.response" in websocket.scope.get("extensions", {}):
        response = PlainTextResponse("a valid bearer token is required\n", status_code=status,
                                     headers={"WWW-Authenticate": 'Bearer realm="echoagent"'})
        await websocket.send_denial_response(response)
    else:
        await websocket.close(code=1008, reason="a valid bearer token is required")


api = FastAPI(title="echoagent motion server", docs_url=None, redoc_url=None, openapi_url=None)


@serve.ingress(api)
class MotionReplica:
    """One replica: one generator and the motion server's connection loop, no listener
    (Ray's proxy owns the socket)."""

    def __init__(self, config: RayServeConfig) -> None:
        token = config.token or os.environ.get(TOKEN_ENV) or None
        self.config = config
        self.server = MotionServer(
            make_generator(config), host=config.host, token=token,
            limits=ServerLimits(max_sessions=config.sessions, idle_timeout=config.idle_timeout),
        )
        try:
            self.replica_id = serve.get_replica_context().replica_id.unique_id
        except Exception:  # outside a replica (a direct unit test)
            self.replica_id = f"pid-{os.getpid()}"
        log.info("motion replica %s ready (generator %s, %d sessions)", self.replica_id,
                 self.server.generator.info.name, config.sessions)

    @api.websocket("/")
    async def motion(self, websocket: WebSocket) -> None:
        if origin_refusal(websocket.headers.get("origin"), self.config.allow_origins):
            await _deny(websocket, 403)
            return
        refusal = bearer_refusal(websocket.headers.get("authorization", ""), self.server.token)
        if refusal is not None:
            await _deny(websocket, int(refusal))
            return
        await websocket.accept(headers=[(REPLICA_HEADER.encode(), self.replica_id.encode())])
        await self.server.serve_connection(_StarletteConnection(websocket))

    @api.get("/-/sessions")
    async def sessions(self) -> dict[str, Any]:
        """This replica's load (a probe for operators; any replica may answer)."""
        return {"replica": self.replica_id, "connections": self.server.sessions,
                "steps_served": self.server.steps_served}

    async def __del__(self) -> None:
        # Serve calls this when the replica is shut down, after its own drain (which
        # waits for connections to end, up to graceful_shutdown_timeout_s): whatever is
        # still open finishes its in-flight step and is closed with 1012 so its client
        # reconnects. When Serve's drain used the whole budget, the replica is killed
        # instead and the clients reconnect after the drop.
        await self.server.drain(timeout=max(0.0, self.config.graceful_shutdown_timeout_s - 1.0))


motion_deployment: Deployment = serve.deployment(name=DEPLOYMENT_NAME)(MotionReplica)


def deployment_options(config: RayServeConfig) -> dict[str, Any]:
    """The Serve deployment options the config stands for."""
    options: dict[str, Any] = {
        "max_ongoing_requests": config.sessions,
        "max_queued_requests": config.waiting,
        "graceful_shutdown_timeout_s": config.graceful_shutdown_timeout_s,
        "ray_actor_options": {"num_cpus": config.num_cpus, "num_gpus": config.num_gpus},
    }
    if config.autoscale is None:
        options["num_replicas"] = config.replicas
    else:
        low, high = config.autoscale
        options["autoscaling_config"] = {
            "min_replicas": low,
            "initial_replicas": max(low, 1),
            "max_replicas": high,
            "target_ongoing_requests": config.target or max(1.0, 0.75 * config.sessions),
            "upscale_delay_s": config.upscale_delay_s,
            "downscale_delay_s": config.downscale_delay_s,
        }
    options.update(config.extra)
    return options


def motion_app(config: RayServeConfig) -> Application:
    """The Serve application: `MotionReplica` with the config's options, bound to it.
    Refuses a non-loopback ``host`` without a token before anything starts."""
    token = config.token or os.environ.get(TOKEN_ENV) or None
    check_bind(config.host, token)
    options = deployment_options(config)
    return motion_deployment.options(**options).bind(replace(config, token=token))


def build_app(args: dict[str, Any]) -> Application:
    """The application builder a Serve config names (``import_path:
    echoagent.serve_ray:build_app``); ``args`` are `RayServeConfig` fields."""
    return motion_app(RayServeConfig.from_args(args))


def run_local(
    config: RayServeConfig,
    *,
    port: int = 8000,
    address: str | None = None,
    ready: Callable[[str], None] | None = None,
    num_cpus: int | None = None,
) -> None:
    """``echoagent serve --ray``: start (or join, with ``address`` / ``RAY_ADDRESS``) a Ray
    instance, run the application on ``ws://host:port/`` and block until SIGINT/SIGTERM;
    then shut the application down (replicas drain) and leave Ray."""
    import signal
    import threading

    import ray

    app = motion_app(config)  # check the bind before starting anything
    ray.init(address=address, num_cpus=num_cpus, include_dashboard=False,
             log_to_driver=False, configure_logging=False)
    stop = threading.Event()
    previous = {sig: signal.signal(sig, lambda *_: stop.set())
                for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        serve.start(http_options={"host": config.host, "port": port})
        serve.run(app, name=APP_NAME, route_prefix="/")
        if ready is not None:
            ready(url_for(config.host, port))
        stop.wait()
        log.info("shutting down the Serve application (replicas finish in-flight steps)")
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        with contextlib.suppress(Exception):
            serve.shutdown()
        ray.shutdown()


def url_for(host: str, port: int) -> str:
    shown = "127.0.0.1" if host in ("0.0.0.0", "") else host
    shown = f"[{shown}]" if ":" in shown else shown
    return f"ws://{shown}:{port}/"


__all__ = ["APP_NAME", "DEPLOYMENT_NAME", "REPLICA_HEADER", "MotionReplica", "RayServeConfig", "motion_deployment",
           "build_app", "deployment_options", "make_generator", "motion_app", "origin_refusal", "parse_autoscale",
           "run_local", "url_for"]
