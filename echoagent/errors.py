"""echoagent's exception tree.

    EchoAgentError
    ├── ConfigurationError        a missing key, a bad option: the user must fix something
    ├── ProtocolError
    │   ├── LocalProtocolError    we (the caller) tried something the protocol forbids
    │   └── RemoteProtocolError   the peer sent something malformed or unexpected
    ├── ConnectionError_          could not connect, or the connection dropped
    │   └── AuthenticationError   the peer refused our credentials
    ├── ToolError                 a tool call failed; `str(err)` goes back to the LLM
    ├── GeneratorError            the motion generator failed or is unavailable
    │   └── WeightsError          shipped weights are missing or corrupt
    └── AudioFormatError          audio in a format we cannot convert

Exceptions of websockets, httpx and the OS are wrapped at the boundary into these, with
the original kept as ``__cause__``.
"""

from __future__ import annotations


class EchoAgentError(Exception):
    """Base of every error echoagent raises on purpose."""


class ConfigurationError(EchoAgentError):
    """Something the user must fix: a missing API key, an invalid option, a bad file."""


class ProtocolError(EchoAgentError):
    """A wire-protocol violation."""


class LocalProtocolError(ProtocolError):
    """We tried to send something the protocol forbids."""


class RemoteProtocolError(ProtocolError):
    """The peer sent something malformed or unexpected."""


class ConnectionError_(EchoAgentError):  # noqa: N801 - avoid shadowing the builtin
    """Could not connect, or the connection dropped."""


class AuthenticationError(ConnectionError_):
    """The peer refused our credentials (HTTP 401/403, a wrong bearer token)."""


class ToolError(EchoAgentError):
    """A tool call failed. The message is written for the LLM that made the call."""


class GeneratorError(EchoAgentError):
    """The motion generator failed or is unavailable."""


class WeightsError(GeneratorError):
    """Shipped or user weights are missing, truncated or corrupt."""


class AudioFormatError(EchoAgentError):
    """Audio arrived in a format echoagent cannot convert."""


__all__ = [
    "AudioFormatError",
    "AuthenticationError",
    "ConfigurationError",
    "ConnectionError_",
    "EchoAgentError",
    "GeneratorError",
    "LocalProtocolError",
    "ProtocolError",
    "RemoteProtocolError",
    "ToolError",
    "WeightsError",
]
