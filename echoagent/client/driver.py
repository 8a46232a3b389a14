"""`MotionClient`: the motion-generator client (playout clock, audio queue, exemplars, barge-in).

It feeds a `MotionGenerator` one step (6400 samples at 24 kHz) at a time and yields
`Packet`s whose audio is exactly the audio their frames were generated from:

    agent audio (any rate) ─▶ queue ─┐
                                     ├─ speech + music (ducked) ─▶ generator.step ─▶ Packet
    silence when the agent is quiet ─┘                ▲ control: the running action's exemplar

The parts, each in its own module of `echoagent.client`:

* `audio_queue`: the agent's speech, resampled to 24 kHz and tagged by response/item;
* `timeline`: the requests (`send_action`, `play_music`, `stop_music`, a barge-in's end of
  the gesture) as a pure reducer applied at step boundaries;
* `clock`: real time (`WallClock`) or consumer-paced (`ConsumerClock`) playout;
* `rollback`: what each step consumed, and `plan_barge_in`;
* `exemplars`: each action's exemplar, tokenized once;
* this module: the thin async driver that steps the generator and emits packets.

The client keeps ``lookahead`` packets generated ahead of the one playing (default 1 step:
enough to hide compute jitter, no more). Requests take effect at the first step that
starts after them; the packet of that step carries the ``action_started`` /
``music_started`` event, and the call returns that step's pts.

Barge-in (`interrupt`): queued audio of the interrupted response is dropped; packets past
the playout position are taken back (the generator rolls back those steps; music position
and action state rewind to that point, requests applied in them are applied again); the
next packet carries a ``flush`` event; a running gesture ends there (it belonged to the
interrupted response; a posture stays); the stream continues on silence so the avatar
settles to idle. `interrupt` itself is synchronous, so the flush is immediate. In real
time, a barge-in that comes too late in a packet to regenerate the next one before its
pts (less than two recent step times and a margin left) takes back from the packet after
it instead: that packet plays as made (and counts as heard), and the clock never slips.
"""

from __future__ import annotations

import itertools
import logging
import math
import time
import warnings
from collections import deque
from collections.abc import AsyncIterator, Callable, Sequence
from contextlib import AsyncExitStack
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import anyio
import anyio.abc
import numpy as np
import numpy.typing as npt

from echoagent.audio.player import MusicPlayer
from echoagent.client.audio_queue import AudioIntake, AudioQueue
from echoagent.client.clock import PlayoutClock, make_clock
from echoagent.client.exemplars import ExemplarCache
from echoagent.client.rollback import InterruptResult, RollbackLog, StepRecord, plan_barge_in
from echoagent.client.timeline import (
    EndGesture,
    Request,
    StartMusic,
    StepState,
    StopMusic,
    UserSpeaking,
    action_result,
    apply_requests,
    music_title_after,
    start_action,
)
from echoagent.constants import LISTEN_EXEMPLAR, LISTEN_GUIDANCE, NUM_BLENDSHAPES, SAMPLE_RATE
from echoagent.errors import ConfigurationError, EchoAgentError, GeneratorError
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorSession,
    MotionChunk,
    MotionGenerator,
)
from echoagent.motion.skeleton import HIPS_HEIGHT, NUM_JOINTS
from echoagent.packets import AnyPacketEvent, Flush, GeneratorFailed, Interrupted, LateStep, Packet

if TYPE_CHECKING:
    from echoagent.audio.library import MusicLibrary
    from echoagent.tools import ActionLibrary

log = logging.getLogger("echoagent.client")
FloatArray = npt.NDArray[np.float32]
# a barge-in this close to the next packet's pts (plus two recent steps) lets that packet play
REGENERATE_MARGIN_SECONDS = 0.015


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
    def percentile(values: Sequence[float] | deque[float], q: float) -> float:
        """The ``q``-th percentile (NaN for no values): the one helper stats and reports use."""
        return float(np.percentile(np.asarray(values, dtype=np.float64), q)) if len(values) else math.nan


@dataclass
class _Rewind:
    """A barge-in's pending rollback, applied by the driver before its next step."""

    from_seq: int
    responses: list[str | None]  # the interrupted responses: their audio is not re-queued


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
    listen_exemplar: the clip reference sent while the user talks (`user_speaking`) over a
                quiet step, when the generator was trained to follow it
                (`GeneratorInfo.listens`); None turns listening off.
    clock:      ``() -> seconds``, the time source of the playout clock.

    The client is entered and left with ``async with`` in one task; `run` is the step
    loop for callers that own a task group themselves (``await tg.start(client.run)``).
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
        listen_exemplar: str | None = LISTEN_EXEMPLAR,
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
        self.lookahead = lookahead
        self.step = self.config.step  # 8 frames, or 4 (GeneratorConfig.step_frames)
        self.clock: PlayoutClock = make_clock(realtime, clock, self.step)
        self.exemplars = ExemplarCache(generator, actions, exemplar_loader)
        self.listen_exemplar = listen_exemplar
        self._listen: Exemplar | None = None  # tokenized when the session opens
        self.stats = ClientStats()
        self._music_library = music
        self._player = player or MusicPlayer()
        self._queue = AudioQueue()
        self._intake = AudioIntake(self._queue)
        self._log = RollbackLog(max(64, self.config.max_rollback_steps))
        self._state = StepState(music=self._player.initial_state())
        self._requests: list[Request] = []
        self._pending_events: list[AnyPacketEvent] = []
        self._out: deque[Packet] = deque()
        self._next_seq = 0
        self._in_progress: int | None = None
        self._rewind: _Rewind | None = None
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
        self._stack: AsyncExitStack | None = None
        self._owner: int | None = None

    @property
    def realtime(self) -> bool:
        return self.clock.realtime

    # --- lifecycle --------------------------------------------------------------------

    async def __aenter__(self) -> MotionClient:
        if self._stack is not None or self._closed:
            raise RuntimeError("a MotionClient runs once")
        async with AsyncExitStack() as stack:
            tg = await stack.enter_async_context(anyio.create_task_group())
            stack.callback(tg.cancel_scope.cancel)  # on exit: stop the loop, then leave the group
            await tg.start(self.run)
            self._stack = stack.pop_all()
        self._owner = anyio.get_current_task().id
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def start(self) -> None:
        """Deprecated: use ``async with MotionClient(...)`` (then `aclose` in the same task)."""
        warnings.warn("MotionClient.start() is deprecated; use `async with MotionClient(...)`",
                      DeprecationWarning, stacklevel=2)
        await self.__aenter__()

    async def run(self, *, task_status: anyio.abc.TaskStatus[None] = anyio.TASK_STATUS_IGNORED) -> None:
        """Open the generator session and run the step loop until `aclose` (or `finish`)."""
        self._session = await self.generator.open(self.config)
        if self.listen_exemplar is not None and self.generator.info.listens:
            self._listen = await self.exemplars.load_ref("listen", self.listen_exemplar)
        task_status.started()
        try:
            await self._loop()
        finally:
            self._output_done = True
            self._out_ready.set()
            with anyio.CancelScope(shield=True):
                try:
                    await self._session.close()
                except Exception as err:  # a remote that is already gone
                    log.debug("generator session close failed: %s", err)

    async def aclose(self) -> None:
        """Stop generating; the packet iterator ends after what is buffered."""
        if self._closed:
            return
        self._closed = True
        self._wake.set()
        stack, self._stack = self._stack, None
        if stack is not None:
            if anyio.get_current_task().id != self._owner:
                raise RuntimeError("close a MotionClient in the task that entered it")
            await stack.aclose()
        self._output_done = True
        self._out_ready.set()

    def finish(self, tail_seconds: float = 0.0) -> None:
        """End the stream once queued audio has played, then ``tail_seconds`` of silence."""
        self._finishing = True
        self._tail_steps = math.ceil(tail_seconds / self.step.seconds - 1e-9)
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
        audio = np.asarray(pcm, dtype=np.float32).reshape(-1)
        self._intake.push(audio, int(sample_rate), response_id, item_id, self.clock.now())
        self._wake.set()

    def end_response(self, response_id: str | None = None) -> None:
        """The agent finished a response: flush the resampler tails of its audio."""
        self._intake.end_response(response_id, self.clock.now())
        self._wake.set()

    def user_speaking(self, speaking: bool) -> None:
        """The user started (True) or stopped talking, from the step after this call: on
        the steps in between without agent speech or music the generator gets the
        listening exemplar (small nods, calm hands) unless an action runs."""
        self._request(UserSpeaking(bool(speaking)))

    def add_event(self, event: AnyPacketEvent) -> None:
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
        return nxt if self._rewind is None else min(nxt, self._rewind.from_seq)

    def playing_seq(self) -> int:
        """Seq of the packet playing now (-1 before the first)."""
        return self.clock.playing_seq()

    def played_seconds(self) -> float:
        """Playout position in seconds on the session clock."""
        return self.clock.played_seconds()

    def played_position(self, response_id: str | None = None) -> tuple[str | None, int | None]:
        """(item, ms of it heard) of the latest agent audio the user has heard so far (of
        ``response_id``; None: of any response), or (None, None) before any. What a
        playback tracker reports; `interrupt` reports the same at a barge-in."""
        playing = self.clock.playing_seq()
        return self._log.played_position(response_id, playing, self.clock.fraction_played(playing))

    # --- actions ----------------------------------------------------------------------

    async def exemplar_for(self, name: str) -> Exemplar:
        """The exemplar tokens of action ``name``: tokenized once, then cached."""
        return await self.exemplars.get(name)

    async def prefetch_exemplars(self, names: list[str] | None = None) -> int:
        """Tokenize the exemplars of ``names`` (default: every action) ahead of time, so a
        first `send_action` needs no tokenizing. Returns how many are cached."""
        return await self.exemplars.prefetch(names)

    async def send_action(self, name: str) -> dict[str, Any]:
        """Start action ``name`` at the next step; returns its kind, seq and pts."""
        action = self.exemplars.action(name)
        request = start_action(name, action.kind, action.duration_s,
                               await self.exemplars.get(name), self.step)
        return action_result(request, self._request(request), self.step)

    def _request(self, request: Request) -> int:
        self._requests.append(request)
        self._wake.set()
        return self.next_seq

    @property
    def current_action(self) -> str | None:
        """The running gesture, else the posture (None: neither)."""
        running = self._state.running
        return running.name if running is not None else None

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
        seq = self._request(StartMusic(track, audio))
        return {
            "title": track.title,
            "genre": track.genre,
            "bpm": track.bpm,
            "seq": seq,
            "starts_at_pts": round(self.step.pts(seq), 6),
        }

    async def stop_music(self) -> dict[str, Any]:
        """Fade the music out from the next step."""
        title = self.music_title
        seq = self._request(StopMusic())
        return {"stopped": title, "seq": seq, "at_pts": round(self.step.pts(seq), 6)}

    @property
    def music_title(self) -> str | None:
        """What is (or is about to be) playing, after pending requests."""
        return music_title_after(self._state, self._requests)

    # --- barge-in ---------------------------------------------------------------------

    def interrupt(self, response_id: str | None = None) -> InterruptResult:
        """Barge-in (see the module docstring). ``response_id`` None: all queued speech."""
        playing = self.clock.playing_seq()
        fraction = self.clock.fraction_played(playing)
        if self.clock.realtime and playing >= 0 \
                and (1.0 - fraction) * self.step.seconds < self._regenerate_seconds():
            # too close to the next packet's pts to regenerate it in time: it plays as
            # made, and the barge-in takes back from the one after (no slip of the clock)
            playing, fraction = playing + 1, 1.0
        last = self._in_progress if self._in_progress is not None else self._next_seq - 1
        result = plan_barge_in(
            self._log, self._queue, response_id=response_id, playing=playing,
            fraction=fraction, last_started=last,
            first_rewindable=self._next_seq - min(len(self._log), self.config.max_rollback_steps),
        )
        self._queue.drop(response_id)
        self._intake.forget(response_id)
        if result.flushed_packets:
            self._out = deque(p for p in self._out if p.seq < result.from_seq)
            if self._rewind is None:
                self._rewind = _Rewind(result.from_seq, [response_id])
            else:
                self._rewind.from_seq = min(self._rewind.from_seq, result.from_seq)
                self._rewind.responses.append(response_id)
            self._flush_next = True
        self.stats.dropped_samples += result.dropped_samples
        self.stats.flushed_packets += result.flushed_packets
        # after any requests the rewind replays: a gesture of the interrupted response
        # does not play on over the silence
        self._requests.append(EndGesture())
        self._pending_events.append(Interrupted(result.from_seq, result.dropped_samples))
        self._wake.set()
        return result

    def _regenerate_seconds(self) -> float:
        """How long a barge-in's rollback plus the first regenerated step may take: twice
        the slowest of the recent steps (a remote generator pays a round trip for each)
        and a margin for the scheduler."""
        recent = list(itertools.islice(reversed(self.stats.step_ms), 16))
        return REGENERATE_MARGIN_SECONDS + 2.0 * max(recent, default=0.0) / 1000.0

    async def _apply_rewind(self, rewind: _Rewind) -> None:
        assert self._session is not None
        back = self._log.take_back(rewind.from_seq)
        if not back:
            return
        n_advanced = sum(1 for r in back if r.advanced)
        if n_advanced:
            try:
                await self._session.rollback(n_advanced)
            except EchoAgentError as err:  # e.g. a remote that reconnected meanwhile
                log.warning("generator rollback of %d steps failed (%s); continuing", n_advanced, err)
                self.stats.generator_errors += 1
        self._state = back[0].state_before
        # requests applied in the taken-back steps apply again at the regenerated one, and
        # the events they carried (transcripts, tool calls) ride on the regenerated packets
        self._requests = [q for r in back for q in r.requests] + self._requests
        self._pending_events = [e for r in back for e in r.carried] + self._pending_events
        keep = [p for r in back for p in r.pieces
                if not any(p.of(rid) for rid in rewind.responses)]
        self._queue.requeue_front(keep)
        self._next_seq = rewind.from_seq
        last = self._log.last_packet
        self._last_chunk = last.motion if last is not None else None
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

    def _done(self) -> bool:
        return self._finishing and self._queue.samples == 0 and self._tail_steps <= 0

    async def _loop(self) -> None:
        try:
            while not self._closed:
                if self._rewind is not None:
                    rewind, self._rewind = self._rewind, None
                    async with self._step_lock:
                        await self._apply_rewind(rewind)
                if self._done():
                    break
                if self.clock.has_room(self._next_seq, self.lookahead):
                    await self.clock.settle()
                    if self._rewind is not None:
                        continue
                    async with self._step_lock:
                        await self._generate(self._next_seq)
                    continue
                await self._wait(self.clock.seconds_until_room(self._next_seq, self.lookahead))
        except Exception as err:  # surfaced to the packet consumer
            self._error = err
            raise

    async def _step_generator(self, seq: int, audio: FloatArray, control: Control | None,
                              events: list[AnyPacketEvent]) -> tuple[MotionChunk, bool]:
        """One generator step; a failing one holds the last pose (the stream goes on)."""
        assert self._session is not None
        self._in_progress = seq
        try:
            return await self._session.step(audio, control), True
        except EchoAgentError as err:  # GeneratorError, a remote's protocol error, ...
            log.warning("generator step %d failed, holding the pose: %s", seq, err)
            self.stats.generator_errors += 1
            events.append(GeneratorFailed(seq, str(err)))
            return _hold(self._last_chunk, self.step.frames), False
        finally:
            self._in_progress = None

    async def _generate(self, seq: int) -> None:
        before = self._state
        requests, self._requests = self._requests, []
        state, events = apply_requests(before, requests, seq, self._player)
        speech, pieces = self._queue.take(self.step.samples)
        if not pieces and self._finishing:
            self._tail_steps -= 1
        music, music_state = self._player.render(state.music, speech)
        state = replace(state, music=music_state)
        audio = speech if music is None else np.clip(speech + music, -1.0, 1.0).astype(np.float32)
        control = self._control(state, listening=not pieces and music is None)

        t_start = self.clock.now()
        chunk, advanced = await self._step_generator(seq, audio, control, events)
        t_done = self.clock.now()
        self._state = state
        self._next_seq = seq + 1
        self._last_chunk = chunk
        if self._rewind is not None and self._rewind.from_seq <= seq:
            # a barge-in arrived while this step ran: record it only to undo it exactly
            self._log.append(StepRecord(seq, before, requests, pieces, advanced,
                                        Packet(seq, self.step.pts(seq), audio, chunk)))
            return
        self.stats.steps += 1
        self.stats.step_ms.append((t_done - t_start) * 1000.0)
        late_ms = self.clock.step_done(seq, t_done)
        if late_ms is not None:
            self.stats.late_steps += 1
            self.stats.max_late_ms = max(self.stats.max_late_ms, late_ms)
            log.warning("step %d was %.1f ms late; the playout clock slips", seq, late_ms)
            events.append(LateStep(seq, round(late_ms, 1)))
        if self._flush_next:
            events.insert(0, Flush(seq))
            self._flush_next = False
        carried, self._pending_events = self._pending_events, []
        events.extend(carried)
        packet = Packet(seq, self.step.pts(seq), audio, chunk, tuple(events))
        self._log.append(StepRecord(seq, before, requests, pieces, advanced, packet, carried))
        for p in pieces:
            self.stats.audio_latency_ms.append((t_done - p.pushed_at) * 1000.0)
        self._out.append(packet)
        self._out_ready.set()

    def _control(self, state: StepState, listening: bool) -> Control | None:
        """The running action's exemplar; else, while the user talks over a quiet step,
        the listening one; else none."""
        running = state.running
        if running is not None:
            return Control(exemplar=running.exemplar)
        if listening and state.user_speaking and self._listen is not None:
            return Control(exemplar=self._listen, guidance=LISTEN_GUIDANCE)
        return None

    # --- packets out ------------------------------------------------------------------

    def __aiter__(self) -> AsyncIterator[Packet]:
        return self.packets()

    async def packets(self) -> AsyncIterator[Packet]:
        """Packets in generation order (after a ``flush`` event, ``seq`` restarts lower)."""
        while True:
            if (
                self._out and not self._output_done and not self._done()
                and self.clock.holds_back(self._out[0].seq, self._next_seq, self.lookahead)
            ):
                self._out_ready = anyio.Event()
                self._wake.set()
                await self._out_ready.wait()
                continue
            if self._out:
                packet = self._out.popleft()
                self.clock.packet_taken(packet.seq)
                self._wake.set()
                yield packet
                continue
            if self._error is not None:
                raise GeneratorError(f"the motion client stopped: {self._error}") from self._error
            if self._output_done or self._closed:
                return
            self._out_ready = anyio.Event()
            await self._out_ready.wait()


def _hold(last: MotionChunk | None, frames: int) -> MotionChunk:
    """A step repeating the last frame (when the generator fails), so the stream goes on."""
    if last is None:
        root = np.tile(np.array([0.0, HIPS_HEIGHT, 0.0], np.float32), (frames, 1))
        rot = np.zeros((frames, NUM_JOINTS, 4), np.float32)
        rot[..., 0] = 1.0
    else:
        root = np.repeat(last.root_pos[-1:], frames, axis=0)
        rot = np.repeat(last.rotations[-1:], frames, axis=0)
    return MotionChunk(root, rot, np.zeros((frames, NUM_BLENDSHAPES), np.float32))
