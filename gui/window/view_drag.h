#pragma once
// What a left-drag in the 3D view pulls instead of turning the camera: a constraint handle (its value
// follows the cursor, the whole drag one undo step), an obstacle (slid over the floor plane, the
// robot's pose re-solved around it inside the skill's nullspace), or with Ctrl the robot's hand
// (shared control: the hand follows inside the nullspace).
#include "viewport/constraint_handles.h"

#include <QObject>
#include <QPointF>

#include <optional>

namespace nss::gui {

class SceneView;
class SceneBuilder;
class ProjectDocument;
class RobotPreview;

class ViewDrag : public QObject
{
    Q_OBJECT
public:
    ViewDrag(SceneView& view, SceneBuilder& scene, ProjectDocument& doc, RobotPreview& robot, QObject* parent = nullptr);

    void start(const QPointF& at, const QString& what);  // what: "handle:K", "obstacle:K", "" (the hand)
    // The tooltip of a picked name: what it is and what dragging it does.
    QString describe(const QString& name) const;
    void move(const QPointF& to);
    void finish();

signals:
    void status(const QString& message);
    void constraintGrabbed(int row);  // a handle of constraint `row` is being dragged

private:
    SceneView& mView;
    SceneBuilder& mScene;
    ProjectDocument& mDoc;
    RobotPreview& mRobot;
    enum class Kind { None, Hand, Handle, Obstacle } mKind = Kind::None;
    QPointF mFrom;
    Pose mStartPose;                      // the hand or the obstacle where the drag began
    std::optional<ConstraintHandle> mHandle;  // as it was when the drag began: its line or circle stays
    int mObstacle = -1;
    long mSerial = 0;  // drags are numbered so that one drag merges into one undo step, not two drags
    void moveHand(const QPointF& to);
    void moveHandle(const QPointF& to);
    void moveObstacle(const QPointF& to);
};

} // namespace nss::gui
