#pragma once
// A skill as robot software reads it (`export`, INTERFACES.md): the nullspace as a URDF chain of virtual
// joints from the fixed frame's link to the constrained frame's link.
#include "nss/nullspace.h"

#include <string>

namespace nss {

struct UrdfExportOptions
{
    std::string fixedLink, constrainedLink;  // the links the chain joins (the skill's frame names by default)
};

// What an export wrote, for the command's report.
struct ExportSummary
{
    std::string text;    // the file's content
    int joints = 0;      // movable joints of their own (the skill's DoF)
    int mimics = 0;      // joints that follow another (a circle's turn taken back, a helix's lead)
};

// The URDF of a skill's bounded nullspace: every joint configuration within the limits gives a pose of the
// skill, and every pose is reached. Throws JobError naming the model (and why) when no chain holds it.
ExportSummary skillUrdf(const NullspaceModel& nullspace, const UrdfExportOptions& options);

// URDF's roll, pitch, yaw of a rotation (R = Rz(yaw) Ry(pitch) Rx(roll)), stable at gimbal lock.
Vec3 urdfRpy(const Mat3& R);

} // namespace nss
