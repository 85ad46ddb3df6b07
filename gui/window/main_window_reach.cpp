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
#include "panels/locale_text.h"

#include "nullspace_studio/error.h"

#include <QAction>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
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
}

bool MainWindow::isPlacing() const { return mPlacing && mPlacing->isRunning(); }

void MainWindow::setReachShown(bool on)
{
    if (!mReachAction) return;
    QSignalBlocker quiet(mReachAction);
    mReachAction->setChecked(on);
    requestReach();
}

bool MainWindow::reachShown() const { return mReachAction && mReachAction->isChecked(); }

void MainWindow::requestReach()
{
    auto skill = mDoc.skill();
    const auto fixed = mScene->fixedFrameWorld();
    ReachRequest r;
    if (reachShown() && skill && skill->nullspace && fixed && mRobot->hasRobot() && !mRobot->task()) {
        r.model = mRobot->sharedModel();
        r.chain = mRobot->sharedChain();
        r.world = mRobot->sharedWorld();
        r.skill = skill->nullspace;
        r.fixedInBase = mRobot->basePose().inverse() * *fixed;
    }
    // The same question as the map being judged or shown (a frame of a take where the object stands
    // still): nothing to do.
    const bool same = r.chain == mReachAsked.chain && r.world == mReachAsked.world && r.skill == mReachAsked.skill &&
                      (r.fixedInBase.t - mReachAsked.fixedInBase.t).norm() < 1e-9 &&
                      (r.fixedInBase.R - mReachAsked.fixedInBase.R).cwiseAbs().maxCoeff() < 1e-12;
    if (same && (r.chain == nullptr || mMapper->map() || mMapper->isRunning())) return;
    mReachAsked = r;
    if (!r.chain) return mMapper->clear();
    mMapper->request(r);
}

void MainWindow::refreshReach()
{
    auto map = mMapper->map();
    mScene->setReachMap(map);
    mView->update();
    mReachLegend->setVisible(bool(map));
    if (map) mReachLegend->setMap(*map, mRobotPanel->robotShown());
    mReachLegend->move(mView->width() - mReachLegend->width() - 10, mView->height() - mReachLegend->height() - 10);
    mRobotPanel->setReach(map.get());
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
    connect(mPlacing, &QFutureWatcherBase::finished, this, [this, base, fixedWorld, chain, world] {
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
        RobotPreview* robot = mRobot;
        mDoc.undoStack()->push(new ChangeValueCommand<Pose>(tr("Suggested Placement"), base, moved,
                                                            [robot](const Pose& p) { robot->setBasePose(p); }));
        mStatus->setText(tr("Robot moved to where it reaches %1 of the skill's poses (%2 placements tried; Undo puts it back)")
                             .arg(percent(best->share, 0))
                             .arg(best->placementsTried));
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
