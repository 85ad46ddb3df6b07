#pragma once
// The editor's main window: the 3D view and timeline in the centre, the takes, fit and constraint
// panels docked, menus with shortcuts, recent files, drag and drop, autosave and recovery, and fits
// run off the GUI thread with progress and Cancel. Its definitions are split by what they do:
// main_window.cpp (construction, wiring, camera), _menus (menus and actions), _files (files,
// recent files, autosave), _docks (central view, docks and layout, status line), _skill (fitting).
#include "document/project_document.h"
#include "document/project_file.h"
#include "robot/reach_mapper.h"

#include <QFutureWatcher>
#include <QMainWindow>

#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;
class QMenu;

namespace nss::gui {

class SceneView;
class SceneBuilder;
class FitRunner;
class FitPanel;
class ConstraintPanel;
class TimelineWidget;
class TakesPanel;
class DemonstrationsPanel;
class ResidualLegend;
class RobotPreview;
class RobotPanel;
class ReachMapper;
class ReachLegend;
class RobotComparison;

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    ProjectDocument& document() { return mDoc; }
    SceneView* sceneView() const { return mView; }
    SceneBuilder& sceneBuilder() { return *mScene; }
    FitPanel* fitPanel() const { return mFitPanel; }
    ConstraintPanel* constraintPanel() const { return mConstraintPanel; }
    TimelineWidget* timeline() const { return mTimeline; }
    FitRunner& fitRunner() { return *mRunner; }
    RobotPreview& robotPreview() { return *mRobot; }
    RobotPanel* robotPanel() const { return mRobotPanel; }
    ReachMapper& reachMapper() { return *mMapper; }
    ReachLegend* reachLegend() const { return mReachLegend; }
    // Two robots side by side (Robot panel ▸ Compare with): the second robot's view, beside the first.
    RobotComparison* comparison() const { return mCompare; }
    bool compareWith(int index);  // compareBox()'s entry; false (status says why) when it cannot load
    // View ▸ Reach Map for this window, without changing the operator's remembered choice (render, tests).
    void setReachShown(bool on);
    // Suggest Placement: the robot moved (one undo step) to where it reaches the skill's poses best around
    // the fixed object (asynchronous; the status line says what it found).
    void suggestPlacement();
    bool isPlacing() const;
    DemonstrationsPanel* demonstrationsPanel() const { return mDemosPanel; }

    // Opens a take (.csv), object library or skill (.json) or project (.nssproj); errors go to a
    // dialog (or, when `quiet`, only to lastError()). Returns whether it opened.
    bool openFile(const QString& path, bool quiet = false);
    // What opening a take does when the project has one: ask (the default; `quiet` opens add), add
    // it, or open it alone in a new project.
    enum class SecondTake { Ask, Add, Alone };
    void setSecondTakeChoice(SecondTake choice) { mSecondTake = choice; }
    bool saveProjectAs(const QString& path);
    // File ▸ Export: the skill as SKILL.json, URDF virtual joints, a Task Space Region or MoveIt
    // constraints; false (with the reason shown) when there is no skill or the format cannot hold it.
    enum class ExportFormat { Skill, Urdf, Tsr, MoveIt };
    bool exportSkillAs(ExportFormat format, const QString& path, bool quiet = false);
    void startFit();
    // Skill > Detect Demonstrations: the found ranges are fitted, and they, the holds left out and the
    // fitted skill land as one undo step when the fit is done; when none are found nothing changes and
    // the status bar and panel say why.
    bool detectDemonstrations();
    // A threshold change from a panel: with a skill to re-select, it is fitted at once and the change and
    // the new skill land as one undo step; else the change alone. A fit that fails or is cancelled
    // changes nothing (the panels show the document's thresholds again).
    void changeThresholds(const Thresholds& thresholds);
    // What a re-fit does when it would drop constraint edits that the new fit has no place for (edits
    // of constraints it has again are carried over without asking): ask (the default), replace them,
    // or keep the skill as it is (the re-fit then changes nothing).
    enum class LostEdits { Ask, Replace, Keep };
    void setLostEditsChoice(LostEdits choice) { mLostEdits = choice; }
    // A rigid body NAME built from markers of the first take, added to the object library and built at
    // once: the project's library file, or when there is none the new file `newLibrary` (the operator
    // chose it: nothing is written beside the take unasked). Returns false, with the reason in the
    // status bar, and changes nothing when it cannot be built.
    bool makeMarkerBody(const QString& name, const QStringList& markers, const QString& newLibrary = QString());
    // Asks for the name of a rigid body made of these markers (three or more), and where to save a new
    // object library when the project has none, then makes it.
    void askMarkerBody(const QStringList& markers);
    TakesPanel* takesPanel() const { return mTakesPanel; }
    ResidualLegend* residualLegend() const { return mLegend; }
    // View > Reset Layout: the docks as they first were (the layout is otherwise kept between runs).
    void resetLayout();

signals:
    void takeLoaded(const QString& path);
    void loadFailed(const QString& message);

public:
    QString lastError() const { return mLastError; }
    QString statusMessage() const;  // the status bar's message
    // Takes larger than this are read off the GUI thread with a busy bar and Cancel (openFile then
    // returns at once and takeLoaded or loadFailed follows).
    void setBackgroundLoadThreshold(qint64 bytes) { mBackgroundLoad = bytes; }
    bool isLoading() const;
    void cancelLoading();
    // Where autosave writes (the application data folder).
    static QString autosavePath();
    // Offers to recover an autosave left by a session that did not close (called once at start).
    void offerRecovery();

protected:
    void closeEvent(QCloseEvent* e) override;
    bool event(QEvent* e) override;  // the docks' tab bars never cut a title
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    ProjectDocument mDoc;
    SceneView* mView;
    std::unique_ptr<SceneBuilder> mScene;
    FitRunner* mRunner;
    FitPanel* mFitPanel;
    ConstraintPanel* mConstraintPanel;
    TimelineWidget* mTimeline;
    TakesPanel* mTakesPanel;
    SecondTake mSecondTake = SecondTake::Ask;
    LostEdits mLostEdits = LostEdits::Ask;
    // What the running fit is for: its result lands as this action's one undo step.
    struct FitPurpose
    {
        enum Kind { Fit, Detect, Thresholds } kind = Fit;
        std::vector<FrameRange> segments;  // Detect: the demonstrations found
        std::vector<LeftOutHold> leftOut;  // Detect: the holds left out
        nss::gui::Thresholds thresholds;   // Thresholds: the new limits
        quint64 revision = 0;              // the document's revision it was started on
    };
    FitPurpose mPurpose;
    void startFitFor(FitPurpose purpose);
    void fitDidNotLand();  // a failed or cancelled fit: the panels show the document again
    bool mayDropEdits(const std::vector<std::string>& lost);  // asks, as mLostEdits says
    Thresholds mPendingThresholds;  // the last threshold change, fitted when mRefit fires
    QByteArray mDefaultLayout;
    ResidualLegend* mLegend;
    bool eventFilter(QObject* watched, QEvent* event) override;  // keeps the legend in the view's corner
    void refreshLegend();
    DemonstrationsPanel* mDemosPanel;
    QDockWidget* mDemosDock;
    RobotPreview* mRobot;
    RobotPanel* mRobotPanel;
    // The reach map (main_window_reach.cpp): what was asked last, the mapper, its legend, View ▸ Reach Map.
    ReachMapper* mMapper = nullptr;
    RobotComparison* mCompare = nullptr;
    QLabel* mFirstCaption = nullptr;  // over the main view while comparing: its robot and share
    ReachLegend* mReachLegend = nullptr;
    QAction* mReachAction = nullptr;
    ReachRequest mReachAsked;
    QFutureWatcher<std::optional<Placement>>* mPlacing = nullptr;
    bool reachShown() const;
    void requestReach();
    void refreshReach();
    QLabel* mStatus;
    QAction* mMakeMarkerBody = nullptr;  // Edit > Make Rigid Body from Markers (three or more selected)
    QProgressBar* mProgress;
    QPushButton* mCancel;
    QTimer *mAutosave, *mRefit;
    QMenu* mRecentMenu;
    QString mLastError;
    qint64 mBackgroundLoad = 32 << 20;
    struct Loaded
    {
        std::shared_ptr<const Recording> recording;
        QString error;
    };
    QFutureWatcher<Loaded>* mLoader;
    QString mLoadingPath;
    bool mLoadCancelled = false;
    void loadTakeInBackground(const QString& path);
    bool mHomed = false;
    Json mAutoCamera;  // where lookAtHandAndObject put the camera (the operator has not moved it while equal)

    // Construction, in order (each in the file of its part).
    void buildCentralView();   // the 3D view, its legend, the timeline and play button
    void buildDocks();         // the panels, each in a scrolling dock
    void buildStatusLine();    // message, progress bar and Cancel
    void connectTakeLoader();  // a take read in the background lands in the document
    void connectScene();       // document and robot changes rebuild the 3D scene
    void connectReach();       // main_window_reach.cpp: the reach map follows every edit
    void connectViewInput();   // drags and picks in the 3D view
    void connectFitting();     // panels ask for fits; the runner's progress and results
    void startAutosave();
    void buildMenus();
    void restoreLayout();      // the window's size and the docks as they were last time
    void sizeDocks();          // the docks' default widths and heights, as shares of the window
    void refreshTitle();
    void refreshRecent();
    void addRecent(const QString& path);
    void showError(const QString& message, bool quiet);
    bool maybeSave();
    bool save();
    void newProject();
    void openDialog();
    void saveAsDialog();
    void exportDialog(ExportFormat format);
    void autosave();
    void fitFinished(std::shared_ptr<const FitOutcome> outcome, FitRequest request);
    void homeCamera();          // View ▸ Home: everything loaded, seen across the approach
    void lookAtHandAndObject();  // View ▸ Look at Hand and Object: the two, close up
    Vec3 approachDirection() const;
    double cameraTurn() const;
    Vec3 clearSide() const;          // the side of the robot's reach its arm does not bulge to       // degrees towards the approach side the camera looks from  // from the fixed object to where the hand (or the robot) comes from
    // The robot's meshes that could not be found or read, in the status bar and the robot panel.
    void reportRobotWarnings();
    ViewState viewState(const QString& projectPath) const;  // robot paths relative to the project
};

} // namespace nss::gui
