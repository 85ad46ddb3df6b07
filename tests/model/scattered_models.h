#pragma once
// Test models with parameters nobody chose: each candidate fitted to poses scattered around a working
// point (a 30 cm box, rotations within half a radian), bounds from their coordinates; with `whole`, every
// angle a full turn and every rotation vector past pi (the whole group).
#include "nullspace_studio/manifolds/nullspace.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>

namespace nss::test {

inline std::unique_ptr<NullspaceModel> scatteredModel(const std::string& name, Rng& rng, bool whole)
{
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Pose> poses;
    for (int i = 0; i < 60; ++i)
        poses.push_back({expSO3(0.5 * Vec3(u(rng), u(rng), u(rng))), Vec3(0.4 + 0.15 * u(rng), 0.1 * u(rng), 0.2 + 0.15 * u(rng))});
    auto m = makeModel(name);
    m->fit(poses, true);
    m->setBoundsFrom(poses, 0.01);
    if (whole)
        for (Coordinate& c : m->coordinates()) {
            if (c.angle) c.lo = -M_PI, c.hi = M_PI;
            if (c.name == "wx" || c.name == "wy" || c.name == "wz") c.lo = -M_PI - 0.1, c.hi = M_PI + 0.1;
        }
    return m;
}

} // namespace nss::test
