"""The motion model on a GPU box, the voice agent and the avatar here.

On the GPU machine:   echoagent serve --host 0.0.0.0 --device cuda --token SECRET
Here:                 ECHOAGENT_TOKEN=SECRET python examples/remote_generator.py ws://gpu-box:8765

`RemoteGenerator` implements the same `MotionGenerator` interface as the bundled model, so
the session cannot tell them apart. This runs the simulated demo conversation through it
(the same as `echoagent simulate --generator ws://gpu-box:8765`).
"""

from __future__ import annotations

import sys

import anyio

from echoagent.sim import SimulationOptions, run_simulation


async def main(url: str = "ws://127.0.0.1:8765", out: str = "avatar-out") -> None:
    result = await run_simulation(SimulationOptions(generator=url, out=out),
                                  on_line=lambda line: print(f"{line.pts:6.2f}s  {line.text}"))
    for key, value in result.summary_rows():
        print(f"{key:>28}: {value}")
    print(f"wrote {result.files['replay']}")


if __name__ == "__main__":
    anyio.run(main, *sys.argv[1:2])
