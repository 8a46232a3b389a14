"""`run_simulation`: a whole conversation with the avatar, recorded (``echoagent simulate``).

    result = await run_simulation(SimulationOptions(out="out/"))    # the built-in demo
    result.files["replay"], result.duration_s, result.tool_calls

The parts are the production ones: a voice agent (the in-process simulated agent, or a
real service's adapter that the caller builds: the CLI uses
`adapters.environment.agent_from_environment`), `AvatarSession` with its `MotionClient`, a `MotionGenerator` (the local reference model or a
remote ``ws://`` one) and sinks (`Recorder`, optionally `LiveViewer`).

The user. A `ScriptLine` is sent to the agent as a text user message (ElevenLabs
``user_message``, OpenAI a user ``input_text`` item + ``response.create``) at its time on
the session's *playout* clock: ``at`` is absolute, ``after`` counts from the end of the
previous reply's playout, ``barge_in`` from its start (the agent is still talking, so it
is interrupted). The user's words go into the timeline as ``user_transcript`` events.

Fast mode (``realtime=False``) runs the playout clock as fast as the generator allows. To
make the result depend only on the seed, every step waits, before it runs, until the
simulated agent has settled (`SimulatedVoiceAgent.wait_settled`: nothing more to send for
the current playout position, everything it sent handled by the session). Real time mode
never waits: it is what a live deployment does.
"""

from __future__ import annotations

import datetime as _dt
import logging
import math
import time
import warnings
from collections import Counter
from collections.abc import AsyncIterator, Awaitable, Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import anyio
import numpy as np
import numpy.typing as npt

from echoagent.agent import VoiceAgent
from echoagent.constants import FRAMES_PER_STEP, SAMPLE_RATE, STEP_FRAMES, STEP_SECONDS
from echoagent.errors import ConfigurationError, EchoAgentError
from echoagent.events import (
    AgentAudio,
    Disconnected,
    Event,
    ToolCall,
)
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorInfo,
    GeneratorSession,
    MotionChunk,
    MotionGenerator,
)
from echoagent.motion.clip import MotionClip
from echoagent.packets import (
    ActionStarted,
    AgentDisconnected,
    AgentFailed,
    AgentReconnected,
    AgentSaid,
    Flush,
    GeneratorFailed,
    Interrupted,
    LateStep,
    MusicStarted,
    MusicStopped,
    Packet,
    ToolAnswered,
    ToolCalled,
    UserSaid,
    describe_event,
)
from echoagent.sim.agent import USER_WORDS_PER_SECOND, SimulatedVoiceAgent
from echoagent.sim.script import DEMO_SCRIPT, ScriptLine, load_script

log = logging.getLogger("echoagent.sim")

AGENTS = ("sim", "elevenlabs", "openai")
FAKE_FALLBACK_WARNING = (
    "the reference model's weights are not installed (echoagent/generator/weights); "
    "FALLING BACK to FakeGenerator, a procedural stand-in: this motion does NOT come from "
    "the trained model"
)


@dataclass
class SimulationOptions:
    """What `run_simulation` does (the ``echoagent simulate`` options)."""

    script: Sequence[ScriptLine] | str | Path | None = None  # None: the built-in demo
    interactive: bool = False  # read user lines from ``input_lines`` (stdin in the CLI)
    agent: str = "sim"  # sim | elevenlabs | openai
    llm: str | None = None  # an OpenAI-compatible chat endpoint for the sim agent's brain
    llm_model: str = "gpt-4o-mini"
    llm_api_key: str | None = None
    generator: str = "local"  # local | fake | ws://host:port
    weights: str | Path | None = None  # local: a weights directory (default: the shipped one)
    realtime: bool = False
    seed: int = 0
    step_frames: int = FRAMES_PER_STEP  # 8, or 4 for 133 ms steps (GeneratorConfig.step_frames)
    out: str | Path | None = None  # default ./echoagent-out/<timestamp>/
    live: bool = False
    live_host: str = "127.0.0.1"
    live_port: int = 8780
    live_allow_origins: tuple[str, ...] = ()  # web pages besides the viewer's own that may watch
    live_wait: float = 0.0  # seconds to wait for a browser to open the viewer before starting
    avatar: str | Path | None = None  # a user's VRM / Mixamo GLB: in the viewer and replay.html
    linger: bool = False  # after the script, go on with typed lines (input_lines) until EOF
    tail_seconds: float = 1.5  # idle after the last reply, before the recording ends
    reply_timeout: float = 20.0  # real agents: seconds to wait for a reply that never comes
    max_seconds: float = 900.0  # playout limit, a guard against a conversation that never ends


@dataclass(frozen=True)
class LiveLine:
    """One line of the running commentary (what the CLI prints per turn)."""

    pts: float
    kind: str  # user | agent | tool_call | tool_result | barge_in | flush | music | action | note
    text: str


@dataclass
class SimulationResult:
    out_dir: Path
    files: dict[str, Path]
    duration_s: float  # playout seconds recorded
    wall_s: float
    steps: int
    late_steps: int
    max_late_ms: float
    generator: str
    fallback: bool  # FakeGenerator stood in for missing weights
    agent: str
    realtime: bool
    seed: int
    tool_calls: list[dict[str, Any]] = field(default_factory=list)
    interruptions: int = 0
    flushed_packets: int = 0
    latency_ms: dict[str, tuple[float, float]] = field(default_factory=dict)  # stage -> p50, p95
    lines: list[LiveLine] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    step_seconds: float = STEP_SECONDS

    @property
    def realtime_factor(self) -> float:
        """Wall seconds per playout second (< 1: faster than real time)."""
        return self.wall_s / self.duration_s if self.duration_s else math.nan

    def summary_rows(self) -> list[tuple[str, str]]:
        rows = [
            ("agent", self.agent + (" (real time)" if self.realtime else " (fast)")),
            ("generator", self.generator + ("  [FALLBACK: weights missing]" if self.fallback else "")),
            ("duration", f"{self.duration_s:.1f} s of playout"),
            ("wall time", f"{self.wall_s:.1f} s"),
            ("real-time factor", f"{self.realtime_factor:.3f} (wall / playout; "
                                 f"{1 / self.realtime_factor if self.realtime_factor else 0:.1f}x real time)"),
            ("steps", f"{self.steps} x {self.step_seconds * 1000:.1f} ms"),
            ("late steps", f"{self.late_steps} (max {self.max_late_ms:.0f} ms)" if self.realtime
             else "n/a (fast mode has no clock to fall behind)"),
        ]
        for stage, (p50, p95) in self.latency_ms.items():
            rows.append((f"latency {stage}", f"p50 {p50:.1f} ms, p95 {p95:.1f} ms"))
        ok = sum(1 for c in self.tool_calls if c.get("ok"))
        names = Counter(str(c["name"]) for c in self.tool_calls)
        listing = ", ".join(f"{n} x{k}" for n, k in names.items()) or "none"
        rows.append(("tool calls", f"{len(self.tool_calls)} ({ok} ok): {listing}"))
        rows.append(("interruptions", f"{self.interruptions} ({self.flushed_packets} packets flushed)"))
        return rows


# --- the adapter, watched -------------------------------------------------------------


class _WatchedAgent:
    """The adapter the session sees: the real one, with counts of what it has handled.

    An event counts once the session asks for the next one (it handled the previous one:
    `AvatarSession` handles an event before reading on)."""

    def __init__(self, inner: Any) -> None:
        self.inner = inner
        self.audio_samples = 0
        self.counts: Counter[str] = Counter()
        self.results_sent = 0
        self.ended = anyio.Event()  # the agent's event stream ended
        self.closing = False
        self.last_event_at = time.monotonic()
        self.tool_seen_at: dict[str, float] = {}
        self.tool_latency: list[float] = []
        self._pending: Event | None = None
        self._iter: Any = None

    def __aiter__(self) -> AsyncIterator[Event]:
        return self

    def _commit(self) -> None:
        ev, self._pending = self._pending, None
        if ev is None:
            return
        if isinstance(ev, AgentAudio):
            self.audio_samples += int(ev.pcm.size) if ev.sample_rate == SAMPLE_RATE else 0
        self.counts[ev.type] += 1

    async def __anext__(self) -> Event:
        self._commit()
        if self._iter is None:
            self._iter = self.inner.__aiter__()
        while True:
            try:
                ev: Event = await self._iter.__anext__()
            except StopAsyncIteration:
                self.ended.set()
                raise
            if isinstance(ev, Disconnected) and self.closing:
                continue  # we hung up ourselves: not a disconnect worth reporting
            if isinstance(ev, ToolCall):
                self.tool_seen_at[ev.call_id] = time.monotonic()
            self.last_event_at = time.monotonic()
            self._pending = ev
            return ev

    async def send_tool_result(self, call_id: str, ok: bool, payload: str | dict[str, Any]) -> None:
        seen = self.tool_seen_at.pop(call_id, None)
        if seen is not None:
            self.tool_latency.append(time.monotonic() - seen)
        try:
            await self.inner.send_tool_result(call_id, ok, payload)
        finally:
            self.results_sent += 1

    async def send_user_audio(self, pcm: npt.NDArray[np.float32], sample_rate: int = SAMPLE_RATE) -> None:
        await self.inner.send_user_audio(pcm, sample_rate)

    async def send_text(self, text: str) -> None:
        await self.inner.send_text(text)

    async def report_played(self, item_id: str | None, audio_end_ms: int) -> None:
        await self.inner.report_played(item_id, audio_end_ms)

    async def close(self) -> None:
        self.closing = True
        await self.inner.close()


# --- the generator, gated -------------------------------------------------------------


class _GatedSession:
    def __init__(self, inner: GeneratorSession, gate: Callable[[], Awaitable[None]],
                 timings: dict[str, list[float]]) -> None:
        self.inner = inner
        self.gate = gate
        self.timings = timings

    @property
    def steps_done(self) -> int:
        return self.inner.steps_done

    async def step(self, audio: npt.NDArray[np.float32], control: Control | None = None) -> MotionChunk:
        await self.gate()
        t0 = time.perf_counter()
        chunk = await self.inner.step(audio, control)
        self.timings.setdefault("generator step", []).append(time.perf_counter() - t0)
        for stage, ms in (chunk.timings or {}).items():  # MotionChunk.timings are in ms
            if isinstance(ms, int | float) and stage != "total":
                self.timings.setdefault(f"  {stage}", []).append(float(ms) / 1000.0)
        return chunk

    async def rollback(self, n_steps: int) -> None:
        await self.inner.rollback(n_steps)

    async def close(self) -> None:
        await self.inner.close()


class _GatedGenerator:
    """A `MotionGenerator` whose steps first pass ``gate`` (the fast-mode barrier)."""

    def __init__(self, inner: MotionGenerator, gate: Callable[[], Awaitable[None]]) -> None:
        self.inner = inner
        self.gate = gate
        self.timings: dict[str, list[float]] = {}

    @property
    def info(self) -> GeneratorInfo:
        return self.inner.info

    async def open(self, config: GeneratorConfig | None = None) -> _GatedSession:
        return _GatedSession(await self.inner.open(config), self.gate, self.timings)

    async def encode_exemplar(self, name: str, clip: MotionClip) -> Exemplar:
        return await self.inner.encode_exemplar(name, clip)

    async def aclose(self) -> None:
        await self.inner.aclose()


# --- the user -------------------------------------------------------------------------


@dataclass
class _Reply:
    line: ScriptLine
    sent_pts: float
    samples_before: int
    ended_before: int
    start_pts: float | None = None
    end_pts: float | None = None
    sent_wall: float = 0.0


class _Director:
    """Plays the user from a script on the playout clock, and (fast mode) holds each step
    until the simulated agent has settled."""

    def __init__(
        self,
        lines: Sequence[ScriptLine],
        watched: _WatchedAgent,
        sim: SimulatedVoiceAgent | None,  # None: a real agent
        options: SimulationOptions,
        say: Callable[[LiveLine], None],
    ) -> None:
        self.lines = list(lines)
        self.watched = watched
        self.sim = sim
        self.options = options
        self.say = say
        self.client: Any = None  # the session's MotionClient, set once it exists
        self.replies: list[_Reply] = []
        self.finished = anyio.Event()
        self.done_pts: float | None = None
        self.interactive_queue: list[str] = []
        self.interactive_eof = False

    def now(self) -> float:
        """The playout position the simulated agent times itself by."""
        if self.client is None:
            return 0.0
        if self.options.realtime or self.options.interactive or self.options.agent != "sim":
            return float(self.client.played_seconds())
        return self.client.step.pts(self.client.next_seq)

    # the backlog the simulated agent paces itself by
    def backlog(self) -> float:
        queued = self.client.queued_seconds if self.client is not None else 0.0
        in_flight = self.sim.unconsumed_seconds if self.sim is not None else 0.0
        return float(queued) + in_flight

    async def _settle(self) -> None:
        if self.sim is None:
            return
        self.sim.clock_moved()
        with anyio.move_on_after(60.0) as guard:
            await self.sim.wait_settled()
        if guard.cancelled_caught:
            # not an EchoAgentError: the client would hold the pose and go on; this
            # must stop the run (it surfaces as a GeneratorError from the session)
            raise RuntimeError(f"the simulated agent did not settle (state {self.sim.state})")

    # reply bookkeeping, at a playout position
    def _observe(self, pts: float) -> None:
        if not self.replies:
            return
        r = self.replies[-1]
        w = self.watched
        if r.start_pts is None and w.audio_samples > r.samples_before:
            r.start_pts = pts
        if r.end_pts is None:
            ended = w.counts["turn_ended"] > r.ended_before
            idle_for = time.monotonic() - max(w.last_event_at, r.sent_wall)
            if r.start_pts is not None and ended and self.client.queued_seconds <= 0.0:
                r.end_pts = pts
            elif self.sim is None and idle_for > self.options.reply_timeout and \
                    self.client.queued_seconds <= 0.0:
                r.end_pts = pts  # a real agent that did not answer (or sent no TurnEnded)
                if r.start_pts is None:
                    r.start_pts = pts
                    self.say(LiveLine(pts, "note", "the agent did not reply; going on"))

    def _due(self) -> float | None:
        """Playout time the next line is due (None: wait for the reply first)."""
        line = self.lines[0]
        prev = self.replies[-1] if self.replies else None
        if line.at is not None:
            return line.at
        if line.barge_in is not None:
            if prev is None:
                return line.barge_in
            if prev.start_pts is None:
                return None
            return prev.start_pts + line.barge_in
        if prev is None:
            return line.after
        if prev.end_pts is None:
            return None
        return prev.end_pts + line.after

    async def _send(self, line: ScriptLine, pts: float) -> None:
        prev = self.replies[-1] if self.replies else None
        barging = prev is not None and prev.start_pts is not None and prev.end_pts is None
        w = self.watched
        self.replies.append(_Reply(line, pts, w.audio_samples, w.counts["turn_ended"],
                                   sent_wall=time.monotonic()))
        if self.client is not None:  # the timeline shows it on the packet it lands on
            self.client.add_event(UserSaid(line.user, source="user_message", barge_in=barging))
        await w.send_text(line.user)

    async def _fire(self, pts: float) -> None:
        if self.options.interactive or (self.options.linger and not self.lines):
            while self.interactive_queue:
                await self._send(ScriptLine(self.interactive_queue.pop(0)), pts)
            last = self.replies[-1] if self.replies else None
            if self.interactive_eof and (last is None or last.end_pts is not None):
                self._finish(pts)
            return
        while self.lines:
            due = self._due()
            if due is None or pts + 1e-9 < due:
                return
            await self._send(self.lines.pop(0), pts)
        last = self.replies[-1] if self.replies else None
        if last is None or last.end_pts is not None:
            end = last.end_pts if last is not None and last.end_pts is not None else 0.0
            if pts + 1e-9 >= end + self.options.tail_seconds / 2:
                self._finish(pts)

    def _finish(self, pts: float) -> None:
        if not self.finished.is_set():
            self.done_pts = pts
            self.finished.set()

    async def gate(self) -> None:
        """Fast mode: runs inside generator step k (the audio of step k is already taken);
        what it sends plays from step k + 1."""
        if self.client is None:
            return
        pts = self.client.step.pts(self.client.next_seq)
        if pts > self.options.max_seconds or (self.sim is not None and self.sim.errors):
            self._finish(pts)
        if self.finished.is_set():
            # hold the clock until the session saw the agent go, so the tail is exact
            await self.watched.ended.wait()
            return
        self._observe(pts)
        await self._fire(pts)
        await self._settle()
        self._observe(pts)

    async def drive_realtime(self) -> None:
        """Real time mode: watch the playout clock and speak when a line is due."""
        while not self.finished.is_set():
            if self.client is not None and self.client.clock.started:
                pts = float(self.client.played_seconds())
                self._observe(self.client.step.pts(self.client.next_seq))
                if pts > self.options.max_seconds or (self.sim is not None and self.sim.errors):
                    self._finish(pts)
                    break
                await self._fire(pts)
            await anyio.sleep(0.01)


# --- building the parts ---------------------------------------------------------------


async def open_generator(spec: str, say: Callable[[LiveLine], None],
                         weights: str | Path | None = None) -> tuple[MotionGenerator, bool]:
    """``local`` (the reference model from ``weights``, default the shipped ones;
    FakeGenerator only when the shipped weights are missing), ``fake``, ``ws://host:port``,
    or ``random`` (the reference model untrained: timing only). Returns the generator and
    whether it is the fallback."""
    if weights is not None and spec != "local":
        raise ConfigurationError(f"--weights goes with --generator local, not {spec!r}")
    if spec.startswith(("ws://", "wss://")):
        from echoagent.generator.remote import RemoteGenerator

        remote = RemoteGenerator(spec)
        await remote.connect()
        return remote, False
    if spec == "fake":
        from echoagent.testing import FakeGenerator

        return FakeGenerator(), False
    if spec == "random":  # the reference architecture untrained: for timing, not for looks
        from echoagent.generator.local import LocalGenerator

        rand = LocalGenerator.random_init(threads=1)
        await anyio.to_thread.run_sync(rand.load)
        return rand, False
    if spec != "local":
        raise ConfigurationError(f"--generator takes local, fake or ws://host:port; got {spec!r}")
    from echoagent.errors import WeightsError

    try:
        from echoagent.generator.local import LocalGenerator

        local = LocalGenerator(weights, threads=1)  # the CLI owns the process: one thread
        await anyio.to_thread.run_sync(local.load)
        return local, False
    except (WeightsError, ImportError) as err:
        if weights is not None:  # the user's own weights: no silent fallback
            raise
        log.warning("%s (%s)", FAKE_FALLBACK_WARNING, err)
        say(LiveLine(0.0, "note", "WARNING: " + FAKE_FALLBACK_WARNING))
        from echoagent.testing import FakeGenerator

        return FakeGenerator(), True


def _script_lines(options: SimulationOptions) -> list[ScriptLine]:
    if options.interactive:
        return []
    if options.script is None:
        return list(DEMO_SCRIPT)
    if isinstance(options.script, str | Path):
        return load_script(options.script)
    return list(options.script)


def default_out_dir() -> Path:
    stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("echoagent-out") / stamp


async def run_simulation(
    options: SimulationOptions,
    *,
    on_line: Callable[[LiveLine], None] | None = None,
    on_progress: Callable[[float], None] | None = None,
    input_lines: AsyncIterator[str] | None = None,
    on_live_url: Callable[[str], None] | None = None,
    tools: Any = None,
    stop: anyio.Event | None = None,
    agent_factory: Callable[[Any], VoiceAgent] | None = None,
) -> SimulationResult:
    """Run one conversation and write the recording (see the module docstring).

    on_line:      the running commentary (user / agent lines, tool calls, barge-ins).
    on_progress:  playout seconds so far, once per step.
    input_lines:  interactive mode: the user's lines as they are typed.
    tools:        a `ToolRegistry` (default: built-ins + installed plugins); its actions
                  are what the agent can do and what the scripted brain recognises.
    stop:         set it to end the conversation early (the CLI does on SIGINT/SIGTERM):
                  the agent is hung up and the recording finished as at a normal end.
    agent_factory: ``registry -> VoiceAgent`` for ``--agent elevenlabs|openai`` (a real
                  service; the CLI passes `adapters.environment.agent_from_environment`).
                  An agent with a ``connect()`` coroutine is connected before the session.
    """
    from echoagent.session import AvatarSession
    from echoagent.sinks.recorder import Recorder

    _check_options(options)
    lines = _script_lines(options)
    collected: list[LiveLine] = []

    def say(line: LiveLine) -> None:
        collected.append(line)
        if on_line is not None:
            on_line(line)

    registry = _registry(tools, say)
    realtime = options.realtime or options.interactive or options.agent != "sim"
    if options.agent != "sim" and not options.realtime:
        say(LiveLine(0.0, "note", f"--agent {options.agent} is a real service: running in real time"))
    out_dir = Path(options.out) if options.out is not None else default_out_dir()
    real_adapter: VoiceAgent | None = None
    if options.agent != "sim":
        if agent_factory is None:
            raise ConfigurationError(f"--agent {options.agent} needs an agent_factory (the CLI "
                                     "builds the adapter from the environment)")
        real_adapter = agent_factory(registry)

    generator, fallback = await open_generator(options.generator, say, options.weights)
    t_wall = time.monotonic()
    async with _maybe_sim(options, registry) as sim:
        inner: Any = sim if sim is not None else real_adapter
        watched = _WatchedAgent(inner)
        director = _Director(lines, watched, sim, options, say)
        if sim is not None:
            sim.backlog = director.backlog
            sim.clock = director.now
            sim.realtime = realtime
            if generator.info.listens:  # the user takes its time to talk: the avatar listens
                sim.user_words_per_second = USER_WORDS_PER_SECOND
        gated = _GatedGenerator(generator, director.gate if not realtime else _no_gate)
        narrator = _Narrator(say, on_progress)
        session = AvatarSession(
            watched, gated, tools=registry, sinks=[Recorder(out_dir, title="echoagent simulate"), narrator],
            realtime=realtime,
            config=GeneratorConfig(seed=options.seed, step_frames=options.step_frames),
            tail_seconds=options.tail_seconds,
        )
        if options.live:
            await _start_viewer(options, session, registry, on_live_url, stop)
        director.client = session.client
        await _prepare(session, registry, say)
        try:
            connect = getattr(inner, "connect", None)
            if connect is not None:
                await connect()
            await _converse(session, director, watched, options, realtime, input_lines, stop)
        finally:
            if sim is not None:
                await sim.brain.aclose()
            with anyio.CancelScope(shield=True):
                try:
                    await generator.aclose()
                except Exception as err:
                    log.debug("generator close: %s", err)
    wall = time.monotonic() - t_wall
    if sim is not None and sim.errors:  # the recording so far is written; the run failed
        from echoagent.errors import ConnectionError_

        raise ConnectionError_(f"the simulated agent's brain failed: {sim.errors[0]}")
    files = _recording_files(out_dir, options.avatar)
    stats = session.client.stats
    return SimulationResult(
        out_dir=out_dir,
        files=files,
        duration_s=narrator.played_s,
        wall_s=wall,
        steps=narrator.packets,
        late_steps=stats.late_steps,
        max_late_ms=stats.max_late_ms,
        generator=generator.info.name,
        fallback=fallback,
        agent=options.agent,
        realtime=realtime,
        seed=options.seed,
        tool_calls=narrator.tool_calls,
        interruptions=len(session.barge_ins),
        flushed_packets=stats.flushed_packets,
        latency_ms=_latencies(gated, session, watched, realtime),
        lines=collected,
        warnings=[ln.text for ln in collected if ln.kind == "note"],
        step_seconds=session.client.step.seconds,
    )


def _check_options(options: SimulationOptions) -> None:
    if options.agent not in AGENTS:
        raise ConfigurationError(f"--agent takes {', '.join(AGENTS)}; got {options.agent!r}")
    if options.llm is not None and options.agent != "sim":
        raise ConfigurationError("--llm drives the simulated agent; it does not go with --agent "
                                 f"{options.agent}")
    if options.step_frames not in STEP_FRAMES:
        raise ConfigurationError(f"--step-frames takes {' or '.join(map(str, STEP_FRAMES))}; got "
                                 f"{options.step_frames!r}")


def _registry(tools: Any, say: Callable[[LiveLine], None]) -> Any:
    """The given registry, or the built-ins + installed plugins (their warnings said)."""
    from echoagent.tools import default_registry

    registry = tools
    if registry is None:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # plugin warnings are in registry.warnings
            registry = default_registry()
    for message in registry.warnings:
        say(LiveLine(0.0, "note", f"plugin warning: {message}"))
    return registry


async def _start_viewer(options: SimulationOptions, session: Any, registry: Any,
                        on_live_url: Callable[[str], None] | None, stop: anyio.Event | None) -> None:
    from echoagent.sinks.viewer import LiveViewer

    viewer = LiveViewer(options.live_host, options.live_port, avatar=session,
                        actions=registry.actions.names(), avatar_model=options.avatar,
                        allow_origins=options.live_allow_origins)
    await viewer.start()
    session.sinks.append(viewer)
    if on_live_url is not None:
        on_live_url(viewer.url)
    if options.live_wait > 0:
        with anyio.move_on_after(options.live_wait) as waiting:
            await _first_of(viewer.wait_for_client(options.live_wait), stop, waiting)


async def _prepare(session: Any, registry: Any, say: Callable[[LiveLine], None]) -> None:
    """Tokenize every action's exemplar and load the first track up front: a tool call
    then changes nothing but the next step's control, however long tokenizing takes."""
    for name in registry.actions.names():
        try:
            await session.client.exemplar_for(name)
        except EchoAgentError as err:
            say(LiveLine(0.0, "note", f"action {name} unavailable: {err}"))
    library = session.client.music_library
    await anyio.to_thread.run_sync(library.load, library.find(None))


async def _converse(session: Any, director: _Director, watched: _WatchedAgent,
                    options: SimulationOptions, realtime: bool,
                    input_lines: AsyncIterator[str] | None, stop: anyio.Event | None) -> None:
    """The conversation itself: the session runs until the director has played the script
    (or the typed lines end, or ``stop`` is set), then the agent is hung up."""
    say = director.say

    async def hang_up() -> None:
        await director.finished.wait()
        await watched.close()

    async def typed() -> None:
        assert input_lines is not None
        async for text in input_lines:
            if text.strip():
                director.interactive_queue.append(text.strip())
        director.interactive_eof = True

    async def stop_early() -> None:
        assert stop is not None
        await stop.wait()
        say(LiveLine(session.client.played_seconds(), "note",
                     "stopping early: finishing the recording"))
        director._finish(session.client.played_seconds())

    async with session, anyio.create_task_group() as tg:
        tg.start_soon(hang_up)
        if stop is not None:
            tg.start_soon(stop_early)
        if realtime:
            tg.start_soon(director.drive_realtime)
        if (options.interactive or options.linger) and input_lines is not None:
            tg.start_soon(typed)
        else:
            director.interactive_eof = True
        await session.run()
        director._finish(session.client.played_seconds())
        tg.cancel_scope.cancel()


def _recording_files(out_dir: Path, avatar: str | Path | None) -> dict[str, Path]:
    files = {name: out_dir / f for name, f in (
        ("motion", "motion.bvh"), ("audio", "audio.wav"), ("face", "face.csv"),
        ("timeline", "timeline.jsonl"), ("replay", "replay.html"))}
    if avatar is not None and files["replay"].is_file():
        from echoagent.sinks.replay import embed_avatar

        embed_avatar(files["replay"], avatar)
    return {k: v for k, v in files.items() if v.exists()}


def _latencies(gated: _GatedGenerator, session: Any, watched: _WatchedAgent,
               realtime: bool) -> dict[str, tuple[float, float]]:
    """(p50, p95) ms per stage of the generator, and the session's own latencies."""
    latency = {stage: (_pct(values, 50), _pct(values, 95)) for stage, values in gated.timings.items()}
    stats = session.client.stats
    if stats.audio_latency_ms and realtime:  # in fast mode it would time the settling
        a = [v / 1000.0 for v in stats.audio_latency_ms]
        latency["agent audio -> packet"] = (_pct(a, 50), _pct(a, 95))
    if watched.tool_latency:
        latency["tool call -> result"] = (_pct(watched.tool_latency, 50), _pct(watched.tool_latency, 95))
    if session.barge_ins:
        b = [x.flushed_at - x.at for x in session.barge_ins]
        latency["barge-in -> flush"] = (_pct(b, 50), _pct(b, 95))
    return latency


async def _no_gate() -> None:
    return None


async def _first_of(wait: Awaitable[Any], stop: anyio.Event | None, scope: anyio.CancelScope) -> None:
    """Await ``wait``, giving up (cancelling ``scope``) as soon as ``stop`` is set."""
    if stop is None:
        await wait
        return
    async with anyio.create_task_group() as tg:

        async def on_stop() -> None:
            await stop.wait()
            scope.cancel()

        tg.start_soon(on_stop)
        await wait
        tg.cancel_scope.cancel()


def _pct(values: Sequence[float], q: float) -> float:
    """Milliseconds from seconds."""
    from echoagent.client.driver import ClientStats

    return ClientStats.percentile(values, q) * 1000.0


class _maybe_sim:  # noqa: N801 - reads as a context manager
    """The simulated agent for ``--agent sim`` (an async context), None otherwise."""

    def __init__(self, options: SimulationOptions, registry: Any) -> None:
        self.options = options
        self.registry = registry
        self.sim: Any = None

    async def __aenter__(self) -> Any:
        if self.options.agent != "sim":
            return None
        from echoagent.sim.agent import SimulatedVoiceAgent
        from echoagent.sim.brain import ActionInfo, LLMBrain, ScriptedBrain

        brain: Any
        if self.options.llm:
            from echoagent.tools import to_openai_chat

            brain = LLMBrain(self.options.llm, to_openai_chat(self.registry),
                             model=self.options.llm_model, api_key=self.options.llm_api_key)
        else:
            brain = ScriptedBrain([ActionInfo(a.name, a.description) for a in self.registry.actions])
        self.sim = SimulatedVoiceAgent(brain, seed=self.options.seed)
        await self.sim.__aenter__()
        return self.sim

    async def __aexit__(self, *exc: Any) -> None:
        if self.sim is not None:
            await self.sim.__aexit__(*exc)


class _Narrator:
    """Sink: the running commentary from packet events, and the tool-call ledger."""

    def __init__(self, say: Callable[[LiveLine], None], on_progress: Callable[[float], None] | None) -> None:
        self.say = say
        self.on_progress = on_progress
        self.played_s = 0.0
        self.packets = 0
        self.tool_calls: list[dict[str, Any]] = []
        self._calls: dict[str, dict[str, Any]] = {}
        self._max_seq = -1

    async def on_packet(self, packet: Packet) -> None:
        self._max_seq = packet.seq if packet.seq > self._max_seq else self._max_seq
        self.packets = self._max_seq + 1
        if packet.seq == self._max_seq:  # the newest packet ends the playout so far
            self.played_s = packet.pts + packet.audio.size / SAMPLE_RATE
        for e in packet.events:
            kind = self._line_kind(e, packet.pts)
            if kind is not None:
                self.say(LiveLine(packet.pts, kind, describe_event(e)))
        if self.on_progress is not None:
            self.on_progress(self.played_s)

    def _line_kind(self, event: Any, pts: float) -> str | None:
        """The commentary line kind of a packet event (None: not worth a line); keeps the
        tool-call ledger on the way."""
        match event:
            case ToolCalled():
                entry = {"call_id": event.call_id, "name": event.name,
                         "arguments": event.arguments, "pts": pts, "ok": None}
                self._calls[event.call_id] = entry
                self.tool_calls.append(entry)
                return "tool_call"
            case ToolAnswered():
                called = self._calls.get(event.call_id)
                if called is not None:
                    called["ok"] = event.ok
                    called["result"] = event.content
                return "tool_result"
            case UserSaid():
                return "barge_in" if event.barge_in else "user"
            case AgentSaid():
                return "agent" if event.text else None
            case Interrupted():
                return "barge_in"
            case Flush():
                return "flush"
            case MusicStarted() | MusicStopped():
                return "music"
            case ActionStarted():
                return "action"
            case LateStep() | GeneratorFailed() | AgentFailed() | AgentDisconnected() | AgentReconnected():
                return "note"
            case _:
                return None  # action_ended and anything newer: no line

    async def on_flush(self, from_seq: int) -> None:
        self._max_seq = min(self._max_seq, from_seq - 1)

    async def close(self) -> None:
        return None


__all__ = [
    "AGENTS",
    "FAKE_FALLBACK_WARNING",
    "LiveLine",
    "SimulationOptions",
    "SimulationResult",
    "default_out_dir",
    "open_generator",
    "run_simulation",
]
