"""`AvatarSession`: an `Avatar` (the embedding core) driven by one `VoiceAgent`.

    async with AvatarSession(agent, LocalGenerator(), sinks=[Recorder("out/")]) as session:
        async for packet in session:      # or: await session.run()
            renderer.play(packet)

Agent audio goes to the avatar; tool calls are dispatched through the registry (the
built-in tools reach the avatar, which implements `echoagent.tools.AvatarControl`) and
their results go back through the adapter with the pts at which the action starts;
interruptions become a barge-in (flush, played-position report, settle to idle). The
session survives a failing tool handler (an error result goes back), an adapter that
disconnects (it idles, reconnects when ``reconnect`` is given, and says so in
``disconnected`` / ``reconnected`` events) and a late generator step (counted, logged,
never drifting: audio and motion travel in one packet).

Provider quirks (stale audio after an interruption, event ids) stay in the adapters: the
session trusts the typed events.
"""

from __future__ import annotations

import logging
import time
import warnings
from collections.abc import AsyncIterator, Awaitable, Callable, Mapping, Sequence
from contextlib import AsyncExitStack
from typing import TYPE_CHECKING, Any, assert_never

import anyio
import anyio.abc

from echoagent.agent import VoiceAgent
from echoagent.client import ClientStats, MotionClient
from echoagent.embed import Avatar, BargeIn
from echoagent.errors import ConnectionError_, EchoAgentError
from echoagent.events import (
    AgentAlignment,
    AgentAudio,
    AgentError,
    AgentTranscript,
    Disconnected,
    Event,
    Interruption,
    RawEvent,
    Reconnected,
    SessionStarted,
    ToolCall,
    TurnEnded,
    UserSpeech,
    UserTranscript,
)
from echoagent.generator.base import GeneratorConfig, MotionGenerator
from echoagent.packets import (
    AgentDisconnected,
    AgentFailed,
    AgentReconnected,
    AgentSaid,
    Packet,
    ToolCalled,
    UserSaid,
)
from echoagent.reconnect import ReconnectPolicy, retry
from echoagent.sinks.base import Sink

if TYPE_CHECKING:
    from echoagent.audio.library import MusicLibrary
    from echoagent.tools import ToolRegistry

log = logging.getLogger("echoagent.session")


class AvatarSession:
    """See the module docstring.

    adapter:   the `VoiceAgent` connection (an adapter, the simulated agent, a fake).
    generator: any `MotionGenerator` (local, remote, fake).
    reconnect: called to get a fresh adapter after a disconnect (None: stay idle).
    end_with_agent: when the agent's event stream ends, play what is queued plus
               ``tail_seconds`` of silence, then end the packet stream.
    The other options are `Avatar`'s.
    """

    def __init__(
        self,
        adapter: VoiceAgent,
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
        reconnect: Callable[[], Awaitable[VoiceAgent]] | None = None,
        reconnect_attempts: int = 5,
        reconnect_backoff: float = 0.5,
        end_with_agent: bool = True,
        tail_seconds: float = 1.0,
        exemplar_loader: Callable[[str], Any] | None = None,
        prefetch_exemplars: bool = False,
    ) -> None:
        self.adapter = adapter
        self.avatar = Avatar(
            generator, tools=tools, sinks=sinks, config=config, realtime=realtime,
            lookahead=lookahead, music=music, tool_timeout=tool_timeout,
            tool_extras=tool_extras, exemplar_loader=exemplar_loader,
            prefetch_exemplars=prefetch_exemplars,
        )
        self._reconnect = reconnect
        self.reconnect_attempts = reconnect_attempts
        self.reconnect_backoff = reconnect_backoff
        self.end_with_agent = end_with_agent
        self.tail_seconds = tail_seconds
        self.disconnects = 0
        self.first_audio_at: float | None = None
        self._stack: AsyncExitStack | None = None
        self._closed = False

    # the avatar's parts, as the session's own (public API since 0.1)
    @property
    def client(self) -> MotionClient:
        return self.avatar.client

    @property
    def tools(self) -> ToolRegistry:
        return self.avatar.tools

    @property
    def sinks(self) -> list[Sink]:
        return self.avatar.sinks

    @property
    def barge_ins(self) -> list[BargeIn]:
        return self.avatar.barge_ins

    @property
    def tool_failures(self) -> int:
        return self.avatar.tool_failures

    @property
    def first_packet_at(self) -> float | None:
        return self.avatar.first_packet_at

    @property
    def stats(self) -> ClientStats:
        """The client's counters: steps, late steps, rollbacks, timings."""
        return self.avatar.stats

    # --- lifecycle --------------------------------------------------------------------

    async def __aenter__(self) -> AvatarSession:
        async with AsyncExitStack() as stack:
            await stack.enter_async_context(self.avatar)
            tg = await stack.enter_async_context(anyio.create_task_group())
            stack.callback(tg.cancel_scope.cancel)
            tg.start_soon(self._pump_agent)
            self._stack = stack.pop_all()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.close()

    async def start(self) -> None:
        """Deprecated: use ``async with AvatarSession(...)``."""
        warnings.warn("AvatarSession.start() is deprecated; use `async with AvatarSession(...)`",
                      DeprecationWarning, stacklevel=2)
        await self.__aenter__()

    async def close(self) -> None:
        """Stop the agent pump and the avatar, close the adapter and the sinks."""
        if self._closed:
            return
        self._closed = True
        stack, self._stack = self._stack, None
        if stack is not None:
            await stack.aclose()
        with anyio.CancelScope(shield=True):
            try:
                await self.adapter.close()
            except Exception as err:
                log.warning("error while closing the adapter: %s", err)

    # --- packets out ------------------------------------------------------------------

    def __aiter__(self) -> AsyncIterator[Packet]:
        return self.packets()

    def packets(self) -> AsyncIterator[Packet]:
        """Every packet, after the sinks have it. Ends when the client finishes."""
        return self.avatar.packets()

    async def run(self) -> None:
        """Drive the session to its end, feeding only the sinks."""
        await self.avatar.run()

    # --- AvatarControl ------------------------------------------------------------------

    async def send_action(self, action: str) -> dict[str, Any]:
        return await self.avatar.send_action(action)

    async def play_music(self, title: str | None = None) -> dict[str, Any]:
        return await self.avatar.play_music(title)

    async def stop_music(self) -> dict[str, Any]:
        return await self.avatar.stop_music()

    # --- agent events in --------------------------------------------------------------

    async def _pump_agent(self) -> None:
        agent = self.adapter
        while True:
            try:
                async for event in agent:
                    await self._handle(event)
                log.info("the voice agent ended the conversation")
                break
            except (EchoAgentError, OSError) as err:  # ConnectionError_ above all
                self.disconnects += 1
                log.warning("voice agent disconnected: %s", err)
                self.avatar.add_event(AgentDisconnected(str(err), self._reconnect is not None))
                new = await self._try_reconnect()
                if new is None:
                    if not self.client.realtime and self.end_with_agent:
                        break
                    return  # idle until closed
                agent = self.adapter = new
        if self.end_with_agent:
            self.avatar.finish(self.tail_seconds)

    async def _try_reconnect(self) -> VoiceAgent | None:
        if self._reconnect is None:
            return None
        policy = ReconnectPolicy.doubling(self.reconnect_attempts, self.reconnect_backoff)
        try:
            agent, attempt = await retry(policy, self._reconnect, what="voice agent",
                                         retry_on=(EchoAgentError, OSError), never_retry=())
        except ConnectionError_ as err:
            log.error("%s; idling", err)
            return None
        self.avatar.add_event(AgentReconnected(attempt))
        return agent

    async def _handle(self, event: Event) -> None:
        avatar = self.avatar
        match event:
            case AgentAudio():
                if self.first_audio_at is None:
                    self.first_audio_at = time.monotonic()
                avatar.push_audio(event.pcm, event.sample_rate, event.response_id, event.item_id)
            case ToolCall():
                avatar.add_event(ToolCalled(event.call_id, event.name, event.arguments))
                avatar.start_soon(self._run_tool, event)
            case Interruption():
                await self.interrupt(event)
            case TurnEnded():
                avatar.end_response(event.response_id)
            case AgentTranscript():
                if event.final:
                    avatar.add_event(AgentSaid(event.text, event.corrected))
            case UserTranscript():
                if event.final:
                    avatar.add_event(UserSaid(event.text))
            case UserSpeech():
                avatar.user_speaking(event.speaking)
            case Disconnected():
                self.disconnects += 1
                avatar.add_event(AgentDisconnected(event.reason, event.will_reconnect))
            case Reconnected():
                avatar.add_event(AgentReconnected(event.attempt))
            case AgentError():
                log.warning("voice agent error %s: %s", event.code, event.message)
                avatar.add_event(AgentFailed(event.message, event.code))
            case SessionStarted():
                log.info("voice agent session started (%s)", event.provider or "?")
            case AgentAlignment() | RawEvent():
                pass  # character timings and raw provider events are for the app's own handlers
            case _:
                assert_never(event)

    async def interrupt(self, event: Interruption | None = None) -> BargeIn:
        """Barge-in: flush the avatar and the sinks, report the played position."""
        event = event or Interruption()
        barge = await self.avatar.interrupt(event.response_id)
        result = barge.result
        if result.audio_end_ms is not None:
            try:
                await self.adapter.report_played(result.item_id, result.audio_end_ms)
            except Exception as err:  # the agent may already be gone; the barge-in stands
                log.warning("could not report the played position: %s", err)
        return barge

    async def _run_tool(self, call: ToolCall) -> None:
        result = await self.avatar.call_tool(call.name, call.arguments, call.call_id,
                                             announced=True)
        try:
            await self.adapter.send_tool_result(call.call_id, result.ok, result.content)
        except Exception as err:
            log.warning("could not send the result of tool call %s: %s", call.call_id, err)


__all__ = ["AvatarSession", "BargeIn"]
