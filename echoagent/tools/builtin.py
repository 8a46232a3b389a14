"""The built-in tools and actions, registered through the plugin entry point
``builtin = "echoagent.tools.builtin:plugin"`` like any third-party plugin.

One source of truth: the built-in *actions* live here (`BUILTIN_ACTIONS`). The
``send_action`` schema is generated from whatever action library the registry ends up
with; for the built-ins alone it equals ``tools_schema/send_action.json`` (a test checks
it; `write_send_action_json()` rewrites that file). ``play_music`` and
``stop_music`` are read from their JSON files as they stand.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import tools_schema
from echoagent.tools._actions import Action, ActionKind, ActionLibrary
from echoagent.tools._spec import ToolSpec, strip_meta
from echoagent.tools.context import ToolContext

if TYPE_CHECKING:  # the registrar's module imports the plugin loader, not needed at runtime
    from echoagent.tools._plugins import Registrar

PLUGIN_NAME = "builtin"


def _builtin(name: str, kind: ActionKind, duration_s: float, description: str) -> Action:
    return Action(
        name=name,
        description=description,
        kind=kind,
        exemplar=f"builtin:{name}",
        duration_s=duration_s,
        plugin=PLUGIN_NAME,
    )


# The paper's action set. "left"/"right" are the character's own sides.
BUILTIN_ACTIONS: tuple[Action, ...] = (
    _builtin("raise_up_left_hand", "gesture", 2.0,
             "raise the avatar's own left hand high, like asking to speak or answering 'me!'"),
    _builtin("raise_up_right_hand", "gesture", 2.0,
             "raise the avatar's own right hand high, like asking to speak or answering 'me!'"),
    _builtin("raise_up_both_hands", "gesture", 2.0,
             "raise both hands high: celebration, excitement, 'hooray'"),
    _builtin("look_around", "gesture", 3.0,
             "look left and right around the room: curious, searching, or wary"),
    _builtin("thinking", "gesture", 3.0,
             "a pensive pose with a hand near the chin while considering something"),
    _builtin("disagree", "gesture", 2.0,
             "shake the head with a dismissive hand: 'no', 'I don't think so'"),
    _builtin("give_up", "gesture", 2.0,
             "shrug with open palms: 'I give up', 'who knows'"),
    _builtin("point_to_left", "gesture", 2.0,
             "point to the avatar's own left (the viewer sees it on their right)"),
    _builtin("point_to_right", "gesture", 2.0,
             "point to the avatar's own right (the viewer sees it on their left)"),
    _builtin("angry", "posture", 2.0,
             "tense, agitated body language from now on"),
    _builtin("sad", "posture", 2.0,
             "slumped, low-energy body language from now on"),
    _builtin("neutral", "posture", 2.0,
             "relaxed, normal body language from now on (ends angry or sad)"),
)


def builtin_actions() -> ActionLibrary:
    """A fresh library holding only the built-in actions."""
    return ActionLibrary(BUILTIN_ACTIONS)


_SEND_ACTION_INTRO = (
    "Make the avatar perform a body action while it keeps talking. A gesture plays once "
    "(about 2-3 s) and the avatar then falls back to its current posture. A posture is a "
    "mood that changes how the avatar stands and moves and persists until another posture "
    "replaces it (send 'neutral' to end a mood). Call it when a visible gesture fits what "
    "you are saying or the user asks for one; the user sees the avatar move right away, "
    "and you can keep speaking. Actions:"
)


def send_action_document(actions: ActionLibrary) -> dict[str, Any]:
    """The full JSON Schema document of ``send_action`` for this action library."""
    lines = [f"- {a.name} ({a.kind}): {a.description}" for a in actions]
    return {
        "$schema": tools_schema.DIALECT,
        "$id": f"{tools_schema.ID_PREFIX}send_action",
        "title": "send_action",
        "description": "\n".join([_SEND_ACTION_INTRO, *lines]),
        "type": "object",
        "properties": {
            "action": {
                "type": "string",
                "enum": list(actions.names()),
                "description": "Name of the action to perform, from the list above.",
            }
        },
        "required": ["action"],
        "additionalProperties": False,
    }


def spec_document(spec: ToolSpec) -> dict[str, Any]:
    """A spec written back as a ``tools_schema``-style document (the inverse of loading)."""
    return {
        "$schema": tools_schema.DIALECT,
        "$id": f"{tools_schema.ID_PREFIX}{spec.name}",
        "title": spec.name,
        "description": spec.description,
        **strip_meta(spec.parameters),
    }


def _from_document(doc: dict[str, Any], handler: Any) -> ToolSpec:
    return ToolSpec(
        name=doc["title"],
        description=doc["description"],
        parameters=strip_meta(doc),
        handler=handler,
        plugin=PLUGIN_NAME,
    )


async def play_music(ctx: ToolContext, title: str | None = None) -> dict[str, Any]:
    return await ctx.avatar.play_music(title)


async def stop_music(ctx: ToolContext) -> dict[str, Any]:
    return await ctx.avatar.stop_music()


async def send_action(ctx: ToolContext, action: str) -> dict[str, Any]:
    return await ctx.avatar.send_action(action)


def send_action_spec(actions: ActionLibrary) -> ToolSpec:
    """``send_action`` offering exactly the actions in ``actions``."""
    return _from_document(send_action_document(actions), send_action)


def plugin(registrar: Registrar) -> None:
    """Entry point of the built-ins: the three tools of the paper and its actions."""
    registrar.add_tool(_from_document(tools_schema.load("play_music"), play_music))
    registrar.add_tool(_from_document(tools_schema.load("stop_music"), stop_music))
    for action in BUILTIN_ACTIONS:
        registrar.add_action(
            action.name,
            action.description,
            kind=action.kind,
            exemplar=action.exemplar,
            duration_s=action.duration_s,
        )
    # Deferred: the enum must list the actions of every plugin, so it is built last.
    registrar.add_tool_factory(send_action_spec)


def write_send_action_json(path: Path | None = None) -> Path:
    """Regenerate ``tools_schema/send_action.json`` from `BUILTIN_ACTIONS`."""
    target = path or Path(str(tools_schema.path("send_action")))
    text = json.dumps(send_action_document(builtin_actions()), indent=2, ensure_ascii=False)
    target.write_text(text + "\n", encoding="utf-8")
    return target
