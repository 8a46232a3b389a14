"""Errors and warnings of the tool layer (tool *call* failures are `echoagent.errors.ToolError`)."""

from __future__ import annotations

from echoagent.errors import ConfigurationError


class ToolDefinitionError(ConfigurationError):
    """A tool or an action is malformed, or clashes with one already registered."""


class PluginWarning(UserWarning):
    """A plugin could not be loaded, fully or in part; everything else still loaded."""
