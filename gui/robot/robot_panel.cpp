#include "robot/robot_panel.h"

#include "document/project_document.h"
#include "robot/robot_preview.h"
#include "viewport/scene_builder.h"
#include "viewport/reach_legend.h"
#include "panels/locale_text.h"

#include "nullspace_studio/skills/reach_map.h"
#include "nullspace_studio/skills/skill_solver.h"

#include "nullspace_studio/error.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFileDialog>
#include <QFormLayout>
#include <QInputDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QProxyStyle>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace nss::gui {
namespace {

// Sliders that go where the track is clicked.
class AbsoluteClickStyle : public QProxyStyle
{
public:
    using QProxyStyle::QProxyStyle;
    int styleHint(StyleHint hint, const QStyleOption* option, const QWidget* widget, QStyleHintReturn* ret) const override
    {
        if (hint == QStyle::SH_Slider_AbsoluteSetButtons) return Qt::LeftButton;
        return QProxyStyle::styleHint(hint, option, widget, ret);
    }
};

} // namespace

namespace {

// Runs f; an error (a bad file names itself) goes to the status line instead. True when f ran through.
template <class F>
bool tryOrSay(QLabel* status, F&& f)
{
    try {
        f();
        return true;
    } catch (const InputError& e) {
        status->setText(QString::fromStdString(e.message()));
    } catch (const std::exception& e) {
        status->setText(QString::fromStdString(e.what()));
    }
    return false;
}

} // namespace

RobotPanel::RobotPanel(ProjectDocument& doc, RobotPreview& preview, SceneBuilder& scene, QWidget* parent)
    : QWidget(parent), mDoc(doc), mPreview(preview), mScene(scene)
{
    mRobot = new QComboBox;
    mRobot->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    mRobot->setMinimumContentsLength(14);
    mRobot->addItem(tr("No robot"));
    for (const auto& p : robotPresets()) {
        mRobot->addItem(p.label, p.id);
        mRobot->setItemData(mRobot->count() - 1, QDir::toNativeSeparators(p.urdf), Qt::ToolTipRole);
    }
    mRobot->addItem(tr("Load URDF…"));
    mPlace = new QPushButton(tr("Place Beside Object"));
    mPlace->setToolTip(tr("Put the robot where the skill's fixed object stands in its workspace"));
    mCount = new QSpinBox;
    mCount->setRange(1, 500);
    mCount->setValue(20);
    mSolve = new QPushButton(tr("Sample and Solve"));
    mSolve->setToolTip(tr("Sample poses from the skill where the fixed object is now and solve each for the robot"));
    mTask = new QPushButton(tr("Open Task…"));
    mTask->setToolTip(tr("Open a task sequence (the tea making: skills in order on a robot) and play its steps"));
    mAddObstacle = new QPushButton(tr("Add Obstacle"));
    mAddObstacle->setToolTip(tr("Put a box between the robot and the object; drag it in the 3D view and the pose "
                                "re-solves around it inside the skill's nullspace"));
    mClearObstacles = new QPushButton(tr("Remove Obstacles"));
    mSuggest = new QPushButton(tr("Suggest Placement"));
    mSuggest->setToolTip(tr("Move the robot to where it reaches the most of the skill's poses around the object "
                            "(searched over 60 × 60 cm and every heading; Undo puts it back)"));
    mCompare = new QComboBox;
    mCompare->setToolTip(tr("Show a second robot beside this one, in a second view with the same camera, each with its reach map"));
    mCompare->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    mCompare->setMinimumContentsLength(12);
    mReach = new QLabel;
    mReach->setWordWrap(true);
    mReach->setAccessibleName(tr("Reach"));
    mSlider = new QSlider(Qt::Horizontal);
    mSlider->setEnabled(false);
    // A click on the track goes to that pose or step (not a page towards it), the arrows step by one.
    auto* clickStyle = new AbsoluteClickStyle;  // over the application's style, not owning it
    clickStyle->setParent(mSlider);
    mSlider->setStyle(clickStyle);
    mSlider->setPageStep(1);
    mSlider->setFocusPolicy(Qt::StrongFocus);
    // The tool: where the demonstrator's hand sits on the robot (the tip link, then offset and turn in it).
    mTip = new QComboBox;
    mTip->setToolTip(tr("The link the tool is on (the hand): names like a tool or a hand come first"));
    mTip->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    mTip->setMinimumContentsLength(12);
    auto* offset = new QHBoxLayout;
    auto* turn = new QHBoxLayout;
    const QString axes[] = {tr("x"), tr("y"), tr("z")}, turns[] = {tr("roll"), tr("pitch"), tr("yaw")};
    for (int k = 0; k < 3; ++k) {
        mOffset[k] = new QDoubleSpinBox;
        mOffset[k]->setRange(-1000, 1000);
        mOffset[k]->setDecimals(1);
        mOffset[k]->setToolTip(tr("Tool offset along the tip link's %1 axis, in mm").arg(axes[k]));
        mTurn[k] = new QDoubleSpinBox;
        mTurn[k]->setRange(-180, 180);
        mTurn[k]->setDecimals(1);
        mTurn[k]->setSingleStep(5);
        mTurn[k]->setToolTip(tr("Tool turn: %1 in degrees (about the tip link's %2 axis, applied in URDF's roll-pitch-yaw order)")
                                 .arg(turns[k], axes[k]));
        for (auto* box : {mOffset[k], mTurn[k]}) {
            box->setKeyboardTracking(false);
            connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &RobotPanel::toolEdited);
        }
        offset->addWidget(mOffset[k], 1);
        turn->addWidget(mTurn[k], 1);
    }
    connect(mTip, qOverload<int>(&QComboBox::activated), this, &RobotPanel::toolEdited);
    mStatus = new QLabel;
    mStatus->setWordWrap(true);
    mWarnings = new QLabel;
    mWarnings->setWordWrap(true);
    mWarnings->setTextInteractionFlags(Qt::TextSelectableByMouse);
    mWarnings->setStyleSheet(QStringLiteral("color: #c06000"));
    mWarnings->hide();
    auto* form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock puts a field under its label
    form->addRow(tr("Robot"), mRobot);
    form->addRow(tr("Tool link"), mTip);
    form->addRow(tr("Offset (mm)"), offset);
    form->addRow(tr("Turn (°)"), turn);
    form->addRow(tr("Compare with"), mCompare);
    auto* solveRow = new QHBoxLayout;
    solveRow->addWidget(new QLabel(tr("Poses")));
    solveRow->addWidget(mCount);
    solveRow->addWidget(mSolve, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(solveRow);
    // The result right under the button that makes it, so that it is in view without scrolling.
    layout->addWidget(mSlider);
    layout->addWidget(mStatus);
    layout->addWidget(mWarnings);
    auto* obstacles = new QHBoxLayout;
    obstacles->addWidget(mAddObstacle);
    obstacles->addWidget(mClearObstacles);
    auto* placing = new QHBoxLayout;
    placing->addWidget(mPlace);
    placing->addWidget(mSuggest);
    layout->addWidget(mReach);
    layout->addLayout(placing);
    layout->addLayout(obstacles);
    layout->addWidget(mTask);
    layout->addStretch(1);

    connect(mRobot, QOverload<int>::of(&QComboBox::activated), this, [this](int i) { chooseRobot(i); });
    connect(mPlace, &QPushButton::clicked, this, &RobotPanel::placeBeside);
    connect(mSuggest, &QPushButton::clicked, this, &RobotPanel::placementRequested);
    connect(mCompare, qOverload<int>(&QComboBox::activated), this, &RobotPanel::comparisonRequested);
    connect(mSolve, &QPushButton::clicked, this, &RobotPanel::solve);
    connect(mTask, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Task"), QString(), tr("Task sequences (*.json)"));
        if (!path.isEmpty()) openTask(path);
    });
    connect(mAddObstacle, &QPushButton::clicked, this, &RobotPanel::addObstacle);
    connect(mClearObstacles, &QPushButton::clicked, this, &RobotPanel::clearObstacles);
    connect(&mPreview, &RobotPreview::obstaclesChanged, this, &RobotPanel::refresh);
    connect(mSlider, &QSlider::valueChanged, &mPreview, &RobotPreview::setCurrent);
    connect(&mPreview, &RobotPreview::solved, this, &RobotPanel::refresh);
    connect(&mPreview, &RobotPreview::currentChanged, this, &RobotPanel::refresh);
    connect(&mDoc, &ProjectDocument::skillChanged, this, &RobotPanel::refresh);
    connect(&mPreview, &RobotPreview::robotChanged, this, &RobotPanel::showDrawnRobot);
    connect(&mPreview, &RobotPreview::robotChanged, this, &RobotPanel::refreshTool);
    refreshTool();
    refreshCompareBox();
    refresh();
}

void RobotPanel::refreshCompareBox()
{
    const int was = mCompare->currentIndex();
    QSignalBlocker quiet(mCompare);
    mCompare->clear();
    mCompare->addItem(tr("No comparison"));
    for (const auto& p : robotPresets()) mCompare->addItem(p.label, p.id);
    for (const auto& p : mLoaded) mCompare->addItem(p.label, p.id);
    mCompare->setCurrentIndex(std::clamp(was, 0, mCompare->count() - 1));
}

std::optional<RobotPreset> RobotPanel::comparedRobot(int index) const
{
    const std::vector<RobotPreset> presets = robotPresets();
    if (index <= 0) return std::nullopt;
    if (size_t(index - 1) < presets.size()) return presets[size_t(index - 1)];
    if (size_t(index - 1) - presets.size() < mLoaded.size()) return mLoaded[size_t(index - 1) - presets.size()];
    return std::nullopt;
}

void RobotPanel::refreshTool()
{
    mToolUpdating = true;
    mTip->clear();
    const bool editable = mPreview.hasRobot() && !mPreview.task();
    if (mPreview.hasRobot()) {
        const RobotPreset& p = mPreview.preset();
        std::vector<std::string> tips = tipCandidates(*mPreview.model());
        if (std::find(tips.begin(), tips.end(), p.tip) == tips.end()) tips.insert(tips.begin(), p.tip);
        for (const auto& t : tips) mTip->addItem(QString::fromStdString(t));
        mTip->setCurrentText(QString::fromStdString(p.tip));
        // R = Rz(yaw) Ry(pitch) Rx(roll), as URDF's rpy, each in (-180°, 180°] (Eigen's eulerAngles would
        // put the first in [0°, 180°] and show a turn of -90° about z as 90°, 180°, 180°).
        const Eigen::Matrix3d& R = p.tcp.R;
        const double rpy[3] = {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
        for (int k = 0; k < 3; ++k) {
            mOffset[k]->setValue(p.tcp.t[k] * 1000);
            mTurn[k]->setValue(rpy[k] * 180 / M_PI);
        }
    }
    mTip->setEnabled(editable);
    for (int k = 0; k < 3; ++k) {
        mOffset[k]->setEnabled(editable);
        mTurn[k]->setEnabled(editable);
    }
    mToolUpdating = false;
}

void RobotPanel::toolEdited()
{
    if (mToolUpdating || !mPreview.hasRobot()) return;
    const double d = M_PI / 180;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(mTurn[2]->value() * d, Vec3::UnitZ()) *
                               Eigen::AngleAxisd(mTurn[1]->value() * d, Vec3::UnitY()) *
                               Eigen::AngleAxisd(mTurn[0]->value() * d, Vec3::UnitX()))
                                  .toRotationMatrix();
    const Pose tcp{R, Vec3(mOffset[0]->value(), mOffset[1]->value(), mOffset[2]->value()) / 1000};
    setTool(mTip->currentText().toStdString(), tcp);
}

bool RobotPanel::setTool(const std::string& tip, const Pose& tcp)
{
    if (!mPreview.hasRobot()) return false;
    if (!tryOrSay(mStatus, [&] { mPreview.setTool(tip, tcp); })) {
        refreshTool();  // back to the tool the robot has
        return false;
    }
    // A loaded URDF remembers its tool when chosen again, and its entry names the link.
    for (auto& p : mLoaded)
        if (p.id == mPreview.preset().id) {
            p.tip = tip;
            p.tcp = tcp;
            const int index = mRobot->findData(p.id);
            if (index > 0) mRobot->setItemText(index, p.label + QStringLiteral(" (") + QString::fromStdString(tip) + QStringLiteral(")"));
        }
    mStatus->setText(tr("Tool on %1: solve again to see the skill with it.").arg(QString::fromStdString(tip)));
    return true;
}

int RobotPanel::loadItem() const { return mRobot->count() - 1; }

bool RobotPanel::chooseRobot(int index)
{
    if (index == loadItem()) {  // the last item asks for a file; cancelled, the box names the robot drawn again
        const QString path = QFileDialog::getOpenFileName(this, tr("Load URDF"), QString(), tr("Robot descriptions (*.urdf)"));
        if (path.isEmpty()) {
            showDrawnRobot();
            return false;
        }
        const bool loaded = loadUrdfAsking(path);
        if (!loaded) showDrawnRobot();
        return loaded;
    }
    if (index <= 0 || index >= loadItem()) return false;
    if (mRobot->itemData(index, Qt::UserRole + 1).toString() == QLatin1String("task")) return true;  // shown already
    mRobot->setCurrentIndex(index);
    // By id: the entries are the presets, the URDFs loaded, and a task's robot while it is shown.
    const QString id = mRobot->itemData(index).toString();
    const RobotPreset* found = nullptr;
    static const auto presets = robotPresets();
    for (const auto& p : presets)
        if (p.id == id) found = &p;
    for (const auto& p : mLoaded)
        if (p.id == id) found = &p;
    if (!found) return false;
    const RobotPreset preset = *found;
    if (!tryOrSay(mStatus, [&] { mPreview.setRobot(preset); })) return false;
    placeBeside();
    return true;
}

bool RobotPanel::loadUrdfAsking(const QString& path)
{
    RobotModel model;
    if (!tryOrSay(mStatus, [&] { model = nss::loadUrdf(path.toStdString()); })) return false;
    const std::vector<std::string> packagePaths = askForPackageFolder(model);
    if (!packagePaths.empty() && !tryOrSay(mStatus, [&] { model = nss::loadUrdf(path.toStdString(), {packagePaths}); }))
        return false;
    const std::vector<std::string> tips = tipCandidates(model);
    std::string tip;
    if (tips.size() > 1) {
        QStringList items;
        for (const auto& t : tips) items << QString::fromStdString(t);
        bool ok = false;
        const QString chosen = QInputDialog::getItem(this, tr("Load URDF"), tr("Tip link (the hand; its offset and turn are set "
                                                                              "in the panel):"),
                                                     items, 0, false, &ok);
        if (!ok) return false;
        tip = chosen.toStdString();
    }
    return addUrdf(path, model, tip, packagePaths);
}

bool RobotPanel::loadUrdf(const QString& path, const std::string& tip, const std::vector<std::string>& packagePaths)
{
    RobotModel model;
    return tryOrSay(mStatus, [&] { model = nss::loadUrdf(path.toStdString(), {packagePaths}); }) &&
           addUrdf(path, model, tip, packagePaths);
}

std::vector<std::string> RobotPanel::askForPackageFolder(const RobotModel& model)
{
    // Only packages that were not found at all: a package found without one of its meshes is a missing
    // file (the robot panel lists it), not a folder to ask for.
    QStringList packages;
    for (const auto& w : model.warnings) {
        const QString why = QString::fromStdString(w);
        const int at = why.indexOf(QLatin1String("not found: no package '"));
        if (at < 0) continue;
        const QString name = why.mid(at + 23).section(QLatin1Char('\''), 0, 0);
        if (!name.isEmpty() && !packages.contains(name)) packages << name;
    }
    if (packages.isEmpty()) return {};
    const auto answer = QMessageBox::question(
        this, tr("Load URDF"),
        tr("The meshes of package %1 were not found (not under ROS_PACKAGE_PATH, AMENT_PREFIX_PATH or the URDF's "
           "folders). Choose the folder that holds the package?")
            .arg(packages.join(QStringLiteral(", "))));
    if (answer != QMessageBox::Yes) return {};
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder holding package %1").arg(packages.front()));
    if (dir.isEmpty()) return {};
    return {dir.toStdString()};
}

void RobotPanel::setWarnings(const QStringList& warnings)
{
    mWarnings->setVisible(!warnings.isEmpty());
    mWarnings->setText(warnings.isEmpty() ? QString() : tr("Not loaded as described:") + QStringLiteral("\n• ") +
                                                            warnings.join(QStringLiteral("\n• ")));
}

QString RobotPanel::warningsText() const { return mWarnings->text(); }

bool RobotPanel::addUrdf(const QString& path, const RobotModel& model, const std::string& tip,
                         const std::vector<std::string>& packagePaths)
{
    RobotPreset preset;
    if (!tryOrSay(mStatus, [&] { preset = presetFromUrdf(path, model, tip); })) return false;
    preset.packagePaths = packagePaths;
    const QString text = preset.label + QStringLiteral(" (") + QString::fromStdString(preset.tip) + QStringLiteral(")");
    // The same file loaded again replaces its entry: one entry per URDF, its path in the tooltip.
    int index = mRobot->findData(preset.id);
    auto known = std::find_if(mLoaded.begin(), mLoaded.end(), [&](const RobotPreset& p) { return p.id == preset.id; });
    if (known != mLoaded.end()) *known = preset;
    else mLoaded.push_back(preset);
    refreshCompareBox();
    if (index <= 0) {
        index = loadItem();
        mRobot->insertItem(index, text, preset.id);
    }
    mRobot->setItemText(index, text);
    mRobot->setItemData(index, QDir::toNativeSeparators(QFileInfo(path).absoluteFilePath()), Qt::ToolTipRole);
    return chooseRobot(index);
}

QString RobotPanel::robotShown() const { return mRobot->currentText(); }

void RobotPanel::showDrawnRobot()
{
    // A task's robot has an entry of its own (before Load URDF…) while the task is shown.
    const int old = mRobot->findData(QStringLiteral("task"), Qt::UserRole + 1);
    if (old >= 0) mRobot->removeItem(old);
    QSignalBlocker block(mRobot);
    if (const TaskSequence* task = mPreview.task()) {
        const QString label = tr("Task %1: %2").arg(QFileInfo(QString::fromStdString(task->file)).fileName(),
                                                    QFileInfo(QString::fromStdString(task->robotFile)).completeBaseName());
        mRobot->insertItem(loadItem(), label, mPreview.preset().id);
        mRobot->setItemData(loadItem() - 1, QStringLiteral("task"), Qt::UserRole + 1);
        mRobot->setCurrentIndex(loadItem() - 1);
        return;
    }
    if (!mPreview.hasRobot()) return mRobot->setCurrentIndex(0);
    const int index = mRobot->findData(mPreview.preset().id);
    mRobot->setCurrentIndex(index > 0 ? index : 0);
}

void RobotPanel::placeBeside()
{
    if (auto at = mScene.fixedFrameWorld()) mPreview.placeBeside(*at);
    refresh();
}

void RobotPanel::solve()
{
    auto skill = mDoc.skill();
    auto at = mScene.fixedFrameWorld();
    if (!mPreview.hasRobot() || !skill || !skill->nullspace || !at) return refresh();
    mPreview.solve(skill->nullspace, *at, mCount->value());
    mStatus->setText(tr("Solving…"));
}

void RobotPanel::addObstacle()
{
    auto at = mScene.fixedFrameWorld();
    if (!mPreview.hasRobot() || !at) return refresh();
    mPreview.addObstacle(mPreview.obstacleBeside(*at));
    mStatus->setText(tr("Drag the obstacle in the 3D view: the pose re-solves around it"));
}

void RobotPanel::clearObstacles()
{
    mPreview.clearObstacles();
}

bool RobotPanel::openTask(const QString& path)
{
    if (!tryOrSay(mStatus, [&] { mPreview.playTask(std::make_shared<const TaskSequence>(readTaskSequence(path.toStdString()))); }))
        return false;
    mStatus->setText(tr("Solving the task's %1 steps…").arg(mPreview.task()->steps.size()));
    return true;
}

QString RobotPanel::status() const { return mStatus->text(); }

void RobotPanel::refresh()
{
    auto skill = mDoc.skill();
    const bool ready = mPreview.hasRobot() && skill && skill->nullspace && mScene.fixedFrameWorld();
    mPlace->setEnabled(mPreview.hasRobot() && mScene.fixedFrameWorld());
    mSuggest->setEnabled(ready && !mPreview.task());
    mSolve->setEnabled(ready);
    mAddObstacle->setEnabled(mPreview.hasRobot() && mScene.fixedFrameWorld() && !mPreview.task());
    mClearObstacles->setEnabled(!mPreview.obstacles().empty());
    const auto& sols = mPreview.solutions();
    mSlider->blockSignals(true);
    mSlider->setRange(0, std::max(0, int(sols.size()) - 1));
    mSlider->setValue(std::max(0, mPreview.current()));
    mSlider->setEnabled(sols.size() > 1);
    mSlider->blockSignals(false);
    if (!mPreview.hasRobot()) return mStatus->setText(tr("Choose a robot to preview the skill on it."));
    if (const TaskSequence* task = mPreview.task()) {
        if (mPreview.isRunning() || sols.empty()) return;
        int solved = 0;
        for (const auto& s : sols) solved += s.solved;
        const int i = std::max(0, mPreview.current());
        const RobotSolution& cur = sols[size_t(i)];
        mStatus->setText(tr("Task: %1 of %2 steps solved. Step %3, %4: %5")
                             .arg(solved)
                             .arg(task->steps.size())
                             .arg(i + 1)
                             .arg(QString::fromStdString(task->steps[size_t(i)].name))
                             .arg(cur.solved ? tr("solved") : tr("not solved: %1").arg(cur.reason)));
        return;
    }
    if (!ready) return mStatus->setText(tr("Fit a skill whose fixed body is tracked at this frame to solve it."));
    if (sols.empty()) return mStatus->setText(tr("Ready: sample and solve the skill's poses."));
    int solved = 0, bySearch = 0;
    for (const auto& s : sols) {
        solved += s.solved;
        bySearch += s.solved && s.bySearch;
    }
    const RobotSolution& cur = sols[size_t(std::max(0, mPreview.current()))];
    const QString searched = bySearch ? tr(" (%1 by the nullspace search)").arg(bySearch) : QString();
    mStatus->setText(tr("Solved %1 of %2%3. Pose %4: %5")
                         .arg(solved)
                         .arg(sols.size())
                         .arg(searched)
                         .arg(mPreview.current() + 1)
                         .arg(cur.solved ? (cur.bySearch ? tr("solved by the nullspace search") : tr("solved"))
                                         : tr("not solved: %1").arg(cur.reason)));
}

void RobotPanel::setReach(const ReachMap* map)
{
    mReach->setVisible(map != nullptr);
    if (!map) return mReach->clear();
    QStringList why;
    for (Reach r : {Reach::OutOfReach, Reach::JointLimits, Reach::Collision})
        if (const long n = map->count(r))
            why << tr("%1 %2").arg(ReachLegend::verdictText(r), percent(double(n) / double(std::max<size_t>(1, map->judged)), 0));
    const QString of = map->judged < map->points.size()
                           ? tr("%1 of %2 poses judged so far").arg(decimal(double(map->judged), 0), decimal(double(map->points.size()), 0))
                           : tr("%1 poses").arg(decimal(double(map->points.size()), 0));
    QString text = tr("Reach: %1 of %2").arg(percent(map->share(), 0), of);
    if (!why.isEmpty()) text += QStringLiteral(" (") + why.join(QStringLiteral(", ")) + QStringLiteral(")");
    // The most frequent reason the others fail, in the solver's words.
    const std::string most = mostFrequentReason(map->why());
    if (!most.empty()) mReach->setToolTip(tr("Most of the poses not reached: %1").arg(QString::fromStdString(most)));
    else mReach->setToolTip(QString());
    mReach->setText(text);
}

QString RobotPanel::reachText() const { return mReach->isVisible() || !mReach->text().isEmpty() ? mReach->text() : QString(); }

} // namespace nss::gui
