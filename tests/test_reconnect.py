"""The one reconnect loop the transport, the session and the remote generator share."""

from __future__ import annotations

import anyio
import pytest

from echoagent.errors import AuthenticationError, ConnectionError_
from echoagent.reconnect import ReconnectPolicy, retry


def test_doubling_policy_waits_double_each_time_and_can_try_at_once() -> None:
    assert list(ReconnectPolicy.doubling(4, 0.1).delays()) == pytest.approx([0.1, 0.2, 0.4, 0.8])
    at_once = ReconnectPolicy.doubling(4, 0.1, max_delay=0.3, first_at_once=True)
    assert list(at_once.delays()) == pytest.approx([0.0, 0.1, 0.2, 0.3])


def test_retry_returns_the_attempt_that_worked() -> None:
    calls: list[int] = []

    async def flaky() -> str:
        calls.append(1)
        if len(calls) < 3:
            raise ConnectionError_("down")
        return "up"

    result = anyio.run(lambda: retry(ReconnectPolicy.doubling(5, 0.0), flaky,
                                     retry_on=(ConnectionError_,), what="test"))
    assert result == ("up", 3) and len(calls) == 3


def test_retry_gives_up_with_the_last_error_as_cause() -> None:
    async def down() -> None:
        raise OSError("connection refused")

    with pytest.raises(ConnectionError_, match="gave up reconnecting after 2 attempts") as info:
        anyio.run(lambda: retry(ReconnectPolicy.doubling(2, 0.0), down,
                                retry_on=(OSError,), what="test"))
    assert isinstance(info.value.__cause__, OSError)


def test_refused_credentials_are_not_retried() -> None:
    calls: list[int] = []

    async def refused() -> None:
        calls.append(1)
        raise AuthenticationError("HTTP 401")

    with pytest.raises(AuthenticationError):
        anyio.run(lambda: retry(ReconnectPolicy.doubling(5, 0.0), refused,
                                retry_on=(ConnectionError_,), what="test"))
    assert calls == [1]


def test_a_closed_owner_stops_the_loop_between_attempts() -> None:
    calls: list[int] = []

    async def down() -> None:
        calls.append(1)
        raise ConnectionError_("down")

    with pytest.raises(ConnectionError_, match="stopped while reconnecting"):
        anyio.run(lambda: retry(ReconnectPolicy.doubling(5, 0.0), down, retry_on=(ConnectionError_,),
                                what="test", cancelled=lambda: len(calls) >= 2))
    assert calls == [1, 1]
