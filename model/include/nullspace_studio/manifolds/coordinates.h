#pragma once
// Bounded coordinates of a nullspace chart: each free coordinate with its demonstrated range.
#include <random>
#include <string>
#include <vector>

namespace nss {

using Rng = std::mt19937_64;

// One free coordinate of a nullspace (an extent along a line, an arc angle, a spin angle...).
struct Coordinate
{
    std::string name;
    bool angle = false;      // periodic (radians); ranges may wrap
    bool radians = false;    // an angle that does not wrap (a helix's turn); periodic ones are radians too
    double lo = 0, hi = 0;   // bounds; for angles hi - lo >= 2*pi means the full circle

    bool fullCircle() const { return angle && hi - lo >= 2 * 3.14159265358979323846 - 1e-9; }
    // The nearest value inside the bounds (angles: the nearer end, going round the circle).
    double clamp(double x) const;
    double uniform(Rng& rng) const;
};

// Sets a coordinate's bounds to the extent of the given values, without the `trim` share at each end
// (the last frames of an approach that already lie within the thresholds). Angles: the smallest arc
// covering them; an arc whose largest gap is under 10 degrees becomes the full circle.
void setBoundsFrom(Coordinate& c, std::vector<double> values, double trim = 0);

} // namespace nss
