// Benchmark (issue 5): how long an operator waits after editing a constraint — the edited skill
// rebuilt (constraints -> nullspace), the demonstrated poses re-coloured and the overlay rebuilt —
// on the bundled grasp project; and the same with the robot preview following (the UR5's pose shown
// re-solved inside the edited nullspace, the robot redrawn). Goal: < 50 ms for a typical skill.
// Baseline in the same run: one scene rebuild without the edit. Then with the reach map judged again
// after every edit in the background (as the editor does): the edit's time on the GUI thread while maps
// run (goal < 50 ms), and the map's latency after an edit (the first 496 poses shown, all 2,000), with
// the cost of recolouring the surface when a round lands.
#include "document/project_file.h"
#include "robot/reach_mapper.h"
#include "robot/robot_preview.h"
#include "viewport/scene_builder.h"

#include <QCoreApplication>
#include <QThread>

#include <array>
#include <chrono>
#include <functional>
#include <cstdio>

using namespace nss;
using namespace nss::gui;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    ProjectDocument doc;
    openProject(doc, QStringLiteral(NSS_DEMOS "/grasp.nssproj"));
    SceneBuilder scene;
    scene.rebuildAll(doc);
    auto skill = doc.skill();
    size_t row = 0;
    for (size_t i = 0; i < skill->constraints.size(); ++i)
        if (skill->constraints[i].type == ConstraintType::Distance && skill->constraints[i].fixed.geometry.type == "plane") row = i;
    const int n = 200;
    auto t0 = Clock::now();
    for (int k = 0; k < n; ++k) scene.rebuildFrame(doc);
    const double frameMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / n;
    // Edit k moves the band's top by up to 0.9 mm, as a handle drag does: the skill, then the overlay.
    auto edit = [&](int k) {
        Constraint c = skill->constraints[row];
        c.max += 0.0001 * (k % 10);
        doc.setSkill(withConstraint(*doc.skill(), row, c));
        scene.rebuildData(doc);
        scene.rebuildFrame(doc);
    };
    auto edits = [&](const std::function<void()>& follow) {
        std::vector<double> ms;
        for (int k = 0; k < n; ++k) {
            const auto start = Clock::now();
            edit(k);
            follow();
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        }
        std::sort(ms.begin(), ms.end());
        double mean = 0;
        for (double v : ms) mean += v / n;
        return std::array<double, 3>{mean, ms[ms.size() / 2], ms.back()};
    };
    const auto plain = edits([] {});
    std::printf("constraint edit -> nullspace -> overlay, %zu demonstrated poses: mean %.2f ms, median %.2f ms, worst %.2f ms\n",
                doc.skill()->fitReport.value("samples", size_t(0)), plain[0], plain[1], plain[2]);
    std::printf("  baseline (scene rebuild alone): %.2f ms; edit / baseline %.2f; goal < 50 ms\n", frameMs, plain[0] / frameMs);

    RobotPreview robot;
    robot.setRobot(robotPresets().front());
    const Pose fixed = *scene.fixedFrameWorld();
    robot.placeBeside(fixed);
    Rng rng(3);
    if (!robot.follow(*doc.skill()->nullspace, fixed, fixed * doc.skill()->nullspace->sample(rng)).solved) return 1;
    scene.setRobot(&robot);
    int followed = 0;
    const auto withRobot = edits([&] {
        followed += robot.resolveCurrent(*doc.skill()->nullspace, fixed).solved;
        scene.rebuildRobot();
    });
    std::printf("  ... with the %s preview re-solved and redrawn: mean %.2f ms, median %.2f ms, worst %.2f ms (%d of %d "
                "followed); ratio to the baseline %.2f\n",
                qPrintable(robot.preset().label), withRobot[0], withRobot[1], withRobot[2], followed, n, withRobot[0] / frameMs);

    // The reach map behind the edits, as the editor asks for it: a request after each edit (the running
    // map cancelled), its rounds landing on this thread and recolouring the surface.
    ReachMapper mapper;
    double recolourMs = 0;
    int recolours = 0;
    QObject::connect(&mapper, &ReachMapper::updated, [&] {
        const auto start = Clock::now();
        scene.setReachMap(mapper.map());
        recolourMs += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        ++recolours;
    });
    auto ask = [&] {
        ReachRequest r;
        r.model = robot.sharedModel();
        r.chain = robot.sharedChain();
        r.world = robot.sharedWorld();
        r.skill = doc.skill()->nullspace;
        r.fixedInBase = robot.basePose().inverse() * fixed;
        mapper.request(r);
    };
    const auto whileMapping = edits([&] {
        followed += robot.resolveCurrent(*doc.skill()->nullspace, fixed).solved;
        scene.rebuildRobot();
        ask();
        QCoreApplication::processEvents();  // rounds of the map before land between edits
    });
    std::printf("  ... and the reach map judged again after every edit (%d threads): mean %.2f ms, median %.2f ms, worst %.2f ms; "
                "ratio to the baseline %.2f; goal < 50 ms\n",
                std::max(1, QThread::idealThreadCount() - 1), whileMapping[0], whileMapping[1], whileMapping[2], whileMapping[0] / frameMs);
    mapper.wait();
    QCoreApplication::processEvents();
    // The map's latency after one edit, the editor idle otherwise.
    std::vector<double> firstMs, allMs;
    recolourMs = 0;
    recolours = 0;
    for (int k = 0; k < 20; ++k) {
        const auto start = Clock::now();
        edit(k);
        ask();
        double first = 0;
        while (!mapper.isFinished()) {
            QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
            if (!first && mapper.map() && mapper.map()->judged >= 496)
                first = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        }
        QCoreApplication::processEvents();
        firstMs.push_back(first);
        allMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    std::sort(firstMs.begin(), firstMs.end());
    std::sort(allMs.begin(), allMs.end());
    std::printf("  the reach map after an edit: the first 496 poses shown in %.1f ms (median), all %zu in %.1f ms (median, worst %.1f ms), "
                "%.1f%% reached; each round recoloured in %.2f ms\n",
                firstMs[firstMs.size() / 2], mapper.map()->points.size(), allMs[allMs.size() / 2], allMs.back(), 100 * mapper.map()->share(),
                recolours ? recolourMs / recolours : 0.0);
    return 0;
}
