"""Nullspace Studio: robot skills learned from human demonstrations as geometric nullspaces.

Poses are rows x, y, z, qx, qy, qz, qw (metres; unit quaternions, Motive's order), relative poses are the
constrained frame expressed in the fixed frame, and every function means what the command of the same name
means (see `nullspace-studio --help`).

    import nullspace_studio as nss
    skill = nss.fit("grasp.csv", fixed="Cup", constrained="Hand", objects="objects.json")
    poses = skill.sample(100, seed=1)          # (100, 7)
    skill.distance(poses)                      # (100, 2): metres, radians
    skill.save("grasp.skill.json")
"""
from ._core import (InputError, JobError, Reach, Skill, Solutions, Take, __version__, fit, read_take, solve)

__all__ = ["InputError", "JobError", "Reach", "Skill", "Solutions", "Take", "fit", "read_take", "solve", "__version__"]
