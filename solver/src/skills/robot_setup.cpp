#include "nullspace_studio/skills/robot_setup.h"

#include "nullspace_studio/kinematics/robot_files.h"

namespace nss {

RobotSetup::~RobotSetup() = default;

RobotSetup::RobotSetup(const RobotSetupOptions& o) : mModel(loadUrdf(o.urdf, {o.packagePaths}))
{
    CollisionMatrixOptions matrix;
    matrix.srdf = o.srdf.empty() ? findSrdf(o.urdf, mModel.name) : std::optional<std::string>(o.srdf);
    if (matrix.srdf && o.srdf.empty()) mSrdfFound = matrix.srdf;
    mAllowed = robotAllowedCollisions(mModel, matrix);
    mChain = makeChain(mModel, o.base, o.tip, o.tcp);
    mScene = o.scene;
    mWorld = std::make_unique<CollisionWorld>(mChain, mScene, &mAllowed);
}

std::vector<std::string> RobotSetup::warnings() const
{
    std::vector<std::string> w;
    for (const auto& m : mModel.warnings) w.push_back(mModel.file + ": warning: " + m);
    for (const auto& m : mWorld->warnings()) w.push_back(mModel.file + ": warning: " + m);
    return w;
}

} // namespace nss
