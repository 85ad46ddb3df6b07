#pragma once
// The robot options `solve` and `reach` share (--robot, --package-path, --srdf, --base, --tip, --tcp,
// --fixed-pose, --scene), and the robot they load.
#include "nullspace_studio/skills/robot_setup.h"

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

namespace nss::cli {

struct RobotArgs
{
    std::string robot, srdf, base, tip, tcp, fixedPose, scene;
    std::vector<std::string> packagePaths;
};

void addRobotOptions(CLI::App* command, RobotArgs& a);
// The robot loaded (its warnings and the SRDF found said on stderr); throws InputError naming a bad file.
std::unique_ptr<RobotSetup> loadRobot(const RobotArgs& a);
Pose fixedPoseOf(const RobotArgs& a);

} // namespace nss::cli
