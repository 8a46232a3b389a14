"""A realtime agent built on the OpenAI Agents SDK (`agents.realtime`), with an avatar.

    OPENAI_API_KEY=sk-... python examples/openai_agents_avatar.py

The Agents SDK's realtime quick start, plus an avatar: the lines marked ``# avatar``
create it, offer its tools to the agent, put its playback tracker in the model config and
let it see the session's events. OPENAI_REALTIME_URL overrides the websocket URL (the
model config's ``url``). The recording goes to ./avatar-out (open replay.html).
"""

from __future__ import annotations

import os
from typing import Any

import anyio
from agents.realtime import RealtimeAgent, RealtimeRunner

from adapters.openai_agents import AgentsAvatar
from echoagent.sinks.recorder import Recorder


async def main(seconds: float | None = None, out: str = "avatar-out", generator: Any = None,
               say: str | None = None) -> list[str]:
    avatar = AgentsAvatar(generator, sinks=[Recorder(out)])  # avatar
    agent = RealtimeAgent(
        name="Guide",
        instructions="You are a friendly guide with a body: use your gestures.",
        tools=avatar.function_tools(),  # avatar
    )
    config: dict[str, Any] = {
        "api_key": os.environ["OPENAI_API_KEY"],
        "initial_model_settings": {"turn_detection": {
            "type": "server_vad", "create_response": True, "interrupt_response": True}},
    }
    if "OPENAI_REALTIME_URL" in os.environ:
        config["url"] = os.environ["OPENAI_REALTIME_URL"]
    session = await RealtimeRunner(agent).run(model_config=avatar.model_config(config))  # avatar
    seen: list[str] = []
    async with avatar, session:  # avatar
        if say:
            await session.send_message(say)
        with anyio.move_on_after(seconds):  # None: until the session ends
            async for event in avatar.watch(session):  # avatar
                seen.append(event.type)
                if event.type == "tool_end":
                    print(f"tool {event.tool.name} -> {event.output}")
    print(f"wrote {out}/replay.html")
    return seen


if __name__ == "__main__":
    anyio.run(main)
