"""One reconnect policy and one retry loop for every connection echoagent keeps open.

The voice-agent transport (``adapters.transport``), the session's fresh-adapter reconnect
and the remote generator all come back after a drop the same way: wait, try, give up after
a bounded number of attempts, never retry a refusal that will not change (bad credentials,
bad configuration). Each passes its own ``attempt`` coroutine and the errors worth retrying.
"""

from __future__ import annotations

import logging
import random
from collections.abc import Awaitable, Callable, Iterator
from dataclasses import dataclass
from typing import TypeVar

import anyio

from echoagent.errors import AuthenticationError, ConfigurationError, ConnectionError_

log = logging.getLogger(__name__)

T = TypeVar("T")


@dataclass(frozen=True, slots=True)
class ReconnectPolicy:
    """Exponential backoff, with full jitter by default: attempt n waits a random time in
    ``[0, min(max_delay, initial_delay * factor**n)]``, at least ``min_delay``.
    ``first_at_once`` makes the first attempt without waiting (a socket that just dropped is
    often back at once); later attempts wait as above."""

    max_attempts: int = 5
    initial_delay: float = 0.5
    factor: float = 2.0
    max_delay: float = 10.0
    min_delay: float = 0.05
    jitter: bool = True
    first_at_once: bool = False

    def delays(self, rng: random.Random | None = None) -> Iterator[float]:
        rng = rng or random.Random()
        for attempt in range(self.max_attempts):
            if attempt == 0 and self.first_at_once:
                yield 0.0
                continue
            n = attempt - 1 if self.first_at_once else attempt
            cap = min(self.max_delay, self.initial_delay * self.factor**n)
            delay = rng.uniform(0.0, cap) if self.jitter else cap
            yield max(self.min_delay, delay)

    @classmethod
    def doubling(cls, attempts: int, first_delay: float, max_delay: float = 30.0,
                 *, first_at_once: bool = False) -> ReconnectPolicy:
        """Plain doubling without jitter (deterministic waits: tests, a single client)."""
        return cls(max_attempts=attempts, initial_delay=first_delay, max_delay=max_delay,
                   min_delay=0.0, jitter=False, first_at_once=first_at_once)


async def retry(
    policy: ReconnectPolicy,
    attempt: Callable[[], Awaitable[T]],
    *,
    retry_on: tuple[type[BaseException], ...],
    what: str,
    never_retry: tuple[type[BaseException], ...] = (AuthenticationError, ConfigurationError),
    cancelled: Callable[[], bool] = lambda: False,
) -> tuple[T, int]:
    """Run ``attempt`` until it succeeds, waiting before each try as ``policy`` says.

    Returns ``(result, attempt number)``. Errors outside ``retry_on``, and those in
    ``never_retry`` (refused credentials or configuration: trying again cannot help),
    propagate at once; when every attempt failed, or
    ``cancelled()`` turns true between attempts, raises `ConnectionError_` with the last
    error as its cause."""
    last: BaseException | None = None
    for number, delay in enumerate(policy.delays(), start=1):
        if delay > 0:
            await anyio.sleep(delay)
        if cancelled():
            raise ConnectionError_(f"{what}: stopped while reconnecting") from last
        try:
            return await attempt(), number
        except never_retry:
            raise
        except retry_on as err:
            log.info("%s: reconnect attempt %d failed: %s", what, number, err)
            last = err
    raise ConnectionError_(
        f"{what}: gave up reconnecting after {policy.max_attempts} attempts: {last}"
    ) from last


__all__ = ["ReconnectPolicy", "retry"]
