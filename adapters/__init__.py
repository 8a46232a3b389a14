"""echoagent's voice-agent adapters (part of the `echoagent` distribution).

One module per voice-agent protocol (`adapters.elevenlabs`, `adapters.openai_realtime`),
each a sans-I/O translator plus the shared websocket transport (`adapters.transport`), and
fake servers for tests (`adapters.testing`). Adapters emit `echoagent.events`.

Bridges for agents on the providers' official SDKs live beside them and import those SDKs,
so they are not imported here: `adapters.elevenlabs_sdk` (extra ``echoagent[elevenlabs]``)
and `adapters.openai_agents` (extra ``echoagent[openai-agents]``); see docs/integrations.md.

The pipeline integrations are imported by name too (their frameworks are optional
extras): `adapters.pipecat` (`EchoAvatarService`, ``echoagent[pipecat]``) and
`adapters.livekit` (`EchoAvatarSession`, `AvatarWorker`, ``echoagent[livekit]``).
"""

from __future__ import annotations

from adapters.elevenlabs import (
    ElevenLabsAgent,
    ElevenLabsConfig,
    ElevenLabsTranslator,
    get_signed_url,
)
from adapters.openai_realtime import (
    OpenAIRealtimeAgent,
    OpenAIRealtimeConfig,
    OpenAIRealtimeTranslator,
    create_client_secret,
    tools_from_registry,
)
from adapters.transport import ReconnectPolicy, TransportOptions

__all__ = [
    "ElevenLabsAgent",
    "ElevenLabsConfig",
    "ElevenLabsTranslator",
    "OpenAIRealtimeAgent",
    "OpenAIRealtimeConfig",
    "OpenAIRealtimeTranslator",
    "ReconnectPolicy",
    "TransportOptions",
    "create_client_secret",
    "get_signed_url",
    "tools_from_registry",
]
