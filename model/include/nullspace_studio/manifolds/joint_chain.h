#pragma once
// A nullspace as a chain of one-DoF joints from the fixed frame to the constrained frame: what a URDF
// (export --format urdf), an IK solver or a planner can treat as extra joints. Only models that such a
// chain holds exactly have one (NullspaceModel::jointChain).
#include "nullspace_studio/manifolds/coordinates.h"
#include "nullspace_studio/pose.h"

#include <string>
#include <vector>

namespace nss {

// One joint: a fixed placement in the previous joint's frame, then its motion (a turn about or a slide
// along `axis`, in the joint's frame) by its value.
struct ChainJoint
{
    enum class Type { Fixed, Revolute, Prismatic };
    Type type = Type::Fixed;
    std::string name;            // a suffix naming what it moves ("phi", "spin", "turn_back")
    Pose origin;
    Vec3 axis = Vec3::UnitZ();   // unit
    double lo = 0, hi = 0;       // limits of a joint of its own
    bool continuous = false;     // a full turn: no limits
    int mimic = -1;              // the joint whose value this one follows (value = multiplier * that value)
    double multiplier = 1;
    int coordinate = -1;         // the chart coordinate this joint's value equals (-1: none, e.g. Euler angles)
};

struct JointChain
{
    std::vector<ChainJoint> joints;

    // Appends a joint of its own, driven by chart coordinate `index` (limits from its bounds); returns its index.
    int addCoordinate(ChainJoint::Type type, const Pose& origin, const Vec3& axis, const Coordinate& c, int index,
                      const std::string& name);
    // Appends a joint following joint `leader` times `multiplier` (a URDF mimic joint).
    int addMimic(ChainJoint::Type type, const Pose& origin, const Vec3& axis, int leader, double multiplier,
                 const std::string& name);
    void addFixed(const Pose& origin);
    // Appends three revolute joints (Z-Y-X Euler angles) that together reach every rotation.
    void addAnyRotation();
    // The values of every joint (mimics included) for the given values of the joints of their own.
    std::vector<double> values(const std::vector<double>& own) const;
    // The values of the joints of their own for chart coordinates xi (every one must have a coordinate).
    std::vector<double> ownValuesFromCoordinates(const double* xi) const;
    std::vector<int> ownJoints() const;  // indices of the movable joints that are no mimic
    bool hasMimics() const;
};

// Whether three rotation-vector coordinates (wx, wy, wz) are bounded by at least pi each way: the whole SO(3).
bool wholeRotationGroup(const Coordinate* w);

// The constrained frame in the fixed frame for every joint's value (mimics included).
Pose chainPose(const JointChain& chain, const std::vector<double>& values);

} // namespace nss
