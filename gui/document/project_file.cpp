#include "document/project_file.h"

#include "nss/error.h"
#include "nss/json_util.h"
#include "nss/motive_csv.h"
#include "nss/skill_file.h"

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
    Json takes = Json::array(), segments = Json::array();
    for (const auto& t : doc.takes()) takes.push_back({{"path", relativeTo(projectPath, t.path).toStdString()}});
    for (const auto& s : doc.segments()) segments.push_back({{"take", s.take}, {"first", s.first}, {"last", s.last}});
    const Thresholds th = doc.thresholds();
    Json j = {{"format", kProjectFormat},
              {"version", kProjectVersion},
              {"takes", takes},
              {"objects", doc.objectsPath().isEmpty() ? "" : relativeTo(projectPath, doc.objectsPath()).toStdString()},
              {"fixed", doc.fixedFrame().toStdString()},
              {"constrained", doc.constrainedFrame().toStdString()},
              {"segments", segments},
              {"thresholds", {{"translation_mm", th.translationMm}, {"rotation_deg", th.rotationDeg},
                              {"min_inliers", th.minInliers}}},
              {"skill", doc.skill() && doc.skill()->nullspace ? skillDocument(*doc.skill()) : Json()},
              {"view", {{"row", view.row}, {"camera", view.camera}}}};
    return j;
}

void saveProject(const ProjectDocument& doc, const ViewState& view, const QString& path)
{
    const std::string text = projectJson(doc, view, path).dump(2) + "\n";
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        throw InputError(path.toStdString(), 0, "cannot write: " + f.errorString().toStdString());
    if (f.write(text.data(), qint64(text.size())) != qint64(text.size()) || !f.commit())
        throw InputError(path.toStdString(), 0, "cannot write: " + f.errorString().toStdString());
}

ViewState openProject(ProjectDocument& doc, const QString& path)
{
    const std::string file = path.toStdString();
    Json j = readJsonFile(file);
    auto bad = [&](const std::string& what) { return InputError(file, 0, what); };
    if (!j.is_object() || j.value("format", std::string()) != kProjectFormat)
        throw bad(std::string("not a project file: 'format' must be \"") + kProjectFormat + "\"");
    if (!j.contains("version") || !j["version"].is_number_integer()) throw bad("missing integer field 'version'");
    if (j["version"].get<int>() != kProjectVersion)
        throw bad("unsupported project version " + std::to_string(j["version"].get<int>()) + " (this build reads version " +
                  std::to_string(kProjectVersion) + ")");
    // Everything is read first and the document replaced only at the end: a project that fails to
    // open leaves the session as it was.
    ViewState view;
    std::vector<std::pair<QString, std::shared_ptr<const Recording>>> takes;
    std::shared_ptr<const ObjectLibrary> objects;
    QString objectsPath, fixed, constrained;
    std::vector<FrameRange> segments;
    Thresholds th;
    std::shared_ptr<const SkillState> skill;
    try {
        for (const auto& t : j.at("takes")) {
            const QString take = resolve(path, QString::fromStdString(t.at("path").get<std::string>()));
            takes.emplace_back(take, std::make_shared<const Recording>(readMotiveCsv(take.toStdString())));
        }
        const std::string objectsFile = j.value("objects", std::string());
        if (!objectsFile.empty()) {
            objectsPath = resolve(path, QString::fromStdString(objectsFile));
            objects = std::make_shared<const ObjectLibrary>(readObjectLibrary(objectsPath.toStdString()));
        }
        fixed = QString::fromStdString(j.value("fixed", std::string()));
        constrained = QString::fromStdString(j.value("constrained", std::string()));
        for (const auto& s : j.value("segments", Json::array())) {
            FrameRange r{s.at("take").get<int>(), s.at("first").get<int64_t>(), s.at("last").get<int64_t>()};
            if (r.take < 0 || r.take >= int(takes.size()) || r.first > r.last)
                throw bad("segment " + s.dump() + " names no frames of the project's takes");
            segments.push_back(r);
        }
        if (j.contains("thresholds")) {
            const Json& t = j["thresholds"];
            th = Thresholds{t.at("translation_mm").get<double>(), t.at("rotation_deg").get<double>(),
                            t.at("min_inliers").get<double>()};
            if (!(th.translationMm > 0 && th.rotationDeg > 0 && th.minInliers > 0 && th.minInliers <= 1))
                throw bad("thresholds must be positive and min_inliers in (0, 1]");
        }
        if (j.contains("skill") && !j["skill"].is_null()) skill = skillFromDocument(j["skill"], file);
        if (j.contains("view")) {
            view.row = j["view"].value("row", size_t(0));
            view.camera = j["view"].value("camera", Json());
        }
    } catch (const InputError&) {
        throw;
    } catch (const Json::exception& e) {
        throw bad(std::string("malformed project: ") + e.what());
    } catch (const std::exception& e) {
        throw bad(e.what());
    }
    doc.clear();
    for (auto& [p, rec] : takes) doc.addTake(p, rec);
    doc.setObjects(objectsPath, objects);
    doc.setFrames(fixed, constrained);
    doc.setSegments(segments);
    doc.setThresholds(th);
    doc.setSkill(skill);
    doc.undoStack()->clear();
    doc.setFilePath(path);
    doc.setCurrentRow(view.row);
    return view;
}

} // namespace nss::gui
