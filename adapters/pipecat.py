"""echoagent as a Pipecat avatar service: a frame processor after TTS (or after a
speech-to-speech service) and before the output transport, shaped like Pipecat's own
avatar services (Simli, HeyGen, Tavus)::

    avatar = EchoAvatarService(sinks=[Recorder("avatar-out")])
    avatar.register_tools(llm)                       # play_music, stop_music, send_action
    context = LLMContext(messages, tools=avatar.tools_schema())
    pipeline = Pipeline([transport.input(), stt, user_agg, llm, tts, avatar,
                         transport.output(), assistant_agg])

In: the bot's speech (`TTSAudioRawFrame` / `SpeechOutputAudioRawFrame`: int16, any rate,
mono or stereo, tagged with their ``context_id``), `TTSStoppedFrame` (that response's
audio is complete), `InterruptionFrame` (barge-in: the avatar is interrupted first, then
the frame goes on), `UserStartedSpeakingFrame` / `UserStoppedSpeakingFrame` (the avatar
listens in between; they go on), `EndFrame` / `CancelFrame` (close).

Out, when each packet becomes due on the avatar's clock: an `OutputTransportMessageFrame`
whose ``message`` is the packet as a renderer-stream message (``docs/avatar-stream.md``:
seq, pts, root, local joint rotations, face weights, the packet's audio), then the
packet's audio as a `TTSAudioRawFrame` at 24 kHz (the transport resamples). The transport
plays exactly the audio the motion was made from, and queues both in one order. Packets
without sound send only their message: continuous silence would keep Pipecat's
bot-speaking state on. Every other downstream frame keeps its place relative to the
audio: a frame that arrives after some speech is released after the packet that plays
the end of that speech (a `TTSStoppedFrame` too, so the bot stops speaking when the
avatar does, and the assistant aggregator sees each word when it is heard). An
interruption drops the held frames that Pipecat itself would drop (the interruptible
ones). Upstream and system frames pass at once.

The renderer needs the stream's ``hello`` before the packets: it is sent when the
pipeline starts; send `hello_frame()` again when a client connects.
"""

from __future__ import annotations

import asyncio
import logging
from collections import deque
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np

try:
    from pipecat.adapters.llm.schemas.function_schema import FunctionSchema
    from pipecat.adapters.llm.schemas.tools_schema import ToolsSchema
    from pipecat.frames.frames import (
        CancelFrame,
        EndFrame,
        Frame,
        InterruptionFrame,
        OutputAudioRawFrame,
        OutputTransportMessageFrame,
        OutputTransportMessageUrgentFrame,
        SpeechOutputAudioRawFrame,
        StartFrame,
        SystemFrame,
        TTSAudioRawFrame,
        TTSStoppedFrame,
        UserStartedSpeakingFrame,
        UserStoppedSpeakingFrame,
    )
    from pipecat.processors.frame_processor import FrameDirection
    from pipecat.services.ai_service import AIService
    from pipecat.services.settings import ServiceSettings
except ImportError as err:  # pragma: no cover - the message is the point
    raise ImportError(
        "adapters.pipecat needs Pipecat: pip install 'echoagent[pipecat]'"
    ) from err

from adapters._playout import DEFAULT_LEAD, Playout, avatar_or_build
from echoagent.avatar.stream import (
    end_message,
    flush_message,
    hello_message,
    packet_message,
    pcm16,
)
from echoagent.constants import SAMPLE_RATE
from echoagent.embed import Avatar
from echoagent.generator.base import MotionGenerator
from echoagent.packets import Packet
from echoagent.sinks.base import Sink
from echoagent.tools import ToolRegistry
from echoagent.tools._spec import inline_refs, strip_meta

log = logging.getLogger("echoagent.pipecat")

SPEECH_FRAMES = (TTSAudioRawFrame, SpeechOutputAudioRawFrame)


class EchoAvatarService(AIService):  # type: ignore[misc,unused-ignore]
    """See the module docstring.

    generator: any `MotionGenerator` (default: the bundled reference model).
    avatar:    an `Avatar` you built yourself (then ``generator``, ``sinks`` and the
               other `Avatar` options must not be given).
    sinks:     echoagent sinks that also get every packet (a `Recorder`, a viewer).
    lead:      emit each packet this many seconds before it is due (default 40 ms, so
               the transport's queue never runs dry between packets; 0: exactly when).
    message_format: "plain" sends each stream message as the transport message; "rtvi"
               wraps it as an RTVI server message (``{"label": "rtvi-ai", "type":
               "server-message", "data": ...}``), what Pipecat's client SDKs hand to
               ``onServerMessage``.
    drain_timeout: on `EndFrame`, how long past the queued audio to wait for it to play.
    Other keywords go to `Avatar` (``tools=``, ``realtime=``, ``lookahead=`` ...).
    """

    def __init__(
        self,
        generator: MotionGenerator | None = None,
        *,
        avatar: Avatar | None = None,
        sinks: Sequence[Sink] = (),
        lead: float = DEFAULT_LEAD,
        drain_timeout: float = 5.0,
        message_format: Literal["plain", "rtvi"] = "plain",
        avatar_options: Mapping[str, Any] | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(settings=ServiceSettings(model=None), **kwargs)
        avatar = avatar_or_build(avatar, generator, sinks, avatar_options)
        self.avatar = avatar
        self.playout = Playout(avatar, lead=lead)
        self.drain_timeout = drain_timeout
        if message_format not in ("plain", "rtvi"):
            raise ValueError(f"message_format must be 'plain' or 'rtvi', got {message_format!r}")
        self.message_format = message_format
        self.packets_out = 0
        self.audio_frames_out = 0
        self.frames_held = 0
        self.frames_dropped = 0  # held frames an interruption dropped, as Pipecat would
        self._held: deque[tuple[int, Frame]] = deque()  # (release after seq, frame)
        self._contexts: deque[tuple[str, int]] = deque()  # (context, seq of its last audio)
        self._audio_until = -1  # the packet that will hold the last audio pushed so far
        self._last_emitted = -1
        self._unnamed = 0
        self._current: str | None = None  # context of frames that come without one
        self._ready = asyncio.Event()
        self._started = asyncio.Event()
        self._done = asyncio.Event()
        self._task: asyncio.Task[None] | None = None
        self._error: Exception | None = None

    # --- Pipecat lifecycle ------------------------------------------------------------

    def can_generate_metrics(self) -> bool:
        return False

    async def start(self, frame: StartFrame) -> None:
        await super().start(frame)
        if self._task is None:
            self._task = self.create_task(self._run(), name="echoagent-avatar")
            ready = asyncio.ensure_future(self._ready.wait())
            done = asyncio.ensure_future(self._done.wait())
            await asyncio.wait({ready, done}, return_when=asyncio.FIRST_COMPLETED)
            ready.cancel()
            done.cancel()
            if self._error is not None:
                await self.push_error(f"the avatar did not start: {self._error}",
                                      exception=self._error)

    async def stop(self, frame: EndFrame) -> None:
        """EndFrame: play what is queued, then close (the sinks write their files)."""
        await super().stop(frame)
        if self._task is None or self._done.is_set():
            return
        self.avatar.finish()
        budget = self.avatar.client.queued_seconds + self.drain_timeout + self.playout.lead + 1.0
        try:
            await asyncio.wait_for(self._done.wait(), budget)
        except TimeoutError:
            log.warning("the avatar did not drain in %.1f s; closing it", budget)
            await self.cancel_task(self._task)
        await self._release(None)
        await self.push_frame(OutputTransportMessageFrame(message=self._wrap(end_message(self._last_emitted))))

    async def cancel(self, frame: CancelFrame) -> None:
        await super().cancel(frame)
        if self._task is not None and not self._done.is_set():
            await self.cancel_task(self._task)
        self._held.clear()

    async def cleanup(self) -> None:
        await super().cleanup()  # type: ignore[no-untyped-call,unused-ignore]
        if self._task is not None and not self._done.is_set():
            await self.cancel_task(self._task)

    async def _run(self) -> None:
        try:
            async with self.avatar:
                self._ready.set()
                await self._started.wait()  # StartFrame and hello are downstream
                async for packet, epoch in self.playout.packets():
                    async with self.playout.lock:
                        if self.playout.stale(packet, epoch):
                            self.playout.withheld += 1
                            continue
                        await self._emit(packet)
        except Exception as err:  # the pipeline goes on without the avatar
            self._error = _root_cause(err)
            started = self._ready.is_set()
            self._done.set()
            log.exception("the avatar stopped")
            await self._release(None)  # nothing is held for it any more; speech now passes
            if started:  # (start() reports a failure to start)
                await self.push_error(f"the echoagent avatar stopped: {self._error}",
                                      exception=self._error)
        finally:
            self._done.set()

    # --- frames in --------------------------------------------------------------------

    async def process_frame(self, frame: Frame, direction: FrameDirection) -> None:
        await super().process_frame(frame, direction)
        if direction is FrameDirection.UPSTREAM:
            await self.push_frame(frame, direction)
        elif isinstance(frame, InterruptionFrame):
            from_seq = await self._interrupt()
            await self.push_frame(frame, direction)
            if from_seq is not None:
                await self.push_frame(OutputTransportMessageUrgentFrame(
                    message=self._wrap(flush_message(from_seq))))
        elif isinstance(frame, SPEECH_FRAMES) and self._running:
            self._push_speech(frame)
        elif isinstance(frame, TTSStoppedFrame) and self._running:
            self._end_speech(frame.context_id)
            await self._hold(frame)
        elif isinstance(frame, (UserStartedSpeakingFrame, UserStoppedSpeakingFrame)):
            if self._running:  # the avatar listens while the user talks
                self.avatar.user_speaking(isinstance(frame, UserStartedSpeakingFrame))
            await self.push_frame(frame, direction)
        elif isinstance(frame, StartFrame):
            await self.push_frame(frame, direction)
            if self._running:
                await self.push_frame(self.hello_frame())
            self._started.set()
        elif isinstance(frame, (EndFrame, SystemFrame)):
            await self.push_frame(frame, direction)
        else:
            await self._hold(frame)

    @property
    def _running(self) -> bool:
        return self._ready.is_set() and not self._done.is_set()

    def _context_of(self, context_id: str | None) -> str:
        if context_id is not None:
            return str(context_id)
        if self._current is None:
            self._unnamed += 1
            self._current = f"pipecat-{self._unnamed}"
        return self._current

    def _push_speech(self, frame: OutputAudioRawFrame) -> None:
        context = self._context_of(getattr(frame, "context_id", None))
        channels = max(1, int(frame.num_channels))
        pcm = np.frombuffer(frame.audio, dtype="<i2")
        if pcm.size % channels:
            log.warning("dropped an audio frame of %d bytes for %d channels", len(frame.audio), channels)
            return
        if channels > 1:
            pcm = pcm.reshape(-1, channels).mean(axis=1).astype(np.int16)
        if pcm.size == 0:
            return
        self.avatar.push_audio(pcm, int(frame.sample_rate), response_id=context)
        self._note_audio(context)

    def _end_speech(self, context_id: str | None) -> None:
        context = self._context_of(context_id)
        self.avatar.end_response(context)
        self._note_audio(context)
        if context_id is None or context_id == self._current:
            self._current = None

    def _note_audio(self, context: str) -> None:
        seq = self.playout.last_audio_seq()
        self._audio_until = max(self._audio_until, seq)
        if self._contexts and self._contexts[-1][0] == context:
            self._contexts[-1] = (context, max(self._contexts[-1][1], seq))
        else:
            self._contexts.append((context, seq))

    async def _hold(self, frame: Frame) -> None:
        """Forward ``frame`` once the audio that came before it has been emitted."""
        if not self._held and self._audio_until <= self._last_emitted:
            await self.push_frame(frame)
            return
        self.frames_held += 1
        self._held.append((self._audio_until, frame))

    async def _interrupt(self) -> int | None:
        """Barge-in: flush the avatar (if it has speech to drop) and the held frames.
        Returns the seq the renderer must flush from (None: nothing was taken back)."""
        if not self._running:
            return None
        async with self.playout.lock:
            from_seq = None
            if self._contexts or self._audio_until > self._last_emitted:
                barge = await self.avatar.interrupt()
                self.playout.interrupted(barge)
                if barge.result.flushed_packets:
                    from_seq = barge.result.from_seq
            self._contexts.clear()
            self._current = None
            self._audio_until = -1
            if from_seq is not None:
                self._last_emitted = from_seq - 1  # the regenerated packets start there
            kept: deque[tuple[int, Frame]] = deque()
            for _, held in self._held:
                if held.interruptible:
                    self.frames_dropped += 1
                else:
                    kept.append((-1, held))
            self._held = kept
        await self._release(self._last_emitted)
        return from_seq

    # --- frames out -------------------------------------------------------------------

    def hello_frame(self) -> OutputTransportMessageUrgentFrame:
        """The stream's ``hello`` (skeleton, blendshape names, rates) as a transport message."""
        return OutputTransportMessageUrgentFrame(
            message=self._wrap(hello_message("json", list(self.avatar.tools.actions.names()))))

    def _wrap(self, message: dict[str, Any]) -> dict[str, Any]:
        """The message as the transport sends it: as is, or as an RTVI server message."""
        if self.message_format == "rtvi":
            return {"label": "rtvi-ai", "type": "server-message", "data": message}
        return message

    async def _emit(self, packet: Packet) -> None:
        await self.push_frame(OutputTransportMessageFrame(message=self._wrap(packet_message(packet))))
        self.packets_out += 1
        while self._contexts and self._contexts[0][1] < packet.seq:
            self._contexts.popleft()  # that speech has played
        if np.any(packet.audio):
            context = self._contexts[0][0] if self._contexts else None
            data = pcm16(packet.audio).tobytes()  # the same samples as the message carries
            if context is not None:
                audio: OutputAudioRawFrame = TTSAudioRawFrame(
                    audio=data, sample_rate=SAMPLE_RATE, num_channels=1, context_id=context)
            else:  # music without speech: played, but it is not the bot speaking
                audio = OutputAudioRawFrame(audio=data, sample_rate=SAMPLE_RATE, num_channels=1)
            await self.push_frame(audio)
            self.audio_frames_out += 1
        self._last_emitted = packet.seq
        await self._release(packet.seq)

    async def _release(self, upto: int | None) -> None:
        """Forward the held frames due by packet ``upto`` (None: all), in order."""
        while self._held and (upto is None or self._held[0][0] <= upto):
            _, frame = self._held.popleft()
            await self.push_frame(frame)

    # --- tools ------------------------------------------------------------------------

    @property
    def registry(self) -> ToolRegistry:
        return self.avatar.tools

    def function_schemas(self) -> list[FunctionSchema]:
        """The avatar's tools as Pipecat `FunctionSchema`s."""
        out = []
        for spec in self.registry:
            params = strip_meta(inline_refs(spec.parameters))
            out.append(FunctionSchema(
                name=spec.name, description=spec.description,
                properties=dict(params.get("properties", {})),
                required=list(params.get("required", [])),
            ))
        return out

    def tools_schema(self, extra: Sequence[FunctionSchema] = ()) -> ToolsSchema:
        """A `ToolsSchema` for the `LLMContext`: your own tools (``extra``) plus the avatar's."""
        return ToolsSchema(standard_tools=[*extra, *self.function_schemas()])

    def register_tools(self, llm: Any) -> list[str]:
        """Register every avatar tool on the LLM service (`LLMService.register_function`).
        Each call runs through the avatar's dispatch: an invalid call gets the error text
        as its result, so the LLM can correct itself. Returns the names registered."""
        names = []
        for spec in self.registry:
            llm.register_function(spec.name, self._handle_function_call)
            names.append(spec.name)
        return names

    async def _handle_function_call(self, params: Any) -> None:
        if not self._running:
            await params.result_callback(
                f"tool {params.function_name} failed: the avatar is not running")
            return
        arguments = params.arguments
        args: dict[str, Any] | str = dict(arguments) if isinstance(arguments, Mapping) else str(arguments)
        result = await self.avatar.call_tool(params.function_name, args, params.tool_call_id)
        await params.result_callback(result.content)


def _root_cause(err: Exception) -> Exception:
    """The one error inside (nested) task-group exception groups."""
    while isinstance(err, ExceptionGroup) and len(err.exceptions) == 1:
        inner = err.exceptions[0]
        if not isinstance(inner, Exception):
            break
        err = inner
    return err


__all__ = ["EchoAvatarService"]
