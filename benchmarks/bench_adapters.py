"""Adapter benchmarks: translator throughput and the latency the adapter adds on loopback.

    .venv/bin/python benchmarks/bench_adapters.py [--frames 2000] [--latency-frames 300]

1. Translator throughput: audio-delta frames of 20-250 ms through `receive()` (JSON parse,
   base64, PCM decode, resampling to 24 kHz when needed), in events per second and in
   seconds of audio per second of CPU.
2. Latency on loopback: a websocket server sends audio frames (one every 2 ms) stamped
   with ``perf_counter()``; we measure send -> event out of ``async for event in agent``
   and, as the baseline, send -> ``recv()`` of a bare websockets client on the same server.
   The difference is what the adapter (transport + translator + iterator) adds.
"""

from __future__ import annotations

import argparse
import base64
import json
import statistics
import time
from collections.abc import Callable
from typing import Any

import anyio
import numpy as np
import websockets
from websockets.asyncio.server import ServerConnection, serve

from adapters.elevenlabs import ElevenLabsAgent, ElevenLabsConfig, ElevenLabsTranslator
from adapters.openai_realtime import (
    OpenAIRealtimeAgent,
    OpenAIRealtimeConfig,
    OpenAIRealtimeTranslator,
)
from echoagent.events import AgentAudio


def _pcm_b64(ms: float, rate: int) -> str:
    n = int(rate * ms / 1000)
    x = (np.sin(np.arange(n) * 0.05) * 8000).astype("<i2")
    return base64.b64encode(x.tobytes()).decode()


def _el_frames(ms: float, rate: int, n: int) -> list[str]:
    b64 = _pcm_b64(ms, rate)
    return [
        json.dumps({"type": "audio", "audio_event": {"audio_base_64": b64, "event_id": 1}})
        for _ in range(n)
    ]


def _oa_frames(ms: float, n: int) -> list[str]:
    b64 = _pcm_b64(ms, 24_000)
    return [
        json.dumps(
            {
                "type": "response.output_audio.delta",
                "event_id": f"e{i}",
                "response_id": "r",
                "item_id": "i",
                "output_index": 0,
                "content_index": 0,
                "delta": b64,
            }
        )
        for i in range(n)
    ]


def bench_translators(frames: int) -> list[dict[str, Any]]:
    rows = []
    for ms in (20, 50, 100, 250):
        n = max(50, int(frames * 20 / ms))
        cases: list[tuple[str, Callable[[], Any], list[str]]] = []
        for fmt, rate in (("pcm_16000", 16_000), ("pcm_24000", 24_000)):

            def make_el(fmt: str = fmt) -> Any:
                tr = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a"))
                tr.start()
                meta = {
                    "conversation_id": "c",
                    "agent_output_audio_format": fmt,
                    "user_input_audio_format": "pcm_16000",
                }
                tr.receive(
                    json.dumps(
                        {
                            "type": "conversation_initiation_metadata",
                            "conversation_initiation_metadata_event": meta,
                        }
                    )
                )
                return tr

            cases.append((f"ElevenLabs {fmt}", make_el, _el_frames(ms, rate, n)))

        def make_oa() -> Any:
            tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
            tr.start()
            return tr

        cases.append(("OpenAI pcm 24k", make_oa, _oa_frames(ms, n)))
        for name, make, data in cases:
            tr = make()
            t0 = time.perf_counter()
            events = 0
            for f in data:
                events += len(tr.receive(f))
            dt = time.perf_counter() - t0
            rows.append(
                {
                    "translator": name,
                    "chunk_ms": ms,
                    "frames": n,
                    "events_per_s": events / dt,
                    "us_per_frame": dt / n * 1e6,
                    "audio_x_realtime": n * ms / 1000 / dt,
                }
            )
    return rows


async def _latency_server(
    provider: str, n: int, stamps: dict[str, float]
) -> tuple[Any, Callable[[ServerConnection], Any]]:
    b64 = _pcm_b64(20, 24_000)

    async def handler(ws: ServerConnection) -> None:
        first = await ws.recv()  # initiation / session.update
        if provider == "elevenlabs":
            meta = {
                "conversation_id": "c",
                "agent_output_audio_format": "pcm_24000",
                "user_input_audio_format": "pcm_16000",
            }
            await ws.send(
                json.dumps(
                    {
                        "type": "conversation_initiation_metadata",
                        "conversation_initiation_metadata_event": meta,
                    }
                )
            )
        elif provider == "openai":
            await ws.send(json.dumps({"type": "session.created", "session": {"id": "s"}}))
        del first
        await anyio.sleep(0.05)
        for i in range(1, n + 1):
            if provider == "openai":
                frame = json.dumps(
                    {
                        "type": "response.output_audio.delta",
                        "event_id": f"e{i}",
                        "response_id": "r",
                        "item_id": "i",
                        "delta": b64,
                    }
                )
            else:
                frame = json.dumps(
                    {"type": "audio", "audio_event": {"audio_base_64": b64, "event_id": i}}
                )
            stamps[str(i) if provider != "openai" else f"e{i}"] = time.perf_counter()
            await ws.send(frame)
            await anyio.sleep(0.002)
        await ws.close()

    return None, handler


async def bench_latency(n: int) -> list[dict[str, Any]]:
    rows = []
    for provider in ("baseline", "elevenlabs", "openai"):
        stamps: dict[str, float] = {}
        lat: list[float] = []
        _, handler = await _latency_server(provider, n, stamps)
        async with serve(handler, "127.0.0.1", 0, compression=None) as server:
            port = server.sockets[0].getsockname()[1]
            base = f"http://127.0.0.1:{port}"
            if provider == "baseline":
                async with websockets.connect(
                    f"ws://127.0.0.1:{port}/", compression=None, max_size=16 * 2**20
                ) as ws:
                    await ws.send("{}")
                    async for raw in ws:
                        t = time.perf_counter()
                        msg = json.loads(raw)
                        if msg.get("type") == "audio":
                            lat.append(t - stamps[str(msg["audio_event"]["event_id"])])
            else:
                agent: Any
                if provider == "elevenlabs":
                    agent = ElevenLabsAgent(ElevenLabsConfig(agent_id="a", base_url=base))
                else:
                    agent = OpenAIRealtimeAgent(
                        OpenAIRealtimeConfig(api_key="k", base_url=base + "/v1")
                    )
                async with agent:
                    async for ev in agent:
                        if isinstance(ev, AgentAudio) and ev.event_id is not None:
                            lat.append(time.perf_counter() - stamps[str(ev.event_id)])
                        if ev.type == "disconnected":
                            break
        lat_ms = sorted(x * 1000 for x in lat)
        rows.append(
            {
                "path": provider,
                "frames": len(lat_ms),
                "median_ms": statistics.median(lat_ms),
                "p95_ms": lat_ms[int(0.95 * (len(lat_ms) - 1))],
                "max_ms": lat_ms[-1],
            }
        )
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument(
        "--frames",
        type=int,
        default=2000,
        help="frames per case at 20 ms (scaled for longer chunks)",
    )
    ap.add_argument("--latency-frames", type=int, default=300)
    args = ap.parse_args()
    print("| translator | chunk | frames | events/s | µs/frame | audio × real time |")
    print("|---|---|---|---|---|---|")
    for r in bench_translators(args.frames):
        print(
            f"| {r['translator']} | {r['chunk_ms']} ms | {r['frames']} | {r['events_per_s']:,.0f} | {r['us_per_frame']:.1f} | {r['audio_x_realtime']:,.0f}× |"
        )
    print()
    print("| path (loopback, 20 ms frames) | frames | median | p95 | max |")
    print("|---|---|---|---|---|")
    rows = anyio.run(bench_latency, args.latency_frames)
    for r in rows:
        print(
            f"| {r['path']} | {r['frames']} | {r['median_ms']:.3f} ms | {r['p95_ms']:.3f} ms | {r['max_ms']:.3f} ms |"
        )


if __name__ == "__main__":
    main()
