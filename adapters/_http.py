"""The one HTTPS request the adapters make before a websocket opens (an ElevenLabs signed
URL, an OpenAI client secret), with the same error mapping as the transport."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import httpx

from echoagent.errors import AuthenticationError, ConnectionError_, RemoteProtocolError


async def fetch_json(
    method: str,
    url: str,
    *,
    provider: str,
    what: str,
    headers: Mapping[str, str],
    client: httpx.AsyncClient | None = None,
    timeout: float = 10.0,
    **request: Any,
) -> dict[str, Any]:
    """Send one request and return its JSON object. Raises AuthenticationError (401/403),
    ConnectionError_ (network, other statuses) or RemoteProtocolError (not a JSON object);
    never an httpx exception. ``what`` names the request in messages."""
    own = client is None
    http = client or httpx.AsyncClient(timeout=timeout)
    try:
        resp = await http.request(method, url, headers=dict(headers), **request)
    except httpx.HTTPError as exc:
        raise ConnectionError_(f"{what} request to {url} failed: {exc}") from exc
    finally:
        if own:
            await http.aclose()
    if resp.status_code in (401, 403):
        raise AuthenticationError(f"{provider} refused the API key (HTTP {resp.status_code})")
    if resp.status_code != 200:
        raise ConnectionError_(f"{what} request failed: HTTP {resp.status_code} {resp.text[:200]}")
    try:
        body = resp.json()
    except ValueError as exc:
        raise RemoteProtocolError(f"{what} response is not JSON") from exc
    if not isinstance(body, dict):
        raise RemoteProtocolError(f"{what} response is not a JSON object")
    return body
