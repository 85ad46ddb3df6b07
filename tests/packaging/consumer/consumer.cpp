// A consumer of the installed libraries, walking the whole public path as a lab's controller would:
// SKILL.json read, sampled and measured; a take read and fitted; the skill solved on a URDF arm (with a
// scene) and exported as URDF joints and a TSR. Built by tests/packaging with the project's flags, with
// -march=native and with -O0 -g, under AddressSanitizer: types that cross the library's boundary must
// not change with the consumer's flags.
// Usage: consumer SKILL.json TAKE.csv URDF BASE TIP
#include <nullspace_studio/error.h>
#include <nullspace_studio/export/skill_export.h>
#include <nullspace_studio/fitting/fit_job.h>
#include <nullspace_studio/io/skill_file.h>
#include <nullspace_studio/io/take_io.h>
#include <nullspace_studio/kinematics/kinematics.h>
#include <nullspace_studio/kinematics/robot_model.h>
#include <nullspace_studio/skills/robot_setup.h>
#include <nullspace_studio/skills/skill_solver.h>

#include <cstdio>
#include <iostream>
#include <vector>

int main(int argc, char** argv)
{
    if (argc != 6) {
        std::cerr << "usage: consumer SKILL.json TAKE.csv URDF BASE TIP\n";
        return 2;
    }
    try {
        const nss::Skill skill = nss::readSkillFile(argv[1]);
        nss::Rng rng(7);
        std::vector<nss::Pose> poses;
        for (int i = 0; i < 5; ++i) {
            const nss::Pose x = skill.nullspace->sample(rng);
            const nss::PoseResidual r = skill.nullspace->residual(x);
            poses.push_back(x);
            std::printf("%s %.6f %.6f %.6f residual %.3g %.3g\n", skill.nullspace->name().c_str(), x.t.x(), x.t.y(), x.t.z(),
                        r.translation, r.rotation);
        }
        // The fit, from the take.
        const nss::Recording take = nss::readTake(argv[2]);
        nss::FitRequest request;
        request.fixed.body = "Cup";
        request.constrained.body = "Hand";
        const nss::FitOutcome fit = nss::runFit({&take}, request);
        if (!fit.best()) throw nss::JobError("the take fitted no model");
        std::printf("fitted %s to %zu poses\n", fit.best()->model->name().c_str(), fit.used.size());
        // The robot, its chain and a scene; solutions of the skill where the cup stands.
        const nss::RobotModel robot = nss::loadUrdf(argv[3]);
        const nss::KinematicChain chain = nss::makeChain(robot, argv[4], argv[5]);
        const Eigen::VectorXd middle = chain.midpoint();
        const nss::Pose tip = nss::forwardKinematics(chain, middle);
        std::printf("%s: %d joints, tip at mid-limits %.4f %.4f %.4f\n", robot.name.c_str(), chain.dof(), tip.t.x(), tip.t.y(),
                    tip.t.z());
        nss::RobotSetupOptions setup;
        setup.urdf = argv[3];
        setup.base = argv[4];
        setup.tip = argv[5];
        nss::SceneObject table;
        table.name = "table";
        table.pose.t = nss::Vec3(-0.55, -0.1, -0.02);
        table.shape.kind = nss::LinkShape::Box;
        table.shape.size = nss::Vec3(0.6, 0.8, 0.04);
        setup.scene.push_back(table);
        const nss::RobotSetup arm(setup);
        const nss::Pose cup = nss::Pose::fromQuat(nss::Quat(0.7071068, 0.7071068, 0, 0), nss::Vec3(-0.45, -0.1, 0.07));
        {
            const nss::SkillSolveRun run = nss::solveSkillPoses(arm.chain(), arm.world(), *fit.best()->model, cup, 4, 1);
            std::printf("solved %zu of 4\n", run.solutions.size());
            for (const nss::SkillSolution& s : run.solutions)
                std::printf("  q[0] %.4f, reached %.4f %.4f %.4f\n", s.q[0], s.reached.t.x(), s.reached.t.y(), s.reached.t.z());
        }  // the solutions destroyed here, in the consumer's code
        // The exports.
        nss::ExportLinks links{"Cup", "Hand"};
        const nss::ExportSummary urdf = nss::skillUrdf(*skill.nullspace, links);
        const nss::ExportSummary tsr = nss::skillTsr(*skill.nullspace, links);
        std::printf("exported: URDF %d joints (%zu bytes), TSR %s (%zu bytes)\n", urdf.joints, urdf.text.size(),
                    tsr.exact ? "exact" : "outer", tsr.text.size());
    } catch (const nss::InputError& e) {
        std::cerr << e.message() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "consumer: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
