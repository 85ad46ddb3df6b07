// The main window's skill work: fits run off the GUI thread (with progress, Cancel and the re-fit
// after a threshold edit), detecting the demonstrations, and rigid bodies made from markers.
#include "window/main_window.h"

#include "document/fit_runner.h"
#include "panels/demonstrations_panel.h"
#include "panels/fit_panel.h"
#include "panels/takes_panel.h"
#include "undo/document_commands.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/fitting/marker_bodies.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>

namespace nss::gui {

void MainWindow::connectFitting()
{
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

void MainWindow::fitFinished(std::shared_ptr<const FitOutcome> outcome, FitRequest request)
{
    mProgress->hide();
    mCancel->hide();
    for (const auto& w : outcome->warnings) mStatus->setText(QString::fromStdString(w));
    request.objects = mDoc.objects();
    auto skill = skillFromFit(outcome, request);
    auto* macro = new QUndoCommand(tr("Fit Skill"));
    if (mDoc.segments().empty()) {
        setSegmentsCommand(mDoc, outcome->segments, QString(), -1, macro);
        mDoc.setLeftOut(outcome->detection.leftOut);  // what the fit's own detection left out
    }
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
        mDoc.setLeftOut(found.leftOut);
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

} // namespace nss::gui
