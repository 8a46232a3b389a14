"""A Pipecat voice bot with an echoagent avatar, and a browser page that renders it.

    pip install 'echoagent[pipecat]'
    OPENAI_API_KEY=... python examples/pipecat_avatar.py
    # then open http://127.0.0.1:8766/ in a browser and press "Talk"

The pipeline is Pipecat's usual cascade (OpenAI STT, LLM and TTS here; swap in any
services) with `EchoAvatarService` between TTS and the output transport. The transport is
Pipecat's websocket server with a small serializer of our own: the bot's audio goes to the
page as binary frames (16-bit PCM, 24 kHz), the avatar's motion messages as JSON text
(the renderer stream, docs/avatar-stream.md), the microphone comes back as binary 16 kHz
PCM. The LLM can call the avatar's tools (``send_action``, ``play_music``, ``stop_music``).
The page (``pipecat_avatar_client.html``) renders the motion on echoagent's 3D avatar page
(three.js + three-vrm, the default VRM); this script serves it with the scripts inlined.

Options: ``--host``/``--port`` for the websocket (default 127.0.0.1:8765), ``--page-port``
for the page (8766), ``--record DIR`` to also record the session (``replay.html``,
``motion.bvh``, ...). Both servers listen on loopback unless you say otherwise.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

from pipecat.frames.frames import (
    Frame,
    InputAudioRawFrame,
    OutputAudioRawFrame,
    OutputTransportMessageFrame,
    OutputTransportMessageUrgentFrame,
)
from pipecat.serializers.base_serializer import FrameSerializer

from adapters.pipecat import EchoAvatarService

MIC_RATE = 16_000  # what the page sends
OUT_RATE = 24_000  # what the page plays (the avatar's own rate: no resampling)
INSTRUCTIONS = (
    "You are a friendly presenter with a 3D body. Keep answers short. Use send_action to "
    "gesture when it fits (wave hello with raise_up_both_hands, think with thinking), and "
    "play_music / stop_music when asked for music."
)


class AvatarPageSerializer(FrameSerializer):  # type: ignore[misc]
    """The page's wire format: binary = PCM16 mono audio (bot -> page at 24 kHz, page ->
    bot at 16 kHz), text = one JSON renderer-stream message."""

    async def serialize(self, frame: Frame) -> str | bytes | None:
        if isinstance(frame, (OutputTransportMessageFrame, OutputTransportMessageUrgentFrame)):
            return json.dumps(frame.message, separators=(",", ":"))
        if isinstance(frame, OutputAudioRawFrame):
            return bytes(frame.audio)
        return None

    async def deserialize(self, data: str | bytes) -> Frame | None:
        if isinstance(data, bytes) and len(data) % 2 == 0:
            return InputAudioRawFrame(audio=data, sample_rate=MIC_RATE, num_channels=1)
        return None  # the page sends nothing else


def client_page() -> bytes:
    """The browser client with echoagent's 3D renderer scripts inlined."""
    from echoagent.sinks.replay import three_d_scripts

    page = Path(__file__).with_name("pipecat_avatar_client.html").read_text(encoding="utf-8")
    return three_d_scripts(page).encode("utf-8")


def serve_client(host: str = "127.0.0.1", port: int = 8766) -> ThreadingHTTPServer:
    """Serve the page at ``/`` and the default avatar at ``/default.vrm`` (in a thread;
    ``server.shutdown()`` stops it)."""
    from echoagent.sinks.replay import default_avatar_bytes

    files = {"/": (client_page(), "text/html; charset=utf-8"),
             "/default.vrm": (default_avatar_bytes(), "model/gltf-binary"),
             "/favicon.ico": (b"", "image/x-icon")}

    class Page(BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 (http.server's name)
            body, kind = files.get(self.path.split("?")[0], (b"", ""))
            if not kind:
                self.send_error(404)
                return
            self.send_response(200)
            self.send_header("Content-Type", kind)
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args: Any) -> None:
            pass

    server = ThreadingHTTPServer((host, port), Page)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def build_pipeline(transport: Any, stt: Any, llm: Any, tts: Any, avatar: EchoAvatarService,
                   vad: Any = None) -> Any:
    """The bot: mic -> STT -> LLM (with the avatar's tools) -> TTS -> avatar -> speaker."""
    from pipecat.pipeline.pipeline import Pipeline
    from pipecat.processors.aggregators.llm_context import LLMContext
    from pipecat.processors.aggregators.llm_response_universal import (
        LLMContextAggregatorPair,
        LLMUserAggregatorParams,
    )

    avatar.register_tools(llm)
    context = LLMContext(messages=[{"role": "system", "content": INSTRUCTIONS}],
                         tools=avatar.tools_schema())
    aggregators = LLMContextAggregatorPair(
        context, user_params=LLMUserAggregatorParams(vad_analyzer=vad))
    return Pipeline([transport.input(), stt, aggregators.user(), llm, tts, avatar,
                     transport.output(), aggregators.assistant()])


async def run(host: str, port: int, page_port: int, record: str | None) -> None:
    from pipecat.audio.vad.silero import SileroVADAnalyzer
    from pipecat.pipeline.worker import PipelineParams, PipelineWorker
    from pipecat.services.openai.llm import OpenAILLMService
    from pipecat.services.openai.stt import OpenAISTTService
    from pipecat.services.openai.tts import OpenAITTSService
    from pipecat.transports.websocket.server import (
        SingleClientWebsocketServerParams,
        SingleClientWebsocketServerTransport,
    )
    from pipecat.workers.runner import WorkerRunner

    key = os.environ["OPENAI_API_KEY"]
    transport = SingleClientWebsocketServerTransport(
        SingleClientWebsocketServerParams(
            audio_in_enabled=True, audio_in_sample_rate=MIC_RATE,
            audio_out_enabled=True, audio_out_sample_rate=OUT_RATE,
            serializer=AvatarPageSerializer()),
        host=host, port=port)
    sinks = []
    if record:
        from echoagent.sinks.recorder import Recorder

        sinks.append(Recorder(record))
    avatar = EchoAvatarService(sinks=sinks)
    pipeline = build_pipeline(transport, OpenAISTTService(api_key=key),
                              OpenAILLMService(api_key=key), OpenAITTSService(api_key=key),
                              avatar, vad=SileroVADAnalyzer())
    worker = PipelineWorker(pipeline, params=PipelineParams(audio_in_sample_rate=MIC_RATE,
                                                            audio_out_sample_rate=OUT_RATE))

    @transport.event_handler("on_client_connected")
    async def on_client_connected(_transport: Any, _client: Any) -> None:
        await worker.queue_frame(avatar.hello_frame())  # the page needs the skeleton first

    page = serve_client(host, page_port)
    print(f"bot on ws://{host}:{port}; open http://{host}:{page_port}/?ws={port}")
    runner = WorkerRunner()
    await runner.add_workers(worker)
    try:
        await runner.run()
    finally:
        page.shutdown()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=8765)
    ap.add_argument("--page-port", type=int, default=8766)
    ap.add_argument("--record", default=None)
    args = ap.parse_args()
    asyncio.run(run(args.host, args.port, args.page_port, args.record))


if __name__ == "__main__":
    main()
