"""An ElevenLabs agent as a 3D avatar, recorded to ./avatar-out (replay.html & co.).

    ELEVENLABS_AGENT_ID=agent_... python examples/elevenlabs_avatar.py

ELEVENLABS_API_KEY (a private agent: fetch a signed URL) and ELEVENLABS_BASE_URL come from
the environment too; ECHOAGENT_GENERATOR_URL=ws://gpu-box:8765 uses a remote generator
(`echoagent serve`) instead of the bundled model. Give the agent echoagent's client tools:
`echoagent tools export --format elevenlabs`.
"""

from __future__ import annotations

import os

import anyio

from adapters.elevenlabs import ElevenLabsAgent, ElevenLabsConfig
from echoagent.generator.local import LocalGenerator
from echoagent.generator.remote import RemoteGenerator
from echoagent.session import AvatarSession
from echoagent.sinks.recorder import Recorder


async def main(seconds: float | None = None, out: str = "avatar-out") -> None:
    url = os.environ.get("ECHOAGENT_GENERATOR_URL")
    generator = RemoteGenerator(url) if url else LocalGenerator()
    agent = ElevenLabsAgent(ElevenLabsConfig(requires_auth="ELEVENLABS_API_KEY" in os.environ))
    async with AvatarSession(agent, generator, sinks=[Recorder(out)]) as session:
        with anyio.move_on_after(seconds):  # None: until the agent hangs up
            async for packet in session:  # a renderer plays .audio with .motion and .face
                if packet.events:
                    print(f"{packet.pts:7.2f}s", ", ".join(e.type for e in packet.events))
    print(f"wrote {out}/replay.html")


if __name__ == "__main__":
    anyio.run(main)
