"""An agent built on ElevenLabs' official SDK, with an avatar: two changed lines.

    ELEVENLABS_AGENT_ID=agent_... python examples/elevenlabs_sdk_avatar.py

This is the SDK's own quick-start script (microphone and speaker through the SDK's
`DefaultAudioInterface`, which needs `pyaudio`) with the two lines marked ``# avatar``
changed: the audio interface is wrapped, and the avatar's tools join the client tools.
ELEVENLABS_API_KEY (a private agent) and ELEVENLABS_BASE_URL (the SDK's ``base_url``)
come from the environment; the recording goes to ./avatar-out (open replay.html).
"""

from __future__ import annotations

import os
import signal
import threading
from typing import Any

from elevenlabs.client import ElevenLabs
from elevenlabs.conversational_ai.conversation import ClientTools, Conversation

from adapters.elevenlabs_sdk import AvatarAudioInterface
from echoagent.sinks.recorder import Recorder


def main(seconds: float | None = None, out: str = "avatar-out", speaker: Any = None,
         generator: Any = None) -> str | None:
    if speaker is None:
        from elevenlabs.conversational_ai.default_audio_interface import DefaultAudioInterface

        speaker = DefaultAudioInterface()
    client = ElevenLabs(api_key=os.environ.get("ELEVENLABS_API_KEY"),
                        base_url=os.environ.get("ELEVENLABS_BASE_URL", "https://api.elevenlabs.io"))
    client_tools = ClientTools()
    audio = AvatarAudioInterface(speaker, generator, sinks=[Recorder(out)])  # avatar
    conversation = Conversation(
        client,
        os.environ["ELEVENLABS_AGENT_ID"],
        requires_auth="ELEVENLABS_API_KEY" in os.environ,
        audio_interface=audio,
        client_tools=audio.register_tools(client_tools),  # avatar
        callback_agent_response=lambda text: print(f"Agent: {text}"),
        callback_user_transcript=lambda text: print(f"User: {text}"),
    )
    conversation.start_session()
    stop = threading.Event()
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, lambda *_: stop.set())
    stop.wait(seconds)  # None: until Ctrl-C
    conversation.end_session()
    conversation_id = conversation.wait_for_session_end()
    print(f"conversation {conversation_id}; wrote {out}/replay.html")
    return conversation_id


if __name__ == "__main__":
    main()
