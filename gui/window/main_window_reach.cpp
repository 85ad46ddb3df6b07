// The main window's reach map: judged again in the background after every edit of the skill, the fixed
// object's pose, the robot, its tool, placement or obstacles; drawn over the nullspace with its legend,
// its share in the Robot panel; and Suggest Placement, which moves the robot where it reaches the most
// (one undo step).
#include "window/main_window.h"

#include "document/project_document.h"
#include "robot/reach_mapper.h"
#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "undo/change_value_command.h"
#include "viewport/reach_legend.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"
#include "window/robot_comparison.h"
#include "panels/locale_text.h"

#include "nullspace_studio/error.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QSplitter>
#include <QThread>
#include <QtConcurrent>

namespace nss::gui {

void MainWindow::connectReach()
{
    mMapper = new ReachMapper(this);
    mReachLegend = new ReachLegend(mView);
    mReachLegend->hide();
    auto again = [this] { requestReach(); };
    connect(&mDoc, &ProjectDocument::skillChanged, this, again);
    connect(&mDoc, &ProjectDocument::currentRowChanged, this, again);  // the fixed object moves with the take
    connect(&mDoc, &ProjectDocument::takesChanged, this, again);
    connect(mRobot, &RobotPreview::robotChanged, this, again);
    connect(mRobot, &RobotPreview::placementChanged, this, again);
    connect(mRobot, &RobotPreview::obstaclesChanged, this, again);
    connect(mMapper, &ReachMapper::updated, this, &MainWindow::refreshReach);
    connect(mRobotPanel, &RobotPanel::placementRequested, this, &MainWindow::suggestPlacement);

    // Two robots side by side: the second view beside the first, one camera for both.
    mCompare = new RobotComparison(mDoc, *mRobot, *mScene);
    findChild<QSplitter*>(QStringLiteral("ViewSplitter"))->addWidget(mCompare);
    connect(mRobotPanel, &RobotPanel::comparisonRequested, this, [this](int index) { compareWith(index); });
    connect(mView, &SceneView::cameraMoved, this, [this] {
        if (mCompare->isVisible() && mCompare->view()->cameraJson() != mView->cameraJson()) mCompare->view()->setCameraJson(mView->cameraJson());
    });
    connect(mCompare->view(), &SceneView::cameraMoved, this, [this] {
        if (mCompare->view()->cameraJson() != mView->cameraJson()) mView->setCameraJson(mCompare->view()->cameraJson());
    });
    connect(mCompare, &RobotComparison::reachUpdated, this, &MainWindow::refreshReach);
}

bool MainWindow::compareWith(int index)
{
    const std::optional<RobotPreset> robot = mRobotPanel->comparedRobot(index);
    if (!robot) {
        mCompare->clear();
        refreshReach();
        return true;
    }
    if (!mCompare->setRobot(*robot)) {
        mStatus->setText(tr("Cannot compare with %1: %2").arg(robot->label, mCompare->error()));
        mRobotPanel->compareBox()->setCurrentIndex(0);
        refreshReach();
        return false;
    }
    mCompare->setReachShown(reachShown());
    // One camera on both robots and the object: each view shows its robot where it stands.
    std::vector<Vec3> points;
    for (const RobotPreview* r : {mRobot, &mCompare->robot()})
        if (r->hasRobot())
            for (const Pose& l : linkPoses(*r->chain(), r->currentJoints())) points.push_back((r->rootPose() * l).t);
    if (auto at = mScene->fixedFrameWorld()) points.push_back(at->t);
    if (!points.empty()) {
        Vec3 lo = points.front(), hi = points.front();
        for (const Vec3& p : points) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        mView->homeOn(0.5 * (lo + hi), std::max(0.3, 0.5 * (hi - lo).norm()));
    }
    mCompare->view()->setCameraJson(mView->cameraJson());
    if (mRobotPanel->compareBox()->currentIndex() != index) mRobotPanel->compareBox()->setCurrentIndex(index);
    refreshReach();
    mStatus->setText(tr("Comparing %1 with %2: the same skill and obstacles, one camera").arg(mRobotPanel->robotShown(), robot->label));
    return true;
}

bool MainWindow::isPlacing() const { return mPlacing && mPlacing->isRunning(); }

void MainWindow::setReachShown(bool on)
{
    if (!mReachAction) return;
    QSignalBlocker quiet(mReachAction);
    mReachAction->setChecked(on);
    requestReach();
    if (mCompare) mCompare->setReachShown(on);
}

bool MainWindow::reachShown() const { return mReachAction && mReachAction->isChecked(); }

void MainWindow::requestReach()
{
    auto skill = mDoc.skill();
    ReachRequest r;
    if (reachShown() && skill) r = reachRequestFor(*mRobot, skill->nullspace, mScene->fixedFrameWorld());
    // The same question as the map being judged or shown (a frame of a take where the object stands
    // still): nothing to do.
    if (sameRequest(r, mReachAsked) && (r.chain == nullptr || mMapper->map() || mMapper->isRunning())) return;
    mReachAsked = r;
    if (!r.chain) return mMapper->clear();
    mMapper->request(r);
}

void MainWindow::refreshReach()
{
    auto map = mMapper->map();
    showReachMap(*mScene, mView, mReachLegend, map, mRobotPanel->robotShown());
    mRobotPanel->setReach(map.get());
    // While comparing, each view says its robot and its share over it.
    mFirstCaption->setVisible(mCompare && mCompare->isActive());
    if (mFirstCaption->isVisible()) {
        QString text = mRobotPanel->robotShown();
        if (map && map->judged == map->points.size())
            text = tr("%1: reaches %2 of the skill's %3 poses").arg(text, percent(map->share(), 0), decimal(double(map->points.size()), 0));
        mFirstCaption->setText(text);
    }
}

void MainWindow::suggestPlacement()
{
    auto skill = mDoc.skill();
    const auto fixed = mScene->fixedFrameWorld();
    if (!skill || !skill->nullspace || !fixed || !mRobot->hasRobot() || mRobot->task()) {
        mStatus->setText(tr("Suggest Placement needs a skill and a robot beside its object"));
        return;
    }
    if (mPlacing && mPlacing->isRunning()) return;
    // The fixed object over the table around where it stands, 30 cm each way, and turned about the
    // vertical; the robot then moves instead (the object stands where the take has it).
    const Pose fixedInBase = mRobot->basePose().inverse() * *fixed;
    PlacementOptions where;
    where.x0 = fixedInBase.t.x() - 0.3;
    where.x1 = fixedInBase.t.x() + 0.3;
    where.y0 = fixedInBase.t.y() - 0.3;
    where.y1 = fixedInBase.t.y() + 0.3;
    auto chain = mRobot->sharedChain();
    auto world = mRobot->sharedWorld();
    auto model = mRobot->sharedModel();
    auto nullspace = skill->nullspace;
    const Pose base = mRobot->basePose(), fixedWorld = *fixed;
    if (!mPlacing) mPlacing = new QFutureWatcher<std::optional<Placement>>(this);
    disconnect(mPlacing, nullptr, this, nullptr);
    mStatus->setText(tr("Searching for where the robot reaches the skill best…"));
    connect(mPlacing, &QFutureWatcherBase::finished, this, [this, base, fixedWorld, fixedInBase, chain, world] {
        const std::optional<Placement> best = mPlacing->result();
        if (!best) return mStatus->setText(tr("Suggest Placement could not search: the robot changed"));
        // The robot's base such that the object, where it stands, sits at the best placement in its frame.
        const Pose moved = fixedWorld * best->fixedPose.inverse();
        if (mRobot->sharedChain() != chain || mRobot->sharedWorld() != world || (mRobot->basePose().t - base.t).norm() > 1e-9)
            return mStatus->setText(tr("Suggest Placement: the robot moved while searching; search again"));
        const double before = mMapper->map() && mMapper->isFinished() ? mMapper->map()->share() : -1;
        if (before >= 0 && best->share <= before + 1e-9) {
            mStatus->setText(tr("The robot already stands where it reaches the skill best (%1 of the poses)").arg(percent(before, 0)));
            return;
        }
        // Undone or redone on the robot it was for (another robot since keeps its own placement).
        RobotPreview* robot = mRobot;
        const QString id = mRobot->preset().id;
        mDoc.undoStack()->push(new ChangeValueCommand<Pose>(tr("Suggested Placement"), base, moved, [robot, id](const Pose& p) {
            if (robot->hasRobot() && !robot->task() && robot->preset().id == id) robot->setBasePose(p);
        }));
        // The other way round: where the object would stand best for the robot where it stood.
        const Pose was = fixedInBase;
        const Vec3 shift = best->fixedPose.t - was.t;
        const double turn = std::atan2((best->fixedPose.R * was.R.transpose())(1, 0), (best->fixedPose.R * was.R.transpose())(0, 0));
        mStatus->setText(tr("Robot moved to where it reaches %1 of the skill's poses (%2 placements tried; Undo puts it back). "
                            "Or leave the robot and move the object by %3 mm, %4 mm in the robot's x, y and turn it by %5°")
                             .arg(percent(best->share, 0))
                             .arg(best->placementsTried)
                             .arg(decimal(1000 * shift.x(), 0), decimal(1000 * shift.y(), 0), decimal(turn * 180 / M_PI, 0)));
    });
    const int threads = std::max(1, QThread::idealThreadCount() - 1);
    mPlacing->setFuture(QtConcurrent::run([=]() -> std::optional<Placement> {
        (void)model;  // kept alive: the chain points into it
        ReachOptions o;
        o.threads = threads;
        try {
            return bestPlacement(*chain, *world, *nullspace, fixedInBase, where, o);
        } catch (const std::exception&) {
            return std::nullopt;
        }
    }));
}

} // namespace nss::gui
