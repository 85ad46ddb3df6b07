// The main window's layout: the 3D view with its legend and the timeline in the centre, the panels
// in docks (kept between runs, View ▸ Reset Layout), and the status line (message, progress, Cancel).
#include "window/main_window.h"

#include "document/fit_runner.h"
#include "panels/constraint_panel.h"
#include "panels/demonstrations_panel.h"
#include "panels/fit_panel.h"
#include "panels/takes_panel.h"
#include "panels/timeline_widget.h"
#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "viewport/reach_legend.h"
#include "viewport/residual_legend.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QTabBar>
#include <QChildEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabBar>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QVBoxLayout>

#include <algorithm>

namespace nss::gui {

void MainWindow::buildCentralView()
{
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
    // The main view and, while comparing robots, the second robot's view beside it (one camera).
    auto* first = new QWidget;
    auto* fl = new QVBoxLayout(first);
    fl->setContentsMargins(0, 0, 0, 0);
    mFirstCaption = new QLabel;
    mFirstCaption->setAlignment(Qt::AlignCenter);
    mFirstCaption->setWordWrap(true);
    mFirstCaption->hide();
    fl->addWidget(mFirstCaption);
    fl->addWidget(mView, 1);
    auto* views = new QSplitter(Qt::Horizontal);
    views->setObjectName(QStringLiteral("ViewSplitter"));
    views->setChildrenCollapsible(false);
    views->addWidget(first);  // the comparison joins it once the robot preview exists (connectReach)
    cl->addWidget(views, 1);
    cl->addLayout(bottom);
    setCentralWidget(central);
}

namespace {

// A dock's scroll area: a long panel scrolls down, but the dock is never narrower than its panel, so
// nothing in it is cut at the right edge (a button half hidden, a result to scroll sideways to).
class PanelScrollArea : public QScrollArea
{
public:
    PanelScrollArea()
    {
        setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    }
    QSize minimumSizeHint() const override
    {
        QSize s = QScrollArea::minimumSizeHint();
        if (widget()) s.setWidth(widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width() + 2 * frameWidth());
        return s;
    }

protected:
    bool eventFilter(QObject* o, QEvent* e) override
    {
        if (o == widget() && e->type() == QEvent::LayoutRequest) updateGeometry();  // the panel's needs changed
        return QScrollArea::eventFilter(o, e);
    }
};

} // namespace

void MainWindow::buildDocks()
{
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
        auto* scroll = new PanelScrollArea;
        scroll->setWidget(w);
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        d->setWidget(scroll);
        addDockWidget(area, d);
        return d;
    };
    QDockWidget* takesDock = dock(mTakesPanel, tr("Takes"), QStringLiteral("TakesDock"), Qt::LeftDockWidgetArea);
    mDemosDock = dock(mDemosPanel, tr("Demonstrations"), QStringLiteral("DemonstrationsDock"), Qt::LeftDockWidgetArea);
    tabifyDockWidget(takesDock, mDemosDock);
    takesDock->raise();
    dock(mFitPanel, tr("Fit"), QStringLiteral("FitDock"), Qt::RightDockWidgetArea);
    QDockWidget* constraintsDock =
        dock(mConstraintPanel, tr("Constraints"), QStringLiteral("ConstraintsDock"), Qt::RightDockWidgetArea);
    QDockWidget* robotDock = dock(mRobotPanel, tr("Robot"), QStringLiteral("RobotDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(constraintsDock, robotDock);
    constraintsDock->raise();
}

void MainWindow::sizeDocks()
{
    // A share of the window, so that the 3D view keeps the larger part at 1024 px as at 1600.
    auto named = [this](const char* name) { return findChild<QDockWidget*>(QLatin1String(name)); };
    QDockWidget *takes = named("TakesDock"), *fit = named("FitDock"), *constraints = named("ConstraintsDock");
    if (!takes || !fit || !constraints) return;
    resizeDocks({takes, fit}, {std::max(230, width() * 21 / 100), std::max(330, width() * 30 / 100)}, Qt::Horizontal);
    resizeDocks({fit, constraints}, {height() * 55 / 100, height() * 45 / 100}, Qt::Vertical);
}

bool MainWindow::event(QEvent* e)
{
    // The docks' tab bars (made by QMainWindow when docks are tabbed) show whole titles, scrolling when
    // they do not fit, rather than cutting "Demonstrations" to "Demonstra…".
    if (e->type() == QEvent::ChildPolished)
        if (auto* tabs = qobject_cast<QTabBar*>(static_cast<QChildEvent*>(e)->child())) {
            tabs->setElideMode(Qt::ElideNone);
            tabs->setUsesScrollButtons(true);
        }
    return QMainWindow::event(e);
}

void MainWindow::restoreLayout()
{
    if (const QScreen* screen = QGuiApplication::primaryScreen()) resize(screen->availableSize() * 0.9);
    sizeDocks();
    mDefaultLayout = saveState();  // for View > Reset Layout
    restoreGeometry(QSettings().value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(QSettings().value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::resetLayout()
{
    restoreState(mDefaultLayout);
    for (QDockWidget* d : findChildren<QDockWidget*>()) d->setFloating(false), d->show();
    sizeDocks();
    mStatus->setText(tr("The docks are back where they start"));
}

void MainWindow::buildStatusLine()
{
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
}

QString MainWindow::statusMessage() const { return mStatus->text(); }

void MainWindow::showError(const QString& message, bool quiet)
{
    mLastError = message;
    mStatus->setText(message);
    if (!quiet) QMessageBox::warning(this, tr("Nullspace Studio"), message);
}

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

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == mView && event->type() == QEvent::Resize) {
        mLegend->setFixedWidth(std::clamp(mView->width() - 20, 120, 230));  // a narrow view (two robots side by side)
        mLegend->move(10, mView->height() - mLegend->height() - 10);
        if (mReachLegend) placeReachLegend(mReachLegend, mView);
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::refreshLegend()
{
    const Thresholds t = mDoc.thresholds();
    mLegend->setThresholds(t.translationMm, t.rotationDeg);
    mLegend->setVisible(mDoc.skill() && mDoc.skill()->nullspace && !mDoc.takes().empty());
    mLegend->setFixedWidth(std::clamp(mView->width() - 20, 120, 230));
    mLegend->move(10, mView->height() - mLegend->height() - 10);
}

} // namespace nss::gui
