#include "nss/coordinates.h"

#include "nss/pose.h"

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

void setBoundsFrom(Coordinate& c, std::vector<double> v)
{
    if (v.empty()) { c.lo = c.hi = 0; return; }
    if (!c.angle) {
        auto [mn, mx] = std::minmax_element(v.begin(), v.end());
        c.lo = *mn;
        c.hi = *mx;
        return;
    }
    for (double& x : v) x = wrapAngle(x);
    std::sort(v.begin(), v.end());
    double bestGap = v.front() + 2 * M_PI - v.back();
    size_t bestAfter = 0;  // the arc starts at v[bestAfter]
    for (size_t i = 1; i < v.size(); ++i)
        if (v[i] - v[i - 1] > bestGap) { bestGap = v[i] - v[i - 1]; bestAfter = i; }
    if (bestGap < 10 * M_PI / 180) { c.lo = -M_PI; c.hi = M_PI; return; }
    c.lo = v[bestAfter];
    c.hi = c.lo + (2 * M_PI - bestGap);
}

} // namespace nss
