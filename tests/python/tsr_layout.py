"""The tsr library's file layout and conventions (personalrobotics/tsr), re-implemented for the tests from
what its TSR and TSRChain classes document and do, not copied: what a lab's planner does with our
`export --format tsr` file.

- A region is a dict with T0_w and Tw_e (4x4 nested lists: homogeneous, finite, the rotation orthonormal
  with determinant +1 within 1e-6) and Bw (6x2 finite rows x, y, z, roll, pitch, yaw); a translation row
  whose lower bound is above its upper one is refused (ValueError), as is anything else. Rotation rows are
  made continuous: the lower bound wrapped into [-pi, pi), the upper one that plus the row's width (a
  row whose upper bound is below its lower one wraps round, up to a full turn).
- A chain is {"tsrs": [region, ...]}: its pose is T0_w(1) X1 Tw_e(1) X2 Tw_e(2) ..., later T0_w unused.
- R(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll).
- sample(): each row uniform over its continuous bounds, the angles wrapped into [-pi, pi).
- contains(T): the pose taken into the region's frame, inv(T0_w) T inv(Tw_e); x, y, z within their rows
  up to EPSILON; of the two roll-pitch-yaw readings of the rotation, one whose angles, each wrapped into
  [lower - EPSILON, lower - EPSILON + 2 pi), lie within their rows up to EPSILON (the maintained version:
  roundoff just below a point bound is not a full turn away). Gimbal lock within 1e-9 of |R20| = 1.
"""
import math

import numpy as np

EPSILON = 0.001
FRAME_TOLERANCE = 1e-6
GIMBAL = 1e-9


def checked_frame(name, value):
    T = np.array(value, dtype=float)
    if T.shape != (4, 4):
        raise ValueError(f"{name} must be 4x4 (nested lists), got shape {T.shape}")
    if not np.all(np.isfinite(T)):
        raise ValueError(f"{name} must be finite")
    R = T[:3, :3]
    if not np.allclose(T[3], [0, 0, 0, 1], rtol=0, atol=FRAME_TOLERANCE) or \
            not np.allclose(R @ R.T, np.eye(3), rtol=0, atol=FRAME_TOLERANCE) or abs(np.linalg.det(R) - 1) > FRAME_TOLERANCE:
        raise ValueError(f"{name} is not a rigid transform")
    return T


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def transform(xyzrpy):
    t = np.eye(4)
    t[:3, :3] = rpy_matrix(*xyzrpy[3:6])
    t[:3, 3] = xyzrpy[:3]
    return t


def wrap_from(angles, lower):
    return np.mod(np.asarray(angles) - lower, 2 * math.pi) + lower


class Region:
    def __init__(self, d):
        self.T0_w = checked_frame("T0_w", d["T0_w"])
        self.Tw_e = checked_frame("Tw_e", d["Tw_e"])
        self.Bw = np.array(d["Bw"], dtype=float)
        if self.Bw.shape != (6, 2) or not np.all(np.isfinite(self.Bw)):
            raise ValueError("Bw must be 6x2 and finite")
        if np.any(self.Bw[:3, 0] > self.Bw[:3, 1]):
            raise ValueError("Bw translation bounds must be [min, max]")
        self.cont = self.Bw.copy()
        width = self.Bw[3:, 1] - self.Bw[3:, 0]
        width = np.minimum(np.where(width < 0, width + 2 * math.pi, width), 2 * math.pi)
        self.cont[3:, 0] = wrap_from(self.Bw[3:, 0], -math.pi)
        self.cont[3:, 1] = self.cont[3:, 0] + width

    def sample_xyzrpy(self, rng):
        b = self.cont[:, 0] + (self.cont[:, 1] - self.cont[:, 0]) * rng.random(6)
        b[3:] = wrap_from(b[3:], -math.pi)
        return b

    def sample(self, rng):
        return self.T0_w @ transform(self.sample_xyzrpy(rng)) @ self.Tw_e

    def _angles_within(self, rpy):
        lo, hi = self.cont[3:, 0], self.cont[3:, 1]
        w = wrap_from(rpy, lo - EPSILON)
        return np.all((w + EPSILON >= lo) & (w - EPSILON <= hi))

    def contains(self, T):
        w = np.linalg.inv(self.T0_w) @ T @ np.linalg.inv(self.Tw_e)
        xyz, R = w[:3, 3], w[:3, :3]
        if not np.all((xyz + EPSILON >= self.cont[:3, 0]) & (xyz - EPSILON <= self.cont[:3, 1])):
            return False
        r20 = min(1.0, max(-1.0, R[2, 0]))
        if abs(abs(r20) - 1) < GIMBAL:
            # At gimbal lock only roll - yaw (pitch +pi/2) or roll + yaw (-pi/2) is fixed: try the rows' ends.
            up = r20 < 0
            p = math.pi / 2 if up else -math.pi / 2
            offset = math.atan2(R[0, 1], R[0, 2]) if up else math.atan2(-R[0, 1], -R[0, 2])
            tries = [((y + offset) if up else (offset - y), p, y) for y in self.cont[5]]
            tries += [(r, p, (r - offset) if up else (offset - r)) for r in self.cont[3]]
            return any(self._angles_within(np.array(t)) for t in tries)
        p1 = -math.asin(r20)
        for p in (p1, math.pi - p1):
            c = math.cos(p)
            rpy = np.array([math.atan2(R[2, 1] / c, R[2, 2] / c), p, math.atan2(R[1, 0] / c, R[0, 0] / c)])
            if self._angles_within(rpy):
                return True
        return False


class Chain:
    def __init__(self, d):
        self.regions = [Region(r) for r in d["tsrs"]]
        if not self.regions:
            raise ValueError("an empty chain")

    def pose(self, coordinates):
        T = self.regions[0].T0_w
        for g, b in zip(self.regions, coordinates):
            T = T @ transform(b) @ g.Tw_e
        return T

    def sample(self, rng):
        return self.pose([g.sample_xyzrpy(rng) for g in self.regions])

    def solve(self, T, rng, starts=12):
        """The chain's coordinates nearest to T (Gauss-Newton over the free rows from several starts, kept
        within the rows): the residual (metres + radians) of the best."""
        free = [(i, k) for i, g in enumerate(self.regions) for k in range(6) if g.cont[k, 1] > g.cont[k, 0]]
        lo = np.array([self.regions[i].cont[k, 0] for i, k in free])
        hi = np.array([self.regions[i].cont[k, 1] for i, k in free])
        base = [0.5 * (g.cont[:, 0] + g.cont[:, 1]) for g in self.regions]

        def error(v):
            c = [b.copy() for b in base]
            for (i, k), x in zip(free, v):
                c[i][k] = x
            P = self.pose(c)
            dR = P[:3, :3].T @ T[:3, :3]
            angle = math.acos(max(-1.0, min(1.0, (np.trace(dR) - 1) / 2)))
            axis = np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]])
            n = np.linalg.norm(axis)
            rot = axis / n * angle if n > 1e-12 else 0.5 * axis
            return np.concatenate([T[:3, 3] - P[:3, 3], rot])

        best = math.inf
        for s in range(starts):
            v = lo + (hi - lo) * (0.5 if s == 0 else rng.random(len(free)))
            for _ in range(60):
                e = error(v)
                J = np.empty((6, len(free)))
                for j in range(len(free)):
                    dv = v.copy()
                    dv[j] += 1e-7
                    J[:, j] = (error(dv) - e) / -1e-7
                step = np.linalg.lstsq(J, e, rcond=None)[0]
                v = np.clip(v + step, lo, hi)
                if np.linalg.norm(step) < 1e-13:
                    break
            e = error(v)
            best = min(best, np.linalg.norm(e[:3]) + np.linalg.norm(e[3:]))
            if best < 1e-9:
                break
        return best


def load(d):
    """What TSR.from_dict or TSRChain.from_dict makes of a file's dict."""
    return Chain(d) if "tsrs" in d else Region(d)


def pose_matrix(row):
    """A pose row x, y, z, qx, qy, qz, qw as a 4x4 transform."""
    x, y, z, qx, qy, qz, qw = row
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
                 [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
                 [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]]
    T[:3, 3] = [x, y, z]
    return T


def matrix_pose(T):
    """A 4x4 transform as a pose row x, y, z, qx, qy, qz, qw (from the largest component: no cancellation)."""
    R = T[:3, :3]
    tr = np.trace(R)
    if tr >= max(R[0, 0], R[1, 1], R[2, 2]):
        w = math.sqrt(1 + tr) / 2
        q = [(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w), w]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        v = math.sqrt(1 + R[i, i] - R[j, j] - R[k, k]) / 2
        q = [0.0, 0.0, 0.0, (R[k, j] - R[j, k]) / (4 * v)]
        q[i], q[j], q[k] = v, (R[j, i] + R[i, j]) / (4 * v), (R[k, i] + R[i, k]) / (4 * v)
    return np.array([*T[:3, 3], *q])
