#pragma once
// Builds the 3D view's scene graph from a document: the floor, body trails, bodies and markers at the
// current frame, object meshes and geometries at their tracked poses, and the skill's nullspace drawn
// where the fixed frame is now (the fitted poses coloured by residual, the manifold as a translucent
// surface or curve, sampled orientations as small frames). CPU-only: safe outside GL callbacks.
#include "document/project_document.h"
#include "viewport/constraint_handles.h"
#include "viewport/manifold_mesh.h"
#include "viewport/robot_drawing.h"

#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/skills/reach_map.h"
#include "nullspace_studio/skills/task_sequence.h"

#include <osg/Geode>
#include <osg/Group>
#include <osg/Vec4>

#include <map>
#include <memory>
#include <optional>
#include <array>
#include <string>

namespace nss::gui {

class RobotPreview;

class SceneBuilder
{
public:
    SceneBuilder();
    osg::Group* root() const { return mRoot.get(); }
    // What the View menu shows and hides, each a group of its own under the root: the floor grid, the
    // bodies' trails, bodies with their objects and markers, their name labels, the nullspace's surface or
    // curve, the demonstrated poses and sampled frames over it, the constraint handles, the robot.
    enum class Layer { Floor, Trails, Bodies, Labels, Nullspace, Samples, Handles, Robot, Count };
    void setLayerVisible(Layer layer, bool on) { group(layer)->setNodeMask(on ? ~0u : 0u); }
    bool layerVisible(Layer layer) const { return group(layer)->getNodeMask() != 0; }
    osg::Group* layer(Layer l) const { return group(l); }

    // The take, trails and meshes changed.
    void rebuildAll(const ProjectDocument& doc);
    // The skill's frames or the demonstrations changed: the relative poses drawn over the manifold.
    void rebuildData(const ProjectDocument& doc);
    // The current frame or the skill changed: bodies, objects and the overlay move.
    void rebuildFrame(const ProjectDocument& doc);

    // The robot drawn at the preview's current joint values (null: none).
    void setRobot(const RobotPreview* preview) { mPreview = preview; }
    void rebuildRobot();
    // The take drawn: the first, or none while a task plays (the task's world is its own).
    const Recording* takeShown(const ProjectDocument& doc) const;
    // How the robot shown is drawn (what could not be loaded, which links stand in).
    const RobotDrawing& robotDrawing() const { return mRobotDrawing; }
    size_t robotShapeCount() const { return mRobot->getNumChildren(); }
    // How many of the robot layer's nodes have a name starting with PREFIX ("step:held-object:").
    int countNamed(const std::string& prefix) const;

    // Where the skill's frames are now (world = Motive's frame): empty when the fixed body is not tracked
    // (and no stand-in is set).
    std::optional<Pose> fixedFrameWorld() const { return mFixedWorld; }
    // Where the fixed frame stands when no take tracks the fixed body (a skill shown on its own).
    void setFixedFrameStandIn(std::optional<Pose> at) { mFixedStandIn = at; }
    // The reach map over the manifold (null: none): the surface, curve or point coloured by what the robot
    // reaches (reach_colours.h) instead of its plain blue. Recolours what is drawn at once.
    void setReachMap(std::shared_ptr<const ReachMap> map);
    const ReachMap* reachMap() const { return mReach.get(); }
    // The colours the manifold is drawn in now (one per manifoldPoints() entry; empty: plain).
    const std::vector<osg::Vec4>& reachColours() const { return mReachColours; }
    // The manifold as drawn (world points of its surface or curve), for tests and picking.
    const std::vector<Vec3>& manifoldPoints() const { return mManifold; }
    // Their grid: rows x columns (a curve is one row).
    std::pair<int, int> manifoldGrid() const { return mManifoldGrid; }
    // The constraint handles drawn (world positions where the fixed frame is now).
    const std::vector<ConstraintHandle>& handles() const { return mHandles; }
    // The names picking reports: "body:NAME" for bodies and their objects, "handle:K" for handles()[K],
    // "obstacle:K" for the robot preview's obstacles()[K].
    static std::string bodyNodeName(const std::string& body) { return "body:" + body; }
    static std::string handleNodeName(size_t k) { return "handle:" + std::to_string(k); }
    static std::string obstacleNodeName(size_t k) { return "obstacle:" + std::to_string(k); }
    // The colour a task draws the object of BODY in (one per object of its library).
    static osg::Vec4 taskObjectColour(const ObjectLibrary& lib, const std::string& body);

private:
    osg::ref_ptr<osg::Group> mRoot;
    std::array<osg::ref_ptr<osg::Group>, size_t(Layer::Count)> mLayers;
    osg::Group* mRobot;  // = mLayers[Robot]
    const RobotPreview* mPreview = nullptr;
    RobotDrawing mRobotDrawing;
    std::shared_ptr<const RobotModel> mDrawnModel;
    std::map<std::string, Mesh> mMeshCache;  // per resolved path ("" entries: failed to load)
    std::optional<Pose> mFixedWorld, mFixedStandIn;
    std::vector<Vec3> mManifold;
    std::pair<int, int> mManifoldGrid{0, 0};
    ManifoldMesh mMesh;
    std::shared_ptr<const NullspaceModel> mMeshModel;  // the nullspace mMesh was drawn for
    osg::ref_ptr<osg::Geode> mManifoldGeode;
    std::shared_ptr<const ReachMap> mReach;
    std::vector<osg::Vec4> mReachColours;
    void drawManifold();  // the manifold geode's drawables, plain or coloured by the reach map
    std::vector<ConstraintHandle> mHandles;
    RelativePoses mData;
    void buildOverlay(const ProjectDocument& doc);
    void addHandles(const SkillState& skill);
    osg::ref_ptr<osg::Geode> shapeGeode(const LinkShape& shape, const osg::Vec4& colour);
    void addTask(const TaskSequence& task, int step, const Pose& hand);
    // The task library's object of BODY (its mesh and geometries) at bodyPose, named NAME:OBJECT.
    void addTaskObject(const TaskSequence& task, const std::string& body, const Pose& bodyPose, const std::string& name);
    osg::Group* group(Layer l) const { return mLayers[size_t(l)].get(); }
    const Mesh* meshFor(const ObjectLibrary& lib, const ObjectDef& object);
    const Mesh* meshAt(const std::string& path, const MeshUnits& units);
};

} // namespace nss::gui
