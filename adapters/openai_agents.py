"""An avatar for a realtime agent run by the OpenAI Agents SDK (``openai-agents``,
`agents.realtime`).

    avatar = AgentsAvatar(generator, sinks=[LiveViewer()])
    agent = RealtimeAgent(name="guide", instructions="...", tools=[*my_tools, *avatar.function_tools()])
    session = await RealtimeRunner(agent).run(model_config=avatar.model_config({"api_key": key}))
    async with avatar, session:
        async for event in avatar.watch(session):   # every event, after the avatar saw it
            ...                                      # your own handling, unchanged

* ``audio`` events (pcm16 at 24 kHz with ``item_id`` and ``response_id``; G.711 when the
  session says so) feed the avatar; ``audio_end`` ends that response's audio;
  ``audio_interrupted`` is a barge-in: all queued speech stops (the avatar may still be
  playing an earlier response than the one the SDK names), the avatar flushes and settles;
  late audio of the responses it ended is dropped.
* The server's ``input_audio_buffer.speech_started`` / ``speech_stopped`` (the SDK's raw
  server events) say when the user talks: the avatar listens in between.
* The avatar's playout clock drives the SDK's playback tracker (`AvatarPlaybackTracker`,
  put in the model config by `model_config`): when the user barges in, the SDK truncates
  the assistant's item at what the avatar actually played, not at what was received.
  Items queued behind it that the user heard none of are deleted from the conversation
  (``conversation.item.delete``, through the session `watch` was given): a 0 ms truncate
  is refused by the service, and the model would otherwise believe it said them.
* `function_tools` offers the avatar's tools (``play_music``, ``stop_music``,
  ``send_action`` and plugin tools) as the SDK's `FunctionTool`s, run through the avatar's
  dispatch (schema validation; an invalid call gets the error text back, as with our own
  adapters). They are not in the SDK's strict mode, which would make every property
  required (``play_music.title`` is optional).
* An event the bridge does not know is skipped (logged once per type); audio it cannot
  decode is skipped with a warning. The conversation goes on.

The avatar runs on the loop of the code that enters it (the SDK's session runs there too).
"""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator, Awaitable, Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, cast

from agents.realtime import RealtimeModelConfig, RealtimePlaybackTracker
from agents.realtime.model_inputs import RealtimeModelSendRawMessage
from agents.tool import FunctionTool, Tool

from echoagent.audio.pcm import decode_audio
from echoagent.embed import Avatar, BargeIn
from echoagent.errors import AudioFormatError
from echoagent.events import AudioFormat
from echoagent.packets import AgentFailed

if TYPE_CHECKING:
    from agents.realtime import RealtimePlaybackState, RealtimeSession

    from echoagent.generator.base import MotionGenerator
    from echoagent.sinks.base import Sink
    from echoagent.tools import ToolRegistry

log = logging.getLogger("echoagent.openai_agents")

PCM16_24K = AudioFormat("pcm16", 24_000)
# session events that carry nothing for the avatar (tools run through `function_tools`)
_USER_SPEECH = {"input_audio_buffer.speech_started": True,
                "input_audio_buffer.speech_stopped": False}
_IGNORED = frozenset({
    "agent_start", "agent_end", "handoff", "tool_start", "tool_end", "tool_approval_required",
    "raw_model_event", "history_updated", "history_added", "guardrail_tripped",
    "input_audio_timeout_triggered",
})


def wire_format(fmt: Any) -> AudioFormat:
    """The SDK's audio format (a legacy name, a GA mapping or a typed object) as ours;
    None is the SDK's default, pcm16 at 24 kHz. AudioFormatError for anything else."""
    if fmt is None:
        return PCM16_24K
    if isinstance(fmt, str):
        kind, rate = fmt.lower(), None
    elif isinstance(fmt, Mapping):
        kind, rate = str(fmt.get("type", "")).lower(), fmt.get("rate")
    else:
        kind, rate = str(getattr(fmt, "type", "")).lower(), getattr(fmt, "rate", None)
    if kind in ("pcm16", "pcm", "audio/pcm"):
        return AudioFormat("pcm16", int(rate or 24_000))
    if kind in ("g711_ulaw", "audio/pcmu", "pcmu"):
        return AudioFormat("ulaw", 8_000)
    if kind in ("g711_alaw", "audio/pcma", "pcma"):
        return AudioFormat("alaw", 8_000)
    raise AudioFormatError(f"unknown realtime audio format {fmt!r}")


class AvatarPlaybackTracker(RealtimePlaybackTracker):
    """The SDK's playback tracker, answered from the avatar's playout clock: the item
    playing and how many ms of it the user has heard. (``on_play_ms`` / ``on_play_bytes``
    are not needed: the avatar knows what it played.)"""

    def __init__(self, avatar: Avatar) -> None:
        super().__init__()
        self.avatar = avatar
        self.format = PCM16_24K
        self._content_index: dict[str, int] = {}
        self._cleared: str | None = None  # the SDK handled a barge-in of this item

    def set_audio_format(self, format: Any) -> None:
        super().set_audio_format(format)
        try:
            self.format = wire_format(format)
        except AudioFormatError as err:
            log.warning("%s; treating the audio as pcm16 at 24 kHz, as the SDK does", err)
            self.format = PCM16_24K

    def seen(self, item_id: str, content_index: int) -> None:
        self._content_index[item_id] = content_index

    def on_interrupted(self) -> None:
        super().on_interrupted()
        self._cleared, _ = self.avatar.played_position()

    def get_state(self) -> RealtimePlaybackState:
        item, ms = self.avatar.played_position()
        if item is None or ms is None or ms <= 0 or item == self._cleared:
            return {"current_item_id": None, "current_item_content_index": None, "elapsed_ms": None}
        return {
            "current_item_id": item,
            "current_item_content_index": self._content_index.get(item, 0),
            "elapsed_ms": float(ms),
        }


class AgentsAvatar:
    """An `echoagent.Avatar` attached to a `RealtimeSession` (see the module docstring).

    generator: the `MotionGenerator` (default: the bundled reference model).
    drive:     feed the packets to the sinks in the background (False: you iterate
               ``avatar.avatar.packets()`` yourself).
    The other keywords go to `echoagent.Avatar` (sinks, tools, realtime, ...).
    """

    def __init__(self, generator: MotionGenerator | None = None, *, sinks: Sequence[Sink] = (),
                 tools: ToolRegistry | None = None, drive: bool = True,
                 **avatar_options: Any) -> None:
        self.drive = drive
        if generator is None:
            from echoagent.generator.local import LocalGenerator

            generator = LocalGenerator()
        self.avatar = Avatar(generator, sinks=sinks, tools=tools, **avatar_options)
        self.playback_tracker = AvatarPlaybackTracker(self.avatar)
        self.barge_ins: list[BargeIn] = []
        self.audio_skipped = 0
        self.events_skipped: dict[str, int] = {}
        self.user_speech: list[bool] = []  # what the server's VAD said, in order
        self._responses: dict[str, str | None] = {}  # item id -> response id
        self._speech_since_barge_in = False
        self._ended: set[str] = set()  # responses a barge-in ended
        self.late_audio_dropped = 0
        self.unheard_deleted: list[str] = []  # queued items a barge-in deleted, unheard
        self._session: RealtimeSession | None = None

    async def __aenter__(self) -> AgentsAvatar:
        await self.avatar.__aenter__()
        if self.drive:
            self.avatar.start_soon(self.avatar.run)
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.avatar.aclose()

    # --- what the SDK is given ----------------------------------------------------------

    def model_config(self, config: Mapping[str, Any] | None = None) -> RealtimeModelConfig:
        """``config`` (the runner's model config: api_key, url, ...) with the avatar's
        playback tracker."""
        merged: Any = {**(config or {}), "playback_tracker": self.playback_tracker}
        return cast(RealtimeModelConfig, merged)

    def function_tools(self) -> list[Tool]:
        """The avatar's tools as the SDK's function tools (not strict: see the module)."""
        from echoagent.tools import to_openai_realtime

        return [
            FunctionTool(
                name=t["name"], description=t["description"], params_json_schema=t["parameters"],
                on_invoke_tool=self._invoker(t["name"]), strict_json_schema=False,
            )
            for t in to_openai_realtime(self.avatar.tools)
        ]

    def _invoker(self, name: str) -> Callable[[Any, str], Awaitable[str]]:
        async def invoke(context: Any, arguments: str) -> str:
            call_id = getattr(context, "tool_call_id", None)
            result = await self.avatar.call_tool(name, arguments, call_id)
            return result.content  # an error's text goes back to the model, as dispatch says

        return invoke

    # --- session events in ----------------------------------------------------------------

    async def watch(self, session: RealtimeSession) -> AsyncIterator[Any]:
        """Every event of ``session``, each after the avatar handled it."""
        self._session = session
        async for event in session:
            await self.handle(event)
            yield event

    async def handle(self, event: Any) -> None:
        """Feed one session event to the avatar (unknown ones are skipped and logged)."""
        kind = getattr(event, "type", None)
        if kind == "audio":
            self._on_audio(event)
        elif kind == "audio_end":
            self.avatar.end_response(self._responses.get(event.item_id))
        elif kind == "audio_interrupted":
            # the user barged in: everything queued stops, whichever item the SDK names
            # (the avatar may still be playing an earlier response than the newest); the
            # SDK names each item of a response, one barge-in is enough
            if self._speech_since_barge_in:
                self._speech_since_barge_in = False
                # their late audio may still come (the SDK passes it on after a VAD
                # barge-in): the responses heard so far are over
                self._ended.update(r for r in self._responses.values() if r is not None)
                barge = await self.avatar.interrupt(None)
                self.barge_ins.append(barge)
                await self._delete_unheard(barge.result.item_id, barge.result.audio_end_ms)
        elif kind == "raw_model_event":
            self._on_raw(getattr(event, "data", None))
        elif kind == "error":
            log.warning("realtime session error: %s", event.error)
            self.avatar.add_event(AgentFailed(str(event.error)))
        elif kind not in _IGNORED:
            key = str(kind)
            if key not in self.events_skipped:
                log.info("skipped a session event the avatar does not know: %r", kind)
            self.events_skipped[key] = self.events_skipped.get(key, 0) + 1

    async def _delete_unheard(self, playing: str | None, heard_ms: int | None) -> None:
        """Delete what the user heard none of at a barge-in: the items that arrived after
        ``playing`` (the item at the playhead), and ``playing`` itself when 0 ms of it
        was heard. Without an item at the playhead nothing is deleted."""
        items = list(self._responses)
        if playing is None or playing not in items:
            return
        first = items.index(playing) + (0 if heard_ms == 0 else 1)
        for item in items[first:]:
            if item in self.unheard_deleted:
                continue
            if self._session is None:
                log.info("item %s was not heard; watch() was not given the session, so it "
                         "stays in the conversation", item)
                continue
            self.unheard_deleted.append(item)
            await self._session.model.send_event(RealtimeModelSendRawMessage(
                message={"type": "conversation.item.delete", "other_data": {"item_id": item}}))

    def _on_raw(self, data: Any) -> None:
        """The model's events: only the server's voice activity matters here."""
        if getattr(data, "type", None) != "raw_server_event" or not isinstance(data.data, dict):
            return
        speaking = _USER_SPEECH.get(str(data.data.get("type")))
        if speaking is not None:
            self.user_speech.append(speaking)
            self.avatar.user_speaking(speaking)

    def _on_audio(self, event: Any) -> None:
        audio = event.audio
        fmt = self.playback_tracker.format
        try:
            pcm = decode_audio(audio.data, fmt)
        except (AudioFormatError, TypeError) as err:
            self.audio_skipped += 1
            log.warning("skipped an audio event that is not %s: %s", fmt.name, err)
            return
        item = event.item_id
        rid = getattr(audio, "response_id", None)
        if rid is not None and rid in self._ended:
            self.late_audio_dropped += 1  # a barge-in ended that response
            return
        self._responses[item] = rid
        self._speech_since_barge_in = True
        self.playback_tracker.seen(item, event.content_index)
        self.avatar.push_audio(pcm, fmt.sample_rate, response_id=rid, item_id=item)


__all__ = ["AgentsAvatar", "AvatarPlaybackTracker", "wire_format"]
