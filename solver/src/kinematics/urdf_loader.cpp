// URDF -> RobotModel. The only file that includes urdfdom (and console_bridge, to capture its messages).
#include "nullspace_studio/error.h"
#include "nullspace_studio/kinematics/robot_files.h"
#include "nullspace_studio/kinematics/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

namespace nss {

int RobotModel::linkIndex(const std::string& n) const
{
    for (size_t i = 0; i < links.size(); ++i)
        if (links[i].name == n) return int(i);
    return -1;
}

int RobotModel::jointIndex(const std::string& n) const
{
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == n) return int(i);
    return -1;
}

namespace {

namespace fs = std::filesystem;

// Keeps urdfdom's console messages off stderr and hands the last error to our one-line message.
class CaptureHandler : public console_bridge::OutputHandler
{
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
    {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) last = text;
    }
    std::string last;
};

Pose toPose(const urdf::Pose& p)
{
    return Pose::fromQuat(Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z),
                          Vec3(p.position.x, p.position.y, p.position.z));
}

LinkShape toShape(const urdf::Pose& origin, const urdf::GeometrySharedPtr& g, const PackageResolver& packages,
                  RobotModel& model, const std::string& linkName, bool& ok)
{
    LinkShape s;
    s.origin = toPose(origin);
    ok = true;
    switch (g->type) {
    case urdf::Geometry::BOX: {
        auto b = std::static_pointer_cast<urdf::Box>(g);
        s.kind = LinkShape::Box;
        s.size = Vec3(b->dim.x, b->dim.y, b->dim.z);
        break;
    }
    case urdf::Geometry::CYLINDER: {
        auto c = std::static_pointer_cast<urdf::Cylinder>(g);
        s.kind = LinkShape::Cylinder;
        s.size = Vec3(c->radius, c->length, 0);
        break;
    }
    case urdf::Geometry::SPHERE:
        s.kind = LinkShape::Sphere;
        s.size = Vec3(std::static_pointer_cast<urdf::Sphere>(g)->radius, 0, 0);
        break;
    case urdf::Geometry::MESH: {
        auto m = std::static_pointer_cast<urdf::Mesh>(g);
        s.kind = LinkShape::MeshFile;
        s.meshScale = Vec3(m->scale.x, m->scale.y, m->scale.z);
        s.meshUri = m->filename;
        std::string why;
        s.meshPath = packages.resolve(m->filename, why).value_or("");
        if (s.meshPath.empty()) {
            model.warnings.push_back("link '" + linkName + "': mesh " + why);
            ok = false;
        }
        break;
    }
    }
    return s;
}

} // namespace

RobotModel loadUrdf(const std::string& path, const UrdfOptions& options)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open the robot description");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string xml = ss.str();
    refuseXacroContent(path, xml);

    static std::mutex lock;  // console_bridge's handler is global
    urdf::ModelInterfaceSharedPtr urdf;
    std::string message;
    {
        std::lock_guard<std::mutex> guard(lock);
        CaptureHandler handler;
        console_bridge::useOutputHandler(&handler);
        urdf = urdf::parseURDF(xml);
        console_bridge::restorePreviousOutputHandler();
        message = handler.last;
    }
    if (!urdf) throw InputError(path, 0, "not a valid URDF" + (message.empty() ? std::string() : ": " + message));

    RobotModel model;
    model.name = urdf->getName();
    model.file = path;
    const PackageResolver packages(path, options.packagePaths, options.useEnvironment);
    std::map<std::string, int> linkIds;
    for (const auto& [name, link] : urdf->links_) {
        linkIds[name] = int(model.links.size());
        RobotLink l;
        l.name = name;
        bool ok;
        for (const auto& v : link->visual_array)
            if (v && v->geometry) {
                LinkShape s = toShape(v->origin, v->geometry, packages, model, name, ok);
                // urdfdom fills a named material's colour in; a texture-only material keeps its default black.
                if (v->material && v->material->color.a > 0 && v->material->texture_filename.empty())
                    s.colour = std::array<float, 4>{v->material->color.r, v->material->color.g, v->material->color.b,
                                                    v->material->color.a};
                if (ok) l.visuals.push_back(s);
                else l.unresolvedVisuals.push_back(s.meshUri);
            }
        for (const auto& c : link->collision_array)
            if (c && c->geometry) {
                LinkShape s = toShape(c->origin, c->geometry, packages, model, name, ok);
                if (ok) l.collisions.push_back(s);
            }
        model.links.push_back(std::move(l));
    }
    model.root = linkIds.at(urdf->getRoot()->name);
    std::map<std::string, std::string> mimicOf;
    for (const auto& [name, j] : urdf->joints_) {
        RobotJoint rj;
        rj.name = name;
        rj.parentLink = linkIds.at(j->parent_link_name);
        rj.childLink = linkIds.at(j->child_link_name);
        rj.origin = toPose(j->parent_to_joint_origin_transform);
        switch (j->type) {
        case urdf::Joint::FIXED: rj.type = JointType::Fixed; break;
        case urdf::Joint::REVOLUTE: rj.type = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: rj.type = JointType::Continuous; break;
        case urdf::Joint::PRISMATIC: rj.type = JointType::Prismatic; break;
        default:
            throw InputError(path, 0, "joint '" + name + "' is floating or planar: only fixed, revolute, continuous and prismatic joints are supported");
        }
        if (rj.type != JointType::Fixed) {
            Vec3 a(j->axis.x, j->axis.y, j->axis.z);
            if (a.norm() < 1e-9) throw InputError(path, 0, "joint '" + name + "' has a zero axis");
            rj.axis = a.normalized();  // urdfdom does not normalise
        }
        if (rj.type == JointType::Revolute || rj.type == JointType::Prismatic) {
            if (!j->limits) throw InputError(path, 0, "joint '" + name + "' has no <limit>");
            rj.limits = JointLimits{j->limits->lower, j->limits->upper, j->limits->velocity, j->limits->effort};
            if (rj.limits->upper < rj.limits->lower)
                throw InputError(path, 0, "joint '" + name + "': the upper limit is below the lower one");
            if (rj.limits->lower == 0 && rj.limits->upper == 0)
                model.warnings.push_back("joint '" + name + "' has lower = upper = 0 (missing limits?): it is frozen");
        }
        if (j->mimic) {
            mimicOf[name] = j->mimic->joint_name;
            rj.mimic = Mimic{-1, j->mimic->multiplier, j->mimic->offset};
        }
        if (model.links[size_t(rj.childLink)].parentJoint >= 0 || rj.childLink == rj.parentLink)
            throw InputError(path, 0, "joint '" + name + "': link '" + j->child_link_name + "' has two parents");
        model.links[size_t(rj.childLink)].parentJoint = int(model.joints.size());
        model.joints.push_back(std::move(rj));
    }
    // A tree: walking up from any link reaches the root (a loop would make every chain walk forever;
    // found by fuzzing).
    for (size_t l = 0; l < model.links.size(); ++l) {
        int link = int(l);
        for (size_t steps = 0; model.links[size_t(link)].parentJoint >= 0; ++steps) {
            if (steps > model.links.size())
                throw InputError(path, 0, "the joints make a loop through link '" + model.links[l].name + "': a URDF must be a tree");
            link = model.joints[size_t(model.links[size_t(link)].parentJoint)].parentLink;
        }
    }
    for (auto& j : model.joints) {
        if (!j.mimic) continue;
        j.mimic->master = model.jointIndex(mimicOf[j.name]);
        if (j.mimic->master < 0)
            throw InputError(path, 0, "joint '" + j.name + "' mimics '" + mimicOf[j.name] + "', which does not exist");
        if (model.joints[size_t(j.mimic->master)].mimic)
            throw InputError(path, 0, "joint '" + j.name + "' mimics a joint that itself mimics another (not supported)");
    }
    return model;
}

} // namespace nss
