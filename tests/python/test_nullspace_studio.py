"""The Python module against the commands: the same inputs and seed give the same results, edits rebuild
the nullspace, bad input raises with the FILE:LINE message. Run by ctest (PYTHONPATH=build/python; the
demos, robots and the executable passed in the environment)."""
import os
import subprocess

import numpy as np
import pytest

import nullspace_studio as nss

DEMOS = os.environ["NSS_DEMOS"]
ROBOTS = os.environ["NSS_ROBOTS"]
EXE = os.environ["NSS_EXE"]
OBJECTS = os.path.join(DEMOS, "..", "objects", "objects.json")
CUP_POSE = [0.3, 0, 0.15, 0.7071068, 0, 0, 0.7071068]


def cli(*args):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, env=dict(os.environ, DISPLAY=""))
    assert r.returncode == 0, r.stderr
    return r


def csv_rows(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


@pytest.fixture(scope="module")
def grasp(tmp_path_factory):
    path = tmp_path_factory.mktemp("skill") / "grasp.skill.json"
    cli("fit", os.path.join(DEMOS, "grasp.csv"), "--fixed", "Cup", "--constrained", "Hand", "--objects", OBJECTS, "-o", path)
    return path


def test_a_take_reads_with_its_bodies_and_gaps():
    take = nss.read_take(os.path.join(DEMOS, "grasp.csv"))
    assert take.format == "motive-csv"
    assert set(take.bodies) == {"Cup", "Hand"}
    cup = take.body("Cup")
    assert cup.shape == (take.frame_count, 7)
    tracked = ~np.isnan(cup).any(axis=1)
    assert tracked.sum() > 0.9 * take.frame_count
    assert np.allclose(np.linalg.norm(cup[tracked, 3:], axis=1), 1)
    assert take.times.shape == (take.frame_count,)
    with pytest.raises(KeyError, match="no rigid body 'Teapot'"):
        take.body("Teapot")


def test_fit_from_a_take_is_the_commands_fit(grasp, tmp_path):
    skill = nss.fit(os.path.join(DEMOS, "grasp.csv"), fixed="Cup", constrained="Hand", objects=OBJECTS)
    assert skill.model == "cylindrical" and skill.dof == 2
    assert (skill.fixed, skill.constrained) == ("Cup", "Hand")
    from_cli = nss.Skill.load(grasp)
    for mine, theirs in zip(skill.coordinates, from_cli.coordinates):
        assert mine["name"] == theirs["name"]
        assert mine["min"] == pytest.approx(theirs["min"], abs=1e-12)
        assert mine["max"] == pytest.approx(theirs["max"], abs=1e-12)
    skill.save(tmp_path / "again.skill.json")
    assert nss.Skill.load(tmp_path / "again.skill.json").model == "cylindrical"


def test_sample_gives_the_commands_poses_for_the_same_seed(grasp, tmp_path):
    skill = nss.Skill.load(grasp)
    mine = skill.sample(200, seed=42)
    cli("sample", grasp, "--count", 200, "--seed", 42, "-o", tmp_path / "poses.csv")
    assert mine.shape == (200, 7)
    assert np.array_equal(mine, csv_rows(tmp_path / "poses.csv"))
    assert not np.array_equal(mine, skill.sample(200, seed=43))


def test_distance_and_project_mean_what_the_command_means(grasp, tmp_path):
    skill = nss.Skill.load(grasp)
    poses = skill.sample(50, seed=3)
    shifted = poses.copy()
    shifted[:, 0] += 0.05  # 5 cm off the cylinder sideways, most of the time
    np.savetxt(tmp_path / "p.csv", shifted, delimiter=",", header="x,y,z,qx,qy,qz,qw", comments="", fmt="%.17g")
    cli("distance", grasp, tmp_path / "p.csv", "-o", tmp_path / "d.csv")
    d = skill.distance(shifted)
    assert d.shape == (50, 2)
    assert np.allclose(d, csv_rows(tmp_path / "d.csv"), atol=1e-12)
    assert np.all(skill.distance(poses) < 1e-9)
    assert d[:, 0].max() > 0.01
    projected = skill.project(shifted)
    assert np.all(skill.distance(projected) < 1e-9)


def test_an_edited_constraint_rebuilds_a_narrower_nullspace(grasp):
    skill = nss.Skill.load(grasp)
    constraints = skill.constraints
    distance = next(c for c in constraints if c["type"] == "Distance" and "range" in c)
    lo, hi = distance["range"]
    distance["range"] = [lo + (hi - lo) / 3, hi - (hi - lo) / 3]
    skill.constraints = constraints
    assert distance in skill.constraints
    rebuilt = skill.from_constraints()
    assert rebuilt.model == "cylindrical"
    before = {c["name"]: c["max"] - c["min"] for c in nss.Skill.load(grasp).coordinates}
    after = {c["name"]: c["max"] - c["min"] for c in rebuilt.coordinates}
    assert after["h"] == pytest.approx(before["h"] / 3, rel=1e-4)  # the derived geometry is fitted, not exact
    assert after["theta"] == pytest.approx(before["theta"], rel=1e-4)
    with pytest.raises(ValueError, match=r"constraints\[0\]"):
        skill.constraints = [{"type": "Sideways"}]


def test_solve_gives_the_commands_solutions_for_the_same_seed(grasp, tmp_path):
    skill = nss.Skill.load(grasp)
    ur5 = os.path.join(ROBOTS, "ur5", "ur5.urdf")
    mine = nss.solve(skill, ur5, "base_link", "tool0", CUP_POSE, count=5, seed=9, search=0)
    cli("solve", grasp, "--robot", ur5, "--base", "base_link", "--tip", "tool0", "--fixed-pose", ",".join(map(str, CUP_POSE)),
        "--count", 5, "--seed", 9, "--search", 0, "-o", tmp_path / "sol.csv")
    theirs = csv_rows(tmp_path / "sol.csv")
    assert len(mine) == len(theirs) > 0
    assert mine.joint_names[0] == "shoulder_pan_joint"
    assert np.allclose(mine.joints, theirs[:, :6], atol=1e-12)
    assert np.allclose(mine.reached, theirs[:, 6:], atol=1e-12)
    assert np.all(skill.distance(mine.reached) < 1e-4)


def test_reach_gives_the_commands_verdicts_for_the_same_seed(grasp, tmp_path):
    skill = nss.Skill.load(grasp)
    ur5 = os.path.join(ROBOTS, "ur5", "ur5.urdf")
    scene = tmp_path / "wall.json"
    # A wall beside the cup: some poses collide with it.
    scene.write_text('{"objects": [{"name": "wall", "pose": [0.3, 0.09, 0.15, 0, 0, 0, 1], "box": [0.6, 0.02, 0.4]}]}')
    mine = skill.reach(ur5, "base_link", "tool0", CUP_POSE, count=200, seed=4, scene=str(scene), threads=1)
    cli("reach", grasp, "--robot", ur5, "--base", "base_link", "--tip", "tool0", "--fixed-pose", ",".join(map(str, CUP_POSE)),
        "--count", 200, "--seed", 4, "--scene", scene, "-o", tmp_path / "reach.csv")
    lines = (tmp_path / "reach.csv").read_text().splitlines()
    assert lines[0].startswith("x,y,z,qx,qy,qz,qw,reachable,why,shoulder_pan_joint,")
    rows = [line.split(",") for line in lines[1:]]
    assert len(mine) == len(rows) == mine.count == 200
    assert np.allclose(mine.poses, skill.sample(200, 4), atol=1e-15)  # sample's draw
    assert np.allclose(mine.poses, np.array([[float(v) for v in r[:7]] for r in rows]), atol=1e-12)
    assert list(mine.reachable) == [r[7] == "1" for r in rows]
    assert mine.why == [r[8] for r in rows]
    assert 0 < mine.reached < 200 and mine.reached == int(mine.reachable.sum())
    assert mine.share == pytest.approx(100 * mine.reached / 200, abs=0.05)
    assert any("wall" in why for why in mine.reasons)
    assert sum(mine.reasons.values()) == 200 - mine.reached
    assert set(mine.verdict) <= {"reached", "out of reach", "joint limits", "collision"}
    assert np.isnan(mine.joints[~mine.reachable]).all() and not np.isnan(mine.joints[mine.reachable]).any()
    assert mine.best_placement is None and mine.best_share is None
    with pytest.raises(ValueError, match="place must be"):
        skill.reach(ur5, "base_link", "tool0", CUP_POSE, count=10, place=(0, 0, -1, 1))
    with pytest.raises(ValueError, match="count must be positive"):
        skill.reach(ur5, "base_link", "tool0", CUP_POSE, count=0)
    placed = skill.reach(ur5, "base_link", "tool0", [-1.3, -0.1, 0.07, 0.7071068, 0, 0, 0.7071068], count=100, place=(-0.8, -0.4, -0.3, 0.2))
    assert placed.reached == 0 and placed.best_share > 50
    assert -0.8 <= placed.best_placement[0] <= -0.3 and -0.4 <= placed.best_placement[1] <= 0.2


def test_the_exports_are_the_commands(grasp, tmp_path):
    skill = nss.Skill.load(grasp)
    for fmt, mine in (("urdf", skill.export_urdf()), ("tsr", skill.export_tsr()), ("moveit", skill.export_moveit())):
        cli("export", grasp, "--format", fmt, "-o", tmp_path / fmt)
        assert mine == (tmp_path / fmt).read_text(), fmt
    ur5 = os.path.join(ROBOTS, "ur5", "ur5.urdf")
    attached = skill.export_urdf(attach=ur5, tip="tool0", tcp=[0, 0, 0.1, 0, 0, 0, 1])
    cli("export", grasp, "--format", "urdf", "--attach", ur5, "--tip", "tool0", "--tcp", "0,0,0.1,0,0,0,1", "-o", tmp_path / "a.urdf")
    assert attached == (tmp_path / "a.urdf").read_text()
    with pytest.raises(ValueError, match="attach needs tip"):
        skill.export_urdf(attach=ur5)
    with pytest.raises(FileNotFoundError):
        skill.export_urdf(attach=tmp_path / "none.urdf", tip="tool0")


def test_bad_input_raises_with_the_file_and_line(grasp, tmp_path):
    bad = tmp_path / "bad.skill.json"
    bad.write_text('{\n  "format": "nullspace-studio.skill",\n  "version": 1,\n  "nullspace": \n}\n')
    with pytest.raises(nss.InputError, match=r"bad\.skill\.json:5: "):
        nss.Skill.load(bad)
    take = tmp_path / "take.csv"
    take.write_text("Format Version,1.23\n")
    with pytest.raises(nss.InputError, match=r"take\.csv:\d+: "):
        nss.read_take(take)
    skill = nss.Skill.load(grasp)
    with pytest.raises(ValueError, match=r"shape \(n, 7\)"):
        skill.distance(np.zeros((3, 6)))
    with pytest.raises(ValueError, match="row 1: a value is not finite"):
        skill.distance(np.array([[0, 0, 0, 0, 0, 0, 1], [np.nan, 0, 0, 0, 0, 0, 1]]))
    with pytest.raises(nss.JobError, match=r"too few relative poses to fit \(4\)"):
        nss.fit(os.path.join(DEMOS, "grasp.csv"), fixed="Cup", constrained="Hand", frames=[(1000, 1003)])
    with pytest.raises(nss.InputError, match=r"grasp\.csv: frame range 1-3 is outside the take"):
        nss.fit(os.path.join(DEMOS, "grasp.csv"), fixed="Cup", constrained="Hand", frames="1-3")
    with pytest.raises(nss.InputError, match="Teapot"):
        nss.fit(os.path.join(DEMOS, "grasp.csv"), fixed="Teapot", constrained="Hand")
