"""The Pipecat and LiveKit examples: they import, their own parts work offline (the
Pipecat page's serializer, the LiveKit dispatcher's input checks). The services they call
need the user's keys; the integrations themselves are tested in tests/adapters, the
Pipecat page in tests/sinks/test_pipecat_client_page.py."""

from __future__ import annotations

import importlib.util
import json
import threading
import urllib.error
import urllib.request
from pathlib import Path
from types import ModuleType

import pytest
from pipecat.frames.frames import (
    InputAudioRawFrame,
    OutputAudioRawFrame,
    OutputTransportMessageFrame,
    TextFrame,
)

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def load(relative: str) -> ModuleType:
    path = EXAMPLES / relative
    spec = importlib.util.spec_from_file_location(f"_example_{path.stem}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("name", ["pipecat_avatar.py", "livekit_avatar/agent.py",
                                  "livekit_avatar/worker.py", "livekit_avatar/dispatcher.py",
                                  "livekit_avatar/room_check.py"])
def test_examples_import_cleanly(name):
    module = load(name)
    assert callable(module.main) and module.__doc__


@pytest.mark.anyio
async def test_pipecat_page_serializer():
    serializer = load("pipecat_avatar.py").AvatarPageSerializer()
    message = {"type": "flush", "v": 1, "from_seq": 3}
    assert json.loads(await serializer.serialize(OutputTransportMessageFrame(message=message))) == message
    audio = b"\x01\x00\xff\x7f"
    assert await serializer.serialize(OutputAudioRawFrame(audio=audio, sample_rate=24_000,
                                                          num_channels=1)) == audio
    assert await serializer.serialize(TextFrame("not for the page")) is None
    mic = await serializer.deserialize(b"\x00\x01" * 160)
    assert isinstance(mic, InputAudioRawFrame) and mic.sample_rate == 16_000 and mic.num_frames == 160
    assert await serializer.deserialize("hello") is None
    assert await serializer.deserialize(b"\x00") is None  # half a sample


def test_livekit_dispatcher_checks_its_input():
    from http.server import ThreadingHTTPServer

    dispatcher = load("livekit_avatar/dispatcher.py")
    server = ThreadingHTTPServer(("127.0.0.1", 0), dispatcher.Launch)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    base = f"http://127.0.0.1:{server.server_address[1]}"
    try:
        for path, body, status in [("/launch", b"{}", 400), ("/launch", b"nope", 400),
                                   ("/other", b"{}", 404)]:
            request = urllib.request.Request(base + path, data=body, method="POST")
            with pytest.raises(urllib.error.HTTPError) as err:
                urllib.request.urlopen(request, timeout=5)
            assert err.value.code == status
        assert dispatcher.running == {}
    finally:
        server.shutdown()
        server.server_close()
