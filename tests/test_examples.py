"""Each example runs against the shipped fakes: env vars point it at loopback servers."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

import anyio
import pytest

from adapters.testing import (
    FakeElevenLabsServer,
    FakeOpenAIRealtimeServer,
    Script,
    ScriptedToolCall,
    Turn,
    synth_speech,
)
from echoagent.server import MotionServer
from echoagent.sinks.recorder import read_timeline
from echoagent.testing import FakeGenerator

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def load(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"_example_{name}", EXAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def greeting() -> Turn:
    return Turn(synth_speech(1.2, seed=1), "Hello! Watch this.",
                [ScriptedToolCall("send_action", {"action": "raise_up_both_hands"}, at_ms=300,
                                  expect_ok=True)])


def played_events(out: Path) -> list[dict]:
    packets, _ = read_timeline(out / "timeline.jsonl")
    return [e for p in packets for e in p["events"]]


def test_elevenlabs_example(tmp_path, monkeypatch):
    example = load("elevenlabs_avatar")

    async def go() -> FakeElevenLabsServer:
        async with FakeElevenLabsServer(Script(greeting=greeting())) as fake, \
                MotionServer(FakeGenerator(), port=0) as motion:
            monkeypatch.setenv("ELEVENLABS_AGENT_ID", fake.agent_id)
            monkeypatch.setenv("ELEVENLABS_BASE_URL", fake.base_url)
            monkeypatch.delenv("ELEVENLABS_API_KEY", raising=False)
            monkeypatch.setenv("ECHOAGENT_GENERATOR_URL", motion.url)
            await example.main(seconds=2.5, out=str(tmp_path / "out"))
            assert motion.steps_served > 5  # the motion came from the remote generator
            return fake

    fake = anyio.run(go)
    assert len(fake.tool_results) == 1
    assert (tmp_path / "out" / "replay.html").exists()
    assert any(e["kind"] == "action_started" for e in played_events(tmp_path / "out"))


def test_openai_realtime_example(tmp_path, monkeypatch):
    example = load("openai_realtime_avatar")

    async def go() -> FakeOpenAIRealtimeServer:
        async with FakeOpenAIRealtimeServer(Script(turns=[greeting()])) as fake, \
                MotionServer(FakeGenerator(), port=0) as motion:
            monkeypatch.setenv("OPENAI_API_KEY", fake.api_key)
            monkeypatch.setenv("OPENAI_BASE_URL", fake.base_url + "/v1")
            monkeypatch.setenv("ECHOAGENT_GENERATOR_URL", motion.url)
            await example.main(seconds=2.5, out=str(tmp_path / "out"), say="Hi, raise both hands")
            return fake

    fake = anyio.run(go)
    texts = [m for m in fake.received if m.get("type") == "conversation.item.create"]
    assert texts and texts[0]["item"]["content"][0]["text"] == "Hi, raise both hands"
    assert any(e["kind"] == "tool_result" and e["ok"] for e in played_events(tmp_path / "out"))


def test_remote_generator_example(tmp_path, capsys):
    example = load("remote_generator")

    async def go() -> int:
        async with MotionServer(FakeGenerator(), port=0) as motion:
            await example.main(motion.url, out=str(tmp_path / "out"))
            return motion.steps_served

    assert anyio.run(go) > 50
    printed = capsys.readouterr().out
    assert "real-time factor" in printed and "replay.html" in printed


def test_custom_action_example_waves(tmp_path):
    example = load("custom_action_simulate")
    sys.modules.pop("echoagent_example_plugin", None)
    anyio.run(lambda: example.main(out=str(tmp_path / "out"), generator="fake"))
    events = played_events(tmp_path / "out")
    calls = [e for e in events if e["kind"] == "tool_call"]
    assert calls[0]["arguments"] == {"action": "wave"}
    started = [e for e in events if e["kind"] == "action_started"]
    assert started and started[0]["action"] == "wave"
    assert [e["ok"] for e in events if e["kind"] == "tool_result"] == [True]
    # the right hand goes up while it waves (the character's right is -X)
    from echoagent.motion.bvh import read_bvh
    from echoagent.motion.fk import forward_kinematics
    from echoagent.motion.skeleton import JOINT_INDEX

    clip = read_bvh(tmp_path / "out" / "motion.bvh")
    hand = forward_kinematics(clip.root_pos, clip.rotations)[:, JOINT_INDEX["rightHand"], 1]
    t0 = int(next(p["pts"] for p in read_timeline(tmp_path / "out" / "timeline.jsonl")[0]
                  if any(e["kind"] == "action_started" for e in p["events"])) * 60)
    assert hand[t0:t0 + 120].max() > hand[:t0].mean() + 0.3


def test_custom_action_example_waves_with_the_shipped_model(tmp_path):
    """Issue 6: the plugin's `wave` (a BVH exemplar) visibly waves in a simulate run with
    the shipped reference generator: the wave detector fires from the action's start."""
    from echoagent.eval.actions import action_score
    from echoagent.motion.bvh import read_bvh
    from echoagent.motion.resample import resample_clip

    example = load("custom_action_simulate")
    sys.modules.pop("echoagent_example_plugin", None)
    anyio.run(lambda: example.main(out=str(tmp_path / "out"), generator="local"))
    packets, _ = read_timeline(tmp_path / "out" / "timeline.jsonl")
    t0 = next(p["pts"] for p in packets
              if any(e["kind"] == "action_started" for e in p["events"]))
    clip = resample_clip(read_bvh(tmp_path / "out" / "motion.bvh"), 30)
    assert action_score("wave", clip, start_frame=int(t0 * 30)) >= 0.5
    # and it is the exemplar's doing: before the call the hand did not wave
    assert action_score("wave", clip, start_frame=max(0, int(t0 * 30) - 90), window_s=3.0) < 0.5


@pytest.mark.parametrize("name", ["elevenlabs_avatar", "openai_realtime_avatar",
                                  "remote_generator", "custom_action_simulate"])
def test_examples_import_cleanly(name):
    module = load(name)
    assert callable(module.main) and module.__doc__


class _QuietSpeaker:
    """The SDK's DefaultAudioInterface stands in for a sound card; this one keeps the audio."""

    def __init__(self) -> None:
        self.played = 0

    def start(self, input_callback) -> None:
        input_callback(b"\0\0" * 4000)

    def stop(self) -> None:
        pass

    def output(self, audio: bytes) -> None:
        self.played += len(audio)

    def interrupt(self) -> None:
        pass


def test_elevenlabs_sdk_example(tmp_path, monkeypatch):
    example = load("elevenlabs_sdk_avatar")
    speaker = _QuietSpeaker()

    async def go() -> FakeElevenLabsServer:
        async with FakeElevenLabsServer(Script(greeting=greeting()), speed=4.0) as fake:
            monkeypatch.setenv("ELEVENLABS_AGENT_ID", fake.agent_id)
            monkeypatch.setenv("ELEVENLABS_BASE_URL", fake.base_url)
            monkeypatch.delenv("ELEVENLABS_API_KEY", raising=False)
            conversation_id = await anyio.to_thread.run_sync(
                lambda: example.main(seconds=2.5, out=str(tmp_path / "out"), speaker=speaker,
                                     generator=FakeGenerator()))
            assert conversation_id == "conv_fake_1"
            return fake

    fake = anyio.run(go)
    assert len(fake.tool_results) == 1 and not fake.tool_results.popitem()[1]["is_error"]
    assert speaker.played > 16_000  # the avatar's packets reached the user's speaker
    assert (tmp_path / "out" / "replay.html").exists()
    assert any(e["kind"] == "action_started" for e in played_events(tmp_path / "out"))


def test_openai_agents_example(tmp_path, monkeypatch):
    example = load("openai_agents_avatar")

    async def go() -> tuple[FakeOpenAIRealtimeServer, list[str]]:
        async with FakeOpenAIRealtimeServer(Script(turns=[greeting()]), speed=4.0) as fake:
            monkeypatch.setenv("OPENAI_API_KEY", fake.api_key)
            monkeypatch.setenv("OPENAI_REALTIME_URL",
                               f"ws://127.0.0.1:{fake.port}/v1/realtime?model=gpt-realtime")
            seen = await example.main(seconds=2.5, out=str(tmp_path / "out"),
                                      generator=FakeGenerator(), say="Hi, raise both hands")
            return fake, seen

    fake, seen = anyio.run(go)
    assert "audio" in seen and "tool_end" in seen
    assert len(fake.tool_outputs) == 1
    assert any(e["kind"] == "action_started" for e in played_events(tmp_path / "out"))
