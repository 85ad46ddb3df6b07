#pragma once
// How a robot looks in the 3D view: each link's visual geometry (meshes with their materials or the URDF's
// colours and scale, primitives); where a visual cannot be loaded, the link's collision geometry, else a
// skeleton bone to its children, so that a robot is never invisible. Built once per robot (each mesh file
// read once and shared), placed per configuration. CPU-only: safe outside GL callbacks.
#include "nullspace_studio/kinematics/robot_model.h"

#include <osg/Geometry>
#include <osg/Group>
#include <osg/Node>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nss::gui {

class RobotDrawing
{
public:
    // The pieces of `model`'s links (null: none). Keeps a pointer: the model must outlive its use here.
    void setModel(const RobotModel* model);
    const RobotModel* model() const { return mModel; }

    // Adds each link's pieces placed at root * links[i] to `group`, named "robot:LINK". `tint` gives a
    // colour that replaces the link's own (a failed pose, a colliding link), or nothing.
    using Tint = std::function<std::optional<osg::Vec4>(const std::string& link)>;
    void addTo(osg::Group* group, const Pose& root, const std::vector<Pose>& links, const Tint& tint) const;

    // What could not be drawn as described: meshes not found or not readable, named by their URI, and
    // the links drawn from collision geometry or as bones instead.
    const std::vector<std::string>& warnings() const { return mWarnings; }
    enum class Source { Visual, Collision, Bone, Nothing };
    Source sourceOf(const std::string& link) const;

private:
    // One thing drawn in a link's frame: shared mesh parts, a primitive, or a bone to the child joints.
    struct Piece
    {
        Pose origin;
        std::vector<osg::ref_ptr<osg::Geometry>> meshParts;  // in their own colours
        std::optional<LinkShape> primitive;
        osg::Vec4 colour;
        std::vector<Vec3> bone;  // segments' far ends from the link origin
    };
    struct LinkPieces
    {
        Source source = Source::Nothing;
        std::vector<Piece> pieces;
    };
    const RobotModel* mModel = nullptr;
    std::vector<LinkPieces> mLinks;
    std::vector<std::string> mWarnings;
    // Per mesh file and scale: its parts, each with its material's colour if it has one (empty: unreadable).
    struct MeshParts
    {
        std::vector<std::pair<osg::ref_ptr<osg::Geometry>, std::optional<osg::Vec4>>> parts;
        std::string error;
    };
    std::map<std::string, MeshParts> mMeshes;

    const MeshParts& meshParts(const LinkShape& shape);
    bool addShape(const LinkShape& shape, const osg::Vec4& fallback, const std::string& link, std::vector<Piece>& out);
    Piece bone(int link) const;
};

} // namespace nss::gui
