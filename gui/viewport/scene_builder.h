#pragma once
// Builds the 3D view's scene graph from a document: the floor, body trails, bodies and markers at the
// current frame, object meshes and geometries at their tracked poses, and the skill's nullspace drawn
// where the fixed frame is now (the fitted poses coloured by residual, the manifold as a translucent
// surface or curve, sampled orientations as small frames). CPU-only: safe outside GL callbacks.
#include "document/project_document.h"

#include "nss/mesh.h"

#include <osg/Group>

#include <map>
#include <optional>
#include <string>

namespace nss::gui {

class SceneBuilder
{
public:
    SceneBuilder();
    osg::Group* root() const { return mRoot.get(); }
    // Shows or hides the nullspace overlay (View ▸ Show Nullspace).
    void setOverlayVisible(bool on) { mOverlay->setNodeMask(on ? ~0u : 0u); }
    bool overlayVisible() const { return mOverlay->getNodeMask() != 0; }

    // The take, trails and meshes changed.
    void rebuildAll(const ProjectDocument& doc);
    // The skill's frames or the demonstrations changed: the relative poses drawn over the manifold.
    void rebuildData(const ProjectDocument& doc);
    // The current frame or the skill changed: bodies, objects and the overlay move.
    void rebuildFrame(const ProjectDocument& doc);

    // Where the skill's frames are now (world = Motive's frame): empty when the fixed body is not tracked.
    std::optional<Pose> fixedFrameWorld() const { return mFixedWorld; }
    // The manifold as drawn (world points of its surface or curve), for tests and picking.
    const std::vector<Vec3>& manifoldPoints() const { return mManifold; }
    // The names picking reports: "body:NAME" for bodies and their objects.
    static std::string bodyNodeName(const std::string& body) { return "body:" + body; }

private:
    osg::ref_ptr<osg::Group> mRoot, mStatic, mFrame, mOverlay;
    std::map<std::string, Mesh> mMeshCache;  // per resolved path ("" entries: failed to load)
    std::optional<Pose> mFixedWorld;
    std::vector<Vec3> mManifold;
    RelativePoses mData;
    void buildOverlay(const ProjectDocument& doc);
    const Mesh* meshFor(const ObjectLibrary& lib, const ObjectDef& object);
};

} // namespace nss::gui
