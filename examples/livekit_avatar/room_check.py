"""The room-level check of the LiveKit avatar, against your own server (none runs on
echoagent's CI machines, so the tests stop at livekit-agents' in-process types).

    export LIVEKIT_URL=ws://127.0.0.1:7880 LIVEKIT_API_KEY=devkey LIVEKIT_API_SECRET=secret
    python examples/livekit_avatar/room_check.py          # livekit-server --dev works

Three participants join a fresh room: a stand-in agent (LiveKit's `DataStreamAudioOutput`,
as `EchoAvatarSession` sets it up), the echoagent worker (`AvatarWorker` with
`RoomOutput`, as `run_worker` runs it) and a viewer that subscribes to the avatar's audio
track and its motion messages. The agent speaks 1 s (expects playback_finished, not
interrupted), then 4 s and clears the buffer after 1 s (expects interrupted=True with a
position near 1 s, within LiveKit's 2 s), then calls `send_action` over the tool RPC.
Exit code 0 when every check passed.
"""

from __future__ import annotations

import asyncio
import json
import os
import sys
import time
import uuid

import numpy as np
from livekit import api, rtc
from livekit.agents.voice.avatar import DataStreamAudioOutput, DataStreamAudioReceiver

from adapters.livekit import (
    MOTION_TOPIC,
    TOOL_RPC,
    AvatarWorker,
    RoomOutput,
    register_tool_rpc,
    worker_token,
)


def token(identity: str, room: str, key: str, secret: str, kind: str | None = None) -> str:
    t = (api.AccessToken(key, secret).with_identity(identity)
         .with_grants(api.VideoGrants(room_join=True, room=room)))
    return (t.with_kind(kind) if kind else t).to_jwt()


async def speak(out: DataStreamAudioOutput, seconds: float) -> None:
    t = np.arange(int(seconds * 24_000)) / 24_000
    pcm = (0.3 * np.sin(2 * np.pi * 220 * t) * 32767).astype("<i2")
    for i in range(0, pcm.size, 240):
        chunk = pcm[i:i + 240]
        await out.capture_frame(rtc.AudioFrame(chunk.tobytes(), 24_000, 1, chunk.size))


async def check(url: str, key: str, secret: str) -> list[str]:
    name = f"echoagent-check-{uuid.uuid4().hex[:6]}"
    failures: list[str] = []
    agent, avatar, viewer = rtc.Room(), rtc.Room(), rtc.Room()
    motion: list[dict[str, object]] = []
    audio_tracks: list[rtc.Track] = []

    def on_text(reader: rtc.TextStreamReader, _who: str) -> None:
        async def read() -> None:
            motion.append(json.loads(await reader.read_all()))
        asyncio.ensure_future(read())

    viewer.register_text_stream_handler(MOTION_TOPIC, on_text)
    viewer.on("track_subscribed", lambda track, *_: audio_tracks.append(track))
    await agent.connect(url, token("check-agent", name, key, secret, kind="agent"))
    await viewer.connect(url, token("check-viewer", name, key, secret))
    await avatar.connect(url, worker_token(name, "check-agent", api_key=key, api_secret=secret))
    worker = AvatarWorker(DataStreamAudioReceiver(avatar, sender_identity="check-agent"),
                          output=RoomOutput(avatar))
    register_tool_rpc(avatar, worker, sender_identity="check-agent")
    running = asyncio.ensure_future(worker.run())
    out = DataStreamAudioOutput(agent, destination_identity="echoagent-avatar",
                                wait_remote_track=rtc.TrackKind.KIND_AUDIO)
    try:
        await speak(out, 1.0)
        out.flush()
        ev = await asyncio.wait_for(out.wait_for_playout(), 10)
        if ev.interrupted or abs(ev.playback_position - 1.0) > 0.05:
            failures.append(f"1 s segment: {ev}")
        await speak(out, 4.0)
        await asyncio.sleep(1.0)
        t0 = time.monotonic()
        out.clear_buffer()
        ev = await asyncio.wait_for(out.wait_for_playout(), 5)
        took = time.monotonic() - t0
        if not ev.interrupted or took >= 2.0 or not 0.3 < ev.playback_position < 2.5:
            failures.append(f"clear_buffer: {ev} after {took:.2f} s")
        reply = json.loads(await agent.local_participant.perform_rpc(
            destination_identity="echoagent-avatar", method=TOOL_RPC,
            payload=json.dumps({"name": "send_action", "arguments": {"action": "thinking"}})))
        if not reply.get("ok"):
            failures.append(f"tool call over RPC: {reply}")
        await asyncio.sleep(1.0)
        kinds = [m.get("type") for m in motion]
        if not kinds or kinds[0] != "hello" or kinds.count("packet") < 10 or "flush" not in kinds:
            failures.append(f"motion messages: {len(kinds)} ({sorted(set(map(str, kinds)))})")
        if not any(t.kind == rtc.TrackKind.KIND_AUDIO for t in audio_tracks):
            failures.append("the viewer got no audio track from the avatar")
        print(f"{kinds.count('packet')} packets, playback_finished {ev}")
    finally:
        await worker.aclose()
        await asyncio.wait_for(running, 10)
        for room in (avatar, agent, viewer):
            await room.disconnect()
    return failures


def main() -> None:
    url, key, secret = (os.environ.get(k) for k in ("LIVEKIT_URL", "LIVEKIT_API_KEY", "LIVEKIT_API_SECRET"))
    if not (url and key and secret):
        sys.exit("set LIVEKIT_URL, LIVEKIT_API_KEY and LIVEKIT_API_SECRET")
    failures = asyncio.run(check(url, key, secret))
    for failure in failures:
        print("FAILED:", failure)
    print("room check passed" if not failures else f"{len(failures)} check(s) failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
