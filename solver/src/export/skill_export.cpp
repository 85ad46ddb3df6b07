// The URDF export: the model's joint chain (NullspaceModel::jointChain) written with tinyxml2, fixed
// placements folded into the next joint's origin so that only moving joints remain (and one fixed joint to
// the constrained link where a placement is left over).
#include "nullspace_studio/export/skill_export.h"

#include "nullspace_studio/error.h"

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
    std::string why;
    const std::optional<JointChain> chain = nullspace.jointChain(&why);
    if (!chain)
        throw JobError("the " + nullspace.name() + " nullspace cannot be exported as URDF joints: " + why +
                       "; export --format tsr or moveit approximates it");
    const std::string fixed = o.fixedLink.empty() ? "fixed" : o.fixedLink;
    const std::string constrained = o.constrainedLink.empty() ? "constrained" : o.constrainedLink;
    if (fixed == constrained) throw std::invalid_argument("the fixed and constrained links need different names");
    const std::string prefix = fixed + "_to_" + constrained + "_";

    // The moving joints, each with the placements before it folded into its origin, and a slide that no
    // joint follows centred on its range (a fitted line's reference point may lie far off: limits of
    // -106.9..-106.6 m read better as -0.15..0.15).
    struct Written { ChainJoint joint; Pose origin; std::string name; };
    std::vector<Written> moving;
    std::vector<int> writtenIndex(chain->joints.size(), -1);
    Pose pending;
    for (size_t i = 0; i < chain->joints.size(); ++i) {
        const ChainJoint& j = chain->joints[i];
        pending = pending * j.origin;
        if (j.type == ChainJoint::Type::Fixed) continue;
        writtenIndex[i] = int(moving.size());
        Written w{j, pending, prefix + j.name};
        const bool followed = std::any_of(chain->joints.begin(), chain->joints.end(), [&](const ChainJoint& m) { return m.mimic == int(i); });
        if (j.type == ChainJoint::Type::Prismatic && j.mimic < 0 && !followed) {
            const double mid = 0.5 * (j.lo + j.hi);
            w.origin = w.origin * Pose{Mat3::Identity(), j.axis * mid};
            w.joint.lo -= mid;
            w.joint.hi -= mid;
        }
        moving.push_back(w);
        pending = Pose();
    }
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

} // namespace nss
