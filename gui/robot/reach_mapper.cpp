#include "robot/reach_mapper.h"

#include "robot/robot_preview.h"

#include "nullspace_studio/error.h"

#include <QPointer>
#include <QThread>
#include <QtConcurrent>

namespace nss::gui {

ReachRequest reachRequestFor(const RobotPreview& robot, std::shared_ptr<const NullspaceModel> skill, const std::optional<Pose>& fixedWorld)
{
    ReachRequest r;
    if (!skill || !fixedWorld || !robot.hasRobot() || robot.task()) return r;
    r.model = robot.sharedModel();
    r.chain = robot.sharedChain();
    r.world = robot.sharedWorld();
    r.skill = std::move(skill);
    r.fixedInBase = robot.basePose().inverse() * *fixedWorld;
    return r;
}

bool sameRequest(const ReachRequest& a, const ReachRequest& b)
{
    return a.chain == b.chain && a.world == b.world && a.skill == b.skill && a.count == b.count && a.seed == b.seed &&
           (a.fixedInBase.t - b.fixedInBase.t).norm() < 1e-9 && (a.fixedInBase.R - b.fixedInBase.R).cwiseAbs().maxCoeff() < 1e-12;
}

ReachMapper::ReachMapper(QObject* parent) : QObject(parent), mThreads(std::max(1, QThread::idealThreadCount() - 1)) {}

ReachMapper::~ReachMapper()
{
    cancelRunning();
    wait();
}

void ReachMapper::cancelRunning()
{
    if (mCancel) mCancel->store(true);
    ++mGeneration;
    mFinished = false;
}

void ReachMapper::wait() { mWatcher.waitForFinished(); }

void ReachMapper::clear()
{
    cancelRunning();
    mMap.reset();
    emit updated();
}

void ReachMapper::request(const ReachRequest& r)
{
    if (!r.chain || !r.world || !r.skill) return clear();
    cancelRunning();
    // The cancelled map stops within a pose or two; waiting for it keeps one map running at a time.
    wait();
    auto cancel = mCancel = std::make_shared<std::atomic<bool>>(false);
    const quint64 generation = mGeneration;
    const int threads = mThreads;
    QPointer<ReachMapper> self(this);
    // Each round's map goes to the GUI thread, where it lands unless a newer request came since.
    auto land = [self, generation](std::shared_ptr<const ReachMap> map, bool final) {
        QMetaObject::invokeMethod(
            self.data(),
            [self, generation, map, final] {
                if (!self || self->mGeneration != generation) return;
                self->mMap = map;
                self->mFinished = final;
                emit self->updated();
            },
            Qt::QueuedConnection);
    };
    mWatcher.setFuture(QtConcurrent::run([r, cancel, threads, land] {
        ReachOptions o;
        o.count = r.count;
        o.seed = r.seed;
        o.threads = threads;
        o.keepGoing = [cancel] { return !cancel->load(); };
        o.progress = [&](const ReachMap& m) { land(std::make_shared<const ReachMap>(m), false); };
        try {
            land(std::make_shared<const ReachMap>(reachMap(*r.chain, *r.world, *r.skill, r.fixedInBase, o)), true);
        } catch (const Cancelled&) {
        }
    }));
}

} // namespace nss::gui
