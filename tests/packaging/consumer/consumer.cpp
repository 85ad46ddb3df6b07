// A consumer of the installed libraries: SKILL.json in, five sampled poses and their distances out,
// then the first pose solved on a URDF arm (base and tip link given). Usage: consumer SKILL.json URDF BASE TIP
#include <nullspace_studio/error.h>
#include <nullspace_studio/kinematics/kinematics.h>
#include <nullspace_studio/kinematics/robot_model.h>
#include <nullspace_studio/io/skill_file.h>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv)
{
    if (argc != 5) {
        std::cerr << "usage: consumer SKILL.json URDF BASE TIP\n";
        return 2;
    }
    try {
        const nss::Skill skill = nss::readSkillFile(argv[1]);
        nss::Rng rng(7);
        for (int i = 0; i < 5; ++i) {
            const nss::Pose x = skill.nullspace->sample(rng);
            const nss::PoseResidual r = skill.nullspace->residual(x);
            std::printf("%s %.6f %.6f %.6f residual %.3g %.3g\n", skill.nullspace->name().c_str(), x.t.x(), x.t.y(), x.t.z(),
                        r.translation, r.rotation);
        }
        const nss::RobotModel robot = nss::loadUrdf(argv[2]);
        const nss::KinematicChain chain = nss::makeChain(robot, argv[3], argv[4]);
        const nss::Pose tip = nss::forwardKinematics(chain, chain.midpoint());
        std::printf("%s: %d joints, tip at mid-limits %.4f %.4f %.4f\n", robot.name.c_str(), chain.dof(), tip.t.x(), tip.t.y(),
                    tip.t.z());
    } catch (const nss::InputError& e) {
        std::cerr << e.message() << "\n";
        return 3;
    }
    return 0;
}
