// `nullspace-studio render`: what the editor's 3D view shows (the take at a frame, objects, the skill's
// nullspace, a robot with its own visual geometry at the skill's first solved pose) as a PNG, without a
// window on screen. Needs an OpenGL context: a display, or xvfb-run.
#include "render_command.h"

#include "robot/robot_panel.h"
#include "robot/robot_presets.h"
#include "robot/robot_preview.h"
#include "viewport/reach_legend.h"
#include "viewport/scene_builder.h"
#include "viewport/scene_view.h"
#include "window/editor_app.h"
#include "window/main_window.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/atomic_file.h"

#include <QApplication>
#include <QBuffer>
#include <QPainter>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMenuBar>
#include <QStatusBar>
#include <QTimer>

#include <cstdlib>
#include <iostream>
#include <memory>

namespace nss::cli {
namespace {

struct RenderArgs
{
    std::string input, objects, robot, base, tip, tcp, fixedPose, output, size = "1280x800";
    bool reach = false;
    std::vector<std::string> packagePaths;
    long frame = -1;
};

bool waitFor(const std::function<bool()>& done, int ms)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

// The camera on everything drawn that matters: the fixed frame, the nullspace, the robot, the bodies.
void frameView(gui::MainWindow& w)
{
    std::vector<Vec3> points;
    if (auto at = w.sceneBuilder().fixedFrameWorld()) points.push_back(at->t);
    for (const auto& p : w.sceneBuilder().manifoldPoints()) points.push_back(p);
    const gui::RobotPreview& robot = w.robotPreview();
    if (robot.hasRobot())
        for (const Pose& l : linkPoses(*robot.chain(), robot.currentJoints())) points.push_back((robot.rootPose() * l).t);
    if (!w.document().takes().empty()) {
        const Recording& rec = *w.document().takes().front().recording;
        const size_t row = std::min(w.document().currentRow(), rec.frameCount() ? rec.frameCount() - 1 : 0);
        for (const auto& b : rec.bodies)
            if (rec.frameCount() && b.valid(row)) points.push_back(b.pose(row).t);
    }
    if (points.empty()) return;
    Vec3 lo = points.front(), hi = points.front();
    for (const auto& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    w.sceneView()->homeOn(0.5 * (lo + hi), std::max(0.25, 0.5 * (hi - lo).norm() + 0.15));
}

int runRender(const RenderArgs& a, int argc, char** argv)
{
    int width = 0, height = 0;
    if (std::sscanf(a.size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16 || width > 8192 || height > 8192)
        throw std::invalid_argument("--size must be WxH (16 to 8192 pixels each), not '" + a.size + "'");
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) {
        std::cerr << "nullspace-studio render: no display to make an OpenGL context on (run it under xvfb-run)\n";
        return JobFailed;
    }
    gui::setEditorAttributes();
    int qtArgc = 1;
    QApplication app(qtArgc, argv);
    (void)argc;
    gui::MainWindow w;
    w.setAttribute(Qt::WA_DontShowOnScreen);
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) d->hide();
    w.menuBar()->hide();
    w.statusBar()->hide();
    w.resize(width, height);
    w.show();
    if (!waitFor([&] { return w.sceneView()->isValid() && w.sceneView()->context(); }, 5000)) {
        std::cerr << "nullspace-studio render: no OpenGL context could be made on this display\n";
        return JobFailed;
    }
    // The view itself is WxH; the window grows around it (the timeline, margins, its minimum size).
    w.sceneView()->setFixedSize(width, height);
    const QSize around = w.size() - w.sceneView()->size();
    w.resize(QSize(width, height) + around);
    waitFor([&] { return w.sceneView()->size() == QSize(width, height); }, 2000);
    for (const std::string& file : {a.objects, a.input}) {
        if (file.empty()) continue;
        if (!w.openFile(QString::fromStdString(file), true)) {
            std::cerr << w.lastError().toStdString() << "\n";
            return BadInput;
        }
    }
    if (!waitFor([&] { return !w.isLoading(); }, 600000)) return JobFailed;
    if (a.frame >= 0 && !w.document().takes().empty()) {
        const Recording& rec = *w.document().takes().front().recording;
        size_t row = 0;
        while (row + 1 < rec.frameCount() && rec.frames[row] < a.frame) ++row;
        w.document().setCurrentRow(row);
    }
    gui::RobotPreview& preview = w.robotPreview();
    if (!a.robot.empty()) {
        // As Load URDF... makes it (where Place Beside puts the object), with the chain asked for.
        const RobotModel model = loadUrdf(a.robot, {a.packagePaths});
        gui::RobotPreset preset = gui::presetFromUrdf(QString::fromStdString(a.robot), model, a.tip);
        preset.base = a.base;
        preset.tip = a.tip;
        preset.tcp = a.tcp.empty() ? Pose{} : parsePose(a.tcp, "--tcp");
        preset.packagePaths = a.packagePaths;
        preview.setRobot(preset);  // throws InputError / std::invalid_argument like solve
        for (const auto& warning : preview.warnings()) std::cerr << a.robot << ": warning: " << warning << "\n";
        const std::optional<Pose> fixedPose = a.fixedPose.empty() ? std::nullopt : std::optional(parsePose(a.fixedPose, "--fixed-pose"));
        // The robot upright in Motive's Y-up world; the skill's fixed frame where --fixed-pose puts it.
        const Pose upright{rotAxis(Vec3::UnitX(), -M_PI / 2), Vec3::Zero()};
        if (auto at = w.sceneBuilder().fixedFrameWorld()) {
            if (fixedPose) preview.setBasePose(*at * fixedPose->inverse());
            else preview.placeBeside(*at);
        } else {
            preview.setBasePose(upright);
            if (fixedPose) w.sceneBuilder().setFixedFrameStandIn(upright * *fixedPose);
        }
    } else if (!w.sceneBuilder().fixedFrameWorld()) {
        w.sceneBuilder().setFixedFrameStandIn(Pose{});
    }
    w.sceneBuilder().rebuildFrame(w.document());
    w.setReachShown(a.reach);  // for this picture only: the operator's View menu choice stays
    if (preview.hasRobot()) {
        auto skill = w.document().skill();
        auto at = w.sceneBuilder().fixedFrameWorld();
        if (skill && skill->nullspace && at) {
            bool finished = false;
            QObject::connect(&preview, &gui::RobotPreview::solved, [&] { finished = true; });
            preview.solve(skill->nullspace, *at, 12);
            if (!waitFor([&] { return finished; }, 120000)) return JobFailed;
            const auto& sols = preview.solutions();
            for (size_t k = 0; k < sols.size(); ++k)
                if (sols[k].solved) {
                    preview.setCurrent(int(k));
                    break;
                }
            if (preview.current() >= 0 && !sols[size_t(preview.current())].solved) {
                std::cerr << "nullspace-studio render: no pose of the skill was solved for the robot ("
                          << sols.front().reason.toStdString() << "): drawn at rest\n";
                preview.setCurrent(-1);
            }
        }
        w.sceneBuilder().rebuildRobot();
        for (const auto& warning : w.sceneBuilder().robotDrawing().warnings())
            if (warning.find("not found") == std::string::npos) std::cerr << a.robot << ": warning: " << warning << "\n";
        if (a.reach) {
            if (!(skill && skill->nullspace && at)) {
                std::cerr << "nullspace-studio render: --reach needs a skill whose fixed frame is placed\n";
                return BadUsage;
            }
            if (!waitFor([&] { return w.reachMapper().isFinished() && w.sceneBuilder().reachMap() == w.reachMapper().map().get(); }, 120000))
                return JobFailed;
            const ReachMap& map = *w.reachMapper().map();
            std::cerr << "reach map: reachable " << map.reached() << " of " << map.points.size() << "\n";
        }
    }
    frameView(w);
    w.sceneView()->update();
    waitFor([] { return false; }, 200);  // a few paints
    QImage shot = w.sceneView()->grabFramebuffer();
    if (a.reach && w.reachLegend() && !shot.isNull()) {  // the legend, a widget over the view, drawn into the picture
        QPainter painter(&shot);
        const QWidget* legend = w.reachLegend();
        const double scale = double(shot.width()) / std::max(1, w.sceneView()->width());
        painter.scale(scale, scale);
        w.reachLegend()->render(&painter, legend->pos());
    }
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (shot.isNull() || !shot.save(&buffer, "PNG")) {
        std::cerr << "nullspace-studio render: the view could not be read back\n";
        return JobFailed;
    }
    writeFileAtomically(a.output, std::string(png.constData(), size_t(png.size())));
    std::cerr << "wrote " << a.output << " (" << shot.width() << "x" << shot.height() << ")\n";
    return Done;
}

} // namespace

Action addRenderCommand(CLI::App& app, int argc, char** argv)
{
    auto a = std::make_shared<RenderArgs>();
    auto* c = app.add_subcommand("render", "Draw what the editor's 3D view shows into a PNG (needs a display or xvfb-run)");
    c->add_option("input", a->input, "PROJECT.nssproj, TAKE.csv or SKILL.json")->required()->check(CLI::ExistingFile);
    c->add_option("--objects", a->objects, "OBJECTS.json")->check(CLI::ExistingFile);
    auto* robot = c->add_option("--robot", a->robot, "Robot description (URDF), drawn with its own visual geometry")->check(CLI::ExistingFile);
    c->add_option("--package-path", a->packagePaths, "Where package://NAME/... mesh URIs resolve (DIR/NAME/...)")->needs(robot);
    c->add_option("--base", a->base, "Base link of the chain")->needs(robot);
    c->add_option("--tip", a->tip, "Tip link of the chain")->needs(robot);
    c->add_option("--tcp", a->tcp, "x,y,z,qx,qy,qz,qw: the constrained frame in the tip link")->needs(robot);
    c->add_option("--fixed-pose", a->fixedPose, "x,y,z,qx,qy,qz,qw: the fixed frame in the base link")->needs(robot);
    c->add_flag("--reach", a->reach, "Colour the nullspace by what the robot reaches (the editor's reach map, with its legend)")->needs(robot);
    c->add_option("--frame", a->frame, "The take's frame (its Frame column) to draw");
    c->add_option("--size", a->size, "WxH in pixels (default 1280x800)");
    c->add_option("-o,--output", a->output, "SHOT.png")->required();
    return [a, argc, argv] {
        if (!a->robot.empty() && (a->base.empty() || a->tip.empty())) throw std::invalid_argument("--robot needs --base and --tip");
        return runRender(*a, argc, argv);
    };
}

} // namespace nss::cli
