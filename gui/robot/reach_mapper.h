#pragma once
// The reach map behind the editor: where the robot shown can do the skill, judged off the GUI thread for
// the fixed object where it stands now, again after every edit (a new request cancels the running one),
// shown round by round as the map fills in (a prefix of the draw covers the whole set, more finely each
// round). Leaves a core to the GUI: editing stays responsive while it runs.
#include "nullspace_studio/collision/collision.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/manifolds/nullspace.h"
#include "nullspace_studio/skills/reach_map.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <optional>
#include <memory>

namespace nss::gui {

// What a map is judged for: shared, immutable pieces (a running map keeps them alive).
struct ReachRequest
{
    std::shared_ptr<const RobotModel> model;
    std::shared_ptr<const KinematicChain> chain;
    std::shared_ptr<const CollisionWorld> world;
    std::shared_ptr<const NullspaceModel> skill;
    Pose fixedInBase;  // the fixed frame in the chain's base frame
    long count = 2000;
    unsigned long long seed = 1;
};

class RobotPreview;

// What the editor asks of a robot preview: its robot and world, the skill, the fixed frame where it stands
// in the world; no chain (an empty request) when one of them is missing or a task plays.
ReachRequest reachRequestFor(const RobotPreview& robot, std::shared_ptr<const NullspaceModel> skill, const std::optional<Pose>& fixedWorld);
// Whether two requests ask the same (the same robot, world and skill; the fixed frame within a nanometre).
bool sameRequest(const ReachRequest& a, const ReachRequest& b);

class ReachMapper : public QObject
{
    Q_OBJECT
public:
    explicit ReachMapper(QObject* parent = nullptr);
    ~ReachMapper() override;  // cancels a running map and waits for it

    // Judges a map for the request; a running one is cancelled (its rounds no longer land).
    void request(const ReachRequest& r);
    // No map (no robot, or no skill): a running one is cancelled.
    void clear();
    // The latest map (its `judged` prefix has verdicts; all once finished), or null.
    std::shared_ptr<const ReachMap> map() const { return mMap; }
    bool isRunning() const { return mWatcher.isRunning(); }
    // The map shown is the finished one of the last request (its final round has landed).
    bool isFinished() const { return mMap && mFinished; }
    void wait();
    // Threads a map uses (default: one fewer than the cores, at least one).
    void setThreads(int threads) { mThreads = threads; }

signals:
    void updated();  // a round landed: map() is newer (or cleared)

private:
    void cancelRunning();
    std::shared_ptr<const ReachMap> mMap;
    QFutureWatcher<void> mWatcher;
    std::shared_ptr<std::atomic<bool>> mCancel;
    quint64 mGeneration = 0;
    bool mFinished = false;
    int mThreads;
};

} // namespace nss::gui
