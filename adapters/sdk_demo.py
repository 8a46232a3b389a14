"""The offline demo through an official SDK: the provider's own SDK (``elevenlabs`` or
``openai-agents``) talks over loopback to our fake server of that provider, and the
avatar is attached through its bridge exactly as a user's app would attach it. What
``echoagent simulate --agent elevenlabs-sdk|openai-agents`` runs.

The fake agent greets with a gesture, answers a tool call, starts a long story, is
interrupted by the user 1.5 s into it, and replies briefly; the recording (motion.bvh,
audio.wav, face.csv, timeline.jsonl, replay.html) is written to ``out_dir``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import anyio

from adapters.testing import (
    FakeElevenLabsServer,
    FakeOpenAIRealtimeServer,
    Script,
    ScriptedToolCall,
    Turn,
    synth_speech,
)
from echoagent.errors import ConfigurationError
from echoagent.packets import ToolAnswered
from echoagent.sinks.recorder import Recorder

if TYPE_CHECKING:
    from echoagent.embed import Avatar
    from echoagent.generator.base import MotionGenerator

SDK_AGENTS = ("elevenlabs-sdk", "openai-agents")
FILES = (("motion", "motion.bvh"), ("audio", "audio.wav"), ("face", "face.csv"),
         ("timeline", "timeline.jsonl"), ("replay", "replay.html"))
GREETING = "Hello! I'm talking to you through the official SDK, with an avatar attached."
STORY = "Let me tell you a long story about a robot who learned to dance, one step at a time."
REPLY = "Of course, I'll stop. What would you like to do?"
BARGE_IN_MS = 1500.0


@dataclass
class SdkDemoResult:
    agent: str
    out_dir: Path
    files: dict[str, Path]
    duration_s: float
    wall_s: float
    steps: int
    late_steps: int
    tool_calls: list[dict[str, Any]] = field(default_factory=list)
    interruptions: int = 0
    played_ms_at_barge_in: int | None = None
    truncated_at_ms: int | None = None  # OpenAI: what the SDK told the server

    def summary_rows(self) -> list[tuple[str, str]]:
        ok = sum(1 for c in self.tool_calls if c["ok"])
        rows = [
            ("agent", f"{self.agent} (official SDK -> fake server on loopback, real time)"),
            ("duration", f"{self.duration_s:.1f} s of playout"),
            ("wall time", f"{self.wall_s:.1f} s"),
            ("steps", f"{self.steps} ({self.late_steps} late)"),
            ("tool calls", f"{len(self.tool_calls)} ({ok} ok): "
                           + ", ".join(str(c["name"]) for c in self.tool_calls)),
            ("interruptions", f"{self.interruptions}, heard {self.played_ms_at_barge_in} ms "
                              + ("of the agent's speech (the SDK marks no responses)"
                                 if self.agent == "elevenlabs-sdk" else "of the interrupted item")),
        ]
        if self.truncated_at_ms is not None:
            rows.append(("SDK truncate", f"audio_end_ms {self.truncated_at_ms}"))
        return rows


def _tool(name: str, args: dict[str, Any], followup: Turn | None = None) -> ScriptedToolCall:
    return ScriptedToolCall(name, args, at_ms=400, expect_ok=True, followup=followup)


async def run_sdk_demo(agent: str, generator: MotionGenerator, out_dir: str | Path, *,
                       say: Callable[[str], None] = lambda _line: None,
                       speed: float = 1.0) -> SdkDemoResult:
    """Run the demo conversation through ``agent``'s official SDK (see the module).
    ``speed``: how much faster than real time the fake agent streams its audio (1.0: as it
    plays, so the barge-in lands in the story the user hears)."""
    if agent not in SDK_AGENTS:
        raise ConfigurationError(f"the SDK demo takes {', '.join(SDK_AGENTS)}; got {agent!r}")
    out = Path(out_dir)
    recorder = Recorder(out, title=f"echoagent simulate --agent {agent}")
    t0 = time.monotonic()
    if agent == "elevenlabs-sdk":
        avatar, truncated = await _elevenlabs(generator, recorder, say, speed)
    else:
        avatar, truncated = await _openai_agents(generator, recorder, say, speed)
    wall = time.monotonic() - t0
    packets = recorder.played_packets()
    calls = [{"name": e.name, "ok": e.ok} for p in packets for e in p.events
             if isinstance(e, ToolAnswered)]
    barge = avatar.barge_ins[0].result if avatar.barge_ins else None
    return SdkDemoResult(
        agent=agent, out_dir=out, files={k: out / f for k, f in FILES if (out / f).exists()},
        duration_s=len(packets) * avatar.client.step.seconds, wall_s=wall, steps=avatar.stats.steps,
        late_steps=avatar.stats.late_steps, tool_calls=calls,
        interruptions=len(avatar.barge_ins),
        played_ms_at_barge_in=barge.audio_end_ms if barge else None, truncated_at_ms=truncated,
    )


async def _elevenlabs(generator: MotionGenerator, recorder: Recorder,
                      say: Callable[[str], None], speed: float) -> tuple[Avatar, int | None]:
    from elevenlabs.client import ElevenLabs
    from elevenlabs.conversational_ai.conversation import AudioInterface, Conversation

    from adapters.elevenlabs_sdk import AvatarAudioInterface

    class Speaker(AudioInterface):  # the app's own interface: here, no sound device
        def start(self, input_callback: Callable[[bytes], None]) -> None:
            input_callback(b"\0\0" * 4000)

        def stop(self) -> None:
            pass

        def output(self, audio: bytes) -> None:
            pass

        def interrupt(self) -> None:
            say("user barges in: the avatar flushes and settles")

    greeting = Turn(synth_speech(2.0, seed=1), GREETING,
                    tool_calls=[_tool("send_action", {"action": "thinking"})])
    story = Turn(synth_speech(4.0, seed=2), STORY, interrupt_at_ms=BARGE_IN_MS)
    reply = Turn(synth_speech(1.5, seed=3), REPLY)
    script = Script(greeting=greeting, turns=[story, reply])
    audio = AvatarAudioInterface(Speaker(), generator, sinks=[recorder])
    fake = FakeElevenLabsServer(script, speed=speed)
    async with fake:
        client = ElevenLabs(api_key="unused-for-a-public-agent", base_url=fake.base_url)
        conversation = Conversation(
            client, fake.agent_id, requires_auth=False, audio_interface=audio,
            client_tools=audio.register_tools(),
            callback_agent_response=lambda text: say(f"agent: {text}"),
            callback_user_transcript=lambda text: say(f"user: {text}"),
        )
        conversation.start_session()  # type: ignore[no-untyped-call]
        try:
            await fake.wait_until(lambda: fake.turns_completed >= 1, timeout=30)
            say("user: tell me a story")
            await fake.inject_user_text("tell me a story")
            await fake.wait_until(lambda: fake.turns_completed >= 2, timeout=60)
            await fake.wait_until(lambda: audio.avatar.client.queued_seconds == 0, timeout=30)
            await anyio.sleep(1.0)
        finally:
            conversation.end_session()  # type: ignore[no-untyped-call]
            await anyio.to_thread.run_sync(conversation.wait_for_session_end)
    return audio.avatar, None


async def _openai_agents(generator: MotionGenerator, recorder: Recorder,
                         say: Callable[[str], None], speed: float) -> tuple[Avatar, int | None]:
    from agents.realtime import RealtimeAgent, RealtimeRunner

    from adapters.openai_agents import AgentsAvatar

    story = Turn(synth_speech(4.0, seed=2), STORY, interrupt_at_ms=BARGE_IN_MS)
    greeting = Turn(synth_speech(2.0, seed=1), GREETING,
                    tool_calls=[_tool("send_action", {"action": "thinking"}, followup=story)])
    script = Script(greeting=greeting, turns=[Turn(synth_speech(1.5, seed=3), REPLY)])
    avatar = AgentsAvatar(generator, sinks=[recorder])
    fake = FakeOpenAIRealtimeServer(script, speed=speed)
    async with fake:
        agent = RealtimeAgent(name="demo", instructions="Be brief.", tools=avatar.function_tools())
        settings: Any = {"turn_detection": {"type": "server_vad", "create_response": True,
                                            "interrupt_response": True}}
        config = avatar.model_config({
            "api_key": fake.api_key, "url": f"ws://127.0.0.1:{fake.port}/v1/realtime?model=gpt-realtime",
            "initial_model_settings": settings,
        })
        session = await RealtimeRunner(agent).run(model_config=config)
        async with avatar, session:
            with anyio.fail_after(90):
                async for event in avatar.watch(session):
                    if event.type == "tool_end":
                        say(f"tool {event.tool.name}: {str(event.output)[:80]}")
                    elif event.type == "audio_interrupted":
                        say("user barges in: the avatar flushes, the SDK truncates")
                    elif event.type == "audio_end" and len(fake.responses_done) >= 3:
                        break
            await fake.wait_until(lambda: avatar.avatar.client.queued_seconds == 0, timeout=30)
            await anyio.sleep(1.0)
    truncated = fake.truncates[0].get("audio_end_ms") if fake.truncates else None
    return avatar.avatar, truncated if isinstance(truncated, int) else None


__all__ = ["SDK_AGENTS", "SdkDemoResult", "run_sdk_demo"]
