#include "window/main_window.h"

#include "document/fit_runner.h"
#include "panels/constraint_panel.h"
#include "panels/fit_panel.h"
#include "panels/demonstrations_panel.h"
#include "panels/takes_panel.h"
#include "panels/timeline_widget.h"
#include "viewport/residual_legend.h"
#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "undo/document_commands.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"
#include "window/preferences_dialog.h"
#include "window/view_drag.h"

#include "nullspace_studio/fitting/marker_bodies.h"
#include "nullspace_studio/io/take_io.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/io/skill_file.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QScrollArea>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <fstream>

namespace nss::gui {
namespace {

constexpr int kMaxRecent = 8;

QString kindOf(const QString& path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext == QLatin1String("nssproj")) return QStringLiteral("project");
    if (ext == QLatin1String("csv") || ext == QLatin1String("c3d")) return QStringLiteral("take");
    if (ext == QLatin1String("json")) {
        // By the "format" field: our writers sort keys, so in a skill it follows its constraints, which
        // can run past any fixed-size head of the file. A file that is no JSON is the object library's
        // reader's to report.
        std::ifstream in(path.toStdString());
        const Json j = Json::parse(in, nullptr, false);
        if (j.is_object() && j.contains("format") && j["format"] == kSkillFormat) return QStringLiteral("skill");
        return QStringLiteral("objects");
    }
    return {};
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), mScene(std::make_unique<SceneBuilder>())
{
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/nullspace-studio.svg")));
    setAcceptDrops(true);
    mRunner = new FitRunner(this);

    mView = new SceneView;
    mLegend = new ResidualLegend(mView);
    mLegend->hide();
    mView->installEventFilter(this);
    mView->setScene(mScene->root());
    mTimeline = new TimelineWidget(mDoc);
    auto* play = new QPushButton;
    play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    play->setCheckable(true);
    play->setToolTip(tr("Play or pause the take (Space)"));
    connect(play, &QPushButton::toggled, mTimeline, &TimelineWidget::setPlaying);
    connect(mTimeline, &TimelineWidget::playingChanged, play, [play](bool on) {
        play->setChecked(on);
        play->setIcon(play->style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(play);
    bottom->addWidget(mTimeline, 1);
    auto* central = new QWidget;
    auto* cl = new QVBoxLayout(central);
    cl->setContentsMargins(0, 0, 0, 0);
    cl->addWidget(mView, 1);
    cl->addLayout(bottom);
    setCentralWidget(central);

    mTakesPanel = new TakesPanel(mDoc);
    mDemosPanel = new DemonstrationsPanel(mDoc);
    mRobot = new RobotPreview(this);
    mScene->setRobot(mRobot);
    mRobotPanel = new RobotPanel(mDoc, *mRobot, *mScene);
    mFitPanel = new FitPanel(mDoc);
    mConstraintPanel = new ConstraintPanel(mDoc);
    auto dock = [this](QWidget* w, const QString& title, const QString& name, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        // In a scroll area: a dock with less room than its panel wants scrolls, and never lies over
        // its neighbour (1024x700 screens).
        auto* scroll = new QScrollArea;
        scroll->setWidget(w);
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        d->setWidget(scroll);
        addDockWidget(area, d);
        return d;
    };
    QDockWidget* takesDock = dock(mTakesPanel, tr("Takes and Objects"), QStringLiteral("TakesDock"), Qt::LeftDockWidgetArea);
    mDemosDock = dock(mDemosPanel, tr("Demonstrations"), QStringLiteral("DemonstrationsDock"), Qt::LeftDockWidgetArea);
    tabifyDockWidget(takesDock, mDemosDock);
    takesDock->raise();
    QDockWidget* fitDock = dock(mFitPanel, tr("Fit"), QStringLiteral("FitDock"), Qt::RightDockWidgetArea);
    QDockWidget* constraintsDock =
        dock(mConstraintPanel, tr("Constraints"), QStringLiteral("ConstraintsDock"), Qt::RightDockWidgetArea);
    QDockWidget* robotDock = dock(mRobotPanel, tr("Robot"), QStringLiteral("RobotDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(constraintsDock, robotDock);
    constraintsDock->raise();
    resizeDocks({takesDock, fitDock}, {240, 440}, Qt::Horizontal);
    resizeDocks({fitDock, constraintsDock}, {560, 300}, Qt::Vertical);

    mStatus = new QLabel;
    mProgress = new QProgressBar;
    mProgress->setMaximumWidth(180);
    mProgress->setRange(0, 100);
    mProgress->hide();
    mCancel = new QPushButton(tr("Cancel"));
    mCancel->hide();
    statusBar()->addWidget(mStatus, 1);
    statusBar()->addPermanentWidget(mProgress);
    statusBar()->addPermanentWidget(mCancel);
    connect(mCancel, &QPushButton::clicked, mRunner, &FitRunner::cancel);
    connect(mCancel, &QPushButton::clicked, this, &MainWindow::cancelLoading);
    mLoader = new QFutureWatcher<Loaded>(this);
    connect(mLoader, &QFutureWatcher<Loaded>::finished, this, [this] {
        mProgress->hide();
        mCancel->hide();
        mProgress->setRange(0, 100);
        if (mLoadCancelled) return;
        const Loaded loaded = mLoader->result();
        const std::shared_ptr<const Recording> rec = loaded.recording;
        if (!rec) {
            emit loadFailed(loaded.error);
            return showError(loaded.error, false);
        }
        mDoc.addTake(mLoadingPath, rec);
        addRecent(mLoadingPath);
        mStatus->setText(rec->warnings.empty() ? tr("Opened %1").arg(QFileInfo(mLoadingPath).fileName())
                                               : QString::fromStdString(rec->warnings.back()));
        emit takeLoaded(mLoadingPath);
    });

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
    connect(mRobot, &RobotPreview::robotChanged, this, rebuildRobot);
    connect(mRobot, &RobotPreview::robotChanged, this, &MainWindow::reportRobotWarnings);  // after the rebuild drew it
    connect(mRobot, &RobotPreview::placementChanged, this, &MainWindow::homeCamera);
    connect(mRobot, &RobotPreview::placementChanged, this, rebuildRobot);
    connect(mRobot, &RobotPreview::currentChanged, this, rebuildRobot);
    // Dragging a handle, an obstacle, or with Ctrl the robot's hand (shared control).
    auto* drag = new ViewDrag(*mView, *mScene, mDoc, *mRobot, this);
    connect(mView, &SceneView::dragStarted, drag, &ViewDrag::start);
    connect(mView, &SceneView::dragMoved, drag, &ViewDrag::move);
    connect(mView, &SceneView::dragFinished, drag, &ViewDrag::finish);
    connect(drag, &ViewDrag::status, mStatus, &QLabel::setText);
    mView->setDescriber([drag](const QString& name) { return drag->describe(name); });
    connect(drag, &ViewDrag::constraintGrabbed, this, [this](int row) { mConstraintPanel->view()->selectRow(row); });
    connect(mRobot, &RobotPreview::obstaclesChanged, this, rebuildRobot);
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

    connect(mFitPanel, &FitPanel::fitRequested, this, &MainWindow::startFit);
    connect(mDemosPanel, &DemonstrationsPanel::detectRequested, this, &MainWindow::detectDemonstrations);
    connect(mTakesPanel, &TakesPanel::markerBodyRequested, this, &MainWindow::askMarkerBody);
    connect(mTakesPanel, &QTreeWidget::itemSelectionChanged, this,
            [this] {
                if (mMakeMarkerBody) mMakeMarkerBody->setEnabled(mTakesPanel->selectedMarkers().size() >= 3);
            });
    mRefit = new QTimer(this);
    mRefit->setSingleShot(true);
    mRefit->setInterval(250);
    connect(mRefit, &QTimer::timeout, this, &MainWindow::startFit);
    connect(mFitPanel, &FitPanel::thresholdsEditedByUser, this, [this] {
        if (mDoc.skill() && mDoc.skill()->fit) mRefit->start();  // immediate re-selection
    });
    connect(mRunner, &FitRunner::progress, mProgress, &QProgressBar::setValue);
    connect(mRunner, &FitRunner::finished, this, &MainWindow::fitFinished);
    connect(mRunner, &FitRunner::failed, this, [this](const QString& m) {
        mProgress->hide();
        mCancel->hide();
        showError(tr("The fit failed: %1").arg(m), false);
    });
    connect(mRunner, &FitRunner::cancelled, this, [this] {
        mProgress->hide();
        mCancel->hide();
        mStatus->setText(tr("Fit cancelled"));
    });

    mAutosave = new QTimer(this);
    mAutosave->setInterval(60 * 1000);
    connect(mAutosave, &QTimer::timeout, this, &MainWindow::autosave);
    mAutosave->start();

    buildMenus();
    QSettings settings;
    if (const QScreen* screen = QGuiApplication::primaryScreen()) resize(screen->availableSize() * 0.9);
    mDefaultLayout = saveState();  // for View > Reset Layout
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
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
    // The panels read the document, a member: they go first (QWidget deletes its children only after
    // the members are gone, and hiding them asks the table for its cells).
    qDeleteAll(findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(style()->standardIcon(QStyle::SP_FileIcon), tr("&New Project"), this, &MainWindow::newProject,
                    QKeySequence::New);
    QAction* open = file->addAction(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this,
                                    &MainWindow::openDialog, QKeySequence::Open);
    mRecentMenu = file->addMenu(tr("Open &Recent"));
    refreshRecent();
    file->addSeparator();
    QAction* save = file->addAction(style()->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save Project"), this,
                                    [this] { this->save(); }, QKeySequence::Save);
    file->addAction(tr("Save Project &As…"), this, &MainWindow::saveAsDialog, QKeySequence::SaveAs);
    QMenu* exportMenu = file->addMenu(tr("&Export"));
    exportMenu->addAction(tr("&Skill (SKILL.json)…"), this, [this] { exportDialog(ExportFormat::Skill); },
                          QKeySequence(Qt::CTRL | Qt::Key_E));
    exportMenu->addAction(tr("&URDF Joints…"), this, [this] { exportDialog(ExportFormat::Urdf); });
    exportMenu->addAction(tr("&Task Space Region (TSR)…"), this, [this] { exportDialog(ExportFormat::Tsr); });
    exportMenu->addAction(tr("&MoveIt Constraints…"), this, [this] { exportDialog(ExportFormat::MoveIt); });
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = mDoc.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcuts(QKeySequence::Undo);
    QAction* redo = mDoc.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    mMakeMarkerBody = edit->addAction(tr("Make Rigid &Body from Markers…"), this,
                                      [this] { askMarkerBody(mTakesPanel->selectedMarkers()); });
    mMakeMarkerBody->setToolTip(tr("Select three or more markers in the 3D view (Shift+click) or the Takes panel"));
    mMakeMarkerBody->setEnabled(false);
    edit->addSeparator();
    edit->addAction(tr("&Preferences…"), this, [this] { PreferencesDialog(this).exec(); }, QKeySequence::Preferences);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    view->addSeparator();
    // Each layer of the 3D view on its own; the choice is remembered.
    using Layer = SceneBuilder::Layer;
    QMenu* show = view->addMenu(tr("&Show"));
    const std::pair<Layer, QString> layers[] = {
        {Layer::Floor, tr("&Floor")},
        {Layer::Trails, tr("&Trails")},
        {Layer::Bodies, tr("&Bodies and Objects")},
        {Layer::Labels, tr("&Labels")},
        {Layer::Nullspace, tr("&Nullspace")},
        {Layer::Samples, tr("&Demonstrated and Sampled Poses")},
        {Layer::Handles, tr("Constraint &Handles")},
        {Layer::Robot, tr("&Robot")}};
    for (const auto& [layer, text] : layers) {
        QAction* a = show->addAction(text);
        a->setCheckable(true);
        const QString key = QStringLiteral("view/show/") + QString::fromStdString(mScene->layer(layer)->getName()).section(':', 1);
        a->setChecked(QSettings().value(key, true).toBool());
        mScene->setLayerVisible(layer, a->isChecked());
        connect(a, &QAction::toggled, this, [this, layer = layer, key](bool on) {
            mScene->setLayerVisible(layer, on);
            QSettings().setValue(key, on);
            mView->update();
        });
    }
    view->addSeparator();
    view->addAction(tr("&Reset Camera"), this, &MainWindow::homeCamera, QKeySequence(Qt::Key_Home));
    view->addAction(tr("Reset &Layout"), this, &MainWindow::resetLayout);

    QMenu* skill = menuBar()->addMenu(tr("&Skill"));
    QAction* fit = skill->addAction(tr("&Fit"), this, &MainWindow::startFit, QKeySequence(Qt::CTRL | Qt::Key_F));
    skill->addAction(tr("&Detect Demonstrations"), this, &MainWindow::detectDemonstrations);
    QAction* play = skill->addAction(tr("&Play"), this, [this] { mTimeline->setPlaying(!mTimeline->isPlaying()); },
                                     QKeySequence(Qt::Key_Space));
    play->setShortcutContext(Qt::WindowShortcut);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Nullspace Studio"), this, [this] {
        QMessageBox::about(this, tr("About Nullspace Studio"),
                           tr("<b>Nullspace Studio %1</b><p>Learn robot skills from human demonstrations as "
                              "geometric nullspaces.</p>")
                               .arg(QStringLiteral(NSS_VERSION)));
    });

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("MainToolBar"));
    bar->addAction(open);
    bar->addAction(save);
    bar->addSeparator();
    bar->addAction(undo);
    bar->addAction(redo);
    bar->addSeparator();
    fit->setIcon(QIcon(QStringLiteral(":/icons/fit.svg")));
    bar->addAction(fit);
}

void MainWindow::refreshTitle()
{
    const QString name = mDoc.filePath().isEmpty() ? tr("Untitled") : QFileInfo(mDoc.filePath()).fileName();
    setWindowTitle(tr("%1[*] — Nullspace Studio").arg(name));
    setWindowModified(mDoc.isModified());
}

void MainWindow::refreshRecent()
{
    mRecentMenu->clear();
    const QStringList files = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& f : files) mRecentMenu->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); })->setToolTip(f);
    mRecentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::addRecent(const QString& path)
{
    QSettings s;
    QStringList files = s.value(QStringLiteral("recentFiles")).toStringList();
    const QString abs = QFileInfo(path).absoluteFilePath();
    files.removeAll(abs);
    files.prepend(abs);
    while (files.size() > kMaxRecent) files.removeLast();
    s.setValue(QStringLiteral("recentFiles"), files);
    refreshRecent();
}

void MainWindow::showError(const QString& message, bool quiet)
{
    mLastError = message;
    mStatus->setText(message);
    if (!quiet) QMessageBox::warning(this, tr("Nullspace Studio"), message);
}

bool MainWindow::openFile(const QString& path, bool quiet)
{
    const QString kind = kindOf(path);
    QString notRestored;  // a part of a project's view that could not be restored (the rest opens)
    try {
        if (kind == QLatin1String("project")) {
            if (!quiet && !maybeSave()) return false;
            mRunner->cancel();
            mHomed = false;
            ViewState v = openProject(mDoc, path);
            notRestored = mRobotPanel->restoreState(v.robot, QFileInfo(path).absolutePath());
            if (v.camera.is_object()) {
                mView->setCameraJson(v.camera);
                mHomed = true;
            } else {
                homeCamera();
            }
        } else if (kind == QLatin1String("take")) {
            // A second take: added to the project (its demonstrations pooled) or opened alone, as asked.
            if (!mDoc.takes().empty()) {
                SecondTake choice = mSecondTake;
                if (choice == SecondTake::Ask && !quiet) {
                    QMessageBox box(QMessageBox::Question, tr("Open Take"),
                                    tr("%1 is a second take. Add it to this project (the fit pools the demonstrations of "
                                       "both), or open it alone in a new project?")
                                        .arg(QFileInfo(path).fileName()),
                                    QMessageBox::Cancel, this);
                    QPushButton* add = box.addButton(tr("Add to Project"), QMessageBox::AcceptRole);
                    QPushButton* alone = box.addButton(tr("Open Alone"), QMessageBox::AcceptRole);
                    box.exec();
                    choice = box.clickedButton() == add ? SecondTake::Add : box.clickedButton() == alone ? SecondTake::Alone
                                                                                                           : SecondTake::Ask;
                    if (choice == SecondTake::Ask) return false;  // cancelled
                }
                if (choice == SecondTake::Alone) {
                    if (!quiet && !maybeSave()) return false;
                    mRunner->cancel();
                    mDoc.clear();
                    mRobot->clear();
                    mHomed = false;
                }
            }
            if (QFileInfo(path).size() > mBackgroundLoad) {
                loadTakeInBackground(path);
                return true;
            }
            mDoc.addTake(path);
        } else if (kind == QLatin1String("objects")) {
            mDoc.setObjects(path);
        } else if (kind == QLatin1String("skill")) {
            auto skill = skillFromDocument(readJsonFile(path.toStdString()), path.toStdString());
            auto* macro = new QUndoCommand(tr("Open Skill"));
            setFramesCommand(mDoc, QString::fromStdString(skill->fixed.text()),
                             QString::fromStdString(skill->constrained.text()), macro);
            setSkillCommand(mDoc, skill, QString(), -1, macro);
            mDoc.undoStack()->push(macro);
        } else {
            showError(tr("%1: not a take (.csv), object library or skill (.json), or project (.nssproj)").arg(path), quiet);
            return false;
        }
    } catch (const InputError& e) {
        showError(QString::fromStdString(e.message()), quiet);
        return false;
    } catch (const std::exception& e) {
        showError(tr("%1: %2").arg(path, QString::fromStdString(e.what())), quiet);
        return false;
    }
    addRecent(path);
    mStatus->setText(notRestored.isEmpty() ? tr("Opened %1").arg(QFileInfo(path).fileName())
                                           : tr("Opened %1; not restored: %2").arg(QFileInfo(path).fileName(), notRestored));
    // A take cut short says what it misses (the reader's warning names the file and the frames).
    for (const auto& take : mDoc.takes())
        if (take.path == path && !take.recording->warnings.empty())
            mStatus->setText(QString::fromStdString(take.recording->warnings.back()));
    return true;
}

void MainWindow::loadTakeInBackground(const QString& path)
{
    cancelLoading();
    mLoader->waitForFinished();
    mLoadCancelled = false;
    mLoadingPath = path;
    mProgress->setRange(0, 0);  // busy: the reader streams without a known share done
    mProgress->show();
    mCancel->show();
    mStatus->setText(tr("Reading %1…").arg(QFileInfo(path).fileName()));
    mLoader->setFuture(QtConcurrent::run([path]() {
        Loaded l;
        try {
            l.recording = std::make_shared<const Recording>(readTake(path.toStdString()));
        } catch (const InputError& e) {
            l.error = QString::fromStdString(e.message());
        } catch (const std::exception& e) {
            l.error = path + QStringLiteral(": ") + QString::fromStdString(e.what());
        }
        return l;
    }));
}

bool MainWindow::isLoading() const { return mLoader->isRunning(); }

// The reader cannot stop half-way; Cancel drops what it returns and frees the window at once.
void MainWindow::cancelLoading()
{
    if (!mLoader->isRunning()) return;
    mLoadCancelled = true;
    mProgress->hide();
    mCancel->hide();
    mStatus->setText(tr("Loading cancelled"));
}

void MainWindow::openDialog()
{
    QSettings s;
    const QStringList files = QFileDialog::getOpenFileNames(
        this, tr("Open"), s.value(QStringLiteral("lastDir")).toString(),
        tr("Nullspace Studio files (*.nssproj *.csv *.c3d *.json);;Projects (*.nssproj);;Takes (*.csv *.c3d);;"
           "Object libraries and skills (*.json);;All files (*)"));
    for (const QString& f : files) {
        s.setValue(QStringLiteral("lastDir"), QFileInfo(f).absolutePath());
        openFile(f);
    }
}

QString MainWindow::statusMessage() const { return mStatus->text(); }

void MainWindow::reportRobotWarnings()
{
    QStringList warnings;
    for (const auto& w : mRobot->warnings()) warnings << QString::fromStdString(w);
    for (const auto& w : mScene->robotDrawing().warnings())
        if (!warnings.contains(QString::fromStdString(w))) warnings << QString::fromStdString(w);
    mRobotPanel->setWarnings(warnings);
    if (warnings.isEmpty()) return;
    mStatus->setText(warnings.size() == 1 ? warnings.front()
                                          : tr("%1 (and %2 more: see the Robot panel)").arg(warnings.front()).arg(warnings.size() - 1));
}

ViewState MainWindow::viewState(const QString& projectPath) const
{
    return ViewState{mDoc.currentRow(), mView->cameraJson(), mRobotPanel->stateJson(QFileInfo(projectPath).absolutePath())};
}

bool MainWindow::saveProjectAs(const QString& path)
{
    try {
        saveProject(mDoc, viewState(path), path);
    } catch (const InputError& e) {
        showError(QString::fromStdString(e.message()), false);
        return false;
    }
    mDoc.setFilePath(path);
    mDoc.undoStack()->setClean();
    QFile::remove(autosavePath());
    addRecent(path);
    mStatus->setText(tr("Saved %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool MainWindow::save()
{
    if (mDoc.filePath().isEmpty()) {
        saveAsDialog();
        return !mDoc.isModified();
    }
    return saveProjectAs(mDoc.filePath());
}

void MainWindow::saveAsDialog()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), mDoc.filePath(), tr("Projects (*.nssproj)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".nssproj");
    saveProjectAs(path);
}

void MainWindow::exportDialog(ExportFormat format)
{
    if (!mDoc.skill() || !mDoc.skill()->nullspace) return showError(tr("There is no skill to export yet: fit one first."), false);
    const QString filters[] = {tr("Skills (*.json)"), tr("URDF (*.urdf)"), tr("Task Space Regions (*.json)"), tr("MoveIt constraints (*.yaml)")};
    const QString suffixes[] = {QStringLiteral("skill.json"), QStringLiteral("urdf"), QStringLiteral("tsr.json"), QStringLiteral("yaml")};
    const int k = int(format);
    QString path = QFileDialog::getSaveFileName(this, tr("Export"), QString(), filters[k]);
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + suffixes[k];
    exportSkillAs(format, path);
}

bool MainWindow::exportSkillAs(ExportFormat format, const QString& path, bool quiet)
{
    auto skill = mDoc.skill();
    if (!skill || !skill->nullspace) {
        showError(tr("There is no skill to export yet: fit one first."), quiet);
        return false;
    }
    ExportLinks names;
    names.fixedLink = skill->fixed.text();
    names.constrainedLink = skill->constrained.text();
    QString how;
    try {
        std::string text;
        if (format == ExportFormat::Skill) {
            text = jsonText(skillDocument(*skill));
        } else if (format == ExportFormat::Urdf) {
            const ExportSummary e = skillUrdf(*skill->nullspace, names);
            text = e.text;
            how = e.joints == 1 ? tr("1 joint, exact") : tr("%1 joints, exact").arg(e.joints);
        } else {
            const ExportSummary e = format == ExportFormat::Tsr ? skillTsr(*skill->nullspace, names)
                                                                : skillMoveItConstraints(*skill->nullspace, names);
            text = e.text;
            how = e.exact ? tr("exact")
                          : tr("an outer approximation: its poses lie within %1 mm and %2° of the skill")
                                .arg(e.errorM * 1000, 0, 'f', 1)
                                .arg(e.errorRad * 180 / M_PI, 0, 'f', 1);
        }
        saveTextFile(path, text);
    } catch (const InputError& e) {
        showError(QString::fromStdString(e.message()), quiet);
        return false;
    } catch (const JobError& e) {
        showError(QString::fromStdString(e.what()), quiet);
        return false;
    }
    mStatus->setText(how.isEmpty() ? tr("Exported %1").arg(QFileInfo(path).fileName())
                                   : tr("Exported %1 (%2)").arg(QFileInfo(path).fileName(), how));
    return true;
}

bool MainWindow::maybeSave()
{
    if (!mDoc.isModified()) return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                             tr("The project has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == mView && event->type() == QEvent::Resize) mLegend->move(10, mView->height() - mLegend->height() - 10);
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::refreshLegend()
{
    const Thresholds t = mDoc.thresholds();
    mLegend->setThresholds(t.translationMm, t.rotationDeg);
    mLegend->setVisible(mDoc.skill() && mDoc.skill()->nullspace && !mDoc.takes().empty());
    mLegend->move(10, mView->height() - mLegend->height() - 10);
}

void MainWindow::resetLayout()
{
    restoreState(mDefaultLayout);
    for (QDockWidget* d : findChildren<QDockWidget*>()) d->setFloating(false), d->show();
    mStatus->setText(tr("The docks are back where they start"));
}

void MainWindow::newProject()
{
    if (!maybeSave()) return;
    mRunner->cancel();
    mDoc.clear();
    mRobot->clear();  // a new project starts without the robot of the last
    mHomed = false;
}

void MainWindow::startFit()
{
    if (mDoc.takes().empty()) return showError(tr("Open a take first."), true);
    FitRequest req;
    try {
        req = mDoc.fitRequest();
    } catch (const InputError& e) {
        return showError(QString::fromStdString(e.message()), false);
    } catch (const std::exception& e) {
        return showError(tr("Choose the fixed and constrained frames first (%1).").arg(QString::fromStdString(e.what())), true);
    }
    std::vector<std::shared_ptr<const Recording>> takes;
    for (const auto& t : mDoc.takes()) takes.push_back(t.recording);
    std::shared_ptr<const ObjectLibrary> objects;
    if (mDoc.objects()) objects = std::make_shared<const ObjectLibrary>(*mDoc.objects());
    mProgress->setValue(0);
    mProgress->show();
    mCancel->show();
    mStatus->setText(tr("Fitting…"));
    mRunner->start(std::move(takes), std::move(req), std::move(objects));
}

void MainWindow::askMarkerBody(const QStringList& markers)
{
    if (markers.size() < 3) return;
    // The name the markers share before their ':' (Motive's "Cup:Marker1"), else "Body".
    QString suggested = markers.front().section(':', 0, 0);
    for (const QString& m : markers)
        if (m.section(':', 0, 0) != suggested) suggested = QStringLiteral("Body");
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rigid Body from Markers"), tr("Name of the rigid body:"),
                                               QLineEdit::Normal, suggested, &ok);
    if (ok && !name.trimmed().isEmpty()) makeMarkerBody(name.trimmed(), markers);
}

bool MainWindow::makeMarkerBody(const QString& name, const QStringList& markers)
{
    if (mDoc.takes().empty()) {
        showError(tr("Open a take first."), true);
        return false;
    }
    const QString library = !mDoc.objectsPath().isEmpty()
                                ? mDoc.objectsPath()
                                : QFileInfo(mDoc.takes().front().path).absoluteDir().filePath(QStringLiteral("objects.json"));
    std::vector<std::string> names;
    for (const QString& m : markers) names.push_back(m.toStdString());
    try {
        addMarkerObject(library.toStdString(), name.toStdString(), names, *mDoc.takes().front().file);
        mDoc.setObjects(library);
    } catch (const InputError& e) {
        showError(QString::fromStdString(e.message()), true);
        return false;
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()), true);
        return false;
    }
    mStatus->setText(tr("Rigid body %1 built from %n marker(s), saved in %2", "", int(markers.size())).arg(name, library));
    return true;
}

bool MainWindow::detectDemonstrations()
{
    if (mDoc.takes().empty()) {
        showError(tr("Open a take first."), true);
        return false;
    }
    std::vector<const Recording*> takes;
    for (const auto& t : mDoc.takes()) takes.push_back(t.recording.get());
    QString why;
    try {
        const Segmentation found = nss::detectDemonstrations(takes, mDoc.fitRequest());
        mDemosPanel->setDetection(found);
        mDoc.undoStack()->push(setSegmentsCommand(mDoc, found.ranges, tr("Detect Demonstrations")));
        startFit();
        return true;
    } catch (const NoDemonstrationsError& e) {
        why = noDemonstrationsMessage(e);
    } catch (const InputError& e) {
        why = QString::fromStdString(e.message());
    } catch (const std::exception& e) {
        why = tr("Choose the fixed and constrained frames first (%1).").arg(QString::fromStdString(e.what()));
    }
    showError(why, true);
    mDemosPanel->message()->setText(why);
    mDemosDock->show();
    mDemosDock->raise();
    return false;
}

void MainWindow::fitFinished(std::shared_ptr<const FitOutcome> outcome, FitRequest request)
{
    mProgress->hide();
    mCancel->hide();
    for (const auto& w : outcome->warnings) mStatus->setText(QString::fromStdString(w));
    request.objects = mDoc.objects();
    auto skill = skillFromFit(outcome, request);
    auto* macro = new QUndoCommand(tr("Fit Skill"));
    if (mDoc.segments().empty()) setSegmentsCommand(mDoc, outcome->segments, QString(), -1, macro);
    setSkillCommand(mDoc, skill, QString(), -1, macro);
    mDoc.undoStack()->push(macro);
    if (const CandidateFit* best = outcome->best())
        mStatus->setText(tr("Fitted %1 (%2 DoF) to %3 poses")
                             .arg(QString::fromStdString(best->model->name()))
                             .arg(best->model->dof())
                             .arg(outcome->used.size()));
    else
        mStatus->setText(QString::fromStdString(noModelMessage(*outcome, request.selection)));
}

void MainWindow::homeCamera()
{
    // A task played on a robot: frame the robot and where its steps' objects stand.
    if (const TaskSequence* task = mRobot->task()) {
        const Pose base = mRobot->basePose();
        Vec3 centre = base.t;
        for (const auto& s : task->steps) centre += (base * s.fixedPose).t;
        centre /= double(task->steps.size() + 1);
        double radius = (base.t - centre).norm();
        for (const auto& s : task->steps) radius = std::max(radius, ((base * s.fixedPose).t - centre).norm());
        mView->homeOn(centre, radius + 0.4);
        mHomed = true;
        return;
    }
    if (mDoc.takes().empty()) return;
    // With a robot placed beside the fixed object: frame both.
    if (auto at = mScene->fixedFrameWorld(); at && mRobot->hasRobot()) {
        const Vec3 base = mRobot->basePose().t;
        mView->homeOn(0.5 * (at->t + base), 0.5 * (at->t - base).norm() + 0.35);
        mHomed = true;
        return;
    }
    // With a skill: frame its fixed object and the nullspace drawn around it.
    if (auto at = mScene->fixedFrameWorld()) {
        double radius = 0.15;
        for (const auto& p : mScene->manifoldPoints()) radius = std::max(radius, (p - at->t).norm());
        mView->homeOn(at->t, std::min(radius, 1.0) * 0.8);
        mHomed = true;
        return;
    }
    const Recording& rec = *mDoc.takes().front().recording;
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (const auto& b : rec.bodies)
        for (size_t i = 0; i < rec.frameCount(); i += std::max<size_t>(1, rec.frameCount() / 200))
            if (b.valid(i)) {
                lo = lo.cwiseMin(b.pose(i).t);
                hi = hi.cwiseMax(b.pose(i).t);
            }
    if (lo.x() > hi.x()) return;
    mView->homeOn(0.5 * (lo + hi), 0.5 * (hi - lo).norm());
    mHomed = true;
}

QString MainWindow::autosavePath()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave.nssproj");
}

void MainWindow::autosave()
{
    if (!mDoc.isModified() || mDoc.takes().empty()) return;
    QDir().mkpath(QFileInfo(autosavePath()).absolutePath());
    try {
        saveProject(mDoc, viewState(autosavePath()), autosavePath());
    } catch (const InputError& e) {
        mStatus->setText(tr("Autosave failed: %1").arg(QString::fromStdString(e.message())));
    }
}

void MainWindow::offerRecovery()
{
    if (!QFileInfo::exists(autosavePath())) return;
    const auto answer = QMessageBox::question(this, tr("Recover work"),
                                              tr("Nullspace Studio did not close properly last time. Recover the "
                                                 "autosaved project?"),
                                              QMessageBox::Yes | QMessageBox::No);
    if (answer == QMessageBox::Yes && openFile(autosavePath())) {
        mDoc.setFilePath({});  // recovered work is saved under a name the operator chooses
        mDoc.undoStack()->resetClean();
    }
    QFile::remove(autosavePath());
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (!maybeSave()) return e->ignore();
    mRunner->cancel();
    mRunner->wait();
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    QFile::remove(autosavePath());
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
    if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e)
{
    for (const QUrl& url : e->mimeData()->urls())
        if (url.isLocalFile()) openFile(url.toLocalFile());
}

} // namespace nss::gui
