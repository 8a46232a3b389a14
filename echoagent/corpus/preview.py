"""Stick-figure previews of motion next to its audio, for checking corpus clips by eye.

Needs matplotlib, which is a development tool here, not a dependency: install it into the
venv to use this (``pip install matplotlib``).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.errors import ConfigurationError
from echoagent.motion.clip import MotionClip
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.skeleton import FINGER_JOINTS, JOINT_NAMES, PARENTS

_BONE_COLOURS = {"left": "tab:blue", "right": "tab:red"}


def _colour(name: str) -> str:
    for side, c in _BONE_COLOURS.items():
        if name.startswith(side):
            return c
    return "black"


def _skipped_joints() -> set[int]:
    """Draw only the index finger and thumb of each hand (enough to read a hand shape)."""
    keep = ("Index", "Thumb")
    return {JOINT_NAMES.index(n) for n in FINGER_JOINTS if not any(k in n for k in keep)}


def _draw_pose(ax: Any, p: npt.NDArray[np.floating], view: str, cx: float, cz: float,
               skip: set[int]) -> None:
    from matplotlib.patches import Circle

    for j, parent in enumerate(PARENTS):
        if parent < 0 or j in skip:
            continue
        a, b = p[parent], p[j]
        if view == "front":
            # Seen from the front the character's left (+X) is on the viewer's right.
            xs, ys = [a[0] - cx, b[0] - cx], [a[1], b[1]]
        else:
            xs, ys = [a[2] - cz, b[2] - cz], [a[1], b[1]]
        ax.plot(xs, ys, color=_colour(JOINT_NAMES[j]), lw=1.6)
    head = p[JOINT_NAMES.index("head")]
    hx = head[0] - cx if view == "front" else head[2] - cz
    ax.add_patch(Circle((hx, head[1] + 0.1), 0.1, fill=False, color="black"))
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlim(-0.9, 0.9)
    ax.set_ylim(-0.05, 2.1)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def render_preview(motion: MotionClip, path: str | Path, frames: Sequence[int] | None = None,
                   audio: npt.NDArray[np.float32] | None = None, title: str = "",
                   views: Sequence[str] = ("front", "side"),
                   marks: Sequence[float] = ()) -> Path:
    """Write a PNG: one row per view (front: X-Y seen from the front, the character's
    left on the viewer's right; side: Z-Y, facing right), one column per frame, and the
    audio waveform underneath with the frames (and `marks`, seconds) marked on it."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as err:  # pragma: no cover - depends on the dev environment
        raise ConfigurationError("rendering previews needs matplotlib: pip install matplotlib") from err
    T = motion.num_frames
    if frames is None:
        frames = [int(v) for v in np.linspace(0, T - 1, 6)]
    pos = forward_kinematics(motion.root_pos, motion.rotations)
    skip = _skipped_joints()
    nrow = len(views) + (1 if audio is not None else 0)
    fig = plt.figure(figsize=(2.2 * len(frames), 3.4 * len(views) + (1.4 if audio is not None else 0)))
    heights = [3.4] * len(views) + ([1.4] if audio is not None else [])
    gs = fig.add_gridspec(nrow, len(frames), height_ratios=heights)
    cx = float(np.mean(pos[:, 0, 0]))
    cz = float(np.mean(pos[:, 0, 2]))
    for r, view in enumerate(views):
        for c, f in enumerate(frames):
            ax = fig.add_subplot(gs[r, c])
            _draw_pose(ax, pos[f], view, cx, cz, skip)
            if r == 0:
                ax.set_title(f"{f / motion.fps:.2f} s", fontsize=9)
            if c == 0:
                ax.set_ylabel(view, fontsize=9)
    if audio is not None:
        ax = fig.add_subplot(gs[-1, :])
        t = np.arange(len(audio)) / SAMPLE_RATE
        step = max(1, len(audio) // 6000)
        ax.plot(t[::step], audio[::step], color="0.3", lw=0.5)
        for m in marks:
            ax.axvline(m, color="tab:green", lw=0.6, alpha=0.6)
        for f in frames:
            ax.axvline(f / FPS, color="tab:orange", lw=1.5)
        ax.set_xlim(0, len(audio) / SAMPLE_RATE)
        ax.set_yticks([])
        ax.set_xlabel("seconds (orange: the frames above)", fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=80)
    plt.close(fig)
    return out


def preview_frames(meta: dict[str, object], num_frames: int, count: int = 6) -> list[int]:
    """Frames worth looking at: inside the action for an episode, on stressed syllables
    for speech (stroke extremes), on beats for music; evenly spaced otherwise."""
    fps = FPS
    picks: list[int] = []
    if "action_start_frame" in meta and meta.get("kind") == "action_episode":
        s, e = int(meta["action_start_frame"]), int(meta["action_end_frame"])  # type: ignore[call-overload]
        picks = [max(0, s - 30)] + [int(v) for v in np.linspace(s + 0.25 * (e - s),
                                                                 s + 0.75 * (e - s), count - 2)]
        picks.append(min(num_frames - 1, e + 15))
    elif "stressed" in meta:
        syl = np.asarray(meta["syllable_times"], dtype=np.float64)
        stressed = syl[np.asarray(meta["stressed"], dtype=bool)]
        idx = np.linspace(0, len(stressed) - 1, min(count, len(stressed))).astype(int)
        picks = [int(round(stressed[i] * fps)) for i in idx] if len(stressed) else []
    elif "beat_times" in meta:
        beats = np.asarray(meta["beat_times"], dtype=np.float64)
        beats = beats[beats * fps < num_frames]
        idx = np.linspace(len(beats) // 4, len(beats) - 1, min(count, len(beats))).astype(int)
        picks = [int(round(beats[i] * fps)) for i in idx]
    if len(picks) < 2:
        picks = [int(v) for v in np.linspace(0, num_frames - 1, count)]
    return [min(num_frames - 1, max(0, p)) for p in picks]


def render_action_sheet(actions: Sequence[str], path: str | Path, seed: int = 0) -> Path:
    """One row per action: four front views through its exemplar variation `seed` and a
    side view at the middle frame."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from echoagent.corpus.clips import exemplar_clip

    fracs = (0.1, 0.4, 0.6, 0.85)
    fig, axes = plt.subplots(len(actions), len(fracs) + 1,
                             figsize=(1.5 * (len(fracs) + 1), 1.75 * len(actions)), squeeze=False)
    skip = _skipped_joints()
    for r, action in enumerate(actions):
        clip = exemplar_clip(action, seed)
        pos = forward_kinematics(clip.root_pos, clip.rotations)
        cx, cz = float(pos[0, 0, 0]), float(pos[0, 0, 2])
        for c, f in enumerate(fracs):
            i = int(f * (clip.num_frames - 1))
            _draw_pose(axes[r, c], pos[i], "front", cx, cz, skip)
            if r == 0:
                axes[r, c].set_title(f"{int(f * 100)} %", fontsize=8)
        _draw_pose(axes[r, -1], pos[int(0.5 * (clip.num_frames - 1))], "side", cx, cz, skip)
        if r == 0:
            axes[r, -1].set_title("side, 50 %", fontsize=8)
        axes[r, 0].set_ylabel(action, fontsize=7)
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=70)
    plt.close(fig)
    return out
