#include "viewport/robot_drawing.h"

#include "viewport/osg_shapes.h"

#include "nullspace_studio/io/mesh.h"

#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/Shape>

namespace nss::gui {
namespace {

const osg::Vec4 kDefaultVisual(0.78f, 0.8f, 0.84f, 1.f), kCollisionStandIn(0.62f, 0.66f, 0.72f, 1.f),
    kBone(0.95f, 0.8f, 0.35f, 1.f);

osg::Vec4 toOsg(const std::array<float, 4>& c) { return {c[0], c[1], c[2], c[3]}; }

std::string meshKey(const LinkShape& s)
{
    return s.meshPath + "|" + std::to_string(s.meshScale.x()) + "," + std::to_string(s.meshScale.y()) + "," +
           std::to_string(s.meshScale.z());
}

// The geometry in another colour, sharing its vertices.
osg::ref_ptr<osg::Geometry> recoloured(const osg::Geometry& g, const osg::Vec4& colour)
{
    osg::ref_ptr<osg::Geometry> copy = new osg::Geometry(g, osg::CopyOp::SHALLOW_COPY);
    auto* c = new osg::Vec4Array;
    c->push_back(colour);
    copy->setColorArray(c, osg::Array::BIND_OVERALL);
    if (colour.a() < 1) {
        copy->setStateSet(new osg::StateSet);
        shapes::translucent(copy->getStateSet());
    }
    return copy;
}

osg::ref_ptr<osg::Drawable> primitive(const LinkShape& s, const osg::Vec4& colour)
{
    switch (s.kind) {
    case LinkShape::Box: return shapes::solid(new osg::Box({0, 0, 0}, float(s.size.x()), float(s.size.y()), float(s.size.z())), colour);
    case LinkShape::Cylinder: return shapes::solid(new osg::Cylinder({0, 0, 0}, float(s.size.x()), float(s.size.y())), colour);
    case LinkShape::Sphere: return shapes::solid(new osg::Sphere({0, 0, 0}, float(s.size.x())), colour);
    case LinkShape::MeshFile: break;
    }
    return nullptr;
}

} // namespace

const RobotDrawing::MeshParts& RobotDrawing::meshParts(const LinkShape& shape)
{
    const std::string key = meshKey(shape);
    auto it = mMeshes.find(key);
    if (it != mMeshes.end()) return it->second;
    MeshParts parts;
    try {
        ColouredMesh mesh = loadColouredMesh(shape.meshPath);
        for (auto& part : mesh.parts) {
            for (auto& v : part.mesh.vertices) v = v.cwiseProduct(shape.meshScale);
            // A mirroring scale turns the triangles inside out: wind them back.
            if (shape.meshScale.prod() < 0)
                for (auto& t : part.mesh.triangles) std::swap(t[1], t[2]);
            if (part.mesh.triangles.empty()) continue;
            std::optional<osg::Vec4> colour;
            if (part.colour) colour = toOsg(*part.colour);
            parts.parts.emplace_back(shapes::mesh(part.mesh, colour.value_or(kDefaultVisual)), colour);
        }
    } catch (const std::exception& e) {
        parts.error = e.what();
    }
    return mMeshes.emplace(key, std::move(parts)).first->second;
}

bool RobotDrawing::addShape(const LinkShape& shape, const osg::Vec4& fallback, const std::string& link, std::vector<Piece>& out)
{
    Piece piece;
    piece.origin = shape.origin;
    piece.colour = fallback;
    if (shape.kind != LinkShape::MeshFile) {
        piece.primitive = shape;
        out.push_back(std::move(piece));
        return true;
    }
    const MeshParts& parts = meshParts(shape);
    if (parts.parts.empty()) {
        mWarnings.push_back("link '" + link + "': mesh '" + (shape.meshUri.empty() ? shape.meshPath : shape.meshUri) +
                            "' cannot be read" + (parts.error.empty() ? std::string() : " (" + parts.error + ")"));
        return false;
    }
    // The URDF's colour where the visual names one, else each material's own, else a neutral grey.
    for (const auto& [geometry, own] : parts.parts) {
        const osg::Vec4 colour = shape.colour ? toOsg(*shape.colour) : own.value_or(fallback);
        piece.meshParts.push_back(own && !shape.colour ? geometry : recoloured(*geometry, colour));
    }
    out.push_back(std::move(piece));
    return true;
}

RobotDrawing::Piece RobotDrawing::bone(int link) const
{
    Piece piece;
    piece.colour = kBone;
    for (const RobotJoint& j : mModel->joints)
        if (j.parentLink == link) piece.bone.push_back(j.origin.t);
    return piece;
}

void RobotDrawing::setModel(const RobotModel* model)
{
    mModel = model;
    mLinks.clear();
    mWarnings.clear();
    if (!model) return;
    mLinks.resize(model->links.size());
    bool anything = false;
    for (size_t l = 0; l < model->links.size(); ++l) {
        const RobotLink& link = model->links[l];
        LinkPieces& drawn = mLinks[l];
        bool complete = link.unresolvedVisuals.empty();
        for (const LinkShape& v : link.visuals) complete = addShape(v, kDefaultVisual, link.name, drawn.pieces) && complete;
        if (!drawn.pieces.empty()) drawn.source = Source::Visual;
        if (complete) {
            anything = anything || !drawn.pieces.empty();
            continue;
        }
        // A visual is missing: what the link looks like to the collision checker stands in for it.
        if (drawn.pieces.empty()) {
            for (const LinkShape& c : link.collisions) addShape(c, kCollisionStandIn, link.name, drawn.pieces);
            if (!drawn.pieces.empty()) {
                drawn.source = Source::Collision;
                mWarnings.push_back("link '" + link.name + "' is drawn from its collision geometry");
            }
        }
        if (drawn.pieces.empty()) {
            drawn.pieces.push_back(bone(int(l)));
            drawn.source = Source::Bone;
            mWarnings.push_back("link '" + link.name + "' is drawn as a bone: none of its geometry can be loaded");
        }
        anything = true;
    }
    // A description with no geometry at all (kinematics only) is drawn as its skeleton.
    if (!anything)
        for (size_t l = 0; l < model->links.size(); ++l) {
            Piece b = bone(int(l));
            if (b.bone.empty()) continue;
            mLinks[l].pieces.push_back(std::move(b));
            mLinks[l].source = Source::Bone;
        }
}

RobotDrawing::Source RobotDrawing::sourceOf(const std::string& link) const
{
    const int i = mModel ? mModel->linkIndex(link) : -1;
    return i < 0 ? Source::Nothing : mLinks[size_t(i)].source;
}

void RobotDrawing::addTo(osg::Group* group, const Pose& root, const std::vector<Pose>& links, const Tint& tint) const
{
    if (!mModel) return;
    for (size_t l = 0; l < mLinks.size() && l < links.size(); ++l) {
        if (mLinks[l].pieces.empty()) continue;
        const std::string& name = mModel->links[l].name;
        const std::optional<osg::Vec4> t = tint ? tint(name) : std::nullopt;
        for (const Piece& p : mLinks[l].pieces) {
            osg::ref_ptr<osg::MatrixTransform> x = new osg::MatrixTransform(shapes::toOsg(root * links[l] * p.origin));
            x->setName("robot:" + name);
            osg::ref_ptr<osg::Geode> g = new osg::Geode;
            for (const auto& part : p.meshParts) g->addDrawable(t ? recoloured(*part, *t).get() : part.get());
            if (p.primitive) g->addDrawable(primitive(*p.primitive, t.value_or(p.colour)));
            if (!p.bone.empty() || (p.meshParts.empty() && !p.primitive)) {
                std::vector<Vec3> segments;
                for (const Vec3& end : p.bone) {
                    segments.push_back(Vec3::Zero());
                    segments.push_back(end);
                }
                if (!segments.empty()) g->addDrawable(shapes::lines(segments, t.value_or(p.colour), 4.f, GL_LINES));
                g->addDrawable(shapes::solid(new osg::Sphere({0, 0, 0}, 0.012f), t.value_or(p.colour)));
            }
            x->addChild(g);
            group->addChild(x);
        }
    }
}

} // namespace nss::gui
