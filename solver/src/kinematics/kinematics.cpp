#include "nullspace_studio/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace nss {

KinematicChain makeChain(const RobotModel& model, const std::string& base, const std::string& tip, const Pose& tcp)
{
    const int b = model.linkIndex(base), t = model.linkIndex(tip);
    if (b < 0) throw std::invalid_argument("no link '" + base + "' in " + model.name);
    if (t < 0) throw std::invalid_argument("no link '" + tip + "' in " + model.name);
    KinematicChain c;
    c.model = &model;
    c.tcp = tcp;
    c.baseLink = b;
    c.tipLink = t;
    // Up from the base through fixed joints to the first ancestor of the tip, then down to the tip.
    std::vector<int> tipAncestors;
    for (int link = t;;) {
        tipAncestors.push_back(link);
        const int j = model.links[size_t(link)].parentJoint;
        if (j < 0) break;
        link = model.joints[size_t(j)].parentLink;
    }
    int top = b;
    while (std::find(tipAncestors.begin(), tipAncestors.end(), top) == tipAncestors.end()) {
        const int j = model.links[size_t(top)].parentJoint;
        if (j < 0) throw std::invalid_argument("links '" + base + "' and '" + tip + "' are not connected");
        if (model.joints[size_t(j)].type != JointType::Fixed)
            throw std::invalid_argument("joint '" + model.joints[size_t(j)].name + "' moves '" + base +
                                        "' itself: choose a base on the tip's side of it");
        c.basePrefix = c.basePrefix * model.joints[size_t(j)].origin.inverse();
        top = model.joints[size_t(j)].parentLink;
    }
    for (int link = t; link != top;) {
        const int j = model.links[size_t(link)].parentJoint;
        c.joints.insert(c.joints.begin(), j);
        link = model.joints[size_t(j)].parentLink;
    }
    for (int j : c.joints) {
        const auto& joint = model.joints[size_t(j)];
        if (joint.type != JointType::Fixed && !joint.mimic) c.variables.push_back(j);
    }
    return c;
}

std::vector<std::string> KinematicChain::variableNames() const
{
    std::vector<std::string> n;
    for (int j : variables) n.push_back(model->joints[size_t(j)].name);
    return n;
}

Eigen::VectorXd KinematicChain::lower() const
{
    Eigen::VectorXd v(dof());
    for (int k = 0; k < dof(); ++k) {
        const auto& l = model->joints[size_t(variables[size_t(k)])].limits;
        v[k] = l ? l->lower : -std::numeric_limits<double>::infinity();
    }
    return v;
}

Eigen::VectorXd KinematicChain::upper() const
{
    Eigen::VectorXd v(dof());
    for (int k = 0; k < dof(); ++k) {
        const auto& l = model->joints[size_t(variables[size_t(k)])].limits;
        v[k] = l ? l->upper : std::numeric_limits<double>::infinity();
    }
    return v;
}

namespace {

// The value of a chain joint, and which variable drives it with which factor (-1: none).
struct JointValue
{
    double q = 0;
    int variable = -1;
    double factor = 1;
};

double restValue(const RobotJoint& j)
{
    if (j.limits && (j.limits->lower > 0 || j.limits->upper < 0)) return 0.5 * (j.limits->lower + j.limits->upper);
    return 0;
}

JointValue valueOf(const KinematicChain& c, int j, const Eigen::VectorXd& q)
{
    const RobotJoint& joint = c.model->joints[size_t(j)];
    auto variableOf = [&](int idx) {
        for (int k = 0; k < c.dof(); ++k)
            if (c.variables[size_t(k)] == idx) return k;
        return -1;
    };
    if (!joint.mimic) {
        int k = variableOf(j);
        return {k >= 0 ? q[k] : restValue(joint), k, 1};
    }
    const int k = variableOf(joint.mimic->master);
    const double master = k >= 0 ? q[k] : restValue(c.model->joints[size_t(joint.mimic->master)]);
    return {joint.mimic->multiplier * master + joint.mimic->offset, k, joint.mimic->multiplier};
}

Pose motion(const RobotJoint& j, double q)
{
    if (j.type == JointType::Prismatic) return {Mat3::Identity(), q * j.axis};
    if (j.type == JointType::Fixed) return {};
    return {rotAxis(j.axis, q), Vec3::Zero()};
}

void checkSize(const KinematicChain& c, const Eigen::VectorXd& q)
{
    if (q.size() != c.dof())
        throw std::invalid_argument("the chain has " + std::to_string(c.dof()) + " joints, got " + std::to_string(q.size()) + " values");
}

} // namespace

Pose forwardKinematics(const KinematicChain& c, const Eigen::VectorXd& q)
{
    checkSize(c, q);
    Pose T = c.basePrefix;
    for (int j : c.joints) {
        const RobotJoint& joint = c.model->joints[size_t(j)];
        T = T * joint.origin * motion(joint, valueOf(c, j, q).q);
    }
    return T * c.tcp;
}

Eigen::VectorXd KinematicChain::midpoint() const
{
    Eigen::VectorXd lo = lower(), hi = upper(), m(dof());
    for (int i = 0; i < dof(); ++i) m[i] = std::isfinite(lo[i]) && std::isfinite(hi[i]) ? 0.5 * (lo[i] + hi[i]) : 0.0;
    return m;
}

Eigen::VectorXd KinematicChain::neutral() const
{
    Eigen::VectorXd v(dof());
    for (int k = 0; k < dof(); ++k) v[k] = restValue(model->joints[size_t(variables[size_t(k)])]);
    return v;
}

std::vector<Pose> linkPoses(const RobotModel& m, const std::vector<double>& jointValues)
{
    if (jointValues.size() != m.joints.size())
        throw std::invalid_argument("the robot has " + std::to_string(m.joints.size()) + " joints, got " +
                                    std::to_string(jointValues.size()) + " values");
    std::vector<Pose> poses(m.links.size());
    std::vector<char> placed(m.links.size(), 0);
    placed[size_t(m.root)] = 1;
    // Joints reach links parent first; sweep until every link is placed (the trees are small).
    for (bool progress = true; progress;) {
        progress = false;
        for (size_t ji = 0; ji < m.joints.size(); ++ji) {
            const RobotJoint& j = m.joints[ji];
            if (!placed[size_t(j.parentLink)] || placed[size_t(j.childLink)]) continue;
            const double q = j.mimic ? j.mimic->multiplier * jointValues[size_t(j.mimic->master)] + j.mimic->offset : jointValues[ji];
            poses[size_t(j.childLink)] = poses[size_t(j.parentLink)] * j.origin * motion(j, q);
            placed[size_t(j.childLink)] = progress = true;
        }
    }
    return poses;
}

std::vector<double> restJointValues(const RobotModel& m)
{
    std::vector<double> v(m.joints.size());
    for (size_t j = 0; j < m.joints.size(); ++j) v[j] = restValue(m.joints[j]);
    return v;
}

std::vector<Pose> linkPoses(const KinematicChain& c, const Eigen::VectorXd& q)
{
    checkSize(c, q);
    std::vector<double> values = restJointValues(*c.model);
    for (int k = 0; k < c.dof(); ++k) values[size_t(c.variables[size_t(k)])] = q[k];
    return linkPoses(*c.model, values);
}

namespace {

// Calls f(joint index) for each joint from `link` up to the root.
template <class F>
void forJointsUp(const RobotModel& m, int link, F&& f)
{
    for (int l = link, guard = 0; l >= 0 && l != m.root && guard < int(m.links.size()); ++guard) {
        const int j = m.links[size_t(l)].parentJoint;
        if (j < 0) break;
        f(j);
        l = m.joints[size_t(j)].parentLink;
    }
}

} // namespace

bool movesWithChain(const KinematicChain& c, int link)
{
    bool moves = false;
    const Eigen::VectorXd q0 = c.neutral();  // a joint's variable does not depend on the values
    forJointsUp(*c.model, link, [&](int j) {
        moves = moves || (c.model->joints[size_t(j)].type != JointType::Fixed && valueOf(c, j, q0).variable >= 0);
    });
    return moves;
}

bool movesRelative(const KinematicChain& c, int a, int b)
{
    std::vector<int> upA, upB;
    forJointsUp(*c.model, a, [&](int j) { upA.push_back(j); });
    forJointsUp(*c.model, b, [&](int j) { upB.push_back(j); });
    const Eigen::VectorXd q0 = c.neutral();
    auto drives = [&](int j) { return c.model->joints[size_t(j)].type != JointType::Fixed && valueOf(c, j, q0).variable >= 0; };
    // The joints between the two links: those on one way up and not on the other.
    for (int j : upA)
        if (std::find(upB.begin(), upB.end(), j) == upB.end() && drives(j)) return true;
    for (int j : upB)
        if (std::find(upA.begin(), upA.end(), j) == upA.end() && drives(j)) return true;
    return false;
}

ReachBall reachBall(const KinematicChain& c)
{
    const RobotModel& m = *c.model;
    const Eigen::VectorXd q0 = c.neutral();
    const std::vector<Pose> links = linkPoses(c, q0);
    const Pose baseInverse = links[size_t(c.baseLink)].inverse();
    ReachBall ball;
    double radius = 0;
    Vec3 last = Vec3::Zero();
    for (int j : c.joints) {
        const RobotJoint& joint = m.joints[size_t(j)];
        if (joint.type == JointType::Fixed || valueOf(c, j, q0).variable < 0) continue;
        const Vec3 origin = links[size_t(joint.childLink)].t;  // on the joint's axis: a revolute joint keeps it
        if (ball.link < 0) {
            ball.link = joint.childLink;
            ball.centre = baseInverse * origin;
        } else {
            radius += (origin - last).norm();
        }
        if (joint.type == JointType::Prismatic) {
            // A mimic joint travels its multiple of its master's range.
            const RobotJoint& driver = joint.mimic ? m.joints[size_t(joint.mimic->master)] : joint;
            if (!driver.limits) return ball;  // unbounded travel: the radius stays infinite
            const double factor = joint.mimic ? std::abs(joint.mimic->multiplier) : 1.0;
            radius += factor * (driver.limits->upper - driver.limits->lower);
        }
        last = origin;
    }
    if (ball.link < 0) return ball;  // nothing moves
    ball.radius = radius + ((links[size_t(c.tipLink)] * c.tcp).t - last).norm();
    return ball;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> pointJacobian(const KinematicChain& c, const Eigen::VectorXd& q,
                                                       const std::vector<Pose>& links, int link, const Vec3& point)
{
    checkSize(c, q);
    const RobotModel& m = *c.model;
    Eigen::Matrix<double, 3, Eigen::Dynamic> J = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, c.dof());
    // Up from the link to the root: each joint on the way that a variable drives moves the point.
    forJointsUp(m, link, [&](int j) {
        const RobotJoint& joint = m.joints[size_t(j)];
        const JointValue v = valueOf(c, j, q);
        if (joint.type == JointType::Fixed || v.variable < 0) return;
        const Pose& child = links[size_t(joint.childLink)];  // the joint's frame after its motion
        const Vec3 z = child.R * joint.axis;
        J.col(v.variable) += v.factor * (joint.type == JointType::Prismatic ? z : Vec3(z.cross(point - child.t)));
    });
    return J;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const KinematicChain& c, const Eigen::VectorXd& q)
{
    checkSize(c, q);
    struct Axis
    {
        Vec3 z, p;
        bool prismatic;
        int variable;
        double factor;
    };
    std::vector<Axis> axes;
    Pose T = c.basePrefix;
    for (int j : c.joints) {
        const RobotJoint& joint = c.model->joints[size_t(j)];
        T = T * joint.origin;
        const JointValue v = valueOf(c, j, q);
        if (joint.type != JointType::Fixed && v.variable >= 0)
            axes.push_back({T.R * joint.axis, T.t, joint.type == JointType::Prismatic, v.variable, v.factor});
        T = T * motion(joint, v.q);
    }
    const Vec3 tip = (T * c.tcp).t;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, c.dof());
    for (const auto& a : axes) {
        if (a.prismatic) J.block<3, 1>(0, a.variable) += a.factor * a.z;
        else {
            J.block<3, 1>(0, a.variable) += a.factor * a.z.cross(tip - a.p);
            J.block<3, 1>(3, a.variable) += a.factor * a.z;
        }
    }
    return J;
}

} // namespace nss
