#include "window/robot_comparison.h"

#include "document/project_document.h"
#include "panels/locale_text.h"
#include "robot/reach_mapper.h"
#include "robot/robot_preview.h"
#include "viewport/reach_legend.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"

#include "nullspace_studio/error.h"

#include <QEvent>

#include <algorithm>
#include <QLabel>
#include <QVBoxLayout>

namespace nss::gui {

void showReachMap(SceneBuilder& scene, SceneView* view, ReachLegend* legend, std::shared_ptr<const ReachMap> map, const QString& robot)
{
    scene.setReachMap(map);
    view->update();
    legend->setVisible(bool(map));
    if (map) legend->setMap(*map, robot);
    placeReachLegend(legend, view);
}

RobotComparison::RobotComparison(ProjectDocument& doc, RobotPreview& first, SceneBuilder& firstScene, QWidget* parent)
    : QWidget(parent), mDoc(doc), mFirst(first), mFirstScene(firstScene), mScene(std::make_unique<SceneBuilder>())
{
    setObjectName(QStringLiteral("RobotComparison"));
    mRobot = new RobotPreview(this);
    mMapper = new ReachMapper(this);
    mScene->setRobot(mRobot);
    mView = new SceneView;
    mView->setScene(mScene->root());
    mView->setAccessibleName(tr("The second robot's view"));
    mLegend = new ReachLegend(mView);
    mLegend->hide();
    mView->installEventFilter(this);
    mCaption = new QLabel;
    mCaption->setAlignment(Qt::AlignCenter);
    mCaption->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mCaption);
    layout->addWidget(mView, 1);
    hide();

    auto all = [this] {
        if (isActive()) rebuildScene();
    };
    for (auto signal : {&ProjectDocument::takesChanged, &ProjectDocument::objectsChanged, &ProjectDocument::skillChanged,
                        &ProjectDocument::segmentsChanged, &ProjectDocument::thresholdsChanged})
        connect(&mDoc, signal, this, all);
    connect(&mDoc, &ProjectDocument::currentRowChanged, this, [this] {
        if (!isActive()) return;
        mScene->rebuildFrame(mDoc);
        mView->update();
        requestReach();
    });
    connect(&mFirst, &RobotPreview::obstaclesChanged, this, [this] {
        if (isActive()) followObstacles();
    });
    connect(mRobot, &RobotPreview::obstaclesChanged, this, [this] {
        mScene->rebuildRobot();
        mView->update();
        requestReach();
    });
    connect(mRobot, &RobotPreview::currentChanged, this, [this] {
        mScene->rebuildRobot();
        mView->update();
    });
    connect(mMapper, &ReachMapper::updated, this, &RobotComparison::refreshReach);
}

RobotComparison::~RobotComparison()
{
    mRobot->cancel();
    mRobot->wait();
}

bool RobotComparison::isActive() const { return mRobot->hasRobot(); }

bool RobotComparison::setRobot(const RobotPreset& preset)
{
    mError.clear();
    try {
        mRobot->setRobot(preset);
    } catch (const InputError& e) {
        mError = QString::fromStdString(e.message());
    } catch (const std::exception& e) {
        mError = QString::fromStdString(e.what());
    }
    if (!mError.isEmpty()) {
        clear();
        return false;
    }
    show();
    rebuildScene();
    if (auto at = mScene->fixedFrameWorld()) mRobot->placeBeside(*at);
    followObstacles();  // its obstaclesChanged redraws the robot where it now stands and asks for its map
    return true;
}

void RobotComparison::clear()
{
    mAsked = {};
    mMapper->clear();
    mRobot->clear();
    mScene->rebuildRobot();
    hide();
}

void RobotComparison::setReachShown(bool on)
{
    mReach = on;
    requestReach();
}

void RobotComparison::rebuildScene()
{
    // The same layers shown as in the first view.
    for (int l = 0; l < int(SceneBuilder::Layer::Count); ++l)
        mScene->setLayerVisible(SceneBuilder::Layer(l), mFirstScene.layerVisible(SceneBuilder::Layer(l)));
    mScene->setFixedFrameStandIn(std::nullopt);
    mScene->rebuildAll(mDoc);
    if (!mScene->fixedFrameWorld() && mFirstScene.fixedFrameWorld()) {  // a skill shown on its own
        mScene->setFixedFrameStandIn(mFirstScene.fixedFrameWorld());
        mScene->rebuildFrame(mDoc);
    }
    mScene->rebuildRobot();
    mView->update();
    requestReach();
}

void RobotComparison::followObstacles()
{
    // The obstacles are in the world: the second robot meets them where the first does.
    QSignalBlocker quiet(mRobot);
    mRobot->clearObstacles();
    for (const SceneObject& o : mFirst.obstacles()) mRobot->addObstacle(o);
    quiet.unblock();
    emit mRobot->obstaclesChanged();
}

void RobotComparison::requestReach()
{
    auto skill = mDoc.skill();
    ReachRequest r;
    if (mReach && skill && isActive()) r = reachRequestFor(*mRobot, skill->nullspace, mScene->fixedFrameWorld());
    // Nothing new asked (a frame of a take where the object stands still): the map stands.
    if (sameRequest(r, mAsked) && (r.chain == nullptr || mMapper->map() || mMapper->isRunning())) return;
    mAsked = r;
    if (!r.chain) return mMapper->clear();
    mMapper->request(r);
}

void RobotComparison::refreshReach()
{
    auto map = mMapper->map();
    showReachMap(*mScene, mView, mLegend, map, mRobot->preset().label);
    // The second robot drawn at a pose of the skill it reaches (the first of the map's), else at rest.
    if (map && mMapper->isFinished()) {
        const auto reached = std::find_if(map->points.begin(), map->points.end(), [](const ReachPoint& p) { return p.verdict == Reach::Reached; });
        if (reached != map->points.end()) {
            RobotSolution s;
            s.solved = true;
            s.q = reached->q;
            s.reached = reached->pose;
            mRobot->showSolution(s);
        } else if (mRobot->current() >= 0) {
            mRobot->setCurrent(-1);
        }
    }
    mCaption->setText(caption());
    emit reachUpdated();
}

QString RobotComparison::caption() const
{
    if (!isActive()) return {};
    const QString robot = mRobot->preset().label;
    auto map = mMapper->map();
    if (!map) return robot;
    if (map->judged < map->points.size()) return tr("%1: judging the reach…").arg(robot);
    return tr("%1: reaches %2 of the skill's %3 poses").arg(robot, percent(map->share(), 0), decimal(double(map->points.size()), 0));
}

bool RobotComparison::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == mView && event->type() == QEvent::Resize)
        placeReachLegend(mLegend, mView);
    return QWidget::eventFilter(watched, event);
}

} // namespace nss::gui
