// The editor's document, undo commands, panels and project files, under QT_QPA_PLATFORM=offscreen:
// open a take, fit, edit a constraint, undo/redo, save/reopen, bad files.
#include "gui_test_main.h"
#include "cut_text.h"
#include "same_json.h"
#include "../model/c3d_writer.h"
#include "../model/human_takes.h"

#include "document/fit_runner.h"
#include "document/project_file.h"
#include "panels/candidate_plot.h"
#include "panels/constraint_panel.h"
#include "panels/constraint_table_model.h"
#include "panels/demonstrations_panel.h"
#include "panels/fit_panel.h"
#include "panels/takes_panel.h"
#include "panels/timeline_widget.h"
#include "robot/reach_mapper.h"
#include "robot/robot_panel.h"
#include "robot/robot_presets.h"
#include "robot/robot_preview.h"
#include "undo/document_commands.h"
#include "viewport/manifold_mesh.h"
#include "viewport/scene_builder.h"
#include "window/editor_app.h"
#include "window/main_window.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_model.h"
#include "nullspace_studio/manifolds/coordinates.h"
#include "nullspace_studio/synth/synth.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QLabel>
#include <QLineEdit>
#include <QDoubleSpinBox>
#include <QMenuBar>
#include <QMessageBox>
#include <QTranslator>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>

#include <QAbstractButton>
#include <QProcess>
#include <QThread>

#include <csignal>
#include <fstream>
#include <random>
#include <sys/resource.h>

using namespace nss;
using namespace nss::gui;

namespace {

const QString kDemos = QStringLiteral(NSS_DEMOS);
const QString kObjects = QStringLiteral(NSS_OBJECTS) + "/objects.json";

bool waitForFit(MainWindow& w)
{
    QSignalSpy done(&w.fitRunner(), &FitRunner::finished);
    QSignalSpy failed(&w.fitRunner(), &FitRunner::failed);
    w.startFit();
    return (done.count() || done.wait(60000)) && failed.isEmpty();
}

// Detect Demonstrations, waiting until its fit has landed (or failed).
bool detectAndWait(MainWindow& w)
{
    QSignalSpy done(&w.fitRunner(), &FitRunner::finished);
    if (!w.detectDemonstrations()) return false;
    return done.count() || done.wait(60000);
}

using testing::sameJson;

int rowOf(const SkillState& s, ConstraintType t)
{
    for (size_t i = 0; i < s.constraints.size(); ++i)
        if (s.constraints[i].type == t) return int(i);
    return -1;
}

} // namespace

class TestDocument : public QObject
{
    Q_OBJECT
private slots:
    void fitsTheGraspAndListsEveryCandidate();
    void fileExportWritesTheSkillForRobotSoftware();
    void editingAConstraintMovesTheNullspaceAndUndoes();
    void theReachMapFollowsEditsAndSuggestPlacementMovesTheRobot();
    void theNullspaceSurfaceIsSmoothUpToItsBounds();
    void aContradictoryEditIsRefusedWithAReason();
    void dragsMergeIntoOneUndoStep();
    void thresholdEditReselectsAtOnce();
    void detectKeepsTheOperatorsEdits();
    void aRefitThatWouldDropAnEditAsksFirst();
    void thresholdsReselectRightAfterOpeningAProject();
    void timelineAddsAndRemovesDemonstrations();
    void aNarrowDemonstrationScrubsAndNeverCollapses();
    void theWheelChangesASpinBoxOnlyWithFocus();
    void typedFrameRangesRoundTripThroughAProject();
    void detectionThatFindsNothingChangesNothing();
    void theHoldsLeftOutAreListedAndTakenInOrOut();
    void aC3dTakeOpensAndItsMarkersMakeARigidBody();
    void theRobotBoxNamesTheRobotDrawn();
    void aSecondTakeIsAddedOrOpenedAlone();
    void projectRoundTripsThroughSaveAndOpen();
    void theRobotPreviewIsSavedWithTheProject();
    void aProjectSaveThatFailsLeavesTheOldFile();
    void aSaveKilledMidWayLeavesAWholeFileAndRecoveryOffersIt();
    void badFilesGiveOneLineErrorsAndChangeNothing();
    void aTakeCutShortOpensAndSaysWhatItMisses();
    void aBadFileOpensAnErrorDialog();
    void cancellingAFitKeepsTheSkill();
    void theEditorSpeaksGermanAndChinese();
    void noTextIsCutInThreeLanguages_data();
    void noTextIsCutInThreeLanguages();
    void theDemoProjectShowsItsFitReport();
    void theRobotPreviewSolvesTheSkillWhereTheCupIs();
    void theTeaTaskPlaysStepByStep_data();
    void theTeaTaskPlaysStepByStep();
    void anyUrdfLoadsAsTheRobot();
    void theToolIsSetInThePanelAndSavedWithTheProject();
    void largeTakesLoadInTheBackground();
};

namespace {

void openGrasp(MainWindow& w)
{
    QVERIFY2(w.openFile(kDemos + "/grasp.csv", true), qPrintable(w.lastError()));
    QVERIFY2(w.openFile(kObjects, true), qPrintable(w.lastError()));
    w.fitPanel()->fixedBox()->setCurrentText(QStringLiteral("Cup"));
    w.document().setFrames(QStringLiteral("Cup"), QStringLiteral("Hand"));
    QVERIFY(waitForFit(w));
}

} // namespace

void TestDocument::fitsTheGraspAndListsEveryCandidate()
{
    MainWindow w;
    openGrasp(w);
    auto skill = w.document().skill();
    QVERIFY(skill && skill->nullspace && skill->fit);
    QCOMPARE(QString::fromStdString(skill->fit->best()->model->name()), QStringLiteral("cylindrical"));
    QVERIFY(rowOf(*skill, ConstraintType::Concentric) >= 0);
    QVERIFY(rowOf(*skill, ConstraintType::Distance) >= 0);
    // Every candidate is listed, the chosen one among them; the plot has one bar each.
    const int n = int(candidateModelNames().size());
    QCOMPARE(w.fitPanel()->candidateTable()->rowCount(), n);
    QCOMPARE(int(w.fitPanel()->plot()->bars().size()), n);
    int chosen = 0;
    for (const auto& b : w.fitPanel()->plot()->bars()) chosen += b.chosen;
    QCOMPARE(chosen, 1);
    // Each bar says what it is, and a click on one selects its candidate in the table.
    CandidatePlot* plot = w.fitPanel()->plot();
    plot->resize(420, 200);
    const int last = n - 1;
    int x = 0;
    while (x < plot->width() && plot->barAt(QPointF(x, 150)) != last) ++x;
    QVERIFY(x < plot->width());
    const auto& bar = plot->bars()[size_t(last)];
    QVERIFY2(plot->describe(last).startsWith(bar.name + QStringLiteral(", %1 DoF: ").arg(bar.dof)), qPrintable(plot->describe(last)));
    QTest::mouseClick(plot, Qt::LeftButton, {}, QPoint(x + 1, 150));
    QCOMPARE(w.fitPanel()->candidateTable()->currentRow(), last);
    QCOMPARE(plot->barAt(QPointF(2, 150)), -1);  // the axis labels, not a bar
    // Detected demonstrations became the document's (editable) segments, in the same undo step.
    QVERIFY(!w.document().segments().empty());
    QCOMPARE(w.document().undoStack()->count(), 1);
    w.document().undoStack()->undo();
    QVERIFY(w.document().segments().empty());
    QVERIFY(!w.document().skill());
}

void TestDocument::theNullspaceSurfaceIsSmoothUpToItsBounds()
{
    MainWindow w;
    openGrasp(w);
    const auto skill = w.document().skill();
    // The view draws the tessellation, at the fixed frame.
    const auto fixed = w.sceneBuilder().fixedFrameWorld();
    QVERIFY(fixed);
    const ManifoldMesh drawn = tessellateManifold(*skill->nullspace, *fixed);
    QCOMPARE(w.sceneBuilder().manifoldGrid(), std::make_pair(drawn.rows, drawn.cols));
    QCOMPARE(w.sceneBuilder().manifoldPoints().size(), drawn.points.size());
    // The grasp's cylinder widened to a whole turn and 30 cm of height: no step of the surface longer
    // than 2 mm, and its edges on the bounds.
    Json j = skill->nullspace->toJson();
    j["coordinates"][0]["min"] = -M_PI;
    j["coordinates"][0]["max"] = M_PI;
    j["coordinates"][1]["min"] = -0.15;
    j["coordinates"][1]["max"] = 0.15;
    const auto wide = modelFromJson(j);
    const ManifoldMesh m = tessellateManifold(*wide, Pose{});
    QCOMPARE(m.moving, std::vector<int>({0, 1}));
    double longest = 0;
    for (int i = 0; i < m.rows; ++i)
        for (int k = 0; k < m.cols; ++k) {
            const Vec3& p = m.points[size_t(i * m.cols + k)];
            if (k + 1 < m.cols) longest = std::max(longest, (m.points[size_t(i * m.cols + k + 1)] - p).norm());
            if (i + 1 < m.rows) longest = std::max(longest, (m.points[size_t((i + 1) * m.cols + k)] - p).norm());
        }
    QVERIFY2(longest <= 0.002 + 1e-9, qPrintable(QString::number(longest * 1000) + " mm"));
    const double lo[2] = {-M_PI, -0.15}, hi[2] = {M_PI, 0.15};
    QVERIFY((m.points.front() - wide->fromCoordinates(lo).t).norm() < 1e-12);
    QVERIFY((m.points.back() - wide->fromCoordinates(hi).t).norm() < 1e-12);
    // The outline runs round the bounds once.
    QCOMPARE(manifoldOutline(m).size(), size_t(2 * (m.rows + m.cols) - 4));
}

void TestDocument::editingAConstraintMovesTheNullspaceAndUndoes()
{
    MainWindow w;
    openGrasp(w);
    auto before = w.document().skill();
    const int row = rowOf(*before, ConstraintType::Distance);
    ConstraintTableModel* model = w.constraintPanel()->model();
    const Constraint old = before->constraints[size_t(row)];
    // Raise the height range by 10 mm at both ends: every sample moves up the cup axis by that range.
    QVERIFY(model->setRange(row, old.min * 1000 + 10, old.max * 1000 + 10, false));
    auto after = w.document().skill();
    QVERIFY(after != before);
    QCOMPARE(after->constraints[size_t(row)].min, old.min + 0.010);
    Rng rng(3);
    const InferenceContext ctx = after->context();
    for (int i = 0; i < 200; ++i) {
        const Pose p = after->nullspace->sample(rng);
        for (const auto& c : after->constraints) QVERIFY2(violation(c, p, ctx) < 1e-6, describe(c).c_str());
    }
    // The old range's lowest 10 mm are no longer allowed.
    const Pose low = before->nullspace->fromCoordinates(std::vector<double>{before->nullspace->coordinates()[0].lo,
                                                                          before->nullspace->coordinates()[1].lo}.data());
    QVERIFY(violation(after->constraints[size_t(row)], low, ctx) > 0.005);
    QCOMPARE(w.document().undoStack()->undoText(), QStringLiteral("Edit Distance"));
    w.document().undoStack()->undo();
    QVERIFY(w.document().skill() == before);
    w.document().undoStack()->redo();
    QVERIFY(w.document().skill() == after);
    // Through the table as a user types: the edit role takes millimetres.
    QVERIFY(model->setData(model->index(row, ConstraintTableModel::Maximum), old.max * 1000 + 30, Qt::EditRole));
    QCOMPARE(w.document().skill()->constraints[size_t(row)].max, old.max + 0.030);
}

void TestDocument::theReachMapFollowsEditsAndSuggestPlacementMovesTheRobot()
{
    MainWindow w;
    openGrasp(w);
    w.setReachShown(true);
    QVERIFY(w.robotPanel()->chooseRobot(1));  // the UR5 beside the cup
    ReachMapper& mapper = w.reachMapper();
    QTRY_VERIFY_WITH_TIMEOUT(mapper.isFinished(), 60000);
    const auto first = mapper.map();
    QVERIFY(first->share() > 0.9);
    QVERIFY2(w.robotPanel()->reachText().contains(QStringLiteral("2,000 poses")), qPrintable(w.robotPanel()->reachText()));
    // A constraint edit: the map is judged again, for the poses of the new nullspace.
    const int row = rowOf(*w.document().skill(), ConstraintType::Distance);
    const Constraint old = w.document().skill()->constraints[size_t(row)];
    QVERIFY(w.constraintPanel()->model()->setRange(row, old.min * 1000 + 10, old.max * 1000 + 10, false));
    QTRY_VERIFY_WITH_TIMEOUT(mapper.isFinished() && mapper.map() != first, 60000);
    const NullspaceModel& edited = *w.document().skill()->nullspace;
    for (const ReachPoint& p : mapper.map()->points) {
        const PoseResidual r = edited.residual(p.pose);
        QVERIFY(r.translation < 1e-9 && r.rotation < 1e-9);
    }
    // The robot moved half a metre back from the cup: most of the skill is out of its reach...
    RobotPreview& robot = w.robotPreview();
    const Pose fixedInBase = robot.basePose().inverse() * *w.sceneBuilder().fixedFrameWorld();
    const Vec3 towards = Vec3(fixedInBase.t.x(), fixedInBase.t.y(), 0).normalized();
    Pose far = robot.basePose();
    far.t -= far.R * (0.5 * towards);
    robot.setBasePose(far);
    QTRY_VERIFY_WITH_TIMEOUT(mapper.isFinished() && mapper.map()->count(Reach::OutOfReach) > 0, 60000);
    const double away = mapper.map()->share();
    QVERIFY2(away < 0.5, qPrintable(QString::number(away)));
    // ...Suggest Placement brings it back within reach, as one undo step.
    const int steps = w.document().undoStack()->count();
    w.robotPanel()->suggestButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(!w.isPlacing() && w.document().undoStack()->count() == steps + 1, 120000);
    QCOMPARE(w.document().undoStack()->undoText(), QStringLiteral("Suggested Placement"));
    const Pose suggested = robot.basePose();
    QVERIFY((suggested.t - far.t).norm() > 0.05);
    QVERIFY((suggested.R * Vec3::UnitZ() - far.R * Vec3::UnitZ()).norm() < 1e-9);  // still upright
    QTRY_VERIFY_WITH_TIMEOUT(mapper.isFinished() && mapper.map()->share() > away + 0.3, 60000);
    QVERIFY2(w.robotPanel()->reachText().startsWith(QStringLiteral("Reach: ")), qPrintable(w.robotPanel()->reachText()));
    w.document().undoStack()->undo();
    QVERIFY((robot.basePose().t - far.t).norm() < 1e-12);
    QTRY_VERIFY_WITH_TIMEOUT(mapper.isFinished() && std::abs(mapper.map()->share() - away) < 1e-12, 60000);
    w.document().undoStack()->redo();
    QVERIFY((robot.basePose().t - suggested.t).norm() < 1e-12);
}

void TestDocument::aContradictoryEditIsRefusedWithAReason()
{
    MainWindow w;
    openGrasp(w);
    auto before = w.document().skill();
    const int row = rowOf(*before, ConstraintType::Distance);
    const int steps = w.document().undoStack()->count();
    QSignalSpy rejected(w.constraintPanel()->model(), &ConstraintTableModel::editRejected);
    QVERIFY(!w.constraintPanel()->model()->setRange(row, 50, 20, false));
    QCOMPARE(rejected.count(), 1);
    QVERIFY(w.constraintPanel()->message().contains(QStringLiteral("minimum")));
    QCOMPARE(w.document().undoStack()->count(), steps);
    QVERIFY(w.document().skill() == before);
    // A stand-off that puts the palm 5 m into the cup, or 5 m from it: refused, naming the constraint.
    QVERIFY(w.document().skill()->constraints[size_t(row)].fixed.name == "wall");
    for (const double mm : {-5000.0, 5000.0}) {
        QVERIFY(!w.constraintPanel()->model()->setRange(row, mm, mm, false));
        QVERIFY2(w.constraintPanel()->message().contains(QStringLiteral("contradictory constraints: Distance(Hand/palm, Cup/wall)")),
                 qPrintable(w.constraintPanel()->message()));
        QCOMPARE(w.document().undoStack()->count(), steps);
        QVERIFY(w.document().skill() == before);
    }
}

void TestDocument::dragsMergeIntoOneUndoStep()
{
    MainWindow w;
    openGrasp(w);
    auto before = w.document().skill();
    const int row = rowOf(*before, ConstraintType::Distance);
    const Constraint c = before->constraints[size_t(row)];
    const int steps = w.document().undoStack()->count();
    for (int k = 1; k <= 5; ++k) QVERIFY(w.constraintPanel()->model()->setRange(row, c.min * 1000, c.max * 1000 + k, true));
    QCOMPARE(w.document().undoStack()->count(), steps + 1);
    QCOMPARE(w.document().skill()->constraints[size_t(row)].max, c.max + 0.005);
    w.document().undoStack()->undo();
    QVERIFY(w.document().skill() == before);
}

void TestDocument::thresholdEditReselectsAtOnce()
{
    MainWindow w;
    openGrasp(w);
    // Far too tight a position limit for the demonstrator's scatter: the 2-DoF cylindrical grasp no
    // longer explains enough poses and a looser model is chosen, without a click.
    QCOMPARE(QString::fromStdString(w.document().skill()->fit->best()->model->name()), QStringLiteral("cylindrical"));
    QSignalSpy done(&w.fitRunner(), &FitRunner::finished);
    const int steps = w.document().undoStack()->count();
    w.fitPanel()->translationBox()->setValue(0.1);
    QVERIFY(done.wait(60000));
    QCOMPARE(w.document().thresholds().translationMm, 0.1);
    const CandidateFit* best = w.document().skill()->fit->best();
    QVERIFY(!best || best->model->dof() > 2);
    // One change, one undo step: it brings back the old limit and the old choice together.
    QCOMPARE(w.document().undoStack()->count(), steps + 1);
    QCOMPARE(w.document().undoStack()->undoText(), QStringLiteral("Change Thresholds"));
    w.document().undoStack()->undo();
    QCOMPARE(w.document().thresholds().translationMm, 8.0);
    QCOMPARE(QString::fromStdString(w.document().skill()->fit->best()->model->name()), QStringLiteral("cylindrical"));
}

// The grasp's stand-off Distance widened by 10 mm each way in the constraint table: an operator's edit.
static void widenTheDistance(MainWindow& w, int row)
{
    const Constraint old = w.document().skill()->constraints[size_t(row)];
    QVERIFY(w.constraintPanel()->model()->setRange(row, old.min * 1000 - 10, old.max * 1000 + 10, false));
}

void TestDocument::detectKeepsTheOperatorsEdits()
{
    MainWindow w;
    openGrasp(w);
    const int row = rowOf(*w.document().skill(), ConstraintType::Distance);
    widenTheDistance(w, row);
    const auto edited = w.document().skill();
    QVERIFY(edited->isEdited(size_t(row)));
    const auto segments = w.document().segments();
    const int steps = w.document().undoStack()->count();
    // Detect re-fits: the new fit has the same Distance, so the edit is carried over, not dropped.
    QVERIFY(detectAndWait(w));
    QCOMPARE(w.document().undoStack()->count(), steps + 1);
    QCOMPARE(w.document().undoStack()->undoText(), QStringLiteral("Detect Demonstrations"));
    const auto after = w.document().skill();
    QVERIFY(after != edited && after->fit);
    const int again = rowOf(*after, ConstraintType::Distance);
    QVERIFY(again >= 0);
    QCOMPARE(after->constraints[size_t(again)].min, edited->constraints[size_t(row)].min);
    QCOMPARE(after->constraints[size_t(again)].max, edited->constraints[size_t(row)].max);
    QVERIFY(after->isEdited(size_t(again)));
    QVERIFY2(w.statusMessage().contains(QStringLiteral("; 1 edited constraint")), qPrintable(w.statusMessage()));
    // One undo step brings back the demonstrations and the skill as they were before Detect.
    w.document().undoStack()->undo();
    QCOMPARE(w.document().skill(), edited);
    QCOMPARE(w.document().segments().size(), segments.size());
}

void TestDocument::aRefitThatWouldDropAnEditAsksFirst()
{
    MainWindow w;
    openGrasp(w);
    const int row = rowOf(*w.document().skill(), ConstraintType::Distance);
    widenTheDistance(w, row);
    const auto edited = w.document().skill();
    const int steps = w.document().undoStack()->count();
    // A 0.1 mm limit: the cylindrical model goes, and with it the edited Distance. Kept when asked:
    // nothing changes, the panel shows the old limit again.
    w.setLostEditsChoice(MainWindow::LostEdits::Keep);
    {
        QSignalSpy done(&w.fitRunner(), &FitRunner::finished);
        w.fitPanel()->translationBox()->setValue(0.1);
        QVERIFY(done.wait(60000));
    }
    QCOMPARE(w.document().skill(), edited);
    QCOMPARE(w.document().undoStack()->count(), steps);
    QCOMPARE(w.document().thresholds().translationMm, 8.0);
    QCOMPARE(w.fitPanel()->translationBox()->value(), 8.0);
    QVERIFY2(w.statusMessage().contains(QStringLiteral("Kept the skill as edited")), qPrintable(w.statusMessage()));
    // Replaced when the operator says so: one step, undone as one.
    w.setLostEditsChoice(MainWindow::LostEdits::Replace);
    {
        QSignalSpy done(&w.fitRunner(), &FitRunner::finished);
        w.fitPanel()->translationBox()->setValue(0.1);
        QVERIFY(done.wait(60000));
    }
    QCOMPARE(w.document().undoStack()->count(), steps + 1);
    QVERIFY(w.document().skill() != edited);
    QCOMPARE(w.document().thresholds().translationMm, 0.1);
    w.document().undoStack()->undo();
    QCOMPARE(w.document().skill(), edited);
    QCOMPARE(w.fitPanel()->translationBox()->value(), 8.0);
}

void TestDocument::thresholdsReselectRightAfterOpeningAProject()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("grasp.nssproj"));
    {
        MainWindow w;
        openGrasp(w);
        QVERIFY(w.saveProjectAs(path));
    }
    MainWindow w;
    QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
    const auto fromFile = w.document().skill();
    QVERIFY(fromFile && !fromFile->fit);
    // The skill came from the file, without a live fit: a tighter limit still re-selects at once, so
    // the panel's share and the view's colours come from the same limits.
    QSignalSpy done(&w.fitRunner(), &FitRunner::finished);
    w.fitPanel()->translationBox()->setValue(0.1);
    QVERIFY(done.wait(60000));
    QVERIFY(w.document().skill()->fit);
    const CandidateFit* best = w.document().skill()->fit->best();
    QVERIFY(!best || best->model->dof() > 2);
    QCOMPARE(w.document().undoStack()->count(), 1);
    w.document().undoStack()->undo();
    QCOMPARE(w.document().skill(), fromFile);
    QCOMPARE(w.document().thresholds().translationMm, 8.0);
    QVERIFY(!w.document().isModified());
}

void TestDocument::timelineAddsAndRemovesDemonstrations()
{
    MainWindow w;
    openGrasp(w);
    const auto segs = w.document().segments();
    TimelineWidget* t = w.timeline();
    t->resize(800, 60);
    const Recording& rec = *w.document().takes().front().recording;
    const size_t free = *rec.indexOfFrame(rec.frames.front());  // the take's start is an approach, not a dwell
    t->removeSegmentAt(free);
    QCOMPARE(w.document().segments().size(), segs.size());
    t->addSegmentAt(free);
    QCOMPARE(w.document().segments().size(), segs.size() + 1);
    t->removeSegmentAt(free);
    QCOMPARE(w.document().segments().size(), segs.size());
    w.document().undoStack()->undo();
    QCOMPARE(w.document().segments().size(), segs.size() + 1);
    // Dragging an edge with the mouse is one undo step however far it goes.
    w.document().undoStack()->undo();
    const int steps = w.document().undoStack()->index();
    auto first = rec.indexOfFrame(segs.front().last);
    QVERIFY(first);
    const QPoint at(int(std::lround(t->xOfRow(*first))), 20);
    QTest::mousePress(t, Qt::LeftButton, {}, at);
    for (int dx = 4; dx <= 24; dx += 4) {
        QMouseEvent move(QEvent::MouseMove, at + QPoint(dx, 0), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(t, &move);
    }
    // While dragging, the timeline reads out the demonstration's frames.
    QVERIFY2(t->readout().contains(QStringLiteral("demonstration 1: frames %1-").arg(segs.front().first)), qPrintable(t->readout()));
    QTest::mouseRelease(t, Qt::LeftButton, {}, at + QPoint(24, 0));
    QCOMPARE(w.document().undoStack()->index(), steps + 1);
    // The keyboard steps the playhead: a frame, ten, a second, the ends.
    w.document().setCurrentRow(100);
    QTest::keyClick(t, Qt::Key_Right);
    QCOMPARE(w.document().currentRow(), size_t(101));
    QTest::keyClick(t, Qt::Key_Left, Qt::ShiftModifier);
    QCOMPARE(w.document().currentRow(), size_t(91));
    QTest::keyClick(t, Qt::Key_PageDown);
    QCOMPARE(w.document().currentRow(), size_t(91 + 120));
    QTest::keyClick(t, Qt::Key_End);
    QCOMPARE(w.document().currentRow(), rec.frameCount() - 1);
    QTest::keyClick(t, Qt::Key_Home);
    QCOMPARE(w.document().currentRow(), size_t(0));
    QVERIFY(w.document().segments().front().last > segs.front().last);
    QVERIFY2(t->readout().startsWith(QStringLiteral("frame ")), qPrintable(t->readout()));
}

void TestDocument::aNarrowDemonstrationScrubsAndNeverCollapses()
{
    MainWindow w;
    openGrasp(w);
    TimelineWidget* t = w.timeline();
    t->resize(1024, 60);
    const Recording& rec = *w.document().takes().front().recording;
    // A demonstration about 10 px wide, as a short hold is on a long take at 1024 px.
    const double perRow = (t->xOfRow(rec.frameCount() - 1) - t->xOfRow(0)) / double(rec.frameCount() - 1);
    const size_t r0 = rec.frameCount() / 2, k = size_t(std::ceil(10 / perRow));
    w.document().undoStack()->push(setSegmentsCommand(w.document(), {FrameRange{0, rec.frames[r0], rec.frames[r0 + k]}}, "narrow"));
    const std::vector<FrameRange> narrow = w.document().segments();
    const double xa = t->xOfRow(r0), xb = t->xOfRow(r0 + k);
    QVERIFY2(xb - xa < 12, qPrintable(QString::number(xb - xa)));
    // A click in its middle scrubs; a little travel does not grab an edge.
    const QPoint mid(int(std::lround((xa + xb) / 2)), 20);
    QTest::mousePress(t, Qt::LeftButton, {}, mid);
    QMouseEvent nudge(QEvent::MouseMove, mid + QPoint(3, 0), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(t, &nudge);
    QTest::mouseRelease(t, Qt::LeftButton, {}, mid + QPoint(3, 0));
    QCOMPARE(w.document().segments().front().first, narrow.front().first);
    QCOMPARE(w.document().segments().front().last, narrow.front().last);
    QVERIFY(std::abs(long(w.document().currentRow()) - long(r0 + k / 2)) <= long(k));
    // Its last edge dragged far past its first stops at the shortest hold, and the readout says so.
    const int steps = w.document().undoStack()->count();
    const QPoint edge(int(std::lround(xb)) + 1, 20);
    QTest::mousePress(t, Qt::LeftButton, {}, edge);
    for (int dx = 10; dx <= 120; dx += 10) {
        QMouseEvent move(QEvent::MouseMove, edge - QPoint(dx, 0), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(t, &move);
    }
    QVERIFY2(t->readout().contains(QStringLiteral("as short as a hold may be")), qPrintable(t->readout()));
    QTest::mouseRelease(t, Qt::LeftButton, {}, edge - QPoint(120, 0));
    const FrameRange after = w.document().segments().front();
    QCOMPARE(after.first, narrow.front().first);
    const double seconds = double(after.last - after.first + 1) / rec.frameRate;
    QVERIFY2(seconds >= w.document().thresholds().minHoldS - 1e-9 && seconds < w.document().thresholds().minHoldS + 2 / rec.frameRate,
             qPrintable(QString::number(seconds)));
    QCOMPARE(w.document().undoStack()->count(), steps + 1);
}

void TestDocument::theWheelChangesASpinBoxOnlyWithFocus()
{
    MainWindow w;
    openGrasp(w);
    w.resize(1024, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QDoubleSpinBox* box = w.fitPanel()->translationBox();
    QVERIFY(box->isVisible());
    QCOMPARE(box->focusPolicy(), Qt::StrongFocus);
    auto wheel = [&](QWidget* on) {
        const QPoint at = on->rect().center();
        QWheelEvent e(at, on->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(on, &e);
    };
    // Scrolling the dock over the box leaves the limit alone (and gives the box no focus).
    w.fitPanel()->candidateTable()->setFocus();
    const int steps = w.document().undoStack()->count();
    wheel(box);
    QCOMPARE(box->value(), 8.0);
    QVERIFY(!box->hasFocus());
    QTest::qWait(400);
    QCOMPARE(w.document().undoStack()->count(), steps);
    // Clicked into, it takes the wheel as a spin box does.
    box->setFocus(Qt::MouseFocusReason);
    QVERIFY(box->hasFocus());
    wheel(box);
    QVERIFY(box->value() > 8.0);
    w.fitRunner().wait();
}

void TestDocument::typedFrameRangesRoundTripThroughAProject()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("typed.nssproj"));
    {
        MainWindow w;
        QVERIFY2(w.openFile(kDemos + "/grasp.csv", true), qPrintable(w.lastError()));
        w.document().setFrames(QStringLiteral("Cup"), QStringLiteral("Hand"));
        DemonstrationsPanel* p = w.demonstrationsPanel();
        const Recording& rec = *w.document().takes().front().recording;
        const int64_t f0 = rec.frames.front();
        // Pasted in --frames syntax: one undo step, sorted, shown as rows.
        const int steps = w.document().undoStack()->count();
        QVERIFY2(p->applyRanges(QStringLiteral("%1-%2, %3-%4").arg(f0 + 400).arg(f0 + 480).arg(f0 + 100).arg(f0 + 160)),
                 qPrintable(p->message()->text()));
        QCOMPARE(w.document().undoStack()->count(), steps + 1);
        QCOMPARE(w.document().segments().size(), size_t(2));
        QCOMPARE(w.document().segments().front().first, f0 + 100);
        QCOMPARE(p->table()->rowCount(), 2);
        QCOMPARE(p->table()->item(1, 1)->text(), QString::number(f0 + 400));
        // Typed into a cell.
        p->table()->item(0, 2)->setText(QString::number(f0 + 170));
        QCOMPARE(w.document().segments().front().last, f0 + 170);
        // Refused, with a reason, and nothing changed: not a number, past the take, first after last, no such take.
        const auto before = w.document().segments();
        const int count = w.document().undoStack()->count();
        p->table()->item(0, 1)->setText(QStringLiteral("soon"));
        QVERIFY(p->message()->text().contains(QStringLiteral("not a frame number")));
        QCOMPARE(p->table()->item(0, 1)->text(), QString::number(f0 + 100));
        QVERIFY(!p->applyRanges(QStringLiteral("%1-%2").arg(f0).arg(rec.frames.back() + 10)));
        QVERIFY(p->message()->text().contains(QStringLiteral("are not all in take 1")));
        QVERIFY(!p->applyRanges(QStringLiteral("%1-%2").arg(f0 + 50).arg(f0 + 20)));
        QVERIFY(!p->applyRanges(QStringLiteral("2:%1-%2").arg(f0).arg(f0 + 20)));
        QVERIFY(p->message()->text().contains(QStringLiteral("no take 2")));
        QVERIFY(!p->applyRanges(QStringLiteral("a while")));
        QCOMPARE(w.document().undoStack()->count(), count);
        QCOMPARE(w.document().segments().size(), before.size());
        // Removed, and added at the playhead.
        p->table()->selectRow(1);
        p->removeSelected();
        QCOMPARE(w.document().segments().size(), size_t(1));
        w.document().setCurrentRow(1200);
        p->addRange();
        QCOMPARE(w.document().segments().size(), size_t(2));
        p->minHold()->setValue(0.4);
        QVERIFY(w.saveProjectAs(path));
    }
    const auto saved = projectFromJson(Json::parse(std::ifstream(path.toStdString())), path.toStdString());
    QCOMPARE(saved.segments.size(), size_t(2));
    MainWindow w;
    QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
    QCOMPARE(w.document().segments().size(), size_t(2));
    for (size_t i = 0; i < 2; ++i) {
        QCOMPARE(w.document().segments()[i].first, saved.segments[i].first);
        QCOMPARE(w.demonstrationsPanel()->table()->item(int(i), 1)->text(), QString::number(saved.segments[i].first));
    }
    QCOMPARE(w.demonstrationsPanel()->minHold()->value(), 0.4);
}

void TestDocument::aC3dTakeOpensAndItsMarkersMakeARigidBody()
{
    QTemporaryDir dir;
    // Four markers on a turning cup, one of them hidden now and then.
    nss::test::C3dSpec s;
    s.labels = {"Cup:1", "Cup:2", "Cup:3", "Cup:4"};
    const Vec3 tpl[4] = {Vec3(40, 0, 0), Vec3(-20, 30, 10), Vec3(0, -25, 35), Vec3(10, 20, -30)};
    for (int f = 0; f < 240; ++f) {
        const Pose p{expSO3(Vec3(0, 0.01 * f, 0)), Vec3(300, 800 + f, -200)};
        std::vector<std::array<float, 4>> row;
        for (int k = 0; k < 4; ++k) {
            const Vec3 x = p.R * tpl[k] + p.t;
            row.push_back({float(x.x()), float(x.y()), float(x.z()), k == 3 && f % 9 == 0 ? -1.0f : 1.0f});
        }
        s.data.push_back(row);
    }
    const QString take = dir.filePath(QStringLiteral("cup.c3d"));
    nss::test::saveC3d(take.toStdString(), s);
    MainWindow w;
    QVERIFY2(w.openFile(take, true), qPrintable(w.lastError()));
    QCOMPARE(QString::fromStdString(w.document().takes().front().recording->format), QStringLiteral("c3d"));
    // The takes panel lists the markers; the view draws each, named for its tooltip.
    QTreeWidgetItemIterator it(w.takesPanel());
    QStringList listed;
    for (; *it; ++it)
        if (!(*it)->data(0, Qt::UserRole + 1).toString().isEmpty()) listed << (*it)->data(0, Qt::UserRole + 1).toString();
    QCOMPARE(listed, QStringList({"Cup:1", "Cup:2", "Cup:3", "Cup:4"}));
    // Too few markers, or one the take lacks: refused, nothing written.
    const QString library = dir.filePath(QStringLiteral("objects.json"));
    QVERIFY(!w.makeMarkerBody(QStringLiteral("Cup"), {"Cup:1", "Cup:2"}, library));
    QVERIFY(!w.makeMarkerBody(QStringLiteral("Cup"), {"Cup:1", "Cup:2", "Cup:9"}, library));
    QVERIFY(w.statusMessage().contains(QStringLiteral("marker 'Cup:9' is not in")));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("objects.json"))));
    // Nothing is written beside the take unless the operator chose where the new library goes.
    QVERIFY(!w.makeMarkerBody(QStringLiteral("Cup"), listed));
    QVERIFY(w.statusMessage().contains(QStringLiteral("Choose where to save the object library")));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("objects.json"))));
    // Four markers: the body exists in the take, and in the library file chosen for it.
    QVERIFY2(w.makeMarkerBody(QStringLiteral("Cup"), listed, library),
             qPrintable(w.statusMessage()));
    const BodyTrack* cup = w.document().takes().front().recording->body("Cup");
    QVERIFY(cup);
    size_t posed = 0;
    for (size_t f = 0; f < 240; ++f) posed += cup->valid(f);
    QCOMPARE(posed, size_t(240));
    const ObjectLibrary lib = readObjectLibrary(dir.filePath(QStringLiteral("objects.json")).toStdString());
    QCOMPARE(lib.objects.front().markers.size(), size_t(4));
    QVERIFY(w.document().frameChoices().contains(QStringLiteral("Cup")));
}

void TestDocument::fileExportWritesTheSkillForRobotSoftware()
{
    MainWindow w;
    QTemporaryDir dir;
    using F = MainWindow::ExportFormat;
    QVERIFY(!w.exportSkillAs(F::Urdf, dir.filePath("none.urdf"), true));  // nothing fitted yet
    QVERIFY(w.lastError().contains("fit one first"));
    QVERIFY(!QFileInfo::exists(dir.filePath("none.urdf")));
    QVERIFY2(w.openFile(kDemos + "/grasp.nssproj", true), qPrintable(w.lastError()));
    // The menu offers the four.
    QMenu* exportMenu = nullptr;
    for (QAction* a : w.menuBar()->actions())
        for (QAction* b : a->menu() ? a->menu()->actions() : QList<QAction*>())
            if (b->menu() && b->text().remove('&') == QStringLiteral("Export")) exportMenu = b->menu();
    QVERIFY(exportMenu);
    QCOMPARE(exportMenu->actions().size(), 4);
    QVERIFY(w.exportSkillAs(F::Skill, dir.filePath("g.skill.json"), true));
    QCOMPARE(QString::fromStdString(nss::readSkillFile(dir.filePath("g.skill.json").toStdString()).nullspace->name()),
             QStringLiteral("cylindrical"));
    // URDF: read back as a robot, the chain from the cup to the hand has the skill's two joints.
    QVERIFY2(w.exportSkillAs(F::Urdf, dir.filePath("g.urdf"), true), qPrintable(w.lastError()));
    QVERIFY2(w.statusMessage().contains("2 joints, exact"), qPrintable(w.statusMessage()));
    const nss::RobotModel robot = nss::loadUrdf(dir.filePath("g.urdf").toStdString());
    QCOMPARE(nss::makeChain(robot, "Cup", "Hand").dof(), 2);
    // The TSR holds the cylindrical grasp exactly; MoveIt's box does not, and says how far off it is.
    QVERIFY(w.exportSkillAs(F::Tsr, dir.filePath("g.tsr.json"), true));
    QVERIFY2(w.statusMessage().endsWith("(exact)"), qPrintable(w.statusMessage()));
    QCOMPARE(QString::fromStdString(nss::readJsonFile(dir.filePath("g.tsr.json").toStdString())["approximation"].get<std::string>()),
             QStringLiteral("exact"));
    QVERIFY(w.exportSkillAs(F::MoveIt, dir.filePath("g.yaml"), true));
    QVERIFY2(w.statusMessage().contains("outer approximation") && w.statusMessage().contains(" mm and "), qPrintable(w.statusMessage()));
    QVERIFY(QFile(dir.filePath("g.yaml")).size() > 200);
    // An unwritable place is an error, not a half-written file.
    QVERIFY(!w.exportSkillAs(F::Urdf, dir.filePath("missing/dir/g.urdf"), true));
    QVERIFY(!w.lastError().isEmpty());
}

void TestDocument::theRobotBoxNamesTheRobotDrawn()
{
    MainWindow w;
    RobotPanel* panel = w.robotPanel();
    QCOMPARE(panel->robotShown(), QStringLiteral("No robot"));
    QSignalSpy solved(&w.robotPreview(), &RobotPreview::solved);
    QVERIFY2(panel->openTask(QStringLiteral(NSS_TASKS) + "/tea/tea.ur5.json"), qPrintable(panel->status()));
    QVERIFY(solved.wait(120000));
    QVERIFY2(panel->robotShown().startsWith(QStringLiteral("Task tea.ur5.json")), qPrintable(panel->robotShown()));
    QVERIFY(panel->chooseRobot(1));  // a preset, after the task
    QCOMPARE(panel->robotShown(), robotPresets().front().label);
    QVERIFY(!panel->robotShown().startsWith(QStringLiteral("Task")));
    // Opening a project shows the project's own preview: the demo project has none.
    QVERIFY2(w.openFile(kDemos + "/grasp.nssproj", true), qPrintable(w.lastError()));
    QVERIFY(!w.robotPreview().hasRobot());
    QCOMPARE(panel->robotShown(), QStringLiteral("No robot"));
}

void TestDocument::aSecondTakeIsAddedOrOpenedAlone()
{
    MainWindow w;
    QVERIFY(w.openFile(kDemos + "/grasp.csv", true));
    w.setSecondTakeChoice(MainWindow::SecondTake::Alone);
    QVERIFY(w.openFile(kDemos + "/place.csv", true));
    QCOMPARE(w.document().takes().size(), size_t(1));
    QVERIFY(w.document().takes().front().path.endsWith(QStringLiteral("place.csv")));
    w.setSecondTakeChoice(MainWindow::SecondTake::Add);
    QVERIFY(w.openFile(kDemos + "/grasp.csv", true));
    QCOMPARE(w.document().takes().size(), size_t(2));
}

void TestDocument::detectionThatFindsNothingChangesNothing()
{
    // Stills of about 0.2 s only: no holds to find.
    QTemporaryDir dir;
    SynthOptions o;
    o.holdMinS = o.holdMaxS = 0.06;
    o.demonstrations = 8;
    SynthTake take = synthesizeSkill("move", o);
    const QString csv = dir.filePath(QStringLiteral("stills.csv"));
    writeMotiveCsv(csv.toStdString(), take.recording);
    MainWindow w;
    QVERIFY2(w.openFile(csv, true), qPrintable(w.lastError()));
    w.document().setFrames(QStringLiteral("Table"), QStringLiteral("Cup"));
    const int steps = w.document().undoStack()->count();
    QVERIFY(!w.detectDemonstrations());
    QCOMPARE(w.document().undoStack()->count(), steps);
    QVERIFY(w.document().segments().empty());
    // Said in the editor's words: what was seen, where to mark them; no command-line flag.
    const QString said = w.statusMessage();
    QVERIFY2(said.contains(QStringLiteral("shorter than the 0.25 s a hold needs")), qPrintable(said));
    QVERIFY2(said.contains(QStringLiteral("Demonstrations panel")), qPrintable(said));
    QVERIFY2(!said.contains(QStringLiteral("--")), qPrintable(said));
    QCOMPARE(w.demonstrationsPanel()->message()->text(), said);
    // A shorter hold accepted in the panel finds them, as one undo step, with their confidences.
    w.demonstrationsPanel()->minHold()->setValue(0.1);
    const int before = w.document().undoStack()->count();
    QVERIFY(detectAndWait(w));
    QCOMPARE(w.document().undoStack()->count(), before + 1);
    QVERIFY(w.document().segments().size() >= take.segments.size());
    QVERIFY(w.demonstrationsPanel()->table()->item(0, 4)->text() != QStringLiteral("–"));
    w.fitRunner().wait();
}

void TestDocument::theHoldsLeftOutAreListedAndTakenInOrOut()
{
    // Ten grasps, each followed by a rest somewhere else on the table: Detect takes the grasps and lists
    // the rests with why; one is taken in and out again (undoable), a demonstration taken out is listed;
    // the list comes back with the project.
    QTemporaryDir dir;
    human::Habits h;
    h.seed = 2;
    const human::Take take = human::perform("grasp", h);
    const QString csv = dir.filePath(QStringLiteral("rests.csv"));
    writeMotiveCsv(csv.toStdString(), take.recording);
    const QString path = dir.filePath(QStringLiteral("rests.nssproj"));
    int listed = 0;
    {
        MainWindow w;
        QVERIFY2(w.openFile(csv, true), qPrintable(w.lastError()));
        w.document().setFrames(QStringLiteral("Cup"), QStringLiteral("Hand"));
        QVERIFY(detectAndWait(w));
        DemonstrationsPanel* p = w.demonstrationsPanel();
        QCOMPARE(w.document().segments().size(), size_t(10));
        QTableWidget* out = p->leftOutTable();
        listed = out->rowCount();
        QVERIFY2(listed >= 9, qPrintable(QString::number(listed)));
        int rests = 0;
        for (int r = 0; r < listed; ++r) rests += out->item(r, 3)->text().contains(QStringLiteral("not explained by the cylindrical model"));
        QVERIFY2(rests >= 9, qPrintable(out->item(0, 3)->text()));
        // Taken in: one more demonstration, one row fewer, one undo step; undone, as it was.
        const int steps = w.document().undoStack()->count();
        out->selectRow(0);
        p->takeInSelected();
        QCOMPARE(w.document().segments().size(), size_t(11));
        QCOMPARE(out->rowCount(), listed - 1);
        QCOMPARE(w.document().undoStack()->count(), steps + 1);
        w.document().undoStack()->undo();
        QCOMPARE(w.document().segments().size(), size_t(10));
        QCOMPARE(out->rowCount(), listed);
        // A demonstration taken out is listed as such, and a double-click takes it back in.
        p->table()->selectRow(0);
        p->removeSelected();
        QCOMPARE(w.document().segments().size(), size_t(9));
        QCOMPARE(out->rowCount(), listed + 1);
        int taken = -1;
        for (int r = 0; r < out->rowCount(); ++r)
            if (out->item(r, 3)->text() == QStringLiteral("taken out by hand")) taken = r;
        QVERIFY(taken >= 0);
        emit out->cellDoubleClicked(taken, 1);
        QCOMPARE(w.document().segments().size(), size_t(10));
        QCOMPARE(out->rowCount(), listed);
        QVERIFY(w.saveProjectAs(path));
    }
    MainWindow w;
    QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
    QCOMPARE(w.document().segments().size(), size_t(10));
    QCOMPARE(w.demonstrationsPanel()->leftOutTable()->rowCount(), listed);
}

void TestDocument::projectRoundTripsThroughSaveAndOpen()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("grasp.nssproj"));
    Json saved;
    std::vector<Constraint> constraints;
    {
        MainWindow w;
        openGrasp(w);
        auto s = w.document().skill();
        const int row = rowOf(*s, ConstraintType::Distance);
        QVERIFY(w.constraintPanel()->model()->setRange(row, 25, 60, false));
        w.document().setCurrentRow(321);
        QVERIFY(w.saveProjectAs(path));
        QVERIFY(!w.document().isModified());
        saved = projectJson(w.document(), ViewState{321, Json(), Json(), QString()}, path);
        constraints = w.document().skill()->constraints;
    }
    MainWindow w;
    QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
    QCOMPARE(w.document().currentRow(), size_t(321));
    QCOMPARE(w.document().takes().size(), size_t(1));
    QCOMPARE(w.document().fixedFrame(), QStringLiteral("Cup"));
    Json reopened = projectJson(w.document(), ViewState{321, Json(), Json(), QString()}, path);
    QVERIFY2(sameJson(reopened, saved), "the reopened project differs from the saved one");
    const auto& c = w.document().skill()->constraints;
    QCOMPARE(c.size(), constraints.size());
    // Which constraints the operator edited comes back too (a re-fit carries them over).
    const int edited = rowOf(*w.document().skill(), ConstraintType::Distance);
    QVERIFY(w.document().skill()->isEdited(size_t(edited)));
    QVERIFY(!w.document().skill()->isEdited(size_t(rowOf(*w.document().skill(), ConstraintType::Concentric))));
    for (size_t i = 0; i < c.size(); ++i) {
        QCOMPARE(c[i].min, constraints[i].min);
        QCOMPARE(c[i].max, constraints[i].max);
    }
    QVERIFY(w.document().skill()->nullspace);
}

void TestDocument::theRobotPreviewIsSavedWithTheProject()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("grasp.nssproj"));
    Pose base, obstacle;
    {
        MainWindow w;
        openGrasp(w);
        QVERIFY(w.robotPanel()->chooseRobot(1));
        RobotPreview& preview = w.robotPreview();
        base = preview.basePose();
        base.t += Vec3(0.05, 0, -0.02);
        preview.setBasePose(base);
        w.robotPanel()->addObstacle();
        obstacle = preview.obstacles().at(0).pose;
        obstacle.t.x() += 0.1;
        preview.moveObstacle(0, obstacle, nullptr, {});
        QVERIFY(w.saveProjectAs(path));
    }
    {
        // Reopened: the same robot where it stood, the obstacle where it was moved.
        MainWindow w;
        QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
        const RobotPreview& preview = w.robotPreview();
        QVERIFY(preview.hasRobot());
        QCOMPARE(preview.preset().id, robotPresets().front().id);
        QVERIFY((preview.basePose().t - base.t).norm() < 1e-9);
        QVERIFY(angleBetween(preview.basePose().R * Vec3::UnitZ(), base.R * Vec3::UnitZ()) < 1e-9);
        QCOMPARE(preview.obstacles().size(), size_t(1));
        QVERIFY((preview.obstacles()[0].pose.t - obstacle.t).norm() < 1e-9);
        QVERIFY((preview.obstacles()[0].shape.size - Vec3(0.06, 0.06, 0.3)).norm() < 1e-12);
        // A URDF loaded by the operator is saved by its path (relative to the project) and tip.
        QVERIFY2(w.robotPanel()->loadUrdf(robotsDirectory() + "/ur5/ur5.urdf", "tool0"), qPrintable(w.robotPanel()->status()));
        QVERIFY(w.saveProjectAs(path));
        const Json robot = readJsonFile(path.toStdString())["view"]["robot"];
        QVERIFY(QDir::isRelativePath(QString::fromStdString(robot.value("urdf", std::string("/")))));
        QCOMPARE(robot.value("tip", std::string()), std::string("tool0"));
    }
    {
        MainWindow w;
        QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
        QVERIFY(w.robotPreview().preset().id.startsWith(QLatin1String("urdf:")));
        QCOMPARE(w.robotPreview().chain()->dof(), 6);
    }
    // A robot section that is wrong: the project opens, the status says what was not restored.
    Json j = readJsonFile(path.toStdString());
    j["view"]["robot"] = {{"robot", "ur5"}, {"base", {1, 2, 3}}};
    {
        std::ofstream(path.toStdString()) << j.dump(2);
    }
    MainWindow w;
    QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
    QVERIFY(w.document().skill());
    QVERIFY2(w.statusMessage().contains(QStringLiteral("view.robot")) && w.statusMessage().contains(QStringLiteral("base")),
             qPrintable(w.statusMessage()));
    QVERIFY(!w.robotPreview().hasRobot());
}

void TestDocument::aProjectSaveThatFailsLeavesTheOldFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.nssproj"));
    auto firstLine = [&] {
        std::ifstream in(path.toStdString());
        std::string line;
        std::getline(in, line);
        return QString::fromStdString(line);
    };
    {
        std::ofstream(path.toStdString()) << "previous contents\n";
    }
    ProjectDocument doc;
    doc.addTake(kDemos + "/grasp.csv");
    // A full disk: writes past 200 bytes fail (RLIMIT_FSIZE, its signal ignored, as ENOSPC would).
    {
        const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
        rlimit old{};
        getrlimit(RLIMIT_FSIZE, &old);
        rlimit small = old;
        small.rlim_cur = 200;
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        QString refused = QStringLiteral("(saved)");
        try {
            saveProject(doc, {}, path);
        } catch (const InputError& e) {
            refused = QString::fromStdString(e.message());
        }
        setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, oldHandler);
        QVERIFY2(refused.startsWith(path + ": cannot write"), qPrintable(refused));
        QCOMPARE(firstLine(), QStringLiteral("previous contents"));
    }
    // A read-only place: a folder without write permission, or (root ignores permissions) /proc.
    QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner);
    const bool root = QFileInfo(dir.path()).isWritable();
    const QString readOnly = root ? QStringLiteral("/proc/nss-test.nssproj") : path;
    QVERIFY_EXCEPTION_THROWN(saveProject(doc, {}, readOnly), InputError);
    QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    QCOMPARE(firstLine(), QStringLiteral("previous contents"));
    // A save into a folder that does not exist fails with the file's name and touches nothing.
    try {
        saveProject(doc, {}, dir.filePath(QStringLiteral("missing/p.nssproj")));
        QFAIL("saving into a missing folder succeeded");
    } catch (const InputError& e) {
        QVERIFY(QString::fromStdString(e.message()).contains(QStringLiteral("missing/p.nssproj")));
    }
}

void TestDocument::aSaveKilledMidWayLeavesAWholeFileAndRecoveryOffersIt()
{
    // A process saving the project and its autosave over and over, killed (SIGKILL) at random moments:
    // each file is always a whole project, the last one saved or the one before.
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.nssproj")), autosave = MainWindow::autosavePath();
    QDir().mkpath(QFileInfo(autosave).absolutePath());
    std::mt19937 rng(11);
    for (int round = 0; round < 10; ++round) {
        QProcess saver;
        saver.start(QStringLiteral(NSS_SAVE_HELPER), {kDemos + "/grasp.nssproj", project, autosave});
        QVERIFY2(saver.waitForReadyRead(30000), qPrintable(saver.readAllStandardError()));
        QThread::usleep(1000 * (rng() % 120));
        saver.kill();
        QVERIFY(saver.waitForFinished(10000));
        QCOMPARE(saver.exitStatus(), QProcess::CrashExit);  // killed while saving, not finished
        for (const QString& f : {project, autosave}) {
            ProjectDocument doc;
            try {
                openProject(doc, f);
            } catch (const InputError& e) {
                QFAIL(qPrintable(QStringLiteral("round %1: %2").arg(round).arg(QString::fromStdString(e.message()))));
            }
            QCOMPARE(doc.takes().size(), size_t(1));
            QVERIFY(doc.skill() && doc.skill()->nullspace);
        }
    }
    // The next start offers the killed session's autosave, and recovers it.
    MainWindow w;
    QString offered;
    QTimer::singleShot(0, [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            offered = box->text();
            box->button(QMessageBox::Yes)->click();
        }
    });
    w.offerRecovery();
    QVERIFY2(offered.contains(QStringLiteral("Recover the unsaved changes to p.nssproj")), qPrintable(offered));
    QCOMPARE(w.document().takes().size(), size_t(1));
    QVERIFY(w.document().skill());
    QVERIFY(!QFileInfo::exists(autosave));
    // Recovered as the project it was, under its own name and path, with its changes still unsaved.
    QCOMPARE(w.document().filePath(), project);
    QVERIFY(w.document().isModified());
    QVERIFY2(w.windowTitle().contains(QStringLiteral("p.nssproj")), qPrintable(w.windowTitle()));
    QVERIFY(!w.windowTitle().contains(QStringLiteral("Untitled")));
}

void TestDocument::aTakeCutShortOpensAndSaysWhatItMisses()
{
    MainWindow w;
    const QString cut = QStringLiteral(NSS_TEST_DATA "/motive/cut_short.csv");
    QVERIFY2(w.openFile(cut, true), qPrintable(w.lastError()));
    QCOMPARE(w.document().takes().size(), size_t(1));
    QCOMPARE(w.document().takes().front().recording->frameCount(), size_t(1));
    QVERIFY2(w.statusMessage().contains(QStringLiteral("frames 2-190951 are missing")), qPrintable(w.statusMessage()));
    QVERIFY2(w.statusMessage().startsWith(cut), qPrintable(w.statusMessage()));
}

void TestDocument::badFilesGiveOneLineErrorsAndChangeNothing()
{
    MainWindow w;
    openGrasp(w);
    const Json before = projectJson(w.document(), {}, QString());
    QTemporaryDir dir;
    struct Case
    {
        QString name, text, expect;
    };
    const Case cases[] = {
        {"truncated.csv", QString::fromLatin1("Format Version,1.23,Export Frame Rate,120\n"), "truncated.csv:"},
        {"objects.json", "{\"objects\": [", "objects.json:1"},
        {"p.nssproj", "{\"format\": \"nullspace-studio.project\", \"version\": 9}", "unsupported project version 9"},
        {"q.nssproj", "{\"format\": \"nullspace-studio.project\", \"version\": 1, \"takes\": [{\"path\": \"nope.csv\"}]}",
         "nope.csv"},
        {"notes.txt", "hello", "not a take"},
        {"empty.csv", "", "empty file"},
        {"picture.csv", QString::fromLatin1("\x89PNG\r\n\x1a\n"), "not a take: a binary file (a PNG image)"},
    };
    for (const auto& c : cases) {
        const QString path = dir.filePath(c.name);
        {
            std::ofstream(path.toStdString()) << c.text.toStdString();
        }
        if (c.name == QLatin1String("picture.csv")) {  // a PNG renamed: its bytes, NULs included
            std::ofstream out(path.toStdString(), std::ios::binary);
            const char png[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\x01\0";
            out.write(png, sizeof png - 1);
        }
        QVERIFY(!w.openFile(path, true));
        QVERIFY2(w.lastError().contains(c.expect), qPrintable(w.lastError()));
        QVERIFY2(!w.lastError().contains('\n'), qPrintable(w.lastError()));
        if (!c.name.endsWith(QLatin1String(".nssproj")))
            QCOMPARE(QString::fromStdString(projectJson(w.document(), {}, QString()).dump()),
                     QString::fromStdString(before.dump()));
    }
    // With a take open, an empty file is refused at once: no "add it or open it alone?" first.
    QStringList asked;
    std::function<void()> answer = [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            asked << box->text();
            box->close();
        }
        if (asked.isEmpty()) QTimer::singleShot(20, answer);
    };
    QTimer::singleShot(20, answer);
    QVERIFY(!w.openFile(dir.filePath(QStringLiteral("empty.csv"))));
    QVERIFY2(asked.size() == 1 && asked.front().contains(QStringLiteral("empty file")), qPrintable(asked.join(" | ")));
}

void TestDocument::aBadFileOpensAnErrorDialog()
{
    MainWindow w;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.csv"));
    {
        std::ofstream(path.toStdString()) << "not,a,take\n1,2\n";
    }
    QString shown;
    QTimer::singleShot(0, [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            shown = box->text();
            box->accept();
        }
    });
    QVERIFY(!w.openFile(path, false));
    QVERIFY2(shown.contains(QStringLiteral("bad.csv")), qPrintable(shown));
}

void TestDocument::cancellingAFitKeepsTheSkill()
{
    MainWindow w;
    openGrasp(w);
    auto before = w.document().skill();
    QSignalSpy cancelled(&w.fitRunner(), &FitRunner::cancelled);
    w.startFit();
    w.fitRunner().cancel();
    QVERIFY(cancelled.count() || cancelled.wait(60000));
    QVERIFY(w.document().skill() == before);
}

void TestDocument::theEditorSpeaksGermanAndChinese()
{
    for (auto [file, menu] : {std::pair{"nullspace-studio_de.qm", "&Datei"}, std::pair{"nullspace-studio_zh_CN.qm", "文件(&F)"}}) {
        QTranslator t;
        QVERIFY2(t.load(QStringLiteral(":/i18n/") + file), file);
        QCoreApplication::installTranslator(&t);
        {
            MainWindow w;
            QVERIFY(!w.menuBar()->actions().isEmpty());
            QCOMPARE(w.menuBar()->actions().first()->text(), QString::fromUtf8(menu));
        }
        QCoreApplication::removeTranslator(&t);
    }
    // Qt's own catalogues too (Debian's qttranslations5-l10n), so standard buttons are not left in English.
    for (auto [locale, cancel] : {std::pair{"de", "Abbrechen"}, std::pair{"zh_CN", "取消"}}) {
        const auto installed = installTranslations(QLocale(QString::fromLatin1(locale)));
        QCOMPARE(int(installed.size()), 2);
        QDialogButtonBox box(QDialogButtonBox::Cancel);
        QVERIFY2(box.button(QDialogButtonBox::Cancel)->text().remove(QLatin1Char('&')).startsWith(QString::fromUtf8(cancel)),
                 qPrintable(box.button(QDialogButtonBox::Cancel)->text()));
        for (QTranslator* t : installed) QCoreApplication::removeTranslator(t), delete t;
    }
    // English, and a language without a catalogue of ours, count in English: "1 marker", "3 markers".
    for (const char* locale : {"en_US", "fr_FR", "C"}) {
        const auto installed = installTranslations(QLocale(QString::fromLatin1(locale)));
        QCOMPARE(QCoreApplication::translate("nss::gui::TakesPanel", "%n marker(s)", "", 1), QStringLiteral("1 marker"));
        QCOMPARE(QCoreApplication::translate("nss::gui::TakesPanel", "%n marker(s)", "", 3), QStringLiteral("3 markers"));
        for (QTranslator* t : installed) QCoreApplication::removeTranslator(t), delete t;
    }
}

void TestDocument::noTextIsCutInThreeLanguages_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QSize>("size");
    for (const char* language : {"en", "de", "zh_CN"})
        for (QSize size : {QSize(1024, 700), QSize(1600, 1000)})
            QTest::newRow(qPrintable(QStringLiteral("%1 %2x%3").arg(QString::fromLatin1(language)).arg(size.width()).arg(size.height())))
                << QString::fromLatin1(language) << size;
}

void TestDocument::noTextIsCutInThreeLanguages()
{
    QFETCH(QString, language);
    QFETCH(QSize, size);
    const auto installed = installTranslations(QLocale(language));
    const QLocale before;
    QLocale::setDefault(QLocale(language));
    QStringList cut;
    {
        MainWindow w;
        w.resetLayout();
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(w.openFile(kDemos + "/grasp.nssproj", true), qPrintable(w.lastError()));
        // The robot panel with a robot and its result, as the operator has it after a solve.
        QVERIFY(w.robotPanel()->chooseRobot(1));
        QSignalSpy solved(&w.robotPreview(), &RobotPreview::solved);
        w.robotPanel()->solve();
        QVERIFY(solved.wait(60000));
        // Every dock in front once.
        for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
            d->raise();
            QTest::qWait(50);
            for (const QString& c : testing::cutTexts(&w))
                if (!cut.contains(c)) cut << c;
        }
    }
    QLocale::setDefault(before);
    for (QTranslator* t : installed) QCoreApplication::removeTranslator(t), delete t;
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QLatin1Char('\n'))));
}

void TestDocument::theDemoProjectShowsItsFitReport()
{
    MainWindow w;
    QVERIFY2(w.openFile(kDemos + "/grasp.nssproj", true), qPrintable(w.lastError()));
    // Opened from a file, the skill has no live fit: the candidates come from its report.
    QVERIFY(w.document().skill() && !w.document().skill()->fit);
    QCOMPARE(w.fitPanel()->candidateTable()->rowCount(), int(candidateModelNames().size()));
    int chosen = 0;
    QString name;
    for (const auto& b : w.fitPanel()->plot()->bars())
        if (b.chosen) {
            ++chosen;
            name = b.name;
        }
    QCOMPARE(chosen, 1);
    QCOMPARE(name, QStringLiteral("cylindrical"));
    QCOMPARE(QString::fromStdString(w.document().skill()->nullspace->name()), QStringLiteral("cylindrical"));
    QVERIFY(!w.document().isModified());
}

void TestDocument::anyUrdfLoadsAsTheRobot()
{
    MainWindow w;
    QVERIFY2(w.openFile(kDemos + "/grasp.nssproj", true), qPrintable(w.lastError()));
    RobotPanel* panel = w.robotPanel();
    RobotPreview& preview = w.robotPreview();
    // The iCub's description has many chain ends: the longest (an arm with the torso) comes first.
    const auto tips = tipCandidates(loadUrdf((robotsDirectory() + "/icub/icub_upper_body.urdf").toStdString()));
    QVERIFY(tips.size() >= 2);
    // A UR5 loaded as a plain URDF (no preset): its chain found, placed within reach, the grasp solved.
    const int items = panel->robotBox()->count();
    QVERIFY2(panel->loadUrdf(robotsDirectory() + "/ur5/ur5.urdf"), qPrintable(panel->status()));
    QCOMPARE(panel->robotBox()->count(), items + 1);
    QCOMPARE(preview.chain()->dof(), 6);
    QVERIFY(w.sceneBuilder().robotShapeCount() > 3);
    QSignalSpy solved(&preview, &RobotPreview::solved);
    panel->solve();
    QVERIFY(solved.wait(60000));
    int ok = 0;
    for (const auto& s : preview.solutions()) ok += s.solved;
    QVERIFY2(ok >= int(preview.solutions().size()) * 8 / 10, qPrintable(panel->status()));
    qInfo("%s, tip %s: %s", qPrintable(preview.preset().label), preview.preset().tip.c_str(), qPrintable(panel->status()));
    // A file that is not a robot is named in the panel, and the robot shown stays.
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.urdf"));
    {
        std::ofstream(bad.toStdString()) << "<robot name='x'><link name='a'/><joint name='j' type='revolute'>\n";
    }
    QVERIFY(!panel->loadUrdf(bad));
    QVERIFY2(panel->status().contains(QStringLiteral("bad.urdf")), qPrintable(panel->status()));
    QCOMPARE(preview.chain()->dof(), 6);
}

void TestDocument::theToolIsSetInThePanelAndSavedWithTheProject()
{
    // Tip links as the upstream iCub names its chain ends: hands first, fingers next, sensors last.
    QCOMPARE(toolLikeness("r_hand_dh_frame"), 0);
    QCOMPARE(toolLikeness("tool0"), 0);
    QCOMPARE(toolLikeness("ee_link"), 0);
    QCOMPARE(toolLikeness("r_hand_thumb_tip"), 1);
    QCOMPARE(toolLikeness("r_hand_skin_12"), 2);
    QCOMPARE(toolLikeness("head_imu_0"), 2);
    QCOMPARE(toolLikeness("l_eye"), 2);
    QCOMPARE(toolLikeness("r_foot_dh_frame"), 2);
    const auto tips = tipCandidates(loadUrdf((robotsDirectory() + "/icub/icub_upper_body.urdf").toStdString()));
    QVERIFY(!tips.empty());
    QVERIFY2(QString::fromStdString(tips.front()).contains(QStringLiteral("hand")), tips.front().c_str());
    for (size_t i = 1; i < tips.size(); ++i) QVERIFY(toolLikeness(tips[i - 1]) <= toolLikeness(tips[i]));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tool.nssproj"));
    Pose hand0, tcp;
    {
        MainWindow w;
        QVERIFY2(w.openFile(kDemos + "/grasp.nssproj", true), qPrintable(w.lastError()));
        RobotPanel* panel = w.robotPanel();
        RobotPreview& preview = w.robotPreview();
        // The same URDF loaded twice is one entry, its path in the tooltip.
        const QString urdf = robotsDirectory() + "/ur5/ur5.urdf";
        const int items = panel->robotBox()->count();
        QVERIFY2(panel->loadUrdf(urdf), qPrintable(panel->status()));
        QVERIFY2(panel->loadUrdf(urdf), qPrintable(panel->status()));
        QCOMPARE(panel->robotBox()->count(), items + 1);
        QCOMPARE(panel->robotBox()->itemData(panel->robotBox()->currentIndex(), Qt::ToolTipRole).toString(),
                 QDir::toNativeSeparators(QFileInfo(urdf).absoluteFilePath()));
        QCOMPARE(panel->tipBox()->currentText(), QString::fromStdString(preview.preset().tip));
        hand0 = preview.handWorld();
        // A tool 12 cm along the tip's z, turned 90° about it: typed into the panel.
        auto* offsetZ = panel->findChildren<QDoubleSpinBox*>().at(2);
        QVERIFY(offsetZ->toolTip().contains(QStringLiteral("z axis")));
        offsetZ->setValue(120);
        auto* yaw = panel->findChildren<QDoubleSpinBox*>().at(5);
        QVERIFY(yaw->toolTip().contains(QStringLiteral("yaw")));
        yaw->setValue(90);
        tcp = preview.preset().tcp;
        QVERIFY((tcp.t - Vec3(0, 0, 0.12)).norm() < 1e-12);
        QVERIFY((tcp.R * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-9);
        const Pose hand = preview.handWorld();
        QVERIFY(std::abs((hand.t - hand0.t).norm() - 0.12) < 1e-9);
        QVERIFY(w.saveProjectAs(path));
    }
    MainWindow w;
    QVERIFY2(w.openFile(path, true), qPrintable(w.lastError()));
    const RobotPreset& p = w.robotPreview().preset();
    QVERIFY((p.tcp.t - tcp.t).norm() < 1e-9);
    QVERIFY((p.tcp.R - tcp.R).norm() < 1e-9);
    auto* offsetZ = w.robotPanel()->findChildren<QDoubleSpinBox*>().at(2);
    QCOMPARE(offsetZ->value(), 120.0);
    QCOMPARE(w.robotPanel()->findChildren<QDoubleSpinBox*>().at(5)->value(), 90.0);  // the yaw typed, not an equivalent
    // A turn of -90° about z reads back as yaw -90°, not as 90°, 180°, 180°.
    QVERIFY(w.robotPanel()->setTool(p.tip, Pose{rotAxis(Vec3::UnitZ(), -M_PI / 2), tcp.t}));
    QCOMPARE(w.robotPanel()->findChildren<QDoubleSpinBox*>().at(5)->value(), -90.0);
    QCOMPARE(w.robotPanel()->findChildren<QDoubleSpinBox*>().at(3)->value(), 0.0);
    // A link the robot does not have is refused with why, and the tool stays.
    const Pose kept = w.robotPreview().preset().tcp;
    QVERIFY(!w.robotPanel()->setTool("no_such_link", Pose{}));
    QVERIFY((w.robotPreview().preset().tcp.t - kept.t).norm() < 1e-9);
}

void TestDocument::theTeaTaskPlaysStepByStep_data()
{
    QTest::addColumn<QString>("task");
    QTest::newRow("UR5") << QStringLiteral("tea.ur5.json");
    QTest::newRow("iCub left arm and torso") << QStringLiteral("tea.icub.json");
}

void TestDocument::theTeaTaskPlaysStepByStep()
{
    QFETCH(QString, task);
    MainWindow w;
    RobotPanel* panel = w.robotPanel();
    RobotPreview& preview = w.robotPreview();
    QSignalSpy solved(&preview, &RobotPreview::solved);
    QVERIFY2(panel->openTask(QStringLiteral(NSS_TASKS) + "/tea/" + task), qPrintable(panel->status()));
    QVERIFY(solved.wait(120000));
    const TaskSequence& tea = *preview.task();
    QCOMPARE(preview.solutions().size(), tea.steps.size());
    QCOMPARE(panel->slider()->maximum(), int(tea.steps.size()) - 1);
    QVERIFY2(panel->status().contains(QStringLiteral("9 of 9 steps solved")), qPrintable(panel->status()));
    // Each step's joints put the step's constrained frame (the hand, or what it holds) in its skill's
    // nullspace where the step's fixed object stands.
    for (size_t i = 0; i < tea.steps.size(); ++i) {
        panel->slider()->setValue(int(i));
        QCOMPARE(preview.current(), int(i));
        QVERIFY2(panel->status().contains(QString::fromStdString(tea.steps[i].name)), qPrintable(panel->status()));
        const RobotSolution& s = preview.solutions()[i];
        const KinematicChain chain = stepChain(tea, *preview.model(), tea.steps[i]);
        const Pose relative = tea.steps[i].fixedPose.inverse() * forwardKinematics(chain, s.q);
        const PoseResidual r = tea.steps[i].skill->residual(relative);
        QVERIFY2(r.translation < 1e-3 && r.rotation < 1e-3, tea.steps[i].name.c_str());
    }
    QVERIFY(w.sceneBuilder().robotShapeCount() > 8);  // the robot, the task's table, the step's frames
    // The slider takes the keyboard one step at a time, and a click on its track goes there.
    QSlider* slider = panel->slider();
    slider->resize(400, 30);
    slider->setValue(4);
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(preview.current(), 5);
    QTest::keyClick(slider, Qt::Key_PageUp);
    QCOMPARE(slider->value(), 6);
    QTest::keyClick(slider, Qt::Key_Home);
    QCOMPARE(preview.current(), 0);
    QTest::mouseClick(slider, Qt::LeftButton, {}, QPoint(slider->width() / 2, slider->height() / 2));
    QVERIFY2(slider->value() >= 3 && slider->value() <= 5, qPrintable(QString::number(slider->value())));
    // A task file that is not one says so and leaves the panel usable.
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    {
        std::ofstream(bad.toStdString()) << "{\"robot\": \"r.urdf\", \"steps\": []}\n";
    }
    QVERIFY(!panel->openTask(bad));
    QVERIFY2(panel->status().startsWith(bad + ": "), qPrintable(panel->status()));
}

void TestDocument::theRobotPreviewSolvesTheSkillWhereTheCupIs()
{
    MainWindow w;
    QVERIFY2(w.openFile(kDemos + "/grasp.nssproj", true), qPrintable(w.lastError()));
    RobotPanel* panel = w.robotPanel();
    RobotPreview& preview = w.robotPreview();
    auto at = w.sceneBuilder().fixedFrameWorld();
    QVERIFY(at);
    for (int robot = 1; robot <= 3; ++robot) {
        QVERIFY2(panel->chooseRobot(robot), qPrintable(panel->status()));
        QVERIFY(w.sceneBuilder().robotShapeCount() > 3);  // links drawn
        QSignalSpy solved(&preview, &RobotPreview::solved);
        panel->solve();
        QVERIFY(solved.wait(60000));
        int ok = 0;
        const KinematicChain& chain = *preview.chain();
        for (const auto& s : preview.solutions()) {
            if (!s.solved) continue;
            ++ok;
            // The joints reach the reported pose, inside the limits, and it lies in the skill's nullspace
            // where the cup stands in the take.
            for (int k = 0; k < chain.dof(); ++k) {
                QVERIFY(s.q[k] >= chain.lower()[k] - 1e-9);
                QVERIFY(s.q[k] <= chain.upper()[k] + 1e-9);
            }
            const Pose world = preview.basePose() * forwardKinematics(chain, s.q);
            const Pose relative = at->inverse() * world;
            QVERIFY((relative.t - s.reached.t).norm() < 1e-6);
            const PoseResidual r = w.document().skill()->nullspace->residual(relative);
            QVERIFY2(r.translation < 1e-3 && r.rotation < 1e-3, qPrintable(preview.preset().label));
        }
        QVERIFY2(ok >= int(preview.solutions().size()) * 8 / 10,
                 qPrintable(QStringLiteral("%1: %2 of %3").arg(preview.preset().label).arg(ok).arg(preview.solutions().size())));
        QVERIFY(panel->status().contains(QStringLiteral("Solved")));
        // Stepping through the results moves the drawn robot.
        panel->slider()->setValue(1);
        QCOMPARE(preview.current(), 1);
    }
    // A box over the cup: no grasp can be solved, and the preview says why for every pose at once.
    {
        SceneObject box;
        box.name = "box";
        box.pose = *at;
        box.shape.kind = LinkShape::Box;
        box.shape.size = Vec3(0.3, 0.3, 0.3);
        preview.addObstacle(box);
        QSignalSpy solved(&preview, &RobotPreview::solved);
        preview.solve(w.document().skill()->nullspace, *at, 10);
        QVERIFY(solved.wait(60000));
        QCOMPARE(int(preview.solutions().size()), 10);
        for (const auto& s : preview.solutions()) {
            QVERIFY(!s.solved);
            QVERIFY2(s.reason.startsWith(QStringLiteral("blocked: ")) && s.reason.contains(QStringLiteral("- box)")), qPrintable(s.reason));
        }
        preview.clearObstacles();
    }
    // An edit moves the pose shown into the edited nullspace at once: the grasp band narrowed to 1 cm
    // just above where the hand is now (so the old pose is outside it).
    const auto before = w.document().skill();
    int height = -1;
    for (size_t i = 0; i < before->constraints.size(); ++i)
        if (before->constraints[i].type == ConstraintType::Distance && before->constraints[i].fixed.geometry.type == "plane") height = int(i);
    QVERIFY(height >= 0);
    const Constraint& band = before->constraints[size_t(height)];
    const Pose shown = at->inverse() * preview.basePose() * forwardKinematics(*preview.chain(), preview.currentJoints());
    const double h = (shown * band.constrained.geometry.point - band.fixed.geometry.point).dot(band.fixed.geometry.direction);
    QVERIFY(w.constraintPanel()->model()->setRange(height, (h + 0.005) * 1000, (h + 0.015) * 1000, false));
    QVERIFY(w.document().skill()->nullspace->residual(shown).translation > 0.004);
    const RobotSolution& followed = preview.solutions()[size_t(preview.current())];
    QVERIFY2(followed.solved, qPrintable(followed.reason));
    const Pose now = at->inverse() * preview.basePose() * forwardKinematics(*preview.chain(), followed.q);
    const PoseResidual inEdited = w.document().skill()->nullspace->residual(now);
    QVERIFY(inEdited.translation < 1e-3 && inEdited.rotation < 1e-3);
    // Three metres away the skill is out of reach, and the panel says so.
    preview.setBasePose(Pose{preview.basePose().R, preview.basePose().t + Vec3(3, 0, 0)});
    QSignalSpy solved(&preview, &RobotPreview::solved);
    panel->solve();
    QVERIFY(solved.wait(60000));
    for (const auto& s : preview.solutions()) QVERIFY(!s.solved);
    QVERIFY2(panel->status().contains(QStringLiteral("out of reach")), qPrintable(panel->status()));
}

void TestDocument::largeTakesLoadInTheBackground()
{
    MainWindow w;
    w.setBackgroundLoadThreshold(0);  // every take counts as large
    QSignalSpy loaded(&w, &MainWindow::takeLoaded);
    QVERIFY(w.openFile(kDemos + "/grasp.csv", true));
    QVERIFY(loaded.count() || loaded.wait(30000));
    QCOMPARE(w.document().takes().size(), size_t(1));
    // Cancel drops the take being read; the session keeps what it had.
    QVERIFY(w.openFile(kDemos + "/move.csv", true));
    QVERIFY(w.isLoading());
    w.cancelLoading();
    QTest::qWait(50);
    while (w.isLoading()) QTest::qWait(20);
    QTest::qWait(50);
    QCOMPARE(w.document().takes().size(), size_t(1));
    // A bad take read in the background still reports the file and line, and changes nothing.
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.csv"));
    {
        std::ofstream(bad.toStdString()) << "Format Version,1.23,Take Name,x,Export Frame Rate,120\nnot a header\n";
    }
    QSignalSpy failed(&w, &MainWindow::loadFailed);
    QTimer::singleShot(0, [] {});
    QTimer closer;
    connect(&closer, &QTimer::timeout, [] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) box->accept();
    });
    closer.start(20);
    QVERIFY(w.openFile(bad, true));
    QVERIFY(failed.count() || failed.wait(30000));
    QVERIFY2(failed.first().first().toString().contains(QStringLiteral("bad.csv")), qPrintable(failed.first().first().toString()));
    QCOMPARE(w.document().takes().size(), size_t(1));
}

NSS_GUI_TEST_MAIN(TestDocument)
#include "test_document.moc"
