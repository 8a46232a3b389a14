"""The one websocket connect of echoagent's clients (the adapters' transport and the
remote generator): the same options everywhere and every websockets / OS exception turned
into an ``echoagent.errors`` exception, with the original kept as ``__cause__``."""

from __future__ import annotations

import inspect
import ssl
from collections.abc import Mapping
from importlib.metadata import version
from typing import Any, Literal

import anyio
from websockets.asyncio.client import ClientConnection
from websockets.asyncio.client import connect as ws_connect
from websockets.exceptions import InvalidHandshake, InvalidStatus, InvalidURI, WebSocketException

from echoagent.errors import AuthenticationError, ConfigurationError, ConnectionError_

# ``proxy=`` exists from websockets 15 on; older releases hand unknown keywords to
# ``loop.create_connection`` and fail with a TypeError, and never read proxy variables.
SUPPORTS_PROXY = "proxy" in inspect.signature(ws_connect).parameters


def redact_url(url: str) -> str:
    """Hide query strings (signed URLs carry credentials) in messages and logs."""
    return url.split("?", 1)[0]


async def open_websocket(
    url: str,
    *,
    headers: Mapping[str, str] | None = None,
    open_timeout: float = 10.0,
    ping_interval: float | None = 20.0,
    ping_timeout: float | None = 20.0,
    close_timeout: float = 5.0,
    max_size: int | None = None,
    proxy: str | Literal[True] | None = None,
    ssl_context: ssl.SSLContext | None = None,
    peer: str = "",
    auth_hint: str = "",
) -> ClientConnection:
    """Open one websocket. ``peer`` names the other side in messages ("motion server");
    ``auth_hint`` is added to the message of a refused handshake (HTTP 401/403). Raises
    AuthenticationError, ConnectionError_ or ConfigurationError; never a websockets error."""
    where = f"{peer} {redact_url(url)}".strip()
    extra: dict[str, Any] = {}
    if SUPPORTS_PROXY:
        extra["proxy"] = proxy  # None must be explicit: websockets 15 defaults to True
    elif proxy is not None:
        raise ConfigurationError(
            f"a websocket proxy needs websockets >= 15 (installed: {version('websockets')})")
    if ssl_context is not None and url.startswith("wss://"):
        extra["ssl"] = ssl_context
    try:
        with anyio.fail_after(open_timeout + 1.0):
            return await ws_connect(
                url,
                additional_headers=dict(headers or {}),
                compression=None,  # PCM and motion frames do not compress; the SDKs agree
                max_size=max_size,
                open_timeout=open_timeout,
                ping_interval=ping_interval,
                ping_timeout=ping_timeout,
                close_timeout=close_timeout,
                user_agent_header="echoagent",
                **extra,
            )
    except InvalidStatus as exc:
        status = exc.response.status_code
        if status in (401, 403):
            hint = f": {auth_hint}" if auth_hint else ""
            raise AuthenticationError(f"{where} refused the credentials (HTTP {status}){hint}") from exc
        raise ConnectionError_(f"{where} rejected the websocket (HTTP {status})") from exc
    except InvalidURI as exc:
        raise ConfigurationError(f"invalid websocket URL {redact_url(url)!r}") from exc
    except (InvalidHandshake, WebSocketException) as exc:
        raise ConnectionError_(f"websocket handshake with {where} failed: {exc}") from exc
    except (OSError, TimeoutError) as exc:
        raise ConnectionError_(f"could not connect to {where}: {exc}") from exc


__all__ = ["SUPPORTS_PROXY", "open_websocket", "redact_url"]
