// The URDF export: the model's joint chain (NullspaceModel::jointChain) written with tinyxml2, fixed
// placements folded into the next joint's origin so that only moving joints remain (and one fixed joint to
// the constrained link where a placement is left over).
#include "nullspace_studio/export/skill_export.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/kinematics/robot_model.h"

#include "export/export_number.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nss {
namespace {

using detail::exportNumber;

std::string triple(const Vec3& v) { return exportNumber(v.x()) + " " + exportNumber(v.y()) + " " + exportNumber(v.z()); }

bool isIdentity(const Pose& p) { return p.t.norm() < 1e-15 && (p.R - Mat3::Identity()).norm() < 1e-15; }

void writeOrigin(tinyxml2::XMLPrinter& x, const Pose& p)
{
    x.OpenElement("origin");
    x.PushAttribute("xyz", triple(p.t).c_str());
    x.PushAttribute("rpy", triple(urdfRpy(p.R)).c_str());
    x.CloseElement();
}

void writeLink(tinyxml2::XMLPrinter& x, const std::string& name)
{
    x.OpenElement("link");
    x.PushAttribute("name", name.c_str());
    x.CloseElement();
}

// The moving joints, each with the placements before it folded into its origin, and a slide that no
// joint follows centred on its range (a fitted line's reference point may lie far off: limits of
// -106.9..-106.6 m read better as -0.15..0.15); `post` is the placement after the last.
struct Written
{
    ChainJoint joint;
    Pose origin;
    std::string name;
};
struct WrittenChain
{
    std::vector<Written> moving;
    std::vector<int> writtenIndex;  // per chain joint: its index among the moving ones, or -1
    Pose post;
};

WrittenChain writtenJoints(const JointChain& chain, const std::string& prefix)
{
    WrittenChain w;
    w.writtenIndex.assign(chain.joints.size(), -1);
    Pose pending;
    for (size_t i = 0; i < chain.joints.size(); ++i) {
        const ChainJoint& j = chain.joints[i];
        pending = pending * j.origin;
        if (j.type == ChainJoint::Type::Fixed) continue;
        w.writtenIndex[i] = int(w.moving.size());
        Written m{j, pending, prefix + j.name};
        const bool followed = std::any_of(chain.joints.begin(), chain.joints.end(), [&](const ChainJoint& o) { return o.mimic == int(i); });
        if (j.type == ChainJoint::Type::Prismatic && j.mimic < 0 && !followed) {
            const double mid = 0.5 * (j.lo + j.hi);
            m.origin = m.origin * Pose{Mat3::Identity(), j.axis * mid};
            m.joint.lo -= mid;
            m.joint.hi -= mid;
        }
        w.moving.push_back(m);
        pending = Pose();
    }
    w.post = pending;
    return w;
}

JointChain exportableChain(const NullspaceModel& nullspace)
{
    std::string why;
    std::optional<JointChain> chain = nullspace.jointChain(&why);
    if (!chain)
        throw JobError("the " + nullspace.name() + " nullspace cannot be exported as URDF joints: " + why +
                       "; export --format tsr or moveit approximates it");
    return *chain;
}

} // namespace

Vec3 urdfRpy(const Mat3& R)
{
    const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
    if (std::hypot(R(0, 0), R(1, 0)) < 1e-12)  // gimbal lock: roll folded into yaw
        return {0, pitch, std::atan2(-R(0, 1), R(1, 1))};
    return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

ExportSummary skillUrdf(const NullspaceModel& nullspace, const ExportLinks& o)
{
    const JointChain chain = exportableChain(nullspace);
    const std::string fixed = o.fixedLink.empty() ? "fixed" : o.fixedLink;
    const std::string constrained = o.constrainedLink.empty() ? "constrained" : o.constrainedLink;
    if (fixed == constrained) throw std::invalid_argument("the fixed and constrained links need different names");
    const std::string prefix = fixed + "_to_" + constrained + "_";
    const WrittenChain written = writtenJoints(chain, prefix);
    const std::vector<Written>& moving = written.moving;
    const std::vector<int>& writtenIndex = written.writtenIndex;
    const Pose pending = written.post;
    const bool tail = moving.empty() || !isIdentity(pending);

    ExportSummary s;
    tinyxml2::XMLPrinter x;
    x.PushHeader(false, true);
    x.PushComment((" Nullspace Studio skill: the " + nullspace.name() + " nullspace of " + constrained + " in " + fixed +
                   " as virtual joints. Joint limits are the skill's bounds; every configuration within them is a pose of"
                   " the skill and every pose of the skill is reached. Effort and velocity limits are nominal:"
                   " virtual joints have no actuator. ").c_str());
    x.OpenElement("robot");
    x.PushAttribute("name", (fixed + "_" + constrained + "_skill").c_str());
    writeLink(x, fixed);
    std::string parent = fixed;
    for (size_t k = 0; k < moving.size(); ++k) {
        const ChainJoint& j = moving[k].joint;
        const bool last = k + 1 == moving.size() && !tail;
        const std::string child = last ? constrained : constrained + "_skill_" + std::to_string(k + 1);
        writeLink(x, child);
        x.OpenElement("joint");
        x.PushAttribute("name", moving[k].name.c_str());
        x.PushAttribute("type", j.type == ChainJoint::Type::Prismatic ? "prismatic" : j.continuous ? "continuous" : "revolute");
        x.OpenElement("parent");
        x.PushAttribute("link", parent.c_str());
        x.CloseElement();
        x.OpenElement("child");
        x.PushAttribute("link", child.c_str());
        x.CloseElement();
        writeOrigin(x, moving[k].origin);
        x.OpenElement("axis");
        x.PushAttribute("xyz", triple(j.axis).c_str());
        x.CloseElement();
        x.OpenElement("limit");
        if (!j.continuous) {
            x.PushAttribute("lower", exportNumber(j.lo).c_str());
            x.PushAttribute("upper", exportNumber(j.hi).c_str());
        }
        x.PushAttribute("effort", "1000");
        x.PushAttribute("velocity", "10");
        x.CloseElement();
        if (j.mimic >= 0) {
            x.OpenElement("mimic");
            x.PushAttribute("joint", moving[size_t(writtenIndex[size_t(j.mimic)])].name.c_str());
            x.PushAttribute("multiplier", exportNumber(j.multiplier).c_str());
            x.PushAttribute("offset", "0");
            x.CloseElement();
            ++s.mimics;
        } else {
            ++s.joints;
        }
        x.CloseElement();
        parent = child;
    }
    if (tail) {
        writeLink(x, constrained);
        x.OpenElement("joint");
        x.PushAttribute("name", (prefix + "placement").c_str());
        x.PushAttribute("type", "fixed");
        x.OpenElement("parent");
        x.PushAttribute("link", parent.c_str());
        x.CloseElement();
        x.OpenElement("child");
        x.PushAttribute("link", constrained.c_str());
        x.CloseElement();
        writeOrigin(x, pending);
        x.CloseElement();
    }
    x.CloseElement();
    s.text = std::string(x.CStr()) + "\n";
    return s;
}

ExportSummary skillUrdfAttached(const NullspaceModel& nullspace, const ExportLinks& o, const std::string& robotFile,
                                const std::string& tip, const Pose& tcp, const UrdfOptions& options)
{
    const JointChain chain = exportableChain(nullspace);
    const std::string fixed = o.fixedLink.empty() ? "fixed" : o.fixedLink;
    const std::string constrained = o.constrainedLink.empty() ? "constrained" : o.constrainedLink;
    if (fixed == constrained) throw std::invalid_argument("the fixed and constrained links need different names");
    // The robot as the solvers will read it (its errors name the file), then its text, kept as it is.
    const RobotModel robot = loadUrdf(robotFile, options);
    if (robot.linkIndex(tip) < 0) {
        std::string some;
        for (size_t i = 0; i < robot.links.size() && i < 8; ++i) some += (i ? ", " : "") + robot.links[i].name;
        throw InputError(robotFile, 0, "no link '" + tip + "' to attach the skill to (links: " + some + (robot.links.size() > 8 ? ", ..." : "") + ")");
    }
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(robotFile.c_str()) != tinyxml2::XML_SUCCESS) throw InputError(robotFile, doc.ErrorLineNum(), doc.ErrorStr());
    tinyxml2::XMLElement* root = doc.FirstChildElement("robot");
    if (!root) throw InputError(robotFile, 0, "no <robot> element");
    const std::string prefix = "skill_" + fixed + "_";
    const WrittenChain written = writtenJoints(chain, prefix);
    const size_t n = written.moving.size();
    // Links: the constrained frame on the tool, one per reversed joint, the fixed frame last.
    std::vector<std::string> links = {constrained};
    for (size_t k = 1; k <= n; ++k) links.push_back(prefix + "link_" + std::to_string(k));
    links.push_back(fixed);
    std::vector<std::string> joints = {prefix + "tcp"};
    for (size_t k = 0; k < n; ++k) joints.push_back(written.moving[n - 1 - k].name);
    joints.push_back(prefix + "placement");
    for (const std::string& l : links)
        if (robot.linkIndex(l) >= 0)
            throw InputError(robotFile, 0, "the robot already has a link named '" + l + "'" +
                                               (l == fixed ? ": name the skill's fixed frame otherwise (--fixed-frame)"
                                                           : l == constrained ? ": name the skill's constrained frame otherwise (--constrained-frame)" : ""));
    for (const std::string& j : joints)
        if (robot.jointIndex(j) >= 0) throw InputError(robotFile, 0, "the robot already has a joint named '" + j + "'");

    auto element = [&](tinyxml2::XMLElement* parent, const char* name) {
        tinyxml2::XMLElement* e = doc.NewElement(name);
        parent->InsertEndChild(e);
        return e;
    };
    auto origin = [&](tinyxml2::XMLElement* joint, const Pose& p) {
        tinyxml2::XMLElement* e = element(joint, "origin");
        e->SetAttribute("xyz", triple(p.t).c_str());
        e->SetAttribute("rpy", triple(urdfRpy(p.R)).c_str());
    };
    auto joint = [&](const std::string& name, const char* type, const std::string& parent, const std::string& child, const Pose& at) {
        tinyxml2::XMLElement* j = element(root, "joint");
        j->SetAttribute("name", name.c_str());
        j->SetAttribute("type", type);
        element(j, "parent")->SetAttribute("link", parent.c_str());
        element(j, "child")->SetAttribute("link", child.c_str());
        origin(j, at);
        return j;
    };
    root->InsertEndChild(doc.NewComment((" Nullspace Studio skill: the " + nullspace.name() + " nullspace of " + constrained + " in " + fixed +
                                         ", appended reversed after " + tip + ": the chain from the robot's root to '" + fixed +
                                         "' solved for the object's pose puts the tool in the skill. The skill's joints are virtual"
                                         " (nominal effort and velocity); their values are the skill's coordinates negated. ").c_str()));
    for (const std::string& l : links) element(root, "link")->SetAttribute("name", l.c_str());
    joint(joints.front(), "fixed", tip, links[0], tcp);
    // Forward the skill is O1 M1(q1) O2 M2(q2) ... On Mn(qn) P; its inverse P^-1 Mn(-qn) On^-1 ... M1(-q1) O1^-1:
    // joint k of the reversal moves about the same axis by minus the coordinate, its origin the inverse of
    // the placement after that joint, and a mimic follows its leader's reversal with the same multiplier.
    for (size_t k = 0; k < n; ++k) {
        const Written& w = written.moving[n - 1 - k];
        const ChainJoint& cj = w.joint;
        const Pose at = k == 0 ? written.post.inverse() : written.moving[n - k].origin.inverse();
        tinyxml2::XMLElement* j = joint(w.name, cj.type == ChainJoint::Type::Prismatic ? "prismatic" : cj.continuous ? "continuous" : "revolute",
                                        links[k], links[k + 1], at);
        element(j, "axis")->SetAttribute("xyz", triple(cj.axis).c_str());
        tinyxml2::XMLElement* limit = element(j, "limit");
        if (!cj.continuous) {
            limit->SetAttribute("lower", exportNumber(-cj.hi).c_str());
            limit->SetAttribute("upper", exportNumber(-cj.lo).c_str());
        }
        limit->SetAttribute("effort", "1000");
        limit->SetAttribute("velocity", "10");
        if (cj.mimic >= 0) {
            tinyxml2::XMLElement* m = element(j, "mimic");
            m->SetAttribute("joint", written.moving[size_t(written.writtenIndex[size_t(cj.mimic)])].name.c_str());
            m->SetAttribute("multiplier", exportNumber(cj.multiplier).c_str());
            m->SetAttribute("offset", "0");
        }
    }
    joint(joints.back(), "fixed", links[n], fixed, n == 0 ? written.post.inverse() : written.moving[0].origin.inverse());
    ExportSummary s;
    for (const Written& w : written.moving) (w.joint.mimic >= 0 ? s.mimics : s.joints)++;
    tinyxml2::XMLPrinter x;
    doc.Print(&x);
    s.text = x.CStr();
    return s;
}

} // namespace nss
