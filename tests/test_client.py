"""MotionClient with the shipped FakeGenerator: clock, audio, actions, music, barge-in."""

from __future__ import annotations

import numpy as np
import pytest

from echoagent.audio.library import MusicLibrary, Track
from echoagent.audio.resample import resample
from echoagent.client import MotionClient
from echoagent.constants import LISTEN_GUIDANCE, SAMPLES_PER_STEP, STEP_SECONDS, step_pts
from echoagent.errors import ConfigurationError, ToolError
from echoagent.generator.base import GeneratorConfig
from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import JOINT_INDEX
from echoagent.motion.testing import still_clip
from echoagent.packets import (
    ActionEnded,
    ActionStarted,
    AgentSaid,
    Flush,
    LateStep,
    MusicStarted,
    MusicStopped,
    Packet,
)
from echoagent.testing import FakeGenerator, motion_energy, tone

pytestmark = pytest.mark.anyio
N = SAMPLES_PER_STEP


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


def clip_loader(ref: str) -> MotionClip:
    return still_clip(60)


def music_library() -> MusicLibrary:
    def renderer(genre: str, bpm: float, seconds: float, seed: int) -> np.ndarray:
        t = np.arange(int(seconds * 24000)) / 24000
        return (0.8 * np.sin(2 * np.pi * 330 * t)).astype(np.float32)

    return MusicLibrary([Track("Test Groove", "pop", 120, ("funky",), "builtin:pop", 2.0)],
                        builtin=False, renderer=renderer)


def client(gen: FakeGenerator | None = None, **kw: object) -> MotionClient:
    return MotionClient(gen or FakeGenerator(), realtime=kw.pop("realtime", False),  # type: ignore[arg-type]
                        exemplar_loader=clip_loader, music=music_library(), **kw)  # type: ignore[arg-type]


def timeline(packets: list[Packet]) -> list[Packet]:
    """What a renderer finally plays: apply flush events."""
    out: list[Packet] = []
    for p in packets:
        for e in p.events:
            if isinstance(e, Flush):
                out = [q for q in out if q.seq < e.from_seq]
        out.append(p)
    return out


def left_arm_angle(p: Packet) -> float:
    q = p.motion.rotations[-1, JOINT_INDEX["leftUpperArm"]]
    return float(2 * np.arctan2(q[3], q[0]))


async def test_pts_contiguous_and_audio_is_input_plus_silence() -> None:
    speech = tone(1.3)
    packets = []
    async with client() as c:
        c.push_audio(speech, response_id="r1")
        async for p in c:
            packets.append(p)
            if len(packets) == 10:
                break
    assert [p.seq for p in packets] == list(range(10))
    assert [p.pts for p in packets] == [step_pts(i) for i in range(10)]
    audio = np.concatenate([p.audio for p in packets])
    expected = np.zeros(10 * N, np.float32)
    expected[: speech.size] = speech
    np.testing.assert_array_equal(audio, expected)


async def test_audio_of_any_rate_is_resampled_as_one_stream() -> None:
    speech = tone(1.0, sample_rate=16_000)
    packets = []
    async with client() as c:
        for chunk in np.array_split(speech, 7):  # uneven chunks, as adapters deliver them
            c.push_audio(chunk, 16_000, response_id="r1")
        c.end_response("r1")
        async for p in c:
            packets.append(p)
            if len(packets) == 5:
                break
    audio = np.concatenate([p.audio for p in packets])
    ref = resample(speech, 16_000, 24_000)
    np.testing.assert_allclose(audio[: ref.size], ref, atol=1e-5)
    assert not audio[ref.size :].any()


async def test_silence_keeps_the_avatar_idling() -> None:
    async with client() as c:
        packets = [p async for p in _take(c, 6)]
    assert all(not p.audio.any() for p in packets)
    energies = [motion_energy(p.motion) for p in packets]
    assert all(0 < e < 2e-3 for e in energies)  # breathing, not frozen, not gesturing


async def _take(c: MotionClient, n: int):  # type: ignore[no-untyped-def]
    async for p in c:
        yield p
        n -= 1
        if n == 0:
            return


async def test_action_starts_at_the_next_step_and_gesture_falls_back_to_posture() -> None:
    gen = FakeGenerator()
    packets: list[Packet] = []
    results = {}
    async with client(gen) as c:
        async for p in c:
            packets.append(p)
            if p.seq == 1:
                results["posture"] = await c.send_action("angry")
            if p.seq == 4:
                results["gesture"] = await c.send_action("raise_up_left_hand")
            if p.seq == 6:
                results["again"] = await c.send_action("raise_up_left_hand")
            if p.seq == 20:
                break
    assert gen.exemplars_encoded == ["angry", "raise_up_left_hand"]  # tokenized once each
    by_seq = {p.seq: p for p in packets}
    g = results["gesture"]
    # the packets up to seq 5 were already generated (look-ahead 1): it starts right after
    assert g["seq"] == 6 and g["starts_at_pts"] == pytest.approx(6 * STEP_SECONDS)
    started = [e for e in by_seq[6].events if isinstance(e, ActionStarted)]
    assert started and started[0].action == "raise_up_left_hand"
    assert left_arm_angle(by_seq[5]) < -1.0 < 0.5 < left_arm_angle(by_seq[7])
    # a new action replaces the running gesture
    assert any(isinstance(e, ActionEnded) and e.replaced_by == "raise_up_left_hand"
               for e in by_seq[8].events)
    ended = [p for p in packets if any(isinstance(e, ActionEnded) and e.fallback == "angry"
                                       for e in p.events)]
    assert len(ended) == 1
    end_seq = ended[0].seq
    assert end_seq == results["again"]["seq"] + 8  # 2 s at 266.7 ms per step
    controls = gen.sessions[0].controls
    names = [c.exemplar.name if c and c.exemplar else None for c in controls]
    assert names[3] == "angry" and names[9] == "raise_up_left_hand"
    assert names[end_seq] == "angry" and names[-1] == "angry"  # the posture persists
    assert left_arm_angle(by_seq[end_seq + 3]) < -1.0


async def test_unknown_action_is_a_tool_error() -> None:
    async with client() as c:
        with pytest.raises(ToolError, match="available: .*raise_up_both_hands"):
            await c.send_action("moonwalk")


async def test_interruption_drops_exactly_the_queued_audio_and_flushed_packets() -> None:
    speech = tone(2.0)
    gen = FakeGenerator()
    packets: list[Packet] = []
    async with client(gen) as c:
        c.push_audio(speech, response_id="r1", item_id="i1")
        async for p in c:
            packets.append(p)
            if p.seq == 2 and len(packets) == 3:
                speaking = motion_energy(p.motion)
                result = c.interrupt("r1")
            if len(packets) == 14:
                break
    # packet 2 plays; 3 was generated ahead and is taken back
    assert result.from_seq == 3 and result.flushed_packets == 1
    assert result.dropped_samples == speech.size - 3 * N
    assert (result.item_id, result.audio_end_ms) == ("i1", 800)
    # the taken-back packet never left the client; its replacement carries the flush
    assert [p.seq for p in packets[:5]] == [0, 1, 2, 3, 4]
    assert Flush(3) in packets[3].events
    played = timeline(packets)
    assert [p.seq for p in played] == list(range(len(played)))
    audio = np.concatenate([p.audio for p in played])
    np.testing.assert_array_equal(audio[: 3 * N], speech[: 3 * N])
    assert not audio[3 * N :].any()
    # the avatar settles to idle within a few steps
    energies = [motion_energy(p.motion) for p in played[3:]]
    assert energies[-1] < 0.1 * speaking
    assert all(e < 0.1 * speaking for e in energies[3:])
    # the generator's state matches the played timeline (exact rollback)
    assert gen.sessions[0].steps_done == played[-1].seq + 1 + 1  # + the look-ahead packet


async def test_interruption_ends_the_running_gesture_not_the_posture() -> None:
    gen = FakeGenerator()
    packets: list[Packet] = []
    async with client(gen) as c:
        c.push_audio(tone(4.0), response_id="r1")
        async for p in c:
            packets.append(p)
            if p.seq == 1 and len(packets) == 2:
                await c.send_action("sad")
            if p.seq == 3 and len(packets) == 4:
                gesture = await c.send_action("raise_up_left_hand")
            if p.seq == 6 and len(packets) == 7:
                result = c.interrupt("r1")
            if len(packets) == 14:
                break
    played = timeline(packets)
    assert gesture["seq"] < result.from_seq < gesture["seq"] + 7  # it was still running
    ended = [(p.seq, e) for p in played for e in p.events if isinstance(e, ActionEnded)]
    assert ended == [(result.from_seq, ActionEnded("raise_up_left_hand", fallback="sad",
                                                   reason="interrupted"))]
    controls = gen.sessions[0].controls
    assert controls[-1] is not None and controls[-1].exemplar is not None
    assert controls[-1].exemplar.name == "sad"  # the posture persists
    assert left_arm_angle(played[-1]) < -1.0  # the arm is back down


async def test_events_on_flushed_packets_ride_on_the_regenerated_ones() -> None:
    """A transcript attached to a packet that a barge-in takes back is not lost."""

    packets: list[Packet] = []
    async with client() as c:
        c.push_audio(tone(2.0), response_id="r1")
        async for p in c:
            packets.append(p)
            if p.seq == 1 and len(packets) == 2:
                c.add_event(AgentSaid("marker"))
            if p.seq == 2 and len(packets) == 3:
                before = c.next_seq
                result = c.interrupt("r1")
                # a request made now takes effect at the first regenerated step
                assert c.next_seq == result.from_seq <= before
            if len(packets) == 8:
                break
    assert result.flushed_packets == 1
    marked = [p.seq for p in timeline(packets) for e in p.events if e == AgentSaid("marker")]
    assert marked == [3]


async def test_rollback_is_exact_the_flushed_run_equals_a_run_that_never_had_the_audio() -> None:
    speech = tone(2.0)

    async def run(audio: np.ndarray, interrupt_at: int | None) -> list[Packet]:
        out: list[Packet] = []
        async with client(config=GeneratorConfig(seed=2)) as c:
            c.push_audio(audio, response_id="r1")
            async for p in c:
                out.append(p)
                if interrupt_at is not None and p.seq == interrupt_at and len(out) == interrupt_at + 1:
                    c.interrupt()
                if len(out) == 12:
                    break
        return timeline(out)

    a = await run(speech, 2)
    b = await run(speech[: 3 * N], None)
    assert [p.seq for p in a] == [p.seq for p in b][: len(a)]
    for pa, pb in zip(a, b, strict=False):
        np.testing.assert_array_equal(pa.motion.rotations, pb.motion.rotations)
        np.testing.assert_array_equal(pa.audio, pb.audio)


async def test_interruption_keeps_other_responses_audio() -> None:
    first, second = tone(1.0, freq=200), tone(0.5, freq=400)
    packets: list[Packet] = []
    async with client() as c:
        c.push_audio(first, response_id="r1")
        c.push_audio(second, response_id="r2")
        async for p in c:
            packets.append(p)
            if p.seq == 0 and len(packets) == 1:
                c.interrupt("r1")
            if len(packets) == 8:
                break
    audio = np.concatenate([p.audio for p in timeline(packets)])
    np.testing.assert_array_equal(audio[:N], first[:N])
    np.testing.assert_array_equal(audio[N : N + second.size], second)
    assert not audio[N + second.size :].any()


async def test_music_start_mix_stop_and_survives_barge_in() -> None:
    packets: list[Packet] = []
    async with client() as c:
        async for p in c:
            packets.append(p)
            if p.seq == 1:
                r = await c.play_music("funk")
                assert r["title"] == "Test Groove" and r["seq"] == 3
                assert c.music_title == "Test Groove"
            if p.seq == 5:
                c.interrupt()
            if p.seq == 9:
                await c.stop_music()
            if len(packets) == 16:
                break
        with pytest.raises(ToolError, match="Test Groove"):
            await c.play_music("opera")
    played = timeline(packets)
    by_seq = {p.seq: p for p in played}
    assert not by_seq[2].audio.any()
    assert any(isinstance(e, MusicStarted) for e in by_seq[3].events)
    assert by_seq[3].audio[0] == 0 and abs(by_seq[3].audio[-N // 4 :]).max() > 0.2  # fading in
    assert all(abs(by_seq[s].audio).max() > 0.3 for s in range(4, 11))  # barge-in kept it
    stop = next(p for p in played if any(isinstance(e, MusicStopped) for e in p.events))
    assert stop.seq == 11
    assert not by_seq[stop.seq + 2].audio.any()  # faded out


async def test_speech_over_music_ducks_it() -> None:
    speech = tone(1.0)
    packets: list[Packet] = []
    async with client() as c:
        await c.play_music(None)
        async for p in c:
            packets.append(p)
            if p.seq == 3:
                c.push_audio(speech)  # seq 4 exists already: the speech starts at seq 5
            if len(packets) == 9:
                break
    by_seq = {p.seq: p for p in packets}
    loud = float(np.abs(by_seq[3].audio).max())
    music_under_speech = by_seq[6].audio - speech[N : 2 * N]
    assert float(np.abs(music_under_speech).max()) < 0.5 * loud


async def test_late_steps_are_counted_and_never_drift() -> None:
    gen = FakeGenerator(compute_seconds=STEP_SECONDS * 1.2)
    packets: list[Packet] = []
    async with MotionClient(gen, realtime=True, exemplar_loader=clip_loader) as c:
        c.push_audio(tone(1.0))
        async for p in c:
            packets.append(p)
            if len(packets) == 4:
                break
        assert c.stats.late_steps >= 2
    assert any(isinstance(e, LateStep) for p in packets for e in p.events)
    assert [p.pts for p in packets] == [step_pts(i) for i in range(4)]
    speech = tone(1.0)
    np.testing.assert_array_equal(np.concatenate([p.audio for p in packets])[: speech.size], speech)


async def test_realtime_barge_in_reports_the_played_position() -> None:
    gen = FakeGenerator()
    speech = tone(3.0)
    async with MotionClient(gen, realtime=True, exemplar_loader=clip_loader) as c:
        c.push_audio(speech, response_id="r1", item_id="i1")
        async for p in c:
            if p.seq == 2:
                break
        played_ms = c.played_seconds() * 1000
        result = c.interrupt("r1")
    assert result.item_id == "i1"
    assert result.audio_end_ms is not None and abs(result.audio_end_ms - played_ms) < 60
    assert result.from_seq == c.playing_seq() + 1 or result.from_seq >= 2


def test_lookahead_must_fit_the_rollback_window() -> None:
    with pytest.raises(ConfigurationError):
        MotionClient(FakeGenerator(), lookahead=8, config=GeneratorConfig(max_rollback_steps=8))


async def test_builtin_and_plugin_exemplars_through_the_default_loader(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from echoagent.motion.bvh import write_bvh
    from echoagent.motion.exemplars import load_exemplar
    from echoagent.tools import Action, builtin_registry

    lib = builtin_registry().actions.copy()
    clip = load_exemplar("builtin:raise_up_right_hand")
    write_bvh(tmp_path / "wave.bvh", clip)
    np.savez(tmp_path / "nod.npz", root_pos=clip.root_pos, rotations=clip.rotations, fps=clip.fps)
    lib.add(Action("wave", "Wave a hand.", "gesture", str(tmp_path / "wave.bvh"), plugin="test"))
    lib.add(Action("nod", "Nod.", "gesture", str(tmp_path / "nod.npz"), plugin="test"))
    lib.add(Action("broken", "Missing clip.", "gesture", str(tmp_path / "nope.bvh"), plugin="test"))
    gen = FakeGenerator()
    async with MotionClient(gen, realtime=False, actions=lib) as c:
        for name in ("raise_up_right_hand", "wave", "nod"):
            assert (await c.send_action(name))["action"] == name
        with pytest.raises(ToolError, match="nope.bvh"):
            await c.send_action("broken")
    assert gen.exemplars_encoded == ["raise_up_right_hand", "wave", "nod"]


async def test_deprecated_start_still_runs_the_client_and_warns() -> None:
    c = client()
    with pytest.warns(DeprecationWarning, match="async with MotionClient"):
        await c.start()
    c.push_audio(tone(0.5))
    c.finish()
    packets = [p async for p in c.packets()]
    await c.aclose()
    assert packets and sum(p.audio.size for p in packets) >= tone(0.5).size


async def test_played_position_follows_the_consumer_and_matches_the_barge_in_report() -> None:
    first, second = tone(0.5), tone(1.5)
    async with client(FakeGenerator()) as c:
        assert c.played_position() == (None, None)
        c.push_audio(first, response_id="r1", item_id="i1")
        c.push_audio(second, response_id="r2", item_id="i2")
        seen: list[tuple[str | None, int | None]] = []
        async for p in c:
            seen.append(c.played_position())
            if p.seq == 3:
                before = c.played_position()
                result = c.interrupt(None)
                break
    def ms(samples: int) -> int:
        return samples * 1000 // 24_000

    # packet 0 holds the start of i1, packet 1 its end and the start of i2 (consumer-paced:
    # a packet taken counts as heard)
    assert seen[0] == ("i1", ms(N))
    assert seen[1] == ("i2", ms(2 * N - first.size))
    assert c.played_position("r1") == ("i1", ms(first.size))  # the latest heard of r1
    # what a playback tracker reports is what the barge-in then reports
    assert before == (result.item_id, result.audio_end_ms) == ("i2", ms(4 * N - first.size))


async def test_a_barge_in_too_late_in_a_packet_lets_the_next_one_play() -> None:
    """Near the end of a packet there is no time to regenerate the next one before its
    pts: that packet plays as made and the barge-in takes back from the one after it, so
    the playout clock does not slip (the hour-long soak's late steps)."""
    import anyio

    now = [100.0]
    speech = tone(6.0)

    async def interrupt_at(fraction: float) -> tuple[int, int, object]:
        gen = FakeGenerator()
        async with MotionClient(gen, realtime=True, exemplar_loader=clip_loader,
                                clock=lambda: now[0]) as c:
            c.push_audio(speech, response_id="r1", item_id="i1")
            async for p in c:
                if p.seq == 0:
                    break
            t0 = now[0]
            for playing_now, at in ((0, 0.1), (1, 0.1), (2, fraction)):
                now[0] = t0 + (playing_now + at) * STEP_SECONDS
                with anyio.fail_after(5):  # one packet is kept ahead of the one playing
                    while c._next_seq < playing_now + 2:
                        await anyio.sleep(0.005)
            assert c.stats.late_steps == 0
            assert c.playing_seq() == 2
            result = c.interrupt("r1")
            return c.playing_seq(), c.stats.late_steps, result

    playing, late, mid = await interrupt_at(0.5)
    assert mid.from_seq == playing + 1  # type: ignore[attr-defined]
    assert mid.audio_end_ms == int((2.5 * STEP_SECONDS) * 1000)  # type: ignore[attr-defined]
    playing, late, end = await interrupt_at(0.99)
    assert end.from_seq == playing + 2  # type: ignore[attr-defined]
    # packet 3 will be heard whole: the truncation point is its end
    assert end.audio_end_ms == int(4 * STEP_SECONDS * 1000)  # type: ignore[attr-defined]
    assert end.flushed_packets == mid.flushed_packets - 1  # type: ignore[attr-defined]


async def test_four_frame_steps_carry_half_a_step_and_keep_the_timeline() -> None:
    """A client with ``step_frames=4``: 3200 samples and 4 frames per packet at pts
    seq x 133.3 ms, the audio is the input plus silence, an action lasts whole short steps,
    and a barge-in takes back exactly the packets after the one playing."""
    speech = tone(1.0)
    half = N // 2
    packets: list[Packet] = []
    async with client(config=GeneratorConfig(step_frames=4)) as c:
        assert c.step.frames == 4 and c.step.samples == half
        c.push_audio(speech, response_id="r1", item_id="i1")
        async for p in c:
            packets.append(p)
            if p.seq == 1 and len(packets) == 2:
                answer = await c.send_action("raise_up_right_hand")
            if p.seq == 4 and len(packets) == 5:
                result = c.interrupt("r1")
            if len(packets) == 10:
                break
    assert all(p.audio.size == half and p.motion.num_frames == 4 for p in packets)
    assert [p.pts for p in packets[:5]] == [step_pts(i, 4) for i in range(5)]
    assert packets[4].pts == pytest.approx(4 * STEP_SECONDS / 2)
    assert answer["seq"] == 3 and answer["starts_at_pts"] == pytest.approx(0.4)
    assert answer["duration_s"] == pytest.approx(
        np.ceil(answer["duration_s"] / (STEP_SECONDS / 2) - 1e-9) * STEP_SECONDS / 2)
    assert result.from_seq == 5 and (result.item_id, result.audio_end_ms) == ("i1", 666)
    played = timeline(packets)
    audio = np.concatenate([p.audio for p in played])
    np.testing.assert_array_equal(audio[: 5 * half], speech[: 5 * half])
    assert not audio[5 * half :].any()


def _control_names(gen: FakeGenerator) -> list[str | None]:
    return [c.exemplar.name if c and c.exemplar else None for c in gen.sessions[0].controls]


async def test_it_listens_while_the_user_talks_over_quiet_steps_only() -> None:
    gen = FakeGenerator(listens=True)
    refs: list[str] = []

    def loader(ref: str) -> MotionClip:
        refs.append(ref)
        return still_clip(60)

    async with MotionClient(gen, realtime=False, exemplar_loader=loader,
                            music=music_library()) as c:
        async for p in c:
            if p.seq == 2:
                c.user_speaking(True)  # from seq 4 (seq 3 is already made: look-ahead 1)
            if p.seq == 6:
                c.push_audio(tone(2 * STEP_SECONDS), response_id="r1")  # the agent talks over it
            if p.seq == 12:
                await c.send_action("raise_up_left_hand")  # an action wins
            if p.seq == 20:
                c.user_speaking(False)
            if p.seq == 26:
                break
    names = _control_names(gen)
    assert refs == ["builtin:listen", "builtin:raise_up_left_hand"]
    assert gen.exemplars_encoded == ["listen", "raise_up_left_hand"]  # tokenized once
    assert names[:4] == [None] * 4
    assert names[4:8] == ["listen"] * 4
    assert names[8:10] == [None, None]  # the agent's speech: it talks, it does not listen
    assert names[10:14] == ["listen"] * 4
    assert names[14:22] == ["raise_up_left_hand"] * 8  # the 2 s gesture
    assert names[22:] == [None] * (len(names) - 22)  # the user stopped at 22
    controls = gen.sessions[0].controls
    assert {c.guidance for c in controls[4:8] if c} == {LISTEN_GUIDANCE}  # unguided
    assert {c.guidance for c in controls[14:22] if c} == {None}  # the session's, for actions


async def test_no_listening_for_a_generator_not_trained_on_it() -> None:
    gen = FakeGenerator()  # listens=False, like weights from before the `listen` family
    async with client(gen) as c:
        async for p in c:
            if p.seq == 1:
                c.user_speaking(True)
            if p.seq == 8:
                break
    assert set(_control_names(gen)) == {None}
    assert gen.exemplars_encoded == []
