// The main window's construction, the wiring of the document to the 3D view and the robot, the
// camera, and teardown. Its other parts: main_window_menus.cpp (menus and actions),
// main_window_files.cpp (files, recent files, autosave), main_window_docks.cpp (the central view,
// docks and layout, the status line), main_window_skill.cpp (fitting and detection).
#include "window/main_window.h"

#include "document/fit_runner.h"
#include "panels/constraint_panel.h"
#include "panels/takes_panel.h"
#include "robot/robot_preview.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"
#include "window/view_drag.h"
#include "window/wheel_guard.h"

#include <QAction>
#include <QLabel>
#include <QTableView>

namespace nss::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), mScene(std::make_unique<SceneBuilder>())
{
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/nullspace-studio.svg")));
    setAcceptDrops(true);
    guardTheWheel();  // before the panels exist, so that every spin box is polished under it
    mRunner = new FitRunner(this);
    buildCentralView();
    buildDocks();
    buildStatusLine();
    connectTakeLoader();
    connectScene();
    connectViewInput();
    connectFitting();
    startAutosave();
    buildMenus();
    restoreLayout();
    mScene->rebuildAll(mDoc);
    refreshTitle();
    mStatus->setText(tr("Open a Motive take (File ▸ Open, or drop it here) to begin"));
}

MainWindow::~MainWindow()
{
    mLoadCancelled = true;
    mLoader->waitForFinished();
    mRobot->cancel();
    mRobot->wait();
    mRunner->cancel();
    mRunner->wait();
    // The panels read the document, a member: they go first (QWidget deletes its children only after
    // the members are gone, and hiding them asks the table for its cells).
    qDeleteAll(findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
}

void MainWindow::connectScene()
{
    // Repaint on demand: the scene is rebuilt when the document says what changed.
    auto rebuildAll = [this] {
        mScene->rebuildAll(mDoc);
        mView->update();
    };
    auto rebuildFrame = [this] {
        mScene->rebuildFrame(mDoc);
        mView->update();
    };
    connect(&mDoc, &ProjectDocument::takesChanged, this, [this, rebuildAll] {
        rebuildAll();
        if (!mHomed) homeCamera();
    });
    connect(&mDoc, &ProjectDocument::objectsChanged, this, rebuildAll);
    connect(&mDoc, &ProjectDocument::currentRowChanged, this, rebuildFrame);
    auto rebuildData = [this, rebuildFrame] {
        mScene->rebuildData(mDoc);
        rebuildFrame();
    };
    connect(&mDoc, &ProjectDocument::skillChanged, this, rebuildData);
    // The robot preview follows an edit at once: the pose shown re-solved inside the new nullspace.
    connect(&mDoc, &ProjectDocument::skillChanged, this, [this] {
        auto skill = mDoc.skill();
        auto fixed = mScene->fixedFrameWorld();
        if (skill && skill->nullspace && fixed && mRobot->current() >= 0 && !mRobot->task() && !mRobot->isRunning())
            mRobot->resolveCurrent(*skill->nullspace, *fixed);
    });
    connect(&mDoc, &ProjectDocument::segmentsChanged, this, rebuildData);
    connect(&mDoc, &ProjectDocument::thresholdsChanged, this, rebuildFrame);
    connect(&mDoc, &ProjectDocument::thresholdsChanged, this, &MainWindow::refreshLegend);
    connect(&mDoc, &ProjectDocument::skillChanged, this, &MainWindow::refreshLegend);
    connect(&mDoc, &ProjectDocument::filePathChanged, this, &MainWindow::refreshTitle);
    connect(mDoc.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::refreshTitle);
    auto rebuildRobot = [this] {
        mScene->rebuildRobot();
        mView->update();
    };
    connect(mRobot, &RobotPreview::robotChanged, this, rebuildRobot);
    connect(mRobot, &RobotPreview::robotChanged, this, &MainWindow::reportRobotWarnings);  // after the rebuild drew it
    connect(mRobot, &RobotPreview::placementChanged, this, &MainWindow::homeCamera);
    connect(mRobot, &RobotPreview::placementChanged, this, rebuildRobot);
    connect(mRobot, &RobotPreview::currentChanged, this, rebuildRobot);
    connect(mRobot, &RobotPreview::obstaclesChanged, this, rebuildRobot);
}

void MainWindow::connectViewInput()
{
    // Dragging a handle, an obstacle, or with Ctrl the robot's hand (shared control).
    auto* drag = new ViewDrag(*mView, *mScene, mDoc, *mRobot, this);
    connect(mView, &SceneView::dragStarted, drag, &ViewDrag::start);
    connect(mView, &SceneView::dragMoved, drag, &ViewDrag::move);
    connect(mView, &SceneView::dragFinished, drag, &ViewDrag::finish);
    connect(drag, &ViewDrag::status, mStatus, &QLabel::setText);
    mView->setDescriber([drag](const QString& name) { return drag->describe(name); });
    connect(drag, &ViewDrag::constraintGrabbed, this, [this](int row) { mConstraintPanel->view()->selectRow(row); });
    connect(mView, &SceneView::picked, this, [this](const QString& name, Qt::KeyboardModifiers modifiers) {
        if (name.startsWith(QLatin1String("marker:"))) {
            // Markers picked here are selected in the Takes panel, ready to become a rigid body.
            const QStringList selected = mTakesPanel->selectMarker(name.mid(7), modifiers & Qt::ShiftModifier);
            mMakeMarkerBody->setEnabled(selected.size() >= 3);
            return mStatus->setText(tr("Marker %1: %n marker(s) selected (Shift+click adds one; three or more make a "
                                       "rigid body: Edit ▸ Make Rigid Body from Markers)", "", int(selected.size()))
                                        .arg(name.mid(7)));
        }
        const QString body = name.section(':', 1);
        mTakesPanel->selectBody(body);
        mStatus->setText(tr("Selected %1").arg(body));
    });
}

void MainWindow::homeCamera()
{
    // A task played on a robot: frame the robot and where its steps' objects stand.
    if (const TaskSequence* task = mRobot->task()) {
        const Pose base = mRobot->basePose();
        Vec3 centre = base.t;
        for (const auto& s : task->steps) centre += (base * s.fixedPose).t;
        centre /= double(task->steps.size() + 1);
        double radius = (base.t - centre).norm();
        for (const auto& s : task->steps) radius = std::max(radius, ((base * s.fixedPose).t - centre).norm());
        mView->homeOn(centre, radius + 0.4);
        mHomed = true;
        return;
    }
    if (mDoc.takes().empty()) return;
    // With a robot placed beside the fixed object: frame both.
    if (auto at = mScene->fixedFrameWorld(); at && mRobot->hasRobot()) {
        const Vec3 base = mRobot->basePose().t;
        mView->homeOn(0.5 * (at->t + base), 0.5 * (at->t - base).norm() + 0.35);
        mHomed = true;
        return;
    }
    // With a skill: frame its fixed object and the nullspace drawn around it.
    if (auto at = mScene->fixedFrameWorld()) {
        double radius = 0.15;
        for (const auto& p : mScene->manifoldPoints()) radius = std::max(radius, (p - at->t).norm());
        mView->homeOn(at->t, std::min(radius, 1.0) * 0.8);
        mHomed = true;
        return;
    }
    const Recording& rec = *mDoc.takes().front().recording;
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (const auto& b : rec.bodies)
        for (size_t i = 0; i < rec.frameCount(); i += std::max<size_t>(1, rec.frameCount() / 200))
            if (b.valid(i)) {
                lo = lo.cwiseMin(b.pose(i).t);
                hi = hi.cwiseMax(b.pose(i).t);
            }
    if (lo.x() > hi.x()) return;
    mView->homeOn(0.5 * (lo + hi), 0.5 * (hi - lo).norm());
    mHomed = true;
}

} // namespace nss::gui
