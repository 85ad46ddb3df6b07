#pragma once
// A robot ready to solve a skill for, loaded as `solve` and the Python module load it: the URDF (package
// URIs resolved), its collision matrix (the SRDF given, or the package's own when found), the chain from
// base to tip with its TCP, and the scene's obstacles.
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/collision/collision_matrix.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nss {

struct RobotSetupOptions
{
    std::string urdf, srdf, base, tip;
    std::vector<std::string> packagePaths;
    Pose tcp;                          // the constrained frame in the tip link
    std::vector<SceneObject> scene;    // obstacles in the base link's frame
};

class RobotSetup
{
public:
    // Throws InputError naming the file (URDF, SRDF) or std::invalid_argument (a link not in the robot).
    explicit RobotSetup(const RobotSetupOptions& options);
    ~RobotSetup();  // out of line: the library destroys what it allocates
    RobotSetup(const RobotSetup&) = delete;
    RobotSetup& operator=(const RobotSetup&) = delete;

    const RobotModel& model() const { return mModel; }
    const KinematicChain& chain() const { return mChain; }
    const CollisionWorld& world() const { return *mWorld; }
    const std::optional<std::string>& srdfFound() const { return mSrdfFound; }  // found beside the package, not given
    // What could not be loaded (a mesh URI not found...), each naming the robot file.
    std::vector<std::string> warnings() const;

private:
    RobotModel mModel;
    std::optional<std::string> mSrdfFound;
    AllowedCollisions mAllowed;
    KinematicChain mChain;
    std::vector<SceneObject> mScene;
    std::unique_ptr<CollisionWorld> mWorld;
};

} // namespace nss
