"""echoagent's voice-agent adapters (part of the `echoagent` distribution).

One module per voice-agent protocol (`adapters.elevenlabs`, `adapters.openai_realtime`),
each a sans-I/O translator plus the shared websocket transport (`adapters.transport`), and
fake servers for tests (`adapters.testing`). Adapters emit `echoagent.events`.
"""
