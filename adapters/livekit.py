"""echoagent as a LiveKit Agents avatar: the two halves LiveKit's avatar plugins have.

Agent side (your agent worker): `EchoAvatarSession` redirects the `AgentSession`'s audio
output to the avatar worker over LiveKit's data-stream audio output::

    avatar = EchoAvatarSession(launcher=http_launcher("http://127.0.0.1:8089/launch"))
    await avatar.start(session, room=ctx.room)      # before session.start(...)
    await session.start(agent=agent, room=ctx.room,
                        room_options=RoomOptions(audio_output=False))

Worker side (a process that joins the room as the avatar participant): `AvatarWorker`
takes the audio from an `AudioReceiver` (`DataStreamAudioReceiver` in a room; any other
receiver, e.g. `QueueAudioOutput`, in-process), feeds an `echoagent.Avatar`, and hands
each packet out when it is due: its audio to the worker output (an audio track) and the
packet as a renderer-stream message (``docs/avatar-stream.md``) on the data topic
`MOTION_TOPIC`. ``clear_buffer`` interrupts the avatar at once and answers
``playback_finished(position, interrupted=True)`` with what the user heard of the
segment; a segment that played out answers ``interrupted=False`` with its length. The
agent session's ``user_state_changed`` goes to the worker over RPC (`USER_SPEECH_RPC`):
its avatar listens while the user talks.

Video. LiveKit's `AvatarRunner` and `AvatarSession` assume a video track: the runner
publishes one through an `AVSynchronizer` (the generator must yield `VideoFrame`s), and
the session's join wait (`wait_for_join`, the avatar metrics) waits for the avatar's
*video* publication. echoagent publishes no video (the client renders the motion), so
`AvatarWorker` replaces the runner (same receiver, same RPCs, audio track + data
messages) and `EchoAvatarSession` waits for the avatar's *audio* track instead; the
data-stream output also waits for that audio track, not a video one.
"""

from __future__ import annotations

import asyncio
import json
import logging
import time
from collections import deque
from collections.abc import Awaitable, Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

try:
    from livekit import rtc
    from livekit.agents import utils
    from livekit.agents.types import ATTRIBUTE_PUBLISH_ON_BEHALF
    from livekit.agents.voice.avatar import (
        AudioReceiver,
        AudioSegmentEnd,
        AvatarSession,
        DataStreamAudioOutput,
    )
except ImportError as err:  # pragma: no cover - the message is the point
    raise ImportError("adapters.livekit needs LiveKit Agents: pip install 'echoagent[livekit]'") from err

from adapters._playout import DEFAULT_LEAD, Playout, avatar_or_build
from echoagent.avatar.stream import flush_message, hello_message, packet_message, pcm16
from echoagent.constants import SAMPLE_RATE
from echoagent.embed import Avatar
from echoagent.generator.base import MotionGenerator
from echoagent.packets import Packet
from echoagent.sinks.base import Sink
from echoagent.tools import ToolRegistry
from echoagent.tools._spec import inline_refs, strip_meta

if TYPE_CHECKING:
    from livekit.agents.voice.agent_session import AgentSession

log = logging.getLogger("echoagent.livekit")

DEFAULT_AVATAR_IDENTITY = "echoagent-avatar"
MOTION_TOPIC = "echoagent.avatar-stream"  # text streams, one renderer-stream message each
TOOL_RPC = "echoagent.call_tool"  # agent -> worker: {"name", "arguments"} -> {"ok", "content"}
USER_SPEECH_RPC = "echoagent.user_speech"  # agent -> worker: {"speaking": bool} -> {"ok"}


# --- agent side ---------------------------------------------------------------------------


@dataclass(frozen=True)
class AvatarConnectionInfo:
    """What an avatar worker needs to join the room (what the launcher is given)."""

    url: str
    token: str
    room_name: str


Launcher = Callable[[AvatarConnectionInfo], Awaitable[None]]


def worker_token(room_name: str, agent_identity: str, *, api_key: str, api_secret: str,
                 identity: str = DEFAULT_AVATAR_IDENTITY, ttl_s: float = 3600.0) -> str:
    """A join token for the avatar worker: an agent participant that publishes on behalf
    of ``agent_identity`` (so clients show its audio as the agent's)."""
    from datetime import timedelta

    from livekit import api

    token: str = (
        api.AccessToken(api_key, api_secret)
        .with_identity(identity)
        .with_name("echoagent avatar")
        .with_kind("agent")
        .with_grants(api.VideoGrants(room_join=True, room=room_name))
        .with_attributes({ATTRIBUTE_PUBLISH_ON_BEHALF: agent_identity})
        .with_ttl(timedelta(seconds=ttl_s))
        .to_jwt()
    )
    return token


def http_launcher(url: str, *, timeout: float = 10.0) -> Launcher:
    """A launcher that POSTs the connection info as JSON to ``url`` (a dispatcher that
    starts a worker per room, like LiveKit's example dispatcher)."""

    async def launch(info: AvatarConnectionInfo) -> None:
        import httpx

        async with httpx.AsyncClient(timeout=timeout) as client:
            response = await client.post(url, json=asdict(info))
            response.raise_for_status()

    return launch


class EchoAvatarSession(AvatarSession[Any]):  # type: ignore[misc,unused-ignore]
    """The agent side (see the module docstring).

    launcher:  called with the worker's connection info when the session starts (None:
               you start the worker yourself, e.g. with a fixed token).
    sample_rate: the rate the agent's audio is streamed at (the worker takes any).
    """

    def __init__(self, *, avatar_identity: str = DEFAULT_AVATAR_IDENTITY,
                 launcher: Launcher | None = None, sample_rate: int = SAMPLE_RATE) -> None:
        super().__init__()
        self._identity = avatar_identity
        self.launcher = launcher
        self.sample_rate = sample_rate
        self.audio_output: DataStreamAudioOutput | None = None
        self._user_tasks: set[asyncio.Task[None]] = set()

    @property
    def avatar_identity(self) -> str:
        return self._identity

    @property
    def provider(self) -> str:
        return "echoagent"

    async def start(self, agent_session: AgentSession[Any], room: rtc.Room, *,
                    livekit_url: str | None = None, api_key: str | None = None,
                    api_secret: str | None = None) -> None:
        """Launch the worker (if a launcher was given) and send the agent's audio to it.
        URL and credentials default to LIVEKIT_URL / LIVEKIT_API_KEY / LIVEKIT_API_SECRET."""
        import os

        await super().start(agent_session, room)
        if self.launcher is not None:
            url = livekit_url or os.environ.get("LIVEKIT_URL")
            key = api_key or os.environ.get("LIVEKIT_API_KEY")
            secret = api_secret or os.environ.get("LIVEKIT_API_SECRET")
            if not (url and key and secret):
                raise ValueError("the avatar worker needs livekit_url, api_key and api_secret "
                                 "(or LIVEKIT_URL, LIVEKIT_API_KEY, LIVEKIT_API_SECRET)")
            if not room.isconnected():
                raise RuntimeError("connect the room before starting the avatar (await ctx.connect()): "
                                   "the worker's token names the agent it speaks for")
            token = worker_token(room.name, room.local_participant.identity,
                                 api_key=key, api_secret=secret, identity=self._identity)
            await self.launcher(AvatarConnectionInfo(url, token, room.name))
        self.audio_output = DataStreamAudioOutput(
            room, destination_identity=self._identity, sample_rate=self.sample_rate,
            wait_remote_track=rtc.TrackKind.KIND_AUDIO)
        agent_session.output.audio = self.audio_output
        agent_session.on("user_state_changed", self._on_user_state)

    # --- the user talks: the avatar listens (on the worker) -----------------------------

    def _on_user_state(self, event: Any) -> None:
        """``user_state_changed``: tell the worker when the user starts or stops talking."""
        if (event.new_state == "speaking") == (event.old_state == "speaking"):
            return
        task = asyncio.ensure_future(self.user_speaking(event.new_state == "speaking"))
        self._user_tasks.add(task)
        task.add_done_callback(self._user_tasks.discard)

    async def user_speaking(self, speaking: bool) -> None:
        """Send the user's speech state to the worker (its avatar listens meanwhile); a
        worker that is gone is logged, not raised: the conversation goes on."""
        try:
            await self._rpc(json.dumps({"speaking": bool(speaking)}), USER_SPEECH_RPC)
        except Exception as err:
            log.warning("avatar: cannot tell the worker the user %s talking: %s",
                        "is" if speaking else "stopped", err)

    # --- tools: the LLM runs on the agent, the avatar on the worker ---------------------

    def function_tools(self, registry: ToolRegistry | None = None) -> list[Any]:
        """The avatar's tools (``play_music``, ``stop_music``, ``send_action`` and plugin
        tools; default: the built-ins + installed plugins, as the worker has them) as
        LiveKit raw-schema function tools for your `Agent(tools=...)`. Each call goes to
        the worker over RPC and runs through its dispatch there; the LLM gets the result
        text, or the validation error to correct itself."""
        from livekit.agents import function_tool

        if registry is None:
            from echoagent.tools import default_registry

            registry = default_registry()
        tools = []
        for spec in registry:
            schema = {"name": spec.name, "description": spec.description,
                      "parameters": strip_meta(inline_refs(spec.parameters))}

            async def call(raw_arguments: dict[str, object], _name: str = spec.name) -> str:
                return await self.call_tool(_name, dict(raw_arguments))

            tools.append(function_tool(call, raw_schema=schema))
        return tools

    async def call_tool(self, name: str, arguments: dict[str, Any] | str) -> str:
        """Run one avatar tool on the worker; returns the text the LLM reads."""
        payload = json.dumps({"name": name, "arguments": arguments})
        try:
            reply = await self._rpc(payload)
            answer = json.loads(reply)
            return str(answer["content"])
        except Exception as err:  # the worker is gone, or answered garbage
            log.warning("avatar tool %s: no answer from the worker: %s", name, err)
            return f"tool {name} failed: the avatar worker did not answer ({err})"

    async def _rpc(self, payload: str, method: str = TOOL_RPC) -> str:
        if self._room is None or not self._room.isconnected():
            raise RuntimeError("the avatar session is not started in a connected room")
        reply: str = await self._room.local_participant.perform_rpc(
            destination_identity=self._identity, method=method, payload=payload,
            response_timeout=15.0)
        return reply

    async def _wait_avatar_join(self) -> None:
        # LiveKit's base waits for a video track; this avatar publishes audio and data.
        assert self._room is not None
        await utils.wait_for_participant(room=self._room, identity=self._identity,
                                         include_local=True)
        await utils.wait_for_track_publication(room=self._room, identity=self._identity,
                                               kind=rtc.TrackKind.KIND_AUDIO,
                                               include_local=True)


# --- worker side --------------------------------------------------------------------------


class WorkerOutput(Protocol):
    """Where the worker's audio and messages go (a room, or memory in tests)."""

    async def start(self, hello: dict[str, Any]) -> None: ...

    async def audio(self, frame: rtc.AudioFrame) -> None: ...

    async def message(self, message: dict[str, Any]) -> None: ...

    async def clear(self) -> None:
        """Drop audio queued for playout (a barge-in)."""
        ...

    async def aclose(self) -> None: ...


class RoomOutput:
    """The worker's output in a room: an audio track (24 kHz mono) and one text stream
    per renderer-stream message on `MOTION_TOPIC`. The ``hello`` goes to everyone at
    start and to each participant that joins later."""

    def __init__(self, room: rtc.Room, *, topic: str = MOTION_TOPIC,
                 queue_size_ms: int = 1000) -> None:
        self.room = room
        self.topic = topic
        self.source = rtc.AudioSource(SAMPLE_RATE, 1, queue_size_ms=queue_size_ms)
        self._hello: str | None = None
        self.publication: rtc.LocalTrackPublication | None = None

    async def start(self, hello: dict[str, Any]) -> None:
        self._hello = json.dumps(hello)
        track = rtc.LocalAudioTrack.create_audio_track("echoagent_avatar_audio", self.source)
        options = rtc.TrackPublishOptions(source=rtc.TrackSource.SOURCE_MICROPHONE)
        self.publication = await self.room.local_participant.publish_track(track, options)
        self.room.on("participant_connected", self._greet)
        await self.room.local_participant.send_text(self._hello, topic=self.topic)

    def _greet(self, participant: rtc.RemoteParticipant) -> None:
        if self._hello is not None:
            asyncio.ensure_future(self.room.local_participant.send_text(
                self._hello, topic=self.topic, destination_identities=[participant.identity]))

    async def audio(self, frame: rtc.AudioFrame) -> None:
        await self.source.capture_frame(frame)

    async def message(self, message: dict[str, Any]) -> None:
        await self.room.local_participant.send_text(json.dumps(message), topic=self.topic)

    async def clear(self) -> None:
        self.source.clear_queue()

    async def aclose(self) -> None:
        self.room.off("participant_connected", self._greet)
        await self.source.aclose()


class MemoryOutput:
    """A `WorkerOutput` that keeps everything, in order (tests, notebooks)."""

    def __init__(self) -> None:
        self.items: list[rtc.AudioFrame | dict[str, Any]] = []
        self.clears = 0
        self.started = False
        self.closed = False

    async def start(self, hello: dict[str, Any]) -> None:
        self.started = True
        self.items.append(hello)

    async def audio(self, frame: rtc.AudioFrame) -> None:
        self.items.append(frame)

    async def message(self, message: dict[str, Any]) -> None:
        self.items.append(message)

    async def clear(self) -> None:
        self.clears += 1

    async def aclose(self) -> None:
        self.closed = True

    @property
    def messages(self) -> list[dict[str, Any]]:
        return [m for m in self.items if isinstance(m, dict)]

    @property
    def frames(self) -> list[rtc.AudioFrame]:
        return [f for f in self.items if isinstance(f, rtc.AudioFrame)]


@dataclass
class _Segment:
    """One audio segment of the agent (between two `AudioSegmentEnd`s)."""

    id: str
    first_seq: int
    last_seq: int
    pushed_s: float = 0.0
    ended: bool = False
    started: bool = False


@dataclass
class WorkerStats:
    segments_finished: int = 0
    segments_interrupted: int = 0
    packets_out: int = 0
    audio_frames_out: int = 0
    playback_finished: list[tuple[float, bool]] = field(default_factory=list)


class AvatarWorker:
    """The worker side (see the module docstring): an `AudioReceiver` in, an `Avatar`
    in the middle, a `WorkerOutput` out. ``await worker.run()`` until the receiver ends
    (the agent left) or `aclose`.

    generator: any `MotionGenerator` (default: the bundled reference model).
    avatar:    an `Avatar` you built (then no generator / sinks / avatar_options).
    lead:      hand each packet out this many seconds before it is due (default 40 ms,
               so the audio source never runs dry between packets).
    """

    def __init__(self, audio_recv: AudioReceiver, generator: MotionGenerator | None = None, *,
                 output: WorkerOutput, avatar: Avatar | None = None, sinks: Sequence[Sink] = (),
                 avatar_options: Mapping[str, Any] | None = None, lead: float = DEFAULT_LEAD) -> None:
        avatar = avatar_or_build(avatar, generator, sinks, avatar_options)
        self.audio_recv = audio_recv
        self.avatar = avatar
        self.output = output
        self.playout = Playout(avatar, lead=lead)
        self.stats = WorkerStats()
        self._segments: deque[_Segment] = deque()
        self._current: _Segment | None = None
        self._count = 0
        self._tasks: set[asyncio.Task[Any]] = set()
        self._stop = asyncio.Event()

    # --- lifecycle --------------------------------------------------------------------

    async def run(self) -> None:
        await self.audio_recv.start()
        self.audio_recv.on("clear_buffer", self._on_clear_buffer)
        try:
            async with self.avatar:
                await self.output.start(hello_message("json", list(self.avatar.tools.actions.names())))
                forward = asyncio.ensure_future(self._forward())
                read = asyncio.ensure_future(self._read())
                stop = asyncio.ensure_future(self._stop.wait())
                try:
                    await asyncio.wait({forward, read, stop}, return_when=asyncio.FIRST_COMPLETED)
                    for part in (forward, read):
                        if part.done() and (error := part.exception()) is not None:
                            raise error
                finally:
                    for part in (forward, read):
                        part.cancel()
                    stop.cancel()
                    await asyncio.gather(forward, read, stop, return_exceptions=True)
                    for pending in list(self._tasks):
                        pending.cancel()
        finally:
            self.audio_recv.off("clear_buffer", self._on_clear_buffer)
            await self.output.aclose()

    async def aclose(self) -> None:
        self._stop.set()

    # --- audio in ---------------------------------------------------------------------

    async def _read(self) -> None:
        async for item in self.audio_recv:
            if isinstance(item, AudioSegmentEnd):
                self._end_segment()
            else:
                self._push(item)

    def _push(self, frame: rtc.AudioFrame) -> None:
        channels = max(1, int(frame.num_channels))
        pcm = np.frombuffer(frame.data, dtype=np.int16)
        if channels > 1:
            pcm = pcm.reshape(-1, channels).mean(axis=1).astype(np.int16)
        if pcm.size == 0:
            return
        seg = self._current
        if seg is None:
            client = self.avatar.client
            queued = round(client.queued_seconds * SAMPLE_RATE)
            self._count += 1
            first = client.next_seq + queued // client.step.samples
            seg = self._current = _Segment(f"lk-segment-{self._count}", first, first)
            self._segments.append(seg)
        self.avatar.push_audio(pcm, int(frame.sample_rate), response_id=seg.id, item_id=seg.id)
        seg.pushed_s += pcm.size / frame.sample_rate
        seg.last_seq = self.playout.last_audio_seq()

    def _end_segment(self) -> None:
        seg, self._current = self._current, None
        if seg is None:  # an empty segment, or the end of one a clear_buffer dropped
            return
        self.avatar.end_response(seg.id)
        seg.last_seq = self.playout.last_audio_seq()
        seg.ended = True

    # --- packets out ------------------------------------------------------------------

    async def _forward(self) -> None:
        async for packet, epoch in self.playout.packets():
            async with self.playout.lock:
                if self.playout.stale(packet, epoch):
                    self.playout.withheld += 1
                    continue
                await self._emit(packet)

    async def _emit(self, packet: Packet) -> None:
        await self.output.message(packet_message(packet))
        self.stats.packets_out += 1
        if np.any(packet.audio):
            data = pcm16(packet.audio)
            await self.output.audio(rtc.AudioFrame(data.tobytes(), SAMPLE_RATE, 1, data.size))
            self.stats.audio_frames_out += 1
        for seg in self._segments:
            if not seg.started and packet.seq >= seg.first_seq:
                seg.started = True
                self._notify(self.audio_recv.notify_playback_started())
        while self._segments and self._segments[0].ended and packet.seq >= self._segments[0].last_seq:
            seg = self._segments.popleft()
            self.stats.segments_finished += 1
            self._finished(seg.pushed_s, False)

    def _finished(self, position: float, interrupted: bool) -> None:
        self.stats.playback_finished.append((position, interrupted))
        self._notify(self.audio_recv.notify_playback_finished(
            playback_position=position, interrupted=interrupted))

    def _notify(self, result: Any) -> None:
        if asyncio.iscoroutine(result):
            task = asyncio.ensure_future(result)
            self._tasks.add(task)
            task.add_done_callback(self._tasks.discard)

    # --- tools ------------------------------------------------------------------------

    async def answer_tool_call(self, payload: str) -> str:
        """The worker's side of `TOOL_RPC`: ``{"name", "arguments"}`` in, ``{"ok",
        "content"}`` out, through the avatar's dispatch (a bad call is answered with the
        error text, never an exception)."""
        try:
            request = json.loads(payload)
            name = request["name"]
            arguments = request.get("arguments", {})
            if not isinstance(name, str) or not isinstance(arguments, (dict, str)):
                raise TypeError("name must be a string, arguments an object or a JSON string")
        except (ValueError, KeyError, TypeError) as err:
            return json.dumps({"ok": False, "content": f"bad tool call request: {err}"})
        result = await self.avatar.call_tool(name, arguments)
        return json.dumps({"ok": result.ok, "content": result.content})

    def answer_user_speech(self, payload: str) -> str:
        """The worker's side of `USER_SPEECH_RPC`: ``{"speaking": bool}`` in, ``{"ok"}``
        out (a malformed payload is answered ``ok: false`` with the reason)."""
        try:
            speaking = json.loads(payload)["speaking"]
            if not isinstance(speaking, bool):
                raise TypeError(f"speaking must be true or false, got {speaking!r}")
        except (ValueError, KeyError, TypeError) as err:
            return json.dumps({"ok": False, "content": f"bad user speech request: {err}"})
        self.avatar.user_speaking(speaking)
        return json.dumps({"ok": True})

    # --- barge-in ---------------------------------------------------------------------

    def _on_clear_buffer(self) -> None:
        task = asyncio.ensure_future(self.clear_buffer())
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    async def clear_buffer(self) -> float | None:
        """The agent's ``clear_buffer``: interrupt the avatar now, drop queued audio, and
        answer ``playback_finished(interrupted=True)`` for each pending segment (the first
        with what was heard of it). Returns that position (None: nothing was pending)."""
        async with self.playout.lock:
            if not self._segments:
                return None
            barge = await self.avatar.interrupt()
            self.playout.interrupted(barge)
            await self.output.clear()
            if barge.result.flushed_packets:
                await self.output.message(flush_message(barge.result.from_seq))
            segments, self._segments, self._current = list(self._segments), deque(), None
            heard = barge.result.audio_end_ms
            first = segments[0]
            position = heard / 1000.0 if heard is not None and barge.result.item_id == first.id else 0.0
            for i, seg in enumerate(segments):
                self.stats.segments_interrupted += 1
                self._finished(min(position, seg.pushed_s) if i == 0 else 0.0, True)
            return position


def register_tool_rpc(room: rtc.Room, worker: AvatarWorker, *,
                      sender_identity: str | None = None) -> None:
    """Answer `TOOL_RPC` calls (the agent's `EchoAvatarSession.function_tools`) and
    `USER_SPEECH_RPC` calls (the user's speech state) in ``room`` through ``worker``'s
    avatar. Only agent participants may call (only ``sender_identity``, when given)."""

    async def check_caller(data: rtc.RpcInvocationData) -> None:
        caller = room.remote_participants.get(data.caller_identity)
        if caller is None or caller.kind != rtc.ParticipantKind.PARTICIPANT_KIND_AGENT \
                or (sender_identity is not None and data.caller_identity != sender_identity):
            raise rtc.RpcError(rtc.RpcError.ErrorCode.APPLICATION_ERROR,
                               "only the agent may call the avatar's tools")

    async def tool_call(data: rtc.RpcInvocationData) -> str:
        await check_caller(data)
        return await worker.answer_tool_call(data.payload)

    async def user_speech(data: rtc.RpcInvocationData) -> str:
        await check_caller(data)
        return worker.answer_user_speech(data.payload)

    room.local_participant.register_rpc_method(TOOL_RPC, tool_call)
    room.local_participant.register_rpc_method(USER_SPEECH_RPC, user_speech)


async def run_worker(url: str, token: str, generator: MotionGenerator | None = None, *,
                     sender_identity: str | None = None, **options: Any) -> None:
    """Join the room with ``token`` and run an `AvatarWorker` until the agent leaves."""
    from livekit.agents.voice.avatar import DataStreamAudioReceiver

    room = rtc.Room()
    await room.connect(url, token)
    try:
        worker = AvatarWorker(DataStreamAudioReceiver(room, sender_identity=sender_identity),
                              generator, output=RoomOutput(room), **options)

        def left(participant: rtc.RemoteParticipant) -> None:
            if participant.kind == rtc.ParticipantKind.PARTICIPANT_KIND_AGENT:
                asyncio.ensure_future(worker.aclose())

        register_tool_rpc(room, worker, sender_identity=sender_identity)
        room.on("participant_disconnected", left)
        room.on("disconnected", lambda *_: asyncio.ensure_future(worker.aclose()))
        started = time.monotonic()
        await worker.run()
        log.info("avatar worker done after %.0f s", time.monotonic() - started)
    finally:
        await room.disconnect()


__all__ = [
    "ATTRIBUTE_PUBLISH_ON_BEHALF",
    "DEFAULT_AVATAR_IDENTITY",
    "MOTION_TOPIC",
    "TOOL_RPC",
    "AvatarConnectionInfo",
    "AvatarWorker",
    "EchoAvatarSession",
    "MemoryOutput",
    "RoomOutput",
    "WorkerOutput",
    "WorkerStats",
    "http_launcher",
    "register_tool_rpc",
    "run_worker",
    "worker_token",
]
