#pragma once
// A robot's kinematic tree, immutable once loaded (Pinocchio's Model): links, joints, limits, geometry.
// No urdfdom type appears here: only src/urdf_loader.cpp includes urdfdom.
#include "nullspace_studio/pose.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace nss {

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

struct JointLimits
{
    double lower = 0, upper = 0, velocity = 0, effort = 0;
};

// q = multiplier * q(master) + offset (URDF <mimic>), applied by the kinematics.
struct Mimic
{
    int master = -1;
    double multiplier = 1, offset = 0;
};

struct RobotJoint
{
    std::string name;
    JointType type = JointType::Fixed;
    int parentLink = -1, childLink = -1;
    Pose origin;              // child frame at q = 0, in the parent link's frame
    Vec3 axis = Vec3::UnitX();  // unit, in the child frame
    std::optional<JointLimits> limits;  // none for continuous and fixed joints
    std::optional<Mimic> mimic;
};

// Collision or visual geometry of a link: a primitive or a mesh file (path resolved, may be unloadable).
struct LinkShape
{
    enum Kind { Box, Cylinder, Sphere, MeshFile } kind = Box;
    Pose origin;
    Vec3 size = Vec3::Zero();  // box: full sizes; cylinder: (radius, length, 0); sphere: (radius, 0, 0)
    std::string meshPath;      // MeshFile: resolved path
    std::string meshUri;       // MeshFile: as the description wrote it, for messages
    Vec3 meshScale = Vec3::Ones();
    std::optional<std::array<float, 4>> colour;  // a visual's URDF material colour (rgba), if it has one
};

struct RobotLink
{
    std::string name;
    int parentJoint = -1;  // -1 for the root
    std::vector<LinkShape> visuals, collisions;
    std::vector<std::string> unresolvedVisuals;  // mesh URIs of visuals that could not be found
};

struct RobotModel
{
    std::string name, file;
    std::vector<RobotLink> links;
    std::vector<RobotJoint> joints;
    int root = -1;
    std::vector<std::string> warnings;  // e.g. a mesh URI that could not be resolved

    int linkIndex(const std::string& name) const;
    int jointIndex(const std::string& name) const;
};

struct UrdfOptions
{
    std::vector<std::string> packagePaths;  // package://NAME/... resolves to DIR/NAME/... (before the environment)
    bool useEnvironment = true;             // also ROS_PACKAGE_PATH and AMENT_PREFIX_PATH
};

// Parses a URDF file as robot packages ship it (xacro-expanded files included; package:// URIs resolved
// as PackageResolver says). Throws InputError naming the file: bad XML, real xacro content (FILE:LINE), a
// revolute or prismatic joint without limits, a mimic of a missing joint, an unsupported joint type
// (floating, planar). A mesh that cannot be found is a warning naming its URI, not an error.
RobotModel loadUrdf(const std::string& path, const UrdfOptions& options = {});

} // namespace nss
