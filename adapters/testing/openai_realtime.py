"""A scripted OpenAI Realtime model on a loopback websocket (plus the client-secret POST).

It checks the client against the GA protocol: ``session.update`` with ``session.type``,
nulls only where the API gives them a meaning (``audio.input.turn_detection``,
``noise_reduction``, ``transcription``, ``tracing``), PCM 24 kHz; function outputs that
are strings for known calls; ``response.create`` only when no response is active;
truncates that stay within the audio sent for that assistant item; no ``OpenAI-Beta``
header. Violations are recorded, and answered with an ``error`` event like the real
server; only what the real service rejects is a violation (a ``turn_detection`` without
``create_response`` / ``interrupt_response`` is fine: both default to true). Like the
real service it sends input transcription events only when the session configured
``audio.input.transcription``, without server VAD (``turn_detection: null``) a user turn
ends only with ``input_audio_buffer.commit``, and it keeps the conversation's items:
``conversation.item.added`` / ``.done`` for what the client creates or commits,
``conversation.item.retrieve`` and ``conversation.item.delete`` of any item.
"""

from __future__ import annotations

import base64
import binascii
import json
import secrets
from typing import Any

import anyio
import anyio.lowlevel
from websockets.asyncio.server import ServerConnection
from websockets.exceptions import ConnectionClosed

from adapters.testing._base import ConnState, FakeServerBase, SentAudio
from adapters.testing._loopback import HttpRequest, HttpResponse
from adapters.testing._script import FloatArray, Script, ScriptedToolCall, Turn
from echoagent.audio.pcm import float32_to_pcm16_bytes

_CLIENT_TYPES = frozenset(
    {
        "session.update",
        "input_audio_buffer.append",
        "input_audio_buffer.commit",
        "input_audio_buffer.clear",
        "conversation.item.create",
        "conversation.item.truncate",
        "conversation.item.delete",
        "conversation.item.retrieve",
        "response.create",
        "response.cancel",
    }
)


# Where a null means something (turn VAD off, clear the setting): the GA session types.
NULLABLE_PATHS = frozenset(
    {
        "session.audio.input.turn_detection",
        "session.audio.input.noise_reduction",
        "session.audio.input.transcription",
        "session.tracing",
        "session.prompt",
    }
)


def _null_paths(value: Any, path: str = "session") -> list[str]:
    if value is None:
        return [path]
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in _null_paths(v, f"{path}.{k}")]
    if isinstance(value, list):
        return [p for i, v in enumerate(value) for p in _null_paths(v, f"{path}[{i}]")]
    return []


class FakeOpenAIRealtimeServer(FakeServerBase):
    """``async with FakeOpenAIRealtimeServer(script) as fake:`` then point an
    `OpenAIRealtimeAgent` (or the ``openai`` SDK's client) at ``fake.base_url + "/v1"``
    with ``api_key=fake.api_key``.

    The greeting plays once the client's first ``session.update`` arrived (as if the app
    asked for a response). Records: ``received``, ``session_updates``, ``tool_outputs``
    (call id -> item), ``truncates``, ``response_creates``, ``sent_audio``,
    ``item_audio_ms`` (assistant item id -> ms of audio sent), ``user_audio_bytes``.
    """

    provider = "openai"

    def __init__(
        self,
        script: Script | None = None,
        *,
        api_key: str = "sk-test-key",
        chunk_ms: float = 50.0,
        speed: float = 20.0,
        tool_result_timeout: float = 5.0,
        send_stale_audio: bool = True,
        greet_on_session_update: bool = True,
    ) -> None:
        super().__init__(script, chunk_ms=chunk_ms, speed=speed)
        self.api_key = api_key
        self.tool_result_timeout = tool_result_timeout
        self.send_stale_audio = send_stale_audio
        self.greet_on_session_update = greet_on_session_update
        self.client_secrets: list[str] = []
        self.session_updates: list[dict[str, Any]] = []
        self.tool_outputs: dict[str, dict[str, Any]] = {}
        self.truncates: list[dict[str, Any]] = []
        self.deletes: list[str] = []  # item ids deleted by conversation.item.delete
        self.commits = 0
        self.response_creates = 0
        self.item_audio_ms: dict[str, float] = {}
        self.user_audio_bytes = 0
        self.responses_done: list[dict[str, Any]] = []
        self.tool_calls_sent: list[dict[str, Any]] = []
        self._n = 0

    def _id(self, prefix: str) -> str:
        self._n += 1
        return f"{prefix}_{self._n}"

    # --- REST: client secrets ---------------------------------------------------------

    async def _http(self, req: HttpRequest) -> HttpResponse:
        if req.path != "/v1/realtime/client_secrets":
            return HttpResponse(404, {"error": {"message": "not found"}})
        if req.method != "POST":
            return HttpResponse(405, {"error": {"message": "method not allowed"}})
        if req.headers.get("authorization") != f"Bearer {self.api_key}":
            return HttpResponse(
                401, {"error": {"message": "Incorrect API key provided", "code": "invalid_api_key"}}
            )
        try:
            body = req.json()
        except ValueError:
            return HttpResponse(400, {"error": {"message": "body is not JSON"}})
        session = body.get("session") if isinstance(body, dict) else None
        if not isinstance(session, dict) or session.get("type") not in (
            "realtime",
            "transcription",
        ):
            self.violation("client_secrets body needs session.type")
            return HttpResponse(
                400,
                {
                    "error": {
                        "message": "Missing required parameter: 'session.type'.",
                        "code": "missing_required_parameter",
                    }
                },
            )
        value = "ek_" + secrets.token_hex(8)
        self.client_secrets.append(value)
        return HttpResponse(200, {"value": value, "expires_at": 4102444800, "session": session})

    # --- the session ------------------------------------------------------------------

    def _auth_problem(self, ws: ServerConnection) -> str | None:
        req = ws.request
        assert req is not None
        path, _, query = req.path.partition("?")
        if path != "/v1/realtime":
            return f"unexpected websocket path {path!r} (base URL must include /v1)"
        if "model=" not in query:
            return "no model query parameter"
        if req.headers.get("OpenAI-Beta"):
            return "OpenAI-Beta header sent: the beta shape is disabled (close 4000)"
        auth = req.headers.get("Authorization", "")
        token = auth.removeprefix("Bearer ")
        if token != self.api_key and token not in self.client_secrets:
            return "missing or wrong bearer token"
        return None

    async def _conversation(self, conn: ConnState) -> None:
        problem = self._auth_problem(conn.ws)
        if problem is not None:
            self.violation(problem)
            await conn.ws.close(4000 if "Beta" in problem else 1008, problem[:120])
            return
        conn.extra.update(
            session_id=self._id("sess"),
            active=None,  # response id in progress
            calls={},  # call_id -> (spec, Event)
            items={},  # assistant item id -> ms of audio sent
            conversation={},  # item id -> item, every item of the conversation, in order
            session_ok=anyio.Event(),
            followups=[],
            vad=True,  # server VAD on, as a new session has it
            transcription=False,  # no input transcription until the session sets one
            appended=0,  # bytes appended since the last commit
            pending_speech=[],  # user text "spoken" while VAD is off, until a commit
        )
        conn.send_inbox, conn.recv_inbox = anyio.create_memory_object_stream[tuple[str, Any]](100)
        await self.send_json(
            conn,
            {
                "type": "session.created",
                "event_id": self._id("event"),
                "session": {
                    "id": conn.extra["session_id"],
                    "object": "realtime.session",
                    "type": "realtime",
                    "model": "gpt-realtime",
                    "output_modalities": ["audio"],
                    "audio": {
                        "input": {
                            "format": {"type": "audio/pcm", "rate": 24000},
                            "turn_detection": {
                                "type": "server_vad",
                                "create_response": True,
                                "interrupt_response": True,
                            },
                        },
                        "output": {
                            "format": {"type": "audio/pcm", "rate": 24000},
                            "voice": "marin",
                        },
                    },
                },
            },
        )
        async with anyio.create_task_group() as tg:
            conn.extra["tg"] = tg
            tg.start_soon(self._receiver, conn, tg.cancel_scope)
            await conn.extra["session_ok"].wait()
            if self.greet_on_session_update and self.script.greeting is not None:
                await self._respond(conn, self.script.greeting)
            while True:
                kind, payload = await conn.recv_inbox.receive()
                if kind == "user":
                    turn = await self.script.next_turn(payload, conn.turn_index)
                    conn.turn_index += 1
                    await self._respond(conn, turn or Turn())
                elif kind == "create":
                    turn = conn.extra["followups"].pop(0) if conn.extra["followups"] else Turn()
                    await self._respond(conn, turn)

    async def _receiver(self, conn: ConnState, scope: anyio.CancelScope) -> None:
        try:
            async for raw in conn.ws:
                if isinstance(raw, bytes):
                    self.violation("binary frame (Realtime takes JSON text frames)")
                    continue
                try:
                    msg = json.loads(raw)
                except ValueError:
                    await self._error(
                        conn,
                        "invalid_request_error",
                        "invalid_json",
                        "frame is not JSON",
                        violation=True,
                    )
                    continue
                if not isinstance(msg, dict):
                    await self._error(
                        conn,
                        "invalid_request_error",
                        "invalid_event",
                        "frame is not an object",
                        violation=True,
                    )
                    continue
                self.record(conn, msg)
                await self._on_client(conn, msg)
        except ConnectionClosed:
            pass
        scope.cancel()

    async def _error(
        self,
        conn: ConnState,
        etype: str,
        code: str,
        message: str,
        *,
        violation: bool,
        client_event: Any = None,
    ) -> None:
        if violation:
            self.violation(f"{code}: {message}")
        await self.send_json(
            conn,
            {
                "type": "error",
                "event_id": self._id("event"),
                "error": {
                    "type": etype,
                    "code": code,
                    "message": message,
                    "event_id": client_event,
                },
            },
        )

    async def _on_client(self, conn: ConnState, msg: dict[str, Any]) -> None:
        mtype = msg.get("type")
        ceid = msg.get("event_id")
        if mtype not in _CLIENT_TYPES:
            await self._error(
                conn,
                "invalid_request_error",
                "invalid_value",
                f"unknown client event type {mtype!r}",
                violation=True,
                client_event=ceid,
            )
            return
        if mtype == "session.update":
            await self._on_session_update(conn, msg)
        elif mtype == "input_audio_buffer.append":
            audio = msg.get("audio")
            try:
                raw = base64.b64decode(audio, validate=True) if isinstance(audio, str) else None
            except (binascii.Error, ValueError):
                raw = None
            if raw is None or len(raw) % 2:
                await self._error(
                    conn,
                    "invalid_request_error",
                    "invalid_value",
                    "audio must be base64 PCM16",
                    violation=True,
                    client_event=ceid,
                )
                return
            self.user_audio_bytes += len(raw)
            conn.extra["appended"] += len(raw)
        elif mtype == "input_audio_buffer.commit":
            await self._on_commit(conn, ceid)
        elif mtype == "input_audio_buffer.clear":
            conn.extra["appended"] = 0
            conn.extra["pending_speech"].clear()
            await self.send_json(
                conn, {"type": "input_audio_buffer.cleared", "event_id": self._id("event")}
            )
        elif mtype == "conversation.item.delete":
            await self._on_delete(conn, msg)
        elif mtype == "conversation.item.retrieve":
            await self._on_retrieve(conn, msg)
        elif mtype == "conversation.item.create":
            await self._on_item_create(conn, msg)
        elif mtype == "conversation.item.truncate":
            await self._on_truncate(conn, msg)
        elif mtype == "response.create":
            self.response_creates += 1
            if conn.extra["active"] is not None:
                await self._error(
                    conn,
                    "invalid_request_error",
                    "conversation_already_has_active_response",
                    f"Conversation already has an active response in progress: {conn.extra['active']}.",
                    violation=True,
                    client_event=ceid,
                )
                return
            conn.extra["active"] = "pending"
            await conn.send_inbox.send(("create", None))
        elif mtype == "response.cancel":
            if conn.extra["active"] is None:
                await self._error(
                    conn,
                    "invalid_request_error",
                    "response_cancel_not_active",
                    "Cancellation failed: no active response found",
                    violation=False,
                    client_event=ceid,
                )
            elif conn.turn_scope is not None:
                conn.pending_interrupt = ""
                conn.turn_scope.cancel()

    async def _on_session_update(self, conn: ConnState, msg: dict[str, Any]) -> None:
        session = msg.get("session")
        ceid = msg.get("event_id")
        if not isinstance(session, dict):
            await self._error(
                conn,
                "invalid_request_error",
                "invalid_type",
                "session must be an object",
                violation=True,
                client_event=ceid,
            )
            return
        if "type" not in session:
            await self._error(
                conn,
                "invalid_request_error",
                "missing_required_parameter",
                "Missing required parameter: 'session.type'.",
                violation=True,
                client_event=ceid,
            )
            return
        for p in _null_paths(session):
            if p not in NULLABLE_PATHS:
                self.violation(f"session.update sets {p} to null (it is not nullable)")
        for beta in (
            "voice",
            "modalities",
            "input_audio_format",
            "output_audio_format",
            "turn_detection",
            "input_audio_transcription",
        ):
            if beta in session:
                await self._error(
                    conn,
                    "invalid_request_error",
                    "unknown_parameter",
                    f"Unknown parameter: 'session.{beta}'.",
                    violation=True,
                    client_event=ceid,
                )
        audio = session.get("audio")
        if isinstance(audio, dict):
            for side in ("input", "output"):
                fmt = (audio.get(side) or {}).get("format")
                if fmt is not None and fmt != {"type": "audio/pcm", "rate": 24000}:
                    self.violation(f"audio.{side}.format is {fmt!r}, expected audio/pcm at 24000")
            audio_in = audio.get("input") or {}
            if "turn_detection" in audio_in:  # create_response / interrupt_response default true
                conn.extra["vad"] = audio_in["turn_detection"] is not None
            if "transcription" in audio_in:
                conn.extra["transcription"] = audio_in["transcription"] is not None
        tools = session.get("tools", [])
        if not isinstance(tools, list):
            self.violation("session.tools must be a list")
        else:
            for t in tools:
                if (
                    not isinstance(t, dict)
                    or t.get("type") != "function"
                    or not isinstance(t.get("name"), str)
                    or not isinstance(t.get("parameters"), dict)
                    or "function" in t
                ):
                    self.violation(f"not a flat Realtime function tool: {t!r:.120}")
        self.session_updates.append(session)
        await self.send_json(
            conn,
            {
                "type": "session.updated",
                "event_id": self._id("event"),
                "session": {"id": conn.extra["session_id"], **session},
            },
        )
        conn.extra["session_ok"].set()

    async def _on_item_create(self, conn: ConnState, msg: dict[str, Any]) -> None:
        item = msg.get("item")
        ceid = msg.get("event_id")
        if not isinstance(item, dict):
            await self._error(
                conn,
                "invalid_request_error",
                "invalid_type",
                "item must be an object",
                violation=True,
                client_event=ceid,
            )
            return
        if not await self._check_item(conn, item, ceid):
            return
        await self._add_item(
            conn, {"id": self._id("item"), "object": "realtime.item", "status": "completed", **item}
        )
        if item.get("type") == "function_call_output":
            call_id = item["call_id"]
            output = item["output"]
            self.tool_outputs[call_id] = item
            spec, done = conn.extra["calls"][call_id]
            expected = spec.expect_result
            if isinstance(expected, str) and output != expected:
                self.violation(f"tool {spec.name}: expected output {expected!r}, got {output!r}")
            elif callable(expected) and not expected(output):
                self.violation(f"tool {spec.name}: output {output!r} failed the check")
            if spec.expect_ok is not None:
                looks_ok = '"ok": false' not in output.replace('":false', '": false')
                if looks_ok != spec.expect_ok:
                    self.violation(
                        f"tool {spec.name}: expected ok={spec.expect_ok}, output {output!r}"
                    )
            if spec.followup is not None:
                conn.extra["followups"].append(spec.followup)
            done.set()
        elif item.get("type") == "message" and item.get("role") == "user":
            texts = [
                c.get("text")
                for c in item["content"]
                if isinstance(c, dict) and c.get("type") == "input_text"
            ]
            if texts:
                text = " ".join(t for t in texts if isinstance(t, str))
                # The client's response.create will ask for the reply.
                conn.extra["followups"].append(
                    await self.script.next_turn(text, conn.turn_index) or Turn()
                )
                conn.turn_index += 1
        self._notify()

    async def _check_item(self, conn: ConnState, item: dict[str, Any], ceid: Any) -> bool:
        """Whether the real server would take ``item`` (its error event if not)."""
        problem: tuple[str, str] | None = None
        if isinstance(item.get("id"), str) and item["id"] in conn.extra["conversation"]:
            problem = ("invalid_value", f"Item with id {item['id']!r} already exists")
        elif item.get("type") == "function_call_output":
            call_id = item.get("call_id")
            if not isinstance(item.get("output"), str):
                problem = ("invalid_type", "function_call_output.output must be a string")
            elif call_id not in conn.extra["calls"]:
                problem = ("invalid_value", f"no function call with call_id {call_id!r}")
            elif call_id in self.tool_outputs:
                self.violation(f"second function_call_output for {call_id}")
                return False
        elif item.get("type") == "message" and (
            item.get("role") not in ("user", "system", "assistant")
            or not isinstance(item.get("content"), list)
        ):
            problem = ("invalid_value", "bad message item")
        if problem is None:
            return True
        code, message = problem
        await self._error(
            conn, "invalid_request_error", code, message, violation=True, client_event=ceid
        )
        return False

    async def _on_truncate(self, conn: ConnState, msg: dict[str, Any]) -> None:
        self.truncates.append(msg)
        ceid = msg.get("event_id")
        item_id = msg.get("item_id")
        end = msg.get("audio_end_ms")
        items: dict[str, float] = conn.extra["items"]
        if item_id not in items:
            await self._error(
                conn,
                "invalid_request_error",
                "invalid_value",
                f"item {item_id!r} is not an assistant audio item",
                violation=True,
                client_event=ceid,
            )
            return
        if msg.get("content_index") != 0:
            self.violation("truncate content_index must be 0")
        if not isinstance(end, int) or isinstance(end, bool) or end < 0:
            await self._error(
                conn,
                "invalid_request_error",
                "invalid_type",
                "audio_end_ms must be a non-negative integer",
                violation=True,
                client_event=ceid,
            )
            return
        if end == 0:
            await self._error(
                conn,
                "invalid_request_error",
                "unsupported_content_type",
                "Only model output audio messages can be truncated",
                violation=True,
                client_event=ceid,
            )
            return
        if end > items[item_id] + 1e-6:
            await self._error(
                conn,
                "invalid_request_error",
                "invalid_value",
                f"Audio content of {items[item_id]:.0f}ms is already shorter than {end}ms",
                violation=True,
                client_event=ceid,
            )
            return
        await self.send_json(
            conn,
            {
                "type": "conversation.item.truncated",
                "event_id": self._id("event"),
                "item_id": item_id,
                "content_index": 0,
                "audio_end_ms": end,
            },
        )

    async def _on_user_turn(
        self, conn: ConnState, text: str, *, spoken: bool, interrupted: bool
    ) -> None:
        if not spoken:
            return
        if not conn.extra["vad"]:
            conn.extra["pending_speech"].append(text)  # the client's commit ends the turn
            return
        user_item = self._id("item_user")
        await self._vad(conn, user_item, started=True)
        await self._vad(conn, user_item, started=False)
        await self._committed(conn, user_item, text)
        await conn.send_inbox.send(("user", text))  # create_response: true

    async def _vad(self, conn: ConnState, user_item: str, *, started: bool) -> None:
        """Server VAD hears the user start (1.0 s into the buffer) or stop (at 1.8 s)."""
        edge = {"type": "input_audio_buffer.speech_started", "audio_start_ms": 1000} if started \
            else {"type": "input_audio_buffer.speech_stopped", "audio_end_ms": 1800}
        await self.send_json(conn, {**edge, "event_id": self._id("event"), "item_id": user_item})

    async def _committed(self, conn: ConnState, user_item: str, text: str) -> None:
        await self.send_json(
            conn,
            {"type": "input_audio_buffer.committed", "event_id": self._id("event"), "item_id": user_item},
        )
        transcript = text if conn.extra["transcription"] else None
        await self._add_item(
            conn,
            {
                "id": user_item,
                "object": "realtime.item",
                "type": "message",
                "role": "user",
                "status": "completed",
                "content": [{"type": "input_audio", "transcript": transcript}],
            },
        )
        if conn.extra["transcription"]:
            await self.send_json(
                conn,
                {
                    "type": "conversation.item.input_audio_transcription.completed",
                    "event_id": self._id("event"),
                    "item_id": user_item,
                    "content_index": 0,
                    "transcript": text,
                    "usage": {"type": "duration", "seconds": 0.8},
                },
            )

    async def _on_commit(self, conn: ConnState, ceid: Any) -> None:
        if conn.extra["appended"] < 4800:  # the real server wants at least 100 ms
            await self._error(
                conn,
                "invalid_request_error",
                "input_audio_buffer_commit_empty",
                "Error committing input audio buffer: buffer too small. Expected at least "
                f"100ms of audio, but buffer only has {conn.extra['appended'] / 48:.2f}ms of audio.",
                violation=False,
                client_event=ceid,
            )
            return
        self.commits += 1
        conn.extra["appended"] = 0
        text = " ".join(conn.extra["pending_speech"])
        conn.extra["pending_speech"].clear()
        await self._committed(conn, self._id("item_user"), text)
        # Without VAD the reply comes only with the client's response.create.
        conn.extra["followups"].append(await self.script.next_turn(text, conn.turn_index) or Turn())
        conn.turn_index += 1
        self._notify()

    async def _known_item(self, conn: ConnState, msg: dict[str, Any]) -> str | None:
        """The message's ``item_id`` if the conversation has that item; else the real
        server's ``item_not_found`` error."""
        item_id = msg.get("item_id")
        if isinstance(item_id, str) and item_id in conn.extra["conversation"]:
            return item_id
        await self._error(
            conn,
            "invalid_request_error",
            "item_not_found",
            f"Item with item_id not found: {item_id!r}",
            violation=True,
            client_event=msg.get("event_id"),
        )
        return None

    async def _on_retrieve(self, conn: ConnState, msg: dict[str, Any]) -> None:
        item_id = await self._known_item(conn, msg)
        if item_id is None:
            return
        await self.send_json(
            conn,
            {
                "type": "conversation.item.retrieved",
                "event_id": self._id("event"),
                "item": conn.extra["conversation"][item_id],
            },
        )

    async def _add_item(self, conn: ConnState, item: dict[str, Any]) -> None:
        """Put an item the client created (or committed audio) into the conversation and
        announce it, as the GA server does: ``conversation.item.added`` then ``.done``."""
        conversation: dict[str, dict[str, Any]] = conn.extra["conversation"]
        previous = next(reversed(conversation), None)
        conversation[item["id"]] = item
        for kind in ("added", "done"):
            await self.send_json(
                conn,
                {
                    "type": f"conversation.item.{kind}",
                    "event_id": self._id("event"),
                    "previous_item_id": previous,
                    "item": item,
                },
            )

    async def _on_delete(self, conn: ConnState, msg: dict[str, Any]) -> None:
        item_id = await self._known_item(conn, msg)
        if item_id is None:
            return
        del conn.extra["conversation"][item_id]
        conn.extra["items"].pop(item_id, None)
        self.deletes.append(item_id)
        await self.send_json(
            conn,
            {"type": "conversation.item.deleted", "event_id": self._id("event"), "item_id": item_id},
        )
        self._notify()

    async def _respond(self, conn: ConnState, turn: Turn) -> None:
        rid = self._id("resp")
        conn.extra["active"] = rid
        await self.send_json(
            conn,
            {
                "type": "response.created",
                "event_id": self._id("event"),
                "response": {
                    "id": rid,
                    "object": "realtime.response",
                    "status": "in_progress",
                    "output": [],
                },
            },
        )
        output: list[dict[str, Any]] = []
        calls = sorted(turn.tool_calls, key=lambda c: c.at_ms)
        pieces = self.rechunk(turn)
        state: dict[str, Any] = {"item": None, "ms": 0.0, "index": 0}
        conn.speaking = True
        conn.pending_interrupt = None
        interrupted = spoken = False
        user_item = ""
        with anyio.CancelScope() as scope:
            conn.turn_scope = scope
            for piece in [*pieces, None]:
                while calls and (piece is None or calls[0].at_ms <= state["ms"]):
                    await self._close_item(conn, rid, state, output, turn.text)
                    await self._function_call(conn, rid, calls.pop(0), state, output)
                if piece is None:
                    break
                if turn.interrupt_at_ms is not None and state["ms"] >= turn.interrupt_at_ms:
                    conn.pending_interrupt = turn.interrupt_text
                    conn.extra["interrupt_spoken"] = True
                    scope.cancel()
                    await anyio.lowlevel.checkpoint()
                if (
                    turn.drop_connection_at_ms is not None
                    and conn.number == 1
                    and state["ms"] >= turn.drop_connection_at_ms
                ):
                    conn.ws.transport.abort()
                    await anyio.sleep_forever()
                await self._audio(conn, rid, piece, state, turn.text)
                await self.pace(piece.size / 24.0)
            await self._close_item(conn, rid, state, output, turn.text)
        conn.speaking = False
        conn.turn_scope = None
        if conn.pending_interrupt is not None:
            interrupted = True
            text, conn.pending_interrupt = conn.pending_interrupt, None
            spoken = bool(conn.extra.get("interrupt_spoken", True))
            user_item = self._id("item_user")
            if spoken:
                await self._vad(conn, user_item, started=True)
            if self.send_stale_audio and state["item"] is not None:
                import numpy as np

                await self._audio(
                    conn, rid, np.full(1200, 0.1, dtype=np.float32), state, "", stale=True
                )
            await self._close_item(conn, rid, state, output, "", status="incomplete")
        status = "cancelled" if interrupted else "completed"
        done: dict[str, Any] = {
            "id": rid,
            "object": "realtime.response",
            "status": status,
            "output": output,
        }
        if interrupted:
            done["status_details"] = {"type": "cancelled", "reason": "turn_detected"}
        conn.extra["active"] = None
        await self.send_json(
            conn, {"type": "response.done", "event_id": self._id("event"), "response": done}
        )
        self.responses_done.append(done)
        self._notify()
        if interrupted and spoken:  # the interrupting user stops talking, as VAD hears it
            await self._vad(conn, user_item, started=False)
        if interrupted and text:
            conn.extra["interrupt_spoken"] = False
            await self._committed(conn, user_item, text)
            await conn.send_inbox.send(("user", text))
            return
        # Calls that expect an answer must get one (the client then sends
        # response.create); meanwhile the session goes on: the user may speak and server
        # VAD start another response before the answer comes.
        waits = [ev for spec, ev in conn.extra["calls"].values() if spec.wait_for_result]
        if waits:
            conn.extra["tg"].start_soon(self._expect_outputs, waits)

    async def _expect_outputs(self, waits: list[anyio.Event]) -> None:
        for ev in waits:
            with anyio.move_on_after(self.tool_result_timeout) as wait:
                await ev.wait()
            if wait.cancelled_caught:
                self.violation(f"no function_call_output within {self.tool_result_timeout} s")

    async def _audio(
        self,
        conn: ConnState,
        rid: str,
        piece: FloatArray,
        state: dict[str, Any],
        text: str,
        *,
        stale: bool = False,
    ) -> None:
        if state["item"] is None:
            item_id = self._id("item_asst")
            state["item"] = item_id
            conn.extra["items"][item_id] = 0.0
            self.item_audio_ms[item_id] = 0.0
            conn.extra["conversation"][item_id] = {
                "id": item_id,
                "object": "realtime.item",
                "type": "message",
                "role": "assistant",
                "status": "in_progress",
                "content": [],
            }
            await self.send_json(
                conn,
                {
                    "type": "response.output_item.added",
                    "event_id": self._id("event"),
                    "response_id": rid,
                    "output_index": state["index"],
                    "item": {
                        "id": item_id,
                        "type": "message",
                        "role": "assistant",
                        "status": "in_progress",
                        "content": [],
                    },
                },
            )
            await self.send_json(
                conn,
                {
                    "type": "response.content_part.added",
                    "event_id": self._id("event"),
                    "response_id": rid,
                    "item_id": item_id,
                    "output_index": state["index"],
                    "content_index": 0,
                    "part": {"type": "audio", "transcript": ""},
                },
            )
            if text:
                await self.send_json(
                    conn,
                    {
                        "type": "response.output_audio_transcript.delta",
                        "event_id": self._id("event"),
                        "response_id": rid,
                        "item_id": item_id,
                        "output_index": state["index"],
                        "content_index": 0,
                        "delta": text,
                    },
                )
        item_id = state["item"]
        data = float32_to_pcm16_bytes(piece)
        eid = self._id("event")
        await self.send_json(
            conn,
            {
                "type": "response.output_audio.delta",
                "event_id": eid,
                "response_id": rid,
                "item_id": item_id,
                "output_index": state["index"],
                "content_index": 0,
                "delta": base64.b64encode(data).decode(),
            },
        )
        ms = piece.size / 24.0
        conn.extra["items"][item_id] += ms
        self.item_audio_ms[item_id] += ms
        state["ms"] += ms
        self.sent_audio.append(
            SentAudio(
                conn.number,
                piece.copy(),
                event_id=eid,
                item_id=item_id,
                response_id=rid,
                stale=stale,
            )
        )
        self._notify()

    async def _close_item(
        self,
        conn: ConnState,
        rid: str,
        state: dict[str, Any],
        output: list[dict[str, Any]],
        text: str,
        status: str = "completed",
    ) -> None:
        item_id = state["item"]
        if item_id is None:
            return
        idx = state["index"]
        base = {"response_id": rid, "item_id": item_id, "output_index": idx, "content_index": 0}
        await self.send_json(
            conn, {"type": "response.output_audio.done", "event_id": self._id("event"), **base}
        )
        await self.send_json(
            conn,
            {
                "type": "response.output_audio_transcript.done",
                "event_id": self._id("event"),
                **base,
                "transcript": text,
            },
        )
        item = {
            "id": item_id,
            "type": "message",
            "role": "assistant",
            "status": status,
            "content": [{"type": "output_audio", "transcript": text}],
        }
        await self.send_json(
            conn,
            {
                "type": "response.output_item.done",
                "event_id": self._id("event"),
                "response_id": rid,
                "output_index": idx,
                "item": item,
            },
        )
        output.append(item)
        if item_id in conn.extra["conversation"]:  # (the client may have deleted it)
            conn.extra["conversation"][item_id] = {"object": "realtime.item", **item}
        state["item"] = None
        state["index"] += 1

    async def _function_call(
        self,
        conn: ConnState,
        rid: str,
        spec: ScriptedToolCall,
        state: dict[str, Any],
        output: list[dict[str, Any]],
    ) -> None:
        call_id = spec.call_id or f"call_{secrets.token_hex(4)}"
        item_id = self._id("item_fc")
        idx = state["index"]
        args = json.dumps(spec.arguments)
        conn.extra["calls"][call_id] = (spec, anyio.Event())
        await self.send_json(
            conn,
            {
                "type": "response.output_item.added",
                "event_id": self._id("event"),
                "response_id": rid,
                "output_index": idx,
                "item": {
                    "id": item_id,
                    "type": "function_call",
                    "status": "in_progress",
                    "name": spec.name,
                    "call_id": call_id,
                    "arguments": "",
                },
            },
        )
        half = len(args) // 2
        for part in (args[:half], args[half:]):
            await self.send_json(
                conn,
                {
                    "type": "response.function_call_arguments.delta",
                    "event_id": self._id("event"),
                    "response_id": rid,
                    "item_id": item_id,
                    "output_index": idx,
                    "call_id": call_id,
                    "delta": part,
                },
            )
        await self.send_json(
            conn,
            {
                "type": "response.function_call_arguments.done",
                "event_id": self._id("event"),
                "response_id": rid,
                "item_id": item_id,
                "output_index": idx,
                "call_id": call_id,
                "name": spec.name,
                "arguments": args,
            },
        )
        item = {
            "id": item_id,
            "type": "function_call",
            "status": "completed",
            "name": spec.name,
            "call_id": call_id,
            "arguments": args,
        }
        await self.send_json(
            conn,
            {
                "type": "response.output_item.done",
                "event_id": self._id("event"),
                "response_id": rid,
                "output_index": idx,
                "item": item,
            },
        )
        output.append(item)
        conn.extra["conversation"][item_id] = {"object": "realtime.item", **item}
        self.tool_calls_sent.append(item)
        state["index"] += 1
        self._notify()


__all__ = ["FakeOpenAIRealtimeServer"]
