#!/usr/bin/env python3
"""Finds a layout of the tea task that the iCub's left arm and torso can play: writes tea.icub.json
and scene.icub.json here and stops at the first layout that solves all nine steps.

The table's steps (pull, place, move) share one table pose; the cup and the bottles are symmetric
about their axes, so the steps holding them (grasp, pour, stir) may turn their frame about the
vertical: those yaws are chosen greedily, step by step, to solve the longest prefix of the task
(seed 1). A layout that solves all nine is kept only if it does so for seeds 2 to 6 as well.

Usage: resources/tasks/tea/find-icub-layout.py [path/to/nullspace-studio]
"""
import itertools
import json
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
NSS = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, '../../../build/app/nullspace-studio')
TASK, SCENE = os.path.join(HERE, 'tea.icub.json'), os.path.join(HERE, 'scene.icub.json')


def upright(yaw):
    """The quaternion [qx, qy, qz, qw] of Rz(yaw) * Rx(90 deg): an object's y (Motive's up) along z."""
    s, c = math.sin(math.pi / 4), math.cos(math.pi / 4)
    sz, cz = math.sin(yaw / 2), math.cos(yaw / 2)
    return [cz * s, sz * s, sz * c, cz * c]


def tcp(x, y, z):
    """The demonstrator's hand frame (offset x, y, z to the held frame) in iKin's palm frame: half a
    turn about x, since the palm frame's z leaves the back of the hand."""
    return [x, -y, -z, 1, 0, 0, 0]


def write(cup, tea, milk, table_yaw, yaws, seed=1):
    cx, cy, cz = cup

    def pose(x, y, z, yaw):
        return [round(v, 4) for v in (x, y, z)] + [round(v, 7) for v in upright(yaw)]

    steps = [
        ("pull the tray", "pull", pose(cx, cy, cz, table_yaw), tcp(0.03, 0, 0.08)),
        ("grasp the tea", "grasp", pose(cx + tea[0], cy + tea[1], cz + 0.11, yaws[1]), tcp(0, 0, 0)),
        ("pour the tea", "pour", pose(cx, cy, cz + 0.05, yaws[2]), tcp(0, 0, 0.065)),
        ("place the tea", "place", pose(cx, cy, cz, table_yaw), tcp(0, 0, 0.065)),
        ("grasp the milk", "grasp", pose(cx + milk[0], cy + milk[1], cz + 0.11, yaws[4]), tcp(0, 0, 0)),
        ("pour the milk", "pour", pose(cx, cy, cz + 0.05, yaws[5]), tcp(0, 0, 0.065)),
        ("place the milk", "place", pose(cx, cy, cz, table_yaw), tcp(0, 0, 0.065)),
        ("stir", "mix", pose(cx, cy, cz + 0.05, yaws[7]), tcp(0, -0.13, 0.065)),
        ("move the cup", "move", pose(cx, cy, cz, table_yaw), tcp(0, 0, 0.065)),
    ]
    task = {"robot": "../../../robots/icub/icub_upper_body.urdf", "base": "root_link", "tip": "l_hand_dh_frame",
            "scene": "scene.icub.json", "objects": "../../objects/objects.json", "hand": "Hand",
            "steps": [{"name": n, "skill": "skills/%s.skill.json" % s, "fixed_pose": p, "tcp": t} for n, s, p, t in steps]}
    with open(TASK, 'w') as f:
        json.dump(task, f, indent=2)
    with open(SCENE, 'w') as f:
        json.dump({"objects": [{"name": "table", "pose": [round(cx + TABLE_X, 4), TABLE_Y, round(cz - 0.025, 4), 0, 0, 0, 1],
                                "box": [TABLE_DEPTH, TABLE_WIDTH, 0.05]}]}, f)
    out = subprocess.run([NSS, 'sequence', TASK, '--seed', str(seed), '-o', os.devnull], capture_output=True, text=True)
    return len(re.findall(r'^step \d+ .*joints moved', out.stdout + out.stderr, re.M))


# The table top at the cup's foot, in front of the robot's left side (the right arm hangs at y > 0.05):
# its centre TABLE_X behind the cup, at y = TABLE_Y.
TABLE_X, TABLE_Y, TABLE_DEPTH, TABLE_WIDTH = -0.06, -0.19, 0.3, 0.4


def on_table(cup, tea, milk):
    """The cup (radius 4 cm) and both bottles (3.5 cm) stand on the table top."""
    x0, x1 = TABLE_X - TABLE_DEPTH / 2, TABLE_X + TABLE_DEPTH / 2  # relative to the cup
    y0, y1 = TABLE_Y - TABLE_WIDTH / 2, TABLE_Y + TABLE_WIDTH / 2
    feet = [((0, cup[1]), 0.04), ((tea[0], cup[1] + tea[1]), 0.035), ((milk[0], cup[1] + milk[1]), 0.035)]
    return all(x0 + r <= x <= x1 - r and y0 + r <= y <= y1 - r for (x, y), r in feet)


YAWS = [0, math.pi / 2, math.pi, -math.pi / 2, math.pi / 4, 3 * math.pi / 4, -math.pi / 4, -3 * math.pi / 4]
best = 0
for table_yaw in [math.pi / 2, math.pi, 3 * math.pi / 4]:
    for cup in itertools.product([-0.18, -0.21, -0.24], [-0.05, -0.1, -0.15], [-0.05, 0.0, -0.1]):
        for tea, milk in [((0.0, -0.12), (0.0, 0.1)), ((0.05, -0.1), (-0.05, -0.1)), ((-0.05, -0.12), (0.05, -0.12))]:
            if not on_table(cup, tea, milk):
                continue
            yaws = [table_yaw] * 9
            solved = write(cup, tea, milk, table_yaw, yaws)
            for k in [1, 2, 4, 5, 7]:  # the steps whose objects are symmetric
                if solved != k:
                    if solved < k:
                        break
                    continue
                solved, yaws[k] = max((write(cup, tea, milk, table_yaw, yaws[:k] + [y] + yaws[k + 1:]), y) for y in YAWS)
            solved = write(cup, tea, milk, table_yaw, yaws)
            if solved > best:
                best = solved
                print(solved, "steps: table yaw", round(table_yaw, 3), "cup", cup, "tea", tea, "milk", milk, flush=True)
            if solved == 9 and all(write(cup, tea, milk, table_yaw, yaws, seed) == 9 for seed in range(2, 7)):
                write(cup, tea, milk, table_yaw, yaws)
                print("all nine steps for seeds 1 to 6: written", TASK)
                sys.exit(0)
sys.exit("no layout solves all nine steps")
