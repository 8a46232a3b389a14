"""Who may open a websocket: origin checks and bearer tokens, for every endpoint a browser
can reach (the live viewer, ``echoagent serve --viewer``, the motion server).

A web page the user has open can open a websocket to any address, loopback included; the
browser then sends the page's ``Origin``. So each endpoint refuses a handshake whose
``Origin`` is neither its own page nor in its allow list (HTTP 403 with the reason), and a
non-browser client (no ``Origin`` header) goes on under the token rules. "Its own page" is
``scheme://Host`` of the request, where the ``Host`` header must also name this server (a
loopback name for a loopback bind): a DNS-rebinding page, whose Host is its own domain,
is refused too.

Tokens are compared in constant time. A browser page cannot set an ``Authorization``
header on a websocket, so the viewer also accepts its token from an HttpOnly, SameSite
cookie (set when the page is opened with ``?token=...``) or from the ``token`` query
parameter.
"""

from __future__ import annotations

import hmac
import ipaddress
from collections.abc import Iterable
from dataclasses import dataclass, field
from http import HTTPStatus
from http.cookies import CookieError, SimpleCookie
from urllib.parse import parse_qs, urlsplit

from websockets.asyncio.server import ServerConnection
from websockets.datastructures import MultipleValuesError
from websockets.http11 import Request, Response

TOKEN_COOKIE = "echoagent_token"
_LOOPBACK_NAMES = ("localhost", "localhost.localdomain")


def is_loopback(host: str) -> bool:
    host = host.strip("[]")
    if host in _LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def normalize_origin(origin: str) -> str:
    """``scheme://host[:port]``, lower case, default ports dropped (as browsers send it)."""
    parts = urlsplit(origin.strip())
    if not parts.scheme or not parts.hostname:
        raise ValueError(f"not an origin: {origin!r} (expected scheme://host[:port])")
    host = parts.hostname.lower()
    host = f"[{host}]" if ":" in host else host
    port = parts.port
    default = {"http": 80, "https": 443, "ws": 80, "wss": 443}.get(parts.scheme.lower())
    return f"{parts.scheme.lower()}://{host}" + (f":{port}" if port and port != default else "")


def _host_name(host_header: str) -> str:
    """The host part of a ``Host`` header (``[::1]:8780`` -> ``::1``)."""
    h = host_header.strip().lower()
    if h.startswith("["):
        return h[1 : h.find("]")] if "]" in h else h
    return h.rsplit(":", 1)[0] if h.count(":") == 1 else h


def _header(request: Request, name: str) -> str | None:
    """A header's one value (None if absent); a repeated one is an error (`refuse`)."""
    try:
        return request.headers.get(name)
    except MultipleValuesError:
        raise ValueError(f"the {name} header appears more than once") from None


def constant_time_equal(given: str, expected: str) -> bool:
    return hmac.compare_digest(given.encode(), expected.encode())


@dataclass
class HandshakePolicy:
    """The origin and token rules of one endpoint.

    bind_host:     the address the endpoint listens on (loopback: only loopback Host names).
    serves_page:   True for the viewer (its own page may connect), False for the motion
                   server (no page of its own: any browser origin must be allowed explicitly).
    allow_origins: further origins allowed (``--allow-origin``), e.g. the web app that
                   embeds the viewer; ``*`` allows any (not recommended).
    token:         if set, every handshake must carry it.
    """

    bind_host: str
    serves_page: bool
    allow_origins: Iterable[str] = ()
    token: str | None = None
    allowed: frozenset[str] = field(init=False)
    any_origin: bool = field(init=False)

    def __post_init__(self) -> None:
        origins = [o for o in self.allow_origins if o]
        self.any_origin = "*" in origins
        self.allowed = frozenset(normalize_origin(o) for o in origins if o != "*")
        self.token = self.token or None

    # -- pieces ----------------------------------------------------------------------
    def host_is_ours(self, request: Request) -> bool:
        """The ``Host`` header names this server (DNS rebinding defence on loopback)."""
        host = _header(request, "Host")
        if host is None:
            return False
        if not is_loopback(self.bind_host):
            return True  # beyond loopback the token is the defence; names vary (proxies)
        return is_loopback(_host_name(host))

    def own_origins(self, request: Request) -> set[str]:
        host = (_header(request, "Host") or "")
        return {normalize_origin(f"{scheme}://{host}") for scheme in ("http", "https")} if host else set()

    def is_own_page(self, request: Request) -> bool:
        """The request comes from this endpoint's own page."""
        try:
            origin = _header(request, "Origin")
            if not self.serves_page or origin is None or not self.host_is_ours(request):
                return False
            return normalize_origin(origin) in self.own_origins(request)
        except ValueError:
            return False

    def origin_refusal(self, request: Request) -> str | None:
        """Why this handshake's ``Origin`` is refused, or None when it is acceptable."""
        origin = _header(request, "Origin")
        if origin is None:
            return None  # not a browser: the token rules decide
        if self.any_origin or self.is_own_page(request):
            return None
        try:
            if normalize_origin(origin) in self.allowed:
                return None
        except ValueError:
            return f"malformed Origin header {origin!r}"
        where = "this viewer's own page" if self.serves_page else "no web page by default"
        return (f"origin {origin} is not allowed ({where}; allow it with --allow-origin "
                f"{origin})")

    def given_token(self, request: Request) -> str | None:
        """The token a request carries: ``Authorization: Bearer``, the viewer cookie, or
        the ``token`` query parameter."""
        header = _header(request, "Authorization")
        if header:
            scheme, _, value = header.partition(" ")
            return value.strip() if scheme.lower() == "bearer" else ""
        cookie = _header(request, "Cookie")
        if cookie:
            try:
                jar = SimpleCookie(cookie)
            except CookieError:
                jar = SimpleCookie()
            if TOKEN_COOKIE in jar:
                return jar[TOKEN_COOKIE].value
        query = parse_qs(urlsplit(request.path).query).get("token")
        return query[0] if query else None

    def token_ok(self, request: Request) -> bool:
        if self.token is None:
            return True
        given = self.given_token(request)
        return given is not None and constant_time_equal(given, self.token)

    # -- the websockets hook ---------------------------------------------------------
    def refuse(self, connection: ServerConnection, request: Request) -> Response | None:
        """A 403/401 response for a handshake that breaks the rules, else None."""
        try:
            reason = self.origin_refusal(request)
            if reason is None and _header(request, "Origin") is not None \
                    and not self.host_is_ours(request):
                reason = f"Host {_header(request, 'Host')!r} does not name this server"
            given = self.given_token(request)
            token_ok = self.token_ok(request)
        except ValueError as err:  # a repeated header is ambiguous: refused
            reason, given, token_ok = str(err), None, False
        if reason is not None:
            return connection.respond(HTTPStatus.FORBIDDEN, f"forbidden: {reason}\n")
        if not token_ok:
            status = HTTPStatus.FORBIDDEN if given else HTTPStatus.UNAUTHORIZED
            response = connection.respond(status, "a valid bearer token is required\n")
            response.headers["WWW-Authenticate"] = 'Bearer realm="echoagent"'
            return response
        return None


__all__ = ["TOKEN_COOKIE", "HandshakePolicy", "constant_time_equal", "is_loopback",
           "normalize_origin"]
