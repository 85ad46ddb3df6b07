// The 3D view renders for real (Xvfb + Mesa's software rasteriser): the scene, the fitted manifold
// where the projection says it is, picking, and resizing. Skips only where no GL context exists.
#include "gui_test_main.h"
#include "../model/c3d_writer.h"

#include "panels/constraint_panel.h"
#include "panels/takes_panel.h"
#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "viewport/osg_shapes.h"
#include "viewport/reach_colours.h"
#include "viewport/reach_legend.h"
#include "robot/reach_mapper.h"
#include "window/robot_comparison.h"
#include "viewport/residual_legend.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"
#include "undo/document_commands.h"

#include "viewport/robot_drawing.h"

#include "nullspace_studio/collision/collision.h"
#include "panels/constraint_table_model.h"
#include "window/main_window.h"

#include <QDockWidget>
#include <QHeaderView>
#include <QHelpEvent>
#include <osgText/Text>
#include <QAction>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QToolTip>
#include <QTableView>

using namespace nss;
using namespace nss::gui;

class TestRender : public QObject
{
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void rendersTheSceneAndTheManifoldWhereItProjects();
    void pickingSelectsTheBodyUnderTheCursor();
    void markersPickedInTheViewAreSelectedForARigidBody();
    void resizingKeepsRenderingRight();
    void draggingTheHandFollowsInsideTheNullspace();
    void draggingAHandleEditsItsConstraintInOneUndoStep();
    void draggingAnObstacleReSolvesTheGraspAroundIt();
    void aLoadedRobotIsDrawnAndItsMissingMeshIsReported();
    void docksNeverOverlapAndTheConstraintValuesAreInView();
    void labelsAreDrawnOverEverything();
    void aLegendSaysWhatTheResidualColoursMean();
    void eachLayerHidesFromTheViewMenu();
    void aTaskStepDrawsItsObjects();
    void aSolvedPoseShowsItsToolSeenFromTheSide();
    void theCameraOrbitsLikeATurntable();
    void theReachMapFollowsAnEditOfTheScene();
    void twoRobotsSideBySideShareOneCamera();

private:
    std::unique_ptr<MainWindow> mWindow;
    QImage grab();
    bool solveTheGraspOnTheUr5();  // the robot panel's first robot, 20 poses solved and drawn
};

void TestRender::init()
{
    mWindow = std::make_unique<MainWindow>();
    mWindow->resize(1200, 800);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    QVERIFY2(mWindow->openFile(QStringLiteral(NSS_DEMOS "/grasp.nssproj"), true), qPrintable(mWindow->lastError()));
    QCoreApplication::processEvents();
    if (!mWindow->sceneView()->isValid() || !mWindow->sceneView()->context()) {
        // CI sets NSS_REQUIRE_GL: there a missing context is a failure, not a skip.
        if (qEnvironmentVariableIsSet("NSS_REQUIRE_GL")) QFAIL("no OpenGL context although NSS_REQUIRE_GL is set");
        QSKIP("no OpenGL context (run under Xvfb: xvfb-run -a)");
    }
}

void TestRender::cleanup() { mWindow.reset(); }

QImage TestRender::grab()
{
    QImage img = mWindow->sceneView()->grabFramebuffer();
    return img.convertToFormat(QImage::Format_RGB32);
}

bool TestRender::solveTheGraspOnTheUr5()
{
    grab();
    if (!mWindow->robotPanel()->chooseRobot(1)) return false;
    QSignalSpy solved(&mWindow->robotPreview(), &RobotPreview::solved);
    mWindow->robotPanel()->solve();
    if (!solved.wait(60000)) return false;
    grab();
    return true;
}

namespace {

// Share of pixels in a window around p (logical coordinates) that differ between two images.
double changedShare(const QImage& a, const QImage& b, QPointF p, double ratio, int radius)
{
    int changed = 0, total = 0;
    const int cx = int(p.x() * ratio), cy = int(p.y() * ratio);
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x) {
            if (x < 0 || y < 0 || x >= a.width() || y >= a.height()) continue;
            ++total;
            const QRgb u = a.pixel(x, y), v = b.pixel(x, y);
            changed += std::abs(qRed(u) - qRed(v)) + std::abs(qGreen(u) - qGreen(v)) + std::abs(qBlue(u) - qBlue(v)) > 30;
        }
    return total ? double(changed) / total : 0;
}

} // namespace

void TestRender::rendersTheSceneAndTheManifoldWhereItProjects()
{
    SceneView* view = mWindow->sceneView();
    const QImage with = grab();
    QVERIFY(!with.isNull());
    // Something besides the background in the middle of the view.
    const QRgb background = with.pixel(2, 2);
    int drawn = 0;
    for (int y = with.height() / 3; y < 2 * with.height() / 3; y += 3)
        for (int x = with.width() / 3; x < 2 * with.width() / 3; x += 3) drawn += with.pixel(x, y) != background;
    QVERIFY2(drawn > 50, qPrintable(QString::number(drawn)));

    // The manifold (the grasp's cylinder about the cup) drawn where SceneView::project puts it: hiding
    // the overlay changes pixels there, and not in the view's corner. The opaque meshes that may stand
    // in front of it are hidden for both pictures.
    const auto& manifold = mWindow->sceneBuilder().manifoldPoints();
    QVERIFY(manifold.size() > 100);
    SceneBuilder& scene = mWindow->sceneBuilder();
    scene.setLayerVisible(SceneBuilder::Layer::Bodies, false);
    scene.setLayerVisible(SceneBuilder::Layer::Floor, false);
    scene.setLayerVisible(SceneBuilder::Layer::Trails, false);
    view->update();
    const QImage onlyOverlay = grab();
    for (auto l : {SceneBuilder::Layer::Nullspace, SceneBuilder::Layer::Samples, SceneBuilder::Layer::Handles}) scene.setLayerVisible(l, false);
    view->update();
    const QImage without = grab();
    for (auto l : {SceneBuilder::Layer::Nullspace, SceneBuilder::Layer::Samples, SceneBuilder::Layer::Handles}) scene.setLayerVisible(l, true);
    scene.setLayerVisible(SceneBuilder::Layer::Bodies, true);
    scene.setLayerVisible(SceneBuilder::Layer::Floor, true);
    scene.setLayerVisible(SceneBuilder::Layer::Trails, true);
    int near = 0, checked = 0;
    for (size_t i = 0; i < manifold.size(); i += 17) {
        auto p = view->project(manifold[i]);
        QVERIFY(p);
        if (p->x() < 5 || p->y() < 5 || p->x() > view->width() - 5 || p->y() > view->height() - 5) continue;
        ++checked;
        near += changedShare(onlyOverlay, without, *p, view->devicePixelRatioF(), 2) > 0;
    }
    QVERIFY(checked > 10);
    QVERIFY2(near > 0.9 * checked, qPrintable(QStringLiteral("%1 of %2").arg(near).arg(checked)));
    QCOMPARE(changedShare(onlyOverlay, without, QPointF(6, 6), view->devicePixelRatioF(), 4), 0.0);
}

void TestRender::pickingSelectsTheBodyUnderTheCursor()
{
    SceneView* view = mWindow->sceneView();
    grab();
    const auto& doc = mWindow->document();
    const Recording& rec = *doc.takes().front().recording;
    const BodyTrack* cup = rec.body("Cup");
    QVERIFY(cup && cup->valid(doc.currentRow()));
    // The cup mesh's middle: 5 cm up its axis from the tracked origin at its base.
    const Pose at = cup->pose(doc.currentRow());
    auto p = view->project(at * Vec3(0, 0.05, 0));
    QVERIFY(p);
    QSignalSpy picked(view, &SceneView::picked);
    QTest::mouseClick(view, Qt::LeftButton, {}, p->toPoint());
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.first().first().toString(), QStringLiteral("body:Cup"));
    QCOMPARE(view->pick(QPointF(3, 3)), QString());
}

void TestRender::markersPickedInTheViewAreSelectedForARigidBody()
{
    QTemporaryDir dir;
    // A C3D take of four markers standing still, well apart (millimetres, Z up).
    nss::test::C3dSpec s;
    s.labels = {"Cup:1", "Cup:2", "Cup:3", "Cup:4"};
    const Vec3 at[4] = {Vec3(0, 0, 100), Vec3(250, 0, 100), Vec3(0, 250, 100), Vec3(250, 250, 300)};
    for (int f = 0; f < 60; ++f) {
        std::vector<std::array<float, 4>> row;
        for (const Vec3& x : at) row.push_back({float(x.x()), float(x.y()), float(x.z()), 1.0f});
        s.data.push_back(row);
    }
    const QString take = dir.filePath(QStringLiteral("markers.c3d"));
    nss::test::saveC3d(take.toStdString(), s);
    mWindow->setSecondTakeChoice(MainWindow::SecondTake::Alone);
    QVERIFY2(mWindow->openFile(take, true), qPrintable(mWindow->lastError()));
    QCoreApplication::processEvents();
    grab();
    SceneView* view = mWindow->sceneView();
    const Recording& rec = *mWindow->document().takes().front().recording;
    QCOMPARE(rec.markers.size(), size_t(4));
    auto click = [&](int k, Qt::KeyboardModifiers modifiers) {
        const auto p = view->project(rec.markers[size_t(k)].position(mWindow->document().currentRow()));
        if (!p) return false;
        QTest::mouseClick(view, Qt::LeftButton, modifiers, p->toPoint());
        return true;
    };
    auto selected = [&] {
        QStringList m = mWindow->takesPanel()->selectedMarkers();
        m.sort();
        return m;
    };
    QAction* make = nullptr;
    for (QAction* a : mWindow->findChildren<QAction*>())
        if (a->text().contains(QStringLiteral("Rigid &Body from Markers"))) make = a;
    QVERIFY(make);
    QVERIFY(!make->isEnabled());
    // A click selects one marker, Shift+click adds the next; three make a body.
    QVERIFY(click(0, {}));
    QCOMPARE(selected(), QStringList({"Cup:1"}));
    QVERIFY(mWindow->statusMessage().contains(QStringLiteral("Cup:1")));
    QVERIFY(click(1, Qt::ShiftModifier));
    QVERIFY(!make->isEnabled());
    QVERIFY(click(3, Qt::ShiftModifier));
    QCOMPARE(selected(), QStringList({"Cup:1", "Cup:2", "Cup:4"}));
    QVERIFY(make->isEnabled());
    // Shift+click on a selected marker takes it out again; a plain click starts over.
    QVERIFY(click(1, Qt::ShiftModifier));
    QCOMPARE(selected(), QStringList({"Cup:1", "Cup:4"}));
    QVERIFY(!make->isEnabled());
    QVERIFY(click(2, {}));
    QCOMPARE(selected(), QStringList({"Cup:3"}));
}

void TestRender::resizingKeepsRenderingRight()
{
    SceneView* view = mWindow->sceneView();
    grab();
    mWindow->resize(900, 600);
    QCoreApplication::processEvents();
    QTest::qWait(50);
    const QImage img = grab();
    const double r = view->devicePixelRatioF();
    QCOMPARE(img.width(), int(std::lround(view->width() * r)));
    QCOMPARE(img.height(), int(std::lround(view->height() * r)));
    // The scene still fills the view (not a corner of it): content in every quadrant.
    const QRgb background = img.pixel(2, 2);
    for (int qy = 0; qy < 2; ++qy)
        for (int qx = 0; qx < 2; ++qx) {
            int drawn = 0;
            for (int y = qy * img.height() / 2; y < (qy + 1) * img.height() / 2; y += 4)
                for (int x = qx * img.width() / 2; x < (qx + 1) * img.width() / 2; x += 4) drawn += img.pixel(x, y) != background;
            QVERIFY2(drawn > 10, qPrintable(QStringLiteral("quadrant %1,%2").arg(qx).arg(qy)));
        }
    // The cup still projects onto itself after the resize.
    const auto& doc = mWindow->document();
    const Pose at = doc.takes().front().recording->body("Cup")->pose(doc.currentRow());
    auto p = view->project(at * Vec3(0, 0.05, 0));
    QVERIFY(p);
    QCOMPARE(view->pick(*p), QStringLiteral("body:Cup"));
}

void TestRender::draggingTheHandFollowsInsideTheNullspace()
{
    SceneView* view = mWindow->sceneView();
    RobotPreview& robot = mWindow->robotPreview();
    QVERIFY(solveTheGraspOnTheUr5());
    const Pose fixed = *mWindow->sceneBuilder().fixedFrameWorld();
    const Pose before = robot.handWorld();
    auto at = view->project(before.t);
    QVERIFY(at);
    // Ctrl+drag the hand 40 px to the right and 20 px up: it follows, staying in the grasp's nullspace.
    const QPoint from = at->toPoint();
    QTest::mousePress(view, Qt::LeftButton, Qt::ControlModifier, from);
    for (int k = 1; k <= 4; ++k) {
        QMouseEvent move(QEvent::MouseMove, from + QPoint(10 * k, -5 * k), Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
        QApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, Qt::ControlModifier, from + QPoint(40, -20));
    const RobotSolution& now = robot.solutions()[size_t(robot.current())];
    QVERIFY2(now.solved, qPrintable(now.reason));
    const Pose after = robot.handWorld();
    QVERIFY((after.t - before.t).norm() > 0.005);
    const PoseResidual r = mWindow->document().skill()->nullspace->residual(fixed.inverse() * after);
    QVERIFY(r.translation < 1e-3 && r.rotation < 1e-2);
}

void TestRender::draggingAHandleEditsItsConstraintInOneUndoStep()
{
    SceneView* view = mWindow->sceneView();
    grab();
    ProjectDocument& doc = mWindow->document();
    const auto& handles = mWindow->sceneBuilder().handles();
    QVERIFY2(handles.size() >= 5, qPrintable(QString("%1 handles for %2 constraints").arg(handles.size()).arg(doc.skill()->constraints.size())));  // the grasp: stand-off, height range, spin range
    // The height range's upper end: a line handle with a range.
    int k = -1;
    for (size_t i = 0; i < handles.size(); ++i)
        if (handles[i].shape == ConstraintHandle::Shape::Line && handles[i].end == ConstraintHandle::End::Max) k = int(i);
    QVERIFY(k >= 0);
    const ConstraintHandle h = handles[size_t(k)];
    const auto at = view->project(h.position), down = view->project(h.position - 0.02 * h.axis);
    QVERIFY(at && down);
    QCOMPARE(view->pick(*at), QString::fromStdString(SceneBuilder::handleNodeName(size_t(k))));
    // Hovering says what it is: the constraint, which end, its value.
    QHelpEvent hover(QEvent::ToolTip, at->toPoint(), view->mapToGlobal(at->toPoint()));
    QApplication::sendEvent(view, &hover);
    QVERIFY2(QToolTip::text().startsWith(QStringLiteral("Distance(Hand/derived:plane across the grasp axis, Cup/bottom), upper end: ")),
             qPrintable(QToolTip::text()));
    const Json camera = view->cameraJson();
    const int steps = doc.undoStack()->count();
    const auto before = doc.skill();
    // Drag it 2 cm down its line in four moves: the range's end follows, one undo step, the camera stays.
    QTest::mousePress(view, Qt::LeftButton, {}, at->toPoint());
    QPointF to;
    for (int m = 1; m <= 4; ++m) {
        to = *at + (*down - *at) * (m / 4.0);
        QMouseEvent move(QEvent::MouseMove, to, Qt::LeftButton, Qt::LeftButton, {});
        QApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, {}, to.toPoint());
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    // The constraint dragged is the one selected in the inspector.
    QCOMPARE(mWindow->constraintPanel()->view()->currentIndex().row(), int(h.constraint));
    const Constraint& edited = doc.skill()->constraints[h.constraint];
    const double expected = *draggedValue(h, view->ray(to));
    QVERIFY2(std::abs(edited.max - expected) < 1e-12, qPrintable(QString("%1 vs %2").arg(edited.max).arg(expected)));
    QVERIFY(std::abs(edited.max - (h.value - 0.02)) < 0.002);  // 2 cm down, to the pixel
    QCOMPARE(edited.min, before->constraints[h.constraint].min);
    QCOMPARE(view->cameraJson(), camera);
    // The handle is redrawn where it was dropped, and the grasps reach no higher.
    QVERIFY(std::abs((mWindow->sceneBuilder().handles()[size_t(k)].position - h.position).dot(h.axis) - (edited.max - h.value)) < 1e-9);
    // A second drag is a second undo step; undo takes both back.
    QTest::mousePress(view, Qt::LeftButton, {}, view->project(mWindow->sceneBuilder().handles()[size_t(k)].position)->toPoint());
    QMouseEvent move(QEvent::MouseMove, *at, Qt::LeftButton, Qt::LeftButton, {});
    QApplication::sendEvent(view, &move);
    QTest::mouseRelease(view, Qt::LeftButton, {}, at->toPoint());
    QCOMPARE(doc.undoStack()->count(), steps + 2);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.skill(), before);
}

void TestRender::draggingAnObstacleReSolvesTheGraspAroundIt()
{
    SceneView* view = mWindow->sceneView();
    RobotPanel* panel = mWindow->robotPanel();
    RobotPreview& robot = mWindow->robotPreview();
    QVERIFY(solveTheGraspOnTheUr5());
    QVERIFY(robot.solutions()[size_t(robot.current())].solved);
    panel->addObstacle();
    QCOMPARE(robot.obstacles().size(), size_t(1));
    grab();
    const Eigen::VectorXd q0 = robot.currentJoints();
    const Pose box = robot.obstacles()[0].pose;
    // Where to drag it: towards a link of the arm as it stands now (the upper arm and beyond), at the
    // box's height, to 8 mm past where it would first touch the arm had the arm not moved.
    const std::vector<Pose> links = linkPoses(*robot.chain(), q0);
    auto collidesAt = [&](const Pose& world, const Eigen::VectorXd& q) {
        SceneObject o = robot.obstacles()[0];
        o.pose = robot.basePose().inverse() * world;
        CollisionWorld w(*robot.chain(), {o});
        auto hit = w.firstCollision(q);
        return hit && (hit->first == o.name || hit->second == o.name);
    };
    std::optional<Pose> target;
    for (size_t l = 2; l < links.size() && !target; ++l) {
        const Vec3 p = robot.rootPose() * links[l].t;
        const Vec3 towards = Vec3(p.x(), box.t.y(), p.z()) - box.t;
        for (double s = 0; s < towards.norm() && !target; s += 0.001) {
            Pose t = box;
            t.t += towards.normalized() * s;
            if (collidesAt(t, q0)) {
                t.t += towards.normalized() * 0.008;
                target = t;
            }
        }
    }
    QVERIFY2(target, "no link of the arm at the obstacle's height");
    const auto from = view->project(box.t), to = view->project(target->t);
    QVERIFY(from && to);
    QCOMPARE(view->pick(*from), QStringLiteral("obstacle:0"));
    // Dragged in small steps, as a hand drags: each re-solves from the pose before.
    QTest::mousePress(view, Qt::LeftButton, {}, from->toPoint());
    const int steps = std::max(2, int((target->t - box.t).norm() / 0.002));
    for (int k = 1; k <= steps; ++k) {
        QMouseEvent move(QEvent::MouseMove, *from + (*to - *from) * (double(k) / steps), Qt::LeftButton, Qt::LeftButton, {});
        QApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, {}, to->toPoint());
    // The obstacle is where it was dropped (over the floor plane), in the way of the old pose...
    const Pose moved = robot.obstacles()[0].pose;
    QVERIFY2((moved.t - target->t).norm() < 0.005, qPrintable(QString::number((moved.t - target->t).norm())));
    QVERIFY(collidesAt(moved, q0));
    // ...and the grasp has re-solved around it, still inside the skill's nullspace.
    const RobotSolution& now = robot.solutions()[size_t(robot.current())];
    QVERIFY2(now.solved, qPrintable(now.reason));
    QVERIFY(!collidesAt(moved, now.q));
    QVERIFY((now.q - q0).norm() > 1e-3);
    const Pose fixed = *mWindow->sceneBuilder().fixedFrameWorld();
    const PoseResidual r = mWindow->document().skill()->nullspace->residual(fixed.inverse() * robot.handWorld());
    QVERIFY(r.translation < 1e-3 && r.rotation < 1e-2);
    panel->clearObstacles();
    QVERIFY(robot.obstacles().empty());
}


void TestRender::aLoadedRobotIsDrawnAndItsMissingMeshIsReported()
{
    // The upstream-style fixture: meshes by every route but the camera's, whose package is not installed.
    const QString upstream = QStringLiteral(NSS_TEST_DATA "/urdf/upstream");
    qputenv("ROS_PACKAGE_PATH", (upstream + QStringLiteral("/ros_path")).toUtf8());
    qputenv("AMENT_PREFIX_PATH", (upstream + QStringLiteral("/ament_prefix")).toUtf8());
    SceneBuilder& scene = mWindow->sceneBuilder();
    const bool loaded = mWindow->robotPanel()->loadUrdf(upstream + QStringLiteral("/ws/src/nss_arm_description/urdf/arm.urdf"), "tool",
                                                         {(upstream + QStringLiteral("/extra_path")).toStdString()});
    qunsetenv("ROS_PACKAGE_PATH");
    qunsetenv("AMENT_PREFIX_PATH");
    QVERIFY2(loaded, qPrintable(mWindow->robotPanel()->status()));
    QCOMPARE(int(scene.robotDrawing().sourceOf("upper_arm")), int(RobotDrawing::Source::Visual));
    QCOMPARE(int(scene.robotDrawing().sourceOf("forearm")), int(RobotDrawing::Source::Visual));
    QCOMPARE(int(scene.robotDrawing().sourceOf("hand")), int(RobotDrawing::Source::Visual));
    QCOMPARE(int(scene.robotDrawing().sourceOf("camera")), int(RobotDrawing::Source::Collision));
    // The missing mesh is named in the robot panel and the status bar.
    const QString uri = QStringLiteral("package://nss_camera_description/meshes/camera.dae");
    QVERIFY2(mWindow->robotPanel()->warningsText().contains(uri), qPrintable(mWindow->robotPanel()->warningsText()));
    QVERIFY2(mWindow->statusMessage().contains(uri), qPrintable(mWindow->statusMessage()));
    // Drawn: the robot (about 60 cm tall, placed beside the cup and framed with it) covers a robot-sized
    // share of the picture; the base's Collada material is blue, the upper arm the URDF's orange.
    QCoreApplication::processEvents();
    scene.setLayerVisible(SceneBuilder::Layer::Robot, false);
    mWindow->sceneView()->update();
    const QImage without = grab();
    scene.setLayerVisible(SceneBuilder::Layer::Robot, true);
    mWindow->sceneView()->update();
    const QImage with = grab();
    QCOMPARE(with.size(), without.size());
    int changed = 0, blue = 0, orange = 0;
    for (int y = 0; y < with.height(); ++y)
        for (int x = 0; x < with.width(); ++x) {
            const QRgb u = with.pixel(x, y), v = without.pixel(x, y);
            if (std::abs(qRed(u) - qRed(v)) + std::abs(qGreen(u) - qGreen(v)) + std::abs(qBlue(u) - qBlue(v)) <= 30) continue;
            ++changed;
            blue += qBlue(u) > 2 * qRed(u) && qBlue(u) > 80;
            orange += qRed(u) > 2 * qBlue(u) && qRed(u) > 120 && qGreen(u) > 40 && qGreen(u) < qRed(u);
        }
    const double share = double(changed) / (with.width() * with.height());
    QVERIFY2(share > 0.02, qPrintable(QStringLiteral("the robot covers %1 of the picture").arg(share)));
    QVERIFY2(blue > 200, qPrintable(QStringLiteral("%1 blue pixels").arg(blue)));
    QVERIFY2(orange > 200, qPrintable(QStringLiteral("%1 orange pixels").arg(orange)));
}


void TestRender::docksNeverOverlapAndTheConstraintValuesAreInView()
{
    MainWindow& w = *mWindow;
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
        if (d->objectName() == QLatin1String("ConstraintsDock")) d->raise();
    for (const QSize size : {QSize(1024, 700), QSize(1600, 1000)}) {
        w.resize(size);
        QTest::qWait(200);
        QVERIFY2(w.width() <= size.width() && w.height() <= size.height(),
                 qPrintable(QStringLiteral("the window cannot be made %1x%2: it is %3x%4")
                                .arg(size.width()).arg(size.height()).arg(w.width()).arg(w.height())));
        std::vector<std::pair<QString, QRect>> docks;
        for (QDockWidget* d : w.findChildren<QDockWidget*>())
            if (d->isVisible() && !d->visibleRegion().isEmpty()) docks.push_back({d->objectName(), QRect(d->mapTo(&w, QPoint(0, 0)), d->size())});
        QVERIFY(docks.size() >= 3);
        for (size_t i = 0; i < docks.size(); ++i)
            for (size_t j = i + 1; j < docks.size(); ++j) {
                const QRect overlap = docks[i].second.intersected(docks[j].second);
                QVERIFY2(overlap.isEmpty(), qPrintable(QStringLiteral("%1 x %2: %3 and %4 overlap")
                                                           .arg(size.width()).arg(size.height()).arg(docks[i].first, docks[j].first)));
            }
        // The constraint table's Min and Max are in view without scrolling.
        QTableView* table = w.constraintPanel()->view();
        QVERIFY(table->model()->rowCount() > 0);
        const QHeaderView* header = table->horizontalHeader();
        for (int column : {int(ConstraintTableModel::Minimum), int(ConstraintTableModel::Maximum)}) {
            const int right = header->sectionViewportPosition(column) + header->sectionSize(column);
            QVERIFY2(header->sectionViewportPosition(column) >= 0 && right <= table->viewport()->width(),
                     qPrintable(QStringLiteral("%1 x %2: column %3 ends at %4 of %5").arg(size.width()).arg(size.height())
                                    .arg(column).arg(right).arg(table->viewport()->width())));
        }
    }
}

void TestRender::labelsAreDrawnOverEverything()
{
    // A label behind a surface still reads: no depth test, drawn in a bin after the scene, outlined.
    osg::ref_ptr<osg::Drawable> l = shapes::label("Cup", {1, 1, 1, 1});
    const osg::StateSet* ss = l->getStateSet();
    QVERIFY(ss);
    QVERIFY(!(ss->getMode(GL_DEPTH_TEST) & osg::StateAttribute::ON));
    QCOMPARE(ss->getBinNumber(), 1000);
    QCOMPARE(static_cast<osgText::Text*>(l.get())->getBackdropType(), osgText::Text::OUTLINE);
}

void TestRender::eachLayerHidesFromTheViewMenu()
{
    // View ▸ Show has one entry per layer; each one drawn in the demo project changes pixels when
    // unchecked, hides its group, is remembered, and comes back when checked again.
    MainWindow& w = *mWindow;
    QMenu* show = nullptr;
    for (QAction* a : w.menuBar()->actions())
        for (QAction* b : a->menu() ? a->menu()->actions() : QList<QAction*>())
            if (b->menu() && b->text().remove('&') == QStringLiteral("Show")) show = b->menu();
    QVERIFY(show);
    QCOMPARE(show->actions().size(), int(SceneBuilder::Layer::Count));
    auto* view = w.sceneView();
    view->update();
    const QImage all = grab();
    auto differing = [&](const QImage& a, const QImage& b) {
        int n = 0;
        for (int y = 0; y < a.height(); y += 2)
            for (int x = 0; x < a.width(); x += 2) n += a.pixel(x, y) != b.pixel(x, y);
        return n;
    };
    const QStringList drawn = {"Floor", "Trails", "Bodies and Objects", "Labels", "Nullspace", "Demonstrated and Sampled Poses",
                               "Constraint Handles"};  // the demo project has no robot
    for (int k = 0; k < show->actions().size(); ++k) {
        QAction* a = show->actions()[k];
        const QString name = a->text().remove('&');
        QVERIFY(a->isChecked());
        a->setChecked(false);
        QVERIFY(!w.sceneBuilder().layerVisible(SceneBuilder::Layer(k)));
        QVERIFY(!QSettings().value("view/show/" + QString::fromStdString(w.sceneBuilder().layer(SceneBuilder::Layer(k))->getName()).section(':', 1)).toBool());
        view->update();
        const int changed = differing(all, grab());
        if (drawn.contains(name)) QVERIFY2(changed > 3, qPrintable(name + ": " + QString::number(changed)));
        a->setChecked(true);
        QVERIFY(w.sceneBuilder().layerVisible(SceneBuilder::Layer(k)));
    }
    view->update();
    QCOMPARE(differing(all, grab()), 0);
}

void TestRender::aLegendSaysWhatTheResidualColoursMean()
{
    MainWindow& w = *mWindow;  // the demo project: a skill over its take
    ResidualLegend* legend = w.residualLegend();
    QVERIFY(legend->isVisible());
    QVERIFY2(legend->text().contains(QStringLiteral("green on the nullspace, red at 8 mm / 5°")), qPrintable(legend->text()));
    // In the view's lower left corner, and it follows the thresholds.
    const QRect inView(legend->mapTo(w.sceneView(), QPoint(0, 0)), legend->size());
    QVERIFY(w.sceneView()->rect().contains(inView));
    Thresholds t = w.document().thresholds();
    t.translationMm = 12;
    w.document().setThresholds(t);
    QVERIFY2(legend->text().contains(QStringLiteral("12 mm")), qPrintable(legend->text()));
    // Its gradient is drawn: green at the left end, red at the right.
    const QImage img = legend->grab().toImage();
    const double dpr = img.devicePixelRatio();  // 2 on the HiDPI run
    auto at = [&](int x, int y) { return img.pixelColor(int(x * dpr), int(y * dpr)); };
    const QColor left = at(12, 13), right = at(legend->width() - 12, 13);
    QVERIFY2(left.green() > 150 && left.red() < 100, qPrintable(left.name()));
    QVERIFY2(right.red() > 200 && right.green() < 100, qPrintable(right.name()));
    // No skill, no legend.
    w.document().clear();
    QVERIFY(!legend->isVisible());
}

namespace {

// Share of the pixels within `radius` of p (logical coordinates) whose hue is the colour's: the same
// direction in RGB to 0.995, whatever the shading's brightness.
double colourShare(const QImage& img, QPointF p, double ratio, int radius, const osg::Vec4& colour)
{
    const Vec3 want = Vec3(colour.r(), colour.g(), colour.b()).normalized();
    int match = 0, total = 0;
    const int cx = int(p.x() * ratio), cy = int(p.y() * ratio);
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x) {
            if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) continue;
            ++total;
            const QRgb u = img.pixel(x, y);
            const Vec3 c(qRed(u), qGreen(u), qBlue(u));
            match += c.norm() > 40 && c.normalized().dot(want) > 0.995;
        }
    return total ? double(match) / total : 0;
}

} // namespace

void TestRender::aTaskStepDrawsItsObjects()
{
    MainWindow& w = *mWindow;
    RobotPreview& preview = w.robotPreview();
    QSignalSpy solved(&preview, &RobotPreview::solved);
    QVERIFY2(w.robotPanel()->openTask(QStringLiteral(NSS_TASKS "/tea/tea.ur5.json")), qPrintable(w.robotPanel()->status()));
    QVERIFY(solved.wait(60000));
    const TaskSequence& tea = *preview.task();
    QVERIFY(tea.objects);
    SceneView* view = w.sceneView();
    const double ratio = view->devicePixelRatioF();
    // "pour the tea": the cup where the step stands it, the bottle in the hand.
    w.robotPanel()->slider()->setValue(2);
    const TaskStep& pour = tea.steps[2];
    QCOMPARE(pour.fixedBody, std::string("Cup"));
    QCOMPARE(pour.constrainedBody, std::string("Bottle"));
    auto middle = [&](const std::string& body, const Pose& bodyPose) {
        return bodyPose * tea.objects->objectForBody(body)->geometry("axis")->point;
    };
    const Pose cupPose = preview.basePose() * pour.fixedPose * pour.fixedOffset.inverse();
    const Pose bottlePose = preview.basePose() * forwardKinematics(*preview.chain(), preview.currentJoints()) * pour.held *
                            pour.constrainedOffset.inverse();
    // Looking at the cup from nearby, so that it fills a good part of the picture.
    view->lookAt(middle("Cup", cupPose) + Vec3(0.5, 0.4, 0.5), middle("Cup", cupPose));
    const QImage img = grab();
    if (qEnvironmentVariableIsSet("NSS_SAVE_SHOT")) img.save(qEnvironmentVariable("NSS_SAVE_SHOT"));
    const auto cup = view->project(middle("Cup", cupPose));
    const auto bottle = view->project(middle("Bottle", bottlePose));
    QVERIFY(cup && bottle);
    const double cupShare = colourShare(img, *cup, ratio, 6, SceneBuilder::taskObjectColour(*tea.objects, "Cup"));
    const double bottleShare = colourShare(img, *bottle, ratio, 4, SceneBuilder::taskObjectColour(*tea.objects, "Bottle"));
    QVERIFY2(cupShare > 0.3, qPrintable(QStringLiteral("cup colour in %1 of the pixels at the cup").arg(cupShare)));
    QVERIFY2(bottleShare > 0.3, qPrintable(QStringLiteral("bottle colour in %1 of the pixels at the bottle").arg(bottleShare)));
    // The hand is the robot's: the demonstrator's hand is never drawn. Grasping, only the cup is.
    w.robotPanel()->slider()->setValue(1);
    QCOMPARE(tea.steps[1].constrainedBody, std::string("Hand"));
    QCOMPARE(w.sceneBuilder().countNamed("step:held-object:"), 0);
    QCOMPARE(w.sceneBuilder().countNamed("step:fixed-object:cup"), 1);
}

void TestRender::aSolvedPoseShowsItsToolSeenFromTheSide()
{
    MainWindow& w = *mWindow;
    QVERIFY(solveTheGraspOnTheUr5());
    SceneView* view = w.sceneView();
    const double ratio = view->devicePixelRatioF();
    const auto cup = w.sceneBuilder().fixedFrameWorld();
    QVERIFY(cup);
    // Placed, the camera looks at the hand and the cup from across the robot's approach: both in the
    // picture, not behind each other.
    const Pose hand = w.robotPreview().handWorld();
    const auto cupAt = view->project(cup->t), handAt = view->project(hand.t);
    QVERIFY(cupAt && handAt);
    const QRectF inside = QRectF(view->rect()).adjusted(20, 20, -20, -20);
    QVERIFY2(inside.contains(*cupAt) && inside.contains(*handAt),
             qPrintable(QStringLiteral("cup at %1,%2 and hand at %3,%4 in %5x%6").arg(cupAt->x()).arg(cupAt->y())
                            .arg(handAt->x()).arg(handAt->y()).arg(view->width()).arg(view->height())));
    Vec3 eye, centre, up;
    view->camera(eye, centre, up);
    const Vec3 sight = (centre - eye).normalized(), across = (w.robotPreview().basePose().t - cup->t).normalized();
    QVERIFY2(std::abs(sight.dot(across)) < 0.7, qPrintable(QString::number(sight.dot(across))));  // not along the arm
    // The tool: its frame and a gripper outline at the hand, in the tool's colour.
    const QImage img = grab();
    if (qEnvironmentVariableIsSet("NSS_SAVE_SHOT")) img.save(qEnvironmentVariable("NSS_SAVE_SHOT"));
    QCOMPARE(w.sceneBuilder().countNamed("tool"), 1);
    const auto finger = view->project(hand * Vec3(0.045, 0, 0.06));
    QVERIFY(finger);
    double best = 0;
    for (const Vec3& p : {Vec3(0.045, 0, 0.06), Vec3(-0.045, 0, 0.06), Vec3(0, 0, 0)})
        if (auto at = view->project(hand * p)) best = std::max(best, colourShare(img, *at, ratio, 3, osg::Vec4(0.45f, 0.95f, 1.f, 1.f)));
    QVERIFY2(best > 0.05, qPrintable(QStringLiteral("gripper colour in %1 of the pixels at its fingers").arg(best)));
    // Home frames everything loaded: the robot's base and the cup in view.
    QAction* home = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
        if (a->shortcut() == QKeySequence(Qt::Key_Home)) home = a;
    QVERIFY(home);
    home->trigger();
    const auto baseAt = view->project(w.robotPreview().basePose().t), cupNow = view->project(cup->t);
    QVERIFY(baseAt && cupNow);
    QVERIFY2(inside.contains(*baseAt) && inside.contains(*cupNow),
             qPrintable(QStringLiteral("base at %1,%2 and cup at %3,%4").arg(baseAt->x()).arg(baseAt->y()).arg(cupNow->x()).arg(cupNow->y())));
}

void TestRender::theCameraOrbitsLikeATurntable()
{
    SceneView* view = mWindow->sceneView();
    // However far the operator turns, the horizon stays level: the camera's sideways axis is horizontal
    // and its up points above the horizon.
    for (int k = 0; k < 40; ++k) view->orbit(0.05 * (k % 7) - 0.1, 0.03 * (k % 5) - 0.05);
    Vec3 eye, centre, up;
    view->camera(eye, centre, up);
    const Vec3 side = (centre - eye).normalized().cross(up).normalized();
    QVERIFY2(std::abs(side.y()) < 1e-6, qPrintable(QString::number(side.y())));
    QVERIFY(up.y() > 0);
    // A camera saved tilted comes back level.
    Json tilted = view->cameraJson();
    tilted["up"] = Json::array({0.3, 0.9, 0.1});
    view->setCameraJson(tilted);
    view->camera(eye, centre, up);
    QVERIFY(std::abs((centre - eye).normalized().cross(up).normalized().y()) < 1e-6);
}

void TestRender::theReachMapFollowsAnEditOfTheScene()
{
    MainWindow& w = *mWindow;
    w.setReachShown(true);
    QVERIFY(w.robotPanel()->chooseRobot(1));  // the UR5 beside the cup
    ReachMapper& mapper = w.reachMapper();
    QTRY_VERIFY_WITH_TIMEOUT(mapper.isFinished(), 60000);
    QCOMPARE(long(mapper.map()->points.size()), 2000L);
    QVERIFY(w.reachLegend()->isVisible());
    QVERIFY2(w.robotPanel()->reachText().startsWith(QStringLiteral("Reach: ")), qPrintable(w.robotPanel()->reachText()));
    const double before = mapper.map()->share();
    QVERIFY2(before > 0.9, qPrintable(QString::number(before)));
    const Pose cup = *w.sceneBuilder().fixedFrameWorld();
    SceneView* view = w.sceneView();
    const double ratio = view->devicePixelRatioF();
    const auto at = view->project(cup.t + Vec3(0, 0.05, 0));
    QVERIFY(at);
    // The nullspace alone in view: the hand, the cup, the arm and the sampled frames would hide it.
    using Layer = SceneBuilder::Layer;
    for (Layer l : {Layer::Bodies, Layer::Labels, Layer::Samples, Layer::Handles, Layer::Robot}) w.sceneBuilder().setLayerVisible(l, false);
    grab();
    const QImage open = grab();
    if (qEnvironmentVariableIsSet("NSS_KEEP_SHOTS")) open.save(QStringLiteral("/tmp/reach_open.png"));
    const double greenBefore = colourShare(open, *at, ratio, 60, reachColour(Reach::Reached));
    QVERIFY2(greenBefore > 0.02, qPrintable(QString::number(greenBefore)));
    QCOMPARE(colourShare(open, *at, ratio, 60, reachColour(Reach::Collision)), 0.0);
    // A thin wall through the cup's axis, across the robot's approach: the grasps on its far side and
    // through it collide; the map is judged again by itself and the surface turns red there.
    RobotPreview& robot = w.robotPreview();
    Vec3 d = cup.t - robot.basePose().t;
    d.y() = 0;
    d.normalize();
    const Vec3 up = Vec3::UnitY(), side = d.cross(up);
    SceneObject wall;
    wall.name = "wall";
    wall.shape.kind = LinkShape::Box;
    wall.shape.size = Vec3(0.005, 0.3, 0.3);
    Mat3 R;
    R << side, up, d;
    wall.pose = Pose{R, cup.t + 0.05 * up};
    robot.addObstacle(wall);
    QTRY_VERIFY_WITH_TIMEOUT(mapper.isFinished() && mapper.map()->count(Reach::Collision) > 0, 60000);
    const double after = mapper.map()->share();
    QVERIFY2(after < before - 0.2, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
    QVERIFY(std::count_if(w.sceneBuilder().reachColours().begin(), w.sceneBuilder().reachColours().end(),
                          [](const osg::Vec4& c) { return c == reachColour(Reach::Collision); }) > 0);
    QVERIFY(w.reachLegend()->text().contains(QStringLiteral("collision")));
    QCoreApplication::processEvents();
    grab();
    const QImage walled = grab();
    if (qEnvironmentVariableIsSet("NSS_KEEP_SHOTS")) walled.save(QStringLiteral("/tmp/reach_walled.png"));
    const double redAfter = colourShare(walled, *at, ratio, 60, reachColour(Reach::Collision));
    QVERIFY2(redAfter > 0.01, qPrintable(QString::number(redAfter)));
    // Turned off in the View menu, the surface is plain again.
    w.setReachShown(false);
    QVERIFY(!mapper.map());
    QVERIFY(w.sceneBuilder().reachColours().empty());
    QVERIFY(!w.reachLegend()->isVisible());
}

void TestRender::twoRobotsSideBySideShareOneCamera()
{
    MainWindow& w = *mWindow;
    w.setReachShown(true);
    QVERIFY(w.robotPanel()->chooseRobot(1));  // the UR5
    RobotComparison* other = w.comparison();
    QVERIFY(!other->isVisible());
    QVERIFY2(w.compareWith(3), qPrintable(other->error()));  // the iCub's left arm and torso
    QVERIFY(other->isVisible() && other->isActive());
    QCOMPARE(other->robot().preset().id, QStringLiteral("icub-left-arm-torso"));
    QTRY_VERIFY_WITH_TIMEOUT(w.reachMapper().isFinished() && other->mapper().isFinished(), 60000);
    // Each view draws its robot, with its own map and share, and says which.
    QVERIFY(w.sceneBuilder().robotShapeCount() > 3);
    QVERIFY(other->scene().robotShapeCount() > 3);
    QVERIFY(other->scene().reachMap() == other->mapper().map().get());
    QVERIFY(!other->scene().reachColours().empty());
    QVERIFY2(other->caption().contains(QStringLiteral("iCub")), qPrintable(other->caption()));
    QVERIFY(other->legend()->isVisible());
    // The second robot stands at a pose of the skill it reaches: its hand in the nullspace where the cup is.
    QCOMPARE(other->robot().current(), 0);
    const Pose cup = *w.sceneBuilder().fixedFrameWorld();
    const PoseResidual onSet = w.document().skill()->nullspace->residual(cup.inverse() * other->robot().handWorld());
    QVERIFY2(onSet.translation < 1e-4 && onSet.rotation < 1e-4, qPrintable(QStringLiteral("%1 m, %2 rad").arg(onSet.translation).arg(onSet.rotation)));
    // One camera: turning the first view turns the second.
    w.sceneView()->orbit(0.2, 0.05);
    QTRY_VERIFY_WITH_TIMEOUT(other->view()->cameraJson() == w.sceneView()->cameraJson(), 5000);
    other->view()->orbit(-0.1, 0);
    QTRY_VERIFY_WITH_TIMEOUT(other->view()->cameraJson() == w.sceneView()->cameraJson(), 5000);
    // Both robots are in their pictures: hiding the robot layer changes each view.
    QCoreApplication::processEvents();
    auto grabOf = [](SceneView* v) { return v->grabFramebuffer().convertToFormat(QImage::Format_RGB32); };
    grabOf(w.sceneView());
    grabOf(other->view());
    const QImage firstWith = grabOf(w.sceneView()), secondWith = grabOf(other->view());
    if (qEnvironmentVariableIsSet("NSS_KEEP_SHOTS")) {
        w.grab().save(QStringLiteral("/tmp/side_by_side.png"));
        secondWith.save(QStringLiteral("/tmp/second.png"));
    }
    w.sceneBuilder().setLayerVisible(SceneBuilder::Layer::Robot, false);
    other->scene().setLayerVisible(SceneBuilder::Layer::Robot, false);
    const QImage firstWithout = grabOf(w.sceneView()), secondWithout = grabOf(other->view());
    auto changed = [](const QImage& a, const QImage& b) {
        const QPointF centre(a.width() / 2.0, a.height() / 2.0);
        return changedShare(a, b, centre, 1.0, std::min(a.width(), a.height()) / 2);
    };
    QVERIFY2(changed(firstWith, firstWithout) > 0.01, qPrintable(QString::number(changed(firstWith, firstWithout))));
    QVERIFY2(changed(secondWith, secondWithout) > 0.01, qPrintable(QString::number(changed(secondWith, secondWithout))));
    // The obstacles are the same for both robots.
    w.robotPreview().addObstacle(w.robotPreview().obstacleBeside(*w.sceneBuilder().fixedFrameWorld()));
    QCOMPARE(other->robot().obstacles().size(), size_t(1));
    QVERIFY((other->robot().obstacles()[0].pose.t - w.robotPreview().obstacles()[0].pose.t).norm() < 1e-12);
    // No comparison: the second view goes.
    QVERIFY(w.compareWith(0));
    QVERIFY(!other->isVisible());
}

NSS_GUI_TEST_MAIN(TestRender)
#include "test_render.moc"
