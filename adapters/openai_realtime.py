"""OpenAI Realtime (GA shape) over its websocket.

`OpenAIRealtimeTranslator` is the sans-I/O core, `OpenAIRealtimeAgent` the translator on
the shared transport. Rules followed (see ``/docs/adapters.md``):

* ``session.update`` in the GA shape (``session.type = "realtime"``), audio in/out
  ``audio/pcm`` at 24 kHz, server VAD with ``create_response`` and ``interrupt_response``
  spelled out (both default to true), and no nulls except where the API gives them a
  meaning (``turn_detection: null`` turns VAD off; it also clears ``noise_reduction``,
  ``transcription`` and ``tracing``);
* agent audio from ``response.output_audio.delta`` (beta ``response.audio.delta`` too);
* tools run only from ``function_call`` items whose ``response.output_item.done`` says
  ``completed`` (the ``arguments.done`` event also fires for cancelled responses); each
  answer is a ``function_call_output`` item, and one ``response.create`` follows once the
  response that held the calls is done and every call of it is answered, deferred while
  another response (one server VAD started) is active;
* user speech: ``input_audio_buffer.speech_started`` / ``speech_stopped`` -> `UserSpeech`
  (the avatar listens in between);
* barge-in: ``input_audio_buffer.speech_started`` -> `Interruption`; late deltas of the
  interrupted response are dropped; ``report_played`` sends ``conversation.item.truncate``
  with the played milliseconds, clamped to the audio received for that item, or
  ``conversation.item.delete`` when none of it was played;
* ``error`` -> `AgentError` (code and message), except the benign races
  ``response_cancel_not_active`` and ``conversation_already_has_active_response``.
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import httpx
import numpy as np
import numpy.typing as npt

from adapters._common import (
    NULL,
    Malformed,
    b64decode,
    b64encode,
    dumps,
    env_or,
    explicit_nulls,
    get_obj,
    get_str,
    opt_str,
    require,
)
from adapters._http import fetch_json
from adapters._runtime import AgentRuntime, payload_to_text, transport_options
from adapters._translator import AudioStreamDecoder, ToolCallLedger, safe_receive, summary
from adapters.transport import (
    ConnectTarget,
    ReconnectPolicy,
    TransportFactory,
    TransportOptions,
    WebSocketTransport,
    http_to_ws,
)
from echoagent.audio.pcm import SUPPORTED_RATES, float32_to_pcm16_bytes
from echoagent.audio.resample import StreamingResampler
from echoagent.errors import AudioFormatError, RemoteProtocolError
from echoagent.events import (
    AgentAudio,
    AgentError,
    AgentTranscript,
    AudioFormat,
    Event,
    Interruption,
    RawEvent,
    SessionStarted,
    ToolCall,
    TurnEnded,
    UserSpeech,
    UserTranscript,
)

if TYPE_CHECKING:
    from echoagent.tools import ToolRegistry

log = logging.getLogger(__name__)

PROVIDER = "openai"
DEFAULT_BASE_URL = "https://api.openai.com/v1"
# gpt-realtime and gpt-realtime-2 have announced shutdown dates (openai 3.72 types,
# developers.openai.com/api/docs/deprecations); gpt-realtime-2.1 has none.
DEFAULT_MODEL = "gpt-realtime-2.1"
RATE = 24_000
PCM24 = AudioFormat("pcm16", RATE)
BENIGN_ERROR_CODES = frozenset(
    {"response_cancel_not_active", "conversation_already_has_active_response"}
)

_AUDIO_INPUT_SHORTCUTS = ("turn_detection", "transcription", "noise_reduction")
_AUDIO_DELTA = frozenset({"response.output_audio.delta", "response.audio.delta"})
_AUDIO_DONE = frozenset({"response.output_audio.done", "response.audio.done"})
_TRANSCRIPT_DELTA = frozenset(
    {
        "response.output_audio_transcript.delta",
        "response.audio_transcript.delta",
        "response.output_text.delta",
        "response.text.delta",
    }
)
_TRANSCRIPT_DONE = {
    "response.output_audio_transcript.done": "transcript",
    "response.audio_transcript.done": "transcript",
    "response.output_text.done": "text",
    "response.text.done": "text",
}
_QUIET = frozenset(
    {
        "session.updated",
        "rate_limits.updated",
        "response.content_part.added",
        "response.content_part.done",
        "conversation.item.added",
        "conversation.item.created",
        "conversation.item.done",
        "conversation.item.truncated",
        "conversation.item.deleted",
        "conversation.item.retrieved",
        "input_audio_buffer.committed",
        "input_audio_buffer.cleared",
        "input_audio_buffer.timeout_triggered",
        "conversation.item.input_audio_transcription.segment",
        "output_audio_buffer.started",
        "output_audio_buffer.stopped",
        "output_audio_buffer.cleared",
    }
)


def default_turn_detection() -> dict[str, Any]:
    return {
        "type": "server_vad",
        "threshold": 0.5,
        "prefix_padding_ms": 300,
        "silence_duration_ms": 500,
        "create_response": True,
        "interrupt_response": True,
    }


@dataclass(slots=True)
class OpenAIRealtimeConfig:
    """How to reach OpenAI Realtime and how to configure the session.

    Unset values come from ``OPENAI_API_KEY``, ``OPENAI_BASE_URL`` (default
    ``https://api.openai.com/v1``; it includes ``/v1``), ``OPENAI_REALTIME_MODEL``
    (default `DEFAULT_MODEL`), ``OPENAI_ORG_ID`` and ``OPENAI_PROJECT_ID`` (sent as the
    ``OpenAI-Organization`` / ``OpenAI-Project`` headers). ``tools`` are Realtime
    function tools, already exported (see `tools_from_registry`).

    ``turn_detection=None`` turns server VAD off (push to talk: `commit_user_audio`).
    ``input_transcription`` (e.g. ``{"model": "gpt-4o-mini-transcribe"}``) is what makes
    the server send the user's words; without it no `UserTranscript` arrives.
    """

    api_key: str | None = None
    base_url: str | None = None
    model: str | None = None
    instructions: str | None = None
    voice: str | None = None
    tools: list[dict[str, Any]] = field(default_factory=list)
    tool_choice: str | dict[str, Any] | None = None
    turn_detection: dict[str, Any] | None = field(default_factory=default_turn_detection)
    input_transcription: dict[str, Any] | None = None  # e.g. {"model": "gpt-4o-mini-transcribe"}
    noise_reduction: dict[str, Any] | None = None
    organization: str | None = None
    project: str | None = None
    session_extra: dict[str, Any] = field(default_factory=dict)
    use_ephemeral_secret: bool = False  # mint a client secret and connect with it
    safety_identifier: str | None = None
    reconnect: ReconnectPolicy | None = None
    transport: TransportOptions | None = None
    http_timeout: float = 10.0


@dataclass(frozen=True, slots=True)
class ResolvedOpenAI:
    base_url: str
    api_key: str
    model: str
    organization: str | None = None
    project: str | None = None

    def headers(self, token: str | None = None) -> dict[str, str]:
        """Authorization plus the organization / project headers when they are set."""
        out = {"Authorization": f"Bearer {token or self.api_key}"}
        if self.organization:
            out["OpenAI-Organization"] = self.organization
        if self.project:
            out["OpenAI-Project"] = self.project
        return out


def resolve_config(config: OpenAIRealtimeConfig) -> ResolvedOpenAI:
    base = (
        env_or(config.base_url, "OPENAI_BASE_URL", DEFAULT_BASE_URL) or DEFAULT_BASE_URL
    ).rstrip("/")
    http_to_ws(base)
    key = require(env_or(config.api_key, "OPENAI_API_KEY"), "OPENAI_API_KEY", "the OpenAI API key")
    model = env_or(config.model, "OPENAI_REALTIME_MODEL", DEFAULT_MODEL) or DEFAULT_MODEL
    org = env_or(config.organization, "OPENAI_ORG_ID")
    project = env_or(config.project, "OPENAI_PROJECT_ID")
    return ResolvedOpenAI(base, key, model, org, project)


def realtime_url(base_url: str, model: str) -> str:
    from urllib.parse import urlencode

    return http_to_ws(base_url.rstrip("/")) + "/realtime?" + urlencode({"model": model})


def build_session(config: OpenAIRealtimeConfig, model: str | None = None) -> dict[str, Any]:
    """The GA ``session`` object of ``session.update``. Unset fields are left out; a
    ``turn_detection`` of None is sent as ``null`` (server VAD off)."""
    session: dict[str, Any] = {
        "type": "realtime",
        "model": model,
        "instructions": config.instructions,
        "output_modalities": ["audio"],
        "audio": {
            "input": {
                "format": {"type": "audio/pcm", "rate": RATE},
                "turn_detection": NULL if config.turn_detection is None else config.turn_detection,
                "transcription": config.input_transcription,
                "noise_reduction": config.noise_reduction,
            },
            "output": {"format": {"type": "audio/pcm", "rate": RATE}, "voice": config.voice},
        },
    }
    if config.tools:
        session["tools"] = config.tools
        session["tool_choice"] = config.tool_choice or "auto"
    session.update(config.session_extra)
    return session


def tools_from_registry(registry: ToolRegistry) -> list[dict[str, Any]]:
    """Realtime function tools for every tool in an `echoagent.tools.ToolRegistry`."""
    from echoagent.tools import to_openai_realtime

    return to_openai_realtime(registry)


async def create_client_secret(
    *,
    api_key: str | None = None,
    base_url: str | None = None,
    session: dict[str, Any] | None = None,
    expires_after_seconds: int | None = None,
    client: httpx.AsyncClient | None = None,
    timeout: float = 10.0,
    organization: str | None = None,
    project: str | None = None,
) -> tuple[str, int | None]:
    """``POST /realtime/client_secrets``: an ephemeral ``ek_...`` secret for a browser or
    another process. Returns ``(value, expires_at)``."""
    key = require(env_or(api_key, "OPENAI_API_KEY"), "OPENAI_API_KEY", "the OpenAI API key")
    base = (env_or(base_url, "OPENAI_BASE_URL", DEFAULT_BASE_URL) or DEFAULT_BASE_URL).rstrip("/")
    body: dict[str, Any] = {"session": session or {"type": "realtime"}}
    if expires_after_seconds is not None:
        body["expires_after"] = {"anchor": "created_at", "seconds": expires_after_seconds}
    headers = ResolvedOpenAI(base, key, "", organization, project).headers()
    data = await fetch_json("POST", base + "/realtime/client_secrets", provider="OpenAI",
                            what="client-secret", client=client, timeout=timeout,
                            headers={**headers, "Content-Type": "application/json"},
                            content=dumps(body))
    value = data.get("value")
    if not isinstance(value, str) or not value:
        raise RemoteProtocolError("client-secret 'value' is not a string")
    expires = data.get("expires_at")
    return value, expires if isinstance(expires, int) else None


def _format_from(obj: Any) -> AudioFormat:
    """A GA format object (or a beta string) to an AudioFormat; unknown -> PCM 24 kHz."""
    if isinstance(obj, dict):
        ftype = obj.get("type")
        if ftype == "audio/pcmu":
            return AudioFormat("ulaw", 8_000)
        if ftype == "audio/pcma":
            return AudioFormat("alaw", 8_000)
        rate = obj.get("rate", RATE)
        if isinstance(rate, bool) or not isinstance(rate, int) or rate not in SUPPORTED_RATES:
            # a rate we cannot resample from (0, 1, 10**30, "24000") would fail every delta
            raise AudioFormatError(f"unsupported PCM rate {rate!r} in the session's audio "
                                   f"format; supported: {', '.join(map(str, SUPPORTED_RATES))}")
        return AudioFormat("pcm16", rate)
    if obj == "g711_ulaw":
        return AudioFormat("ulaw", 8_000)
    if obj == "g711_alaw":
        return AudioFormat("alaw", 8_000)
    return PCM24


@dataclass(slots=True)
class _Item:
    """Audio received for one assistant item (for clamping the truncate)."""

    response_id: str | None
    samples: int = 0  # at the wire rate
    rate: int = RATE
    done: bool = False
    truncated: bool = False
    deleted: bool = False

    @property
    def received_ms(self) -> int:
        return math.floor(self.samples * 1000 / self.rate)


@dataclass(slots=True)
class _Response:
    calls: set[str] = field(default_factory=set)
    done: bool = False
    interrupted: bool = False
    followup_sent: bool = False


class OpenAIRealtimeTranslator:
    """Sans-I/O OpenAI Realtime protocol state machine (GA, tolerant of beta names)."""

    provider = PROVIDER

    def __init__(
        self, config: OpenAIRealtimeConfig | None = None, model: str | None = None
    ) -> None:
        self.config = config or OpenAIRealtimeConfig()
        self.model = model
        self._outbox: list[str] = []
        self.calls = ToolCallLedger()
        self._warned_types: set[str] = set()
        self._counter = 0
        self._reset_connection()

    def _reset_connection(self) -> None:
        self.session_id: str | None = None
        self.output_format = PCM24
        self.input_format = PCM24
        td = self.config.turn_detection
        self.server_interrupts = td is not None and bool(td.get("interrupt_response", True))
        self.active_response: str | None = None
        self.create_in_flight = False
        self.want_response = False  # a send_text is waiting for the active response to end
        self.responses: dict[str, _Response] = {}
        self.items: dict[str, _Item] = {}
        self.last_audio_item: str | None = None
        self.last_audio_event: str | None = None
        self._call_names: dict[str, tuple[str, str | None]] = {}  # item_id -> (call_id, name)
        self._arg_parts: dict[str, list[str]] = {}  # call_id -> argument deltas
        self.dropped_audio_events = 0
        self._stream: AudioStreamDecoder[tuple[str | None, str | None]] = AudioStreamDecoder()
        self._input_resampler: StreamingResampler | None = None
        self._input_rate: int | None = None

    def _client_event_id(self) -> str:
        self._counter += 1
        return f"echoagent_{self._counter}"

    def _frame(self, msg: dict[str, Any]) -> str:
        msg.setdefault("event_id", self._client_event_id())
        return dumps(msg)

    def start(self) -> list[str]:
        self.calls.new_connection()
        self._reset_connection()
        self._outbox.clear()
        return self.session_update(build_session(self.config, self.model))

    def data_to_send(self) -> list[str]:
        out, self._outbox = self._outbox, []
        return out

    def keepalive_reply(self, frame: str | bytes) -> str | None:
        """Realtime has no application-level keepalive (websocket pings only)."""
        return None

    # --- incoming ---------------------------------------------------------------------

    @property
    def pending_calls(self) -> dict[str, ToolCall]:
        return self.calls.pending

    def receive(self, frame: str | bytes) -> list[Event]:
        """Translate one frame. Never raises: malformed input becomes an AgentError."""
        return safe_receive(frame, self._dispatch, "OpenAI", noun="event")

    def _dispatch(self, msg: dict[str, Any]) -> list[Event]:
        mtype = msg.get("type")
        if not isinstance(mtype, str):
            raise Malformed("event has no string 'type'")
        if mtype in _AUDIO_DELTA:
            return self._on_audio_delta(msg)
        if mtype in _TRANSCRIPT_DELTA:
            return self._on_transcript_delta(msg)
        if mtype in _AUDIO_DONE:
            return self._on_audio_done(msg)
        if mtype in _TRANSCRIPT_DONE:
            text = get_str(msg, _TRANSCRIPT_DONE[mtype], "")
            return [AgentTranscript(text, final=True, response_id=opt_str(msg, "response_id"))]
        if mtype == "response.function_call_arguments.delta":
            call_id = get_str(msg, "call_id")
            self._arg_parts.setdefault(call_id, []).append(get_str(msg, "delta", ""))
            return []
        if mtype == "response.function_call_arguments.done":
            call_id = get_str(msg, "call_id")
            args = opt_str(msg, "arguments")
            if args:
                self._arg_parts[call_id] = [args]
            return []
        if mtype == "response.output_item.added":
            return self._on_item_added(get_obj(msg, "item"))
        if mtype == "response.output_item.done":
            return self._on_item_done(msg)
        if mtype == "response.created":
            return self._on_response_created(get_obj(msg, "response"))
        if mtype == "response.done":
            return self._on_response_done(get_obj(msg, "response"))
        if mtype == "input_audio_buffer.speech_started":
            return [*self._on_speech_started(), UserSpeech(True)]
        if mtype == "input_audio_buffer.speech_stopped":
            return [UserSpeech(False)]
        if mtype == "conversation.item.input_audio_transcription.delta":
            delta = opt_str(msg, "delta") or ""
            return [UserTranscript(delta, final=False)] if delta else []
        if mtype == "conversation.item.input_audio_transcription.completed":
            return [UserTranscript(get_str(msg, "transcript", "").strip(), final=True)]
        if mtype == "conversation.item.input_audio_transcription.failed":
            err = msg.get("error") if isinstance(msg.get("error"), dict) else {}
            assert isinstance(err, dict)
            return [
                AgentError(
                    str(err.get("message") or "user transcription failed"),
                    code=_str_or_none(err.get("code")) or "transcription_failed",
                    raw=msg,
                )
            ]
        if mtype in ("session.created", "session.updated"):
            return self._on_session(mtype, get_obj(msg, "session"))
        if mtype == "error":
            return self._on_error(msg)
        if mtype in _QUIET:
            return []
        if mtype.startswith(("mcp_list_tools.", "response.mcp_call")):
            return [RawEvent(mtype, {k: v for k, v in msg.items() if k != "type"})]
        if mtype not in self._warned_types:
            self._warned_types.add(mtype)
            log.info("ignoring unknown OpenAI Realtime event %r", mtype)
        return []

    def _on_session(self, mtype: str, session: dict[str, Any]) -> list[Event]:
        audio = session.get("audio")
        if isinstance(audio, dict):
            out = audio.get("output")
            inp = audio.get("input")
            if isinstance(out, dict) and "format" in out:
                self.output_format = _format_from(out.get("format"))
            if isinstance(inp, dict):
                if "format" in inp:
                    self.input_format = _format_from(inp.get("format"))
                td = inp.get("turn_detection")
                if isinstance(td, dict):
                    self.server_interrupts = bool(td.get("interrupt_response", True))
                elif "turn_detection" in inp and td is None:
                    self.server_interrupts = False
        elif "output_audio_format" in session:  # beta shape
            self.output_format = _format_from(session.get("output_audio_format"))
        if mtype == "session.updated":
            return []
        self.session_id = opt_str(session, "id")
        return [
            SessionStarted(
                agent_output_format=self.output_format,
                user_input_format=self.input_format,
                conversation_id=self.session_id,
                provider=PROVIDER,
            )
        ]

    def _on_response_created(self, response: dict[str, Any]) -> list[Event]:
        rid = get_str(response, "id")
        self.active_response = rid
        self.create_in_flight = False
        self.responses.setdefault(rid, _Response())
        return []

    def _on_audio_delta(self, msg: dict[str, Any]) -> list[Event]:
        rid = opt_str(msg, "response_id")
        item_id = opt_str(msg, "item_id")
        data = b64decode(msg.get("delta", ""), "delta")
        resp = self.responses.get(rid) if rid else None
        if resp is not None and resp.interrupted:
            self.dropped_audio_events += 1  # deltas keep coming until the cancel lands
            return []
        events: list[Event] = []
        events.extend(self._audio_tail(self._stream.switch((rid, item_id))))
        if not data:
            return events
        fmt = self.output_format
        if item_id is not None:
            item = self.items.get(item_id)
            if item is None:
                item = self.items[item_id] = _Item(rid, rate=fmt.sample_rate)
            item.samples += len(data) // (2 if fmt.encoding == "pcm16" else 1)
            self.last_audio_item = item_id
        self.last_audio_event = opt_str(msg, "event_id")
        pcm = self._stream.push(data, fmt)
        if pcm.size:
            events.append(
                AgentAudio(pcm, event_id=self.last_audio_event, response_id=rid, item_id=item_id)
            )
        return events

    @staticmethod
    def _audio_tail(tail: tuple[tuple[str | None, str | None], npt.NDArray[np.float32]] | None,
                    ) -> list[Event]:
        if tail is None:
            return []
        (rid, item_id), pcm = tail
        return [AgentAudio(pcm, response_id=rid, item_id=item_id)]

    def _on_audio_done(self, msg: dict[str, Any]) -> list[Event]:
        item_id = opt_str(msg, "item_id")
        if item_id and item_id in self.items:
            self.items[item_id].done = True
        if self._stream.is_current((opt_str(msg, "response_id"), item_id)):
            return self._audio_tail(self._stream.finish())
        return []

    def _on_transcript_delta(self, msg: dict[str, Any]) -> list[Event]:
        rid = opt_str(msg, "response_id")
        resp = self.responses.get(rid) if rid else None
        if resp is not None and resp.interrupted:
            return []
        delta = get_str(msg, "delta", "")
        return [AgentTranscript(delta, final=False, response_id=rid)] if delta else []

    def _on_item_added(self, item: dict[str, Any]) -> list[Event]:
        if item.get("type") == "function_call":
            item_id = opt_str(item, "id")
            call_id = opt_str(item, "call_id")
            if item_id and call_id:
                self._call_names[item_id] = (call_id, opt_str(item, "name"))
        return []

    def _on_item_done(self, msg: dict[str, Any]) -> list[Event]:
        item = get_obj(msg, "item")
        if item.get("type") != "function_call":
            return []
        rid = opt_str(msg, "response_id")
        item_id = opt_str(item, "id")
        call_id = opt_str(item, "call_id")
        name = opt_str(item, "name")
        if item_id and item_id in self._call_names:
            known_call, known_name = self._call_names.pop(item_id)
            call_id = call_id or known_call
            name = name or known_name
        if not call_id or not name:
            raise Malformed("function_call item without call_id or name")
        status = item.get("status")
        if status != "completed":
            self._arg_parts.pop(call_id, None)
            log.info("not running tool call %s: item status %r", call_id, status)
            return []
        if self.calls.seen(call_id):
            return []  # dedupe by call_id
        raw_args = opt_str(item, "arguments") or "".join(self._arg_parts.pop(call_id, []))
        self._arg_parts.pop(call_id, None)
        arguments: dict[str, Any] | str
        if not raw_args.strip():
            arguments = {}
        else:
            try:
                parsed = json.loads(raw_args)
            except ValueError:
                parsed = None
            arguments = parsed if isinstance(parsed, dict) else raw_args
        call = ToolCall(call_id=call_id, name=name, arguments=arguments, response_id=rid)
        self.calls.add(call)
        if rid:
            self.responses.setdefault(rid, _Response()).calls.add(call_id)
        return [call]

    def _on_response_done(self, response: dict[str, Any]) -> list[Event]:
        rid = opt_str(response, "id")
        if rid is not None:
            resp = self.responses.setdefault(rid, _Response())
            resp.done = True
        if self.active_response == rid or rid is None:
            self.active_response = None
        self.create_in_flight = False
        events = self._audio_tail(self._stream.finish())
        events.append(TurnEnded(response_id=rid))
        status = response.get("status")
        if status == "failed":
            details = response.get("status_details")
            err = details.get("error") if isinstance(details, dict) else None
            message = err.get("message") if isinstance(err, dict) else None
            code = err.get("code") if isinstance(err, dict) else None
            events.append(
                AgentError(
                    str(message or "response failed"),
                    code=_str_or_none(code) or "response_failed",
                    raw=summary({"response": response}),
                )
            )
        self._maybe_followup(rid)
        self._maybe_send_wanted()
        return events

    def _on_speech_started(self) -> list[Event]:
        rid = self.active_response
        target = rid
        if rid is not None:
            self.responses.setdefault(rid, _Response()).interrupted = True
            if not self.server_interrupts:
                self._outbox.append(self._frame({"type": "response.cancel", "response_id": rid}))
        elif self.last_audio_item and self.last_audio_item in self.items:
            target = self.items[self.last_audio_item].response_id
        self._stream.drop()  # the unplayed resampler tail is never heard
        return [
            Interruption(
                reason="user_speech", last_event_id=self.last_audio_event, response_id=target
            )
        ]

    def _on_error(self, msg: dict[str, Any]) -> list[Event]:
        err = msg.get("error")
        if not isinstance(err, dict):
            err = {}
        code = _str_or_none(err.get("code"))
        message = str(err.get("message") or "OpenAI Realtime reported an error")
        if code in BENIGN_ERROR_CODES:
            if code == "conversation_already_has_active_response":
                # Our create lost a race with a server-VAD response: ask again once that
                # response is done, or the model never speaks about the tool result.
                self.create_in_flight = False
                self.want_response = True
            log.info("benign Realtime error %s: %s", code, message)
            return []
        return [
            AgentError(message, code=code or _str_or_none(err.get("type")), fatal=False, raw=msg)
        ]

    # --- the response.create slot -----------------------------------------------------

    def _maybe_followup(self, rid: str | None) -> None:
        """One response.create after a response's calls are all answered and it is done."""
        if rid is None:
            return
        resp = self.responses.get(rid)
        if resp is None or not resp.done or not resp.calls or resp.followup_sent:
            return
        if any(c in self.pending_calls for c in resp.calls):
            return
        resp.followup_sent = True
        self.want_response = True  # deferred while another response is active
        self._maybe_send_wanted()

    def _maybe_send_wanted(self) -> None:
        if self.want_response and self.active_response is None and not self.create_in_flight:
            self.want_response = False
            self._create_response()

    def _create_response(self) -> None:
        self.create_in_flight = True
        self._outbox.append(self._frame({"type": "response.create"}))

    # --- outgoing ---------------------------------------------------------------------

    def session_update(self, session: dict[str, Any]) -> list[str]:
        """A ``session.update``; ``session.type`` is always set (GA requires it)."""
        body = dict(session)
        body["type"] = body.get("type") or "realtime"
        return [self._frame({"type": "session.update", "session": body})]

    def partial_session_update(self, fields: dict[str, Any]) -> list[str]:
        """A ``session.update`` that changes only ``fields``; a None there is sent as
        ``null`` (it clears the field). ``turn_detection``, ``transcription`` and
        ``noise_reduction`` given at the top level go to ``audio.input``."""
        body = dict(fields)
        audio = dict(body.pop("audio", None) or {})
        audio_in = dict(audio.get("input") or {})
        for key in _AUDIO_INPUT_SHORTCUTS:
            if key in body:
                audio_in[key] = body.pop(key)
        if audio_in:
            audio["input"] = audio_in
        if audio:
            body["audio"] = audio
        if "turn_detection" in audio_in:
            td = audio_in["turn_detection"]
            self.server_interrupts = isinstance(td, dict) and bool(
                td.get("interrupt_response", True)
            )
        return self.session_update(explicit_nulls(body))

    def commit_audio(self, respond: bool = True) -> list[str]:
        """Push to talk: ``input_audio_buffer.commit`` (the buffered audio becomes a user
        item), then a ``response.create`` if ``respond`` (deferred while a response is
        active)."""
        frames = [self._frame({"type": "input_audio_buffer.commit"})]
        if respond:
            self.want_response = True
            self._maybe_send_wanted()
            frames.extend(self.data_to_send())
        return frames

    def clear_audio(self) -> list[str]:
        """``input_audio_buffer.clear``: drop the audio appended since the last commit."""
        return [self._frame({"type": "input_audio_buffer.clear"})]

    def tool_result(self, call_id: str, ok: bool, payload: str | Mapping[str, Any]) -> list[str]:
        call = self.calls.take(call_id)
        if call is None:
            return []
        text = payload_to_text(payload)
        if not ok:  # Realtime has no is_error flag: say it in the output the LLM reads
            text = json.dumps({"ok": False, "error": text}, ensure_ascii=False)
        frames = [
            self._frame(
                {
                    "type": "conversation.item.create",
                    "item": {"type": "function_call_output", "call_id": call_id, "output": text},
                }
            )
        ]
        self._maybe_followup(call.response_id)
        frames.extend(self.data_to_send())
        return frames

    def user_audio(self, pcm: npt.NDArray[np.float32], sample_rate: int = 24_000) -> list[str]:
        x = np.asarray(pcm, dtype=np.float32).reshape(-1)
        if sample_rate != RATE:
            if self._input_resampler is None or self._input_rate != sample_rate:
                self._input_resampler = StreamingResampler(sample_rate, RATE)
                self._input_rate = sample_rate
            x = self._input_resampler.push(x)
        if x.size == 0:
            return []
        data = float32_to_pcm16_bytes(x)
        step = 8 * 1024 * 1024  # stay far below the 15 MiB per-append limit
        return [
            self._frame(
                {"type": "input_audio_buffer.append", "audio": b64encode(data[i : i + step])}
            )
            for i in range(0, len(data), step)
        ]

    def user_text(self, text: str) -> list[str]:
        """A user ``input_text`` item, then ``response.create`` (deferred while a response
        is active, to avoid ``conversation_already_has_active_response``)."""
        item = {
            "type": "message",
            "role": "user",
            "content": [{"type": "input_text", "text": text}],
        }
        frames = [self._frame({"type": "conversation.item.create", "item": item})]
        self.want_response = True
        self._maybe_send_wanted()
        frames.extend(self.data_to_send())
        return frames

    def contextual_update(self, text: str) -> list[str]:
        """Background context as a system message; starts no response."""
        item = {
            "type": "message",
            "role": "system",
            "content": [{"type": "input_text", "text": text}],
        }
        return [self._frame({"type": "conversation.item.create", "item": item})]

    def truncate(self, item_id: str, audio_end_ms: int) -> list[str]:
        return [
            self._frame(
                {
                    "type": "conversation.item.truncate",
                    "item_id": item_id,
                    "content_index": 0,
                    "audio_end_ms": int(audio_end_ms),
                }
            )
        ]

    def played(self, item_id: str | None, audio_end_ms: int) -> list[str]:
        """After a barge-in: ``conversation.item.truncate`` to what was heard (clamped to
        the audio received for the item), or ``conversation.item.delete`` when none of it
        was heard (a 0 ms truncate is refused, and the unheard reply must not stay in the
        model's context). Nothing when the item is unknown, already cut, or played to
        its end."""
        item_id = item_id or self.last_audio_item
        if item_id is None or item_id not in self.items:
            return []
        item = self.items[item_id]
        played = min(int(audio_end_ms), item.received_ms)
        if item.truncated or item.deleted:
            return []
        if played <= 0:
            item.deleted = True
            return [self._frame({"type": "conversation.item.delete", "item_id": item_id})]
        if item.done and played >= item.received_ms:
            return []
        item.truncated = True
        return self.truncate(item_id, played)

    def cancel_response(self) -> list[str]:
        rid = self.active_response
        if rid is None:
            return []
        self.responses.setdefault(rid, _Response()).interrupted = True
        return [self._frame({"type": "response.cancel", "response_id": rid})]


def _str_or_none(value: Any) -> str | None:
    return None if value is None else str(value)


class OpenAIRealtimeAgent(AgentRuntime):
    """An OpenAI Realtime session as a `echoagent.agent.VoiceAgent`."""

    def __init__(self, config: OpenAIRealtimeConfig | None = None, *,
                 transport: TransportFactory = WebSocketTransport) -> None:
        self.config = config or OpenAIRealtimeConfig()
        self.resolved = resolve_config(self.config)
        self.translator: OpenAIRealtimeTranslator = OpenAIRealtimeTranslator(
            self.config, self.resolved.model
        )
        options = transport_options(self.config.transport, self.config.reconnect)
        super().__init__(self.translator, transport(self._target, options))

    async def _target(self) -> ConnectTarget:
        res = self.resolved
        token = res.api_key
        if self.config.use_ephemeral_secret:
            token, _ = await create_client_secret(
                api_key=res.api_key,
                base_url=res.base_url,
                session={"type": "realtime", "model": res.model},
                timeout=self.config.http_timeout,
                organization=res.organization,
                project=res.project,
            )
        headers = res.headers(token)
        if self.config.safety_identifier:
            headers["OpenAI-Safety-Identifier"] = self.config.safety_identifier
        return ConnectTarget(realtime_url(res.base_url, res.model), headers)

    async def update_session(self, **session: Any) -> None:
        """Send a partial ``session.update``: only the given fields change, and a None is
        sent as ``null``, which clears the field (``turn_detection=None`` turns server
        VAD off; ``transcription`` / ``noise_reduction`` / ``turn_detection`` may be
        given at the top level and go to ``audio.input``)."""
        await self._send_frames(self.translator.partial_session_update(session))

    async def commit_user_audio(self, respond: bool = True) -> None:
        """Push to talk: end the user's turn (``input_audio_buffer.commit``) and, if
        ``respond``, ask for a reply. Use with ``turn_detection=None``."""
        await self._send_frames(self.translator.commit_audio(respond))

    async def clear_user_audio(self) -> None:
        """Drop the audio sent since the last commit (``input_audio_buffer.clear``)."""
        await self._send_frames(self.translator.clear_audio())

    async def send_contextual_update(self, text: str) -> None:
        await self._send_frames(self.translator.contextual_update(text))

    async def cancel_response(self) -> None:
        await self._send_frames(self.translator.cancel_response())


__all__ = [
    "DEFAULT_BASE_URL",
    "DEFAULT_MODEL",
    "NULL",
    "OpenAIRealtimeAgent",
    "OpenAIRealtimeConfig",
    "OpenAIRealtimeTranslator",
    "build_session",
    "create_client_secret",
    "default_turn_detection",
    "realtime_url",
    "resolve_config",
    "tools_from_registry",
]
