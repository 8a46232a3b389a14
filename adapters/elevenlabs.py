"""ElevenLabs Agents (Conversational AI) over its conversation websocket.

`ElevenLabsTranslator` is the sans-I/O protocol core: wire frames in, `echoagent.events`
out; commands in, wire frames out. `ElevenLabsAgent` is that translator on the shared
websocket transport, and is what users hold. The rules followed here come from the
official SDKs (see ``/docs/adapters.md``):

* the client speaks first with ``conversation_initiation_client_data``;
* audio is in the format the ``conversation_initiation_metadata`` message names
  (``pcm_8000`` ... ``pcm_48000``, ``ulaw_8000``) and is converted to 24 kHz float32;
* barge-in follows the Python/Node SDK rule: after an ``interruption`` with event id N,
  every ``audio`` whose event id is <= N is stale and dropped;
* ``ping`` is answered at once with a ``pong`` echoing its ``event_id``;
* only ``client_tool_call`` asks us to run a tool (``agent_tool_request`` and friends are
  notifications); the answer's ``result`` is always a string (an object closes the socket
  with 1008).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any
from urllib.parse import parse_qs, urlencode, urlsplit

import httpx
import numpy as np
import numpy.typing as npt

from adapters._common import (
    Malformed,
    b64decode,
    b64encode,
    dumps,
    env_or,
    get_obj,
    get_str,
    loads_object,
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
from echoagent.audio.pcm import (
    float32_to_pcm16_bytes,
    parse_format_name,
    ulaw_encode,
)
from echoagent.audio.resample import StreamingResampler
from echoagent.errors import (
    AudioFormatError,
    AuthenticationError,
    LocalProtocolError,
    RemoteProtocolError,
)
from echoagent.events import (
    AgentAlignment,
    AgentAudio,
    AgentError,
    AgentTranscript,
    Event,
    Interruption,
    RawEvent,
    SessionStarted,
    ToolCall,
    TurnEnded,
    UserSpeech,
    UserTranscript,
)

log = logging.getLogger(__name__)

PROVIDER = "elevenlabs"
DEFAULT_BASE_URL = "https://api.elevenlabs.io"
WS_PATH = "/v1/convai/conversation"
SIGNED_URL_PATH = "/v1/convai/conversation/get-signed-url"
DEFAULT_FORMAT = "pcm_16000"  # what JS assumes when the metadata omits a format
MAX_HELD_AUDIO_S = 5.0  # mic audio kept while the input format is not known yet
# The user talks from a `vad_score` of VAD_START up until it falls below VAD_STOP (the gap
# keeps a score hovering around one threshold from flickering the avatar's listening).
VAD_START = 0.6
VAD_STOP = 0.3

# Sent by the server, no typed equivalent, never acted upon (tool notifications included:
# executing on agent_tool_request runs the tool twice, Android SDK #76).
_PASSTHROUGH = frozenset(
    {
        "agent_tool_request",
        "agent_tool_response",
        "agent_tool_response_full_payload",
        "mcp_tool_call",
        "mcp_connection_status",
        "asr_initiation_metadata",
        "context_usage",
        "guardrail_triggered",
        "rich_content",
        "agent_typing",
        "external_agent_connected",
        "external_agent_disconnected",
        "agent_response_metadata",
        "client_error",
        "dtmf_request",
    }
)
_QUIET = frozenset(
    {
        "internal_turn_probability",
        "internal_tentative_agent_response",
        "agent_reasoning_response_part",
    }
)
# Close codes after which ElevenLabs will refuse again (contract/input errors). 1002 is
# not among them: it mostly carries transient failures (timeouts, LLM/TTS/ASR errors), so
# the type of the ``error`` event before it decides (`GIVE_UP_ERROR_TYPES`).
FATAL_CLOSE_CODES = frozenset({1008})
# Error types (``ConversationErrorType`` of the ElevenLabs API) that a new conversation
# with the same settings would meet again: policy, configuration, quota, bad requests.
GIVE_UP_ERROR_TYPES = frozenset(
    {
        "safety_violation",
        "guardrail_triggered",
        "invalid_client_request",
        "agent_configuration_error",
        "permission_error",
        "entitlement_exceeded",
        "max_duration_exceeded",
        "blocked_by_user",
        "call_rejected",
    }
)


@dataclass(slots=True)
class ElevenLabsConfig:
    """How to reach an ElevenLabs agent and what to tell it at the start.

    Unset values come from the environment: ``ELEVENLABS_AGENT_ID``,
    ``ELEVENLABS_API_KEY`` (only needed for private agents, ``requires_auth=True``) and
    ``ELEVENLABS_BASE_URL`` (default ``https://api.elevenlabs.io``).
    """

    agent_id: str | None = None
    api_key: str | None = None
    base_url: str | None = None
    requires_auth: bool = False  # private agent: fetch a signed URL with the API key first
    # A signed URL your backend already fetched. It is reused on a reconnect unless it
    # was requested with include_conversation_id (then it is single-use and a reconnect
    # needs api_key to fetch a new one).
    signed_url: str | None = None
    conversation_config_override: dict[str, Any] | None = None
    dynamic_variables: dict[str, str | int | float | bool] | None = None
    custom_llm_extra_body: dict[str, Any] | None = None
    user_id: str | None = None
    text_only: bool = False
    environment: str | None = None
    extra_initiation: dict[str, Any] = field(default_factory=dict)
    max_held_audio_s: float = MAX_HELD_AUDIO_S  # mic audio held until the input format is known
    reconnect: ReconnectPolicy | None = None
    transport: TransportOptions | None = None
    http_timeout: float = 10.0


@dataclass(frozen=True, slots=True)
class ResolvedElevenLabs:
    base_url: str
    agent_id: str | None
    api_key: str | None


def resolve_config(config: ElevenLabsConfig) -> ResolvedElevenLabs:
    """Fill from the environment; raise ConfigurationError naming the missing variable."""
    base = (
        env_or(config.base_url, "ELEVENLABS_BASE_URL", DEFAULT_BASE_URL) or DEFAULT_BASE_URL
    ).rstrip("/")
    http_to_ws(base)  # validates the scheme early
    api_key = env_or(config.api_key, "ELEVENLABS_API_KEY")
    if config.signed_url:
        # The signed URL's query names the agent; keep it for fetching a new URL on reconnect.
        from_url = parse_qs(urlsplit(config.signed_url).query).get("agent_id", [None])[0]
        return ResolvedElevenLabs(base, config.agent_id or from_url, api_key)
    agent_id = require(
        env_or(config.agent_id, "ELEVENLABS_AGENT_ID"),
        "ELEVENLABS_AGENT_ID",
        "the ElevenLabs agent id",
    )
    if config.requires_auth:
        api_key = require(
            api_key, "ELEVENLABS_API_KEY", "the ElevenLabs API key (needed for a private agent)"
        )
    return ResolvedElevenLabs(base, agent_id, api_key)


def public_agent_url(base_url: str, agent_id: str, environment: str | None = None) -> str:
    """The websocket URL of a public agent: ``agent_id`` (and ``environment``) only; the
    ``source`` / ``version`` the official SDKs add name their own SDK, not us."""
    query: dict[str, str] = {"agent_id": agent_id}
    if environment:
        query["environment"] = environment
    return http_to_ws(base_url.rstrip("/")) + WS_PATH + "?" + urlencode(query)


def signed_url_is_single_use(url: str) -> bool:
    """A signed URL fetched with ``include_conversation_id`` carries a conversation id and
    its signature cannot be used again; without it the URL may be reused until it expires."""
    return "conversation_id" in parse_qs(urlsplit(url).query)


async def get_signed_url(
    agent_id: str,
    *,
    api_key: str | None = None,
    base_url: str | None = None,
    client: httpx.AsyncClient | None = None,
    timeout: float = 10.0,
    include_conversation_id: bool | None = None,
    environment: str | None = None,
) -> str:
    """``GET /v1/convai/conversation/get-signed-url`` with ``xi-api-key``: a one-use
    ``wss://`` URL for a private agent. Raises AuthenticationError, ConnectionError_ or
    RemoteProtocolError."""
    key = require(
        env_or(api_key, "ELEVENLABS_API_KEY"), "ELEVENLABS_API_KEY", "the ElevenLabs API key"
    )
    base = (env_or(base_url, "ELEVENLABS_BASE_URL", DEFAULT_BASE_URL) or DEFAULT_BASE_URL).rstrip(
        "/"
    )
    params: dict[str, str] = {"agent_id": agent_id}
    if include_conversation_id is not None:
        params["include_conversation_id"] = "true" if include_conversation_id else "false"
    if environment:
        params["environment"] = environment
    body = await fetch_json("GET", base + SIGNED_URL_PATH, provider="ElevenLabs", what="signed-URL",
                            headers={"xi-api-key": key}, client=client, timeout=timeout,
                            params=params)
    signed = body.get("signed_url")
    if not isinstance(signed, str) or not signed.startswith(("ws://", "wss://")):
        raise RemoteProtocolError(f"signed_url is not a websocket URL: {signed!r}")
    return signed


def build_initiation(config: ElevenLabsConfig) -> dict[str, Any]:
    """The ``conversation_initiation_client_data`` message (fields left out when unset)."""
    override = dict(config.conversation_config_override or {})
    if config.text_only:
        conv = dict(override.get("conversation") or {})
        conv.setdefault("text_only", True)  # schema location, not Py's top-level key
        override["conversation"] = conv
    msg: dict[str, Any] = {"type": "conversation_initiation_client_data"}
    if override:
        msg["conversation_config_override"] = override
    if config.custom_llm_extra_body:
        msg["custom_llm_extra_body"] = config.custom_llm_extra_body
    if config.dynamic_variables:
        msg["dynamic_variables"] = config.dynamic_variables
    if config.user_id:
        msg["user_id"] = config.user_id
    if config.environment:
        msg["environment"] = config.environment
    # No source_info: its ``source`` is a closed enum of ElevenLabs' own integrations
    # (ConversationInitiationSource) and the field is optional.
    msg.update(config.extra_initiation)
    return msg


def _event_id(value: Any) -> int | None:
    """The SDKs parse with int()/parseInt, so tolerate numeric strings."""
    if value is None:
        return None
    if isinstance(value, bool):
        raise Malformed("event_id must be an integer, got a boolean")
    if isinstance(value, int):
        return value
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, str):
        try:
            return int(value.strip())
        except ValueError:
            pass
    raise Malformed(f"event_id must be an integer, got {value!r:.40}")


class ElevenLabsTranslator:
    """Sans-I/O ElevenLabs protocol state machine.

    ``receive(frame) -> list[Event]``; automatic replies (``pong``) queue up for
    ``data_to_send()``; commands return the frames to send. One instance spans
    reconnects: ``start()`` begins a new conversation and resets per-connection state.
    """

    provider = PROVIDER

    def __init__(self, config: ElevenLabsConfig | None = None, *,
                 transport: TransportFactory = WebSocketTransport) -> None:
        self.config = config or ElevenLabsConfig()
        self._outbox: list[str] = []
        self.calls = ToolCallLedger()
        self._warned_types: set[str] = set()
        self._reset_connection()

    # --- connection state -------------------------------------------------------------

    def _reset_connection(self) -> None:
        self.conversation_id: str | None = None
        self.agent_output_format = parse_format_name(DEFAULT_FORMAT)
        self.user_input_format = parse_format_name(DEFAULT_FORMAT)
        self.metadata_received = False
        self.last_interrupt_id = 0
        self.last_audio_event_id: int | None = None
        self.dropped_audio_events = 0
        self.held_audio_dropped_s = 0.0  # mic audio lost because the hold was full
        self._stream: AudioStreamDecoder[int | None] = AudioStreamDecoder()
        self._input_resampler: StreamingResampler | None = None
        self._input_key: tuple[int, int] | None = None
        self._held_audio: list[tuple[npt.NDArray[np.float32], int]] = []
        self.last_error_type: str | None = None  # of the latest ``error`` event
        self.user_speaking = False  # from the ``vad_score`` stream (`UserSpeech`)

    def start(self) -> list[str]:
        """Frames to send right after the socket opens (also after a reconnect, which is
        a new ElevenLabs conversation: event ids restart and old tool calls are void)."""
        self.calls.new_connection()
        self._reset_connection()
        self._outbox.clear()
        return [dumps(build_initiation(self.config))]

    def data_to_send(self) -> list[str]:
        out, self._outbox = self._outbox, []
        return out

    # --- incoming ---------------------------------------------------------------------

    @property
    def pending_calls(self) -> dict[str, ToolCall]:
        return self.calls.pending

    def receive(self, frame: str | bytes) -> list[Event]:
        """Translate one frame. Never raises: malformed input becomes an AgentError."""
        return safe_receive(frame, self._dispatch, "ElevenLabs")

    def _dispatch(self, msg: dict[str, Any]) -> list[Event]:
        mtype = msg.get("type")
        if not isinstance(mtype, str):
            raise Malformed("message has no string 'type'")
        if mtype == "audio":
            return self._on_audio(get_obj(msg, "audio_event"))
        if mtype == "ping":
            return self._on_ping(get_obj(msg, "ping_event"))
        if mtype == "conversation_initiation_metadata":
            return self._on_metadata(get_obj(msg, "conversation_initiation_metadata_event"))
        if mtype == "interruption":
            raw = msg.get("interruption_event")
            return self._on_interruption(raw if isinstance(raw, dict) else {})
        if mtype == "client_tool_call":
            return self._on_tool_call(get_obj(msg, "client_tool_call"))
        if mtype == "agent_response":
            ev = get_obj(msg, "agent_response_event")
            return [AgentTranscript(get_str(ev, "agent_response").strip(), final=True)]
        if mtype == "agent_response_correction":
            ev = get_obj(msg, "agent_response_correction_event")
            text = get_str(ev, "corrected_agent_response").strip()
            return [AgentTranscript(text, final=True, corrected=True)]
        if mtype == "agent_chat_response_part":
            part = get_obj(msg, "text_response_part")
            text = opt_str(part, "text") or ""
            return [AgentTranscript(text, final=False)] if text else []
        if mtype == "vad_score":
            return self._on_vad(get_obj(msg, "vad_score_event").get("vad_score"))
        if mtype == "user_transcript":
            ev = get_obj(msg, "user_transcription_event")
            done = [UserTranscript(get_str(ev, "user_transcript").strip(), final=True)]
            return [*self._user_stopped(), *done]
        if mtype == "tentative_user_transcript":
            ev = get_obj(msg, "tentative_user_transcription_event")
            return [UserTranscript(get_str(ev, "user_transcript").strip(), final=False)]
        if mtype == "agent_response_complete":
            # Payload UNVERIFIED; not guaranteed to fire, so it only flushes and reports.
            return [*self._finish_stream(), TurnEnded()]
        if mtype == "error":
            return [self._on_error(msg)]
        if mtype in _PASSTHROUGH:
            body = {k: v for k, v in msg.items() if k != "type"}
            return [RawEvent(mtype, body)]
        if mtype in _QUIET:
            return []
        if mtype not in self._warned_types:
            self._warned_types.add(mtype)
            log.info("ignoring unknown ElevenLabs message type %r", mtype)
        return []

    def _on_metadata(self, ev: dict[str, Any]) -> list[Event]:
        self.conversation_id = opt_str(ev, "conversation_id")
        events: list[Event] = []
        for attr, key in (
            ("agent_output_format", "agent_output_audio_format"),
            ("user_input_format", "user_input_audio_format"),
        ):
            name = opt_str(ev, key) or DEFAULT_FORMAT
            try:
                setattr(self, attr, parse_format_name(name))
            except AudioFormatError as exc:
                events.append(
                    AgentError(
                        f"unsupported {key} {name!r}: {exc}", code="audio_format", fatal=True
                    )
                )
        self.metadata_received = True
        self._stream.new_format()
        self._release_held_audio()
        events.insert(
            0,
            SessionStarted(
                agent_output_format=self.agent_output_format,
                user_input_format=self.user_input_format,
                conversation_id=self.conversation_id,
                provider=PROVIDER,
            ),
        )
        return events

    def _on_audio(self, ev: dict[str, Any]) -> list[Event]:
        event_id = _event_id(ev.get("event_id"))
        if event_id is not None and event_id <= self.last_interrupt_id:
            self.dropped_audio_events += 1  # a stale chunk of the interrupted turn
            return []
        data = b64decode(ev.get("audio_base_64", ""), "audio_base_64")
        events: list[Event] = []
        # A new turn hands over the previous turn's resampler tail under its own id.
        if (tail := self._stream.switch(event_id)) is not None:
            events.append(AgentAudio(tail[1], event_id=tail[0]))
        if event_id is not None:
            self.last_audio_event_id = event_id
        alignment = ev.get("alignment")
        timing = [_alignment(alignment, event_id)] if isinstance(alignment, dict) else []
        if not data:
            return events + timing  # WebRTC-style alignment-only message
        pcm = self._stream.push(data, self.agent_output_format)
        if pcm.size:
            events.append(AgentAudio(pcm, event_id=event_id))
        return events + timing

    def _finish_stream(self) -> list[Event]:
        tail = self._stream.finish()
        return [AgentAudio(tail[1], event_id=tail[0])] if tail is not None else []

    def _on_interruption(self, ev: dict[str, Any]) -> list[Event]:
        cut = _event_id(ev.get("event_id"))
        if cut is None:  # no id: everything received so far is stale
            cut = self.last_audio_event_id or 0
        self.last_interrupt_id = max(self.last_interrupt_id, cut)
        self._stream.drop()  # the resampler's tail of the cut speech is never heard
        reason = opt_str(ev, "reason") or "user_speech"
        return [Interruption(reason=reason, last_event_id=cut)]

    def keepalive_reply(self, frame: str | bytes) -> str | None:
        """The ``pong`` for a ``ping`` frame, else None (the transport's reader task
        calls this for every frame, so a busy application never delays a pong)."""
        if not isinstance(frame, str) or '"ping"' not in frame:
            return None
        msg = loads_object(frame)
        if isinstance(msg, AgentError) or msg.get("type") != "ping":
            return None
        ev = msg.get("ping_event")
        try:
            event_id = _event_id(ev.get("event_id")) if isinstance(ev, dict) else None
        except Malformed:
            return None  # receive() reports it
        if event_id is None:
            return None
        return dumps({"type": "pong", "event_id": event_id})

    def _on_vad(self, score: Any) -> list[Event]:
        """The user's voice activity, 0..1, with hysteresis: talking from `VAD_START`
        up, quiet again below `VAD_STOP` (or when the final transcript comes)."""
        if isinstance(score, bool) or not isinstance(score, (int, float)) or not 0 <= score <= 1:
            raise Malformed(f"vad_score must be a number in [0, 1], got {score!r}")
        if not self.user_speaking and score >= VAD_START:
            self.user_speaking = True
            return [UserSpeech(True)]
        return self._user_stopped() if score < VAD_STOP else []

    def _user_stopped(self) -> list[Event]:
        if not self.user_speaking:
            return []
        self.user_speaking = False
        return [UserSpeech(False)]

    def _on_ping(self, ev: dict[str, Any]) -> list[Event]:
        raw_id = ev.get("event_id")
        event_id = _event_id(raw_id)
        if event_id is None:
            raise Malformed("ping without event_id")
        self._outbox.append(dumps({"type": "pong", "event_id": event_id}))
        return []

    def _on_tool_call(self, ev: dict[str, Any]) -> list[Event]:
        call_id = get_str(ev, "tool_call_id")
        name = get_str(ev, "tool_name")
        if not call_id or not name:
            raise Malformed("client_tool_call needs a tool_call_id and a tool_name")
        if self.calls.seen(call_id):
            log.info("duplicate client_tool_call %s ignored", call_id)
            return []
        params = ev.get("parameters", {})
        arguments: dict[str, Any] | str
        if params is None:
            arguments = {}
        elif isinstance(params, dict):
            arguments = params
        else:
            arguments = str(params)  # dispatch answers this with an error
        call = ToolCall(call_id=call_id, name=name, arguments=arguments)
        self.calls.add(call)
        return [call]

    def _on_error(self, msg: dict[str, Any]) -> AgentError:
        ev = msg.get("error_event")
        if not isinstance(ev, dict):
            ev = {}
        code = ev.get("code")
        etype = ev.get("error_type")
        message = ev.get("message") or ev.get("reason") or "ElevenLabs reported an error"
        self.last_error_type = str(etype) if etype else None
        fatal = isinstance(code, int) and (
            code == 1008 or (code == 1002 and self.last_error_type in GIVE_UP_ERROR_TYPES)
        )
        return AgentError(
            str(message),
            code=str(etype) if etype else (str(code) if code is not None else None),
            fatal=fatal,
            raw=summary(msg),
        )

    # --- outgoing ---------------------------------------------------------------------

    def tool_result(self, call_id: str, ok: bool, payload: str | Mapping[str, Any]) -> list[str]:
        """``client_tool_result``: ``result`` always a string, ``is_error = not ok``.
        Raises LocalProtocolError for a second answer or a call never received; a call
        from a previous connection is skipped (that conversation is gone)."""
        if self.calls.take(call_id) is None:
            return []
        msg = {
            "type": "client_tool_result",
            "tool_call_id": call_id,
            "result": payload_to_text(payload),
            "is_error": not ok,
        }
        return [dumps(msg)]

    def user_audio(self, pcm: npt.NDArray[np.float32], sample_rate: int = 24_000) -> list[str]:
        """``{"user_audio_chunk": b64}`` in the negotiated input format (no ``type``).
        Until ``conversation_initiation_metadata`` names that format the audio is held
        (at most ``max_held_audio_s``; older audio beyond that is dropped and counted in
        ``held_audio_dropped_s``) and sent right after the metadata."""
        x = np.asarray(pcm, dtype=np.float32).reshape(-1)
        if not self.metadata_received:
            self._hold_audio(x, sample_rate)
            return []
        return self._encode_audio(x, sample_rate)

    def _hold_audio(self, x: npt.NDArray[np.float32], sample_rate: int) -> None:
        self._held_audio.append((x.copy(), sample_rate))
        budget = self.config.max_held_audio_s
        held = sum(a.size / r for a, r in self._held_audio)
        while held > budget and self._held_audio:
            oldest, rate = self._held_audio[0]
            excess = held - budget
            cut = min(oldest.size, max(1, int(np.ceil(excess * rate))))
            self.held_audio_dropped_s += cut / rate
            held -= cut / rate
            if cut >= oldest.size:
                self._held_audio.pop(0)
            else:
                self._held_audio[0] = (oldest[cut:], rate)

    def _release_held_audio(self) -> None:
        held, self._held_audio = self._held_audio, []
        for x, rate in held:
            self._outbox.extend(self._encode_audio(x, rate))

    def _encode_audio(self, x: npt.NDArray[np.float32], sample_rate: int) -> list[str]:
        fmt = self.user_input_format
        key = (sample_rate, fmt.sample_rate)
        if sample_rate != fmt.sample_rate:
            if self._input_resampler is None or self._input_key != key:
                self._input_resampler = StreamingResampler(sample_rate, fmt.sample_rate)
                self._input_key = key
            x = self._input_resampler.push(x)
        if x.size == 0:
            return []
        data = ulaw_encode(x) if fmt.encoding == "ulaw" else float32_to_pcm16_bytes(x)
        return [dumps({"user_audio_chunk": b64encode(data)})]

    def user_text(self, text: str) -> list[str]:
        return [dumps({"type": "user_message", "text": text})]

    def contextual_update(self, text: str, context_id: str | None = None) -> list[str]:
        return [dumps({"type": "contextual_update", "text": text, "context_id": context_id})]

    def user_activity(self) -> list[str]:
        return [dumps({"type": "user_activity"})]

    def feedback(self, score: str | None, event_id: int | None = None) -> list[str]:
        eid = event_id if event_id is not None else self.last_audio_event_id
        if eid is None:
            raise LocalProtocolError("feedback needs an agent event id; no agent audio yet")
        return [_dumps_keep_null({"type": "feedback", "score": score, "event_id": eid})]

    def played(self, item_id: str | None, audio_end_ms: int) -> list[str]:
        """ElevenLabs has no truncate: the server tracks interruptions itself."""
        return []


def _alignment(raw: dict[str, Any], event_id: int | None) -> AgentAlignment:
    chars = raw.get("chars", [])
    starts = raw.get("char_start_times_ms", [])
    durations = raw.get("char_durations_ms", [])
    if not (isinstance(chars, list) and isinstance(starts, list) and isinstance(durations, list)):
        raise Malformed("alignment fields must be arrays")
    if not len(chars) == len(starts) == len(durations):
        raise Malformed("alignment arrays differ in length")
    if not all(isinstance(c, str) for c in chars) or not all(
        isinstance(v, int | float) and not isinstance(v, bool) for v in (*starts, *durations)
    ):
        raise Malformed("alignment has a non-string char or a non-numeric time")
    return AgentAlignment(
        tuple(chars), tuple(float(v) for v in starts), tuple(float(v) for v in durations), event_id
    )


def _dumps_keep_null(obj: dict[str, Any]) -> str:
    import json

    return json.dumps(obj, separators=(",", ":"))


class ElevenLabsAgent(AgentRuntime):
    """An ElevenLabs conversation as a `echoagent.agent.VoiceAgent`.

    ::

        async with ElevenLabsAgent(ElevenLabsConfig(agent_id="agent_...")) as agent:
            async for event in agent:
                ...
    """

    def __init__(self, config: ElevenLabsConfig | None = None, *,
                 transport: TransportFactory = WebSocketTransport) -> None:
        self.config = config or ElevenLabsConfig()
        self.resolved = resolve_config(self.config)
        self.translator: ElevenLabsTranslator = ElevenLabsTranslator(self.config)
        options = transport_options(self.config.transport, self.config.reconnect)
        self._signed_url_used = False
        super().__init__(self.translator, transport(self._target, options))

    def _retry_close_code(self, code: int | None) -> bool:
        if code == 1002:  # mostly transient; the preceding error event says which
            return self.translator.last_error_type not in GIVE_UP_ERROR_TYPES
        return code not in FATAL_CLOSE_CODES and super()._retry_close_code(code)

    async def _target(self) -> ConnectTarget:
        """The URL for this attempt. A private agent never falls back to the public URL:
        it reuses a reusable signed URL, or fetches a new one with the API key."""
        cfg, res = self.config, self.resolved
        given = cfg.signed_url
        if given and not (self._signed_url_used and signed_url_is_single_use(given)):
            self._signed_url_used = True
            return ConnectTarget(given)
        if cfg.requires_auth or given:
            if res.api_key is None:
                raise AuthenticationError(
                    "the signed URL was single-use (include_conversation_id) and there is no "
                    "API key to fetch a new one: pass api_key or set ELEVENLABS_API_KEY"
                )
            if res.agent_id is None:
                raise LocalProtocolError("reconnecting a signed-URL session needs agent_id")
            url = await get_signed_url(
                res.agent_id,
                api_key=res.api_key,
                base_url=res.base_url,
                timeout=cfg.http_timeout,
                environment=cfg.environment,
            )
            return ConnectTarget(url)
        if res.agent_id is None:
            raise LocalProtocolError("there is no agent_id to connect to")
        return ConnectTarget(public_agent_url(res.base_url, res.agent_id, cfg.environment))

    @property
    def conversation_id(self) -> str | None:
        return self.translator.conversation_id

    async def send_contextual_update(self, text: str, context_id: str | None = None) -> None:
        """Background information for the agent's LLM that does not interrupt it."""
        await self._send_frames(self.translator.contextual_update(text, context_id))

    async def send_user_activity(self) -> None:
        """Reset the agent's turn timeout while the user is silent but present."""
        await self._send_frames(self.translator.user_activity())


__all__ = [
    "DEFAULT_BASE_URL",
    "ElevenLabsAgent",
    "ElevenLabsConfig",
    "ElevenLabsTranslator",
    "build_initiation",
    "get_signed_url",
    "public_agent_url",
    "resolve_config",
    "signed_url_is_single_use",
]
