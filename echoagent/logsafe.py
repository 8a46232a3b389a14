"""Keep credentials out of log output that echoagent does not write itself.

With DEBUG logging on, the ``websockets`` library logs every handshake header and the
request path: a motion-server token (``Authorization: Bearer ...``), an API key header,
a viewer cookie and a signed URL's query string would all land in the log. `install`
(run when echoagent is imported) adds a filter to the ``websockets.client`` and
``websockets.server`` loggers that rewrites those values to ``[redacted]`` before any
handler sees them. The rest of each record is left as it is.
"""

from __future__ import annotations

import logging

SECRET_HEADERS = frozenset({
    "authorization", "proxy-authorization", "cookie", "set-cookie", "xi-api-key", "api-key",
    "openai-api-key", "x-api-key",
})
REDACTED = "[redacted]"
_LOGGERS = ("websockets.client", "websockets.server")


def redact_query(target: object) -> object:
    """A request path or URL without its query string (which may carry credentials)."""
    text = str(target)
    return text.split("?", 1)[0] + f"?{REDACTED}" if "?" in text else target


class RedactSecrets(logging.Filter):
    """Rewrites the header values and request paths of websockets' handshake records."""

    def filter(self, record: logging.LogRecord) -> bool:
        args = record.args
        if not isinstance(args, tuple) or not args:
            return True
        msg = str(record.msg)
        if msg in ("> %s: %s", "< %s: %s") and len(args) == 2:
            if str(args[0]).lower() in SECRET_HEADERS:
                record.args = (args[0], REDACTED)
        elif msg.startswith(("> GET %s", "< %s %s %s")):
            record.args = tuple(redact_query(a) if "?" in str(a) else a for a in args)
        return True


_FILTER = RedactSecrets()


def install() -> None:
    """Attach the filter (once) to the websockets loggers."""
    for name in _LOGGERS:
        logger = logging.getLogger(name)
        if not any(isinstance(f, RedactSecrets) for f in logger.filters):
            logger.addFilter(_FILTER)


__all__ = ["REDACTED", "SECRET_HEADERS", "RedactSecrets", "install", "redact_query"]
