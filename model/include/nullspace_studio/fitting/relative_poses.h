#pragma once
// The data set D = { T_F^-1 * T_C } of a take: the constrained frame in the fixed frame, frame by frame.
#include "nullspace_studio/io/recording.h"

#include <cstdint>
#include <string>
#include <vector>

namespace nss {

// An inclusive range of a take's Frame column; take is the take's position (0-based) among those fitted.
struct FrameRange
{
    int take = 0;
    int64_t first = 0, last = 0;
};

struct RelativePoses
{
    std::vector<Pose> poses;
    std::vector<int> take;         // which take each pose came from
    std::vector<int64_t> frame;    // its Frame number
    std::vector<double> rates;     // frames per second of each take (by take index; 0 or absent: unknown)
    size_t size() const { return poses.size(); }
    // Take `t`'s frame rate, or `fallback` where the poses do not know it (pooled takes may differ).
    double rate(int t, double fallback) const;
    void append(const RelativePoses& o);
    RelativePoses subset(const std::vector<char>& keep) const;
};

// Relative poses for every frame where both bodies are tracked (optionally restricted to ranges of
// this take). The offsets place the fixed and constrained frames on their bodies (a geometry's frame, or
// a point on the constrained body); identity uses the tracked frames themselves.
// Throws InputError naming the file when a body is missing or a range lies outside the take.
RelativePoses relativePoses(const Recording& rec, int takeIndex, const std::string& fixedBody,
                            const std::string& constrainedBody, const std::vector<FrameRange>& ranges,
                            const Pose& fixedOffset = {}, const Pose& constrainedOffset = {});

// Parses "A-B[,C-D...]" or "2:A-B" (take numbers 1-based on the command line). Throws std::invalid_argument.
std::vector<FrameRange> parseFrameRanges(const std::string& text);

} // namespace nss
