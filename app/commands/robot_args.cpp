#include "robot_args.h"

#include "cli_common.h"

#include <iostream>

namespace nss::cli {

void addRobotOptions(CLI::App* c, RobotArgs& a)
{
    c->add_option("--robot", a.robot, "Robot description (URDF)")->required()->check(CLI::ExistingFile);
    c->add_option("--package-path", a.packagePaths, "Where package://NAME/... mesh URIs resolve (DIR/NAME/...)");
    c->add_option("--srdf", a.srdf, "MoveIt's SRDF: its disable_collisions pairs are not checked (default: the package's own, if found)")
        ->check(CLI::ExistingFile);
    c->add_option("--base", a.base, "Base link of the chain")->required();
    c->add_option("--tip", a.tip, "Tip link of the chain")->required();
    c->add_option("--tcp", a.tcp, "x,y,z,qx,qy,qz,qw: the constrained frame in the tip link (default identity)");
    c->add_option("--fixed-pose", a.fixedPose, "x,y,z,qx,qy,qz,qw: the fixed frame in the base link")->required();
    c->add_option("--scene", a.scene, "SCENE.json: obstacles in the base link frame")->check(CLI::ExistingFile);
}

Pose fixedPoseOf(const RobotArgs& a) { return parsePose(a.fixedPose, "--fixed-pose"); }

std::unique_ptr<RobotSetup> loadRobot(const RobotArgs& a)
{
    RobotSetupOptions ro;
    ro.urdf = a.robot;
    ro.srdf = a.srdf;
    ro.base = a.base;
    ro.tip = a.tip;
    ro.packagePaths = a.packagePaths;
    ro.tcp = a.tcp.empty() ? Pose{} : parsePose(a.tcp, "--tcp");
    if (!a.scene.empty()) ro.scene = readScene(a.scene);
    auto robot = std::make_unique<RobotSetup>(ro);
    for (const auto& w : robot->warnings()) std::cerr << w << "\n";
    if (robot->srdfFound()) std::cerr << a.robot << ": using the SRDF " << *robot->srdfFound() << "\n";
    return robot;
}

} // namespace nss::cli
