"""An OpenAI Realtime session as a 3D avatar, recorded to ./avatar-out.

    OPENAI_API_KEY=sk-... python examples/openai_realtime_avatar.py

The avatar's tools (play_music, stop_music, send_action) are offered to the model; the
user's first words are sent as a text message here (wire your microphone to
``agent.send_user_audio`` in an app). OPENAI_BASE_URL / OPENAI_REALTIME_MODEL and
ECHOAGENT_GENERATOR_URL (a remote generator) come from the environment.
"""

from __future__ import annotations

import os

import anyio

from adapters.openai_realtime import OpenAIRealtimeAgent, OpenAIRealtimeConfig, tools_from_registry
from echoagent.generator.local import LocalGenerator
from echoagent.generator.remote import RemoteGenerator
from echoagent.session import AvatarSession
from echoagent.sinks.recorder import Recorder
from echoagent.tools import default_registry


async def main(seconds: float | None = None, out: str = "avatar-out",
               say: str = "Hi! Please raise both hands.") -> None:
    url = os.environ.get("ECHOAGENT_GENERATOR_URL")
    generator = RemoteGenerator(url) if url else LocalGenerator()
    tools = default_registry()
    agent = OpenAIRealtimeAgent(OpenAIRealtimeConfig(tools=tools_from_registry(tools)))
    await agent.connect()
    async with AvatarSession(agent, generator, tools=tools, sinks=[Recorder(out)]) as session:
        await agent.send_text(say)
        with anyio.move_on_after(seconds):  # None: until the session ends
            async for packet in session:  # a renderer plays .audio with .motion and .face
                if packet.events:
                    print(f"{packet.pts:7.2f}s", ", ".join(e.type for e in packet.events))
    print(f"wrote {out}/replay.html")


if __name__ == "__main__":
    anyio.run(main)
