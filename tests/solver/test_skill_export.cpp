// The URDF export of every exportable model, read back by the URDF loader (urdfdom) and our kinematics,
// as a planner would use it: joint values within the limits land in the skill, and the skill's samples
// are reached by joint values within the limits.
#include "nullspace_studio/error.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/kinematics/ik.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "../model/scattered_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace nss;

using test::scatteredModel;

TEST(SkillExport, EveryExportableModelsUrdfIsItsNullspace)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("nss_export_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    Rng rng(21);
    int written = 0, refused = 0;
    for (bool whole : {false, true})
        for (const std::string& name : candidateModelNames()) {
            SCOPED_TRACE(name + (whole ? " (full turns)" : ""));
            auto m = scatteredModel(name, rng, whole);
            ExportSummary e;
            try {
                e = skillUrdf(*m, {"Cup", "Hand"});
            } catch (const JobError& err) {
                EXPECT_NE(std::string(err.what()).find("cannot be exported as URDF joints: its rotation bounds are a box"), std::string::npos)
                    << err.what();
                ++refused;
                continue;
            }
            ++written;
            const std::string path = (dir / "skill.urdf").string();
            std::ofstream(path) << e.text;
            const RobotModel robot = loadUrdf(path);
            const KinematicChain chain = makeChain(robot, "Cup", "Hand");
            ASSERT_EQ(chain.dof(), m->dof());
            EXPECT_EQ(e.joints, m->dof());
            const Eigen::VectorXd lo = chain.lower(), hi = chain.upper();
            for (int k = 0; k < 100; ++k) {
                Eigen::VectorXd q(chain.dof());
                for (int i = 0; i < chain.dof(); ++i)
                    q[i] = std::isfinite(lo[i]) ? std::uniform_real_distribution<double>(lo[i], hi[i])(rng)
                                                : std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
                const PoseResidual r = m->residual(forwardKinematics(chain, q));
                ASSERT_LT(r.translation, 1e-9);
                ASSERT_LT(r.rotation, 1e-9);
            }
            int reached = 0;
            for (int k = 0; k < 30; ++k) {
                IkOptions ik;
                ik.tolerance = 1e-9;
                ik.timeoutMs = 100;
                ik.seed = uint64_t(k + 1);
                const IkResult r = solveIk(chain, m->sample(rng), chain.midpoint(), ik);
                reached += r.solved;
            }
            EXPECT_EQ(reached, 30);
        }
    EXPECT_EQ(written, 60);
    EXPECT_EQ(refused, 8);
    std::filesystem::remove_all(dir);
}

TEST(SkillExport, UrdfRpyRoundTripsAtAndNearGimbalLock)
{
    Rng rng(4);
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    for (int k = 0; k < 2000; ++k) {
        const double pitch = k % 3 == 0 ? (k % 2 ? 1 : -1) * (M_PI / 2 - std::pow(10.0, -(k % 13))) : u(rng) / 2;
        const Mat3 R = rotAxis(Vec3::UnitZ(), u(rng)) * rotAxis(Vec3::UnitY(), pitch) * rotAxis(Vec3::UnitX(), u(rng));
        const Vec3 rpy = urdfRpy(R);
        const Mat3 back = rotAxis(Vec3::UnitZ(), rpy[2]) * rotAxis(Vec3::UnitY(), rpy[1]) * rotAxis(Vec3::UnitX(), rpy[0]);
        ASSERT_LT((back - R).norm(), 1e-9) << "pitch " << pitch;
    }
}
