#include "nss/recording.h"

#include <algorithm>

namespace nss {

const BodyTrack* Recording::body(const std::string& name) const
{
    for (const auto& b : bodies)
        if (b.name == name) return &b;
    return nullptr;
}

std::optional<size_t> Recording::indexOfFrame(int64_t frame) const
{
    // Frames are increasing in every export we have seen; fall back to a scan otherwise.
    auto it = std::lower_bound(frames.begin(), frames.end(), frame);
    if (it != frames.end() && *it == frame) return size_t(it - frames.begin());
    auto lin = std::find(frames.begin(), frames.end(), frame);
    if (lin != frames.end()) return size_t(lin - frames.begin());
    return std::nullopt;
}

} // namespace nss
