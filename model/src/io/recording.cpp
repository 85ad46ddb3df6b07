#include "nullspace_studio/io/recording.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include <sys/resource.h>
#include <unistd.h>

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

void turnZUpToYUp(Recording& rec)
{
    const Quat fix(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()));
    for (auto& m : rec.markers)
        for (size_t i = 0; i + 2 < m.xyz.size(); i += 3) {
            const double y = m.xyz[i + 1];
            m.xyz[i + 1] = m.xyz[i + 2], m.xyz[i + 2] = -y;
        }
    for (auto& b : rec.bodies)
        for (size_t i = 0; i < b.frameCountOf(); ++i) {
            if (!b.valid(i)) continue;
            double* d = &b.data[7 * i];
            const Quat q = fix * Quat(d[3], d[0], d[1], d[2]);
            const Vec3 t = fix * Vec3(d[4], d[5], d[6]);
            d[0] = q.x(), d[1] = q.y(), d[2] = q.z(), d[3] = q.w(), d[4] = t.x(), d[5] = t.y(), d[6] = t.z();
        }
    rec.header["Up Axis"] = "Z (turned to Y)";
}

size_t availableMemory()
{
    size_t avail = SIZE_MAX;
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    size_t kb = 0;
    while (meminfo >> key >> kb) {
        if (key == "MemAvailable:") {
            avail = kb * 1024;
            break;
        }
        meminfo.ignore(64, '\n');
    }
    rlimit lim{};
    if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) {
        size_t pages = 0;
        std::ifstream("/proc/self/statm") >> pages;
        const size_t used = pages * size_t(sysconf(_SC_PAGESIZE));
        avail = std::min(avail, size_t(lim.rlim_cur) > used ? size_t(lim.rlim_cur) - used : 0);
    }
    return avail;
}

std::string takeMemoryShortfall(size_t frames, size_t bodies, size_t markers, size_t budget)
{
    // Per frame: its number, time and source line, and the tracks' doubles.
    const double perFrame = double(sizeof(int64_t) + sizeof(double) + sizeof(long) + 7 * sizeof(double) * bodies + 3 * sizeof(double) * markers);
    const double need = double(frames) * perFrame;
    if (!budget) budget = availableMemory();
    if (need <= double(budget)) return "";
    char what[256];
    std::snprintf(what, sizeof what, "the take needs about %.2f GB of memory (%zu frames, %zu rigid bodies, %zu markers) and %.2f GB are available",
                  need / 1e9, frames, bodies, markers, double(budget) / 1e9);
    return what;
}

} // namespace nss
