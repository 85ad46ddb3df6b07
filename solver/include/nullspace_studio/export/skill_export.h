#pragma once
// A skill as robot software reads it (`export`, INTERFACES.md): the nullspace as a URDF chain of virtual
// joints from the fixed frame's link to the constrained frame's link.
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <string>

namespace nss {

// The names an export gives the skill's two frames: the URDF's links, the TSR's and MoveIt's frame and
// link names (the skill's frame names by default).
struct ExportLinks
{
    std::string fixedLink, constrainedLink;
};

// What an export wrote, for the command's report.
struct ExportSummary
{
    std::string text;    // the file's content
    int joints = 0;      // URDF: movable joints of their own (the skill's DoF)
    int mimics = 0;      // URDF: joints that follow another (a circle's turn taken back, a helix's lead)
    // TSR and MoveIt: exact, or an outer approximation (it holds every pose of the skill) whose poses lie
    // within these of the skill (TSR: a computed upper bound).
    bool exact = true;
    double errorM = 0, errorRad = 0;
    double coverage = 1;  // the share of fresh skill samples inside the region (1 for an outer one)
};

// The URDF of a skill's bounded nullspace: every joint configuration within the limits gives a pose of the
// skill, and every pose is reached. Throws JobError naming the model (and why) when no chain holds it.
ExportSummary skillUrdf(const NullspaceModel& nullspace, const ExportLinks& options);

// The robot's URDF (robotFile, as loadUrdf reads it) with the skill's chain appended reversed after the
// link `tip`, through `tcp` (the constrained frame's pose in the tip link): one serial chain from the
// robot's root to a link named after the fixed frame. A serial IK (KDL, TRAC-IK, MoveIt's plugins) given
// the fixed object's pose as that link's target solves the skill; couplings are <mimic> joints. Throws
// InputError naming the robot file (no such tip, a link or joint of that name already there) and JobError
// where no chain holds the model.
ExportSummary skillUrdfAttached(const NullspaceModel& nullspace, const ExportLinks& options, const std::string& robotFile,
                                const std::string& tip, const Pose& tcp = {}, const UrdfOptions& urdf = {});

// Berenson's Task Space Region as the tsr library (personalrobotics) reads it: one region (T0_w, Tw_e as
// nested 4x4 lists, Bw 6x2: x, y, z, roll, pitch, yaw) exact where the model is a box of translations then
// rotations about the axes of one frame; a chain of regions ({"tsrs": [...]}) exact for any joint chain
// without couplings; else an outer region holding every pose, its largest error a computed bound.
ExportSummary skillTsr(const NullspaceModel& nullspace, const ExportLinks& options, unsigned long long seed = 1);

// A moveit_msgs/Constraints message as YAML: the constrained link's origin in an oriented box, its
// orientation within rotation-vector tolerances of the skill's mean: an outer approximation in general.
ExportSummary skillMoveItConstraints(const NullspaceModel& nullspace, const ExportLinks& options,
                                     unsigned long long seed = 1);

// URDF's roll, pitch, yaw of a rotation (R = Rz(yaw) Ry(pitch) Rx(roll)), stable at gimbal lock.
Vec3 urdfRpy(const Mat3& R);

} // namespace nss
