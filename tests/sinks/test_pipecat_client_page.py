"""The Pipecat example's browser client against the example's real transport: Pipecat's
websocket server with the page serializer, `EchoAvatarService` (fake generator) fed TTS
frames; headless Chromium opens the page as the example serves it (the 3D avatar page's
scripts inlined, the default VRM), which gets the hello, the motion messages and the
audio, and draws the avatar."""

from __future__ import annotations

import asyncio
import importlib.util
import socket
import threading
import time
from pathlib import Path

import pytest

from echoagent.testing import FakeGenerator, tone

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def example():
    spec = importlib.util.spec_from_file_location("_example_pipecat_page", EXAMPLES / "pipecat_avatar.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.browser
def test_client_page_renders_the_bot_stream(browser):
    from pipecat.frames.frames import EndFrame, TTSAudioRawFrame, TTSStartedFrame, TTSStoppedFrame
    from pipecat.pipeline.pipeline import Pipeline
    from pipecat.pipeline.worker import PipelineParams, PipelineWorker
    from pipecat.transports.websocket.server import (
        SingleClientWebsocketServerParams,
        SingleClientWebsocketServerTransport,
    )
    from pipecat.workers.runner import WorkerRunner

    from adapters.pipecat import EchoAvatarService

    module = example()
    port = free_port()
    connected = threading.Event()
    done = threading.Event()

    async def bot() -> None:
        transport = SingleClientWebsocketServerTransport(
            SingleClientWebsocketServerParams(
                audio_in_enabled=True, audio_in_sample_rate=16_000, audio_out_enabled=True,
                audio_out_sample_rate=24_000, serializer=module.AvatarPageSerializer()),
            host="127.0.0.1", port=port)
        avatar = EchoAvatarService(FakeGenerator())
        worker = PipelineWorker(Pipeline([transport.input(), avatar, transport.output()]),
                                params=PipelineParams(audio_in_sample_rate=16_000,
                                                      audio_out_sample_rate=24_000),
                                cancel_on_idle_timeout=False)

        @transport.event_handler("on_client_connected")
        async def on_client_connected(_t, _c) -> None:
            await worker.queue_frame(avatar.hello_frame())
            connected.set()
            await asyncio.sleep(0.5)
            pcm = (tone(1.5, sample_rate=16_000) * 32767).astype("<i2").tobytes()
            await worker.queue_frame(TTSStartedFrame(context_id="r1"))
            for i in range(0, len(pcm), 640):
                await worker.queue_frame(TTSAudioRawFrame(audio=pcm[i:i + 640], sample_rate=16_000,
                                                          num_channels=1, context_id="r1"))
            await worker.queue_frame(TTSStoppedFrame(context_id="r1"))

        async def stop_later() -> None:
            while not done.is_set():
                await asyncio.sleep(0.05)
            await worker.queue_frame(EndFrame())

        runner = WorkerRunner(handle_sigint=False)  # not the main thread
        await runner.add_workers(worker)
        await asyncio.gather(runner.run(), stop_later())

    thread = threading.Thread(target=lambda: asyncio.run(bot()), daemon=True)
    thread.start()
    page = module.serve_client("127.0.0.1", free_port())
    try:
        time.sleep(1.0)  # the websocket server is up
        browser.goto(f"http://127.0.0.1:{page.server_address[1]}/?ws={port}")
        browser.evaluate('document.getElementById("talk").click()')
        assert connected.wait(10), "the page did not connect"
        browser.wait_ready("window.echoState()", timeout=60)  # the VRM is loaded
        browser.pump(2.5)
        state = browser.evaluate("window.echoState()")
        assert state["hello"] and state["packets"] >= 8 and state["drawn"] > 10
        assert state["audio"] >= 4  # the bot's speech reached the page as audio
        rows = browser.avatar_rows()
        assert sum(1 for n in rows if n > 5) > 100  # the avatar stands on the canvas
        assert browser.errors() == []
        assert not browser.evaluate("document.getElementById('log').textContent.includes('unsupported')")
    finally:
        done.set()
        thread.join(15)
        page.shutdown()
