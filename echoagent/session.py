"""`AvatarSession`: wires a voice agent, the tool registry, a `MotionClient` and sinks.

    async with AvatarSession(agent, LocalGenerator(), sinks=[Recorder("out/")]) as session:
        async for packet in session:      # or: await session.run()
            renderer.play(packet)

Agent audio goes to the client; tool calls are dispatched through the registry (the
built-in tools reach the avatar through this session, which implements
`echoagent.tools.AvatarControl`) and their results go back through the adapter with the pts
at which the action starts; interruptions become a barge-in (flush, played-position report,
settle to idle). The session survives a failing tool handler (an error result goes back),
an adapter that disconnects (it idles, reconnects when ``reconnect`` is given, and says so
in ``disconnected`` / ``reconnected`` events) and a late generator step (counted, logged,
never drifting: audio and motion travel in one packet).
"""

from __future__ import annotations

import logging
import time
from collections.abc import AsyncIterator, Awaitable, Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import anyio
import anyio.abc

from echoagent.agent import VoiceAgent
from echoagent.client import ClientStats, InterruptResult, MotionClient
from echoagent.errors import EchoAgentError
from echoagent.events import (
    AgentAudio,
    AgentError,
    AgentTranscript,
    Disconnected,
    Event,
    Interruption,
    Reconnected,
    SessionStarted,
    ToolCall,
    TurnEnded,
    UserTranscript,
)
from echoagent.generator.base import GeneratorConfig, MotionGenerator
from echoagent.packets import Packet, PacketEvent
from echoagent.sinks.base import Sink

if TYPE_CHECKING:
    from echoagent.audio.library import MusicLibrary
    from echoagent.tools import ToolRegistry

log = logging.getLogger("echoagent.session")


@dataclass(frozen=True)
class BargeIn:
    """One handled interruption, with its timing (clock seconds)."""

    result: InterruptResult
    at: float  # when the Interruption event reached the session
    flushed_at: float  # when every sink had been told to flush


class AvatarSession:
    """See the module docstring.

    adapter:   the `VoiceAgent` connection (an adapter, the simulated agent, a fake).
    generator: any `MotionGenerator` (local, remote, fake).
    tools:     the `ToolRegistry` (default: built-ins + installed plugins); its action
               library is what `send_action` can play.
    sinks:     `Sink`s that receive every packet and every flush.
    realtime:  False runs as fast as possible (offline rendering, tests).
    reconnect: called to get a fresh adapter after a disconnect (None: stay idle).
    end_with_agent: when the agent's event stream ends, play what is queued plus
               ``tail_seconds`` of silence, then end the packet stream.
    prefetch_exemplars: tokenize every action's exemplar in the background at start, so
               the first `send_action` of each starts at the very next step.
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
        if tools is None:
            from echoagent.tools import default_registry

            tools = default_registry()
        self.adapter = adapter
        self.tools = tools
        self.sinks = list(sinks)
        self.client = MotionClient(
            generator,
            config=config,
            realtime=realtime,
            lookahead=lookahead,
            actions=tools.actions,
            music=music,
            exemplar_loader=exemplar_loader,
        )
        self.tool_timeout = tool_timeout
        self.tool_extras = dict(tool_extras or {})
        self._reconnect = reconnect
        self.reconnect_attempts = reconnect_attempts
        self.reconnect_backoff = reconnect_backoff
        self.end_with_agent = end_with_agent
        self.tail_seconds = tail_seconds
        self.prefetch_exemplars = prefetch_exemplars
        self.barge_ins: list[BargeIn] = []
        self.tool_failures = 0
        self.disconnects = 0
        self.first_audio_at: float | None = None
        self.first_packet_at: float | None = None
        self._interrupted: set[str] = set()
        self._stale_event_id: int | None = None
        self._discard_from: int | None = None
        self._tg: anyio.abc.TaskGroup | None = None
        self._closed = False
        self._context: Any = None

    # --- lifecycle --------------------------------------------------------------------

    async def __aenter__(self) -> AvatarSession:
        await self.start()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.close()

    async def start(self) -> None:
        from echoagent.tools import ToolContext

        self._context = ToolContext(avatar=self, extras=self.tool_extras)
        await self.client.start()
        self._tg = anyio.create_task_group()
        await self._tg.__aenter__()
        self._tg.start_soon(self._pump_agent)
        if self.prefetch_exemplars:
            self._tg.start_soon(self.client.prefetch_exemplars)

    async def close(self) -> None:
        """Stop the agent pump and the client, close the adapter and the sinks."""
        if self._closed:
            return
        self._closed = True
        if self._tg is not None:
            self._tg.cancel_scope.cancel()
            await self._tg.__aexit__(None, None, None)
            self._tg = None
        await self.client.aclose()  # its task group must exit outside any new scope
        with anyio.CancelScope(shield=True):
            for closer in [self.adapter.close] + [s.close for s in self.sinks]:
                try:
                    await closer()
                except Exception as err:
                    log.warning("error while closing: %s", err)

    # --- packets out ------------------------------------------------------------------

    def __aiter__(self) -> AsyncIterator[Packet]:
        return self.packets()

    async def packets(self) -> AsyncIterator[Packet]:
        """Every packet, after the sinks have it. Ends when the client finishes."""
        async for packet in self.client:
            if self._discard_from is not None:
                if any(e.kind == "flush" for e in packet.events):
                    self._discard_from = None
                elif packet.seq >= self._discard_from:
                    continue  # taken back by a barge-in while it was on its way
            if self.first_packet_at is None:
                self.first_packet_at = time.monotonic()
            for sink in self.sinks:
                await sink.on_packet(packet)
            yield packet

    async def run(self) -> None:
        """Drive the session to its end, feeding only the sinks."""
        async for _ in self.packets():
            pass

    @property
    def stats(self) -> ClientStats:
        """The client's counters: steps, late steps, rollbacks, timings."""
        return self.client.stats

    # --- AvatarControl (what the built-in tools call) ---------------------------------

    async def send_action(self, action: str) -> dict[str, Any]:
        return {"status": "started", **(await self.client.send_action(action))}

    async def play_music(self, title: str | None = None) -> dict[str, Any]:
        return {"status": "playing", **(await self.client.play_music(title))}

    async def stop_music(self) -> dict[str, Any]:
        result = await self.client.stop_music()
        return {"status": "stopped" if result["stopped"] else "not_playing", **result}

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
                will = self._reconnect is not None
                self.client.add_event(PacketEvent("disconnected", {"reason": str(err), "will_reconnect": will}))
                new = await self._try_reconnect()
                if new is None:
                    if not self.client.realtime and self.end_with_agent:
                        break
                    return  # idle until closed
                agent = self.adapter = new
        if self.end_with_agent:
            self.client.finish(self.tail_seconds)

    async def _try_reconnect(self) -> VoiceAgent | None:
        if self._reconnect is None:
            return None
        for attempt in range(1, self.reconnect_attempts + 1):
            await anyio.sleep(self.reconnect_backoff * (2 ** (attempt - 1)))
            try:
                agent = await self._reconnect()
            except (EchoAgentError, OSError) as err:
                log.warning("reconnect attempt %d failed: %s", attempt, err)
                continue
            self.client.add_event(PacketEvent("reconnected", {"attempt": attempt}))
            return agent
        log.error("gave up reconnecting after %d attempts; idling", self.reconnect_attempts)
        return None

    def _is_stale(self, event: AgentAudio) -> bool:
        if event.response_id is not None and event.response_id in self._interrupted:
            return True
        eid = event.event_id
        return self._stale_event_id is not None and isinstance(eid, int) and eid <= self._stale_event_id

    async def _handle(self, event: Event) -> None:
        client = self.client
        if isinstance(event, AgentAudio):
            if self._is_stale(event):
                return
            if self.first_audio_at is None:
                self.first_audio_at = time.monotonic()
            client.push_audio(event.pcm, event.sample_rate, response_id=event.response_id,
                              item_id=event.item_id)
        elif isinstance(event, ToolCall):
            client.add_event(PacketEvent("tool_call", {
                "call_id": event.call_id, "name": event.name, "arguments": event.arguments,
            }))
            assert self._tg is not None
            self._tg.start_soon(self._run_tool, event)
        elif isinstance(event, Interruption):
            await self.interrupt(event)
        elif isinstance(event, TurnEnded):
            client.end_response(event.response_id)
        elif isinstance(event, AgentTranscript):
            if event.final:
                client.add_event(PacketEvent("agent_transcript", {
                    "text": event.text, "corrected": event.corrected,
                }))
        elif isinstance(event, UserTranscript):
            if event.final:
                client.add_event(PacketEvent("user_transcript", {"text": event.text}))
        elif isinstance(event, Disconnected):
            self.disconnects += 1
            client.add_event(PacketEvent("disconnected", {
                "reason": event.reason, "will_reconnect": event.will_reconnect,
            }))
        elif isinstance(event, Reconnected):
            client.add_event(PacketEvent("reconnected", {"attempt": event.attempt}))
        elif isinstance(event, AgentError):
            log.warning("voice agent error %s: %s", event.code, event.message)
            client.add_event(PacketEvent("agent_error", {"message": event.message, "code": event.code}))
        elif isinstance(event, SessionStarted):
            log.info("voice agent session started (%s)", event.provider or "?")

    async def interrupt(self, event: Interruption | None = None) -> BargeIn:
        """Barge-in: flush the client and the sinks, report the played position."""
        at = time.monotonic()
        event = event or Interruption()
        if event.response_id is not None:
            self._interrupted.add(event.response_id)
        if isinstance(event.last_event_id, int):
            self._stale_event_id = max(self._stale_event_id or event.last_event_id, event.last_event_id)
        result = self.client.interrupt(event.response_id)
        if result.flushed_packets:
            self._discard_from = result.from_seq
            for sink in self.sinks:
                await sink.on_flush(result.from_seq)
        flushed_at = time.monotonic()
        barge = BargeIn(result, at, flushed_at)
        self.barge_ins.append(barge)
        if result.audio_end_ms is not None:
            try:
                await self.adapter.report_played(result.item_id, result.audio_end_ms)
            except Exception as err:  # the agent may already be gone; the barge-in stands
                log.warning("could not report the played position: %s", err)
        return barge

    async def _run_tool(self, call: ToolCall) -> None:
        from echoagent.tools import dispatch

        try:
            result = await dispatch(self.tools, call, context=self._context, timeout=self.tool_timeout)
        except Exception as err:  # dispatch never raises; belt and braces for plugin code
            log.exception("tool %s crashed the dispatcher", call.name)
            from echoagent.tools import ToolResult

            result = ToolResult(call.call_id, False, f"tool {call.name} failed: {err}")
        if not result.ok:
            self.tool_failures += 1
        self.client.add_event(PacketEvent("tool_result", {
            "call_id": call.call_id, "name": call.name, "ok": result.ok, "content": result.content,
        }))
        try:
            await self.adapter.send_tool_result(call.call_id, result.ok, result.content)
        except Exception as err:
            log.warning("could not send the result of tool call %s: %s", call.call_id, err)


__all__ = ["AvatarSession", "BargeIn"]
