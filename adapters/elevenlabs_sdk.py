"""An avatar for a conversation run by ElevenLabs' official Python SDK (``elevenlabs``).

The SDK's `Conversation` / `AsyncConversation` take an audio interface; wrap the one you
use (for example the SDK's `DefaultAudioInterface`) and register the avatar's tools:

    audio = AvatarAudioInterface(DefaultAudioInterface(), generator, sinks=[LiveViewer()])
    conversation = Conversation(client, agent_id, requires_auth=True, audio_interface=audio,
                                client_tools=audio.register_tools(ClientTools()))

* The microphone passes through unchanged (the wrapped interface's ``start`` gets the
  SDK's callback).
* The agent's audio (``output``: 16-bit PCM at the agent's output format, which the SDK
  does not tell the interface: ``output_format``, default the SDK's ``pcm_16000``) goes
  into the avatar; what the wrapped interface plays is each packet's audio, handed over as
  the packet plays, so sound and motion stay in sync.
* ``interrupt`` (the SDK's barge-in) flushes the avatar and the wrapped interface.
* `register_tools` puts ``play_music``, ``stop_music``, ``send_action`` and every plugin
  tool on the SDK's `ClientTools`; calls run through the avatar's dispatch (schema
  validation, the same error texts) with the SDK's extra ``tool_call_id`` taken out first.

Threads: the avatar runs on an event loop of its own, in its own thread, started by the
interface's ``start`` and closed by ``stop`` (which writes the sinks' files). The SDK calls
``output`` and ``interrupt`` from its threads; they are handed to the avatar's loop.
A chunk of the wrong width is logged and skipped; the conversation goes on.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Awaitable, Callable, Sequence
from typing import TYPE_CHECKING, Any

import anyio.lowlevel
from elevenlabs.conversational_ai.conversation import (
    AsyncAudioInterface,
    AudioInterface,
    ClientTools,
)

from adapters._bridge import AvatarThread, SpeakerFeed
from echoagent.audio.pcm import decode_audio, parse_format_name
from echoagent.embed import Avatar, BargeIn
from echoagent.errors import AudioFormatError, ConfigurationError, EchoAgentError, ToolError
from echoagent.events import AudioFormat

if TYPE_CHECKING:
    from echoagent.generator.base import MotionGenerator
    from echoagent.sinks.base import Sink
    from echoagent.tools import ToolRegistry

log = logging.getLogger("echoagent.elevenlabs_sdk")

DEFAULT_OUTPUT_FORMAT = "pcm_16000"  # the agent output format the SDK's own interface plays
OUTPUT_FORMATS = ("pcm_8000", "pcm_16000", "pcm_22050", "pcm_24000", "pcm_44100", "pcm_48000",
                  "ulaw_8000")


class _Core:
    """What the sync and async interfaces share: the avatar, its thread, the speaker feed,
    the response counter and the tools."""

    def __init__(self, generator: MotionGenerator | None, output_format: str,
                 avatar_options: dict[str, Any], sinks: Sequence[Sink],
                 tools: ToolRegistry | None,
                 on_start: Callable[[Avatar], Awaitable[object]] | None) -> None:
        self.on_start = on_start
        if output_format not in OUTPUT_FORMATS:
            raise ConfigurationError(
                f"output_format {output_format!r} is not an ElevenLabs agent output format; "
                f"use the one set on the agent (Agent > Voice > output format): "
                f"{', '.join(OUTPUT_FORMATS)}")
        self.format: AudioFormat = parse_format_name(output_format)
        if generator is None:
            from echoagent.generator.local import LocalGenerator

            generator = LocalGenerator()
        self.avatar = Avatar(generator, sinks=sinks, tools=tools, **avatar_options)
        self.thread = AvatarThread(self.avatar)
        self.speaker: SpeakerFeed | None = None
        self.turn = 1  # the SDK gives no response ids: a barge-in ends one "turn"
        self.chunks_in = 0
        self.chunks_skipped = 0

    @property
    def response_id(self) -> str:
        return f"el-{self.turn}"

    def start(self, emit: Callable[[bytes], Awaitable[None]]) -> None:
        speaker = SpeakerFeed(self.avatar, emit, sample_rate=self.format.sample_rate)
        self.speaker = speaker
        on_start = self.on_start

        async def setup(avatar: Avatar) -> None:
            if on_start is not None:
                await on_start(avatar)
            avatar.start_soon(speaker.run)

        self.thread.start(setup)

    def push(self, audio: bytes) -> None:
        """The SDK's ``output``: never raises (an exception would end the SDK's session)."""
        try:
            pcm = decode_audio(audio, self.format)
        except AudioFormatError as err:
            self.chunks_skipped += 1
            log.warning("skipped an agent audio chunk that is not %s: %s", self.format.name, err)
            return
        if not self.thread.running:
            self.chunks_skipped += 1
            log.warning("agent audio arrived before start() or after stop(); skipped")
            return
        try:
            self.avatar.push_audio(pcm, self.format.sample_rate, response_id=self.response_id)
        except RuntimeError as err:  # the avatar's loop closed meanwhile (stop() raced us)
            self.chunks_skipped += 1
            log.warning("agent audio arrived while the avatar stopped; skipped (%s)", err)
            return
        self.chunks_in += 1

    def interrupt(self) -> BargeIn | None:
        if not self.thread.running:
            return None
        rid = self.response_id
        self.turn += 1
        try:
            barge = self.avatar.interrupt_threadsafe(rid)
        except RuntimeError as err:  # stopped meanwhile: nothing is playing any more
            log.warning("barge-in while the avatar stopped: %s", err)
            return None
        if self.speaker is not None:
            self.speaker.flushed(barge)
        return barge

    def register_tools(self, client_tools: ClientTools | None) -> ClientTools:
        client_tools = client_tools if client_tools is not None else ClientTools()
        for name in self.avatar.tools.names():
            client_tools.register(name, self._tool_handler(name), is_async=False)
        return client_tools

    def _tool_handler(self, name: str) -> Callable[[dict[str, Any]], str]:
        def handler(parameters: dict[str, Any]) -> str:
            # runs on a ClientTools worker thread; the call is handed to the avatar's loop
            args = dict(parameters)
            call_id = args.pop("tool_call_id", None)
            if not self.thread.running:
                raise ToolError(f"tool {name}: the avatar is not running")
            result = self.avatar.call_tool_threadsafe(
                name, args, str(call_id) if call_id is not None else None)
            if not result.ok:
                raise ToolError(result.content)  # the SDK sends it with is_error: true
            return result.content

        handler.__name__ = f"avatar_{name}"
        return handler


class _AvatarAccess:
    """What both wrappers expose of their avatar core."""

    _core: _Core

    @property
    def avatar(self) -> Avatar:
        return self._core.avatar

    @property
    def speaker(self) -> SpeakerFeed | None:
        return self._core.speaker

    @property
    def chunks_skipped(self) -> int:
        return self._core.chunks_skipped


class AvatarAudioInterface(_AvatarAccess, AudioInterface):
    """An `AudioInterface` for `Conversation` that puts an avatar on the agent's audio (see
    the module docstring).

    inner:         the interface you used before (microphone and speaker).
    generator:     the `MotionGenerator` (default: the bundled reference model).
    output_format: the agent's output format, as set on the agent (default pcm_16000).
    on_start:      awaited on the avatar's loop once it runs, before the first packet (a
                   sink that serves something starts there: ``lambda _: viewer.start()``).
    The other keywords go to `echoagent.Avatar` (sinks, tools, realtime, ...).
    """

    def __init__(self, inner: AudioInterface, generator: MotionGenerator | None = None, *,
                 output_format: str = DEFAULT_OUTPUT_FORMAT, sinks: Sequence[Sink] = (),
                 tools: ToolRegistry | None = None,
                 on_start: Callable[[Avatar], Awaitable[object]] | None = None,
                 **avatar_options: Any) -> None:
        self.inner = inner
        self._core = _Core(generator, output_format, avatar_options, sinks, tools, on_start)

    def register_tools(self, client_tools: ClientTools | None = None) -> ClientTools:
        """Register the avatar's tools on ``client_tools`` (a new one if None); returns it."""
        return self._core.register_tools(client_tools)

    def start(self, input_callback: Callable[[bytes], None]) -> None:
        inner = self.inner

        async def emit(data: bytes) -> None:
            inner.output(data)  # must return quickly, as for the SDK

        self._core.start(emit)
        try:
            inner.start(input_callback)
        except BaseException:
            self._core.thread.stop()
            raise

    def stop(self) -> None:
        try:
            self.inner.stop()  # type: ignore[no-untyped-call]
        finally:
            self._core.thread.stop()

    def output(self, audio: bytes) -> None:
        self._core.push(audio)

    def interrupt(self) -> None:
        try:
            self._core.interrupt()
        except EchoAgentError as err:
            log.warning("avatar barge-in failed: %s", err)
        finally:
            self.inner.interrupt()  # type: ignore[no-untyped-call]


class AsyncAvatarAudioInterface(_AvatarAccess, AsyncAudioInterface):
    """The same for `AsyncConversation`: wraps an `AsyncAudioInterface`. The avatar still
    runs on its own loop thread (the SDK starts and stops the interface from different
    tasks); the wrapped interface is called on the loop that called ``start``."""

    def __init__(self, inner: AsyncAudioInterface, generator: MotionGenerator | None = None, *,
                 output_format: str = DEFAULT_OUTPUT_FORMAT, sinks: Sequence[Sink] = (),
                 tools: ToolRegistry | None = None,
                 on_start: Callable[[Avatar], Awaitable[object]] | None = None,
                 **avatar_options: Any) -> None:
        self.inner = inner
        self._core = _Core(generator, output_format, avatar_options, sinks, tools, on_start)

    def register_tools(self, client_tools: ClientTools | None = None) -> ClientTools:
        """Register the avatar's tools on ``client_tools`` (a new one if None); returns it.
        The handlers are synchronous: the SDK runs them on its tool thread pool."""
        return self._core.register_tools(client_tools)

    async def start(self, input_callback: Callable[[bytes], Awaitable[None]]) -> None:
        loop = asyncio.get_running_loop()
        inner = self.inner

        async def emit(data: bytes) -> None:  # on the avatar's loop: play on the user's
            future = asyncio.run_coroutine_threadsafe(inner.output(data), loop)
            await asyncio.wrap_future(future)

        await anyio.to_thread.run_sync(self._core.start, emit)
        try:
            await inner.start(input_callback)
        except BaseException:
            await anyio.to_thread.run_sync(self._core.thread.stop)
            raise

    async def stop(self) -> None:
        try:
            await self.inner.stop()  # type: ignore[no-untyped-call]
        finally:
            with anyio.CancelScope(shield=True):
                await anyio.to_thread.run_sync(self._core.thread.stop)

    async def output(self, audio: bytes) -> None:
        self._core.push(audio)

    async def interrupt(self) -> None:
        try:
            await anyio.to_thread.run_sync(self._core.interrupt)
        except EchoAgentError as err:
            log.warning("avatar barge-in failed: %s", err)
        finally:
            await self.inner.interrupt()  # type: ignore[no-untyped-call]
        await anyio.lowlevel.checkpoint()


__all__ = [
    "DEFAULT_OUTPUT_FORMAT",
    "OUTPUT_FORMATS",
    "AsyncAvatarAudioInterface",
    "AvatarAudioInterface",
]
