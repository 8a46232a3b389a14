"""`MotionClient`: the motion-generator client (playout clock, audio queue, exemplars, barge-in).

It feeds a `MotionGenerator` one step (6400 samples at 24 kHz) at a time and yields
`Packet`s whose audio is exactly the audio their frames were generated from:

    agent audio (any rate) ─▶ queue ─┐
                                     ├─ speech + music (ducked) ─▶ generator.step ─▶ Packet
    silence when the agent is quiet ─┘                ▲ control: the running action's exemplar

The playout clock. Packet ``seq`` plays from ``pts = seq * STEP_SECONDS``; the clock starts
when packet 0 is ready. The client keeps ``lookahead`` packets generated ahead of the one
playing (default 1 step: enough to hide compute jitter, no more). A step that finishes after
its pts is *late*: it is logged, counted, carries a ``late_step`` event, and the clock slips
by the delay (as a renderer stalls on an underrun), so audio and motion never drift: they
travel in the same packet. With ``realtime=False`` the clock is virtual: a packet is playing
once the consumer has taken it, and steps run as fast as the consumer pulls them.

Requests (`send_action`, `play_music`, `stop_music`) take effect at the first step that
starts after them; the packet of that step carries the ``action_started`` /
``music_started`` event, and the call returns that step's pts.

Barge-in (`interrupt`): queued audio of the interrupted response is dropped; packets past
the playout position are taken back (the generator rolls back those steps; music position
and action state rewind to that point, requests applied in them are applied again); the
next packet carries a ``flush`` event; a running gesture ends there (it belonged to the
interrupted response; a posture stays); the stream continues on silence so the avatar
settles to idle. `interrupt` itself is synchronous, so the flush is immediate.
"""

from __future__ import annotations

import logging
import math
import time
from collections import deque
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import anyio
import anyio.abc
import numpy as np
import numpy.typing as npt

from echoagent.audio.player import MusicPlayer, MusicState
from echoagent.constants import (
    FRAMES_PER_STEP,
    NUM_BLENDSHAPES,
    SAMPLE_RATE,
    SAMPLES_PER_STEP,
    STEP_SECONDS,
    step_pts,
)
from echoagent.errors import ConfigurationError, EchoAgentError, GeneratorError, ToolError
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorSession,
    MotionChunk,
    MotionGenerator,
)
from echoagent.motion.skeleton import HIPS_HEIGHT, NUM_JOINTS
from echoagent.packets import Packet, PacketEvent

if TYPE_CHECKING:
    from echoagent.audio.library import MusicLibrary, Track
    from echoagent.tools import ActionLibrary

log = logging.getLogger("echoagent.client")
FloatArray = npt.NDArray[np.float32]


# --- the audio queue ------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class _Segment:
    """Contiguous agent audio of one response/item."""

    audio: FloatArray
    response_id: str | None
    item_id: str | None
    item_offset: int  # sample offset of audio[0] within its item (for truncate reports)
    pushed_at: float  # clock time it arrived (latency accounting)
    start: int = 0  # offset inside the step that consumed it (pieces only)


class AudioQueue:
    """Agent speech waiting to be played, tagged by response and item."""

    def __init__(self) -> None:
        self._segments: deque[_Segment] = deque()
        self._item_pos: dict[str | None, int] = {}
        self.samples = 0

    def push(self, audio: FloatArray, response_id: str | None, item_id: str | None, now: float) -> None:
        if audio.size == 0:
            return
        key = item_id if item_id is not None else response_id
        pos = self._item_pos.get(key, 0)
        self._item_pos[key] = pos + audio.size
        self._segments.append(_Segment(audio, response_id, item_id, pos, now))
        self.samples += audio.size

    def take(self, n: int) -> tuple[FloatArray, list[_Segment]]:
        """``n`` samples (silence-padded) and the pieces they came from."""
        out = np.zeros(n, dtype=np.float32)
        pieces: list[_Segment] = []
        filled = 0
        while filled < n and self._segments:
            seg = self._segments[0]
            k = min(n - filled, seg.audio.size)
            out[filled : filled + k] = seg.audio[:k]
            pieces.append(replace(seg, audio=seg.audio[:k], start=filled))
            filled += k
            if k == seg.audio.size:
                self._segments.popleft()
            else:
                self._segments[0] = replace(seg, audio=seg.audio[k:], item_offset=seg.item_offset + k)
        self.samples -= filled
        return out, pieces

    def requeue_front(self, pieces: list[_Segment]) -> None:
        """Put pieces of rolled-back steps back, in their original order."""
        for p in reversed(pieces):
            self._segments.appendleft(replace(p, start=0))
            self.samples += p.audio.size

    def drop(self, response_id: str | None = None) -> int:
        """Drop queued audio of ``response_id`` (all of it if None); returns samples dropped."""
        kept: deque[_Segment] = deque()
        dropped = 0
        for seg in self._segments:
            if response_id is None or seg.response_id == response_id:
                dropped += seg.audio.size
            else:
                kept.append(seg)
        self._segments = kept
        self.samples -= dropped
        return dropped

    def first_of(self, response_id: str | None) -> _Segment | None:
        for seg in self._segments:
            if response_id is None or seg.response_id == response_id:
                return seg
        return None


# --- per-step state -------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class _RunningAction:
    name: str
    kind: str  # gesture | posture
    exemplar: Exemplar
    steps: int  # gesture length in steps
    start_seq: int = -1
    end_seq: int | None = None  # gestures: first seq after it; postures: None


def _gesture_ended(gesture: _RunningAction, posture: _RunningAction | None,
                   **extra: Any) -> PacketEvent:
    """``action_ended`` of a gesture that stops: the posture it falls back to, and why."""
    return PacketEvent("action_ended", {"action": gesture.name,
                                        "fallback": posture.name if posture else None, **extra})


@dataclass(frozen=True, eq=False)
class _Request:
    """A request applied at the start of the next step."""

    kind: str  # action | music_start | music_stop | end_gesture
    action: _RunningAction | None = None
    track: Track | None = None
    audio: FloatArray | None = None


@dataclass(frozen=True, eq=False)
class _InputState:
    """What a step depends on besides speech; snapshotted per step for rollback."""

    music: MusicState
    gesture: _RunningAction | None = None
    posture: _RunningAction | None = None


@dataclass(eq=False)
class _StepRecord:
    seq: int
    state_before: _InputState
    requests: list[_Request]
    pieces: list[_Segment]
    advanced: bool  # the generator session advanced (False: the step failed, pose held)
    packet: Packet
    carried: list[PacketEvent] = field(default_factory=list)  # add_event events it carried


@dataclass
class ClientStats:
    """Counters and recent timings (milliseconds)."""

    steps: int = 0
    late_steps: int = 0
    max_late_ms: float = 0.0
    generator_errors: int = 0
    rollbacks: int = 0
    flushed_packets: int = 0
    dropped_samples: int = 0
    step_ms: deque[float] = field(default_factory=lambda: deque(maxlen=8192))
    audio_latency_ms: deque[float] = field(default_factory=lambda: deque(maxlen=8192))

    @staticmethod
    def percentile(values: deque[float] | list[float], q: float) -> float:
        return float(np.percentile(np.asarray(values), q)) if len(values) else math.nan


@dataclass(frozen=True)
class InterruptResult:
    """What `MotionClient.interrupt` did."""

    from_seq: int  # packets with seq >= this are taken back (the flush)
    flushed_packets: int
    dropped_samples: int  # agent audio dropped, queued or inside flushed packets (24 kHz)
    item_id: str | None  # the interrupted item
    audio_end_ms: int | None  # how much of it the user heard; None: no audio of it known


class MotionClient:
    """Drives a `MotionGenerator` on a playout clock (see the module docstring).

        async with MotionClient(generator) as client:
            client.push_audio(pcm, 16_000, response_id="r1")
            await client.send_action("raise_up_both_hands")
            async for packet in client:
                ...

    generator:  any `MotionGenerator` (local, remote, fake).
    config:     passed to ``generator.open``.
    realtime:   True: the wall clock drives playout; False: as fast as the consumer pulls.
    lookahead:  packets kept generated ahead of the one playing.
    actions:    the `ActionLibrary` `send_action` resolves names in (default: built-ins).
    music:      the `MusicLibrary` `play_music` searches (default: the bundled tracks).
    exemplar_loader: ``ref -> MotionClip`` (default ``echoagent.motion.exemplars.load_exemplar``).
    """

    def __init__(
        self,
        generator: MotionGenerator,
        *,
        config: GeneratorConfig | None = None,
        realtime: bool = True,
        lookahead: int = 1,
        actions: ActionLibrary | None = None,
        music: MusicLibrary | None = None,
        player: MusicPlayer | None = None,
        exemplar_loader: Callable[[str], Any] | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.generator = generator
        self.config = config or GeneratorConfig()
        if lookahead < 0:
            raise ConfigurationError("lookahead must be >= 0 steps")
        if lookahead + 1 > self.config.max_rollback_steps:
            raise ConfigurationError(
                f"lookahead {lookahead} needs GeneratorConfig.max_rollback_steps >= "
                f"{lookahead + 1} (got {self.config.max_rollback_steps}) so a barge-in can "
                "take it back"
            )
        self.realtime = realtime
        self.lookahead = lookahead
        self._actions = actions
        self._music_library = music
        self._player = player or MusicPlayer()
        self._exemplar_loader = exemplar_loader
        self._clock = clock
        self.stats = ClientStats()

        self._queue = AudioQueue()
        self._resamplers: dict[tuple[str | None, str | None, int], Any] = {}
        self._exemplars: dict[str, Exemplar] = {}
        self._exemplar_locks: dict[str, anyio.Lock] = {}
        self._state = _InputState(music=self._player.initial_state())
        self._requests: list[_Request] = []
        self._records: deque[_StepRecord] = deque(maxlen=max(64, self.config.max_rollback_steps))
        self._out: deque[Packet] = deque()
        self._pending_events: list[PacketEvent] = []
        self._next_seq = 0
        self._in_progress: int | None = None
        self._t0: float | None = None  # clock time packet 0 started playing
        self._consumed_seq = -1  # the virtual clock: last packet the consumer took
        self._rewind_to: int | None = None
        self._rewind_response: list[str | None] = []
        self._flush_next = False
        self._last_chunk: MotionChunk | None = None
        self._session: GeneratorSession | None = None
        self._wake = anyio.Event()
        self._out_ready = anyio.Event()
        self._step_lock = anyio.Lock()
        self._finishing = False
        self._tail_steps = 0
        self._closed = False
        self._output_done = False
        self._error: BaseException | None = None
        self._tg: anyio.abc.TaskGroup | None = None

    # --- lifecycle --------------------------------------------------------------------

    async def __aenter__(self) -> MotionClient:
        await self.start()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def start(self) -> None:
        """Open the generator session and start the step loop."""
        if self._tg is not None:
            return
        self._session = await self.generator.open(self.config)
        self._tg = anyio.create_task_group()
        await self._tg.__aenter__()
        self._tg.start_soon(self._run)

    async def aclose(self) -> None:
        """Stop generating; the packet iterator ends after what is buffered."""
        if self._closed:
            return
        self._closed = True
        self._wake.set()
        if self._tg is not None:
            self._tg.cancel_scope.cancel()
            await self._tg.__aexit__(None, None, None)
            self._tg = None
        if self._session is not None:
            with anyio.CancelScope(shield=True):
                try:
                    await self._session.close()
                except Exception as err:  # a remote that is already gone
                    log.debug("generator session close failed: %s", err)
        self._output_done = True
        self._out_ready.set()

    def finish(self, tail_seconds: float = 0.0) -> None:
        """End the stream once queued audio has played, then ``tail_seconds`` of silence."""
        self._finishing = True
        self._tail_steps = math.ceil(tail_seconds / STEP_SECONDS - 1e-9)
        self._wake.set()

    @property
    def finished(self) -> bool:
        return self._output_done

    # --- audio in ---------------------------------------------------------------------

    def push_audio(
        self,
        pcm: npt.ArrayLike,
        sample_rate: int = SAMPLE_RATE,
        *,
        response_id: str | None = None,
        item_id: str | None = None,
    ) -> None:
        """Queue agent speech (mono float32 at any rate, resampled to 24 kHz as a stream)."""
        a = np.asarray(pcm, dtype=np.float32).reshape(-1)
        if int(sample_rate) != SAMPLE_RATE:
            key = (response_id, item_id, int(sample_rate))
            rs = self._resamplers.get(key)
            if rs is None:
                from echoagent.audio.resample import StreamingResampler

                rs = self._resamplers[key] = StreamingResampler(int(sample_rate), SAMPLE_RATE)
            a = rs.push(a)
        self._queue.push(a, response_id, item_id, self._clock())
        self._wake.set()

    def end_response(self, response_id: str | None = None) -> None:
        """The agent finished a response: flush the resampler tails of its audio."""
        for key in [k for k in self._resamplers if response_id is None or k[0] == response_id]:
            tail = self._resamplers.pop(key).flush()
            self._queue.push(tail, key[0], key[1], self._clock())
        self._wake.set()

    def add_event(self, event: PacketEvent) -> None:
        """Attach an event to the next packet generated (transcripts, tool calls, ...)."""
        self._pending_events.append(event)

    @property
    def queued_seconds(self) -> float:
        return self._queue.samples / SAMPLE_RATE

    # --- the clock --------------------------------------------------------------------

    @property
    def next_seq(self) -> int:
        """Seq of the first step that has not started yet (where a request takes effect).
        While a barge-in's rewind is pending, that is the first step to be regenerated."""
        nxt = self._next_seq if self._in_progress is None else self._in_progress + 1
        return nxt if self._rewind_to is None else min(nxt, self._rewind_to)

    def playing_seq(self) -> int:
        """Seq of the packet playing now (-1 before the first)."""
        if not self.realtime:
            return self._consumed_seq
        if self._t0 is None:
            return -1
        return int(math.floor((self._clock() - self._t0) / STEP_SECONDS + 1e-9))

    def played_seconds(self) -> float:
        """Playout position in seconds on the session clock."""
        if not self.realtime:
            return step_pts(self._consumed_seq + 1)
        if self._t0 is None:
            return 0.0
        return max(0.0, self._clock() - self._t0)

    # --- actions ----------------------------------------------------------------------

    def _library(self) -> ActionLibrary:
        if self._actions is None:
            from echoagent.tools import default_registry

            self._actions = default_registry().actions
        return self._actions

    async def exemplar_for(self, name: str) -> Exemplar:
        """The exemplar tokens of action ``name``: tokenized once, then cached."""
        cached = self._exemplars.get(name)
        if cached is not None:
            return cached
        async with self._exemplar_locks.setdefault(name, anyio.Lock()):
            cached = self._exemplars.get(name)
            if cached is not None:
                return cached
            action = self._library().get(name)
            if action is None:
                raise ToolError(f"unknown action {name!r}; available: {', '.join(self._library().names())}")
            loader = self._exemplar_loader
            if loader is None:
                from echoagent.motion.exemplars import load_exemplar

                loader = load_exemplar
            try:
                clip = await anyio.to_thread.run_sync(loader, action.exemplar)
            except Exception as err:
                raise ToolError(f"action {name!r}: cannot load its exemplar clip: {err}") from err
            exemplar = await self.generator.encode_exemplar(name, clip)
            self._exemplars[name] = exemplar
            return exemplar

    async def prefetch_exemplars(self, names: list[str] | None = None) -> int:
        """Tokenize the exemplars of ``names`` (default: every action) ahead of time, one
        after another, so a first `send_action` needs no tokenizing. Returns how many are
        cached; a clip that fails to load is logged and skipped."""
        for name in names if names is not None else list(self._library().names()):
            try:
                await self.exemplar_for(name)
            except ToolError as err:
                log.warning("cannot prefetch the exemplar of %s: %s", name, err)
        return len(self._exemplars)

    async def send_action(self, name: str) -> dict[str, Any]:
        """Start action ``name`` at the next step; returns its kind, seq and pts."""
        action = self._library().get(name)
        if action is None:
            raise ToolError(f"unknown action {name!r}; available: {', '.join(self._library().names())}")
        exemplar = await self.exemplar_for(name)
        steps = max(1, math.ceil(action.duration_s / STEP_SECONDS - 1e-9))
        run = _RunningAction(name, action.kind, exemplar, steps)
        seq = self._request(_Request("action", action=run))
        return {
            "action": name,
            "kind": action.kind,
            "seq": seq,
            "starts_at_pts": round(step_pts(seq), 6),
            "duration_s": round(steps * STEP_SECONDS, 6) if action.kind == "gesture" else None,
        }

    def _request(self, request: _Request) -> int:
        self._requests.append(request)
        self._wake.set()
        return self.next_seq

    @property
    def current_action(self) -> str | None:
        """The running gesture, else the posture (None: neither)."""
        s = self._state
        return s.gesture.name if s.gesture else (s.posture.name if s.posture else None)

    # --- music ------------------------------------------------------------------------

    @property
    def music_library(self) -> MusicLibrary:
        if self._music_library is None:
            from echoagent.audio.library import MusicLibrary

            self._music_library = MusicLibrary()
        return self._music_library

    async def play_music(self, title: str | None = None) -> dict[str, Any]:
        """Start the best-matching track (faded in, looping); ToolError lists the tracks
        when nothing matches."""
        library = self.music_library
        track = library.find(title)
        audio = await anyio.to_thread.run_sync(library.load, track)
        seq = self._request(_Request("music_start", track=track, audio=audio))
        return {
            "title": track.title,
            "genre": track.genre,
            "bpm": track.bpm,
            "seq": seq,
            "starts_at_pts": round(step_pts(seq), 6),
        }

    async def stop_music(self) -> dict[str, Any]:
        """Fade the music out from the next step."""
        title = self.music_title
        seq = self._request(_Request("music_stop"))
        return {"stopped": title, "seq": seq, "at_pts": round(step_pts(seq), 6)}

    @property
    def music_title(self) -> str | None:
        """What is (or is about to be) playing, after pending requests."""
        title = self._state.music.title if self._state.music.playing else None
        for r in self._requests:
            if r.kind == "music_start" and r.track is not None:
                title = r.track.title
            elif r.kind == "music_stop":
                title = None
        return title

    # --- barge-in ---------------------------------------------------------------------

    def interrupt(self, response_id: str | None = None) -> InterruptResult:
        """Barge-in (see the module docstring). ``response_id`` None: all queued speech."""
        playing = self.playing_seq()
        from_seq = max(playing + 1, self._first_rewindable(), 0)
        item_id, end_ms = self._played_position(response_id, playing)
        taken_back = [r for r in self._records if r.seq >= from_seq]
        if end_ms is None:
            first = self._queue.first_of(response_id)
            for rec in taken_back:
                if first is not None:
                    break
                first = next((p for p in rec.pieces if _of(p, response_id)), None)
            if first is not None:
                item_id, end_ms = first.item_id, _ms(first.item_offset)
        dropped = self._queue.drop(response_id)
        dropped += sum(p.audio.size for r in taken_back for p in r.pieces if _of(p, response_id))
        for key in [k for k in self._resamplers if response_id is None or k[0] == response_id]:
            self._resamplers.pop(key)
        last = self._in_progress if self._in_progress is not None else self._next_seq - 1
        flushed = max(0, last - from_seq + 1)
        if flushed:
            self._out = deque(p for p in self._out if p.seq < from_seq)
            self._rewind_to = from_seq if self._rewind_to is None else min(self._rewind_to, from_seq)
            self._rewind_response.append(response_id)
            self._flush_next = True
        self.stats.dropped_samples += dropped
        self.stats.flushed_packets += flushed
        # after any requests the rewind replays: a gesture of the interrupted response
        # does not play on over the silence
        self._requests.append(_Request("end_gesture"))
        self._pending_events.append(
            PacketEvent("interruption", {"from_seq": from_seq, "dropped_samples": dropped})
        )
        self._wake.set()
        return InterruptResult(from_seq, flushed, dropped, item_id, end_ms)

    def _first_rewindable(self) -> int:
        """Oldest seq the generator can still undo."""
        return self._next_seq - min(len(self._records), self.config.max_rollback_steps)

    def _played_position(self, response_id: str | None, playing: int) -> tuple[str | None, int | None]:
        """(item, ms heard) of the latest audio of ``response_id`` the user has heard."""
        frac = 1.0 if not self.realtime else self.played_seconds() / STEP_SECONDS - playing
        for rec in reversed(self._records):
            if rec.seq > playing:
                continue
            limit = SAMPLES_PER_STEP if rec.seq < playing else int(frac * SAMPLES_PER_STEP)
            for p in reversed(rec.pieces):
                if _of(p, response_id) and p.start < limit:
                    heard = min(p.audio.size, limit - p.start)
                    return p.item_id, _ms(p.item_offset + heard)
        return None, None

    async def _apply_rewind(self) -> None:
        from_seq = self._rewind_to
        assert from_seq is not None and self._session is not None
        self._rewind_to = None
        interrupted, self._rewind_response = self._rewind_response, []
        back = [r for r in self._records if r.seq >= from_seq]
        if not back:
            return
        n_advanced = sum(1 for r in back if r.advanced)
        if n_advanced:
            try:
                await self._session.rollback(n_advanced)
            except EchoAgentError as err:  # e.g. a remote that reconnected meanwhile
                log.warning("generator rollback of %d steps failed (%s); continuing", n_advanced, err)
                self.stats.generator_errors += 1
        for _ in back:
            self._records.pop()
        self._state = back[0].state_before
        # requests applied in the taken-back steps apply again at the regenerated one, and
        # the events they carried (transcripts, tool calls) ride on the regenerated packets
        self._requests = [q for r in back for q in r.requests] + self._requests
        self._pending_events = [e for r in back for e in r.carried] + self._pending_events
        keep = [
            p for r in back for p in r.pieces
            if not any(_of(p, rid) for rid in interrupted)
        ]
        self._queue.requeue_front(keep)
        self._next_seq = from_seq
        self._last_chunk = self._records[-1].packet.motion if self._records else None
        self.stats.rollbacks += 1

    # --- the step loop ----------------------------------------------------------------

    async def _wait(self, timeout: float | None) -> None:
        if self._wake.is_set():
            self._wake = anyio.Event()
            return
        if timeout is None:
            await self._wake.wait()
        elif timeout > 0:
            with anyio.move_on_after(timeout):
                await self._wake.wait()
        self._wake = anyio.Event()

    def _due(self) -> bool:
        """Has the look-ahead room for the next step?"""
        if not self.realtime:  # the consumer has taken `_consumed_seq`: it is playing
            return self._next_seq <= self._consumed_seq + 1 + self.lookahead
        if self._next_seq == 0:
            return True
        return self._next_seq <= max(self.playing_seq(), 0) + self.lookahead

    def _done(self) -> bool:
        return self._finishing and self._queue.samples == 0 and self._tail_steps <= 0

    async def _run(self) -> None:
        try:
            while not self._closed:
                if self._rewind_to is not None:
                    async with self._step_lock:
                        await self._apply_rewind()
                if self._done():
                    break
                if self._due():
                    if not self.realtime:
                        await anyio.wait_all_tasks_blocked()  # producers queue what they have
                        if self._rewind_to is not None:
                            continue
                    async with self._step_lock:
                        await self._generate(self._next_seq)
                    continue
                if self.realtime:
                    assert self._t0 is not None
                    wake_at = self._t0 + (self._next_seq - self.lookahead) * STEP_SECONDS
                    await self._wait(wake_at - self._clock())
                else:
                    await self._wait(None)
        except Exception as err:  # surfaced to the packet consumer
            self._error = err
            raise
        finally:
            self._output_done = True
            self._out_ready.set()

    def _apply_requests(
        self, state: _InputState, requests: list[_Request], seq: int, events: list[PacketEvent]
    ) -> _InputState:
        gesture, posture, music = state.gesture, state.posture, state.music
        for req in requests:
            if req.kind == "action" and req.action is not None:
                run = req.action
                end = seq + run.steps if run.kind == "gesture" else None
                run = replace(run, start_seq=seq, end_seq=end)
                old = gesture if run.kind == "gesture" else posture
                if old is not None and not (run.kind == "posture" and old.name == run.name):
                    events.append(PacketEvent("action_ended", {"action": old.name, "replaced_by": run.name}))
                if run.kind == "gesture":
                    gesture = run
                else:
                    posture = run
                events.append(PacketEvent(
                    "action_started",
                    {"action": run.name, "kind": run.kind, "seq": seq, "until_seq": end},
                ))
            elif req.kind == "music_start" and req.track is not None and req.audio is not None:
                music = self._player.start(music, req.track, req.audio)
                events.append(PacketEvent("music_started", {"title": req.track.title, "seq": seq}))
            elif req.kind == "end_gesture" and gesture is not None:
                events.append(_gesture_ended(gesture, posture, reason="interrupted"))
                gesture = None
            elif req.kind == "music_stop" and music.playing:
                events.append(PacketEvent("music_stopped", {"title": music.title, "seq": seq}))
                music = self._player.stop(music)
        if gesture is not None and gesture.end_seq is not None and seq >= gesture.end_seq:
            events.append(_gesture_ended(gesture, posture))
            gesture = None
        return _InputState(music, gesture, posture)

    async def _generate(self, seq: int) -> None:
        before = self._state
        requests, self._requests = self._requests, []
        events: list[PacketEvent] = []
        state = self._apply_requests(before, requests, seq, events)
        speech, pieces = self._queue.take(SAMPLES_PER_STEP)
        if not pieces and self._finishing:
            self._tail_steps -= 1
        music, music_state = self._player.render(state.music, speech)
        state = replace(state, music=music_state)
        audio = speech if music is None else np.clip(speech + music, -1.0, 1.0).astype(np.float32)
        running = state.gesture or state.posture
        control = Control(exemplar=running.exemplar) if running is not None else None

        self._in_progress = seq
        t_start = self._clock()
        advanced = True
        try:
            assert self._session is not None
            chunk = await self._session.step(audio, control)
        except EchoAgentError as err:  # GeneratorError, a remote's protocol error, ...
            log.warning("generator step %d failed, holding the pose: %s", seq, err)
            self.stats.generator_errors += 1
            advanced = False
            chunk = _hold(self._last_chunk)
            events.append(PacketEvent("generator_error", {"seq": seq, "message": str(err)}))
        finally:
            self._in_progress = None
        t_done = self._clock()
        self._state = state
        self._next_seq = seq + 1
        self._last_chunk = chunk
        if self._rewind_to is not None and self._rewind_to <= seq:
            # a barge-in arrived while this step ran: record it only to undo it exactly
            self._records.append(_StepRecord(seq, before, requests, pieces, advanced,
                                             Packet(seq, step_pts(seq), audio, chunk)))
            return
        self.stats.steps += 1
        self.stats.step_ms.append((t_done - t_start) * 1000.0)
        if self.realtime and self._t0 is not None:
            due = self._t0 + step_pts(seq)
            if t_done > due:
                late_ms = (t_done - due) * 1000.0
                self.stats.late_steps += 1
                self.stats.max_late_ms = max(self.stats.max_late_ms, late_ms)
                log.warning("step %d was %.1f ms late; the playout clock slips", seq, late_ms)
                events.append(PacketEvent("late_step", {"seq": seq, "late_ms": round(late_ms, 1)}))
                self._t0 += t_done - due
        if self._flush_next:
            events.insert(0, PacketEvent("flush", {"from_seq": seq}))
            self._flush_next = False
        carried, self._pending_events = self._pending_events, []
        events.extend(carried)
        packet = Packet(seq, step_pts(seq), audio, chunk, tuple(events))
        self._records.append(_StepRecord(seq, before, requests, pieces, advanced, packet, carried))
        if self._t0 is None:
            self._t0 = self._clock()
        for p in pieces:
            self.stats.audio_latency_ms.append((t_done - p.pushed_at) * 1000.0)
        self._out.append(packet)
        self._out_ready.set()

    # --- packets out ------------------------------------------------------------------

    def __aiter__(self) -> AsyncIterator[Packet]:
        return self.packets()

    async def packets(self) -> AsyncIterator[Packet]:
        """Packets in generation order (after a ``flush`` event, ``seq`` restarts lower)."""
        while True:
            # the virtual clock plays a packet once its look-ahead exists, as in real time
            if (
                self._out and not self.realtime and not self._output_done
                and self._next_seq < self._out[0].seq + 1 + self.lookahead and not self._done()
            ):
                self._out_ready = anyio.Event()
                self._wake.set()
                await self._out_ready.wait()
                continue
            if self._out:
                packet = self._out.popleft()
                if not self.realtime:
                    self._consumed_seq = max(self._consumed_seq, packet.seq)
                    self._wake.set()
                yield packet
                continue
            if self._error is not None:
                raise GeneratorError(f"the motion client stopped: {self._error}") from self._error
            if self._output_done or self._closed:
                return
            self._out_ready = anyio.Event()
            await self._out_ready.wait()


def _of(piece: _Segment, response_id: str | None) -> bool:
    return response_id is None or piece.response_id == response_id


def _ms(samples: int) -> int:
    return int(samples * 1000 // SAMPLE_RATE)


def _hold(last: MotionChunk | None) -> MotionChunk:
    """A step repeating the last frame (when the generator fails), so the stream goes on."""
    if last is None:
        root = np.tile(np.array([0.0, HIPS_HEIGHT, 0.0], np.float32), (FRAMES_PER_STEP, 1))
        rot = np.zeros((FRAMES_PER_STEP, NUM_JOINTS, 4), np.float32)
        rot[..., 0] = 1.0
    else:
        root = np.repeat(last.root_pos[-1:], FRAMES_PER_STEP, axis=0)
        rot = np.repeat(last.rotations[-1:], FRAMES_PER_STEP, axis=0)
    return MotionChunk(root, rot, np.zeros((FRAMES_PER_STEP, NUM_BLENDSHAPES), np.float32))


__all__ = ["AudioQueue", "ClientStats", "InterruptResult", "MotionClient"]
