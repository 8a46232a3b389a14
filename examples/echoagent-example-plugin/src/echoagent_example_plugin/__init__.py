"""An example echoagent plugin: a ``wave`` gesture and a ``set_mood`` tool.

Registered by the entry point ``example = "echoagent_example_plugin:plugin"`` in the
``echoagent.plugins`` group (see this package's pyproject.toml).
"""

from __future__ import annotations

from importlib.resources import files
from typing import Annotated, Any, Literal

from pydantic import Field

from echoagent.tools import Registrar, ToolContext, tool

Mood = Literal["neutral", "sad", "angry"]


def wave_exemplar() -> str:
    """Path of the wave clip inside the installed package. It is resolved when the action
    first plays, so the plugin registers fine even before the file exists."""
    return str(files(__name__) / "wave.bvh")


@tool
async def set_mood(
    ctx: ToolContext,
    mood: Mood,
    intensity: Annotated[float, Field(ge=0.0, le=1.0)] = 0.5,
) -> dict[str, Any]:
    """Set the avatar's mood; it shows in its posture until the mood is changed again.
    Call it when the conversation's emotional tone changes.

    Args:
        mood: the mood to show; "neutral" returns to normal.
        intensity: how strongly to show it, 0 (barely) to 1 (fully).
    """
    result = await ctx.avatar.send_action(mood)
    return {**result, "mood": mood, "intensity": intensity}


def plugin(registrar: Registrar) -> None:
    registrar.add_action(
        "wave",
        "wave hello or goodbye with the avatar's own right hand",
        kind="gesture",
        exemplar=wave_exemplar(),
        duration_s=2.0,
    )
    registrar.add_tool(set_mood)
