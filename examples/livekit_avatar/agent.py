"""The agent half of a LiveKit avatar: your usual `AgentSession`, its audio sent to the
echoagent avatar worker instead of the room.

    pip install 'echoagent[livekit]' 'livekit-agents[openai,silero]'
    export LIVEKIT_URL=... LIVEKIT_API_KEY=... LIVEKIT_API_SECRET=... OPENAI_API_KEY=...
    python examples/livekit_avatar/dispatcher.py &     # starts a worker per room
    python examples/livekit_avatar/agent.py dev

`EchoAvatarSession.start` makes the worker's join token, POSTs it to the dispatcher
(``--avatar-url``, default http://127.0.0.1:8089/launch) and points the session's audio
output at the worker. The worker publishes the audio track and the motion messages.
"""

from __future__ import annotations

import argparse
import logging
import sys
from functools import partial

from livekit.agents import Agent, AgentSession, JobContext, WorkerOptions, cli
from livekit.agents.voice.io import PlaybackFinishedEvent
from livekit.agents.voice.room_io import RoomOptions

from adapters.livekit import EchoAvatarSession, http_launcher

log = logging.getLogger("echoagent-livekit-agent")
INSTRUCTIONS = ("You are a friendly presenter with a 3D body. Keep answers short. Gesture with "
                "send_action when it fits; play_music / stop_music when asked.")


async def entrypoint(ctx: JobContext, avatar_url: str) -> None:
    from livekit.plugins import openai, silero

    await ctx.connect()
    session = AgentSession(stt=openai.STT(), llm=openai.LLM(), tts=openai.TTS(),
                           vad=silero.VAD.load())
    avatar = EchoAvatarSession(launcher=http_launcher(avatar_url))
    await avatar.start(session, room=ctx.room)
    agent = Agent(instructions=INSTRUCTIONS, tools=avatar.function_tools())  # gestures, music
    await session.start(agent=agent, room=ctx.room,
                        room_options=RoomOptions(audio_output=False))

    @session.output.audio.on("playback_finished")
    def finished(ev: PlaybackFinishedEvent) -> None:
        log.info("avatar played %.2f s (interrupted: %s)", ev.playback_position, ev.interrupted)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--avatar-url", default="http://127.0.0.1:8089/launch")
    args, rest = ap.parse_known_args()
    sys.argv = sys.argv[:1] + rest  # the rest is LiveKit's CLI (dev, start, console, ...)
    cli.run_app(WorkerOptions(entrypoint_fnc=partial(entrypoint, avatar_url=args.avatar_url)))


if __name__ == "__main__":
    main()
