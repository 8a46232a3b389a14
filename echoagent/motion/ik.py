"""The paper's online IK post-process: keep the hands out of the torso (Appendix B).

The torso is a smooth elliptic "cylinder" around the spine, in a trunk frame rebuilt
every frame: origin at the hips, axis ``u`` from the hips to the neck, forward ``f`` the
upper chest's +Z made perpendicular to ``u``, lateral ``l = u x f`` (the character's
left). In the plane perpendicular to ``u`` (the body's local horizontal plane) the
cross-section is an ellipse with semi-axes ``a = radius`` (lateral) and
``b = depth_ratio * radius`` (front-back). A hand's normalised radius ``rho`` is its
distance from a push centre ``back * b`` behind the spine, divided by the distance from
that centre to the ellipse along the same ray (``rho < 1``: inside). The centre sits behind
the spine so that a hand that crossed to the far side of the chest is pushed forward,
where the arm can actually take it, rather than sideways into the other arm's side.

Instead of detecting penetration and fixing it (which jumps, and needs the future to
smooth out), the whole plane is remapped along those rays by one smooth function::

    rho' = 1 + margin * (rho / R) ** k     for rho < R = 1 + margin,   k = R / margin
    rho' = rho                              otherwise

``rho'`` is >= 1 everywhere (nothing stays inside), equals ``rho`` with equal slope at
``R`` (C1, so a hand sliding past the band's edge does not jerk), and hands beyond ``R``
are left bit-for-bit untouched. Along the spine the push fades out smoothly below the
hips and above the neck (``falloff`` metres, smoothstep), so hands at the face or hanging
below the hips are free. The fix is a pure function of the current frame: streaming (no
state, no future), vectorised over frames and continuous in the input pose.

The hand is moved by **swinging the upper arm only** (``leftUpperArm`` /
``rightUpperArm``, what the paper calls the shoulder): the minimal rotation that turns
the upper-arm->hand vector toward the upper-arm->target vector, applied in the world and
written back as the upper arm's local rotation; elbow and wrist angles are kept. A swing
keeps the arm's reach, so it lands short of a target it only points at; ``iterations``
fixed, smooth correction steps (default 3) aim further out by what is still missing.
Extreme poses (a forearm folded back into the chest) can stay partly inside.

``radius=None`` derives ``a`` from the character's width: 0.42 x the rest distance
between the two upper-arm joints (0.143 m on the echoagent skeleton), which puts the
surface about a hand's thickness outside a typical chest.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from echoagent.motion.clip import MotionClip
from echoagent.motion.fk import forward_kinematics_with_rotations, rest_positions
from echoagent.motion.rotations import quat_between, quat_conj, quat_mul, quat_rotate
from echoagent.motion.skeleton import SKELETON, Skeleton


def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    out: np.ndarray = x * x * (3.0 - 2.0 * x)
    return out


class PenetrationFix:
    """Stateless per-frame hand/torso penetration fix (see the module docstring)."""

    def __init__(
        self,
        skeleton: Skeleton = SKELETON,
        radius: float | None = None,
        depth_ratio: float = 0.8,
        margin: float = 0.2,
        falloff: float = 0.08,
        back: float = 0.5,
        iterations: int = 3,
        hands: tuple[str, str] = ("leftHand", "rightHand"),
        upper_arms: tuple[str, str] = ("leftUpperArm", "rightUpperArm"),
    ) -> None:
        if margin <= 0 or depth_ratio <= 0 or falloff <= 0 or iterations < 1:
            raise ValueError("margin, depth_ratio, falloff must be > 0 and iterations >= 1")
        self.skeleton = skeleton
        self.hands = np.array([skeleton.index(h) for h in hands])
        self.upper_arms = np.array([skeleton.index(u) for u in upper_arms])
        self.arm_parents = np.array([skeleton.parents[u] for u in self.upper_arms])
        self.hips = skeleton.index("hips")
        self.neck = skeleton.index("neck")
        self.chest = skeleton.index("upperChest")
        if radius is None:
            rest = rest_positions(skeleton)
            width = float(np.linalg.norm(rest[self.upper_arms[0]] - rest[self.upper_arms[1]]))
            radius = 0.42 * width
        self.radius = float(radius)
        self.depth = float(depth_ratio) * self.radius
        self.margin = float(margin)
        self.falloff = float(falloff)
        if not 0.0 <= back < 1.0:
            raise ValueError("back must be in [0, 1)")
        self.back = float(back) * self.depth
        self.iterations = int(iterations)
        self.side = np.array([1.0, -1.0])  # hands[0] is on the character's left (+l)
        # The fix reads only the trunk and the arms. Parents precede children, so the
        # joints up to the last one it reads form a skeleton of their own: FK stops there
        # (on the echoagent skeleton 14 of 52 joints, the same values bit for bit).
        used = (*self.hands, *self.upper_arms, *self.arm_parents, self.hips, self.neck,
                self.chest)
        n = int(max(used)) + 1
        self.fk_skeleton = Skeleton(skeleton.joint_names[:n], skeleton.parents[:n],
                                    skeleton.offsets[:n])

    def _fk(self, root: np.ndarray, rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions and global rotations of the joints the fix reads (``fk_skeleton``)."""
        n = self.fk_skeleton.num_joints
        return forward_kinematics_with_rotations(root, rot[..., :n, :], self.fk_skeleton)

    # ------------------------------------------------------------------ geometry

    def _trunk(self, pos: np.ndarray, glob: np.ndarray) -> tuple[np.ndarray, ...]:
        """Trunk frame per frame: origin, up ``u``, lateral ``l``, forward ``f``, height."""
        origin = pos[:, self.hips]
        axis = pos[:, self.neck] - origin
        height = np.linalg.norm(axis, axis=-1, keepdims=True)
        u = axis / np.maximum(height, 1e-9)
        fwd = quat_rotate(glob[:, self.chest], np.array([0.0, 0.0, 1.0]))
        f = fwd - np.sum(fwd * u, axis=-1, keepdims=True) * u
        f /= np.maximum(np.linalg.norm(f, axis=-1, keepdims=True), 1e-9)
        lat = np.cross(u, f)
        return origin, u, lat, f, height[:, 0]

    def _coords(self, hand: np.ndarray, frame: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
        """Hands ``(T, 2, 3)`` in the trunk's horizontal plane, relative to the push centre.

        Returns ``(x, z, rho, weight)``: lateral and forward offsets from the centre, the
        normalised radius (1 on the ellipse, along the ray from the centre) and the height
        weight.
        """
        origin, u, lat, f, height = frame
        d = hand - origin[:, None]
        y = np.sum(d * u[:, None], axis=-1)
        x = np.sum(d * lat[:, None], axis=-1)
        z = np.sum(d * f[:, None], axis=-1) + self.back
        r = np.sqrt(x * x + z * z)
        at_centre = r < 1e-12
        safe = np.where(at_centre, 1.0, r)
        ex = np.where(at_centre, self.side, x / safe)  # at the centre: toward its own side
        ez = np.where(at_centre, 0.0, z / safe)
        # Distance from the centre (0, -back) to the ellipse along (ex, ez): a quadratic.
        qa = (ex / self.radius) ** 2 + (ez / self.depth) ** 2
        qb = self.back * ez / self.depth**2
        qc = (self.back / self.depth) ** 2 - 1.0
        boundary = (qb + np.sqrt(qb * qb - qa * qc)) / qa
        weight = (_smoothstep((y + self.falloff) / self.falloff)
                  * _smoothstep((height[:, None] + self.falloff - y) / self.falloff))
        return x, z, r / boundary, weight

    def _desired(self, rho: np.ndarray, weight: np.ndarray) -> np.ndarray:
        """The smooth radial remap, blended in by the height weight."""
        big_r = 1.0 + self.margin
        k = big_r / self.margin
        rho_new = 1.0 + self.margin * (np.minimum(rho, big_r) / big_r) ** k
        return np.where(rho < big_r, rho + weight * (rho_new - rho), rho)

    def _target(self, hand: np.ndarray, frame: tuple[np.ndarray, ...], aim: np.ndarray
                ) -> np.ndarray:
        """The hand moved in the trunk's horizontal plane to normalised radius ``aim``."""
        _, _, lat, f, _ = frame
        x, z, rho, _ = self._coords(hand, frame)
        # A hand exactly on the axis has no direction: push it toward its own side.
        on_axis = rho < 1e-9
        x = np.where(on_axis, self.side * 1e-9 * self.radius, x)
        rho = np.where(on_axis, 1e-9, rho)
        grow = aim / rho - 1.0
        out: np.ndarray = (hand + (grow * x)[..., None] * lat[:, None]
                           + (grow * z)[..., None] * f[:, None])
        return out

    def normalised_radius(self, root_pos: npt.ArrayLike, rotations: npt.ArrayLike
                          ) -> tuple[np.ndarray, np.ndarray]:
        """``(rho (T, 2), weight (T, 2))`` of both hands: rho < 1 with weight 1 is inside."""
        pos, glob = self._fk(np.asarray(root_pos, np.float64), np.asarray(rotations, np.float64))
        _, _, rho, weight = self._coords(pos[:, self.hands], self._trunk(pos, glob))
        return rho, weight

    # ------------------------------------------------------------------ fix

    def apply(self, root_pos: npt.ArrayLike, rotations: npt.ArrayLike) -> np.ndarray:
        """Fixed local rotations ``(T, J, 4)`` (input dtype); only the upper arms change."""
        rot_in = np.asarray(rotations)
        root = np.asarray(root_pos, dtype=np.float64)
        rot = rot_in.astype(np.float64)
        pos, glob = self._fk(root, rot)
        frame = self._trunk(pos, glob)
        shoulder = pos[:, self.upper_arms]  # (T, 2, 3)
        hand = pos[:, self.hands]
        _, _, rho, weight = self._coords(hand, frame)
        moved = (rho < 1.0 + self.margin) & (weight > 0.0)
        if not np.any(moved):
            return rot_in.copy()
        desired = self._desired(rho, weight)
        aim = desired.copy()
        swing = np.zeros((*hand.shape[:2], 4))
        swing[..., 0] = 1.0
        for i in range(self.iterations):
            target = self._target(hand, frame, aim)
            s = quat_between(hand - shoulder, target - shoulder)
            swing = quat_mul(s, swing)
            hand = shoulder + quat_rotate(s, hand - shoulder)
            if i + 1 < self.iterations:
                # A swing keeps the arm's reach, so it falls short of the target: aim
                # further out by what is still missing (a fixed number of smooth steps).
                _, _, rho_now, _ = self._coords(hand, frame)
                aim = aim + (desired - rho_now)
        g_arm = glob[:, self.upper_arms]
        g_parent = glob[:, self.arm_parents]
        new_local = quat_mul(quat_conj(g_parent), quat_mul(swing, g_arm))
        new_local *= np.where(np.sum(new_local * rot[:, self.upper_arms], -1, keepdims=True) < 0,
                              -1.0, 1.0)  # keep the input's sign (continuity)
        out = rot_in.copy()
        for i, joint in enumerate(self.upper_arms):
            m = moved[:, i]
            out[m, joint] = new_local[m, i].astype(out.dtype)
        return out

    def apply_clip(self, clip: MotionClip) -> MotionClip:
        return MotionClip(clip.root_pos, self.apply(clip.root_pos, clip.rotations), clip.fps)


__all__ = ["PenetrationFix"]
