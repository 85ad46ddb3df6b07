#include "nullspace_studio/manifolds/joint_chain.h"

#include <algorithm>
#include <stdexcept>

namespace nss {

int JointChain::addCoordinate(ChainJoint::Type type, const Pose& origin, const Vec3& axis, const Coordinate& c, int index,
                              const std::string& name)
{
    ChainJoint j;
    j.type = type;
    j.name = name;
    j.origin = origin;
    j.axis = axis.normalized();
    j.lo = c.lo;
    j.hi = c.hi;
    j.continuous = type == ChainJoint::Type::Revolute && c.fullCircle();
    j.coordinate = index;
    joints.push_back(j);
    return int(joints.size()) - 1;
}

int JointChain::addMimic(ChainJoint::Type type, const Pose& origin, const Vec3& axis, int leader, double multiplier,
                         const std::string& name)
{
    const ChainJoint& l = joints.at(size_t(leader));
    ChainJoint j;
    j.type = type;
    j.name = name;
    j.origin = origin;
    j.axis = axis.normalized();
    j.mimic = l.mimic >= 0 ? l.mimic : leader;  // a mimic of a mimic follows the first leader
    j.multiplier = multiplier * (l.mimic >= 0 ? l.multiplier : 1);
    const ChainJoint& first = joints[size_t(j.mimic)];
    j.lo = std::min(j.multiplier * first.lo, j.multiplier * first.hi);
    j.hi = std::max(j.multiplier * first.lo, j.multiplier * first.hi);
    j.continuous = first.continuous && type == ChainJoint::Type::Revolute;
    joints.push_back(j);
    return int(joints.size()) - 1;
}

void JointChain::addFixed(const Pose& origin)
{
    ChainJoint j;
    j.origin = origin;
    joints.push_back(j);
}

void JointChain::addAnyRotation()
{
    const double pi = 3.14159265358979323846;
    for (int axis : {2, 1, 0}) {
        ChainJoint j;
        j.type = ChainJoint::Type::Revolute;
        j.name = std::string("euler_") + "xyz"[axis];
        j.axis = Vec3::Unit(axis);
        j.lo = axis == 1 ? -pi / 2 : -pi;
        j.hi = axis == 1 ? pi / 2 : pi;
        j.continuous = axis != 1;
        joints.push_back(j);
    }
}

bool wholeRotationGroup(const Coordinate* w)
{
    for (int i = 0; i < 3; ++i)
        if (w[i].lo > -3.14159265358979323846 + 1e-6 || w[i].hi < 3.14159265358979323846 - 1e-6) return false;
    return true;
}

std::vector<int> JointChain::ownJoints() const
{
    std::vector<int> own;
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].type != ChainJoint::Type::Fixed && joints[i].mimic < 0) own.push_back(int(i));
    return own;
}

bool JointChain::hasMimics() const
{
    return std::any_of(joints.begin(), joints.end(), [](const ChainJoint& j) { return j.mimic >= 0; });
}

std::vector<double> JointChain::values(const std::vector<double>& own) const
{
    const std::vector<int> ownIndex = ownJoints();
    if (own.size() != ownIndex.size()) throw std::invalid_argument("a value for each of the chain's own joints");
    std::vector<double> v(joints.size(), 0.0);
    for (size_t k = 0; k < ownIndex.size(); ++k) v[size_t(ownIndex[k])] = own[k];
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].mimic >= 0) v[i] = joints[i].multiplier * v[size_t(joints[i].mimic)];
    return v;
}

std::vector<double> JointChain::ownValuesFromCoordinates(const double* xi) const
{
    std::vector<double> own;
    for (int i : ownJoints()) {
        if (joints[size_t(i)].coordinate < 0) throw std::invalid_argument("a joint without a chart coordinate");
        own.push_back(xi[joints[size_t(i)].coordinate]);
    }
    return own;
}

Pose chainPose(const JointChain& chain, const std::vector<double>& values)
{
    Pose x;
    for (size_t i = 0; i < chain.joints.size(); ++i) {
        const ChainJoint& j = chain.joints[i];
        x = x * j.origin;
        if (j.type == ChainJoint::Type::Revolute) x = x * Pose{rotAxis(j.axis, values[i]), Vec3::Zero()};
        else if (j.type == ChainJoint::Type::Prismatic) x = x * Pose{Mat3::Identity(), j.axis * values[i]};
    }
    return x;
}

} // namespace nss
