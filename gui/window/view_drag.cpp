#include "window/view_drag.h"
#include "panels/locale_text.h"

#include "document/project_document.h"
#include "robot/robot_preview.h"
#include "undo/document_commands.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"

namespace nss::gui {

ViewDrag::ViewDrag(SceneView& view, SceneBuilder& scene, ProjectDocument& doc, RobotPreview& robot, QObject* parent)
    : QObject(parent), mView(view), mScene(scene), mDoc(doc), mRobot(robot)
{
}

void ViewDrag::start(const QPointF& at, const QString& what)
{
    mKind = Kind::None;
    mHandle.reset();
    mFrom = at;
    const bool skill = mDoc.skill() && mDoc.skill()->nullspace && mScene.fixedFrameWorld();
    bool ok = false;
    const int index = what.section(':', 1).toInt(&ok);
    if (what.startsWith(QLatin1String("handle:")) && ok && index >= 0 && size_t(index) < mScene.handles().size()) {
        mHandle = mScene.handles()[size_t(index)];
        mKind = Kind::Handle;
        ++mSerial;
        emit constraintGrabbed(int(mHandle->constraint));
    } else if (what.startsWith(QLatin1String("obstacle:")) && ok && index >= 0 && index < int(mRobot.obstacles().size())) {
        mObstacle = index;
        mStartPose = mRobot.obstacles()[size_t(index)].pose;
        mKind = Kind::Obstacle;
    } else if (what.isEmpty() && mRobot.hasRobot() && skill) {
        mStartPose = mRobot.handWorld();
        mKind = Kind::Hand;
    }
}

namespace {

QString shownValue(const Constraint& c, double v)
{
    const bool angle = c.type == ConstraintType::Angle;
    return QStringLiteral("%1 %2").arg(decimal(angle ? v * 180 / M_PI : v * 1000, 1)).arg(angle ? ViewDrag::tr("deg") : ViewDrag::tr("mm"));
}

} // namespace

QString ViewDrag::describe(const QString& name) const
{
    bool ok = false;
    const int index = name.section(':', 1).toInt(&ok);
    auto skill = mDoc.skill();
    if (name.startsWith(QLatin1String("handle:")) && ok && skill && size_t(index) < mScene.handles().size()) {
        const ConstraintHandle& h = mScene.handles()[size_t(index)];
        if (h.constraint >= skill->constraints.size()) return {};
        const Constraint& c = skill->constraints[h.constraint];
        const QString end = h.end == ConstraintHandle::End::Min ? tr("lower end") : h.end == ConstraintHandle::End::Max ? tr("upper end") : tr("value");
        return tr("%1, %2: %3 (drag to change)").arg(QString::fromStdString(nss::describe(c)), end, shownValue(c, h.value));
    }
    if (name.startsWith(QLatin1String("obstacle:")) && ok && index < int(mRobot.obstacles().size()))
        return tr("%1 (drag over the floor: the pose re-solves around it)").arg(QString::fromStdString(mRobot.obstacles()[size_t(index)].name));
    if (name.startsWith(QLatin1String("body:"))) return tr("%1 (click to select)").arg(name.section(':', 1));
    if (name.startsWith(QLatin1String("marker:"))) return tr("Marker %1").arg(name.mid(7));
    return {};
}

void ViewDrag::move(const QPointF& to)
{
    switch (mKind) {
    case Kind::Hand: moveHand(to); break;
    case Kind::Handle: moveHandle(to); break;
    case Kind::Obstacle: moveObstacle(to); break;
    case Kind::None: break;
    }
}

void ViewDrag::finish()
{
    mKind = Kind::None;
    mHandle.reset();
}

void ViewDrag::moveHand(const QPointF& to)
{
    auto fixed = mScene.fixedFrameWorld();
    if (!fixed || !mDoc.skill() || !mDoc.skill()->nullspace) return;
    Pose desired = mStartPose;
    desired.t += mView.unproject(to, mStartPose.t) - mView.unproject(mFrom, mStartPose.t);
    const RobotSolution r = mRobot.follow(*mDoc.skill()->nullspace, *fixed, desired);
    emit status(r.solved ? tr("The hand follows inside the skill's nullspace") : tr("Cannot follow: %1").arg(r.reason));
}

void ViewDrag::moveHandle(const QPointF& to)
{
    auto skill = mDoc.skill();
    if (!skill || mHandle->constraint >= skill->constraints.size()) return;
    const std::optional<double> v = draggedValue(*mHandle, mView.ray(to));
    if (!v) return;
    const Constraint& c = skill->constraints[mHandle->constraint];
    const Constraint edited = withHandleValue(c, *mHandle, *v);
    if (edited.min == c.min && edited.max == c.max) return;
    const QString refused = pushConstraintEdit(mDoc, mHandle->constraint, edited, (mSerial << 16) | long(mHandle->constraint));
    emit constraintGrabbed(int(mHandle->constraint));  // again: the edit has reset the table
    emit status(refused.isEmpty() ? tr("%1: %2").arg(QString::fromStdString(nss::describe(c)), shownValue(c, *v))
                                  : tr("Refused: %1").arg(refused));
}

void ViewDrag::moveObstacle(const QPointF& to)
{
    // Over the horizontal plane (Motive's y up) through where the obstacle was.
    const Pose& p = mStartPose;
    auto onFloor = [&](const QPointF& at) -> std::optional<Vec3> {
        const Ray r = mView.ray(at);
        if (std::abs(r.direction.y()) < 1e-6) return std::nullopt;
        return r.origin + r.direction * ((p.t.y() - r.origin.y()) / r.direction.y());
    };
    const auto a = onFloor(mFrom), b = onFloor(to);
    if (!a || !b) return;
    Pose moved = p;
    moved.t += *b - *a;
    auto fixed = mScene.fixedFrameWorld();
    const std::string name = mRobot.obstacles()[size_t(mObstacle)].name;
    if (!fixed || !mDoc.skill() || !mDoc.skill()->nullspace || !mRobot.hasRobot()) {
        mRobot.moveObstacle(mObstacle, moved, nullptr, {});
        return;
    }
    const RobotSolution r = mRobot.moveObstacle(mObstacle, moved, mDoc.skill()->nullspace.get(), *fixed);
    emit status(r.solved ? tr("The pose re-solves around %1 inside the skill's nullspace").arg(QString::fromStdString(name))
                         : tr("Blocked: %1").arg(r.reason));
}

} // namespace nss::gui
