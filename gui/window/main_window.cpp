// The main window's construction, the wiring of the document to the 3D view and the robot, the
// camera, and teardown. Its other parts: main_window_menus.cpp (menus and actions),
// main_window_files.cpp (files, recent files, autosave), main_window_docks.cpp (the central view,
// docks and layout, the status line), main_window_skill.cpp (fitting and detection).
#include "window/main_window.h"

#include "document/fit_runner.h"
#include "panels/constraint_panel.h"
#include "panels/takes_panel.h"
#include "robot/robot_preview.h"

#include "nullspace_studio/kinematics/kinematics.h"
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
    connectReach();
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
    if (mPlacing) mPlacing->waitForFinished();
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
    connect(mRobot, &RobotPreview::robotChanged, this, rebuildAll);  // a task hides the take, and back
    connect(mRobot, &RobotPreview::robotChanged, this, rebuildRobot);
    connect(mRobot, &RobotPreview::robotChanged, this, &MainWindow::reportRobotWarnings);  // after the rebuild drew it
    // A robot placed: the camera starts at the hand and the object, from across the robot's approach.
    connect(mRobot, &RobotPreview::placementChanged, this, [this] { mRobot->task() ? homeCamera() : lookAtHandAndObject(); });
    // The first poses solved: the camera follows the hand to them, unless the operator has moved it since.
    connect(mRobot, &RobotPreview::solved, this, [this] {
        if (!mRobot->task() && mView->cameraJson() == mAutoCamera) lookAtHandAndObject();
    });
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

namespace {

// A point cloud's box, grown point by point.
struct Bounds
{
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    void add(const Vec3& p)
    {
        if (!p.allFinite()) return;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    bool empty() const { return lo.x() > hi.x(); }
    Vec3 centre() const { return 0.5 * (lo + hi); }
    double radius() const { return 0.5 * (hi - lo).norm(); }
};

// Where the camera looks from: across the line along which the hand comes to the object (or the robot
// stands beside it), from above, turned `turnDeg` towards the approach side (negative: away from it, so
// that an arm reaching in never stands between the camera and the object). `approach` points from the
// object to where the hand comes from; world Y is up (Motive).
Vec3 sideOn(Vec3 approach, double turnDeg, const Vec3& clearSide)
{
    approach.y() = 0;
    if (approach.norm() < 1e-6) return Vec3(0.55, 0.5, 0.9);
    approach.normalize();
    Vec3 across = Vec3::UnitY().cross(approach);
    // The side clear of the arm (its links bulge to one side of the line), else the one nearer the default view.
    const Vec3 prefer = clearSide.norm() > 1e-3 ? clearSide : Vec3(0.55, 0, 0.9);
    if (across.dot(prefer) < 0) across = -across;
    const double turn = turnDeg * M_PI / 180, rise = 30 * M_PI / 180;
    const Vec3 level = std::cos(turn) * across + std::sin(turn) * approach;
    return std::cos(rise) * level + std::sin(rise) * Vec3::UnitY();
}

} // namespace

// The side of the line from the object to the robot's base that its links do not stand on (zero without
// a robot, or when they stand on it evenly).
Vec3 MainWindow::clearSide() const
{
    auto at = mScene->fixedFrameWorld();
    if (!at || !mRobot->hasRobot() || mRobot->task()) return Vec3::Zero();
    Vec3 line = mRobot->basePose().t - at->t;
    line.y() = 0;
    if (line.norm() < 1e-6) return Vec3::Zero();
    line.normalize();
    Vec3 bulge = Vec3::Zero();
    for (const Pose& l : linkPoses(*mRobot->chain(), mRobot->currentJoints())) {
        Vec3 d = (mRobot->rootPose() * l).t - at->t;
        d.y() = 0;
        bulge += d - d.dot(line) * line;
    }
    return -bulge;
}

// Away from a robot's arm; square across a demonstrator's reach.
double MainWindow::cameraTurn() const { return mRobot->hasRobot() && !mRobot->task() ? -20 : 0; }

Vec3 MainWindow::approachDirection() const
{
    auto at = mScene->fixedFrameWorld();
    if (!at) return Vec3::Zero();
    if (mRobot->hasRobot() && !mRobot->task()) return mRobot->basePose().t - at->t;
    // The demonstrations: where the constrained body is, on average, seen from the fixed one.
    Vec3 sum = Vec3::Zero();
    int n = 0;
    if (mDoc.takes().empty()) return sum;
    const Recording& rec = *mDoc.takes().front().recording;
    const BodyTrack* fixed = rec.body(mDoc.fixedFrame().section('/', 0, 0).toStdString());
    const BodyTrack* moving = rec.body(mDoc.constrainedFrame().section('/', 0, 0).toStdString());
    if (!fixed || !moving) return sum;
    for (size_t i = 0; i < rec.frameCount(); i += std::max<size_t>(1, rec.frameCount() / 400))
        if (fixed->valid(i) && moving->valid(i)) {
            sum += moving->pose(i).t - fixed->pose(i).t;
            ++n;
        }
    return n ? Vec3(sum / n) : sum;
}

void MainWindow::homeCamera()
{
    // Everything loaded: the takes' bodies and markers, the nullspace, the robot and its obstacles, a
    // task's steps.
    Bounds box;
    for (const auto& take : mDoc.takes()) {
        const Recording& rec = *take.recording;
        const size_t step = std::max<size_t>(1, rec.frameCount() / 200);
        for (size_t i = 0; i < rec.frameCount(); i += step) {
            for (const auto& b : rec.bodies)
                if (b.valid(i)) box.add(b.pose(i).t);
            for (const auto& m : rec.markers)
                if (m.valid(i)) box.add(m.position(i));
        }
    }
    for (const Vec3& p : mScene->manifoldPoints()) box.add(p);
    if (auto at = mScene->fixedFrameWorld()) box.add(at->t);
    if (mRobot->hasRobot()) {
        for (const Pose& l : linkPoses(*mRobot->chain(), mRobot->currentJoints())) box.add((mRobot->rootPose() * l).t);
        for (const auto& o : mRobot->obstacles()) box.add(o.pose.t);
        if (const TaskSequence* task = mRobot->task())
            for (const auto& s : task->steps) box.add((mRobot->basePose() * s.fixedPose).t);
    }
    if (box.empty()) return;
    mView->homeOn(box.centre(), box.radius(), sideOn(approachDirection(), cameraTurn(), clearSide()));
    mHomed = true;
}

void MainWindow::lookAtHandAndObject()
{
    // The hand (the robot's tool, else the demonstrator's hand now) and the object, close up, from the side.
    auto at = mScene->fixedFrameWorld();
    if (!at) return homeCamera();
    std::optional<Vec3> hand;
    if (mRobot->hasRobot()) {
        hand = mRobot->handWorld().t;
    } else if (!mDoc.takes().empty()) {
        const Recording& rec = *mDoc.takes().front().recording;
        const BodyTrack* moving = rec.body(mDoc.constrainedFrame().section('/', 0, 0).toStdString());
        const size_t row = std::min(mDoc.currentRow(), rec.frameCount() - 1);
        if (moving && moving->valid(row)) hand = moving->pose(row).t;
    }
    Bounds box;
    box.add(at->t);
    if (hand) box.add(*hand);
    for (const Vec3& p : mScene->manifoldPoints()) box.add(p);
    mView->homeOn(box.centre(), std::max(0.15, box.radius() * 1.2), sideOn(approachDirection(), cameraTurn(), clearSide()));
    mHomed = true;
    mAutoCamera = mView->cameraJson();
}

} // namespace nss::gui
