#pragma once
// The robots the editor offers ready to use (our descriptions in robots/), each with its chain, the
// hand frame the demonstrator's hand maps to, and a spot in its workspace where a skill's fixed
// object sits when the robot is placed beside it.
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/pose.h"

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
    std::vector<std::string> packagePaths;  // where its package:// meshes resolve, besides ROS's environment
};

// The robots folder: $NSS_ROBOTS_DIR, else ../share/nullspace-studio/robots beside the executable,
// else the source tree's (a build that is not installed).
QString robotsDirectory();
std::vector<RobotPreset> robotPresets();

// A preset for the URDF at `path` (already read as `model`): the chain from the root link to `tip`
// (empty: the link at the end of the longest chain of movable joints), the hand frame at the tip, and
// the fixed object placed where the tip reaches at mid range. Throws std::invalid_argument for a tip
// that is not a link or a robot without movable joints.
RobotPreset presetFromUrdf(const QString& path, const RobotModel& model, const std::string& tip = {});
// The links that end a chain of movable joints (candidates for the tip): those named like a tool or a
// hand first (tool0, ee_link, flange, r_hand_dh_frame), then fingers and the rest, sensor, skin, eye,
// foot and leg frames last; the longest chain first within each.
std::vector<std::string> tipCandidates(const RobotModel& model);
// How much a link's name sounds like where a tool goes: 0 a tool or hand, 1 a finger or anything else,
// 2 a sensor, skin, camera, eye, foot or leg frame.
int toolLikeness(const std::string& link);

} // namespace nss::gui
