"""The default avatar's body, built from our skeleton: skinned mesh parts and face morphs.

Everything is made here from a few numbers (no asset files): tapered tubes along the bone
chains (torso, neck, arms, legs, palms, fingers, shoes), ellipsoids (head, ears, nose,
eyes, mouth), shells for the eyelids, tubes for brows and lips. The rest pose is our
T-pose (glTF axes: +Y up, facing +Z, left = +X, metres). Skin weights blend smoothly
between neighbouring bones along each chain; the face carries one morph target per ARKit
blendshape (`ARKIT_BLENDSHAPES` order), each a displacement field of the face vertices.

`build_body()` returns the two meshes, `Body.body` (no morphs) and `Body.face` (head,
eyes, lids, brows, lips, mouth, hair: every morph lives here).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.fk import rest_positions
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_INDEX

F64 = npt.NDArray[np.float64]

# Linear-space vertex colours (glTF COLOR_0 is linear).
SKIN = (0.80, 0.52, 0.38)
SHIRT = (0.16, 0.30, 0.45)
TROUSERS = (0.09, 0.09, 0.11)
SHOES = (0.05, 0.04, 0.035)
HAIR = (0.07, 0.04, 0.025)
LIPS = (0.62, 0.25, 0.22)
BROWS = (0.06, 0.035, 0.02)
EYE_WHITE = (0.85, 0.84, 0.82)
IRIS = (0.10, 0.18, 0.28)
PUPIL = (0.01, 0.01, 0.01)
MOUTH = (0.12, 0.02, 0.025)
TEETH = (0.86, 0.84, 0.78)
TONGUE = (0.60, 0.22, 0.22)
LASH = (0.05, 0.03, 0.02)


@dataclass
class Part:
    """One piece of mesh: vertices in the rest pose, triangles, skinning, colour."""

    name: str
    positions: F64  # (N, 3)
    triangles: npt.NDArray[np.int64]  # (M, 3), counter-clockwise seen from outside
    colors: F64  # (N, 3)
    joints: npt.NDArray[np.int64]  # (N, 4)
    weights: F64  # (N, 4), rows sum to 1
    param: F64 = field(default_factory=lambda: np.zeros((0, 2)))  # (N, 2) per-part (u, v)


@dataclass
class MeshData:
    """Parts merged into one primitive (+ morph displacements, face only)."""

    positions: F64
    normals: F64
    colors: F64
    joints: npt.NDArray[np.int64]
    weights: F64
    triangles: npt.NDArray[np.int64]
    morphs: dict[str, F64] = field(default_factory=dict)  # name -> (N, 3) displacement
    part_of_vertex: list[str] = field(default_factory=list)


@dataclass
class Body:
    body: MeshData
    face: MeshData
    eye_center: F64  # midpoint between the eyes, rest pose (for VRM lookAt)


_REST = rest_positions(root=(0.0, HIPS_HEIGHT, 0.0))


def _p(name: str) -> F64:
    return np.asarray(_REST[JOINT_INDEX[name]], dtype=np.float64)


def _j(name: str) -> int:
    return JOINT_INDEX[name]


def _smooth(x: F64 | float, lo: float, hi: float) -> F64:
    """Smoothstep from 0 (x <= lo) to 1 (x >= hi); lo > hi gives the reverse ramp."""
    t = np.clip((np.asarray(x, dtype=np.float64) - lo) / (hi - lo), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _skin(influences: Sequence[tuple[F64, int]], n: int) -> tuple[npt.NDArray[np.int64], F64]:
    """Per-vertex (weight array, joint) influences -> the 4 strongest, normalised."""
    ids = np.array([j for _, j in influences], dtype=np.int64)
    w = np.stack([np.broadcast_to(np.asarray(a, dtype=np.float64), (n,)) for a, _ in influences], axis=1)
    # merge duplicate joints
    uniq = sorted(set(ids.tolist()))
    merged = np.stack([w[:, ids == u].sum(axis=1) for u in uniq], axis=1)
    order = np.argsort(-merged, axis=1, kind="stable")[:, :4]
    top_w = np.take_along_axis(merged, order, axis=1)
    top_j = np.asarray(uniq, dtype=np.int64)[order]
    if top_w.shape[1] < 4:
        pad = 4 - top_w.shape[1]
        top_w = np.pad(top_w, ((0, 0), (0, pad)))
        top_j = np.pad(top_j, ((0, 0), (0, pad)))
    top_w[top_w < 1e-4] = 0.0
    top_w /= top_w.sum(axis=1, keepdims=True)
    # unused slots: joint 0 with weight 0 would duplicate a used hips slot; repeat slot 0's
    # joint only where the weight is zero (the validator accepts zero-weight repeats).
    top_j[top_w == 0.0] = 0
    return top_j, top_w


def _chain_weights(s: F64, boundaries: Sequence[float], joints: Sequence[int], blend: float
                   ) -> list[tuple[F64, int]]:
    """Weights along a chain: segment k (joint ``joints[k]``) owns arc length between
    boundaries k-1 and k; each boundary blends its two neighbours over ``blend`` metres."""
    f = np.zeros_like(s)
    for b in boundaries:
        f += _smooth(s, b - blend / 2, b + blend / 2)
    out: list[tuple[F64, int]] = []
    for k, j in enumerate(joints):
        out.append((np.clip(1.0 - np.abs(f - k), 0.0, 1.0), j))
    return out


def _grid_triangles(rings: int, per_ring: int, closed: bool = True) -> npt.NDArray[np.int64]:
    tris = []
    cols = per_ring if closed else per_ring - 1
    for r in range(rings - 1):
        for k in range(cols):
            a = r * per_ring + k
            b = r * per_ring + (k + 1) % per_ring
            c = a + per_ring
            d = b + per_ring
            tris.append((a, b, d))
            tris.append((a, d, c))
    return np.asarray(tris, dtype=np.int64).reshape(-1, 3)


def _frame(tangent: F64, hint: F64) -> tuple[F64, F64]:
    side = np.cross(hint, tangent)
    if np.linalg.norm(side) < 1e-6:
        side = np.cross(np.array([0.0, 0.0, 1.0]), tangent)
    side /= np.linalg.norm(side)
    up = np.cross(tangent, side)
    return side, up


def _tube(centres: F64, radii: F64, hint: Sequence[float], per_ring: int,
          cap_start: bool = True, cap_end: bool = True) -> tuple[F64, npt.NDArray[np.int64], F64]:
    """A closed tube through ``centres`` (K, 3) with elliptic rings ``radii`` (K, 2)
    (along ``side`` and ``up``, where ``up`` is the hint direction made perpendicular),
    domed caps. Returns positions, triangles and each vertex's arc length (caps: their
    end's)."""
    c = np.asarray(centres, dtype=np.float64)
    r = np.asarray(radii, dtype=np.float64)
    tang = np.gradient(c, axis=0)
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    seg = np.linalg.norm(np.diff(c, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    hint_v = np.asarray(hint, dtype=np.float64)
    ring_c, ring_r, ring_t, ring_s, ring_frames = [], [], [], [], []
    dome = (0.55, 0.85, 0.97)  # cap ring offsets (fraction of radius) and radius scales
    if cap_start:
        for f in reversed(dome):
            ring_c.append(c[0] - tang[0] * f * r[0].mean())
            ring_r.append(r[0] * math.sqrt(1 - f * f))
            ring_t.append(tang[0])
            ring_s.append(0.0)
    for i in range(len(c)):
        ring_c.append(c[i])
        ring_r.append(r[i])
        ring_t.append(tang[i])
        ring_s.append(arc[i])
    if cap_end:
        for f in dome:
            ring_c.append(c[-1] + tang[-1] * f * r[-1].mean())
            ring_r.append(r[-1] * math.sqrt(1 - f * f))
            ring_t.append(tang[-1])
            ring_s.append(arc[-1])
    ang = np.linspace(0.0, 2.0 * math.pi, per_ring, endpoint=False)
    pos = []
    for cc, rr, tt in zip(ring_c, ring_r, ring_t, strict=True):
        side, up = _frame(tt, hint_v)
        ring_frames.append((side, up))
        pos.append(cc + np.outer(np.cos(ang) * rr[0], side) + np.outer(np.sin(ang) * rr[1], up))
    positions = np.concatenate(pos)
    tris = _grid_triangles(len(ring_c), per_ring)
    n_rings = len(ring_c)
    s = np.repeat(np.asarray(ring_s), per_ring)
    # poles
    extra = []
    if cap_start:
        extra.append((c[0] - tang[0] * r[0].mean(), 0, True))
    if cap_end:
        extra.append((c[-1] + tang[-1] * r[-1].mean(), n_rings - 1, False))
    for pole, ring, is_start in extra:
        idx = len(positions)
        positions = np.vstack([positions, pole])
        s = np.append(s, 0.0 if is_start else arc[-1])
        base = ring * per_ring
        fan = [(idx, base + (k + 1) % per_ring, base + k) if is_start
               else (idx, base + k, base + (k + 1) % per_ring) for k in range(per_ring)]
        tris = np.vstack([tris, np.asarray(fan, dtype=np.int64)])
    tris = _outward(positions, tris, c)
    return positions, tris, s


def _outward(positions: F64, tris: npt.NDArray[np.int64], axis_points: F64) -> npt.NDArray[np.int64]:
    """Flip triangles whose normal points towards the nearest axis point (inward)."""
    a, b, cc = positions[tris[:, 0]], positions[tris[:, 1]], positions[tris[:, 2]]
    n = np.cross(b - a, cc - a)
    centre = (a + b + cc) / 3
    d = np.linalg.norm(centre[:, None, :] - axis_points[None, :, :], axis=2)
    nearest = axis_points[np.argmin(d, axis=1)]
    inward = np.einsum("ij,ij->i", n, centre - nearest) < 0
    out = tris.copy()
    out[inward] = out[inward][:, [0, 2, 1]]
    return out


def _ellipsoid(centre: npt.ArrayLike, radii: npt.ArrayLike, rings: int, per_ring: int
               ) -> tuple[F64, npt.NDArray[np.int64], F64]:
    """UV ellipsoid, poles on +-Y. Returns positions, triangles, unit directions."""
    theta = np.linspace(0.0, math.pi, rings + 1)[1:-1]
    phi = np.linspace(0.0, 2 * math.pi, per_ring, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    d = np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)], axis=-1).reshape(-1, 3)
    d = np.vstack([d, [[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]])
    pos = np.asarray(centre) + d * np.asarray(radii)
    tris = _grid_triangles(rings - 1, per_ring)
    top, bottom = len(d) - 2, len(d) - 1
    last = (rings - 2) * per_ring
    fan_top = [(top, k, (k + 1) % per_ring) for k in range(per_ring)]
    fan_bot = [(bottom, last + (k + 1) % per_ring, last + k) for k in range(per_ring)]
    tris = np.vstack([tris, fan_top, fan_bot]).astype(np.int64)
    tris = _outward(pos, tris, np.asarray([centre], dtype=np.float64))
    return pos, tris, d


def _part(name: str, pos: F64, tris: npt.NDArray[np.int64], color: F64 | Sequence[float],
          influences: Sequence[tuple[F64, int]], param: F64 | None = None) -> Part:
    n = len(pos)
    joints, weights = _skin(influences, n)
    col = np.broadcast_to(np.asarray(color, dtype=np.float64), (n, 3)).copy()
    return Part(name, pos, tris, col, joints, weights,
                np.zeros((n, 2)) if param is None else param)


# -- body --------------------------------------------------------------------------------


def _torso() -> Part:
    # (height, half-width x, half-depth z, z offset)
    profile = np.array([
        (0.84, 0.135, 0.095, 0.0), (0.90, 0.160, 0.105, 0.0), (0.97, 0.160, 0.100, 0.0),
        (1.04, 0.145, 0.095, 0.005), (1.12, 0.150, 0.100, 0.01), (1.20, 0.165, 0.110, 0.015),
        (1.28, 0.175, 0.110, 0.012), (1.34, 0.185, 0.100, 0.005), (1.385, 0.165, 0.085, 0.0),
        (1.415, 0.095, 0.065, 0.0), (1.43, 0.055, 0.050, 0.0),
    ])
    centres = np.stack([np.zeros(len(profile)), profile[:, 0], profile[:, 3]], axis=1)
    pos, tris, _ = _tube(centres, profile[:, [1, 2]], hint=(0, 0, 1), per_ring=36)
    y, ax = pos[:, 1], np.abs(pos[:, 0])
    chain = _chain_weights(y, [1.0, 1.11, 1.23, 1.41],
                           [_j("hips"), _j("spine"), _j("chest"), _j("upperChest"), _j("neck")], 0.06)
    shoulder = _smooth(ax, 0.08, 0.16) * _smooth(y, 1.24, 1.34)
    left = (pos[:, 0] > 0).astype(np.float64)
    infl = [(w * (1 - shoulder), j) for w, j in chain]
    infl += [(shoulder * left, _j("leftShoulder")), (shoulder * (1 - left), _j("rightShoulder"))]
    color = np.where((y < 0.87)[:, None], TROUSERS, SHIRT)
    return _part("torso", pos, tris, color, infl)


def _limb(name: str, joints: Sequence[str], start: F64, end: F64, radii: Sequence[tuple[float, float]],
          hint: Sequence[float], parent: str | None, colors: Callable[[F64], F64], per_ring: int = 18,
          blend: float = 0.05, steps: int = 26) -> Part:
    """A tube from ``start`` through the chain's joints to ``end``; radii are sampled at
    evenly spaced fractions of the length."""
    pts = [start] + [_p(j) for j in joints[1:]] + [end]
    pts_a = np.asarray(pts)
    seg = np.linalg.norm(np.diff(pts_a, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    total = cum[-1]
    s = np.linspace(0.0, total, steps)
    centres = np.stack([np.interp(s, cum, pts_a[:, k]) for k in range(3)], axis=1)
    rr = np.asarray(radii, dtype=np.float64)
    frac = np.linspace(0.0, 1.0, len(rr))
    ring_r = np.stack([np.interp(s / total, frac, rr[:, k]) for k in range(2)], axis=1)
    pos, tris, arc = _tube(centres, ring_r, hint=hint, per_ring=per_ring)
    start_to_first = float(np.linalg.norm(_p(joints[0]) - start))
    boundaries = [start_to_first] if parent is not None else []
    boundaries += [float(c) for c in cum[1:-1]]
    chain_joints = ([_j(parent)] if parent is not None else []) + [_j(j) for j in joints]
    infl = _chain_weights(arc, boundaries, chain_joints, blend)
    return _part(name, pos, tris, colors(arc / total), infl)


def _solid(color: Sequence[float]) -> Callable[[F64], F64]:
    return lambda t: np.broadcast_to(np.asarray(color, dtype=np.float64), (len(t), 3)).copy()


def _sleeve(t: F64) -> F64:
    return np.where((t < 0.28)[:, None], SHIRT, SKIN)


def _arm(side: str, sign: float) -> Part:
    start = _p(f"{side}UpperArm") + np.array([-sign * 0.05, -0.005, 0.0])
    end = _p(f"{side}Hand")
    return _limb(f"{side}_arm", [f"{side}UpperArm", f"{side}LowerArm", f"{side}Hand"],
                 start, end, [(0.055, 0.05), (0.047, 0.045), (0.04, 0.038), (0.036, 0.034),
                              (0.033, 0.03), (0.026, 0.022)],
                 hint=(0, 1, 0), parent=f"{side}Shoulder", colors=_sleeve, per_ring=18)


def _palm(side: str, sign: float) -> Part:
    hand = _p(f"{side}Hand")
    start = hand + np.array([-sign * 0.01, 0.0, 0.005])
    end = hand + np.array([sign * 0.085, 0.0, 0.008])
    s = np.linspace(0.0, 1.0, 8)
    centres = start + np.outer(s, end - start)
    radii = np.stack([0.030 + 0.016 * np.sin(np.pi * np.clip(s * 1.3, 0, 1)),
                      0.013 + 0.004 * np.sin(np.pi * s)], axis=1)
    pos, tris, arc = _tube(centres, radii, hint=(0, 1, 0), per_ring=16)
    infl = _chain_weights(arc, [0.012], [_j(f"{side}LowerArm"), _j(f"{side}Hand")], 0.02)
    return _part(f"{side}_palm", pos, tris, SKIN, infl)


def _finger(side: str, finger: str, sign: float) -> Part:
    names = (["Metacarpal", "Proximal", "Distal"] if finger == "Thumb"
             else ["Proximal", "Intermediate", "Distal"])
    joints = [f"{side}{finger}{n}" for n in names]
    first, last = _p(joints[0]), _p(joints[-1])
    prev = _p(joints[-2])
    end = last + (last - prev) / np.linalg.norm(last - prev) * (0.024 if finger != "Little" else 0.02)
    start = first - (_p(joints[1]) - first) * 0.25 if finger != "Thumb" else first
    r = 0.0105 if finger == "Thumb" else (0.0085 if finger != "Little" else 0.0072)
    return _limb(f"{side}_{finger.lower()}", joints, start, end,
                 [(r, r * 0.9), (r * 0.92, r * 0.85), (r * 0.82, r * 0.78)],
                 hint=(0, 1, 0), parent=f"{side}Hand", colors=_solid(SKIN), per_ring=8,
                 blend=0.012, steps=12)


def _leg(side: str, sign: float) -> Part:
    start = _p(f"{side}UpperLeg") + np.array([0.0, 0.04, 0.0])
    end = _p(f"{side}Foot") + np.array([0.0, -0.01, 0.0])
    return _limb(f"{side}_leg", [f"{side}UpperLeg", f"{side}LowerLeg", f"{side}Foot"], start, end,
                 [(0.085, 0.085), (0.075, 0.078), (0.06, 0.062), (0.052, 0.054), (0.055, 0.056),
                  (0.045, 0.046), (0.036, 0.037)],
                 hint=(0, 0, 1), parent="hips", colors=_solid(TROUSERS), per_ring=20, blend=0.07)


def _shoe(side: str, sign: float) -> Part:
    foot = _p(f"{side}Foot")
    z = np.linspace(-0.055, 0.19, 14)
    centres = np.stack([np.full_like(z, foot[0]), np.full_like(z, 0.04) - 0.01 * _smooth(z, 0.05, 0.18),
                        z], axis=1)
    width = 0.035 + 0.012 * np.sin(np.pi * np.clip((z + 0.055) / 0.22, 0, 1))
    height = 0.035 - 0.012 * _smooth(z, 0.0, 0.19)
    pos, tris, _ = _tube(centres, np.stack([width, height], axis=1), hint=(0, 1, 0), per_ring=16)
    w_toes = _smooth(pos[:, 2], 0.10, 0.15)
    infl = [(1 - w_toes, _j(f"{side}Foot")), (w_toes, _j(f"{side}Toes"))]
    return _part(f"{side}_shoe", pos, tris, SHOES, infl)


def _neck() -> Part:
    neck, head = _p("neck"), _p("head")
    centres = np.stack([np.zeros(8), np.linspace(neck[1] - 0.02, head[1] + 0.03, 8), np.full(8, -0.005)], axis=1)
    radii = np.stack([np.linspace(0.055, 0.045, 8), np.linspace(0.052, 0.045, 8)], axis=1)
    pos, tris, _ = _tube(centres, radii, hint=(0, 0, 1), per_ring=20, cap_start=False, cap_end=False)
    w_head = _smooth(pos[:, 1], head[1] - 0.02, head[1] + 0.02)
    return _part("neck", pos, tris, SKIN, [(1 - w_head, _j("neck")), (w_head, _j("head"))])


# -- face --------------------------------------------------------------------------------

HEAD_OFFSET = np.array([0.0, 0.085, 0.012])  # head ellipsoid centre, from the head joint
HEAD_RADII = np.array([0.082, 0.108, 0.095])
EYE_RADIUS = 0.0125


def _head_centre() -> F64:
    return np.asarray(_p("head") + HEAD_OFFSET, dtype=np.float64)


def _on_head(x: float, y: float, out: float = 0.0) -> F64:
    """The front surface point of the head ellipsoid at local (x, y), pushed out."""
    rx, ry, rz = HEAD_RADII
    z = rz * math.sqrt(max(0.0, 1.0 - (x / rx) ** 2 - (y / ry) ** 2))
    return np.asarray(_head_centre() + np.array([x, y, z + out]), dtype=np.float64)


def _eye_centre(sign: float) -> F64:
    return _on_head(sign * 0.031, 0.012, out=-0.0055)


def _mouth_centre() -> F64:
    return _on_head(0.0, -0.058)


def _head_only(pos: F64) -> list[tuple[F64, int]]:
    return [(np.ones(len(pos)), _j("head"))]


def _head() -> Part:
    pos, tris, _ = _ellipsoid(_head_centre(), HEAD_RADII, rings=34, per_ring=44)
    w_neck = _smooth(pos[:, 1], _p("head")[1] + 0.0, _p("head")[1] - 0.04) * _smooth(pos[:, 2], 0.03, -0.02)
    return _part("head", pos, tris, SKIN, [(1 - w_neck, _j("head")), (w_neck, _j("neck"))])


def _hair() -> Part:
    c = _head_centre() + np.array([0.0, 0.004, -0.004])
    pos, tris, d = _ellipsoid(c, HEAD_RADII * np.array([1.07, 1.06, 1.07]), rings=30, per_ring=40)
    front = np.clip(d[:, 2], 0.0, 1.0)
    back = np.clip(-d[:, 2], 0.0, 1.0)
    keep_v = d[:, 1] > 0.32 * front - 0.55 * back + 0.05 * (1 - front - back)
    keep = keep_v[tris].all(axis=1)
    used = np.unique(tris[keep])
    remap = -np.ones(len(pos), dtype=np.int64)
    remap[used] = np.arange(len(used))
    return _part("hair", pos[used], remap[tris[keep]], HAIR, _head_only(pos[used]))


def _ear(sign: float) -> Part:
    c = _head_centre() + np.array([sign * 0.08, -0.005, -0.005])
    pos, tris, _ = _ellipsoid(c, (0.012, 0.028, 0.018), rings=8, per_ring=12)
    return _part(f"ear_{'l' if sign > 0 else 'r'}", pos, tris, SKIN, _head_only(pos))


def _nose() -> Part:
    c = _on_head(0.0, -0.018, out=-0.004)
    pos, tris, _ = _ellipsoid(c, (0.012, 0.022, 0.017), rings=10, per_ring=14)
    return _part("nose", pos, tris, SKIN, _head_only(pos))


def _eyeball(sign: float) -> Part:
    c = _eye_centre(sign)
    pos, tris, d = _ellipsoid(c, (EYE_RADIUS,) * 3, rings=16, per_ring=20)
    # the ellipsoid's rings run around Y; the iris is around +Z: colour by angle from +Z
    ang = np.arccos(np.clip(d[:, 2], -1, 1))
    color = np.where((ang < 0.22)[:, None], PUPIL, np.where((ang < 0.5)[:, None], IRIS, EYE_WHITE))
    return _part(f"eye_{'l' if sign > 0 else 'r'}", pos, tris, color, _head_only(pos))


# Eyelid shells: polar angle theta from +Y (0 = top) at azimuth phi around the front.
UPPER_OPEN, UPPER_CLOSED, UPPER_WIDE = 1.12, 2.16, 0.88
LOWER_OPEN, LOWER_SQUINT = 2.06, 1.78
_LID_PHI = np.linspace(-1.75, 1.75, 15)
_LID_ROWS = 7


def _lid_dir(theta: F64, phi: F64) -> F64:
    return np.stack([np.sin(theta) * np.sin(phi), np.cos(theta), np.sin(theta) * np.cos(phi)], axis=-1)


def _lid(sign: float, upper: bool) -> Part:
    c = _eye_centre(sign)
    radius = EYE_RADIUS * (1.16 if upper else 1.10)
    v = np.linspace(0.3, 1.0, _LID_ROWS)  # 0.3: the shell's far end (inside the head), 1: the edge
    vv, pp = np.meshgrid(v, _LID_PHI, indexing="ij")
    theta = vv * UPPER_OPEN if upper else math.pi - vv * (math.pi - LOWER_OPEN)
    pos = (c + radius * _lid_dir(theta, pp)).reshape(-1, 3)
    tris = _grid_triangles(_LID_ROWS, len(_LID_PHI), closed=False)
    tris = _outward(pos, tris, np.asarray([c]))
    color = np.where((vv.reshape(-1) > 0.99)[:, None], LASH, SKIN)
    param = np.stack([vv.reshape(-1), pp.reshape(-1)], axis=1)
    side = "l" if sign > 0 else "r"
    return _part(f"lid_{'upper' if upper else 'lower'}_{side}", pos, tris, color, _head_only(pos), param)


def _brow(sign: float) -> Part:
    u = np.linspace(0.0, 1.0, 7)  # 0 = inner end, 1 = outer end
    x = sign * (0.011 + 0.038 * u)
    y = 0.036 + 0.007 * np.sin(np.pi * np.clip(u * 1.1, 0, 1)) - 0.004 * u
    centres = np.stack([_on_head(float(a), float(b), out=0.0025) for a, b in zip(x, y, strict=True)])
    radii = np.stack([0.0042 - 0.0018 * u, 0.0024 - 0.0008 * u], axis=1)
    pos, tris, arc = _tube(centres, radii, hint=(0, 0, 1), per_ring=8)
    uu = arc / arc.max()
    return _part(f"brow_{'l' if sign > 0 else 'r'}", pos, tris, BROWS, _head_only(pos),
                 np.stack([uu, np.zeros_like(uu)], axis=1))


MOUTH_HALF_WIDTH = 0.026


def _lip(upper: bool) -> Part:
    u = np.linspace(-1.0, 1.0, 17)
    m = _mouth_centre()
    x = u * MOUTH_HALF_WIDTH
    bow = 0.0016 * np.cos(u * np.pi / 2)
    y = (0.0036 + bow) if upper else (-0.0042 - 0.8 * bow)
    centres = np.stack([_on_head(float(a), float(m[1] - _head_centre()[1] + b), out=0.0035)
                        for a, b in zip(x, np.broadcast_to(y, u.shape), strict=True)])
    thick = (0.0042 if upper else 0.0052) * (0.45 + 0.55 * np.cos(u * np.pi / 2))
    pos, tris, arc = _tube(centres, np.stack([thick, thick * 0.8 + 0.0008], axis=1), hint=(0, 0, 1),
                           per_ring=10)
    uu = (pos[:, 0] - m[0]) / MOUTH_HALF_WIDTH
    return _part("lip_upper" if upper else "lip_lower", pos, tris, LIPS, _head_only(pos),
                 np.stack([np.clip(uu, -1.2, 1.2), np.zeros_like(uu)], axis=1))


def _mouth_bag() -> Part:
    m = _mouth_centre()
    pos, tris, _ = _ellipsoid(m + np.array([0.0, -0.001, -0.0055]), (0.0235, 0.0075, 0.0078), rings=10, per_ring=20)
    return _part("mouth", pos, tris, MOUTH, _head_only(pos))


def _teeth() -> Part:
    m = _mouth_centre()
    u = np.linspace(-1.0, 1.0, 9)
    centres = np.stack([_on_head(float(a), float(m[1] - _head_centre()[1]) + 0.0028, out=0.0022)
                        for a in u * 0.017])
    pos, tris, _ = _tube(centres, np.stack([np.full(9, 0.0024), np.full(9, 0.0012)], axis=1),
                         hint=(0, 1, 0), per_ring=8)
    return _part("teeth", pos, tris, TEETH, _head_only(pos))


def _tongue() -> Part:
    m = _mouth_centre()
    pos, tris, _ = _ellipsoid(m + np.array([0.0, -0.004, -0.007]), (0.013, 0.0035, 0.011), rings=8, per_ring=14)
    return _part("tongue", pos, tris, TONGUE, _head_only(pos))


# -- morphs --------------------------------------------------------------------------------

JAW_ANGLE = 0.32  # radians at jawOpen = 1
EYE_LOOK = {"Up": (-0.38, 0.0), "Down": (0.34, 0.0), "In": (0.0, -0.42), "Out": (0.0, 0.42)}


def _rot_x(angle: float) -> F64:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _rot_y(angle: float) -> F64:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


class _Face:
    """Face vertices with their part names, and the masks the morphs are built from."""

    def __init__(self, mesh: MeshData, params: F64) -> None:
        self.p = mesh.positions
        self.part = np.asarray(mesh.part_of_vertex)
        self.param = params
        self.n = len(self.p)
        self.head_c = _head_centre()
        self.mouth = _mouth_centre()
        self.local = self.p - self.head_c

    def of(self, *names: str) -> F64:
        return np.isin(self.part, names).astype(np.float64)

    def side(self, sign: float) -> F64:
        """1 on the character's left (sign +1: +X) half, smoothly 0 on the other."""
        return _smooth(sign * (self.p[:, 0] - self.mouth[0]), -0.004, 0.004)

    def jaw_mask(self) -> F64:
        skin = self.of("head") * _smooth(self.p[:, 1], self.mouth[1] + 0.001, self.mouth[1] - 0.014) \
            * _smooth(self.local[:, 2], 0.0, 0.05) * _smooth(np.abs(self.local[:, 0]), 0.075, 0.045)
        lower_mouth = self.of("mouth") * _smooth(self.p[:, 1], self.mouth[1] + 0.001, self.mouth[1] - 0.003)
        return skin + self.of("lip_lower", "tongue") + lower_mouth

    def rotate(self, mask: F64, rot: F64, pivot: F64) -> F64:
        moved = (self.p - pivot) @ rot.T + pivot
        return (moved - self.p) * mask[:, None]

    def corner(self, sign: float) -> F64:
        """Lip vertices near one corner (u -> +-1), with the skin right around it."""
        u = self.param[:, 0]
        lips = self.of("lip_upper", "lip_lower") * _smooth(sign * u, 0.15, 1.0)
        d = np.linalg.norm(self.p - (self.mouth + np.array([sign * MOUTH_HALF_WIDTH, 0, 0])), axis=1)
        skin = self.of("head") * _smooth(d, 0.022, 0.004)
        return lips + skin

    def lid(self, sign: float, upper: bool, theta_to: float) -> F64:
        side = "l" if sign > 0 else "r"
        mask = self.of(f"lid_{'upper' if upper else 'lower'}_{side}")
        v, phi = self.param[:, 0], self.param[:, 1]
        radius = EYE_RADIUS * (1.16 if upper else 1.10)
        if upper:
            now, to = v * UPPER_OPEN, v * theta_to
        else:
            now = math.pi - v * (math.pi - LOWER_OPEN)
            to = math.pi - v * (math.pi - theta_to)
        return radius * (_lid_dir(to, phi) - _lid_dir(now, phi)) * mask[:, None]

    def build(self) -> dict[str, F64]:
        m: dict[str, F64] = {}
        zero = np.zeros((self.n, 3))
        ex, ey, ez = np.eye(3)
        pivot = self.head_c + np.array([0.0, -0.028, -0.035])
        jaw = self.jaw_mask()
        m["jawOpen"] = self.rotate(jaw, _rot_x(JAW_ANGLE), pivot)
        m["jawForward"] = jaw[:, None] * ez * 0.008
        m["jawLeft"] = jaw[:, None] * ex * 0.008
        m["jawRight"] = -jaw[:, None] * ex * 0.008
        lower = self.of("lip_lower")
        upper = self.of("lip_upper")
        m["mouthClose"] = -0.9 * m["jawOpen"] * lower[:, None]
        u = self.param[:, 0]
        lips = upper + lower
        centre = 1 - np.clip(u * u, 0, 1)
        m["mouthFunnel"] = (lips[:, None] * (-self.local * np.array([0.22, 0, 0]) + ez * 0.005)
                            + (upper - lower)[:, None] * ey * 0.0045 * centre[:, None])
        m["mouthPucker"] = lips[:, None] * (-(self.p - self.mouth) * np.array([0.45, 0.1, 0]) + ez * 0.008)
        mouth_all = lips + self.of("mouth", "teeth", "tongue")
        m["mouthLeft"] = mouth_all[:, None] * ex * 0.009
        m["mouthRight"] = -mouth_all[:, None] * ex * 0.009
        for name, sign in (("Left", 1.0), ("Right", -1.0)):
            corner = self.corner(sign)
            m[f"mouthSmile{name}"] = corner[:, None] * (ey * 0.006 + ex * sign * 0.004 - ez * 0.002)
            m[f"mouthFrown{name}"] = corner[:, None] * (-ey * 0.006 + ex * sign * 0.001)
            m[f"mouthDimple{name}"] = corner[:, None] * (ex * sign * 0.003 - ez * 0.004)
            m[f"mouthStretch{name}"] = corner[:, None] * (ex * sign * 0.007 - ey * 0.002)
            side = self.side(sign)
            m[f"mouthPress{name}"] = (side * upper)[:, None] * -ey * 0.0018 + (side * lower)[:, None] * ey * 0.0018
            m[f"mouthLowerDown{name}"] = (side * lower * centre)[:, None] * -ey * 0.007
            m[f"mouthUpperUp{name}"] = (side * upper * centre)[:, None] * ey * 0.006
        m["mouthRollLower"] = lower[:, None] * (-ez * 0.004 + ey * 0.002)
        m["mouthRollUpper"] = upper[:, None] * (-ez * 0.004 - ey * 0.002)
        chin = self.of("head") * _smooth(self.p[:, 1], self.mouth[1] - 0.01, self.mouth[1] - 0.03) \
            * _smooth(self.local[:, 2], 0.03, 0.07) * _smooth(np.abs(self.local[:, 0]), 0.04, 0.015)
        m["mouthShrugLower"] = (lower + chin)[:, None] * ey * 0.004
        m["mouthShrugUpper"] = upper[:, None] * ey * 0.0035
        cheek_outward = self.local / np.linalg.norm(self.local, axis=1, keepdims=True)
        for name, sign in (("Left", 1.0), ("Right", -1.0)):
            ctr = self.head_c + np.array([sign * 0.045, -0.035, 0.06])
            d = np.linalg.norm(self.p - ctr, axis=1)
            cheek = self.of("head") * _smooth(d, 0.04, 0.0)
            m.setdefault("cheekPuff", zero.copy())
            m["cheekPuff"] = m["cheekPuff"] + cheek[:, None] * cheek_outward * 0.011
            upper_cheek = self.of("head") * _smooth(
                np.linalg.norm(self.p - (self.head_c + np.array([sign * 0.036, -0.008, 0.075])), axis=1), 0.025, 0.0)
            m[f"cheekSquint{name}"] = upper_cheek[:, None] * (ey * 0.004 + ez * 0.001)
            nose_side = self.of("nose") * _smooth(sign * self.p[:, 0], -0.002, 0.008)
            nose_skin = self.of("head") * _smooth(
                np.linalg.norm(self.p - (self.head_c + np.array([sign * 0.014, -0.02, 0.09])), axis=1), 0.015, 0.0)
            m[f"noseSneer{name}"] = (nose_side + nose_skin)[:, None] * (ey * 0.004 - ez * 0.001)
        m["tongueOut"] = self.of("tongue")[:, None] * (ez * 0.024 - ey * 0.004)
        # eyes
        for name, sign in (("Left", 1.0), ("Right", -1.0)):
            which = "l" if sign > 0 else "r"
            eye = self.of(f"eye_{which}")
            c = _eye_centre(sign)
            for look, (ax_x, ax_y) in EYE_LOOK.items():
                yaw = ax_y * sign  # "out" is +X for the left eye, -X for the right
                rot = _rot_y(yaw) @ _rot_x(ax_x)
                m[f"eyeLook{look}{name}"] = self.rotate(eye, rot, c)
            m[f"eyeBlink{name}"] = self.lid(sign, True, UPPER_CLOSED)
            m[f"eyeWide{name}"] = self.lid(sign, True, UPPER_WIDE)
            m[f"eyeSquint{name}"] = self.lid(sign, False, LOWER_SQUINT) + self.lid(sign, True, UPPER_OPEN + 0.15)
            brow = self.of(f"brow_{which}")
            t = self.param[:, 0]
            m[f"browDown{name}"] = brow[:, None] * (-ey * 0.0055 - ex * sign * 0.0015)
            m[f"browOuterUp{name}"] = (brow * _smooth(t, 0.2, 1.0))[:, None] * ey * 0.0075
        inner = (self.of("brow_l", "brow_r") * _smooth(self.param[:, 0], 0.8, 0.0))
        m["browInnerUp"] = inner[:, None] * (ey * 0.008)
        missing = set(ARKIT_BLENDSHAPES) - set(m)
        assert not missing, missing
        return {name: m[name] for name in ARKIT_BLENDSHAPES}


def _merge(parts: Sequence[Part]) -> tuple[MeshData, F64]:
    offsets = np.cumsum([0] + [len(p.positions) for p in parts])
    positions = np.concatenate([p.positions for p in parts])
    tris = np.concatenate([p.triangles + o for p, o in zip(parts, offsets, strict=False)])
    names = [p.name for p in parts for _ in range(len(p.positions))]
    mesh = MeshData(positions, _normals(positions, tris), np.concatenate([p.colors for p in parts]),
                    np.concatenate([p.joints for p in parts]), np.concatenate([p.weights for p in parts]),
                    tris, part_of_vertex=names)
    params = np.concatenate([p.param for p in parts])
    return mesh, params


def _normals(positions: F64, tris: npt.NDArray[np.int64]) -> F64:
    a, b, c = positions[tris[:, 0]], positions[tris[:, 1]], positions[tris[:, 2]]
    fn = np.cross(b - a, c - a)  # area-weighted
    n = np.zeros_like(positions)
    for k in range(3):
        np.add.at(n, tris[:, k], fn)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    out: F64 = n / np.where(length > 0, length, 1.0)
    return out


def build_body(fingers: bool = True) -> Body:
    """The default avatar's meshes (deterministic). ``fingers=False`` leaves the finger
    tubes off (for a test model without finger bones)."""
    body_parts = [_torso(), _neck()]
    for side, sign in (("left", 1.0), ("right", -1.0)):
        body_parts += [_arm(side, sign), _palm(side, sign), _leg(side, sign), _shoe(side, sign)]
        if fingers:
            body_parts += [_finger(side, f, sign) for f in ("Thumb", "Index", "Middle", "Ring", "Little")]
    face_parts = [_head(), _hair(), _nose(), _mouth_bag(), _teeth(), _tongue(), _lip(True), _lip(False)]
    for sign in (1.0, -1.0):
        face_parts += [_ear(sign), _eyeball(sign), _lid(sign, True), _lid(sign, False), _brow(sign)]
    body, _ = _merge(body_parts)
    face, params = _merge(face_parts)
    face.morphs = _Face(face, params).build()
    eyes = (_eye_centre(1.0) + _eye_centre(-1.0)) / 2
    return Body(body, face, eyes)


__all__ = ["Body", "MeshData", "Part", "build_body"]
