#include "document/project_file.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/io/motive_csv.h"
#include "nullspace_studio/io/skill_file.h"
#include "nullspace_studio/io/take_io.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

namespace nss::gui {
namespace {

QString relativeTo(const QString& projectPath, const QString& file)
{
    if (projectPath.isEmpty()) return QFileInfo(file).absoluteFilePath();
    return QFileInfo(projectPath).absoluteDir().relativeFilePath(QFileInfo(file).absoluteFilePath());
}

QString resolve(const QString& projectPath, const QString& file)
{
    if (QFileInfo(file).isAbsolute()) return file;
    return QDir::cleanPath(QFileInfo(projectPath).absoluteDir().filePath(file));
}

} // namespace

Json projectJson(const ProjectDocument& doc, const ViewState& view, const QString& projectPath)
{
    ProjectData p;
    for (const auto& t : doc.takes()) p.takes.push_back(relativeTo(projectPath, t.path).toStdString());
    if (!doc.objectsPath().isEmpty()) p.objects = relativeTo(projectPath, doc.objectsPath()).toStdString();
    p.fixed = doc.fixedFrame().toStdString();
    p.constrained = doc.constrainedFrame().toStdString();
    p.segments = doc.segments();
    p.leftOut = doc.leftOut();
    const Thresholds th = doc.thresholds();
    p.translationMm = th.translationMm;
    p.rotationDeg = th.rotationDeg;
    p.minInliers = th.minInliers;
    p.minHoldS = th.minHoldS;
    if (doc.skill() && doc.skill()->nullspace) p.skill = skillDocument(*doc.skill());
    p.row = view.row;
    p.camera = view.camera;
    p.robot = view.robot;
    p.autosaveOf = view.autosaveOf.toStdString();
    return projectToJson(p);
}

void saveTextFile(const QString& path, const std::string& text)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        throw InputError(path.toStdString(), 0, "cannot write: " + f.errorString().toStdString());
    // QSaveFile buffers: a write that fails on a full disk shows only at the flush, and commit() would
    // still put the short file in place (found with a file-size limit). Flush first, then commit.
    if (f.write(text.data(), qint64(text.size())) != qint64(text.size()) || !f.flush()) {
        const std::string why = f.errorString().toStdString();
        f.cancelWriting();
        throw InputError(path.toStdString(), 0, "cannot write: " + why);
    }
    if (!f.commit()) throw InputError(path.toStdString(), 0, "cannot write: " + f.errorString().toStdString());
}

void saveProject(const ProjectDocument& doc, const ViewState& view, const QString& path)
{
    saveTextFile(path, jsonText(projectJson(doc, view, path)));
}

ViewState openProject(ProjectDocument& doc, const QString& path)
{
    const std::string file = path.toStdString();
    const ProjectData p = projectFromJson(readJsonFile(file), file);
    // Everything is read first and the document replaced only at the end: a project that fails to
    // open leaves the session as it was.
    std::vector<std::pair<QString, std::shared_ptr<const Recording>>> takes;
    for (const auto& t : p.takes) {
        const QString take = resolve(path, QString::fromStdString(t));
        takes.emplace_back(take, std::make_shared<const Recording>(readTake(take.toStdString())));
    }
    std::shared_ptr<const ObjectLibrary> objects;
    QString objectsPath;
    if (!p.objects.empty()) {
        objectsPath = resolve(path, QString::fromStdString(p.objects));
        objects = std::make_shared<const ObjectLibrary>(readObjectLibrary(objectsPath.toStdString()));
    }
    std::shared_ptr<const SkillState> skill;
    if (!p.skill.is_null()) skill = skillFromDocument(p.skill, file);
    doc.clear();
    for (auto& [take, rec] : takes) doc.addTake(take, rec);
    doc.setObjects(objectsPath, objects);
    doc.setFrames(QString::fromStdString(p.fixed), QString::fromStdString(p.constrained));
    doc.setSegments(p.segments);
    doc.setLeftOut(p.leftOut);
    doc.setThresholds(Thresholds{p.translationMm, p.rotationDeg, p.minInliers, p.minHoldS});
    doc.setSkill(skill);
    doc.undoStack()->clear();
    doc.setFilePath(path);
    doc.setCurrentRow(p.row);
    return ViewState{p.row, p.camera, p.robot, QString::fromStdString(p.autosaveOf)};
}

} // namespace nss::gui
