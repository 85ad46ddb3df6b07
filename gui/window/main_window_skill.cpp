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
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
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
    // Spin-box steps in quick succession are one re-fit, for the last of them.
    mRefit = new QTimer(this);
    mRefit->setSingleShot(true);
    mRefit->setInterval(250);
    connect(mRefit, &QTimer::timeout, this, [this] {
        FitPurpose p;
        p.kind = FitPurpose::Thresholds;
        p.thresholds = mPendingThresholds;
        startFitFor(std::move(p));
    });
    connect(mFitPanel, &FitPanel::thresholdsRequested, this, &MainWindow::changeThresholds);
    connect(mDemosPanel, &DemonstrationsPanel::thresholdsRequested, this, &MainWindow::changeThresholds);
    connect(mRunner, &FitRunner::progress, mProgress, &QProgressBar::setValue);
    connect(mRunner, &FitRunner::finished, this, &MainWindow::fitFinished);
    connect(mRunner, &FitRunner::failed, this, [this](const QString& m) {
        fitDidNotLand();
        showError(tr("The fit failed: %1").arg(m), false);
    });
    connect(mRunner, &FitRunner::cancelled, this, [this] {
        fitDidNotLand();
        mStatus->setText(tr("Fit cancelled"));
    });
}

void MainWindow::startFit() { startFitFor(FitPurpose{}); }

void MainWindow::changeThresholds(const Thresholds& t)
{
    if (t == mDoc.thresholds()) return;
    // Only the shortest hold changed and the demonstrations are set: the fit would not change.
    Thresholds others = t;
    others.minHoldS = mDoc.thresholds().minHoldS;
    const bool refit = mDoc.skill() && !mDoc.takes().empty() && !mDoc.fixedFrame().isEmpty() &&
                       !mDoc.constrainedFrame().isEmpty() && !(others == mDoc.thresholds() && !mDoc.segments().empty());
    if (!refit) {
        mDoc.undoStack()->push(setThresholdsCommand(mDoc, t));
        return;
    }
    mPendingThresholds = t;
    mRefit->start();
}

void MainWindow::startFitFor(FitPurpose purpose)
{
    if (mDoc.takes().empty()) return showError(tr("Open a take first."), true);
    FitRequest req;
    try {
        req = mDoc.fitRequest(purpose.kind == FitPurpose::Thresholds ? purpose.thresholds : mDoc.thresholds());
    } catch (const InputError& e) {
        return showError(QString::fromStdString(e.message()), false);
    } catch (const std::exception& e) {
        return showError(tr("Choose the fixed and constrained frames first (%1).").arg(QString::fromStdString(e.what())), true);
    }
    if (purpose.kind == FitPurpose::Detect) req.ranges = purpose.segments;
    std::vector<std::shared_ptr<const Recording>> takes;
    for (const auto& t : mDoc.takes()) takes.push_back(t.recording);
    std::shared_ptr<const ObjectLibrary> objects;
    if (mDoc.objects()) objects = std::make_shared<const ObjectLibrary>(*mDoc.objects());
    mProgress->setValue(0);
    mProgress->show();
    mCancel->show();
    mStatus->setText(tr("Fitting…"));
    purpose.revision = mDoc.revision();
    mPurpose = std::move(purpose);
    mRunner->start(std::move(takes), std::move(req), std::move(objects));
}

void MainWindow::fitDidNotLand()
{
    mProgress->hide();
    mCancel->hide();
    if (mPurpose.kind == FitPurpose::Thresholds) mDoc.setThresholds(mDoc.thresholds());  // the panels show it again
    mPurpose = FitPurpose{};
}

bool MainWindow::mayDropEdits(const std::vector<std::string>& lost)
{
    if (lost.empty() || mLostEdits == LostEdits::Replace) return true;
    if (mLostEdits == LostEdits::Keep) return false;
    QStringList names;
    for (const auto& l : lost) names << QStringLiteral("• ") + QString::fromStdString(l);
    QMessageBox box(QMessageBox::Question, tr("Re-fit"),
                    tr("The new fit has no place for your edits of:\n%1\n\nReplace them with the fit's constraints, "
                       "or keep the skill as you edited it?")
                        .arg(names.join(QLatin1Char('\n'))),
                    QMessageBox::NoButton, this);
    QPushButton* replace = box.addButton(tr("Replace"), QMessageBox::DestructiveRole);
    QPushButton* keep = box.addButton(tr("Keep My Edits"), QMessageBox::RejectRole);
    box.setDefaultButton(keep);
    box.exec();
    return box.clickedButton() == replace;
}

void MainWindow::fitFinished(std::shared_ptr<const FitOutcome> outcome, FitRequest request)
{
    mProgress->hide();
    mCancel->hide();
    const FitPurpose purpose = std::move(mPurpose);
    mPurpose = FitPurpose{};
    if (purpose.revision != mDoc.revision()) {  // the document changed while it ran: the fit is for another state
        if (purpose.kind == FitPurpose::Thresholds) mDoc.setThresholds(mDoc.thresholds());
        mStatus->setText(tr("The fit was for an earlier state of the project and was dropped: fit again."));
        return;
    }
    request.objects = mDoc.objects();
    const CarriedEdits carried =
        mDoc.skill() ? carryEdits(*mDoc.skill(), skillFromFit(outcome, request)) : CarriedEdits{skillFromFit(outcome, request), {}};
    if (!mayDropEdits(carried.lost)) {
        if (purpose.kind == FitPurpose::Thresholds) mDoc.setThresholds(mDoc.thresholds());
        mStatus->setText(tr("Kept the skill as edited: the new fit has no place for %n edit(s).", "", int(carried.lost.size())));
        return;
    }
    const QString text = purpose.kind == FitPurpose::Detect       ? tr("Detect Demonstrations")
                         : purpose.kind == FitPurpose::Thresholds ? tr("Change Thresholds")
                                                                  : tr("Fit Skill");
    auto* macro = new QUndoCommand(text);
    if (purpose.kind == FitPurpose::Detect)
        setDemonstrationsCommand(mDoc, purpose.segments, purpose.leftOut, QString(), macro);
    else if (mDoc.segments().empty())  // the fit's own detection: its demonstrations become the document's
        setDemonstrationsCommand(mDoc, outcome->segments, outcome->detection.leftOut, QString(), macro);
    if (purpose.kind == FitPurpose::Thresholds) setThresholdsCommand(mDoc, purpose.thresholds, macro);
    setSkillCommand(mDoc, carried.skill, QString(), -1, macro);
    mDoc.undoStack()->push(macro);
    for (const auto& w : outcome->warnings) mStatus->setText(QString::fromStdString(w));
    QString said;
    if (const CandidateFit* best = outcome->best())
        said = tr("Fitted %1 (%2 DoF) to %3 poses")
                   .arg(QString::fromStdString(best->model->name()))
                   .arg(best->model->dof())
                   .arg(outcome->used.size());
    else
        said = QString::fromStdString(noModelMessage(*outcome, request.selection));
    const int kept = int(std::count(carried.skill->edited.begin(), carried.skill->edited.end(), true));
    if (kept) said += tr("; %n edited constraint(s) kept", "", kept);
    if (!carried.lost.empty()) said += tr("; %n edit(s) replaced by the fit", "", int(carried.lost.size()));
    mStatus->setText(said);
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
        FitPurpose p;
        p.kind = FitPurpose::Detect;
        p.segments = found.ranges;
        p.leftOut = found.leftOut;
        startFitFor(std::move(p));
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
    if (!ok || name.trimmed().isEmpty()) return;
    QString library;
    if (mDoc.objectsPath().isEmpty()) {
        // A new object library: where it goes is the operator's choice (the project's folder first).
        const QString near = !mDoc.filePath().isEmpty() ? QFileInfo(mDoc.filePath()).absolutePath()
                                                        : QFileInfo(mDoc.takes().front().path).absolutePath();
        library = QFileDialog::getSaveFileName(this, tr("Save the Object Library"), QDir(near).filePath(QStringLiteral("objects.json")),
                                               tr("Object libraries (*.json)"));
        if (library.isEmpty()) return;
        if (QFileInfo(library).suffix().isEmpty()) library += QStringLiteral(".json");
    }
    makeMarkerBody(name.trimmed(), markers, library);
}

bool MainWindow::makeMarkerBody(const QString& name, const QStringList& markers, const QString& newLibrary)
{
    if (mDoc.takes().empty()) {
        showError(tr("Open a take first."), true);
        return false;
    }
    const QString library = !mDoc.objectsPath().isEmpty() ? mDoc.objectsPath() : newLibrary;
    if (library.isEmpty()) {
        showError(tr("Choose where to save the object library for %1 first.").arg(name), true);
        return false;
    }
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
