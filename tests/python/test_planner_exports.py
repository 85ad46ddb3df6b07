"""The exports where they are used: the TSR file read and used as the tsr library reads and uses it
(tsr_layout.py re-implements its layout and conventions), for each of the six demo skills."""
import json
import os
import subprocess

import numpy as np
import pytest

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
    for args in (["fit", os.path.join(DEMOS, name + ".csv"), "--fixed", fixed, "--constrained", constrained, "--objects", OBJECTS,
                  "-o", skill_path], ["export", skill_path, "--format", "tsr", "-o", tsr_path]):
        r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, env=dict(os.environ, DISPLAY=""))
        assert r.returncode == 0, r.stderr
    return name, approximation, nss.Skill.load(skill_path), json.loads(tsr_path.read_text())


def test_the_file_loads_as_the_library_loads_it(exported):
    name, approximation, skill, d = exported
    assert d["approximation"] == approximation
    region = tsr_layout.load(d)  # refuses flat matrices, a wrong Bw, lower bounds above upper ones
    for g in region.regions if isinstance(region, tsr_layout.Chain) else [region]:
        assert np.allclose(g.T0_w[3], [0, 0, 0, 1]) and np.allclose(g.Tw_e[3], [0, 0, 0, 1])
        # Bounds that are zero are zero: nothing like 1e-18 that the library's wrap would read as a turn.
        tiny = np.abs(g.Bw[g.Bw != 0])
        assert tiny.size == 0 or tiny.min() > 1e-12, g.Bw


def test_what_the_library_samples_lies_in_the_skill(exported):
    name, approximation, skill, d = exported
    region = tsr_layout.load(d)
    rng = np.random.default_rng(7)
    poses = np.array([tsr_layout.matrix_pose(region.sample(rng)) for _ in range(2000)])
    distance = skill.distance(poses)
    if approximation == "exact":
        assert d["max_error_m"] == 0 and d["max_error_rad"] == 0
        assert distance.max(axis=0).max() < 1e-9, distance.max(axis=0)
    else:  # within the stated bound, which is a bound: no sample beyond it
        assert np.all(distance[:, 0] <= d["max_error_m"] + 1e-12) and np.all(distance[:, 1] <= d["max_error_rad"] + 1e-12)
        assert distance[:, 0].max() > 0.2 * d["max_error_m"]  # and not loose by far


def test_every_pose_of_the_skill_is_in_the_region(exported):
    name, approximation, skill, d = exported
    region = tsr_layout.load(d)
    poses = skill.sample(2000 if isinstance(region, tsr_layout.Region) else 150, seed=11)
    if isinstance(region, tsr_layout.Region):
        inside = sum(region.contains(tsr_layout.pose_matrix(p)) for p in poses)
        assert inside == len(poses), f"{len(poses) - inside} of {len(poses)} poses of the skill outside"
    else:  # a chain holds a pose where its coordinates reach it
        rng = np.random.default_rng(3)
        worst = max(region.solve(tsr_layout.pose_matrix(p), rng) for p in poses)
        assert worst < 1e-6, worst
