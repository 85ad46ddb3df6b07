// The main window's files: opening (in the background for large takes), saving, exporting, recent
// files, autosave and recovery, drag and drop.
#include "window/main_window.h"
#include "panels/locale_text.h"

#include "document/fit_runner.h"
#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "undo/document_commands.h"
#include "viewport/scene_view.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/export/skill_export.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/io/take_io.h"

#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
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

void MainWindow::connectTakeLoader()
{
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
}

void MainWindow::startAutosave()
{
    mAutosave = new QTimer(this);
    mAutosave->setInterval(60 * 1000);
    connect(mAutosave, &QTimer::timeout, this, &MainWindow::autosave);
    mAutosave->start();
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
    const QString abs = QFileInfo(path).absoluteFilePath();
    if (abs == QFileInfo(autosavePath()).absoluteFilePath()) return;  // recovered work is not a file of the operator's
    QSettings s;
    QStringList files = s.value(QStringLiteral("recentFiles")).toStringList();
    files.removeAll(abs);
    files.prepend(abs);
    while (files.size() > kMaxRecent) files.removeLast();
    s.setValue(QStringLiteral("recentFiles"), files);
    refreshRecent();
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
            // Read first (a take that fits in memory at once), so a file that is no take is refused before
            // any question is asked about it.
            std::shared_ptr<const Recording> read;
            if (QFileInfo(path).size() <= mBackgroundLoad) read = std::make_shared<const Recording>(readTake(path.toStdString()));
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
            if (!read) {
                loadTakeInBackground(path);
                return true;
            }
            mDoc.addTake(path, read);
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

ViewState MainWindow::viewState(const QString& projectPath) const
{
    return ViewState{mDoc.currentRow(), mView->cameraJson(), mRobotPanel->stateJson(QFileInfo(projectPath).absolutePath()), {}};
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
                                .arg(decimal(e.errorM * 1000, 1))
                                .arg(decimal(e.errorRad * 180 / M_PI, 1));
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

void MainWindow::newProject()
{
    if (!maybeSave()) return;
    mRunner->cancel();
    mDoc.clear();
    mRobot->clear();  // a new project starts without the robot of the last
    mHomed = false;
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
        ViewState v = viewState(autosavePath());
        v.autosaveOf = mDoc.filePath().isEmpty() ? QString() : QFileInfo(mDoc.filePath()).absoluteFilePath();
        saveProject(mDoc, v, autosavePath());
    } catch (const InputError& e) {
        mStatus->setText(tr("Autosave failed: %1").arg(QString::fromStdString(e.message())));
    }
}

void MainWindow::offerRecovery()
{
    if (!QFileInfo::exists(autosavePath())) return;
    // The project the work belongs to, when it had been saved: recovered under its own name and path.
    QString of;
    try {
        of = QString::fromStdString(projectFromJson(readJsonFile(autosavePath().toStdString()), autosavePath().toStdString()).autosaveOf);
    } catch (const InputError&) {
        // Unreadable: opening it below says why.
    }
    const QString question = of.isEmpty() ? tr("Nullspace Studio did not close properly last time. Recover the "
                                               "autosaved project?")
                                          : tr("Nullspace Studio did not close properly last time. Recover the "
                                               "unsaved changes to %1?")
                                                .arg(QFileInfo(of).fileName());
    const auto answer = QMessageBox::question(this, tr("Recover work"), question, QMessageBox::Yes | QMessageBox::No);
    if (answer == QMessageBox::Yes && openFile(autosavePath())) {
        mDoc.setFilePath(of);  // its own project (Save writes there), or none: saved under a name then chosen
        mDoc.undoStack()->resetClean();  // the recovered changes are not in that file yet
        refreshTitle();
        mStatus->setText(of.isEmpty() ? tr("Recovered the unsaved project")
                                      : tr("Recovered the unsaved changes to %1").arg(QFileInfo(of).fileName()));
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
