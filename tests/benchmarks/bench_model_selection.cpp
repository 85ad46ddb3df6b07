// Benchmark: full model selection over N relative poses (all candidates), against fitting one model
// (the baseline, measured in the same run); scaling from 10^3 to 10^6 poses.
#include "nullspace_studio/fitting/model_selection.h"
#include "nullspace_studio/synth/synth.h"

#include <chrono>
#include <cstdio>

using namespace nss;
using Clock = std::chrono::steady_clock;

namespace {

std::vector<Pose> grasps(size_t n)
{
    // Poses of the grasp skill (cylindrical), with 1.5 mm / 1 deg scatter and 10% gross outliers.
    auto truth = skillTruth("grasp");
    Rng rng(7);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Pose> out;
    for (size_t i = 0; i < n; ++i) {
        Pose p = truth->sample(rng);
        p.t += 0.0009 * Vec3(g(rng), g(rng), g(rng));
        p.R = p.R * expSO3(0.01 * Vec3(g(rng), g(rng), g(rng)));
        if (u(rng) < 0.1) p.t += 0.2 * Vec3(g(rng), g(rng), g(rng));
        out.push_back(p);
    }
    return out;
}

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

} // namespace

int main()
{
    std::printf("%10s %12s %14s %12s %10s %s\n", "poses", "select [ms]", "per pose [us]", "one fit [ms]", "ratio", "chosen");
    double perPose1e4 = 0;
    for (size_t n : {1000u, 10000u, 100000u, 1000000u}) {
        std::vector<Pose> poses = grasps(n);
        double best = 1e9, baseline = 1e9;
        std::string chosen;
        int reps = n <= 10000 ? 5 : 1;
        for (int r = 0; r < reps; ++r) {
            auto t0 = Clock::now();
            Selection s = selectModel(poses);
            best = std::min(best, seconds(t0));
            chosen = s.best() ? s.best()->model->name() : "none";
            SelectionOptions one;
            one.models = {"cylindrical"};
            t0 = Clock::now();
            selectModel(poses, one);
            baseline = std::min(baseline, seconds(t0));
        }
        double perPose = best / double(n) * 1e6;
        if (n == 10000) perPose1e4 = perPose;
        std::printf("%10zu %12.2f %14.3f %12.2f %10.1f %s\n", n, best * 1e3, perPose, baseline * 1e3, best / baseline,
                    chosen.c_str());
        if (n == 10000) std::printf("target: 10,000 poses <= 50 ms: %s\n", best <= 0.05 ? "met" : "NOT met");
        if (n == 1000000)
            std::printf("linearity: per-pose cost at 10^6 is %.2fx that at 10^4\n", perPose / perPose1e4);
    }
    return 0;
}
