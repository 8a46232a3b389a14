from __future__ import annotations

import numpy as np
import pytest

from echoagent.motion import rotations as R
from echoagent.motion.clip import MotionClip
from echoagent.motion.resample import StreamingUpsampler, resample_clip, upsample_clip
from echoagent.motion.skeleton import NUM_JOINTS
from echoagent.motion.testing import random_walk_clip


def _same_rot(a: np.ndarray, b: np.ndarray, atol: float = 1e-6) -> None:
    np.testing.assert_allclose(np.abs(np.sum(a * b, axis=-1)), 1.0, atol=atol)


def test_upsample_rule_and_values() -> None:
    clip = random_walk_clip(40, seed=0)
    up = upsample_clip(clip, 2)
    assert up.fps == 60 and up.num_frames == 80
    # Odd output frames are the input frames exactly; even ones are midpoints.
    np.testing.assert_array_equal(up.root_pos[1::2], clip.root_pos)
    np.testing.assert_array_equal(up.rotations[1::2], clip.rotations)
    np.testing.assert_allclose(up.root_pos[2::2], 0.5 * (clip.root_pos[:-1] + clip.root_pos[1:]),
                               atol=1e-6)
    mid = R.quat_slerp(clip.rotations[:-1].astype(np.float64),
                       clip.rotations[1:].astype(np.float64), 0.5)
    _same_rot(up.rotations[2::2], mid)
    # The rotation midpoint is equidistant (slerp, not a lerp of Euler angles).
    a = R.quat_angle(clip.rotations[:-1], up.rotations[2::2])
    b = R.quat_angle(up.rotations[2::2], clip.rotations[1:])
    np.testing.assert_allclose(a, b, atol=1e-3)
    # Frame 0 is held before the stream starts.
    np.testing.assert_array_equal(up.root_pos[0], clip.root_pos[0])
    # Factor 3.
    up3 = upsample_clip(clip, 3)
    assert up3.num_frames == 120 and up3.fps == 90
    np.testing.assert_array_equal(up3.root_pos[2::3], clip.root_pos)
    np.testing.assert_allclose(up3.root_pos[3::3],
                               (2 * clip.root_pos[:-1] + clip.root_pos[1:]) / 3, atol=1e-6)


def test_shortest_path_across_sign_flip() -> None:
    q = R.quat_identity((2, NUM_JOINTS))
    q[1] = R.axis_angle_to_quat(np.tile([0.0, 0.4, 0.0], (NUM_JOINTS, 1)))
    q[1] *= -1.0  # same rotation, opposite sign
    clip = MotionClip(np.zeros((2, 3), np.float32), q.astype(np.float32))
    up = upsample_clip(clip)
    np.testing.assert_allclose(R.quat_angle(up.rotations[2]), 0.2, atol=1e-6)


@pytest.mark.parametrize("chunk", [8, 1, 5])
def test_streaming_equals_offline(chunk: int) -> None:
    clip = random_walk_clip(64, seed=1)
    offline = upsample_clip(clip, 2)
    up = StreamingUpsampler(2)
    outs = [up.push(clip.root_pos[i:i + chunk], clip.rotations[i:i + chunk])
            for i in range(0, 64, chunk)]
    np.testing.assert_array_equal(np.concatenate([o[0] for o in outs]), offline.root_pos)
    np.testing.assert_array_equal(np.concatenate([o[1] for o in outs]), offline.rotations)
    assert outs[0][0].shape == (2 * min(chunk, 64), 3)


def test_streaming_never_reads_the_future_and_rolls_back() -> None:
    clip = random_walk_clip(32, seed=2)
    other = random_walk_clip(32, seed=3)
    a, b = StreamingUpsampler(), StreamingUpsampler()
    ra, _ = a.push(clip.root_pos[:8], clip.rotations[:8])
    rb, _ = b.push(clip.root_pos[:8], clip.rotations[:8])
    np.testing.assert_array_equal(ra, rb)
    # Divergent futures: the already-emitted output cannot change, and the next chunk
    # depends only on the last frame of the previous one.
    snap = a.state()
    fork = a.copy()
    a.push(other.root_pos[8:16], other.rotations[8:16])
    a.set_state(snap)
    r1, q1 = a.push(clip.root_pos[8:16], clip.rotations[8:16])
    r2, q2 = fork.push(clip.root_pos[8:16], clip.rotations[8:16])
    np.testing.assert_array_equal(r1, r2)
    np.testing.assert_array_equal(q1, q2)
    with pytest.raises(ValueError):
        a.push(np.zeros((4, 2)), np.zeros((4, NUM_JOINTS, 4)))


def test_resample_clip_down_and_up() -> None:
    clip = random_walk_clip(61, seed=4, fps=60)
    down = resample_clip(clip, 30)
    assert down.fps == 30 and down.num_frames == 31
    np.testing.assert_allclose(down.root_pos, clip.root_pos[::2], atol=1e-6)
    _same_rot(down.rotations, clip.rotations[::2])
    back = resample_clip(down, 60)
    assert back.num_frames == 61
    np.testing.assert_allclose(back.root_pos[::2], down.root_pos, atol=1e-6)


def test_offline_upsampling_has_no_look_ahead() -> None:
    # Poison every frame after 20: the outputs up to input frame 20 must not notice.
    clip = random_walk_clip(32, seed=5)
    root, rot = clip.root_pos.copy(), clip.rotations.copy()
    root[21:] = np.nan
    rot[21:] = np.nan
    with np.errstate(invalid="ignore"):
        poisoned = upsample_clip(MotionClip(root, rot, clip.fps), 2)
    clean = upsample_clip(clip, 2)
    np.testing.assert_array_equal(poisoned.root_pos[:42], clean.root_pos[:42])
    np.testing.assert_array_equal(poisoned.rotations[:42], clean.rotations[:42])
    assert np.isnan(poisoned.root_pos[42]).all()
