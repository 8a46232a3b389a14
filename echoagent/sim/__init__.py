"""echoagent.sim: the simulated voice agent and `run_simulation` (``echoagent simulate``).

`ScriptedBrain` / `LLMBrain` decide what the agent says and which tools it calls;
`SimulatedVoiceAgent` is a `VoiceAgent` that speaks it in process, as a hosted agent seen
through an adapter would; `run_simulation` plays a script of user lines against it (or
against a real service's adapter) through `AvatarSession` and records the result.
"""

from __future__ import annotations

from echoagent.sim.brain import (
    ActionInfo,
    AgentTurn,
    Brain,
    LLMBrain,
    PlannedToolCall,
    ScriptedBrain,
)
from echoagent.sim.run import (
    AGENTS,
    FAKE_FALLBACK_WARNING,
    LiveLine,
    SimulationOptions,
    SimulationResult,
    default_out_dir,
    run_simulation,
)
from echoagent.sim.script import DEMO_SCRIPT, ScriptLine, load_script, parse_script

__all__ = [
    "AGENTS",
    "DEMO_SCRIPT",
    "FAKE_FALLBACK_WARNING",
    "ActionInfo",
    "AgentTurn",
    "Brain",
    "LLMBrain",
    "LiveLine",
    "PlannedToolCall",
    "ScriptLine",
    "ScriptedBrain",
    "SimulationOptions",
    "SimulationResult",
    "default_out_dir",
    "load_script",
    "parse_script",
    "run_simulation",
]
