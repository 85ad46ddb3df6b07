// The 3D view renders for real (Xvfb + Mesa's software rasteriser): the scene, the fitted manifold
// where the projection says it is, picking, and resizing. Skips only where no GL context exists.
#include "gui_test_main.h"

#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"
#include "window/main_window.h"

#include <QImage>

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
    void resizingKeepsRenderingRight();
    void draggingTheHandFollowsInsideTheNullspace();

private:
    std::unique_ptr<MainWindow> mWindow;
    QImage grab();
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
    scene.setLayerVisible(SceneBuilder::Layer::FloorAndTrails, false);
    view->update();
    const QImage onlyOverlay = grab();
    scene.setOverlayVisible(false);
    view->update();
    const QImage without = grab();
    scene.setOverlayVisible(true);
    scene.setLayerVisible(SceneBuilder::Layer::Bodies, true);
    scene.setLayerVisible(SceneBuilder::Layer::FloorAndTrails, true);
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
    grab();
    RobotPanel* panel = mWindow->robotPanel();
    RobotPreview& robot = mWindow->robotPreview();
    QVERIFY(panel->chooseRobot(1));
    QSignalSpy solved(&robot, &RobotPreview::solved);
    panel->solve();
    QVERIFY(solved.wait(60000));
    grab();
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

NSS_GUI_TEST_MAIN(TestRender)
#include "test_render.moc"
