"""A scripted ElevenLabs agent on a loopback websocket (plus the signed-URL REST call).

It speaks the conversation protocol as documented by the official SDKs and checks what
the client sends: the initiation message first, string tool results with a boolean
``is_error``, pongs echoing the ping's ``event_id``, audio chunks that decode in the
negotiated input format. An object as a tool result is answered the way the real server
does (close 1008) and recorded as a violation.
"""

from __future__ import annotations

import base64
import binascii
import json
import secrets
import time
from typing import Any

import anyio
import anyio.lowlevel
import numpy as np
from websockets.asyncio.server import ServerConnection
from websockets.exceptions import ConnectionClosed

from adapters.testing._base import ConnState, FakeServerBase, SentAudio
from adapters.testing._loopback import HttpRequest, HttpResponse
from adapters.testing._script import FloatArray, Script, ScriptedToolCall, Turn
from echoagent.audio.pcm import float32_to_pcm16_bytes, parse_format_name, ulaw_encode
from echoagent.audio.resample import StreamingResampler

# ConversationInitiationSource in the ElevenLabs API: a closed enum on the server.
INITIATION_SOURCES = frozenset(
    {
        "unknown", "android_sdk", "node_js_sdk", "react_native_sdk", "react_sdk", "js_sdk",
        "python_sdk", "widget", "sip_trunk", "twilio", "exotel", "genesys", "avaya",
        "audiocodes", "swift_sdk", "whatsapp", "twilio_sms", "flutter_sdk",
        "zendesk_integration", "slack_integration", "telegram_integration",
        "intercom_integration", "freshdesk_integration", "salesforce_integration",
        "template_preview", "genesys_bot_connector", "subagent_tool",
    }
)  # fmt: skip

_CLIENT_TYPES = frozenset(
    {
        "conversation_initiation_client_data",
        "pong",
        "client_tool_result",
        "contextual_update",
        "user_message",
        "user_activity",
        "feedback",
        "mcp_tool_approval_result",
        "multimodal_message",
    }
)


class FakeElevenLabsServer(FakeServerBase):
    """``async with FakeElevenLabsServer(script) as fake:`` then point an
    `ElevenLabsAgent` at ``fake.base_url`` with ``agent_id=fake.agent_id``.

    Records: ``received`` (every client message), ``initiations``, ``tool_results``
    (call id -> message), ``user_messages``, ``contextual_updates``, ``pings_sent`` /
    ``pongs`` / ``pong_delays`` (seconds from ping to pong), ``user_audio_bytes``, ``sent_audio`` (with ``stale`` for the chunk sent
    after an interruption, which a correct client drops).
    """

    provider = "elevenlabs"

    def __init__(
        self,
        script: Script | None = None,
        *,
        agent_id: str = "agent_fake",
        api_key: str = "xi-test-key",
        require_signed_url: bool = False,
        agent_output_format: str = "pcm_16000",
        user_input_format: str = "pcm_16000",
        chunk_ms: float = 100.0,
        speed: float = 20.0,
        ping_interval_s: float | None = 0.05,
        tool_result_timeout: float = 5.0,
        send_response_complete: bool = True,
        send_stale_audio: bool = True,
        send_alignment: bool = False,
    ) -> None:
        super().__init__(script, chunk_ms=chunk_ms, speed=speed)
        self.agent_id = agent_id
        self.api_key = api_key
        self.require_signed_url = require_signed_url
        self.output_format = parse_format_name(agent_output_format)
        self.input_format = parse_format_name(user_input_format)
        self.ping_interval_s = ping_interval_s
        self.tool_result_timeout = tool_result_timeout
        self.send_response_complete = send_response_complete
        self.send_stale_audio = send_stale_audio
        self.send_alignment = send_alignment
        self.user_audio_chunks: list[bytes] = []
        self.sent_audio_b64: list[str] = []  # audio_base_64 of every audio message, in order
        self.initiations: list[dict[str, Any]] = []
        self.tool_results: dict[str, dict[str, Any]] = {}
        self.tool_calls_sent: list[dict[str, Any]] = []
        self.user_messages: list[str] = []
        self.contextual_updates: list[dict[str, Any]] = []
        self.pings_sent: list[int] = []
        self.pongs: list[int] = []
        self.ping_sent_at: dict[int, float] = {}  # ping id -> time.monotonic() when sent
        self.pong_delays: dict[int, float] = {}  # ping id -> seconds until its pong came
        self.user_audio_bytes = 0
        self.interruptions_sent: list[int] = []
        self.turns_completed = 0
        self._signatures: dict[str, bool] = {}  # signature -> single use
        self._event_id = 0
        self._ping_id = 0

    # --- REST: signed URL -------------------------------------------------------------

    async def _http(self, req: HttpRequest) -> HttpResponse:
        if req.path != "/v1/convai/conversation/get-signed-url":
            return HttpResponse(404, {"detail": "not found"})
        if req.method != "GET":
            return HttpResponse(405, {"detail": "method not allowed"})
        if req.headers.get("xi-api-key") != self.api_key:
            return HttpResponse(401, {"detail": {"status": "invalid_api_key"}})
        if req.query.get("agent_id") != self.agent_id:
            return HttpResponse(404, {"detail": "agent not found"})
        sig = secrets.token_hex(8)
        # "If included, the conversation_signature cannot be used again" (API reference).
        single = req.query.get("include_conversation_id") == "true"
        self._signatures[sig] = single
        url = f"ws://127.0.0.1:{self.port}/v1/convai/conversation?agent_id={self.agent_id}&conversation_signature={sig}"
        if single:
            url += f"&conversation_id=conv_signed_{sig[:6]}"
        return HttpResponse(200, {"signed_url": url})

    # --- the conversation -------------------------------------------------------------

    def _check_request(self, ws: ServerConnection) -> str | None:
        req = ws.request
        assert req is not None
        path, _, query = req.path.partition("?")
        params = dict(p.split("=", 1) for p in query.split("&") if "=" in p)
        if path != "/v1/convai/conversation":
            return f"unexpected websocket path {path!r}"
        if params.get("agent_id") != self.agent_id:
            return f"agent_id {params.get('agent_id')!r} is not {self.agent_id!r}"
        if self.require_signed_url:
            sig = params.get("conversation_signature")
            if sig not in self._signatures:
                return "missing or reused conversation_signature (private agent needs a signed URL)"
            if self._signatures[sig]:
                del self._signatures[sig]
        return None

    async def _conversation(self, conn: ConnState) -> None:
        problem = self._check_request(conn.ws)
        if problem is not None:
            self.violation(problem)
            await conn.ws.close(1008, problem[:120])
            return
        try:
            with anyio.fail_after(5.0):
                first = await conn.ws.recv()
        except TimeoutError:
            self.violation("client sent nothing within 5 s (the initiation message comes first)")
            await conn.ws.close(1008, "no initiation")
            return
        msg = self._parse(conn, first)
        if msg is None or msg.get("type") != "conversation_initiation_client_data":
            self.violation(
                f"first client message must be conversation_initiation_client_data, got {first!r:.120}"
            )
            await conn.ws.close(1008, "Invalid message received")
            return
        problem = self._check_initiation(msg)
        if problem is not None:  # the real server ends a failed initiation with 1008
            await conn.ws.close(1008, problem[:120])
            return
        self.initiations.append(msg)
        conn.extra["conversation_id"] = f"conv_fake_{conn.number}"
        await self.send_json(
            conn,
            {
                "type": "conversation_initiation_metadata",
                "conversation_initiation_metadata_event": {
                    "conversation_id": conn.extra["conversation_id"],
                    "agent_output_audio_format": self.output_format.name.replace("pcm16", "pcm"),
                    "user_input_audio_format": self.input_format.name.replace("pcm16", "pcm"),
                },
            },
        )
        conn.send_inbox, conn.recv_inbox = anyio.create_memory_object_stream[str](100)
        conn.extra["tool_waits"] = {}
        async with anyio.create_task_group() as tg:
            tg.start_soon(self._receiver, conn, tg.cancel_scope)
            if self.ping_interval_s:
                tg.start_soon(self._pinger, conn)
            await self._player(conn)
            # Script exhausted: keep answering until the client leaves.
            await anyio.sleep_forever()

    def unanswered_pings(self, older_than: float) -> list[int]:
        """Ids of pings sent more than ``older_than`` seconds ago that have no pong yet."""
        now = time.monotonic()
        return [
            i
            for i, at in self.ping_sent_at.items()
            if i not in self.pong_delays and now - at > older_than
        ]

    def _check_initiation(self, msg: dict[str, Any]) -> str | None:
        """Record violations; return why the server refuses the initiation, if it does."""
        info = msg.get("source_info")
        if info is not None:
            source = info.get("source") if isinstance(info, dict) else None
            if source is not None and source not in INITIATION_SOURCES:
                problem = f"source_info.source {source!r} is not a ConversationInitiationSource"
                self.violation(problem)
                return problem
        dv = msg.get("dynamic_variables")
        if dv is not None:
            if not isinstance(dv, dict):
                self.violation("dynamic_variables must be an object")
            else:
                for k, v in dv.items():
                    if not isinstance(v, str | int | float | bool):
                        self.violation(f"dynamic variable {k!r} has type {type(v).__name__}")
        override = msg.get("conversation_config_override")
        if override is not None and not isinstance(override, dict):
            self.violation("conversation_config_override must be an object")
        if isinstance(override, dict) and "text_only" in override:
            self.violation("text_only belongs under conversation_config_override.conversation")
        return None

    def _parse(self, conn: ConnState, raw: str | bytes) -> dict[str, Any] | None:
        if isinstance(raw, bytes):
            self.violation("binary frame (ElevenLabs takes JSON text frames)")
            return None
        try:
            msg = json.loads(raw)
        except ValueError:
            self.violation(f"client frame is not JSON: {raw[:80]!r}")
            return None
        if not isinstance(msg, dict):
            self.violation("client frame is not a JSON object")
            return None
        self.record(conn, msg)
        return msg

    async def _receiver(self, conn: ConnState, scope: anyio.CancelScope) -> None:
        try:
            async for raw in conn.ws:
                msg = self._parse(conn, raw)
                if msg is not None:
                    await self._on_client(conn, msg)
        except ConnectionClosed:
            pass
        scope.cancel()

    async def _on_client(self, conn: ConnState, msg: dict[str, Any]) -> None:
        if "user_audio_chunk" in msg:
            self._on_audio_chunk(msg)
            return
        mtype = msg.get("type")
        if mtype not in _CLIENT_TYPES:
            self.violation(f"unknown client message type {mtype!r}")
            return
        if mtype == "pong":
            eid = msg.get("event_id")
            if not isinstance(eid, int) or eid not in self.pings_sent:
                self.violation(f"pong with event_id {eid!r} answers no ping")
            elif eid in self.pongs:
                self.violation(f"second pong for ping {eid}")
            else:
                self.pongs.append(eid)
                self.pong_delays[eid] = time.monotonic() - self.ping_sent_at[eid]
        elif mtype == "client_tool_result":
            await self._on_tool_result(conn, msg)
        elif mtype == "user_message":
            text = msg.get("text")
            if not isinstance(text, str):
                self.violation("user_message.text must be a string")
                return
            self.user_messages.append(text)
            await self._user_input(conn, text, spoken=False)
        elif mtype == "contextual_update":
            if not isinstance(msg.get("text"), str):
                self.violation("contextual_update.text must be a string")
            self.contextual_updates.append(msg)
        elif mtype == "conversation_initiation_client_data":
            self.violation("second conversation_initiation_client_data on one connection")

    def _on_audio_chunk(self, msg: dict[str, Any]) -> None:
        if "type" in msg:
            self.violation("user_audio_chunk messages have no type field")
        data = msg.get("user_audio_chunk")
        try:
            raw = base64.b64decode(data, validate=True) if isinstance(data, str) else None
        except (binascii.Error, ValueError):
            raw = None
        if raw is None:
            self.violation("user_audio_chunk is not a base64 string")
            return
        if self.input_format.encoding == "pcm16" and len(raw) % 2:
            self.violation(f"odd-length 16-bit audio chunk ({len(raw)} bytes)")
        self.user_audio_bytes += len(raw)
        self.user_audio_chunks.append(raw)

    async def _on_tool_result(self, conn: ConnState, msg: dict[str, Any]) -> None:
        call_id = msg.get("tool_call_id")
        result = msg.get("result")
        if not isinstance(result, str):
            self.violation(
                f"client_tool_result.result must be a string, got {type(result).__name__}"
            )
            await conn.ws.close(1008, "Invalid message received")
            return
        if not isinstance(msg.get("is_error"), bool):
            self.violation("client_tool_result.is_error must be a boolean")
        waits: dict[str, tuple[ScriptedToolCall, anyio.Event]] = conn.extra["tool_waits"]
        if not isinstance(call_id, str) or call_id not in waits:
            self.violation(f"client_tool_result for unknown tool_call_id {call_id!r}")
            return
        if call_id in self.tool_results:
            self.violation(f"second client_tool_result for {call_id}")
            return
        self.tool_results[call_id] = msg
        spec, done = waits[call_id]
        ok = not msg.get("is_error")
        if spec.expect_ok is not None and ok != spec.expect_ok:
            self.violation(
                f"tool {spec.name} ({call_id}): expected ok={spec.expect_ok}, got is_error={msg.get('is_error')} result={result!r}"
            )
        expected = spec.expect_result
        if isinstance(expected, str) and result != expected:
            self.violation(
                f"tool {spec.name} ({call_id}): expected result {expected!r}, got {result!r}"
            )
        elif callable(expected) and not expected(result):
            self.violation(f"tool {spec.name} ({call_id}): result {result!r} failed the check")
        done.set()

    async def close_with_error(
        self, error_type: str, *, code: int = 1002, message: str = "conversation failed"
    ) -> None:
        """An ``error`` event of ``error_type`` (``ConversationErrorType``), then a close
        with ``code``, as the server ends a conversation that failed."""
        conn = await self._wait_conn()
        await self.send_json(
            conn,
            {
                "type": "error",
                "error_event": {"code": code, "error_type": error_type, "message": message},
            },
        )
        await conn.ws.close(code, message)

    async def _pinger(self, conn: ConnState) -> None:
        assert self.ping_interval_s
        while True:
            await anyio.sleep(self.ping_interval_s)
            self._ping_id += 1
            self.pings_sent.append(self._ping_id)
            self.ping_sent_at[self._ping_id] = time.monotonic()
            ping_ms = None if len(self.pings_sent) == 1 else 3
            await self.send_json(
                conn,
                {"type": "ping", "ping_event": {"event_id": self._ping_id, "ping_ms": ping_ms}},
            )

    async def _player(self, conn: ConnState) -> None:
        if self.script.greeting is not None:
            await self._play(conn, self.script.greeting)
        while True:
            text = await conn.recv_inbox.receive()
            turn = await self.script.next_turn(text, conn.turn_index)
            conn.turn_index += 1
            if turn is not None:
                await self._play(conn, turn)

    async def _on_user_turn(
        self, conn: ConnState, text: str, *, spoken: bool, interrupted: bool
    ) -> None:
        if spoken:
            await self.send_json(
                conn,
                {
                    "type": "user_transcript",
                    "user_transcription_event": {
                        "user_transcript": text,
                        "event_id": self._event_id,
                    },
                },
            )
        if conn.send_inbox is not None:
            await conn.send_inbox.send(text)

    async def _play(self, conn: ConnState, turn: Turn) -> None:
        self._event_id += 1
        eid = self._event_id
        pieces = self.rechunk(turn)
        total_ms = sum(p.size for p in pieces) / 24.0
        resampler = StreamingResampler(24_000, self.output_format.sample_rate)
        calls = sorted(turn.tool_calls, key=lambda c: c.at_ms)
        waits: dict[str, tuple[ScriptedToolCall, anyio.Event]] = conn.extra["tool_waits"]
        mine: list[anyio.Event] = []
        played_ms = 0.0
        conn.speaking = True
        conn.pending_interrupt = None
        with anyio.CancelScope() as scope:
            conn.turn_scope = scope
            if turn.text:
                await self.send_json(
                    conn,
                    {
                        "type": "agent_response",
                        "agent_response_event": {"agent_response": turn.text, "event_id": eid},
                    },
                )
            for i, piece in enumerate([*pieces, None]):
                while calls and (piece is None or calls[0].at_ms <= played_ms):
                    mine.append(await self._send_tool_call(conn, calls.pop(0), eid, waits))
                if piece is None:
                    break
                if turn.interrupt_at_ms is not None and played_ms >= turn.interrupt_at_ms:
                    conn.pending_interrupt = turn.interrupt_text
                    conn.extra["interrupt_spoken"] = True
                    scope.cancel()
                    await anyio.lowlevel.checkpoint()
                if (
                    turn.drop_connection_at_ms is not None
                    and conn.number == 1
                    and played_ms >= turn.drop_connection_at_ms
                ):
                    conn.ws.transport.abort()
                    await anyio.sleep_forever()
                last = i == len(pieces) - 1
                text = turn.text if i == 0 and self.send_alignment else None
                await self._send_audio(conn, piece, eid, resampler, flush=last, align=text)
                played_ms += piece.size / 24.0
                await self.pace(piece.size / 24.0)
            for ev in mine:
                with anyio.move_on_after(self.tool_result_timeout) as wait:
                    await ev.wait()
                if wait.cancelled_caught:
                    self.violation(f"no tool result within {self.tool_result_timeout} s")
        conn.speaking = False
        conn.turn_scope = None
        if conn.pending_interrupt is not None:
            text, conn.pending_interrupt = conn.pending_interrupt, None
            await self._interrupt(conn, turn, eid, resampler, played_ms, total_ms)
            await self._on_user_turn(
                conn, text, spoken=bool(conn.extra.get("interrupt_spoken", True)), interrupted=True
            )
            return
        self.turns_completed += 1
        self._notify()
        if self.send_response_complete:
            await self.send_json(
                conn,
                {
                    "type": "agent_response_complete",
                    "agent_response_complete_event": {"event_id": eid},
                },
            )

    async def _send_tool_call(
        self,
        conn: ConnState,
        spec: ScriptedToolCall,
        eid: int,
        waits: dict[str, tuple[ScriptedToolCall, anyio.Event]],
    ) -> anyio.Event:
        call_id = spec.call_id or f"call_{secrets.token_hex(4)}"
        done = anyio.Event()
        waits[call_id] = (spec, done)
        msg = {
            "type": "client_tool_call",
            "client_tool_call": {
                "tool_name": spec.name,
                "tool_call_id": call_id,
                "parameters": spec.arguments,
                "event_id": eid,
            },
        }
        # The notification that precedes it on the real server: must not be executed.
        await self.send_json(
            conn,
            {
                "type": "agent_tool_request",
                "agent_tool_request": {
                    "tool_name": spec.name,
                    "tool_call_id": call_id,
                    "tool_type": "client",
                    "event_id": eid,
                },
            },
        )
        await self.send_json(conn, msg)
        self.tool_calls_sent.append(msg)
        self._notify()
        if not spec.wait_for_result:
            done.set()
        return done

    async def _send_audio(
        self,
        conn: ConnState,
        piece: FloatArray,
        eid: int,
        resampler: StreamingResampler,
        *,
        flush: bool = False,
        stale: bool = False,
        align: str | None = None,
    ) -> None:
        wire = resampler.push(piece)
        if flush:
            wire = np.concatenate([wire, resampler.flush()])
        data = (
            ulaw_encode(wire)
            if self.output_format.encoding == "ulaw"
            else float32_to_pcm16_bytes(wire)
        )
        b64 = base64.b64encode(data).decode()
        if not stale:
            self.sent_audio_b64.append(b64)
        event: dict[str, Any] = {"audio_base_64": b64, "event_id": eid}
        if align:
            step = piece.size / 24.0 / len(align)
            event["alignment"] = {
                "chars": list(align),
                "char_start_times_ms": [round(i * step) for i in range(len(align))],
                "char_durations_ms": [round(step)] * len(align),
            }
        await self.send_json(conn, {"type": "audio", "audio_event": event})
        self.sent_audio.append(SentAudio(conn.number, piece.copy(), event_id=eid, stale=stale))
        self._notify()

    async def _interrupt(
        self,
        conn: ConnState,
        turn: Turn,
        eid: int,
        resampler: StreamingResampler,
        played_ms: float,
        total_ms: float,
    ) -> None:
        await self.send_json(
            conn, {"type": "interruption", "interruption_event": {"event_id": eid}}
        )
        self.interruptions_sent.append(eid)
        if self.send_stale_audio:
            # A late chunk of the interrupted turn, as the real server may send.
            await self._send_audio(
                conn, np.full(2400, 0.1, dtype=np.float32), eid, resampler, flush=True, stale=True
            )
        if turn.text:
            keep = int(len(turn.text) * min(1.0, played_ms / total_ms)) if total_ms else 0
            await self.send_json(
                conn,
                {
                    "type": "agent_response_correction",
                    "agent_response_correction_event": {
                        "original_agent_response": turn.text,
                        "corrected_agent_response": turn.text[:keep],
                        "event_id": eid,
                    },
                },
            )
        self._notify()


__all__ = ["FakeElevenLabsServer"]
