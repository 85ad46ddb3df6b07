#pragma once
// The robots the editor offers ready to use (our descriptions in robots/), each with its chain, the
// hand frame the demonstrator's hand maps to, and a spot in its workspace where a skill's fixed
// object sits when the robot is placed beside it.
#include "nss/pose.h"

#include <QString>

#include <vector>

namespace nss::gui {

struct RobotPreset
{
    QString id, label;   // id: stable (projects, settings); label: shown
    QString urdf;        // path of the URDF file
    std::string base, tip;
    Pose tcp;            // the constrained frame in the tip link
    Pose fixedInRoot;    // where "Place beside" puts the fixed object, in the robot's root link
};

// The robots folder: $NSS_ROBOTS_DIR, else ../share/nullspace-studio/robots beside the executable,
// else the source tree's (a build that is not installed).
QString robotsDirectory();
std::vector<RobotPreset> robotPresets();

} // namespace nss::gui
