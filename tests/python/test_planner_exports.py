"""The exports where they are used, for each of the six demo skills: the TSR file read and used as the tsr
library reads and uses it (tsr_layout.py re-implements its layout and conventions), and the MoveIt goal
constraints sampled as MoveIt samples them (a goal of the OR-list, a position uniform in its box, a
rotation vector uniform within its tolerances about the target)."""
import json
import math
import os
import subprocess

import numpy as np
import pytest
import yaml

import nullspace_studio as nss
import tsr_layout

DEMOS = os.environ["NSS_DEMOS"]
EXE = os.environ["NSS_EXE"]
OBJECTS = os.path.join(DEMOS, "..", "objects", "objects.json")
SKILLS = [("grasp", "Cup", "Hand", "exact"), ("pour", "Cup", "Bottle", "exact"), ("place", "Table", "Bottle", "exact"),
          ("move", "Table", "Cup", "exact"), ("pull", "Table", "Hand", "exact"), ("mix", "Cup", "Spoon/tip", "outer")]


@pytest.fixture(scope="module", params=SKILLS, ids=[s[0] for s in SKILLS])
def exported(request, tmp_path_factory):
    name, fixed, constrained, approximation = request.param
    folder = tmp_path_factory.mktemp(name)
    skill_path, tsr_path = folder / "s.skill.json", folder / "s.tsr.json"
    moveit_path = folder / "s.yaml"
    for args in (["fit", os.path.join(DEMOS, name + ".csv"), "--fixed", fixed, "--constrained", constrained, "--objects", OBJECTS,
                  "-o", skill_path], ["export", skill_path, "--format", "tsr", "-o", tsr_path],
                 ["export", skill_path, "--format", "moveit", "-o", moveit_path]):
        r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, env=dict(os.environ, DISPLAY=""))
        assert r.returncode == 0, r.stderr
    return name, approximation, nss.Skill.load(skill_path), json.loads(tsr_path.read_text()), yaml.safe_load(moveit_path.read_text())


def weighed(distance):
    """Metres and radians as the skill's distance weighs them (0.1 m per radian): the bound says a pose of the
    skill lies within both, the distance's nearest pose is the one nearest in their weighed sum."""
    return np.hypot(distance[:, 0], 0.1 * distance[:, 1])


def goals(moveit):
    """The goal regions of a moveit_msgs/Constraints file, or of its goal_constraints alternatives."""
    out = []
    for c in moveit.get("goal_constraints", [moveit]):
        (p,), (o,) = c["position_constraints"], c["orientation_constraints"]
        box, (pose,) = p["constraint_region"]["primitives"][0], p["constraint_region"]["primitive_poses"]
        assert box["type"] == 1 and o["parameterization"] == 1  # BOX, ROTATION_VECTOR
        q = pose["orientation"]
        box_frame = tsr_layout.pose_matrix([0, 0, 0, q["x"], q["y"], q["z"], q["w"]])[:3, :3]
        q = o["orientation"]
        target = tsr_layout.pose_matrix([0, 0, 0, q["x"], q["y"], q["z"], q["w"]])[:3, :3]
        centre = np.array([pose["position"][k] for k in "xyz"])
        tolerance = np.array([o["absolute_%s_axis_tolerance" % k] for k in "xyz"])
        out.append((centre, box_frame, np.array(box["dimensions"]), target, tolerance))
    return out


def rotation_vector(R):
    angle = math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))
    axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return axis / np.linalg.norm(axis) * angle if angle > 1e-9 else 0.5 * axis


def test_moveit_goals_sampled_as_moveit_samples_them_hold_the_skill(exported):
    name, _, skill, _, moveit = exported
    regions = goals(moveit)
    comment_says = len(regions) > 1 and "goal_constraints" in moveit
    assert comment_says or len(regions) == 1
    rng = np.random.default_rng(5)
    poses = []
    for _ in range(3000):
        centre, frame, dims, target, tolerance = regions[rng.integers(len(regions))]
        u = (rng.random(3) - 0.5) * dims
        w = (2 * rng.random(3) - 1) * tolerance
        angle = np.linalg.norm(w)
        K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]) / max(angle, 1e-300)
        T = np.eye(4)
        T[:3, :3] = target @ (np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K)
        T[:3, 3] = centre + frame @ u
        poses.append(tsr_layout.matrix_pose(T))
    distance = skill.distance(np.array(poses))
    within = np.mean((distance[:, 0] <= 0.005) & (distance[:, 1] <= math.radians(3)))
    print(f"{name}: {within:.4f} of goal samples within 5 mm / 3 deg, {len(regions)} goals")
    assert within >= 0.95, f"{name}: {within:.1%} of MoveIt's goal samples within 5 mm and 3 degrees ({len(regions)} goals)"
    # And every pose of the skill is in one of the goals.
    held = 0
    for p in skill.sample(1000, seed=9):
        T = tsr_layout.pose_matrix(p)
        held += any(np.all(np.abs(frame.T @ (T[:3, 3] - centre)) <= dims / 2 + 1e-9) and
                    np.all(np.abs(rotation_vector(target.T @ T[:3, :3])) <= tolerance + 1e-9)
                    for centre, frame, dims, target, tolerance in regions)
    assert held == 1000


def test_the_file_loads_as_the_library_loads_it(exported):
    name, approximation, skill, d, _ = exported
    assert d["approximation"] == approximation
    region = tsr_layout.load(d)  # refuses flat matrices, a wrong Bw, lower bounds above upper ones
    for g in region.regions if isinstance(region, tsr_layout.Chain) else [region]:
        assert np.allclose(g.T0_w[3], [0, 0, 0, 1]) and np.allclose(g.Tw_e[3], [0, 0, 0, 1])
        # Bounds that are zero are zero: nothing like 1e-18 that the library's wrap would read as a turn.
        tiny = np.abs(g.Bw[g.Bw != 0])
        assert tiny.size == 0 or tiny.min() > 1e-12, g.Bw


def test_what_the_library_samples_lies_in_the_skill(exported):
    name, approximation, skill, d, _ = exported
    region = tsr_layout.load(d)
    rng = np.random.default_rng(7)
    poses = np.array([tsr_layout.matrix_pose(region.sample(rng)) for _ in range(2000)])
    distance = skill.distance(poses)
    if approximation == "exact":
        assert d["max_error_m"] == 0 and d["max_error_rad"] == 0
        assert distance.max(axis=0).max() < 1e-9, distance.max(axis=0)
    else:  # within the stated bound, which is a bound: no sample beyond it (distance weighs metres and radians)
        assert np.all(weighed(distance) <= weighed(np.array([[d["max_error_m"], d["max_error_rad"]]])) + 1e-12)
        assert distance[:, 0].max() > 0.2 * d["max_error_m"]  # and not loose by far


def test_every_pose_of_the_skill_is_in_the_region(exported):
    name, approximation, skill, d, _ = exported
    region = tsr_layout.load(d)
    poses = skill.sample(2000 if isinstance(region, tsr_layout.Region) else 150, seed=11)
    if isinstance(region, tsr_layout.Region):
        inside = sum(region.contains(tsr_layout.pose_matrix(p)) for p in poses)
        assert inside == len(poses), f"{len(poses) - inside} of {len(poses)} poses of the skill outside"
    else:  # a chain holds a pose where its coordinates reach it
        rng = np.random.default_rng(3)
        worst = max(region.solve(tsr_layout.pose_matrix(p), rng) for p in poses)
        assert worst < 1e-6, worst
