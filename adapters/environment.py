"""`agent_from_environment`: a real service's adapter, configured from environment
variables (what ``echoagent simulate --agent elevenlabs|openai`` uses)."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

from echoagent.errors import ConfigurationError

if TYPE_CHECKING:
    from adapters.elevenlabs import ElevenLabsAgent
    from adapters.openai_realtime import OpenAIRealtimeAgent
    from echoagent.tools import ToolRegistry

PROVIDERS = ("elevenlabs", "openai")


def agent_from_environment(provider: str, registry: ToolRegistry) -> ElevenLabsAgent | OpenAIRealtimeAgent:
    """The adapter of ``provider`` (keys and URLs from the environment as each adapter's
    config defines; a ConfigurationError naming a missing variable otherwise). It is not
    connected yet: call ``await agent.connect()``."""
    if provider == "elevenlabs":
        from adapters.elevenlabs import ElevenLabsAgent, ElevenLabsConfig

        return ElevenLabsAgent(ElevenLabsConfig(requires_auth=bool(os.environ.get("ELEVENLABS_API_KEY"))))
    if provider == "openai":
        from adapters.openai_realtime import (
            OpenAIRealtimeAgent,
            OpenAIRealtimeConfig,
            tools_from_registry,
        )

        return OpenAIRealtimeAgent(OpenAIRealtimeConfig(tools=tools_from_registry(registry)))
    raise ConfigurationError(f"unknown provider {provider!r}; known: {', '.join(PROVIDERS)}")


__all__ = ["PROVIDERS", "agent_from_environment"]
