"""`Avatar`: the embedding core. It owns a `MotionClient`, the tool registry and the sinks,
but not the agent connection, so any integration feeds it:

    async with Avatar(LocalGenerator(), sinks=[Recorder("out/")]) as avatar:
        avatar.push_audio(pcm, 16_000, response_id="r1")   # the agent's speech
        avatar.end_response("r1")                          # that response is complete
        avatar.user_speaking(True)                         # the user talks: it listens
        result = await avatar.call_tool("send_action", {"action": "thinking"})
        barge = await avatar.interrupt()                   # the user spoke
        async for packet in avatar.packets():              # after every sink has it
            ...

`AvatarSession` is this plus one `VoiceAgent`; the official-SDK bridges, Pipecat and LiveKit
are this plus their framework's callbacks. There is one wiring, not one per integration.

Threads. An SDK that calls from its own thread (ElevenLabs' does) may call `push_audio`,
`end_response`, `add_event`, `interrupt_threadsafe` and `call_tool_threadsafe` from there:
the call is handed to the avatar's event loop and runs there, never concurrently with it.
"""

from __future__ import annotations

import functools
import logging
import threading
import time
from collections.abc import AsyncIterator, Callable, Mapping, Sequence
from contextlib import AsyncExitStack
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeVar

import anyio
import anyio.abc
import anyio.from_thread
import anyio.lowlevel
import numpy.typing as npt

from echoagent.client import ClientStats, InterruptResult, MotionClient
from echoagent.constants import SAMPLE_RATE
from echoagent.generator.base import GeneratorConfig, MotionGenerator
from echoagent.packets import AnyPacketEvent, Packet, ToolAnswered, ToolCalled
from echoagent.sinks.base import Sink

if TYPE_CHECKING:
    from echoagent.audio.library import MusicLibrary
    from echoagent.tools import ToolRegistry, ToolResult

log = logging.getLogger("echoagent.avatar")
T = TypeVar("T")


@dataclass(frozen=True)
class BargeIn:
    """One handled interruption, with its timing (clock seconds)."""

    result: InterruptResult
    at: float  # when the interruption reached the avatar
    flushed_at: float  # when every sink had been told to flush


class Avatar:
    """See the module docstring.

    generator: any `MotionGenerator` (local, remote, fake).
    tools:     the `ToolRegistry` (default: built-ins + installed plugins); its action
               library is what `send_action` can play.
    sinks:     `Sink`s that receive every packet and every flush.
    realtime:  False runs as fast as the packets are consumed (offline rendering, tests).
    prefetch_exemplars: tokenize every action's exemplar in the background at start, so
               the first `send_action` of each starts at the very next step.
    """

    def __init__(
        self,
        generator: MotionGenerator,
        *,
        tools: ToolRegistry | None = None,
        sinks: Sequence[Sink] = (),
        config: GeneratorConfig | None = None,
        realtime: bool = True,
        lookahead: int = 1,
        music: MusicLibrary | None = None,
        tool_timeout: float = 10.0,
        tool_extras: Mapping[str, Any] | None = None,
        exemplar_loader: Callable[[str], Any] | None = None,
        prefetch_exemplars: bool = False,
    ) -> None:
        if tools is None:
            from echoagent.tools import default_registry

            tools = default_registry()
        self.tools = tools
        self.sinks = list(sinks)
        self.client = MotionClient(
            generator, config=config, realtime=realtime, lookahead=lookahead,
            actions=tools.actions, music=music, exemplar_loader=exemplar_loader,
        )
        self.tool_timeout = tool_timeout
        self.tool_extras = dict(tool_extras or {})
        self.prefetch_exemplars = prefetch_exemplars
        self.barge_ins: list[BargeIn] = []
        self.tool_failures = 0
        self.late_audio_dropped = 0  # chunks of interrupted responses that arrived late
        self.first_packet_at: float | None = None
        self._discard_from: int | None = None
        self._interrupted: set[str] = set()  # responses a barge-in ended: late audio is dropped
        self._context: Any = None
        self._stack: AsyncExitStack | None = None
        self._task_group: anyio.abc.TaskGroup | None = None
        self._token: anyio.lowlevel.EventLoopToken | None = None
        self._loop_thread: int | None = None
        self._closed = False

    # --- lifecycle --------------------------------------------------------------------

    async def __aenter__(self) -> Avatar:
        from echoagent.tools import ToolContext

        self._context = ToolContext(avatar=self, extras=self.tool_extras)
        async with AsyncExitStack() as stack:
            await stack.enter_async_context(self.client)
            tg = await stack.enter_async_context(anyio.create_task_group())
            stack.callback(tg.cancel_scope.cancel)
            if self.prefetch_exemplars:
                tg.start_soon(self.client.prefetch_exemplars)
            self._task_group = tg
            self._stack = stack.pop_all()
        self._token = anyio.lowlevel.current_token()
        self._loop_thread = threading.get_ident()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def aclose(self) -> None:
        """Stop the client and the avatar's tasks, close the sinks."""
        if self._closed:
            return
        self._closed = True
        stack, self._stack = self._stack, None
        if stack is not None:
            await stack.aclose()
        self._task_group = None
        with anyio.CancelScope(shield=True):
            for sink in self.sinks:
                try:
                    await sink.close()
                except Exception as err:
                    log.warning("error while closing a sink: %s", err)

    def start_soon(self, fn: Callable[..., Any], *args: Any) -> None:
        """Run ``fn(*args)`` in the avatar's task group (it lives until `aclose`)."""
        if self._task_group is None:
            raise RuntimeError("the avatar is not running (use `async with Avatar(...)`)")
        self._task_group.start_soon(fn, *args)

    # --- in: audio and events (any thread) ---------------------------------------------

    def push_audio(self, pcm: npt.ArrayLike, sample_rate: int = SAMPLE_RATE,
                   response_id: str | None = None, item_id: str | None = None) -> None:
        """The agent's speech: mono float32 in [-1, 1] or int16 PCM, at any rate. Audio of a
        response that a barge-in ended is dropped (it may still be on its way)."""
        audio = _as_float(pcm)
        self._on_loop(functools.partial(self._push, audio, sample_rate, response_id, item_id))

    def _push(self, audio: npt.NDArray[Any], sample_rate: int, response_id: str | None,
              item_id: str | None) -> None:
        if response_id is not None and response_id in self._interrupted:
            self.late_audio_dropped += 1
            return
        self.client.push_audio(audio, sample_rate, response_id=response_id, item_id=item_id)

    def end_response(self, response_id: str | None = None) -> None:
        """All of a response's audio has been pushed."""
        self._on_loop(functools.partial(self.client.end_response, response_id))

    def user_speaking(self, speaking: bool) -> None:
        """The user started (True) or stopped talking: meanwhile the avatar listens."""
        self._on_loop(functools.partial(self.client.user_speaking, speaking))

    def add_event(self, event: AnyPacketEvent) -> None:
        """Attach an event to the next packet (transcripts, notes)."""
        self._on_loop(functools.partial(self.client.add_event, event))

    def finish(self, tail_seconds: float = 0.0) -> None:
        """End the packet stream once queued audio and ``tail_seconds`` of silence played."""
        self._on_loop(functools.partial(self.client.finish, tail_seconds))

    def _on_loop(self, fn: Callable[[], T]) -> T:
        if self._token is None or threading.get_ident() == self._loop_thread:
            return fn()
        return anyio.from_thread.run_sync(fn, token=self._token)

    # --- barge-in and tools ------------------------------------------------------------

    async def interrupt(self, response_id: str | None = None) -> BargeIn:
        """Barge-in: flush the client and the sinks. The result says how much of the
        interrupted item was played (`InterruptResult.audio_end_ms`)."""
        at = time.monotonic()
        if response_id is not None:
            self._interrupted.add(response_id)
        result = self.client.interrupt(response_id)
        if result.flushed_packets:
            self._discard_from = result.from_seq
            for sink in self.sinks:
                await sink.on_flush(result.from_seq)
        barge = BargeIn(result, at, time.monotonic())
        self.barge_ins.append(barge)
        return barge

    def interrupt_threadsafe(self, response_id: str | None = None) -> BargeIn:
        """`interrupt` from a thread that is not the avatar's event loop."""
        assert self._token is not None, "the avatar is not running"
        return anyio.from_thread.run(self.interrupt, response_id, token=self._token)

    async def call_tool(self, name: str, arguments: dict[str, Any] | str,
                        call_id: str | None = None, *, announced: bool = False) -> ToolResult:
        """Validate and run a tool call through the registry, as dispatch does for an
        adapter: a bad call gets an error result (whose text goes back to the LLM), never
        an exception. The call and its result ride on the next packets (``announced``:
        the caller already attached the `ToolCalled` event when the call arrived)."""
        from echoagent.events import ToolCall
        from echoagent.tools import ToolResult, dispatch

        call_id = call_id or f"call_{time.monotonic_ns():x}"
        if not announced:
            self.client.add_event(ToolCalled(call_id, name, arguments))
        try:
            result = await dispatch(self.tools, ToolCall(call_id, name, arguments),
                                    context=self._context, timeout=self.tool_timeout)
        except Exception as err:  # dispatch never raises; belt and braces for plugin code
            log.exception("tool %s crashed the dispatcher", name)
            result = ToolResult(call_id, False, f"tool {name} failed: {err}")
        if not result.ok:
            self.tool_failures += 1
        self.client.add_event(ToolAnswered(call_id, name, result.ok, result.content))
        return result

    def call_tool_threadsafe(self, name: str, arguments: dict[str, Any] | str,
                             call_id: str | None = None) -> ToolResult:
        """`call_tool` from a thread that is not the avatar's event loop."""
        assert self._token is not None, "the avatar is not running"
        return anyio.from_thread.run(self.call_tool, name, arguments, call_id, token=self._token)

    # --- AvatarControl (what the built-in tools call) ---------------------------------

    async def send_action(self, action: str) -> dict[str, Any]:
        return {"status": "started", **(await self.client.send_action(action))}

    async def play_music(self, title: str | None = None) -> dict[str, Any]:
        return {"status": "playing", **(await self.client.play_music(title))}

    async def stop_music(self) -> dict[str, Any]:
        result = await self.client.stop_music()
        return {"status": "stopped" if result["stopped"] else "not_playing", **result}

    # --- packets out ------------------------------------------------------------------

    def __aiter__(self) -> AsyncIterator[Packet]:
        return self.packets()

    async def packets(self) -> AsyncIterator[Packet]:
        """Every packet, after the sinks have it. Ends when the client finishes."""
        async for packet in self.client:
            if self._discard_from is not None:
                if packet.flush_from() is not None:
                    self._discard_from = None
                elif packet.seq >= self._discard_from:
                    continue  # taken back by a barge-in while it was on its way
            if self.first_packet_at is None:
                self.first_packet_at = time.monotonic()
            for sink in self.sinks:
                await sink.on_packet(packet)
            yield packet

    async def run(self) -> None:
        """Drive the stream to its end, feeding only the sinks."""
        async for _ in self.packets():
            pass

    def played_position(self, response_id: str | None = None) -> tuple[str | None, int | None]:
        """(item, ms heard) of the latest agent audio played so far (see
        `MotionClient.played_position`): what an SDK's playback tracker wants to know."""
        return self.client.played_position(response_id)

    @property
    def stats(self) -> ClientStats:
        """The client's counters: steps, late steps, rollbacks, timings."""
        return self.client.stats


def _as_float(pcm: npt.ArrayLike) -> npt.NDArray[Any]:
    """int16 PCM (bytes or array) or float samples -> float32 in [-1, 1]."""
    import numpy as np

    if isinstance(pcm, bytes | bytearray | memoryview):
        if len(pcm) % 2:
            from echoagent.errors import AudioFormatError

            raise AudioFormatError(f"16-bit PCM needs an even number of bytes, got {len(pcm)}")
        return np.frombuffer(pcm, dtype="<i2").astype(np.float32) / 32768.0
    a = np.asarray(pcm)
    if a.dtype == np.int16:
        return a.astype(np.float32) / 32768.0
    return a.astype(np.float32, copy=False)


__all__ = ["Avatar", "BargeIn"]
