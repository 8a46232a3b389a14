"""Speed and size of the recording exports (docs/avatar.md) on the built-in demo.

    .venv/bin/python benchmarks/bench_export.py [--generator fake|local] [--repeat 3]

Records `echoagent simulate`'s demo (43.7 s of playout; the fake generator by default: the
exports' cost depends on the number of frames, not on what the motion looks like), then
times reading the recording and building each export in-process (median of --repeat runs,
no Python start-up), and prints the file sizes.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from pathlib import Path

import anyio

from echoagent.avatar.export import glb_bytes, load_recording, vrma_bytes
from echoagent.sim import SimulationOptions, run_simulation


def _median_seconds(fn: Callable[[], object], repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--generator", default="fake")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default="/tmp/echoagent-bench-export")
    args = ap.parse_args()
    options = SimulationOptions(generator=args.generator, realtime=False, out=args.out)
    anyio.run(lambda: run_simulation(options))
    out = Path(args.out)
    t_load, rec = _median_seconds(lambda: load_recording(out), args.repeat)
    assert rec is not None
    recording = load_recording(out)
    print(f"recording: {recording.num_frames} frames at 30 fps "
          f"({recording.num_frames / 30:.1f} s), generator {args.generator}")
    print(f"{'step':28s} {'median s':>9s} {'MB':>7s}")
    print(f"{'load_recording':28s} {t_load:9.3f} {'':>7s}")
    for name, fn in [("vrma (arkit expressions)", lambda: vrma_bytes(recording, "arkit")),
                     ("vrma (preset expressions)", lambda: vrma_bytes(recording, "presets")),
                     ("glb (default avatar)", lambda: glb_bytes(recording))]:
        seconds, data = _median_seconds(fn, args.repeat)
        assert isinstance(data, bytes)
        print(f"{name:28s} {seconds:9.3f} {len(data) / 1e6:7.2f}")


if __name__ == "__main__":
    main()
