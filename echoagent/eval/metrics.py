"""Motion-quality metrics: FID_k / FID_g, BA_D, BA_G, L1 diversity, idleness.

Positions are world joint positions ``(T, J, 3)`` in metres on the echoagent skeleton
(``echoagent.motion.fk.forward_kinematics(clip.root_pos, clip.rotations)``).

- FID_k / FID_g follow Bailando: hand-crafted kinetic features (per-joint kinetic energy
  and energy expenditure) and geometric features (boolean relations between body parts,
  as a fraction of frames), computed per window, normalised by the reference statistics,
  compared with the Fréchet distance of Gaussians fitted to each set.
- BA_D and BA_G are the paper's beat-alignment scores (appendix H.2), exactly: BA_D
  averages over music beats the Gaussian kernel of the distance to the nearest motion
  deceleration peak; BA_G averages over upper-body joints and audio onsets the kernel of
  the distance to the nearest local minimum of that joint's speed.
- L1 diversity is appendix H.3; idleness is the mean joint speed (m/s), which should be
  low while the avatar listens or the stream is silent.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS
from echoagent.eval.geometry import (
    BODY_JOINTS,
    UPPER_JOINTS,
    J,
    angle_between,
    as_positions,
    joint_speeds,
    to_heading_frame,
)

F64 = npt.NDArray[np.float64]
Positions = npt.ArrayLike
MotionSet = Positions | Sequence[Positions]

DEFAULT_SIGMA_DANCE = 0.1  # s: three 30 fps frames, Bailando's tolerance
DEFAULT_SIGMA_GESTURE = 0.1  # s
WINDOW_FRAMES = 60  # FID windows: 2 s at 30 fps ...
WINDOW_HOP = 30  # ... every 1 s


# --- Fréchet distance -------------------------------------------------------------------


def _sqrt_psd(m: F64) -> F64:
    """Square root of a symmetric positive semi-definite matrix (eigenvalues clipped)."""
    w, v = np.linalg.eigh(0.5 * (m + m.T))
    return (v * np.sqrt(np.clip(w, 0.0, None))) @ v.T


def frechet_distance(
    mu1: npt.ArrayLike, sigma1: npt.ArrayLike, mu2: npt.ArrayLike, sigma2: npt.ArrayLike
) -> float:
    """Fréchet distance between N(mu1, sigma1) and N(mu2, sigma2):
    ``|mu1 - mu2|^2 + tr(S1) + tr(S2) - 2 tr((S1 S2)^{1/2})``.

    ``tr((S1 S2)^{1/2})`` equals ``tr((A S2 A)^{1/2})`` with ``A = S1^{1/2}``; the inner
    matrix is symmetric PSD, so two symmetric eigendecompositions give it stably even for
    singular covariances (no complex parts to discard, unlike a general sqrtm).
    """
    m1, m2 = np.atleast_1d(np.asarray(mu1, np.float64)), np.atleast_1d(np.asarray(mu2, np.float64))
    s1 = np.atleast_2d(np.asarray(sigma1, np.float64))
    s2 = np.atleast_2d(np.asarray(sigma2, np.float64))
    if m1.shape != m2.shape or s1.shape != s2.shape or s1.shape != (m1.size, m1.size):
        raise ValueError(f"shape mismatch: {m1.shape}, {s1.shape} vs {m2.shape}, {s2.shape}")
    a = _sqrt_psd(s1)
    inner = a @ s2 @ a
    w = np.linalg.eigvalsh(0.5 * (inner + inner.T))
    tr_sqrt = float(np.sum(np.sqrt(np.clip(w, 0.0, None))))
    diff = m1 - m2
    value = float(diff @ diff + np.trace(s1) + np.trace(s2) - 2.0 * tr_sqrt)
    return max(value, 0.0)


def feature_stats(features: npt.ArrayLike) -> tuple[F64, F64]:
    """Mean and covariance (rows are samples); one sample gives a zero covariance."""
    f = np.atleast_2d(np.asarray(features, dtype=np.float64))
    mu = f.mean(axis=0)
    if f.shape[0] < 2:
        return mu, np.zeros((f.shape[1], f.shape[1]))
    return mu, np.cov(f, rowvar=False).reshape(f.shape[1], f.shape[1])


# --- features ---------------------------------------------------------------------------


def kinetic_features(positions: Positions, fps: float = FPS) -> F64:
    """Per body joint: mean horizontal kinetic energy, mean vertical kinetic energy and
    mean energy expenditure (|acceleration|), unit mass: ``(3 * 22,)``.

    Positions are taken relative to the first frame's root, so travel counts."""
    p = as_positions(positions)[:, BODY_JOINTS]
    p = p - p[:1, :1]
    if p.shape[0] < 3:
        return np.zeros(3 * len(BODY_JOINTS))
    v = np.diff(p, axis=0) * fps
    a = np.diff(v, axis=0) * fps
    horizontal = 0.5 * np.mean(v[..., 0] ** 2 + v[..., 2] ** 2, axis=0)
    vertical = 0.5 * np.mean(v[..., 1] ** 2, axis=0)
    expenditure = np.mean(np.linalg.norm(a, axis=-1), axis=0)
    return np.stack([horizontal, vertical, expenditure], axis=1).reshape(-1)


def _joint_angle(p: F64, a: str, b: str, c: str) -> F64:
    """Angle at joint b of the chain a-b-c (radians, pi = straight)."""
    return angle_between(p[:, J[a]] - p[:, J[b]], p[:, J[c]] - p[:, J[b]])


GEOMETRIC_FEATURE_NAMES: tuple[str, ...] = (
    "left_hand_above_head", "right_hand_above_head",
    "left_hand_above_shoulder", "right_hand_above_shoulder",
    "left_hand_below_hips", "right_hand_below_hips",
    "left_hand_in_front", "right_hand_in_front",
    "left_hand_behind", "right_hand_behind",
    "left_hand_out_to_side", "right_hand_out_to_side",
    "left_hand_near_head", "right_hand_near_head",
    "hands_far_apart", "hands_together",
    "left_elbow_bent", "right_elbow_bent",
    "left_knee_bent", "right_knee_bent",
    "left_foot_raised", "right_foot_raised",
    "feet_wide_apart", "torso_forward", "torso_back", "torso_sideways",
    "head_down", "head_up", "crouched",
)  # fmt: skip


def geometric_frame_features(positions: Positions) -> F64:
    """Boolean relations between body parts per frame (in the heading frame): (T, 29)."""
    p = to_heading_frame(positions)
    hl, hr = p[:, J["leftHand"]], p[:, J["rightHand"]]
    head, hips = p[:, J["head"]], p[:, J["hips"]]
    sl, sr = p[:, J["leftUpperArm"]], p[:, J["rightUpperArm"]]
    chest = p[:, J["upperChest"]]
    fl, fr = p[:, J["leftFoot"]], p[:, J["rightFoot"]]
    torso = p[:, J["neck"]] - hips
    torso_len = np.maximum(np.linalg.norm(torso, axis=1), 1e-9)
    head_dir = head - p[:, J["neck"]]
    head_len = np.maximum(np.linalg.norm(head_dir, axis=1), 1e-9)
    feats = [
        hl[:, 1] > head[:, 1] + 0.1, hr[:, 1] > head[:, 1] + 0.1,
        hl[:, 1] > sl[:, 1], hr[:, 1] > sr[:, 1],
        hl[:, 1] < hips[:, 1], hr[:, 1] < hips[:, 1],
        hl[:, 2] - chest[:, 2] > 0.25, hr[:, 2] - chest[:, 2] > 0.25,
        hl[:, 2] - hips[:, 2] < -0.1, hr[:, 2] - hips[:, 2] < -0.1,
        hl[:, 0] > sl[:, 0] + 0.3, hr[:, 0] < sr[:, 0] - 0.3,
        np.linalg.norm(hl - head, axis=1) < 0.25, np.linalg.norm(hr - head, axis=1) < 0.25,
        np.linalg.norm(hl - hr, axis=1) > 0.9, np.linalg.norm(hl - hr, axis=1) < 0.2,
        _joint_angle(p, "leftUpperArm", "leftLowerArm", "leftHand") < np.radians(120),
        _joint_angle(p, "rightUpperArm", "rightLowerArm", "rightHand") < np.radians(120),
        _joint_angle(p, "leftUpperLeg", "leftLowerLeg", "leftFoot") < np.radians(150),
        _joint_angle(p, "rightUpperLeg", "rightLowerLeg", "rightFoot") < np.radians(150),
        fl[:, 1] > fr[:, 1] + 0.05, fr[:, 1] > fl[:, 1] + 0.05,
        np.abs(fl[:, 0] - fr[:, 0]) > 0.45,
        torso[:, 2] / torso_len > np.sin(np.radians(12)),
        torso[:, 2] / torso_len < -np.sin(np.radians(8)),
        np.abs(torso[:, 0]) / torso_len > np.sin(np.radians(10)),
        head_dir[:, 2] / head_len > np.sin(np.radians(20)),
        head_dir[:, 2] / head_len < -np.sin(np.radians(15)),
        hips[:, 1] < 0.8,
    ]  # fmt: skip
    return np.stack(feats, axis=1).astype(np.float64)


def geometric_features(positions: Positions) -> F64:
    """Fraction of frames each geometric relation holds: ``(29,)``."""
    return geometric_frame_features(positions).mean(axis=0)


def _clips(motion: MotionSet) -> list[F64]:
    if isinstance(motion, np.ndarray) and motion.ndim == 3:
        return [as_positions(motion)]
    return [as_positions(m) for m in motion]  # type: ignore[union-attr]


def motion_windows(
    motion: MotionSet, size: int = WINDOW_FRAMES, hop: int = WINDOW_HOP
) -> list[F64]:
    """Windows of `size` frames every `hop` frames over each clip (a clip shorter than
    `size` is one window)."""
    out: list[F64] = []
    for clip in _clips(motion):
        if clip.shape[0] <= size:
            out.append(clip)
            continue
        out.extend(clip[s : s + size] for s in range(0, clip.shape[0] - size + 1, hop))
    return out


def _fid(gen: F64, ref: F64, norm: F64 | None = None) -> float:
    """Frechet distance after standardising every feature by ``norm``'s statistics (the
    reference's by default; a per-domain FID passes the pooled reference, so a feature
    that barely varies within one domain does not blow the distance up)."""
    base = ref if norm is None else norm
    mean = base.mean(axis=0)
    std = base.std(axis=0)
    std = np.where(std > 1e-8, std, 1.0)
    g, r = (gen - mean) / std, (ref - mean) / std
    return frechet_distance(*feature_stats(g), *feature_stats(r))


def fid_k(
    generated: MotionSet,
    reference: MotionSet,
    fps: float = FPS,
    window: int = WINDOW_FRAMES,
    hop: int = WINDOW_HOP,
    norm: MotionSet | None = None,
) -> float:
    """FID on kinetic features of windows of the generated vs. the reference motion
    (features standardised by ``norm``'s windows, default the reference's)."""
    def feats(m: MotionSet) -> F64:
        return np.stack([kinetic_features(w, fps) for w in motion_windows(m, window, hop)])

    return _fid(feats(generated), feats(reference), None if norm is None else feats(norm))


def fid_g(
    generated: MotionSet,
    reference: MotionSet,
    window: int = WINDOW_FRAMES,
    hop: int = WINDOW_HOP,
    norm: MotionSet | None = None,
) -> float:
    """FID on geometric features of windows of the generated vs. the reference motion
    (features standardised by ``norm``'s windows, default the reference's)."""
    def feats(m: MotionSet) -> F64:
        return np.stack([geometric_features(w) for w in motion_windows(m, window, hop)])

    return _fid(feats(generated), feats(reference), None if norm is None else feats(norm))


# --- beat alignment ---------------------------------------------------------------------


def _local_maxima(x: F64) -> npt.NDArray[np.int64]:
    """Indices t with x[t] > x[t-1] and x[t] >= x[t+1] (a plateau counts once)."""
    if x.size < 3:
        return np.zeros(0, dtype=np.int64)
    inner = (x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])
    return (np.flatnonzero(inner) + 1).astype(np.int64)


def mean_joint_speed(positions: Positions) -> F64:
    """``v_t = mean_j |p_t - p_{t-1}|`` for t = 1 .. T-1 (paper eq. 38), per frame: (T-1,)."""
    p = as_positions(positions)
    return np.linalg.norm(np.diff(p, axis=0), axis=-1).mean(axis=1)


def motion_beats_dance(positions: Positions) -> npt.NDArray[np.int64]:
    """Frames t where the deceleration ``-a_t = v_t - v_{t+1}`` is a positive local maximum
    (paper eq. 39; v as in eq. 38, so frame t is the middle of the three positions)."""
    v = np.concatenate([[np.nan], mean_joint_speed(positions)])  # v[t] uses p[t] - p[t-1]
    if v.size < 3:
        return np.zeros(0, dtype=np.int64)
    decel = np.full(v.size, -np.inf)
    decel[1:-1] = v[1:-1] - v[2:]  # -a_t for t = 1 .. T-2
    peaks = _local_maxima(np.nan_to_num(decel, neginf=-1e30))
    return peaks[decel[peaks] > 0]


def _gaussian_hits(events_s: F64, beats_s: F64, sigma: float) -> float:
    """Mean over `events_s` of exp(-d^2 / 2 sigma^2), d = distance to the nearest beat."""
    if events_s.size == 0:
        return float("nan")
    if beats_s.size == 0:
        return 0.0
    d = np.min(np.abs(events_s[:, None] - beats_s[None, :]), axis=1)
    return float(np.mean(np.exp(-(d**2) / (2.0 * sigma**2))))


def beat_align_dance(
    positions: Positions,
    music_beats: npt.ArrayLike,
    fps: float = FPS,
    sigma: float = DEFAULT_SIGMA_DANCE,
) -> float:
    """BA_D (paper eq. 40): music beats (s) vs. motion deceleration peaks. NaN without beats."""
    beats = np.asarray(music_beats, dtype=np.float64).reshape(-1)
    motion = motion_beats_dance(positions).astype(np.float64) / fps
    return _gaussian_hits(beats, motion, sigma)


def motion_beats_gesture(positions: Positions, fps: float = FPS) -> list[npt.NDArray[np.int64]]:
    """Per upper-body joint, the frames where its speed is a local minimum (paper eq. 41)."""
    speed = joint_speeds(positions, fps)
    return [_local_maxima(-speed[:, j]) for j in UPPER_JOINTS]


def beat_align_gesture(
    positions: Positions,
    onsets: npt.ArrayLike,
    fps: float = FPS,
    sigma: float = DEFAULT_SIGMA_GESTURE,
) -> float:
    """BA_G (paper eq. 42): audio onsets (s) vs. each upper-body joint's speed minima,
    averaged over joints. NaN without onsets."""
    events = np.asarray(onsets, dtype=np.float64).reshape(-1)
    if events.size == 0:
        return float("nan")
    per_joint = [
        _gaussian_hits(events, minima.astype(np.float64) / fps, sigma)
        for minima in motion_beats_gesture(positions, fps)
    ]
    return float(np.mean(per_joint))


# --- diversity and idleness -------------------------------------------------------------


def l1_diversity(positions: Positions) -> float:
    """Paper eq. 43: mean over frames of sum over joints of |p_t^j - mean_t p^j|_1, with
    the root translation removed (every joint taken relative to the hips)."""
    p = as_positions(positions)
    rel = p - p[:, J["hips"] : J["hips"] + 1]
    dev = np.abs(rel - rel.mean(axis=0, keepdims=True)).sum(axis=(1, 2))
    return float(dev.mean())


def idleness(
    positions: Positions, fps: float = FPS, mask: npt.ArrayLike | None = None
) -> float:
    """Mean joint speed (m/s) over body joints, optionally only over frames where `mask`
    is true (e.g. the silent frames). NaN when no frame is selected."""
    speed = joint_speeds(positions, fps)[:, BODY_JOINTS].mean(axis=1)
    if mask is not None:
        m = np.asarray(mask, dtype=bool).reshape(-1)
        if m.size != speed.size:
            raise ValueError(f"mask has {m.size} frames, motion has {speed.size}")
        speed = speed[m]
    return float(speed.mean()) if speed.size else float("nan")


def silent_frames(
    audio: npt.ArrayLike, sr: int, n_frames: int, fps: float = FPS, threshold_db: float = -45.0
) -> npt.NDArray[np.bool_]:
    """Which motion frames have quiet audio (RMS under `threshold_db` dBFS around them)."""
    a = np.asarray(audio, dtype=np.float64).reshape(-1)
    per = sr / fps
    out = np.ones(n_frames, dtype=bool)
    for t in range(n_frames):
        lo, hi = int(round((t - 0.5) * per)), int(round((t + 0.5) * per))
        seg = a[max(lo, 0) : max(min(hi, a.size), 0)]
        if seg.size:
            out[t] = 10 * np.log10(np.mean(seg**2) + 1e-12) < threshold_db
    return out


__all__ = [
    "DEFAULT_SIGMA_DANCE",
    "DEFAULT_SIGMA_GESTURE",
    "GEOMETRIC_FEATURE_NAMES",
    "beat_align_dance",
    "beat_align_gesture",
    "feature_stats",
    "fid_g",
    "fid_k",
    "frechet_distance",
    "geometric_features",
    "geometric_frame_features",
    "idleness",
    "kinetic_features",
    "l1_diversity",
    "mean_joint_speed",
    "motion_beats_dance",
    "motion_beats_gesture",
    "motion_windows",
    "silent_frames",
    "to_heading_frame",
]
