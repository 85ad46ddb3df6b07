#include "viewport/scene_view.h"

#include "viewport/osg_shapes.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QToolTip>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <osg/Camera>
#include <osgGA/OrbitManipulator>
#include <osgUtil/LineSegmentIntersector>
#include <osgViewer/Viewer>

#include <cmath>

namespace nss::gui {

namespace {

// Orbits like a turntable: a left-drag turns about the world's vertical (Motive's Y) and tilts up or down
// without rolling, so the floor stays level however long the operator turns.
class TurntableManipulator : public osgGA::OrbitManipulator
{
public:
    // OSG's "fixed vertical" assumes Z up and would roll every Y-up camera set here: our turn keeps Y.
    TurntableManipulator() { setVerticalAxisFixed(false); }
    void turn(double dx, double dy) { rotateWithFixedVertical(float(dx), float(dy), osg::Vec3f(0, 1, 0)); }

protected:
    bool performMovementLeftMouseButton(const double, const double dx, const double dy) override
    {
        turn(dx, dy);
        return true;
    }
};

} // namespace

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent)
{
    // CPU-side setup only: the viewer is realised inside initializeGL.
    mViewer = new osgViewer::Viewer;
    mViewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    mViewer->setKeyEventSetsDone(0);
    mViewer->setReleaseContextAtEndOfFrameHint(false);
    mWindow = mViewer->setUpViewerAsEmbeddedInWindow(0, 0, std::max(1, width()), std::max(1, height()));
    osg::Camera* cam = mViewer->getCamera();
    cam->setClearColor({0.13f, 0.14f, 0.16f, 1});
    cam->setComputeNearFarMode(osg::CullSettings::COMPUTE_NEAR_FAR_USING_BOUNDING_VOLUMES);
    mManipulator = new TurntableManipulator;
    mManipulator->setAllowThrow(false);
    mViewer->setCameraManipulator(mManipulator, false);
    lookAt({1.2, 1.4, 1.8}, {0, 0.7, 0});
    setMouseTracking(false);
    setMinimumSize(200, 150);
}

SceneView::~SceneView()
{
    // Teardown order (STYLE pitfall 11): the context outlives this body, so stop it calling back into
    // a half-destroyed view, then drop the viewer with the context current.
    if (QOpenGLContext* c = context()) disconnect(c, nullptr, this, nullptr);
    releaseGL();
    if (context()) makeCurrent();
    mManipulator = nullptr;
    mWindow = nullptr;
    mViewer = nullptr;
    if (context()) doneCurrent();
}

void SceneView::releaseGL()
{
    // OSG's embedded window assumes a current context: release GL objects with ours current.
    if (!mViewer || !mWindow || !context()) return;
    makeCurrent();
    if (osg::Node* scene = mViewer->getSceneData()) scene->releaseGLObjects(mWindow->getState());
    mViewer->getCamera()->releaseGLObjects(mWindow->getState());
    doneCurrent();
}

void SceneView::setScene(osg::Node* root)
{
    mViewer->setSceneData(root);
    update();
}

void SceneView::lookAt(const Vec3& eye, const Vec3& centre)
{
    mManipulator->setTransformation(shapes::toOsg(eye), shapes::toOsg(centre), osg::Vec3d(0, 1, 0));
    mManipulator->setHomePosition(shapes::toOsg(eye), shapes::toOsg(centre), osg::Vec3d(0, 1, 0));
    update();
}

void SceneView::homeOn(const Vec3& centre, double radius, const Vec3& from)
{
    // Far enough for the sphere to fit the narrower of the view's angles, with a margin.
    double fovy = 30, aspect = 1, zNear = 0, zFar = 0;
    mViewer->getCamera()->getProjectionMatrixAsPerspective(fovy, aspect, zNear, zFar);
    const double half = std::min(fovy, fovy * std::min(1.0, aspect)) * M_PI / 360;
    const double distance = 1.1 * std::max(radius, 0.1) / std::sin(std::max(half, 0.1));
    const Vec3 dir = from.norm() > 1e-9 ? Vec3(from.normalized()) : Vec3(0.55, 0.5, 0.9).normalized();
    lookAt(centre + dir * distance, centre);
}

void SceneView::orbit(double dx, double dy)
{
    static_cast<TurntableManipulator*>(mManipulator.get())->turn(dx, dy);
    update();
}

void SceneView::camera(Vec3& eye, Vec3& centre, Vec3& up) const
{
    osg::Vec3d e, c, u;
    mManipulator->getTransformation(e, c, u);
    eye = Vec3(e.x(), e.y(), e.z());
    centre = Vec3(c.x(), c.y(), c.z());
    up = Vec3(u.x(), u.y(), u.z());
}

Json SceneView::cameraJson() const
{
    osg::Vec3d eye, centre, up;
    mManipulator->getTransformation(eye, centre, up);
    auto v = [](const osg::Vec3d& p) { return Json::array({p.x(), p.y(), p.z()}); };
    return {{"eye", v(eye)}, {"centre", v(centre)}, {"up", v(up)}};
}

void SceneView::setCameraJson(const Json& j)
{
    if (!j.is_object()) return;
    try {
        auto v = [&](const char* k) {
            const Json& a = j.at(k);
            return osg::Vec3d(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>());
        };
        // Level, whatever a saved camera's up said: the turntable keeps the floor level from here.
        mManipulator->setTransformation(v("eye"), v("centre"), osg::Vec3d(0, 1, 0));
        update();
    } catch (const Json::exception&) {
        // A damaged view entry only loses the camera, never the project.
    }
}

void SceneView::setViewport(int w, int h)
{
    const int pw = int(std::lround(w * ratio())), ph = int(std::lround(h * ratio()));
    mWindow->resized(0, 0, pw, ph);
    mWindow->getEventQueue()->windowResize(0, 0, pw, ph);
    osg::Camera* cam = mViewer->getCamera();
    cam->setViewport(0, 0, pw, ph);
    cam->setProjectionMatrixAsPerspective(40.0, double(std::max(w, 1)) / double(std::max(h, 1)), 0.01, 100.0);
}

void SceneView::initializeGL()
{
    // A reparented widget gets a new context: release OSG's objects from the old one before it dies.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SceneView::releaseGL, Qt::DirectConnection);
    setViewport(width(), height());
}

void SceneView::resizeGL(int w, int h)
{
    // Qt passes physical sizes here in some versions and logical in others: use the widget's own.
    (void)w;
    (void)h;
    setViewport(width(), height());
}

void SceneView::paintGL()
{
    // QOpenGLWidget recreates its FBO on every resize: tell OSG the current one each time.
    mWindow->setDefaultFboId(defaultFramebufferObject());
    if (std::lround(mViewer->getCamera()->getViewport()->width()) != std::lround(width() * ratio()))
        setViewport(width(), height());  // the screen (and its pixel ratio) changed
    mViewer->frame();
    if (Json now = cameraJson(); now != mPaintedCamera) {
        mPaintedCamera = std::move(now);
        emit cameraMoved();
    }
}

std::optional<QPointF> SceneView::project(const Vec3& world) const
{
    const osg::Camera* cam = mViewer->getCamera();
    osg::Matrixd view;
    view.makeIdentity();
    view = mManipulator->getInverseMatrix();
    const osg::Vec4d clip = osg::Vec4d(world.x(), world.y(), world.z(), 1.0) * view * cam->getProjectionMatrix();
    if (clip.w() <= 0) return std::nullopt;
    const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return QPointF((x + 1) / 2 * width(), (1 - y) / 2 * height());
}

Vec3 SceneView::unproject(const QPointF& pos, const Vec3& reference) const
{
    osg::Vec3d eye, centre, up;
    mManipulator->getTransformation(eye, centre, up);
    osg::Vec3d n = centre - eye;
    n.normalize();
    const Vec3 normal(n.x(), n.y(), n.z());
    const Ray r = ray(pos);
    const double denom = r.direction.dot(normal);
    if (std::abs(denom) < 1e-12) return reference;
    return r.origin + r.direction * ((reference - r.origin).dot(normal) / denom);
}

QString SceneView::pick(const QPointF& pos)
{
    const double x = pos.x() * ratio(), y = (height() - pos.y()) * ratio();
    osg::ref_ptr<osgUtil::LineSegmentIntersector> hit =
        new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, x, y);
    osgUtil::IntersectionVisitor visitor(hit);
    // Picking is CPU-only (no GL), so it works whether or not the view has been painted.
    mViewer->getCamera()->setViewMatrix(mManipulator->getInverseMatrix());
    mViewer->getCamera()->accept(visitor);
    if (!hit->containsIntersections()) return {};
    // Handles are drawn over everything: one anywhere under the cursor wins; else the nearest named node.
    auto named = [&](const osgUtil::LineSegmentIntersector::Intersection& h, std::initializer_list<const char*> kinds) {
        for (auto it = h.nodePath.rbegin(); it != h.nodePath.rend(); ++it)
            for (const char* kind : kinds)
                if ((*it)->getName().rfind(kind, 0) == 0) return QString::fromStdString((*it)->getName());
        return QString();
    };
    for (const auto& h : hit->getIntersections())
        if (QString n = named(h, {"handle:"}); !n.isEmpty()) return n;
    for (const auto& h : hit->getIntersections())
        if (QString n = named(h, {"body:", "obstacle:", "marker:"}); !n.isEmpty()) return n;
    return {};
}

Ray SceneView::ray(const QPointF& pos) const
{
    const osg::Matrixd inverse = osg::Matrixd::inverse(mManipulator->getInverseMatrix() * mViewer->getCamera()->getProjectionMatrix());
    const double x = 2 * pos.x() / std::max(1, width()) - 1, y = 1 - 2 * pos.y() / std::max(1, height());
    const osg::Vec3d nearP = osg::Vec3d(x, y, -1) * inverse, farP = osg::Vec3d(x, y, 1) * inverse;
    const osg::Vec3d d = farP - nearP;
    return {Vec3(nearP.x(), nearP.y(), nearP.z()), Vec3(d.x(), d.y(), d.z()).normalized()};
}

namespace {

int osgButton(Qt::MouseButton b)
{
    switch (b) {
    case Qt::LeftButton: return 1;
    case Qt::MiddleButton: return 2;
    case Qt::RightButton: return 3;
    default: return 0;
    }
}

} // namespace

bool SceneView::event(QEvent* e)
{
    if (e->type() == QEvent::ToolTip && mDescribe) {
        auto* help = static_cast<QHelpEvent*>(e);
        const QString text = mDescribe(pick(help->pos()));
        if (text.isEmpty()) QToolTip::hideText();
        else QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QOpenGLWidget::event(e);
}

// Mouse positions are logical pixels: scaled to physical ones, y flipped, as OSG expects.
void SceneView::mousePressEvent(QMouseEvent* e)
{
    mPressAt = e->localPos();
    if (e->button() == Qt::LeftButton) {
        const bool hand = e->modifiers() & Qt::ControlModifier;
        const QString what = hand ? QString() : pick(e->localPos());
        if (hand || what.startsWith(QLatin1String("handle:")) || what.startsWith(QLatin1String("obstacle:"))) {
            mDragging = true;
            emit dragStarted(e->localPos(), what);
            return;
        }
    }
    mWindow->getEventQueue()->mouseButtonPress(float(e->localPos().x() * ratio()),
                                               float((height() - e->localPos().y()) * ratio()), osgButton(e->button()));
    update();
}

void SceneView::mouseReleaseEvent(QMouseEvent* e)
{
    if (mDragging) {
        mDragging = false;
        emit dragFinished();
        return;
    }
    mWindow->getEventQueue()->mouseButtonRelease(float(e->localPos().x() * ratio()),
                                                 float((height() - e->localPos().y()) * ratio()), osgButton(e->button()));
    if (e->button() == Qt::LeftButton && (e->localPos() - mPressAt).manhattanLength() < 4) {
        const QString name = pick(e->localPos());
        if (!name.isEmpty()) emit picked(name, e->modifiers());
    }
    update();
}

void SceneView::mouseMoveEvent(QMouseEvent* e)
{
    if (mDragging) {
        emit dragMoved(e->localPos());
        return;
    }
    mWindow->getEventQueue()->mouseMotion(float(e->localPos().x() * ratio()), float((height() - e->localPos().y()) * ratio()));
    update();
}

void SceneView::wheelEvent(QWheelEvent* e)
{
    mWindow->getEventQueue()->mouseScroll(e->angleDelta().y() > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                                                                   : osgGA::GUIEventAdapter::SCROLL_DOWN);
    update();
}

} // namespace nss::gui
