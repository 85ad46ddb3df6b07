// FCL is included here, in fcl_shapes.cpp and in collision_matrix.cpp only.
#include "nullspace_studio/collision/collision.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/io/skill_file.h"

#include "collision/fcl_shapes.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <filesystem>

namespace nss {

using FclGeometry = fclshapes::Geometry;
using fclshapes::makeGeometry;
using fclshapes::toFcl;

struct CollisionWorld::Impl
{
    const KinematicChain* chain;
    struct Part
    {
        std::string name;
        int link = -1;  // -1: a scene object
        Pose offset;    // shape in its link (or, for objects, in the chain base frame)
        std::shared_ptr<FclGeometry> geometry;
    };
    std::vector<Part> parts;
    std::vector<std::pair<size_t, size_t>> pairs;
    std::vector<size_t> moving;  // pairs (indices into `pairs`) with a part the chain's variables move
    Pose rootToBase;  // the chain's base link in the root frame
    size_t firstObject = 0;  // parts from here on are scene objects
    std::vector<std::pair<size_t, Pose>> carried;  // the parts rigid with the TCP, each in the TCP's frame
    std::vector<std::string> warnings;

    bool collide(size_t a, size_t b, const std::vector<Pose>& links) const
    {
        return fclshapes::collide(*parts[a].geometry, placed(parts[a], links), *parts[b].geometry, placed(parts[b], links));
    }
    Pose placed(const Part& p, const std::vector<Pose>& links) const
    {
        return p.link >= 0 ? links[size_t(p.link)] * p.offset : rootToBase * p.offset;
    }
    Clearance clearanceOf(size_t k, const Eigen::VectorXd& q, const std::vector<Pose>& links, double within) const;
};

// Pair k's clearance at q (links: linkPoses(chain, q)), its gradient in the chain's variables; pairs
// farther apart than `within` by their bounding spheres report `within` and a zero gradient.
CollisionWorld::Clearance CollisionWorld::Impl::clearanceOf(size_t k, const Eigen::VectorXd& q, const std::vector<Pose>& links,
                                                            double within) const
{
    const KinematicChain& chain = *this->chain;
    const auto [a, b] = pairs[k];
    const Part &pa = parts[a], &pb = parts[b];
    const Pose ta = placed(pa, links), tb = placed(pb, links);
    CollisionWorld::Clearance c;
    c.gradient = Eigen::VectorXd::Zero(chain.dof());
    c.self = pa.link >= 0 && pb.link >= 0;
    // Bounding spheres first: most pairs are far apart.
    const Vec3 ca = ta * pa.geometry->aabb_center, cb = tb * pb.geometry->aabb_center;
    const double apart = (ca - cb).norm() - pa.geometry->aabb_radius - pb.geometry->aabb_radius;
    if (apart > within) {
        c.distance = within;
        return c;
    }
    // d grows along n (from A's point to B's) as the points move apart: the gradient is n.(J_B - J_A).
    Vec3 n = Vec3::Zero(), pA, pB;
    fcl::CollisionRequestd creq(16, true);  // libccd's contacts carry their depth
    fcl::CollisionResultd cres;
    fcl::collide(pa.geometry.get(), toFcl(ta), pb.geometry.get(), toFcl(tb), creq, cres);
    if (!cres.isCollision()) {
        // Apart. (Unsigned: FCL's signed distance of a penetrating pair asserts on zero-depth contacts,
        // and at a touch its two solvers may disagree. GST_INDEP at a tight tolerance: libccd's
        // distances are too noisy to differentiate.)
        fcl::DistanceRequestd request;
        request.enable_nearest_points = true;
        request.gjk_solver_type = fcl::GST_INDEP;
        request.distance_tolerance = 1e-10;
        fcl::DistanceResultd result;
        fcl::distance(pa.geometry.get(), toFcl(ta), pb.geometry.get(), toFcl(tb), request, result);
        c.distance = std::max(0.0, result.min_distance);
        pA = result.nearest_points[0];
        pB = result.nearest_points[1];
        if ((pB - pA).norm() > 1e-12) n = (pB - pA) / (pB - pA).norm();
    } else {
        // Penetrating: the deepest contact, its normal from A to B.
        c.distance = 0;
        for (size_t i = 0; i < cres.numContacts(); ++i) {
            const fcl::Contactd& contact = cres.getContact(i);
            if (-contact.penetration_depth < c.distance || n.isZero()) {
                c.distance = -std::max(0.0, contact.penetration_depth);
                n = contact.normal;
                pA = pB = contact.pos;
            }
        }
    }
    if (!n.isZero()) {
        if (pb.link >= 0) c.gradient += pointJacobian(chain, q, links, pb.link, pB).transpose() * n;
        if (pa.link >= 0) c.gradient -= pointJacobian(chain, q, links, pa.link, pA).transpose() * n;
    }
    return c;
}

CollisionWorld::CollisionWorld(const KinematicChain& chain, const std::vector<SceneObject>& scene, const AllowedCollisions* allowed)
    : d(std::make_unique<Impl>())
{
    d->chain = &chain;
    const RobotModel& m = *chain.model;
    for (const auto& p : fclshapes::robotParts(m, &d->warnings)) d->parts.push_back({m.links[size_t(p.link)].name, p.link, p.offset, p.geometry});
    const size_t robotParts = d->parts.size();
    for (const auto& o : scene) d->parts.push_back({o.name, -1, o.pose * o.shape.origin, makeGeometry(o.shape, o.name)});
    const std::vector<Pose> links0 = linkPoses(chain, chain.neutral());
    d->rootToBase = links0[size_t(chain.baseLink)];  // the base does not move with the chain
    d->firstObject = robotParts;
    // The robot's pairs that its collision matrix allows are never checked; all robot-object pairs are.
    // A pair that the chain's variables cannot move against each other (two fingers of a hand the chain
    // carries, a link off the chain and an object) is decided once, here: kept only if it collides (then
    // every solution does, and says so).
    const AllowedCollisions basic = allowed ? AllowedCollisions{} : basicAllowedCollisions(m);
    const AllowedCollisions& matrix = allowed ? *allowed : basic;
    std::vector<char> moves(m.links.size(), 0);
    for (size_t l = 0; l < m.links.size(); ++l) moves[l] = movesWithChain(chain, int(l));
    const Pose tcpInverse = (links0[size_t(chain.tipLink)] * chain.tcp).inverse();
    for (size_t a = 0; a < robotParts; ++a) {
        const int l = d->parts[a].link;
        if (moves[size_t(l)] && !movesRelative(chain, l, chain.tipLink))
            d->carried.push_back({a, tcpInverse * links0[size_t(l)] * d->parts[a].offset});
    }
    for (size_t a = 0; a < d->parts.size(); ++a)
        for (size_t b = a + 1; b < d->parts.size(); ++b) {
            const Impl::Part &pa = d->parts[a], &pb = d->parts[b];
            if (a >= robotParts && b >= robotParts) continue;
            if (pa.link == pb.link && pa.link >= 0) continue;
            if (a < robotParts && b < robotParts && matrix.allowed(pa.name, pb.name)) continue;
            const bool relative = pb.link < 0 ? moves[size_t(pa.link)] != 0 : movesRelative(chain, pa.link, pb.link);
            if (!relative && !d->collide(a, b, links0)) continue;
            if (relative) d->moving.push_back(d->pairs.size());
            d->pairs.push_back({a, b});
        }
}

CollisionWorld::~CollisionWorld() = default;

size_t CollisionWorld::checkedPairs() const { return d->pairs.size(); }
const std::vector<std::string>& CollisionWorld::warnings() const { return d->warnings; }

std::optional<std::pair<std::string, std::string>> CollisionWorld::firstCollision(const Eigen::VectorXd& q) const
{
    const std::vector<Pose> links = linkPoses(*d->chain, q);
    for (auto [a, b] : d->pairs)
        if (d->collide(a, b, links)) return std::pair{d->parts[a].name, d->parts[b].name};
    return std::nullopt;
}

std::vector<CollisionWorld::Clearance> CollisionWorld::clearances(const Eigen::VectorXd& q, double within) const
{
    const std::vector<Pose> links = linkPoses(*d->chain, q);
    std::vector<Clearance> out;
    out.reserve(d->moving.size());
    for (size_t k : d->moving) out.push_back(d->clearanceOf(k, q, links, within));
    return out;
}

std::vector<CollisionWorld::Contact> CollisionWorld::collisions(const Eigen::VectorXd& q) const
{
    const std::vector<Pose> links = linkPoses(*d->chain, q);
    std::vector<Contact> out;
    for (size_t k = 0, m = 0; k < d->pairs.size(); ++k) {
        const bool moves = m < d->moving.size() && d->moving[m] == k;
        m += moves;
        const auto [a, b] = d->pairs[k];
        if (!d->collide(a, b, links)) continue;
        Contact c;
        c.first = d->parts[a].name;
        c.second = d->parts[b].name;
        if (moves) {
            c.clearance = d->clearanceOf(k, q, links, 0.0);
        } else {  // its depth unknown: nothing the chain does parts it
            c.clearance.gradient = Eigen::VectorXd::Zero(d->chain->dof());
            c.clearance.self = d->parts[a].link >= 0 && d->parts[b].link >= 0;
        }
        out.push_back(std::move(c));
    }
    return out;
}

std::optional<std::pair<std::string, std::string>> CollisionWorld::carriedCollision(const Pose& tcp) const
{
    const Pose tcpInRoot = d->rootToBase * tcp;
    for (const auto& [a, inTcp] : d->carried)
        for (size_t b = d->firstObject; b < d->parts.size(); ++b)
            if (fclshapes::collide(*d->parts[a].geometry, tcpInRoot * inTcp, *d->parts[b].geometry, d->rootToBase * d->parts[b].offset))
                return std::pair{d->parts[a].name, d->parts[b].name};
    return std::nullopt;
}

size_t CollisionWorld::clearanceCount() const { return d->moving.size(); }

std::string collisionReason(const std::pair<std::string, std::string>& pair)
{
    return "collision " + pair.first + " - " + pair.second;
}

std::vector<std::string> collidingNames(const std::string& reason)
{
    const std::string prefix = "collision ", separator = " - ";
    if (reason.rfind(prefix, 0) != 0) return {};
    const size_t at = reason.find(separator, prefix.size());
    if (at == std::string::npos) return {};
    return {reason.substr(prefix.size(), at - prefix.size()), reason.substr(at + separator.size())};
}

std::vector<SceneObject> readScene(const std::string& path)
{
    Json j = readJsonFile(path);
    if (!j.is_object() || !j.contains("objects") || !j["objects"].is_array()) throw InputError(path, 0, "a scene needs an 'objects' array");
    std::vector<SceneObject> out;
    for (size_t i = 0; i < j["objects"].size(); ++i) {
        const Json& o = j["objects"][i];
        const std::string where = "objects[" + std::to_string(i) + "]";
        try {
            SceneObject s;
            s.name = o.is_object() && o.contains("name") && o["name"].is_string() ? o["name"].get<std::string>() : where;
            if (!o.is_object() || !o.contains("pose")) throw JsonFieldError("'pose' must be [x, y, z, qx, qy, qz, qw]");
            s.pose = poseValue(o["pose"], "pose");
            if (o.contains("box")) {
                s.shape.kind = LinkShape::Box;
                s.shape.size = vec3Field(o, "box");
            } else if (o.contains("cylinder")) {
                const Json& c = o["cylinder"];
                if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
                    throw JsonFieldError("'cylinder' must be [radius, length]");
                s.shape.kind = LinkShape::Cylinder;
                s.shape.size = Vec3(c[0].get<double>(), c[1].get<double>(), 0);
            } else if (o.contains("sphere")) {
                s.shape.kind = LinkShape::Sphere;
                s.shape.size = Vec3(numberField(o, "sphere"), 0, 0);
            } else if (o.contains("mesh") && o["mesh"].is_string()) {
                s.shape.kind = LinkShape::MeshFile;
                std::filesystem::path mp(o["mesh"].get<std::string>());
                s.shape.meshPath = mp.is_absolute() ? mp.string() : (std::filesystem::path(path).parent_path() / mp).string();
                s.shape.meshScale = Vec3::Constant(meshUnitScale(o.value("mesh_units", std::string("m"))));
            } else {
                throw JsonFieldError("needs one of 'box', 'cylinder', 'sphere' or 'mesh'");
            }
            if ((s.shape.size.array() < 0).any()) throw JsonFieldError("sizes must not be negative");
            out.push_back(std::move(s));
        } catch (const JsonFieldError& e) {
            throw InputError(path, 0, where + ": " + e.what());
        } catch (const std::invalid_argument& e) {
            throw InputError(path, 0, where + ": " + e.what());
        }
    }
    return out;
}

} // namespace nss
