"""Bandwidth of the avatar stream (docs/avatar-stream.md) for a simulated session.

    .venv/bin/python benchmarks/bench_avatar_stream.py [--generator local] [--script FILE]

Runs `echoagent simulate`'s demo (or a script) with the reference model, encodes every
packet, flush and hello in both encodings as the stream sinks send them, and prints bytes
per second of playout: raw, and after zlib (what websockets' permessage-deflate does, at
its default settings roughly). Sizes do not depend on the machine.
"""

from __future__ import annotations

import argparse
import zlib
from typing import Any

import anyio

import echoagent.sinks.recorder as recorder_module
from echoagent.avatar.stream import AvatarStreamSink
from echoagent.packets import Packet
from echoagent.sim import SimulationOptions, run_simulation


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--generator", default="local")
    ap.add_argument("--script", default=None)
    ap.add_argument("--out", default="/tmp/echoagent-bench-stream")
    args = ap.parse_args()
    sent: dict[str, list[str | bytes]] = {"json": [], "binary": []}

    def sender(kind: str) -> Any:
        async def send(message: str | bytes) -> None:
            sent[kind].append(message)

        return send

    sinks = [AvatarStreamSink(sender("json"), "json"), AvatarStreamSink(sender("binary"), "binary")]
    base = recorder_module.Recorder

    class Tee(base):  # type: ignore[misc, valid-type]
        async def on_packet(self, packet: Packet) -> None:
            await super().on_packet(packet)
            for s in sinks:
                await s.on_packet(packet)

        async def on_flush(self, from_seq: int) -> None:
            await super().on_flush(from_seq)
            for s in sinks:
                await s.on_flush(from_seq)

        async def close(self) -> None:
            await super().close()
            for s in sinks:
                await s.close()

    recorder_module.Recorder = Tee  # type: ignore[misc]
    result = anyio.run(lambda: run_simulation(SimulationOptions(
        script=args.script, generator=args.generator, out=args.out)))
    seconds = result.duration_s
    print(f"session: {seconds:.1f} s of playout, {result.steps} steps, generator {result.generator}")
    print("| encoding | messages | packet bytes (median) | bytes/s | kbit/s | zlib bytes/s | audio share |")
    print("|---|---|---|---|---|---|---|")
    audio_per_s = 24000 * 2
    for kind, messages in sent.items():
        raw = [m.encode() if isinstance(m, str) else m for m in messages]
        total = sum(len(m) for m in raw)
        packets = sorted(len(m) for m in raw[1:-1] if len(m) > 1000)
        deflated = sum(len(zlib.compress(m, 6)) for m in raw)
        audio = audio_per_s * (4 / 3 if kind == "json" else 1)
        print(f"| {kind} | {len(messages)} | {packets[len(packets) // 2]:,} | {total / seconds:,.0f} "
              f"| {total * 8 / seconds / 1000:,.0f} | {deflated / seconds:,.0f} "
              f"| {audio / (total / seconds):.0%} |")


if __name__ == "__main__":
    main()
