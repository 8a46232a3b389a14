import pytest


@pytest.fixture
def anyio_backend() -> str:
    # websockets' asyncio implementation needs anyio's asyncio backend.
    return "asyncio"
