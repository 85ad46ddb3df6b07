// Benchmark (issue 5): how long an operator waits after editing a constraint — the edited skill
// rebuilt (constraints -> nullspace), the demonstrated poses re-coloured and the overlay rebuilt —
// on the bundled grasp project; and the same with the robot preview following (the UR5's pose shown
// re-solved inside the edited nullspace, the robot redrawn). Goal: < 50 ms for a typical skill.
// Baseline in the same run: one scene rebuild without the edit.
#include "document/project_file.h"
#include "robot/robot_preview.h"
#include "viewport/scene_builder.h"

#include <QCoreApplication>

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
    // Each edit moves the band's top by up to 0.9 mm, as a handle drag does.
    auto edits = [&](const std::function<void()>& follow) {
        std::vector<double> ms;
        for (int k = 0; k < n; ++k) {
            Constraint c = skill->constraints[row];
            c.max += 0.0001 * (k % 10);
            const auto start = Clock::now();
            doc.setSkill(withConstraint(*doc.skill(), row, c));
            scene.rebuildData(doc);
            scene.rebuildFrame(doc);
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
    return 0;
}
