"""A custom action from a plugin, used in a simulated conversation.

    python examples/custom_action_simulate.py

examples/echoagent-example-plugin adds a ``wave`` gesture (its exemplar is a BVH clip in
the package). Installed (`pip install -e examples/echoagent-example-plugin`), it is found
through its entry point by every echoagent command, `echoagent simulate` included. Here
it is registered from the source tree, so the example also runs without installing it:
the simulated agent's LLM is offered ``wave`` and the scripted brain picks it for
"can you wave at me?".
"""

from __future__ import annotations

import sys
from pathlib import Path

import anyio

from echoagent.sim import ScriptLine, SimulationOptions, run_simulation
from echoagent.tools import build_registry

PLUGIN_SRC = Path(__file__).resolve().parent / "echoagent-example-plugin" / "src"


async def main(out: str = "wave-out", generator: str = "local") -> None:
    try:
        import echoagent_example_plugin as plugin
    except ImportError:
        sys.path.insert(0, str(PLUGIN_SRC))
        import echoagent_example_plugin as plugin
    tools = build_registry([("example", plugin.plugin)])
    script = [ScriptLine("Hello! Can you wave at me?", after=0.3), ScriptLine("Bye!", after=1.5)]
    result = await run_simulation(SimulationOptions(script=script, generator=generator, out=out),
                                  tools=tools, on_line=lambda ln: print(f"{ln.pts:6.2f}s  {ln.text}"))
    print(f"wrote {result.files['replay']}")


if __name__ == "__main__":
    anyio.run(main)
