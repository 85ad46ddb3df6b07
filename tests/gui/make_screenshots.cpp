// Writes the README's screenshots of the editor on the demo project (a maintainer tool, not a test):
//   xvfb-run -a build/tests/make_screenshots docs/
// main-window.png: the grasp project as it opens; demonstrations.png: its demonstrations detected and
// listed as frame ranges; robot-preview.png: the grasp solved on the UR5;
// tea-task.png, tea-task-icub.png: the tea-making task on the UR5 and the iCub, at the pouring step.
#include "gui_test_main.h"

#include "document/fit_runner.h"
#include "robot/reach_mapper.h"
#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "viewport/scene_builder.h"
#include "window/main_window.h"

#include <QDockWidget>
#include <QScreen>
#include <QSlider>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
    QStandardPaths::setTestModeEnabled(true);
    nss::gui::setEditorAttributes();
    QApplication app(argc, argv);
    const QString out = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral(".");
    nss::gui::MainWindow w;
    w.resize(1440, 900);
    if (const char* size = std::getenv("NSS_SCREENSHOT_SIZE")) {  // e.g. 1024x700, to look at a small screen
        int width = 0, height = 0;
        if (std::sscanf(size, "%dx%d", &width, &height) == 2) w.resize(width, height);
    }
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return 1;
    if (!w.openFile(QStringLiteral(NSS_DEMOS "/grasp.nssproj"), true)) {
        std::fprintf(stderr, "%s\n", qPrintable(w.lastError()));
        return 1;
    }
    QTest::qWait(300);
    w.grab().save(out + QStringLiteral("/main-window.png"));
    // The demonstrations as frame ranges, detected (with their confidences) in the Demonstrations panel.
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
        if (d->objectName() == QLatin1String("DemonstrationsDock")) d->raise();
    w.document().setCurrentRow(w.document().currentRow());
    if (!w.detectDemonstrations()) return 1;
    w.fitRunner().wait();
    QTest::qWait(300);
    w.grab().save(out + QStringLiteral("/demonstrations.png"));
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
        if (d->objectName() == QLatin1String("RobotDock")) d->raise();
    w.robotPanel()->chooseRobot(1);
    QSignalSpy solved(&w.robotPreview(), &nss::gui::RobotPreview::solved);
    w.robotPanel()->solve();
    if (!solved.wait(60000)) return 1;
    w.robotPreview().setCurrent(3);
    // An obstacle between the arm and the cup, the pose re-solved around it.
    w.robotPanel()->addObstacle();
    const auto fixed = w.sceneBuilder().fixedFrameWorld();
    if (!fixed) return 1;
    w.robotPreview().moveObstacle(0, w.robotPreview().obstacles()[0].pose, w.document().skill()->nullspace.get(), *fixed);
    QTest::qWait(300);
    w.grab().save(out + QStringLiteral("/robot-preview.png"));
    // The reach map over the grasp, a thin wall through the cup's axis across the arm's approach: what the
    // arm reaches, and where the wall is in the way.
    {
        nss::Vec3 d = fixed->t - w.robotPreview().basePose().t;
        d.y() = 0;
        d.normalize();
        const nss::Vec3 up = nss::Vec3::UnitY(), side = d.cross(up);
        nss::SceneObject wall;
        wall.name = "wall";
        wall.shape.kind = nss::LinkShape::Box;
        wall.shape.size = nss::Vec3(0.005, 0.3, 0.3);
        nss::Mat3 R;
        R << side, up, d;
        wall.pose = nss::Pose{R, fixed->t + 0.05 * up};
        w.robotPanel()->clearObstacles();
        w.robotPreview().addObstacle(wall);
    }
    w.setReachShown(true);
    for (int k = 0; k < 600 && !w.reachMapper().isFinished(); ++k) QTest::qWait(100);
    QTest::qWait(300);
    w.grab().save(out + QStringLiteral("/reach-map.png"));
    QSignalSpy taskSolved(&w.robotPreview(), &nss::gui::RobotPreview::solved);
    if (!w.robotPanel()->openTask(QStringLiteral(NSS_TASKS "/tea/tea.ur5.json")) || !taskSolved.wait(60000)) return 1;
    w.robotPanel()->slider()->setValue(2);
    QTest::qWait(300);
    w.grab().save(out + QStringLiteral("/tea-task.png"));
    QSignalSpy icubSolved(&w.robotPreview(), &nss::gui::RobotPreview::solved);
    if (!w.robotPanel()->openTask(QStringLiteral(NSS_TASKS "/tea/tea.icub.json")) || !icubSolved.wait(60000)) return 1;
    w.robotPanel()->slider()->setValue(2);
    QTest::qWait(300);
    w.grab().save(out + QStringLiteral("/tea-task-icub.png"));
    return 0;
}
