#include "robot/robot_preview.h"

#include "nullspace_studio/kinematics/robot_files.h"
#include "nullspace_studio/skills/priority_solver.h"
#include "nullspace_studio/skills/skill_solver.h"

#include <QtConcurrent>

namespace nss::gui {
namespace {

Pose rootFromBase(const KinematicChain& chain)
{
    return linkPoses(chain, chain.neutral())[size_t(chain.baseLink)];
}

// A prioritised solve as the preview shows it: a failure keeps the joints it started from.
RobotSolution shown(const PrioritySolution& s, const Eigen::VectorXd& from)
{
    RobotSolution r;
    r.solved = s.solved;
    r.q = s.solved ? s.q : from;
    r.reached = s.reached;
    r.reason = QString::fromStdString(s.reason);
    return r;
}

} // namespace

RobotPreview::RobotPreview(QObject* parent) : QObject(parent)
{
    connect(&mWatcher, &QFutureWatcher<std::vector<RobotSolution>>::finished, this, [this] {
        if (mCancel && mCancel->load()) return;
        mSolutions = mWatcher.result();
        mCurrent = mSolutions.empty() ? -1 : 0;
        emit solved();
        emit currentChanged(mCurrent);
    });
}

RobotPreview::~RobotPreview()
{
    cancel();
    wait();
}

void RobotPreview::setRobot(const RobotPreset& preset)
{
    load(preset, UrdfOptions{preset.packagePaths});
    mTask.reset();
    emit robotChanged();
    emit currentChanged(-1);
}

void RobotPreview::load(const RobotPreset& preset, const UrdfOptions& options)
{
    cancel();
    wait();
    auto model = std::make_shared<const RobotModel>(loadUrdf(preset.urdf.toStdString(), options));
    auto chain = std::make_shared<const KinematicChain>(makeChain(*model, preset.base, preset.tip, preset.tcp));
    // The collision matrix as `solve` makes it (sampled once per robot file, then cached), with the SRDF
    // the package ships.
    CollisionMatrixOptions matrix;
    matrix.srdf = findSrdf(preset.urdf.toStdString(), model->name);
    mAllowed = std::make_shared<const AllowedCollisions>(robotAllowedCollisions(*model, matrix));
    mPreset = preset;
    mModel = model;
    mChain = chain;
    mWarnings = model->warnings;
    rebuildWorld();
    for (const auto& w : mWorld->warnings()) mWarnings.push_back(w);
    mSolutions.clear();
    mCurrent = -1;
}

void RobotPreview::setTool(const std::string& tip, const Pose& tcp)
{
    if (!mModel) return;
    cancel();
    wait();
    auto chain = std::make_shared<const KinematicChain>(makeChain(*mModel, mPreset.base, tip, tcp));
    mPreset.tip = tip;
    mPreset.tcp = tcp;
    mChain = chain;
    rebuildWorld();
    mSolutions.clear();
    mCurrent = -1;
    emit robotChanged();
    emit currentChanged(-1);
}

void RobotPreview::clear()
{
    cancel();
    wait();
    mPreset = {};
    mTask.reset();
    mModel.reset();
    mChain.reset();
    mAllowed.reset();
    mWorld.reset();
    mWarnings.clear();
    mObstacles.clear();
    mSolutions.clear();
    mCurrent = -1;
    mBase = {};
    emit obstaclesChanged();
    emit robotChanged();
    emit currentChanged(-1);
}

void RobotPreview::rebuildWorld()
{
    if (!mChain) return;
    std::vector<SceneObject> inBase = mObstacles;
    for (SceneObject& o : inBase) o.pose = mBase.inverse() * o.pose;
    mWorld = std::make_shared<const CollisionWorld>(*mChain, inBase, mAllowed.get());
}

void RobotPreview::playTask(std::shared_ptr<const TaskSequence> task)
{
    RobotPreset preset;
    preset.id = QStringLiteral("task:") + QString::fromStdString(task->file);
    preset.label = QString::fromStdString(task->file);
    preset.urdf = QString::fromStdString(task->robotFile);
    preset.base = task->base;
    preset.tip = task->tip;
    preset.tcp = task->tcp;
    UrdfOptions options;
    options.packagePaths = task->packagePaths;
    load(preset, options);
    mObstacles.clear();  // the task brings its own scene
    rebuildWorld();
    emit obstaclesChanged();
    mTask = task;
    mBase = Pose{rotAxis(Vec3::UnitX(), -M_PI / 2), Vec3::Zero()};  // the base's z up Motive's y
    emit robotChanged();
    emit placementChanged();
    emit currentChanged(-1);
    mCancel = std::make_shared<std::atomic<bool>>(false);
    mDone = std::make_shared<std::atomic<int>>(0);
    auto model = mModel;
    auto cancelFlag = mCancel;
    auto done = mDone;
    mWatcher.setFuture(QtConcurrent::run([=]() {
        TaskSolveOptions o;
        o.cancel = cancelFlag.get();
        o.stopAtFailure = false;  // show every step: the ones after a failure start from the last joints
        o.progress = [done](size_t n) { done->store(int(n)); };
        std::vector<RobotSolution> out;
        for (const TaskStepResult& r : solveTaskSequence(*task, *model, o)) {
            RobotSolution s;
            s.solved = r.solved;
            s.q = r.q;
            s.reached = r.reached;
            s.reason = QString::fromStdString(r.reason);
            out.push_back(s);
        }
        return out;
    }));
}

void RobotPreview::setBasePose(const Pose& p)
{
    cancel();
    wait();
    mBase = p;
    rebuildWorld();
    mSolutions.clear();
    mCurrent = -1;
    emit placementChanged();
    emit currentChanged(-1);
}

void RobotPreview::placeBeside(const Pose& fixedWorld)
{
    if (!mChain) return;
    // fixedWorld = base * fixedInBase, with fixedInBase = rootFromBase^-1 * fixedInRoot.
    const Pose fixedInBase = rootFromBase(*mChain).inverse() * mPreset.fixedInRoot;
    // Keep the robot upright (its z along Motive's y): only the object's heading is followed.
    Vec3 heading = fixedWorld.R * Vec3::UnitX();
    heading.y() = 0;
    const double yaw = heading.norm() > 1e-6 ? std::atan2(-heading.z(), heading.x()) : 0.0;
    const Pose level{rotAxis(Vec3::UnitY(), yaw) * rotAxis(Vec3::UnitX(), -M_PI / 2), Vec3::Zero()};
    Pose base;
    base.R = level.R * rootFromBase(*mChain).R;
    base.t = fixedWorld.t - base.R * fixedInBase.t;
    setBasePose(base);
}

Pose RobotPreview::rootPose() const
{
    if (!mChain) return mBase;
    return mBase * rootFromBase(*mChain).inverse();
}

void RobotPreview::solve(std::shared_ptr<const NullspaceModel> skill, const Pose& fixedWorld, int count, unsigned seed)
{
    if (!mChain || !skill) return;
    cancel();
    wait();
    if (mTask) {  // back to the skill on the hand's own chain
        mTask.reset();
        emit robotChanged();
    }
    mCancel = std::make_shared<std::atomic<bool>>(false);
    mDone = std::make_shared<std::atomic<int>>(0);
    auto chain = mChain;
    auto world = mWorld;
    auto model = mModel;
    auto cancelFlag = mCancel;
    auto done = mDone;
    const Pose fixedInBase = mBase.inverse() * fixedWorld;
    // From the last solution shown (least motion), else the middle of the limits: the rest pose of an
    // arm hanging straight is a singularity the first IK would start from.
    Eigen::VectorXd seedQ = mCurrent >= 0 ? currentJoints() : mChain->midpoint();
    mWatcher.setFuture(QtConcurrent::run([=]() {
        std::vector<RobotSolution> out;
        Rng rng(seed);
        Eigen::VectorXd previous = seedQ;
        SkillSolveOptions options;
        options.candidates = 3;  // the nearest of three feasible poses: least motion along the preview
        for (int i = 0; i < count && !cancelFlag->load(); ++i) {
            SkillSolution s = solveSkillPose(*chain, *world, *skill, fixedInBase, previous, rng, options);
            RobotSolution r;
            r.solved = s.solved;
            r.bySearch = s.bySearch;
            r.q = s.solved ? s.q : previous;
            r.reached = s.reached;
            if (!s.solved) r.reason = QString::fromStdString(mostFrequentRejection(s));
            else previous = s.q;
            out.push_back(r);
            done->store(i + 1);
            if (s.hopeless) {  // no pose of the skill can be solved here: so is every other, for the same reason
                out.resize(size_t(count), r);
                done->store(count);
                break;
            }
        }
        (void)model;  // keeps the robot alive while the job runs
        return out;
    }));
}

RobotSolution RobotPreview::follow(const NullspaceModel& skill, const Pose& fixedWorld, const Pose& desiredWorld)
{
    RobotSolution r;
    if (!mChain) return r;
    wait();
    Rng rng(17);
    const Pose fixedInBase = mBase.inverse() * fixedWorld;
    const Pose desired = fixedWorld.inverse() * desiredWorld;
    const Eigen::VectorXd from = currentJoints();
    r = shown(followInNullspace(*mChain, *mWorld, skill, fixedInBase, desired, from, rng), from);
    replaceCurrent(r);
    return r;
}

void RobotPreview::replaceCurrent(const RobotSolution& r)
{
    if (mSolutions.empty()) mSolutions.push_back(r);
    if (mCurrent < 0) mCurrent = 0;
    mSolutions[size_t(mCurrent)] = r;
    emit currentChanged(mCurrent);
}

SceneObject RobotPreview::obstacleBeside(const Pose& fixedWorld) const
{
    // Upright (Motive's y) halfway from the robot's base to the fixed object, at the object's height.
    SceneObject box;
    box.name = "Obstacle " + std::to_string(mObstacles.size() + 1);
    box.shape.kind = LinkShape::Box;
    box.shape.size = Vec3(0.06, 0.06, 0.3);  // z along the box: turned up Motive's y
    Vec3 at = 0.5 * (mBase.t + fixedWorld.t);
    at.y() = fixedWorld.t.y() + 0.1;
    box.pose = Pose{rotAxis(Vec3::UnitX(), -M_PI / 2), at};
    return box;
}

int RobotPreview::addObstacle(const SceneObject& worldObject)
{
    cancel();
    wait();
    mObstacles.push_back(worldObject);
    rebuildWorld();
    emit obstaclesChanged();
    return int(mObstacles.size()) - 1;
}

void RobotPreview::clearObstacles()
{
    cancel();
    wait();
    mObstacles.clear();
    rebuildWorld();
    emit obstaclesChanged();
}

RobotSolution RobotPreview::moveObstacle(int index, const Pose& world, const NullspaceModel* skill, const Pose& fixedWorld)
{
    RobotSolution r;
    if (index < 0 || index >= int(mObstacles.size())) return r;
    cancel();
    wait();
    mObstacles[size_t(index)].pose = world;
    rebuildWorld();
    emit obstaclesChanged();
    return skill ? resolveCurrent(*skill, fixedWorld) : r;
}

RobotSolution RobotPreview::resolveCurrent(const NullspaceModel& skill, const Pose& fixedWorld)
{
    RobotSolution r;
    if (!mChain || mCurrent < 0 || mTask) return r;
    cancel();
    wait();
    Rng rng(23);
    const Eigen::VectorXd from = currentJoints();
    const Pose fixedInBase = mBase.inverse() * fixedWorld;
    PrioritySolution p = solvePrioritised(*mChain, *mWorld, skill, fixedInBase, from, rng);
    if (!p.solved) {
        // The nearest optimum is blocked (or the time ran out): sampled poses, then the nullspace search,
        // as Sample and Solve does for a pose of its own.
        const SkillSolution s = solveSkillPose(*mChain, *mWorld, skill, fixedInBase, from, rng);
        if (s.solved) {
            p.solved = true;
            p.q = s.q;
            p.reached = s.reached;
            p.reason.clear();
        }
    }
    r = shown(p, from);
    replaceCurrent(r);
    return r;
}

Pose RobotPreview::handWorld() const
{
    if (!mChain) return mBase;
    return mBase * forwardKinematics(*mChain, currentJoints());
}

void RobotPreview::cancel()
{
    if (mCancel) mCancel->store(true);
}

void RobotPreview::wait() { mWatcher.waitForFinished(); }

void RobotPreview::showSolution(const RobotSolution& s)
{
    if (!mChain || s.q.size() != mChain->dof()) return;
    cancel();
    wait();
    mSolutions = {s};
    mCurrent = 0;
    emit solved();
    emit currentChanged(0);
}

void RobotPreview::setCurrent(int index)
{
    if (index < -1 || index >= int(mSolutions.size()) || index == mCurrent) return;
    mCurrent = index;
    emit currentChanged(index);
}

Eigen::VectorXd RobotPreview::currentJoints() const
{
    if (!mChain) return {};
    if (mCurrent >= 0) return mSolutions[size_t(mCurrent)].q;
    return mChain->neutral();
}

} // namespace nss::gui
