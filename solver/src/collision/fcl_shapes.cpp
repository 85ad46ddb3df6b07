#include "collision/fcl_shapes.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/mesh.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <map>
#include <mutex>

namespace nss::fclshapes {

namespace {

std::shared_ptr<Geometry> meshGeometry(const std::string& path, const Vec3& scale)
{
    static std::mutex lock;
    // Kept for the process: a robot's matrix, its collision world and the editor's next world share them.
    static std::map<std::string, std::shared_ptr<Geometry>> cache;
    const std::string key = path + "|" + std::to_string(scale.x()) + "," + std::to_string(scale.y()) + "," + std::to_string(scale.z());
    {
        std::lock_guard<std::mutex> guard(lock);
        if (auto it = cache.find(key); it != cache.end()) return it->second;
    }
    const Mesh mesh = loadMesh(path);
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel();
    for (const auto& t : mesh.triangles)
        bvh->addTriangle(mesh.vertices[t[0]].cwiseProduct(scale), mesh.vertices[t[1]].cwiseProduct(scale),
                         mesh.vertices[t[2]].cwiseProduct(scale));
    bvh->endModel();
    bvh->computeLocalAABB();
    std::lock_guard<std::mutex> guard(lock);
    cache[key] = bvh;
    return bvh;
}

} // namespace

std::shared_ptr<Geometry> makeGeometry(const LinkShape& s, const std::string& what)
{
    std::shared_ptr<Geometry> g;
    switch (s.kind) {
    case LinkShape::Box: g = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z()); break;
    case LinkShape::Cylinder: g = std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y()); break;
    case LinkShape::Sphere: g = std::make_shared<fcl::Sphered>(s.size.x()); break;
    case LinkShape::MeshFile: return meshGeometry(s.meshPath, s.meshScale);
    }
    if (!g) throw JobError("unknown shape for " + what);
    g->computeLocalAABB();
    return g;
}

fcl::Transform3d toFcl(const Pose& p)
{
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.linear() = p.R;
    t.translation() = p.t;
    return t;
}

std::vector<RobotPart> robotParts(const RobotModel& m, std::vector<std::string>* warnings)
{
    std::vector<RobotPart> parts;
    for (size_t l = 0; l < m.links.size(); ++l)
        for (const auto& s : m.links[l].collisions) {
            try {
                parts.push_back({int(l), s.origin, makeGeometry(s, m.links[l].name)});
            } catch (const InputError& e) {
                // A robot mesh that cannot be read leaves that link without the shape, not the robot unusable.
                if (warnings)
                    warnings->push_back("link '" + m.links[l].name + "' is not checked for collisions: mesh '" +
                                        (s.meshUri.empty() ? s.meshPath : s.meshUri) + "' cannot be read (" + e.what() + ")");
            }
        }
    return parts;
}

bool collide(const Geometry& a, const Pose& pa, const Geometry& b, const Pose& pb)
{
    // Bounding spheres first: most pairs are far apart.
    const Vec3 ca = pa * a.aabb_center, cb = pb * b.aabb_center;
    if ((ca - cb).norm() > a.aabb_radius + b.aabb_radius) return false;
    // The geometry overload: a CollisionObject would recompute a mesh's bounding box on every construction.
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&a, toFcl(pa), &b, toFcl(pb), request, result);
    return result.isCollision();
}

} // namespace nss::fclshapes
