// The robot panel's part of a project: which robot (or task), where it stands, the obstacles.
#include "robot/robot_panel.h"

#include "robot/robot_preview.h"

#include "nullspace_studio/error.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>

#include <optional>

namespace nss::gui {
namespace {

QString relativeTo(const QString& dir, const QString& path) { return QDir(dir).relativeFilePath(path); }
QString resolved(const QString& dir, const std::string& path)
{
    const QString p = QString::fromStdString(path);
    return QDir::isAbsolutePath(p) ? p : QDir(dir).absoluteFilePath(p);
}

} // namespace

Json RobotPanel::stateJson(const QString& dir) const
{
    if (const TaskSequence* task = mPreview.task())
        return {{"task", relativeTo(dir, QString::fromStdString(task->file)).toStdString()}};
    if (!mPreview.hasRobot()) return nullptr;
    const RobotPreset& p = mPreview.preset();
    Json j;
    if (p.id.startsWith(QLatin1String("urdf:"))) {
        j["urdf"] = relativeTo(dir, p.urdf).toStdString();
        j["tip"] = p.tip;
        if (!p.packagePaths.empty()) {
            Json paths = Json::array();
            for (const auto& d : p.packagePaths) paths.push_back(relativeTo(dir, QString::fromStdString(d)).toStdString());
            j["package_paths"] = paths;
        }
    } else {
        j["robot"] = p.id.toStdString();
        j["tip"] = p.tip;
    }
    j["tcp"] = poseArray(p.tcp);  // the tool the operator set
    j["base"] = poseArray(mPreview.basePose());
    Json obstacles = Json::array();
    for (const SceneObject& o : mPreview.obstacles())
        obstacles.push_back({{"name", o.name}, {"pose", poseArray(o.pose)}, {"box", vectorJson(o.shape.size)}});
    j["obstacles"] = obstacles;
    return j;
}

QString RobotPanel::restoreState(const Json& state, const QString& dir)
{
    // The project's own preview replaces whatever was shown, none included.
    mPreview.clear();
    if (state.is_null()) return {};
    try {
        if (!state.is_object()) throw JsonFieldError("must be an object");
        if (state.contains("task")) {
            if (!state["task"].is_string()) throw JsonFieldError("'task' must be a file name", "task");
            return openTask(resolved(dir, state["task"].get<std::string>())) ? QString() : status();
        }
        // Read everything first: a bad entry restores nothing rather than half.
        const Pose base = poseValue(state.value("base", Json()), "base");
        const std::optional<Pose> tcp = state.contains("tcp") ? std::optional<Pose>(poseValue(state["tcp"], "tcp")) : std::nullopt;
        std::vector<SceneObject> obstacles;
        for (const Json& o : state.value("obstacles", Json::array())) {
            SceneObject box;
            box.name = o.is_object() && o.contains("name") && o["name"].is_string() ? o["name"].get<std::string>() : "Obstacle";
            box.pose = poseValue(o.is_object() ? o.value("pose", Json()) : Json(), "pose");
            box.shape.kind = LinkShape::Box;
            box.shape.size = vec3Value(o.is_object() ? o.value("box", Json()) : Json(), "box");
            if ((box.shape.size.array() <= 0).any()) throw JsonFieldError("an obstacle's 'box' sizes must be positive", "box");
            obstacles.push_back(box);
        }
        if (state.contains("urdf")) {
            if (!state["urdf"].is_string()) throw JsonFieldError("'urdf' must be a file name", "urdf");
            const std::string tip = state.value("tip", std::string());
            std::vector<std::string> packagePaths;
            for (const Json& d : state.value("package_paths", Json::array())) {
                if (!d.is_string()) throw JsonFieldError("'package_paths' must be folder names", "package_paths");
                packagePaths.push_back(resolved(dir, d.get<std::string>()).toStdString());
            }
            if (!loadUrdf(resolved(dir, state["urdf"].get<std::string>()), tip, packagePaths)) return status();
        } else {
            const QString id = QString::fromStdString(state.value("robot", std::string()));
            const int index = mRobot->findData(id);
            if (index <= 0) throw JsonFieldError("there is no robot '" + id.toStdString() + "'", "robot");
            if (!chooseRobot(index)) return status();
        }
        // The tool as it was set (projects from before it have the preset's).
        const std::string tip = state.value("tip", mPreview.preset().tip);
        if ((tip != mPreview.preset().tip || tcp) && !setTool(tip, tcp.value_or(mPreview.preset().tcp))) return status();
        mPreview.setBasePose(base);
        mPreview.clearObstacles();
        for (const SceneObject& o : obstacles) mPreview.addObstacle(o);
        return {};
    } catch (const JsonFieldError& e) {
        return tr("the robot preview (view.robot): %1").arg(QString::fromUtf8(e.what()));
    } catch (const Json::exception& e) {
        return tr("the robot preview (view.robot): %1").arg(QString::fromUtf8(e.what()));
    }
}

} // namespace nss::gui
