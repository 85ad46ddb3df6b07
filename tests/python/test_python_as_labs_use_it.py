"""The module as labs use Python: skills and takes pickled (multiprocessing) and copied, skills to and from
dicts, arrays of one's own (writeable, C-ordered), reprs that say what a thing is, OSErrors for missing
files and every parameter checked as the command line checks it."""
import copy
import multiprocessing
import os
import pickle

import numpy as np
import pytest

import nullspace_studio as nss

DEMOS = os.environ["NSS_DEMOS"]
ROBOTS = os.environ["NSS_ROBOTS"]
OBJECTS = os.path.join(DEMOS, "..", "objects", "objects.json")
GRASP = os.path.join(DEMOS, "grasp.csv")


@pytest.fixture(scope="module")
def skill():
    return nss.fit(GRASP, fixed="Cup", constrained="Hand", objects=OBJECTS)


def samples_of(s):
    return s.sample(20, seed=4)


def test_a_skill_pickles_copies_and_crosses_to_worker_processes(skill):
    again = pickle.loads(pickle.dumps(skill))
    assert again.model == skill.model and again.constraints == skill.constraints
    # As saving and loading SKILL.json: a fitted skill's poses to the last bit or two (its document holds
    # every digit of its parameters; the fit's own state rounds once more), a loaded one's exactly.
    assert np.allclose(again.sample(50, seed=2), skill.sample(50, seed=2), rtol=0, atol=1e-14)
    assert np.array_equal(pickle.loads(pickle.dumps(again)).sample(50, seed=2), again.sample(50, seed=2))
    for c in (copy.copy(skill), copy.deepcopy(skill)):
        assert c is not skill and np.allclose(c.sample(10, seed=3), skill.sample(10, seed=3), rtol=0, atol=1e-14)
    edited = copy.deepcopy(skill)
    edited.constraints = edited.constraints[:1]
    assert len(skill.constraints) > 1  # a copy's edits stay its own
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        results = pool.map(samples_of, [skill, skill])
    assert all(np.allclose(r, samples_of(skill), rtol=0, atol=1e-14) for r in results)


def test_a_skill_goes_to_a_dict_and_back(skill):
    d = skill.to_dict()
    back = nss.Skill.from_dict(d)
    assert back.to_dict() == d
    assert np.allclose(back.sample(5, seed=1), skill.sample(5, seed=1), rtol=0, atol=1e-14)
    broken = dict(d)
    del broken["nullspace"]
    with pytest.raises(ValueError):
        nss.Skill.from_dict(broken)


def test_a_take_pickles_and_copies_with_its_gaps():
    take = nss.read_take(GRASP)
    for again in (pickle.loads(pickle.dumps(take)), copy.deepcopy(take)):
        assert again.frame_count == take.frame_count and again.bodies == take.bodies
        assert np.array_equal(again.body("Hand"), take.body("Hand"), equal_nan=True)
        assert np.array_equal(again.frames, take.frames) and again.frame_rate == take.frame_rate


def test_arrays_are_the_callers_own_and_reprs_say_what_things_are(skill, tmp_path):
    take = nss.read_take(GRASP)
    for a in (take.frames, take.times, take.body("Cup"), skill.sample(3)):
        assert a.flags.writeable and a.flags.c_contiguous
        a[...] = 0  # ours to change
    assert "cylindrical of Hand in Cup, 2 DoF" in repr(skill)
    found = nss.solve(skill, os.path.join(ROBOTS, "ur5", "ur5.urdf"), "base_link", "tool0",
                      [-0.45, -0.1, 0.07, 0.7071068, 0, 0, 0.7071068], count=2, seed=1)
    assert found.joints.flags.c_contiguous and found.joints.flags.writeable and found.joints.shape == (len(found), 6)
    found.joints[0, 0] = 1.0
    assert "solutions of 6 joints" in repr(found)


def test_missing_files_are_os_errors_and_bad_parameters_value_errors(skill, tmp_path):
    missing = str(tmp_path / "nowhere.csv")
    for call in (lambda: nss.read_take(missing), lambda: nss.Skill.load(missing), lambda: nss.fit(missing, fixed="Cup", constrained="Hand"),
                 lambda: nss.solve(skill, missing, "base", "tool0", [0, 0, 0, 0, 0, 0, 1])):
        with pytest.raises(FileNotFoundError, match="nowhere.csv"):
            call()
    for kwargs, what in (({"min_hold": float("nan")}, "min_hold"), ({"min_hold": -1}, "min_hold"), ({"min_hold": 100}, "min_hold"),
                         ({"max_error": (float("nan"), 5)}, "max_error"), ({"max_error": (8, 500)}, "max_error"),
                         ({"min_inliers": 0}, "min_inliers")):
        with pytest.raises(ValueError, match=what):
            nss.fit(GRASP, fixed="Cup", constrained="Hand", **kwargs)
    with pytest.raises(ValueError, match="n must not be negative"):
        skill.sample(-1)
    ur5 = os.path.join(ROBOTS, "ur5", "ur5.urdf")
    for kwargs, what in (({"count": 0}, "count"), ({"attempts": 0}, "attempts"), ({"search": -1}, "search")):
        with pytest.raises(ValueError, match=what):
            nss.solve(skill, ur5, "base_link", "tool0", [0.4, 0, 0.1, 0, 0, 0, 1], **kwargs)


def interrupted_after(call, delay=0.3):
    """Runs call() with SIGINT sent to the process from another thread after `delay` seconds, as Ctrl+C
    would: the seconds from the signal to the KeyboardInterrupt (None when the call ended first)."""
    import signal
    import threading
    import time
    sent = []

    def send():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(delay, send)
    timer.start()
    try:
        call()
    except KeyboardInterrupt:
        return time.monotonic() - sent[0]
    finally:
        timer.cancel()
    return None


def test_ctrl_c_stops_long_calls_within_a_fifth_of_a_second(skill):
    ur5 = os.path.join(ROBOTS, "ur5", "ur5.urdf")
    calls = {
        "solve": lambda: nss.solve(skill, ur5, "base_link", "tool0", [0.45, -0.1, 0.07, 0.7071068, 0, 0, 0.7071068], count=200000, seed=1),
        "sample": lambda: skill.sample(20_000_000, seed=1),
        "fit": lambda: [nss.fit(GRASP, fixed="Cup", constrained="Hand", objects=OBJECTS) for _ in range(100)],
    }
    for name, call in calls.items():
        after = interrupted_after(call)
        assert after is not None, f"{name} ended before the interrupt"
        assert after < 0.2, f"{name}: KeyboardInterrupt {after:.3f} s after Ctrl+C"


def test_the_type_stubs_are_the_module():
    """_core.pyi beside the module (with py.typed) names every public name of it, with each function's
    parameters in order, as the module's own signatures give them."""
    import ast
    import inspect
    import re
    from nullspace_studio import _core
    folder = os.path.dirname(_core.__file__)
    assert os.path.exists(os.path.join(folder, "py.typed"))
    tree = ast.parse(open(os.path.join(folder, "_core.pyi")).read())
    stub = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            stub[node.name] = [a.arg for a in node.args.args]
        elif isinstance(node, ast.ClassDef):
            stub[node.name] = {n.name: [a.arg for a in n.args.args] for n in node.body if isinstance(n, ast.FunctionDef)}
        elif isinstance(node, ast.AnnAssign):
            stub[node.target.id] = None

    def parameters(f):  # from pybind11's signature line: name(a: T, b: T = x) -> R
        line = (f.__doc__ or "").splitlines()[0]
        inside = line[line.index("(") + 1:line.rindex(") ->")]
        return [p.split(":")[0].strip() for p in re.split(r",\s*(?=\w+:)", inside) if p.strip()]

    public = [n for n in dir(_core) if not n.startswith("_")] + ["__version__"]
    for name in public:
        assert name in stub, f"{name} is not in _core.pyi"
        obj = getattr(_core, name)
        if inspect.isclass(obj) and not issubclass(obj, BaseException):
            for member, value in vars(obj).items():
                if member.startswith("_") and member not in ("__len__", "__copy__", "__deepcopy__", "__getstate__", "__setstate__"):
                    continue
                assert member in stub[name], f"{name}.{member} is not in _core.pyi"
                if callable(value) and not isinstance(value, property) and stub[name][member] and "self" in stub[name][member]:
                    assert parameters(getattr(obj, member)) == stub[name][member], f"{name}.{member}"
        elif callable(obj) and not inspect.isclass(obj):
            assert parameters(obj) == stub[name], name


def test_a_stand_off_into_the_cup_or_metres_away_is_refused(skill, tmp_path):
    """A stand-off of -5 m would build a grasp around a cylinder of 4.96 m: from_constraints and the
    command's sample --from-constraints refuse it, naming the constraint."""
    import subprocess
    constraints = skill.constraints
    row = next(i for i, c in enumerate(constraints) if c["type"] == "Distance" and c["fixed"]["geometry"] == "wall")
    for metres in (-5.0, 5.0):
        edited = copy.deepcopy(skill)
        cs = edited.constraints
        cs[row]["value"] = metres
        cs[row].pop("range", None)
        edited.constraints = cs
        with pytest.raises(nss.JobError, match=r"contradictory constraints: Distance\(Hand/palm, Cup/wall\)"):
            edited.from_constraints()
        edited.save(tmp_path / "edited.skill.json")
        r = subprocess.run([os.environ["NSS_EXE"], "sample", str(tmp_path / "edited.skill.json"), "--from-constraints", "--count", "5"],
                           capture_output=True, text=True)
        assert r.returncode != 0 and "contradictory constraints: Distance(Hand/palm, Cup/wall)" in r.stderr, r.stderr
