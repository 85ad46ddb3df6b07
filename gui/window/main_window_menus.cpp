// The main window's menus, toolbar and their actions.
#include "window/main_window.h"
#include "window/robot_comparison.h"

#include "panels/takes_panel.h"
#include "panels/timeline_widget.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"
#include "window/preferences_dialog.h"

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>

namespace nss::gui {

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
            if (mCompare) {  // the second robot's view shows what the first shows
                mCompare->scene().setLayerVisible(layer, on);
                mCompare->view()->update();
            }
        });
    }
    // The reach map over the nullspace (on unless the operator turned it off; remembered).
    mReachAction = view->addAction(tr("&Reach Map"));
    mReachAction->setCheckable(true);
    mReachAction->setChecked(QSettings().value(QStringLiteral("view/reach"), true).toBool());
    mReachAction->setToolTip(tr("Colour the nullspace by what the robot shown reaches, judged again after every edit"));
    connect(mReachAction, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("view/reach"), on);
        setReachShown(on);
    });
    view->addSeparator();
    view->addAction(tr("&Home: Frame Everything"), this, &MainWindow::homeCamera, QKeySequence(Qt::Key_Home));
    view->addAction(tr("&Look at Hand and Object"), this, &MainWindow::lookAtHandAndObject, QKeySequence(Qt::Key_F));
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

} // namespace nss::gui
