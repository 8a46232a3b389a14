"""echoagent.tools: what the agent's LLM can make the avatar do.

    registry = default_registry()                   # built-ins + installed plugins
    ctx = ToolContext(avatar=session_avatar)        # anything implementing AvatarControl
    result = await dispatch(registry, ToolCall("c1", "send_action", {"action": "thinking"}),
                            context=ctx)
    result.ok, result.content                       # True, '{"status": "started", ...}'
    to_openai_realtime(registry)                    # the same tools in a provider's format

Pieces: `ToolSpec` (one neutral definition), `ToolRegistry` (explicit, no import-time
side effects), ``@tool`` (typed function -> spec), `ActionLibrary` (what ``send_action``
offers), `dispatch` (validate, run, never raise), the exporters, and plugins through the
``echoagent.plugins`` entry-point group.
"""

from __future__ import annotations

from echoagent.tools._actions import BUILTIN_EXEMPLAR_PREFIX, Action, ActionKind, ActionLibrary
from echoagent.tools._decorator import parse_docstring, tool
from echoagent.tools._dispatch import ErrorKind, ToolResult, dispatch, dispatch_sync
from echoagent.tools._errors import PluginWarning, ToolDefinitionError
from echoagent.tools._export import (
    EXPORT_FORMATS,
    elevenlabs_parameters,
    export_json,
    export_tools,
    to_anthropic,
    to_elevenlabs,
    to_mcp,
    to_openai_chat,
    to_openai_realtime,
    to_openai_responses,
)
from echoagent.tools._plugins import (
    ENTRY_POINT_GROUP,
    Plugin,
    PluginSource,
    Registrar,
    build_registry,
    builtin_registry,
    default_registry,
    discover,
    load_plugins,
)
from echoagent.tools._registry import ToolRegistry
from echoagent.tools._spec import ToolSpec
from echoagent.tools.builtin import BUILTIN_ACTIONS, builtin_actions, send_action_spec
from echoagent.tools.context import AvatarCall, AvatarControl, HeadlessAvatar, ToolContext

__all__ = [
    "BUILTIN_ACTIONS",
    "BUILTIN_EXEMPLAR_PREFIX",
    "ENTRY_POINT_GROUP",
    "EXPORT_FORMATS",
    "Action",
    "ActionKind",
    "ActionLibrary",
    "AvatarCall",
    "AvatarControl",
    "ErrorKind",
    "HeadlessAvatar",
    "Plugin",
    "PluginSource",
    "PluginWarning",
    "Registrar",
    "ToolContext",
    "ToolDefinitionError",
    "ToolRegistry",
    "ToolResult",
    "ToolSpec",
    "build_registry",
    "builtin_actions",
    "builtin_registry",
    "default_registry",
    "discover",
    "dispatch",
    "dispatch_sync",
    "elevenlabs_parameters",
    "export_json",
    "export_tools",
    "load_plugins",
    "parse_docstring",
    "send_action_spec",
    "to_anthropic",
    "to_elevenlabs",
    "to_mcp",
    "to_openai_chat",
    "to_openai_realtime",
    "to_openai_responses",
    "tool",
]
