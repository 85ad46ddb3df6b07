#include "viewport/scene_builder.h"

#include "viewport/manifold_mesh.h"
#include "viewport/reach_colours.h"
#include "viewport/osg_shapes.h"
#include "robot/robot_preview.h"

#include "nullspace_studio/error.h"

#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/Shape>
#include <osg/StateSet>

#include <algorithm>
#include <cmath>
#include <functional>

namespace nss::gui {
namespace {

// The colours of bodies and objects, taken in order.
osg::Vec4 paletteColour(size_t k)
{
    static const osg::Vec4 palette[] = {{0.95f, 0.6f, 0.2f, 1}, {0.55f, 0.75f, 0.95f, 1}, {0.75f, 0.45f, 0.9f, 1},
                                        {0.95f, 0.85f, 0.3f, 1}, {0.4f, 0.85f, 0.6f, 1}, {0.95f, 0.45f, 0.55f, 1}};
    return palette[k % 6];
}

// Bodies take colours in the order the take lists them, so two bodies of a take never share one.
osg::Vec4 bodyColour(const Recording& rec, const std::string& name)
{
    size_t k = 0;
    while (k < rec.bodies.size() && rec.bodies[k].name != name) ++k;
    return paletteColour(k);
}

const Recording* firstTake(const ProjectDocument& doc)
{
    return doc.takes().empty() ? nullptr : doc.takes().front().recording.get();
}

// Geometry of an object drawn in its body frame: axes as lines, planes as squares, circles as loops.
osg::ref_ptr<osg::Geode> geometryNode(const ObjectDef& object)
{
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    const osg::Vec4 colour(0.35f, 0.95f, 0.95f, 0.9f);
    for (const auto& geo : object.geometries) {
        const Pose f = geo.frame();
        auto at = [&](double x, double y, double z) { return Vec3(f * Vec3(x, y, z)); };
        if (geo.type == "line" || geo.type == "axis") {
            const double h = geo.height > 0 ? geo.height : 0.12;
            g->addDrawable(shapes::lines({at(0, 0, -h / 2), at(0, 0, h)}, colour, 2.f, GL_LINES));
        } else if (geo.type == "plane") {
            const double s = 0.05;
            g->addDrawable(shapes::lines({at(-s, -s, 0), at(s, -s, 0), at(s, s, 0), at(-s, s, 0)}, colour, 1.5f, GL_LINE_LOOP));
        } else if (geo.type == "circle" || geo.type == "cylinder") {
            std::vector<Vec3> loop;
            for (int k = 0; k < 48; ++k) {
                const double a = 2 * M_PI * k / 48;
                loop.push_back(at(geo.radius * std::cos(a), geo.radius * std::sin(a), 0));
            }
            g->addDrawable(shapes::lines(loop, colour, 1.5f, GL_LINE_LOOP));
            if (geo.type == "cylinder") g->addDrawable(shapes::lines({at(0, 0, 0), at(0, 0, geo.height)}, colour, 2.f, GL_LINES));
        } else if (geo.type == "point") {
            g->addDrawable(shapes::points({at(0, 0, 0)}, {colour}, 7.f));
        }
    }
    return g;
}

} // namespace

SceneBuilder::SceneBuilder() : mRoot(new osg::Group)
{
    const char* names[] = {"floor", "trails", "bodies", "labels", "nullspace", "samples", "handles", "robot"};
    for (size_t k = 0; k < mLayers.size(); ++k) {
        mLayers[k] = new osg::Group;
        mLayers[k]->setName(std::string("layer:") + names[k]);
    }
    mRobot = group(Layer::Robot);
    // The robot first (its meshes are opaque), the overlays after.
    for (Layer l : {Layer::Robot, Layer::Floor, Layer::Trails, Layer::Bodies, Layer::Labels, Layer::Nullspace, Layer::Samples, Layer::Handles})
        mRoot->addChild(group(l));
    mRoot->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
}

const Mesh* SceneBuilder::meshFor(const ObjectLibrary& lib, const ObjectDef& object)
{
    const std::string path = meshPath(lib, object);
    if (path.empty()) return nullptr;
    try {
        return meshAt(path, MeshUnits{meshUnitScale(object.meshUnits), object.meshZUp});
    } catch (const std::exception&) {
        return nullptr;  // an unknown unit: drawn without its mesh
    }
}

const Mesh* SceneBuilder::meshAt(const std::string& path, const MeshUnits& units)
{
    const std::string key = path + "|" + std::to_string(units.scale) + (units.zUp ? "|z" : "");
    auto it = mMeshCache.find(key);
    if (it == mMeshCache.end()) {
        Mesh m;
        try {
            m = loadMesh(path, units);
        } catch (const std::exception&) {
            // Drawn without its mesh; loading the library or robot reported the file already.
        }
        it = mMeshCache.emplace(key, std::move(m)).first;
    }
    return it->second.triangles.empty() ? nullptr : &it->second;
}

osg::ref_ptr<osg::Geode> SceneBuilder::shapeGeode(const LinkShape& shape, const osg::Vec4& colour)
{
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    switch (shape.kind) {
    case LinkShape::Box:
        g->addDrawable(shapes::solid(new osg::Box({0, 0, 0}, float(shape.size.x()), float(shape.size.y()), float(shape.size.z())), colour));
        break;
    case LinkShape::Cylinder:
        g->addDrawable(shapes::solid(new osg::Cylinder({0, 0, 0}, float(shape.size.x()), float(shape.size.y())), colour));
        break;
    case LinkShape::Sphere:
        g->addDrawable(shapes::solid(new osg::Sphere({0, 0, 0}, float(shape.size.x())), colour));
        break;
    case LinkShape::MeshFile:
        if (const Mesh* m = meshAt(shape.meshPath, MeshUnits{1.0, false})) {
            Mesh scaled = *m;
            for (auto& v : scaled.vertices) v = v.cwiseProduct(shape.meshScale);
            g->addDrawable(shapes::mesh(scaled, colour));
        }
        break;
    }
    return g;
}

void SceneBuilder::rebuildRobot()
{
    mRobot->removeChildren(0, mRobot->getNumChildren());
    if (!mPreview || !mPreview->hasRobot()) return;
    const KinematicChain& chain = *mPreview->chain();
    const std::vector<Pose> links = linkPoses(chain, mPreview->currentJoints());
    const Pose root = mPreview->rootPose();
    const int cur = mPreview->current();
    const bool failed = cur >= 0 && !mPreview->solutions()[size_t(cur)].solved;
    // A failed pose is drawn red; when a collision failed it, the colliding pair is drawn brighter.
    const std::vector<std::string> colliding =
        failed ? collidingNames(mPreview->solutions()[size_t(cur)].reason.toStdString()) : std::vector<std::string>{};
    auto inCollision = [&](const std::string& name) { return std::find(colliding.begin(), colliding.end(), name) != colliding.end(); };
    const osg::Vec4 red(0.9f, 0.35f, 0.3f, 0.9f), hit(1.f, 0.1f, 0.05f, 1.f);
    if (mDrawnModel != mPreview->sharedModel()) {  // held: a new robot never reuses the old one's address
        mDrawnModel = mPreview->sharedModel();
        mRobotDrawing.setModel(mDrawnModel.get());
    }
    mRobotDrawing.addTo(mRobot, root, links, [&](const std::string& link) -> std::optional<osg::Vec4> {
        if (inCollision(link)) return hit;
        if (failed) return red;
        return std::nullopt;
    });
    // The operator's obstacles, draggable ("obstacle:K").
    const auto& obstacles = mPreview->obstacles();
    for (size_t k = 0; k < obstacles.size(); ++k) {
        const SceneObject& o = obstacles[k];
        osg::ref_ptr<osg::MatrixTransform> x = new osg::MatrixTransform(shapes::toOsg(o.pose * o.shape.origin));
        x->setName(obstacleNodeName(k));
        x->addChild(shapeGeode(o.shape, inCollision(o.name) ? hit : osg::Vec4(0.95f, 0.62f, 0.2f, 0.8f)));
        mRobot->addChild(x);
    }
    // The tool frame (the hand frame the skill places) and a gripper outline, drawn at the tool so a pose
    // can be judged whatever the robot's own meshes show.
    const Pose hand = mPreview->basePose() * forwardKinematics(chain, mPreview->currentJoints());
    osg::ref_ptr<osg::MatrixTransform> tcp = new osg::MatrixTransform(shapes::toOsg(hand));
    tcp->setName("tool");
    osg::ref_ptr<osg::Geode> axes = new osg::Geode;
    axes->addDrawable(shapes::axes(0.08, 3.f));
    axes->addDrawable(shapes::gripperOutline(failed ? red : osg::Vec4(0.45f, 0.95f, 1.f, 1.f)));
    tcp->addChild(axes);
    mRobot->addChild(tcp);
    if (const TaskSequence* task = mPreview->task()) addTask(*task, cur, hand);
}

// A task's scene (its table, obstacles) and, for the step shown, where its fixed object stands and
// the object the hand holds, with the step's name.
void SceneBuilder::addTask(const TaskSequence& task, int step, const Pose& hand)
{
    const Pose base = mPreview->basePose();
    for (const SceneObject& o : task.scene) {
        osg::ref_ptr<osg::MatrixTransform> x = new osg::MatrixTransform(shapes::toOsg(base * o.pose * o.shape.origin));
        x->setName("scene:" + o.name);
        x->addChild(shapeGeode(o.shape, osg::Vec4(0.72f, 0.58f, 0.42f, 0.55f)));
        mRobot->addChild(x);
    }
    if (step < 0 || step >= int(task.steps.size())) return;
    const TaskStep& s = task.steps[size_t(step)];
    osg::ref_ptr<osg::MatrixTransform> fixed = new osg::MatrixTransform(shapes::toOsg(base * s.fixedPose));
    fixed->setName("step:fixed");
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    g->addDrawable(shapes::axes(0.12, 3.f));
    g->addDrawable(shapes::label(s.name, osg::Vec4(1.f, 0.9f, 0.5f, 1.f)));
    fixed->addChild(g);
    mRobot->addChild(fixed);
    // The step's objects as objects: the fixed one where the step stands it, the held one in the hand.
    const Pose held = hand * s.held;
    addTaskObject(task, s.fixedBody, base * s.fixedPose * s.fixedOffset.inverse(), "step:fixed-object");
    if (s.constrainedBody != task.handBody)
        addTaskObject(task, s.constrainedBody, held * s.constrainedOffset.inverse(), "step:held-object");
    // The held object's frame (a bottle's lip, the spoon's tip), joined to the hand.
    if ((held.t - hand.t).norm() > 1e-6) {
        osg::ref_ptr<osg::Geode> h = new osg::Geode;
        h->addDrawable(shapes::lines({hand.t, held.t}, osg::Vec4(1.f, 0.9f, 0.5f, 1.f), 2.f, GL_LINES));
        mRobot->addChild(h);
        osg::ref_ptr<osg::MatrixTransform> hx = new osg::MatrixTransform(shapes::toOsg(held));
        osg::ref_ptr<osg::Geode> ha = new osg::Geode;
        ha->addDrawable(shapes::axes(0.05, 2.f));
        hx->addChild(ha);
        mRobot->addChild(hx);
    }
}

int SceneBuilder::countNamed(const std::string& prefix) const
{
    int n = 0;
    for (unsigned k = 0; k < mRobot->getNumChildren(); ++k) n += mRobot->getChild(k)->getName().rfind(prefix, 0) == 0;
    return n;
}

osg::Vec4 SceneBuilder::taskObjectColour(const ObjectLibrary& lib, const std::string& body)
{
    // In the library's order: each object of a task keeps its colour from step to step.
    size_t k = 0;
    while (k < lib.objects.size() && lib.objects[k].body != body) ++k;
    return paletteColour(k);
}

void SceneBuilder::addTaskObject(const TaskSequence& task, const std::string& body, const Pose& bodyPose, const std::string& name)
{
    if (!task.objects) return;
    const ObjectDef* object = task.objects->objectForBody(body);
    if (!object) return;
    osg::ref_ptr<osg::MatrixTransform> x = new osg::MatrixTransform(shapes::toOsg(bodyPose));
    x->setName(name + ":" + object->name);
    if (const Mesh* m = meshFor(*task.objects, *object)) {
        osg::ref_ptr<osg::Geode> g = new osg::Geode;
        g->addDrawable(shapes::mesh(*m, taskObjectColour(*task.objects, body)));
        x->addChild(g);
    } else {
        x->addChild(geometryNode(*object));  // an object without a mesh: its geometries
    }
    mRobot->addChild(x);
}

// The first take, unless a task plays on the robot: the task stands in a world of its own (its robot at
// the origin, its table), and the take's bodies and object meshes would stand in it where they do not
// belong (the take's table over the robot's base).
const Recording* SceneBuilder::takeShown(const ProjectDocument& doc) const
{
    return mPreview && mPreview->task() ? nullptr : firstTake(doc);
}

void SceneBuilder::rebuildData(const ProjectDocument& doc)
{
    mData = {};
    auto skill = doc.skill();
    if (!skill) return;
    // The skill's own frames (a loaded skill may carry offsets the document's frame names resolve to).
    for (size_t t = 0; t < doc.takes().size(); ++t) {
        std::vector<FrameRange> mine;
        for (const auto& r : doc.segments())
            if (r.take == int(t)) mine.push_back(r);
        if (!doc.segments().empty() && mine.empty()) continue;
        try {
            mData.append(relativePoses(*doc.takes()[t].recording, int(t), skill->fixed.body, skill->constrained.body, mine,
                                       skill->fixed.offset, skill->constrained.offset));
        } catch (const std::exception&) {
            // A take without these bodies contributes no poses.
        }
    }
}

void SceneBuilder::rebuildAll(const ProjectDocument& doc)
{
    rebuildData(doc);
    for (Layer l : {Layer::Floor, Layer::Trails}) group(l)->removeChildren(0, group(l)->getNumChildren());
    group(Layer::Floor)->addChild(shapes::floorGrid(1.5, 0.1));
    if (const Recording* rec = takeShown(doc)) {
        osg::ref_ptr<osg::Geode> trails = new osg::Geode;
        trails->setName("trails");
        for (const auto& b : rec->bodies) {
            // One strip per tracked stretch: a gap in tracking is not drawn as a jump.
            osg::Vec4 c = bodyColour(*rec, b.name);
            c.a() = 0.3f;
            std::vector<Vec3> pts;
            const size_t n = rec->frameCount(), stride = std::max<size_t>(1, n / 4000);
            for (size_t i = 0; i <= n; i += stride) {
                if (i < n && b.valid(i)) {
                    pts.push_back(b.pose(i).t);
                    continue;
                }
                if (pts.size() > 1) trails->addDrawable(shapes::lines(pts, c, 1.f, GL_LINE_STRIP));
                pts.clear();
                if (i == n) break;
            }
        }
        group(Layer::Trails)->addChild(trails);
    }
    rebuildFrame(doc);
}

void SceneBuilder::rebuildFrame(const ProjectDocument& doc)
{
    for (Layer l : {Layer::Bodies, Layer::Labels}) group(l)->removeChildren(0, group(l)->getNumChildren());
    mFixedWorld.reset();
    const Recording* rec = firstTake(doc);
    if (rec && rec->frameCount()) {
        const size_t row = std::min(doc.currentRow(), rec->frameCount() - 1);
        static const std::vector<BodyTrack> noBodies;
        static const std::vector<MarkerTrack> noMarkers;
        const bool shown = takeShown(doc) != nullptr;
        for (const auto& b : shown ? rec->bodies : noBodies) {  // both lvalues: no copy of the tracks
            if (!b.valid(row)) continue;
            osg::ref_ptr<osg::MatrixTransform> x = new osg::MatrixTransform(shapes::toOsg(b.pose(row)));
            x->setName(bodyNodeName(b.name));
            osg::ref_ptr<osg::Geode> g = new osg::Geode;
            g->addDrawable(shapes::axes(0.06));
            x->addChild(g);
            osg::ref_ptr<osg::MatrixTransform> at = new osg::MatrixTransform(shapes::toOsg(b.pose(row)));
            osg::ref_ptr<osg::Geode> name = new osg::Geode;
            name->addDrawable(shapes::label(b.name, bodyColour(*rec, b.name)));
            at->addChild(name);
            group(Layer::Labels)->addChild(at);
            if (const ObjectDef* o = doc.objects() ? doc.objects()->objectForBody(b.name) : nullptr) {
                if (const Mesh* m = meshFor(*doc.objects(), *o)) {
                    osg::ref_ptr<osg::Geode> mg = new osg::Geode;
                    osg::Vec4 c = bodyColour(*rec, b.name);
                    c.a() = 0.85f;
                    mg->addDrawable(shapes::mesh(*m, c));
                    x->addChild(mg);
                }
                x->addChild(geometryNode(*o));
            }
            group(Layer::Bodies)->addChild(x);
        }
        // Markers: small balls, each named so that hovering over one says which it is.
        osg::ref_ptr<osg::Group> markers = new osg::Group;
        markers->setName("markers");
        for (const auto& m : shown ? rec->markers : noMarkers) {
            if (!m.valid(row)) continue;
            osg::ref_ptr<osg::Geode> g = new osg::Geode;
            g->setName("marker:" + m.name);
            const Vec3 p = m.position(row);
            g->addDrawable(shapes::solid(new osg::Sphere(osg::Vec3(float(p.x()), float(p.y()), float(p.z())), 0.005f),
                                         {0.9f, 0.9f, 0.9f, 1}));
            markers->addChild(g);
        }
        if (markers->getNumChildren() > 0) group(Layer::Bodies)->addChild(markers);
        if (auto skill = doc.skill()) {
            if (const BodyTrack* fixed = rec->body(skill->fixed.body); fixed && fixed->valid(row))
                mFixedWorld = fixed->pose(row) * skill->fixed.offset;
        }
    }
    if (!mFixedWorld && doc.skill()) mFixedWorld = mFixedStandIn;
    buildOverlay(doc);
}

// The constraint values' handles ("handle:K", spheres to drag) and what they span: a range's segment
// or arc, a single value's radius.
void SceneBuilder::addHandles(const SkillState& skill)
{
    mHandles = constraintHandles(skill, *mFixedWorld);
    const osg::Vec4 handleColour(1.f, 0.55f, 0.1f, 1.f), guideColour(1.f, 0.7f, 0.3f, 0.9f);
    osg::ref_ptr<osg::Group> handles = new osg::Group;
    // Over everything, as a manipulator's handles are: drawn last, without the depth test.
    osg::StateSet* state = handles->getOrCreateStateSet();
    state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
    state->setRenderBinDetails(100, "RenderBin");
    osg::ref_ptr<osg::Geode> guides = new osg::Geode;
    for (size_t k = 0; k < mHandles.size(); ++k) {
        const ConstraintHandle& h = mHandles[k];
        osg::ref_ptr<osg::MatrixTransform> x = new osg::MatrixTransform(osg::Matrixd::translate(shapes::toOsg(h.position)));
        x->setName(handleNodeName(k));
        osg::ref_ptr<osg::Geode> ball = new osg::Geode;
        ball->addDrawable(shapes::solid(new osg::Sphere({0, 0, 0}, 0.005f), handleColour));
        x->addChild(ball);
        handles->addChild(x);
        if (h.end == ConstraintHandle::End::Min) continue;  // drawn with its Max
        const bool range = h.end == ConstraintHandle::End::Max && k > 0 && mHandles[k - 1].constraint == h.constraint;
        const double from = range ? mHandles[k - 1].value : 0, to = h.value;
        const int n = h.shape == ConstraintHandle::Shape::Line ? 1 : 48;  // a segment, or an arc
        std::vector<Vec3> pts;
        for (int i = 0; i <= n; ++i) pts.push_back(pointAt(h, from + (to - from) * i / n));
        guides->addDrawable(shapes::lines(pts, guideColour, 2.5f, GL_LINE_STRIP));
    }
    handles->addChild(guides);
    group(Layer::Handles)->addChild(handles);
}

void SceneBuilder::buildOverlay(const ProjectDocument& doc)
{
    for (Layer l : {Layer::Nullspace, Layer::Samples, Layer::Handles}) group(l)->removeChildren(0, group(l)->getNumChildren());
    mManifold.clear();
    mManifoldGrid = {0, 0};
    mMesh = {};
    mMeshModel.reset();
    mManifoldGeode = nullptr;
    mReachColours.clear();
    mHandles.clear();
    auto skill = doc.skill();
    if (!skill || !skill->nullspace || !mFixedWorld) return;
    const Pose W = *mFixedWorld;
    const NullspaceModel& ns = *skill->nullspace;
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    g->setName("nullspace");

    // The demonstrated poses, coloured by their residual to the (possibly edited) nullspace.
    if (!mData.poses.empty()) {
        const Thresholds th = doc.thresholds();
        std::vector<Vec3> pts;
        std::vector<osg::Vec4> colours;
        const auto& poses = mData.poses;
        const size_t stride = std::max<size_t>(1, poses.size() / 3000);
        for (size_t i = 0; i < poses.size(); i += stride) {
            const PoseResidual r = ns.residual(poses[i]);
            const double share = std::max(r.translation / (th.translationMm / 1000), r.rotation / (th.rotationDeg * M_PI / 180));
            pts.push_back(W * poses[i].t);
            colours.push_back(shapes::residualColour(share));
        }
        osg::ref_ptr<osg::Geode> demonstrated = new osg::Geode;
        demonstrated->setName("demonstrated poses");
        demonstrated->addDrawable(shapes::points(pts, colours, 5.f));
        group(Layer::Samples)->addChild(demonstrated);
    }

    // The manifold: the coordinates that move the position span a curve or surface (rotation-only
    // coordinates held at their middle); drawn over their bounds, with its bounds outlined.
    mMesh = tessellateManifold(ns, W);
    mMeshModel = skill->nullspace;
    mManifold = mMesh.points;
    mManifoldGrid = {mMesh.rows, mMesh.cols};
    mManifoldGeode = g;
    drawManifold();
    group(Layer::Nullspace)->addChild(g);
    addHandles(*skill);

    // Sampled orientations: small frames at poses drawn from the nullspace (rotation cones and arcs).
    Rng rng(7);
    for (int s = 0; s < 24; ++s) {
        const Pose p = W * ns.sample(rng);
        osg::ref_ptr<osg::MatrixTransform> x = new osg::MatrixTransform(shapes::toOsg(p));
        osg::ref_ptr<osg::Geode> f = new osg::Geode;
        f->addDrawable(shapes::axes(0.025, 1.5f));
        x->addChild(f);
        group(Layer::Samples)->addChild(x);
    }
}

void SceneBuilder::setReachMap(std::shared_ptr<const ReachMap> map)
{
    mReach = std::move(map);
    drawManifold();
}

void SceneBuilder::drawManifold()
{
    mReachColours.clear();
    if (!mManifoldGeode || !mMeshModel) return;
    mManifoldGeode->removeDrawables(0, mManifoldGeode->getNumDrawables());
    if (mReach) mReachColours = reachVertexColours(mMesh, *mMeshModel, *mReach);
    const bool coloured = !mReachColours.empty();
    const osg::Vec4 surfaceColour(0.3f, 0.55f, 1.0f, 0.35f), curveColour(0.35f, 0.6f, 1.0f, 1.0f);
    if (mMesh.moving.empty()) {
        mManifoldGeode->addDrawable(shapes::points(mManifold, coloured ? mReachColours : std::vector<osg::Vec4>{curveColour}, 12.f));
    } else if (mMesh.rows == 1) {
        if (coloured) mManifoldGeode->addDrawable(shapes::points(mManifold, mReachColours, 7.f));
        else mManifoldGeode->addDrawable(shapes::lines(mManifold, curveColour, 4.f, GL_LINE_STRIP));
    } else {
        mManifoldGeode->addDrawable(shapes::surface(mManifold, mMesh.rows, mMesh.cols, coloured ? mReachColours : std::vector<osg::Vec4>{surfaceColour}));
        mManifoldGeode->addDrawable(shapes::lines(manifoldOutline(mMesh), osg::Vec4(0.35f, 0.6f, 1.0f, 0.8f), 1.5f, GL_LINE_LOOP));
    }
}

} // namespace nss::gui
