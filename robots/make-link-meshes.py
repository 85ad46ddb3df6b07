#!/usr/bin/python3
"""Writes the built-in robots' visual link meshes (robots/*/meshes/*.stl), modelled by us from the
published dimensions the URDFs are written from: joint housings on each joint axis, tapered links
between them, the UR5's blue joint caps and tool flange, the iCub's pelvis, chest, head (face and
eyes) and hands (palm, four fingers, thumb). No third-party meshes. Collision geometry stays the
URDFs' primitives; these meshes only draw the robots.

    /usr/bin/python3 robots/make-link-meshes.py      # rewrites the meshes; needs python3-numpy

Each link gets up to two meshes, LINK.stl (the covers) and LINK_trim.stl (caps, joints, face), each
in the link's own frame (the DH frames of the URDFs). Parts of the iCub's chest and head are placed
in root_link coordinates at the zero configuration and carried into torso_yaw_link's frame.
"""
import math
import os
import struct
import xml.etree.ElementTree as ET

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
N = 40  # segments round a revolved part


# --- frames -------------------------------------------------------------------------------------

def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def frame(R=np.eye(3), t=(0, 0, 0)):
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = t
    return T


def align_z(d):
    """A rotation taking z onto the direction d."""
    d = np.asarray(d, float)
    d = d / np.linalg.norm(d)
    a = np.array([1.0, 0, 0]) if abs(d[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(a, d)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(d, x), d])


class Urdf:
    """The joints of a URDF: origins, parents and children, and the links' poses at zero."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.joints = {}
        self.child_joints = {}
        for j in root.findall("joint"):
            o = j.find("origin")
            xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
            rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
            parent, child = j.find("parent").get("link"), j.find("child").get("link")
            self.joints[child] = (parent, frame(rpy_matrix(*rpy), xyz))
            self.child_joints.setdefault(parent, []).append(child)

    def at_zero(self, link):
        """link's pose in the root at the zero configuration."""
        T = np.eye(4)
        while link in self.joints:
            parent, origin = self.joints[link]
            T = origin @ T
            link = parent
        return T

    def child_origin(self, link, child):
        return self.joints[child][1][:3, 3]


# --- meshes -------------------------------------------------------------------------------------

class Mesh:
    def __init__(self):
        self.triangles = []

    def add(self, vertices, faces, T=np.eye(4)):
        v = (T[:3, :3] @ np.asarray(vertices, float).T).T + T[:3, 3]
        for a, b, c in faces:
            self.triangles.append((v[a], v[b], v[c]))
        return self

    def write(self, path):
        with open(path, "wb") as f:
            f.write(b"Nullspace Studio link mesh (robots/make-link-meshes.py)".ljust(80, b" "))
            f.write(struct.pack("<I", len(self.triangles)))
            for a, b, c in self.triangles:
                n = np.cross(b - a, c - a)
                ln = np.linalg.norm(n)
                n = n / ln if ln > 0 else n
                f.write(struct.pack("<12fH", *n, *a, *b, *c, 0))


def revolve(profile, n=N):
    """A surface of revolution about z from (radius, z) points (radius 0 at the ends closes it)."""
    verts, faces = [], []
    rings = []
    for r, z in profile:
        if r < 1e-9:
            rings.append([len(verts)])
            verts.append((0, 0, z))
        else:
            ring = []
            for k in range(n):
                a = 2 * math.pi * k / n
                ring.append(len(verts))
                verts.append((r * math.cos(a), r * math.sin(a), z))
            rings.append(ring)
    for lo, hi in zip(rings, rings[1:]):
        for k in range(n):
            if len(lo) == 1 and len(hi) == 1:
                continue
            if len(lo) == 1:
                faces.append((lo[0], hi[(k + 1) % n], hi[k]))
            elif len(hi) == 1:
                faces.append((lo[k], lo[(k + 1) % n], hi[0]))
            else:
                faces.append((lo[k], lo[(k + 1) % n], hi[(k + 1) % n]))
                faces.append((lo[k], hi[(k + 1) % n], hi[k]))
    return verts, faces


def rounded_profile(r0, r1, length, fillet, z0=0.0):
    """A cylinder (or cone) from z0 to z0 + length with rounded rims."""
    f = min(fillet, 0.45 * length, 0.9 * min(r0, r1))
    pts = [(0, z0)]
    for k in range(5):
        a = math.pi / 2 * k / 4
        pts.append((r0 - f + f * math.sin(a), z0 + f - f * math.cos(a)))
    for k in range(5):
        a = math.pi / 2 * k / 4
        pts.append((r1 - f + f * math.cos(a), z0 + length - f + f * math.sin(a)))
    pts.append((0, z0 + length))
    return pts


def housing(mesh, T, r, z_from, z_to, fillet=0.008):
    """A joint housing (or column) along the z axis of frame T."""
    return mesh.add(*revolve(rounded_profile(r, r, z_to - z_from, fillet, z_from)), T)


def tube(mesh, T, p0, p1, r0, r1, fillet=0.004):
    """A tapered link from p0 to p1 (in frame T)."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    L = np.linalg.norm(p1 - p0)
    return mesh.add(*revolve(rounded_profile(r0, r1, L, fillet)), T @ frame(align_z(p1 - p0), p0))


def blob(mesh, T, centre, radii, roundness=1.0, R=np.eye(3), n=24):
    """A superellipsoid: an ellipsoid at roundness 1, a rounded box towards 0.2."""
    e = roundness
    sgnpow = lambda v, p: math.copysign(abs(v) ** p, v)
    verts, faces = [], []
    for i in range(n + 1):
        u = -math.pi / 2 + math.pi * i / n
        for k in range(n):
            w = -math.pi + 2 * math.pi * k / n
            cu, su, cw, sw = math.cos(u), math.sin(u), math.cos(w), math.sin(w)
            verts.append((radii[0] * sgnpow(cu, e) * sgnpow(cw, e), radii[1] * sgnpow(cu, e) * sgnpow(sw, e),
                          radii[2] * sgnpow(su, e)))
    for i in range(n):
        for k in range(n):
            a, b = i * n + k, i * n + (k + 1) % n
            c, d = a + n, b + n
            faces += [(a, b, d), (a, d, c)]
    return mesh.add(verts, faces, T @ frame(R, centre))


def sphere(mesh, T, centre, r):
    return blob(mesh, T, centre, (r, r, r))


# --- the UR5 ------------------------------------------------------------------------------------

def ur5():
    u = Urdf(os.path.join(HERE, "ur5", "ur5.urdf"))
    I = np.eye(4)
    grey, blue = {}, {}
    m = lambda d, k: d.setdefault(k, Mesh())

    def capped(link, r, z_from, z_to, caps=(True, True)):
        housing(m(grey, link), I, r, z_from, z_to)
        if caps[0]:
            housing(m(blue, link), I, 0.92 * r, z_from - 0.004, z_from + 0.01, 0.003)
        if caps[1]:
            housing(m(blue, link), I, 0.92 * r, z_to - 0.01, z_to + 0.004, 0.003)

    # The base: a flange on the floor, the shoulder's motor above it.
    housing(m(grey, "base"), I, 0.076, 0.0, 0.012, 0.003)
    housing(m(grey, "base"), I, 0.064, 0.0, 0.05)
    housing(m(blue, "base"), I, 0.066, 0.04, 0.05, 0.003)
    # Shoulder: the column up to the lift axis (the lift housing turns with the upper arm).
    housing(m(grey, "shoulder_link"), I, 0.06, 0.04, 0.089159 + 0.03)
    # Upper arm: its joint housing, a tapered tube to the elbow.
    capped("upper_arm_link", 0.063, -0.07, 0.07)
    tube(m(grey, "upper_arm_link"), I, (-0.03, 0, 0), u.child_origin("upper_arm_link", "forearm_link") + (0.03, 0, 0), 0.047, 0.041)
    # Forearm: the elbow housing, a slimmer tube to wrist 1.
    capped("forearm_link", 0.055, -0.062, 0.062)
    tube(m(grey, "forearm_link"), I, (-0.03, 0, 0), u.child_origin("forearm_link", "wrist_1_link") + (0.02, 0, 0), 0.038, 0.032)
    # The wrists: each a column along its axis reaching the next axis, capped where it is open.
    capped("wrist_1_link", 0.045, -0.05, 0.10915 - 0.03, (True, False))
    capped("wrist_2_link", 0.045, -0.05, 0.09465 - 0.03, (True, False))
    capped("wrist_3_link", 0.045, -0.05, 0.06, (True, False))
    housing(m(grey, "wrist_3_link"), I, 0.0315, 0.055, 0.0823, 0.002)  # the tool flange
    return grey, blue


# --- the iCub -----------------------------------------------------------------------------------

def icub():
    u = Urdf(os.path.join(HERE, "icub", "icub_upper_body.urdf"))
    I = np.eye(4)
    white, dark = {}, {}
    m = lambda d, k: d.setdefault(k, Mesh())
    # Pelvis (root_link: x backwards, y right, z up) with the hips' joints.
    blob(m(white, "root_link"), I, (0.0, 0, -0.06), (0.05, 0.085, 0.055), 0.35)
    for y in (-0.068, 0.068):
        sphere(m(dark, "root_link"), I, (0.0, y, -0.115), 0.034)
    # The waist's joints.
    housing(m(dark, "torso_pitch_link"), I, 0.038, -0.05, 0.05)
    # Chest, neck and head, placed in root_link at zero and carried with the chest.
    chest = np.linalg.inv(u.at_zero("torso_yaw_link"))
    blob(m(white, "torso_yaw_link"), chest, (0.005, 0, 0.105), (0.06, 0.088, 0.085), 0.4)
    blob(m(dark, "torso_yaw_link"), chest, (0.0, 0, 0.045), (0.045, 0.06, 0.05), 0.6)  # the belly's joints
    housing(m(dark, "torso_yaw_link"), chest @ frame(np.eye(3), (0.005, 0, 0.18)), 0.022, 0.0, 0.07)  # neck
    head = chest @ frame(np.eye(3), (0.0, 0, 0.305))
    blob(m(white, "torso_yaw_link"), head, (0.004, 0, 0), (0.07, 0.062, 0.072), 0.7)
    blob(m(dark, "torso_yaw_link"), head, (-0.04, 0, -0.005), (0.035, 0.052, 0.04), 0.5)  # the face, in front (-x)
    for y in (-0.028, 0.028):
        sphere(m(white, "torso_yaw_link"), head, (-0.07, y, 0.005), 0.014)  # the eyes
    # The arms: shoulder column, ball, tapered upper arm and forearm, elbow and wrist joints.
    for side in ("l", "r"):
        sp, sr, sy, el, pr, wp, wy = (side + "_" + n for n in ("shoulder_pitch_link", "shoulder_roll_link", "shoulder_yaw_link",
                                                                "elbow_link", "wrist_prosup_link", "wrist_pitch_link",
                                                                "wrist_yaw_link"))
        tip = u.child_origin(sp, sr)
        tube(m(white, sp), I, tip * 0.15, tip, 0.03, 0.033)
        sphere(m(white, sr), I, (0, 0, 0), 0.038)
        tube(m(white, sy), I, (0, 0, 0), u.child_origin(sy, el), 0.031, 0.026)
        housing(m(dark, el), I, 0.027, -0.028, 0.028)
        tube(m(white, pr), I, (0, 0, 0), u.child_origin(pr, wp), 0.028, 0.021)
        sphere(m(dark, wp), I, (0, 0, 0), 0.019)
        hand(m(white, wy), m(dark, wy), u.joints[side + "_hand_dh_frame"][1], -1 if side == "l" else 1)
    return white, dark


def hand(cover, trim, palm_frame, palm_side):
    """A hand in its wrist link, drawn in the palm frame: x along the fingers, the palm facing
    palm_side * z, the thumb towards -y."""
    P = palm_frame
    back = -palm_side  # from the palm surface into the hand
    blob(cover, P, (-0.022, 0, back * 0.013), (0.036, 0.029, 0.013), 0.3)  # the palm
    blob(trim, P, (-0.06, 0, back * 0.012), (0.012, 0.022, 0.015), 0.5)     # the wrist's cuff
    for k, y in enumerate((0.021, 0.007, -0.007, -0.021)):
        length = (0.046, 0.054, 0.052, 0.044)[k]
        base = np.array([0.012, y, back * 0.009])
        bend = np.array([math.cos(0.5), 0, -back * math.sin(0.5)])  # curled a little towards the palm
        mid = base + np.array([0.55 * length, 0, 0])
        tube(trim, P, base, mid, 0.0072, 0.0068, 0.003)
        tube(trim, P, mid, mid + 0.45 * length * bend, 0.0068, 0.006, 0.003)
    thumb0 = np.array([-0.03, -0.026, back * 0.004])
    thumb1 = thumb0 + 0.04 * np.array([0.55, -0.55, -back * 0.62])
    tube(trim, P, thumb0, thumb1, 0.0085, 0.0072, 0.003)


def main():
    for robot, (parts, trims) in (("ur5", ur5()), ("icub", icub())):
        out = os.path.join(HERE, robot, "meshes")
        os.makedirs(out, exist_ok=True)
        for name in os.listdir(out):
            if name.endswith(".stl"):
                os.remove(os.path.join(out, name))
        for link, mesh in parts.items():
            mesh.write(os.path.join(out, link + ".stl"))
        for link, mesh in trims.items():
            mesh.write(os.path.join(out, link + "_trim.stl"))
        print(robot, sorted(os.listdir(out)))


if __name__ == "__main__":
    main()
