#include "nullspace_studio/manifolds/coordinates.h"

#include "nullspace_studio/pose.h"

#include <algorithm>
#include <cmath>

namespace nss {

double Coordinate::clamp(double x) const
{
    if (!angle) return std::clamp(x, lo, hi);
    if (fullCircle()) return wrapAngle(x);
    double y = lo + std::fmod(std::fmod(x - lo, 2 * M_PI) + 2 * M_PI, 2 * M_PI);  // y in [lo, lo + 2pi)
    if (y <= hi) return y;
    return (y - hi) < (lo + 2 * M_PI - y) ? hi : lo;
}

double Coordinate::uniform(Rng& rng) const
{
    if (fullCircle()) return std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    if (hi <= lo) return lo;
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

static void trimmedExtent(std::vector<double>& v, double trim, double& lo, double& hi)
{
    std::sort(v.begin(), v.end());
    size_t k = std::min(v.size() / 2, size_t(trim * double(v.size())));
    lo = v[k];
    hi = v[v.size() - 1 - k];
}

void setBoundsFrom(Coordinate& c, std::vector<double> v, double trim)
{
    if (v.empty()) { c.lo = c.hi = 0; return; }
    if (!c.angle) {
        trimmedExtent(v, trim, c.lo, c.hi);
        return;
    }
    for (double& x : v) x = wrapAngle(x);
    std::sort(v.begin(), v.end());
    double bestGap = v.front() + 2 * M_PI - v.back();
    size_t bestAfter = 0;  // the arc starts at v[bestAfter]
    for (size_t i = 1; i < v.size(); ++i)
        if (v[i] - v[i - 1] > bestGap) { bestGap = v[i] - v[i - 1]; bestAfter = i; }
    if (bestGap < 10 * M_PI / 180) { c.lo = -M_PI; c.hi = M_PI; return; }
    const double start = v[bestAfter];
    for (double& x : v) x = start + std::fmod(x - start + 4 * M_PI, 2 * M_PI);  // unwrapped onto the arc
    trimmedExtent(v, trim, c.lo, c.hi);
}

} // namespace nss
