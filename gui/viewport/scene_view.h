#pragma once
// The 3D view: an OpenSceneGraph viewer embedded in a QOpenGLWidget (single-threaded, repainted on
// demand, HiDPI-aware, the default FBO set on every paint: see STYLE.md's Qt + OSG pitfalls).
#include "viewport/constraint_handles.h"

#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/pose.h"

#include <QOpenGLWidget>

#include <functional>
#include <optional>

#include <osg/ref_ptr>

namespace osg {
class Group;
class Node;
}
namespace osgViewer {
class Viewer;
class GraphicsWindowEmbedded;
}
namespace osgGA {
class OrbitManipulator;
}

namespace nss::gui {

class SceneView : public QOpenGLWidget
{
    Q_OBJECT
public:
    explicit SceneView(QWidget* parent = nullptr);
    ~SceneView() override;

    void setScene(osg::Node* root);
    // Frames the camera on a point at a distance, looking from the front-top (Motive: Y up). The
    // camera orbits as a turntable: about the vertical and up or down, never rolling the floor.
    void lookAt(const Vec3& eye, const Vec3& centre);
    // A sphere around `centre` fills the view, seen from `from` (a direction from the centre towards the
    // eye; default: front-top).
    void homeOn(const Vec3& centre, double radius, const Vec3& from = Vec3(0.55, 0.5, 0.9));
    // Turns the camera as a left-drag of (dx, dy) in normalised view units would (tests).
    void orbit(double dx, double dy);
    // The camera's eye, centre and up.
    void camera(Vec3& eye, Vec3& centre, Vec3& up) const;
    Json cameraJson() const;
    void setCameraJson(const Json& j);

    // The widget (logical) pixel where a world point appears; nullopt when behind the camera.
    std::optional<QPointF> project(const Vec3& world) const;
    // The name of the nearest named node under a widget (logical) pixel: "body:Cup", "handle:3",
    // "obstacle:Box", or "" for none.
    QString pick(const QPointF& position);
    // The world point under a widget pixel on the plane through `reference` facing the camera.
    Vec3 unproject(const QPointF& position, const Vec3& reference) const;
    // The line of sight through a widget pixel.
    Ray ray(const QPointF& position) const;
    // What the tooltip says of a picked name ("handle:3"), "" for none.
    void setDescriber(std::function<QString(const QString& name)> describe) { mDescribe = std::move(describe); }

signals:
    // A click on a named node; Shift held adds a marker to the ones selected instead of replacing them.
    void picked(const QString& name, Qt::KeyboardModifiers modifiers);
    // A left-drag that pulls something instead of turning the camera: a handle or an obstacle under the
    // cursor (`what` is its name), or with Ctrl the robot's hand (`what` is "").
    void dragStarted(const QPointF& at, const QString& what);
    void dragMoved(const QPointF& at);
    void dragFinished();
    // The camera moved (the operator turned or zoomed it, or it was set): seen after a paint.
    void cameraMoved();

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    bool event(QEvent* e) override;  // tooltips: what is under the cursor

private:
    osg::ref_ptr<osgViewer::Viewer> mViewer;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> mWindow;
    osg::ref_ptr<osgGA::OrbitManipulator> mManipulator;
    QPointF mPressAt;
    bool mDragging = false;
    std::function<QString(const QString&)> mDescribe;
    Json mPaintedCamera;  // the camera of the last paint, to tell cameraMoved
    void releaseGL();
    double ratio() const { return devicePixelRatioF(); }
    void setViewport(int logicalWidth, int logicalHeight);
};

} // namespace nss::gui
