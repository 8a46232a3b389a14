"""The streaming engine: batch consistency, causality, rollback, determinism."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import torch

from echoagent.constants import SAMPLES_PER_STEP
from echoagent.generator.base import Control, Exemplar, GeneratorConfig
from echoagent.generator.local import random_engine

SMALL = dict(dim=32, n_layers=2, n_heads=2, n_kv_heads=1, mlp_hidden=48, depth_hidden=32,
             small_tokenizers=True)


@pytest.fixture(scope="module", params=["parallel", "flattened"])
def engine(request: pytest.FixtureRequest):
    """Both patterns: for the properties the streaming machinery must guarantee."""
    return random_engine("tiny", pattern=request.param, seed=0, context_latents=4, **SMALL)


@pytest.fixture(scope="module")
def par_engine():
    """Pattern-agnostic behaviour (sessions, control, config) on the fast pattern only."""
    return random_engine("tiny", pattern="parallel", seed=0, context_latents=4, **SMALL)


def speechy(n_steps: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.arange(n_steps * SAMPLES_PER_STEP) / 24_000
    env = (np.sin(2 * np.pi * 3 * t) > 0).astype(np.float32)
    return (0.3 * env * rng.standard_normal(t.shape)).astype(np.float32)


def run(engine, audio: np.ndarray, config: GeneratorConfig, controls=None):
    s = engine.new_session(config)
    steps = audio.reshape(-1, SAMPLES_PER_STEP)
    chunks = [engine.step(s, a, (controls or {}).get(i)) for i, a in enumerate(steps)]
    return s, chunks


def test_first_packet_after_one_step(par_engine) -> None:
    s = par_engine.new_session(GeneratorConfig(seed=0, ik=False))
    chunk = par_engine.step(s, np.zeros(SAMPLES_PER_STEP, np.float32))
    assert chunk.rotations.shape == (8, 52, 4) and chunk.face.shape == (8, 52)
    assert np.all(np.isfinite(chunk.rotations))
    np.testing.assert_allclose(np.linalg.norm(chunk.rotations, axis=-1), 1.0, atol=1e-4)
    assert set(chunk.timings) >= {"audio_encoder", "model", "decoder", "ik", "face"}
    assert s.steps_done == 1


def test_streaming_codes_equal_batch_argmax(engine) -> None:
    """Greedy streaming generation is a fixed point of the batch (teacher-forced) pass over
    batch-encoded audio: streaming audio encoding, KV cache and sliding window all agree."""
    n = 6  # 12 latents > the 4-latent window
    audio = speechy(n)
    s = engine.new_session(GeneratorConfig(seed=0, temperature=0.0, ik=False, face=False))
    codes = []
    for a in audio.reshape(n, SAMPLES_PER_STEP):
        ac, s.audio_state = engine.audio_tokenizer.encode_step(s.audio_state, torch.from_numpy(a))
        codes.append(engine.generate_codes(s, ac.numpy()))
    motion = np.concatenate(codes)  # (2n, Q, P)
    audio_codes = engine.audio_tokenizer.encode(torch.from_numpy(audio)[None])[0].numpy()
    audio_codes = audio_codes.reshape(2 * n, 10, 2)
    lm = engine.lm
    ids = torch.from_numpy(lm.pattern.build(audio_codes, motion))[None]
    with torch.no_grad():
        logits = lm(ids, torch.from_numpy(motion)[None])[0]
    assert np.array_equal(logits.argmax(-1).numpy(), motion)


def test_outputs_do_not_depend_on_future_audio(engine) -> None:
    cfg = GeneratorConfig(seed=3, ik=False)
    a = speechy(5, seed=1)
    b = a.copy()
    b[3 * SAMPLES_PER_STEP :] = speechy(2, seed=9)
    _, ca = run(engine, a, cfg)
    _, cb = run(engine, b, cfg)
    for x, y in zip(ca[:3], cb[:3], strict=True):
        np.testing.assert_array_equal(x.rotations, y.rotations)
        np.testing.assert_array_equal(x.face, y.face)


def test_rollback_restores_state_exactly(engine) -> None:
    cfg = GeneratorConfig(seed=7, temperature=0.9, top_k=20, ik=False)
    audio = speechy(6, seed=2)
    steps = audio.reshape(6, SAMPLES_PER_STEP)
    s, ref = run(engine, audio, cfg)
    engine.rollback(s, 3)
    assert s.steps_done == 3
    redo = [engine.step(s, a) for a in steps[3:]]
    for x, y in zip(ref[3:], redo, strict=True):
        np.testing.assert_array_equal(x.root_pos, y.root_pos)
        np.testing.assert_array_equal(x.rotations, y.rotations)
        np.testing.assert_array_equal(x.face, y.face)
    # different audio after the rollback point gives a different continuation
    engine.rollback(s, 2)
    other = engine.step(s, speechy(1, seed=11))
    assert not np.array_equal(other.rotations, ref[4].rotations)


def test_rollback_limits(par_engine) -> None:
    cfg = GeneratorConfig(seed=0, max_rollback_steps=2, ik=False, face=False)
    s, _ = run(par_engine, speechy(4), cfg)
    with pytest.raises(ValueError):
        par_engine.rollback(s, 3)
    par_engine.rollback(s, 0)
    assert s.steps_done == 4


def test_seeded_and_independent_sessions(par_engine) -> None:
    audio = speechy(3, seed=4)
    _, a = run(par_engine, audio, GeneratorConfig(seed=1, ik=False))
    _, b = run(par_engine, audio, GeneratorConfig(seed=1, ik=False))
    _, c = run(par_engine, audio, GeneratorConfig(seed=2, ik=False))
    assert all(np.array_equal(x.rotations, y.rotations) for x, y in zip(a, b, strict=True))
    assert not all(np.array_equal(x.rotations, y.rotations) for x, y in zip(a, c, strict=True))


def test_exemplar_conditions_generation_and_rolls_back(par_engine) -> None:
    cfg = GeneratorConfig(seed=0, temperature=0.0, ik=False, face=False)
    audio = speechy(4, seed=5)
    ex = Exemplar("test", np.random.default_rng(0).integers(0, 512, size=(6, 3)))
    ctl = {i: Control(exemplar=ex) for i in range(2, 4)}
    _, plain = run(par_engine, audio, cfg)
    s, cond = run(par_engine, audio, cfg, ctl)
    np.testing.assert_array_equal(plain[1].rotations, cond[1].rotations)
    assert not np.array_equal(plain[3].rotations, cond[3].rotations)
    par_engine.rollback(s, 2)  # back to before the exemplar: the prefix is gone again
    again = [par_engine.step(s, a) for a in audio.reshape(4, SAMPLES_PER_STEP)[2:]]
    np.testing.assert_array_equal(again[1].rotations, plain[3].rotations)


def test_exemplar_strength_scales_only_the_conditioned_steps(par_engine) -> None:
    audio = speechy(4, seed=5)
    ex = Exemplar("test", np.random.default_rng(0).integers(0, 512, size=(6, 3)))
    ctl = {i: Control(exemplar=ex) for i in range(2, 4)}
    outs = {}
    for g in (1.0, 3.0):
        cfg = GeneratorConfig(seed=0, temperature=0.0, ik=False, face=False, exemplar_strength=g)
        outs[g] = run(par_engine, audio, cfg, ctl)[1]
    np.testing.assert_array_equal(outs[1.0][1].rotations, outs[3.0][1].rotations)
    assert not np.array_equal(outs[1.0][3].rotations, outs[3.0][3].rotations)
    with pytest.raises(ValueError, match="exemplar_strength"):
        par_engine.new_session(GeneratorConfig(exemplar_strength=-1.0))


def test_exemplar_guidance(engine) -> None:
    """Classifier-free guidance: scale 0 samples from the unconditioned branch alone, so
    while the exemplar is active it reproduces the run without one; scale 1 is the plain
    conditional; other scales differ, and rollback across the action restores exactly."""
    audio = speechy(5, seed=5)
    ex = Exemplar("test", np.random.default_rng(0).integers(0, 512, size=(6, 3)))
    ctl = {i: Control(exemplar=ex) for i in range(2, 4)}

    def cfg(g: float) -> GeneratorConfig:
        return GeneratorConfig(seed=0, temperature=0.0, ik=False, face=False,
                               exemplar_guidance=g)

    _, plain = run(engine, audio, cfg(1.0))
    _, cond = run(engine, audio, cfg(1.0), ctl)
    _, g0 = run(engine, audio, cfg(0.0), ctl)
    s, g3 = run(engine, audio, cfg(3.0), ctl)
    for t in (2, 3):  # the exemplar's steps
        np.testing.assert_array_equal(g0[t].rotations, plain[t].rotations)
    assert not np.array_equal(cond[3].rotations, plain[3].rotations)
    assert not np.array_equal(g3[3].rotations, cond[3].rotations)
    np.testing.assert_array_equal(g3[1].rotations, cond[1].rotations)  # before the action
    assert s.shadow is None  # dropped with the exemplar
    engine.rollback(s, 2)  # back into the action: the twin context comes back with it
    assert s.shadow is not None
    redo = [engine.step(s, a, ctl.get(3 + i)) for i, a in
            enumerate(audio.reshape(5, SAMPLES_PER_STEP)[3:])]
    for t in range(2):
        np.testing.assert_array_equal(redo[t].rotations, g3[3 + t].rotations)
    batched = engine.new_session(cfg(3.0)), engine.new_session(cfg(1.0))
    outs = [engine.step_batch(list(batched), [a, a], [ctl.get(t), ctl.get(t)])
            for t, a in enumerate(audio.reshape(5, SAMPLES_PER_STEP))]
    np.testing.assert_allclose(outs[3][0].rotations, g3[3].rotations, atol=1e-4)
    np.testing.assert_allclose(outs[3][1].rotations, cond[3].rotations, atol=1e-4)
    with pytest.raises(ValueError, match="exemplar_guidance"):
        engine.new_session(GeneratorConfig(exemplar_guidance=-1.0))


def test_a_control_sets_its_own_exemplar_guidance(par_engine) -> None:
    """``Control.guidance`` overrides the session's exemplar guidance for that exemplar
    (listening is followed at 1 in a session that guides actions at 3), across rollback."""
    audio = speechy(5, seed=6)
    ex = Exemplar("listen", np.random.default_rng(1).integers(0, 512, size=(6, 3)))

    def cfg(g: float) -> GeneratorConfig:
        return GeneratorConfig(seed=0, temperature=0.0, ik=False, face=False,
                               exemplar_guidance=g)

    _, at1 = run(par_engine, audio, cfg(1.0), {i: Control(exemplar=ex) for i in range(1, 4)})
    _, at3 = run(par_engine, audio, cfg(3.0), {i: Control(exemplar=ex) for i in range(1, 4)})
    own = {i: Control(exemplar=ex, guidance=1.0) for i in range(1, 4)}
    s, mine = run(par_engine, audio, cfg(3.0), own)
    for t in range(5):
        np.testing.assert_array_equal(mine[t].rotations, at1[t].rotations)
    assert not np.array_equal(mine[3].rotations, at3[3].rotations)
    s2 = par_engine.new_session(cfg(1.0))
    up = {i: Control(exemplar=ex, guidance=3.0) for i in range(1, 4)}  # and the other way
    steps = audio.reshape(5, SAMPLES_PER_STEP)
    out = [par_engine.step(s2, a, up.get(i)) for i, a in enumerate(steps)]
    for t in range(5):
        np.testing.assert_array_equal(out[t].rotations, at3[t].rotations)
    par_engine.rollback(s2, 3)  # back to step 2, inside the guided stretch
    redo = [par_engine.step(s2, a, up.get(2 + i)) for i, a in enumerate(steps[2:])]
    for t in range(3):
        np.testing.assert_array_equal(redo[t].rotations, at3[2 + t].rotations)
    for bad in (-1.0, float("nan"), True, "3"):
        with pytest.raises(ValueError, match="Control.guidance"):
            Control(exemplar=ex, guidance=bad)  # type: ignore[arg-type]


def test_generator_config_refuses_wrong_types_and_ranges() -> None:
    assert GeneratorConfig(seed=np.int64(3), temperature=0).seed == 3  # numbers of any kind
    for bad in (dict(temperature=None), dict(temperature=float("nan")), dict(seed=1.5),
                dict(seed=True), dict(face="no"), dict(top_k=2.0)):
        with pytest.raises(TypeError, match=next(iter(bad))):
            GeneratorConfig(**bad)  # type: ignore[arg-type]
    for bad in (dict(temperature=-0.1), dict(top_k=-1), dict(max_rollback_steps=-1),
                dict(exemplar_guidance=-1.0), dict(context_seconds=0.0)):
        with pytest.raises(ValueError, match=next(iter(bad))):
            GeneratorConfig(**bad)  # type: ignore[arg-type]


def test_reset_clears_context(par_engine) -> None:
    cfg = GeneratorConfig(seed=0, temperature=0.0, ik=False, face=False)
    audio = speechy(3, seed=6)
    s = par_engine.new_session(cfg)
    fresh = par_engine.new_session(cfg)
    for a in audio.reshape(3, SAMPLES_PER_STEP)[:2]:
        par_engine.step(s, a)
    x = par_engine.step(s, audio[-SAMPLES_PER_STEP:], Control(reset=True))
    par_engine.step(fresh, audio[-SAMPLES_PER_STEP:])
    # the LM context and the decoder history restarted: as long as a fresh session's
    assert int(s.cache.length[0]) == int(fresh.cache.length[0])
    assert s.decode_state.frames_out == fresh.decode_state.frames_out == 8
    assert x.rotations.shape == (8, 52, 4)


def test_context_seconds(par_engine) -> None:
    with pytest.raises(ValueError):
        par_engine.new_session(GeneratorConfig(context_seconds=0.0))
    ppl = par_engine.lm.pattern.positions_per_latent
    assert par_engine.new_session(GeneratorConfig(context_seconds=0.3)).cache.window == 2 * ppl
    assert par_engine.new_session(GeneratorConfig()).cache.window == 4 * ppl  # the trained max


def test_step_batch_matches_single_stepping(engine) -> None:
    """Greedy batched stepping follows the same trajectories as stepping one by one
    (and rollback still works per session afterwards)."""
    cfgs = [GeneratorConfig(seed=i, temperature=0.0, ik=False) for i in range(3)]
    audios = [speechy(4, seed=20 + i).reshape(4, SAMPLES_PER_STEP) for i in range(3)]
    single = [run(engine, a.reshape(-1), c)[1] for a, c in zip(audios, cfgs, strict=True)]
    states = [engine.new_session(c) for c in cfgs]
    batched = [engine.step_batch(states, [a[t] for a in audios]) for t in range(4)]
    for i in range(3):
        for t in range(4):
            np.testing.assert_allclose(batched[t][i].rotations, single[i][t].rotations,
                                       atol=1e-4)
            np.testing.assert_allclose(batched[t][i].face, single[i][t].face)
    engine.rollback(states[1], 1)
    redo = engine.step(states[1], audios[1][3])
    np.testing.assert_allclose(redo.rotations, single[1][3].rotations, atol=1e-4)


def test_fast_decoder_path_matches_the_reference_path_with_rollback(engine) -> None:
    """`reference=True` (the old path: decode the whole history) and the default (only
    the new frames) give the same poses, step by step, through a rollback and re-run,
    and in batched stepping."""
    ref = type(engine)(engine.lm, engine.audio_tokenizer, engine.motion_tokenizer,
                       reference=True)
    audio = speechy(6, seed=5).reshape(6, SAMPLES_PER_STEP)
    cfg = GeneratorConfig(seed=3, ik=False, face=False)
    sa, sb = engine.new_session(cfg), ref.new_session(cfg)
    for i, a in enumerate(audio):
        x, y = engine.step(sa, a), ref.step(sb, a)
        np.testing.assert_allclose(x.rotations, y.rotations, atol=1e-4)
        np.testing.assert_allclose(x.root_pos, y.root_pos, atol=1e-4)
        if i == 3:
            engine.rollback(sa, 2)
            ref.rollback(sb, 2)
    batch = engine.step_batch([engine.new_session(cfg), engine.new_session(cfg)], [audio[0]] * 2)
    single = ref.step(ref.new_session(cfg), audio[0])
    for c in batch:
        np.testing.assert_allclose(c.rotations, single.rotations, atol=1e-4)


# --- 4-frame steps (GeneratorConfig.step_frames) --------------------------------------


def test_four_frame_steps_make_the_motion_of_eight_frame_steps(engine) -> None:
    """The same weights, one latent per step: two 4-frame steps hear what one 8-frame step
    hears (its half of the room tone too) and draw the same codes, so the poses and the
    face equal the 8-frame stream's, frame by frame; batched 4-frame sessions beside an
    8-frame one step as they do alone."""
    audio = speechy(5, seed=8)
    cfg = GeneratorConfig(seed=4)
    _, eight = run(engine, audio, cfg)
    short = replace(cfg, step_frames=4)
    s = engine.new_session(short)
    four = [engine.step(s, a) for a in audio.reshape(-1, SAMPLES_PER_STEP // 2)]
    assert all(c.rotations.shape[0] == 4 and c.face.shape == (4, 52) for c in four)
    for name in ("root_pos", "rotations", "face"):
        np.testing.assert_allclose(np.concatenate([getattr(c, name) for c in four]),
                                   np.concatenate([getattr(c, name) for c in eight]), atol=2e-4)
    a, b = engine.new_session(short), engine.new_session(cfg)
    halves = audio.reshape(-1, SAMPLES_PER_STEP // 2)
    for t in range(4):  # the 8-frame session steps every other tick
        batch = [a, b] if t % 2 == 0 else [a]
        audios = [halves[t], audio.reshape(-1, SAMPLES_PER_STEP)[t // 2]][: len(batch)]
        out = engine.step_batch(batch, audios)
        np.testing.assert_allclose(out[0].rotations, four[t].rotations, atol=2e-4)
        if t % 2 == 0:
            np.testing.assert_allclose(out[1].rotations, eight[t // 2].rotations, atol=2e-4)


def test_four_frame_steps_roll_back_and_refuse_eight_frame_audio(par_engine) -> None:
    cfg = GeneratorConfig(seed=2, step_frames=4, ik=False)
    halves = speechy(3, seed=3).reshape(-1, SAMPLES_PER_STEP // 2)
    s, chunks = par_engine.new_session(cfg), []
    for a in halves:
        chunks.append(par_engine.step(s, a))
    par_engine.rollback(s, 2)
    redo = [par_engine.step(s, a) for a in halves[-2:]]
    for x, y in zip(redo, chunks[-2:], strict=True):
        np.testing.assert_allclose(x.rotations, y.rotations, atol=1e-5)
    from echoagent.generator.local import LocalGenerator

    async def wrong_size() -> None:
        gen = LocalGenerator(engine=par_engine)
        session = await gen.open(cfg)
        await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))

    import anyio

    with pytest.raises(ValueError, match="3200 samples"):
        anyio.run(wrong_size)
    with pytest.raises(ValueError, match="step_frames"):
        GeneratorConfig(step_frames=6)


# --- calm in silence (GeneratorConfig.quiet_temperature) ------------------------------


def test_quiet_temperatures_fall_over_a_quiet_run_and_spare_actions() -> None:
    from echoagent.generator.engine import quiet_temperatures

    cfg = GeneratorConfig(temperature=0.5, quiet_temperature=0.1, quiet_settle_s=0.4)
    silent = np.zeros(SAMPLES_PER_STEP, np.float32)
    loud = speechy(1, seed=1)
    run_len, seen = 0, []
    for _ in range(4):
        temps, run_len = quiet_temperatures(cfg, silent, run_len, acting=False)
        seen += temps
    assert run_len == 8
    assert all(a > b for a, b in zip(seen, seen[1:], strict=False))  # falls, latent by latent
    assert 0.1 < seen[-1] < 0.15 and seen[0] < 0.5  # toward the quiet temperature
    # a loud latent ends the run; an exemplar (action, listening) keeps the temperature
    temps, after = quiet_temperatures(cfg, np.concatenate([silent[:3200], loud[3200:]]), 8,
                                      acting=False)
    assert temps[0] < 0.15 and temps[1] == 0.5 and after == 0
    assert quiet_temperatures(cfg, silent, 5, acting=True) == ([0.5, 0.5], 0)
    # off (quiet = speech temperature), and at once (no settling time)
    assert quiet_temperatures(replace(cfg, quiet_temperature=0.5), silent, 0, False)[0] == [0.5] * 2
    assert quiet_temperatures(replace(cfg, quiet_settle_s=0.0), silent, 0, False)[0] == [0.1] * 2
    # a 4-frame step is one latent: two of them draw what one 8-frame step draws
    four = replace(cfg, step_frames=4)
    a, r = quiet_temperatures(four, silent[:3200], 3, False)
    b, r = quiet_temperatures(four, silent[3200:], r, False)
    assert a + b == quiet_temperatures(cfg, silent, 3, False)[0] and r == 5
    with pytest.raises(ValueError, match="quiet_temperature"):
        GeneratorConfig(quiet_temperature=-0.1)


def test_quiet_run_rolls_back_with_the_session(par_engine) -> None:
    """A rollback restores how long the session has been quiet, so a re-run of the same
    audio samples the same codes."""
    cfg = GeneratorConfig(seed=5, temperature=0.9, quiet_temperature=0.2, ik=False)
    audio = np.concatenate([speechy(2, seed=3), np.zeros(4 * SAMPLES_PER_STEP, np.float32)])
    s, ref = run(par_engine, audio, cfg)
    assert s.quiet_run >= 8
    par_engine.rollback(s, 3)
    redo = [par_engine.step(s, a) for a in audio.reshape(-1, SAMPLES_PER_STEP)[3:]]
    for x, y in zip(ref[3:], redo, strict=True):
        np.testing.assert_array_equal(x.rotations, y.rotations)


def test_the_pose_lowpass_smooths_the_pose_and_leaves_the_draw_alone(par_engine) -> None:
    audio = speechy(8, seed=3)
    raw_s, raw = run(par_engine, audio, GeneratorConfig(seed=4, ik=False, face=False, smoothing_hz=0.0))
    lp_s, lp = run(par_engine, audio, GeneratorConfig(seed=4, ik=False, face=False, smoothing_hz=6.5))
    # the filter follows the decoder: the LM drew the same codes into its context
    assert torch.equal(raw_s.cache.k, lp_s.cache.k)
    r = np.concatenate([c.rotations for c in raw])
    f = np.concatenate([c.rotations for c in lp])
    np.testing.assert_allclose(np.linalg.norm(f, axis=-1), 1.0, atol=1e-4)
    np.testing.assert_allclose(f[0], r[0], atol=1e-5)  # starts at rest on the first frame
    assert not np.allclose(f, r, atol=1e-3)
    def jerk(x: np.ndarray) -> float:
        return float(np.abs(np.diff(x, n=2, axis=0)).mean())

    assert jerk(f) < 0.8 * jerk(r)
    with pytest.raises(ValueError, match="smoothing_hz"):
        GeneratorConfig(smoothing_hz=-1.0)
