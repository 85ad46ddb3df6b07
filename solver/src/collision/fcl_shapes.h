#pragma once
// FCL geometry of link and scene shapes, private to the solver (collision.cpp, collision_matrix.cpp).
// A mesh file is read once per process and scale, and shared by every robot and scene that uses it.
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/pose.h"

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <string>

namespace nss::fclshapes {

using Geometry = fcl::CollisionGeometryd;

// Throws InputError when a mesh cannot be read.
std::shared_ptr<Geometry> makeGeometry(const LinkShape& shape, const std::string& what);
fcl::Transform3d toFcl(const Pose& p);

// Every collision shape of a robot's links, with the links' own warnings for shapes that cannot be read.
struct RobotPart
{
    int link = -1;
    Pose offset;  // shape in its link
    std::shared_ptr<Geometry> geometry;
};
std::vector<RobotPart> robotParts(const RobotModel& model, std::vector<std::string>* warnings);

// Whether two placed parts touch.
bool collide(const Geometry& a, const Pose& pa, const Geometry& b, const Pose& pb);

} // namespace nss::fclshapes
