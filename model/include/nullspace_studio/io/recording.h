#pragma once
// A motion-capture take in memory: tracked rigid bodies and markers over frames, gaps kept as missing.
#include "nullspace_studio/pose.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nss {

// One tracked rigid body (or skeleton bone): 7 doubles per frame, NaN where occluded.
struct BodyTrack
{
    std::string name;
    std::string id;
    std::string type;          // "Rigid Body" or "Bone"
    std::vector<double> data;  // per frame: qx, qy, qz, qw, x, y, z (metres)

    bool valid(size_t frame) const { return data[7 * frame + 3] == data[7 * frame + 3]; }
    size_t frameCountOf() const { return data.size() / 7; }
    Pose pose(size_t frame) const
    {
        const double* d = &data[7 * frame];
        return Pose::fromQuat(Quat(d[3], d[0], d[1], d[2]), Vec3(d[4], d[5], d[6]));
    }
};

// One marker (labelled, unlabelled or a rigid body's solved marker): 3 doubles per frame, NaN if missing.
struct MarkerTrack
{
    std::string name;
    std::string id;
    std::string type;          // "Marker", "Rigid Body Marker", "Bone Marker"
    std::vector<double> xyz;

    bool valid(size_t frame) const { return xyz[3 * frame] == xyz[3 * frame]; }
    Vec3 position(size_t frame) const { return Vec3(xyz[3 * frame], xyz[3 * frame + 1], xyz[3 * frame + 2]); }
};

struct Recording
{
    std::string file;
    std::string format;                         // "motive-csv" or "c3d"
    std::map<std::string, std::string> header;  // line-1 key/value pairs, as written
    double frameRate = 0;                       // export frame rate (Hz)
    std::vector<int64_t> frames;                // the take's Frame column (may start anywhere, may jump)
    std::vector<double> times;                  // seconds: frame / frameRate
    std::vector<long> lines;                    // source line of each frame, for error messages
    std::vector<BodyTrack> bodies;
    std::vector<MarkerTrack> markers;
    // What the file does not hold as its header says: a take cut short (frames promised and missing, a
    // last row cut off), one line each, naming the file.
    std::vector<std::string> warnings;

    size_t frameCount() const { return frames.size(); }
    const BodyTrack* body(const std::string& name) const;
    // Index of the row with the given Frame number, if present.
    std::optional<size_t> indexOfFrame(int64_t frame) const;
};

// A take recorded Z-up turned to the Y-up the editor draws: (x, y, z) -> (x, z, -y), a rotation of -90 deg
// about X, of every body pose and marker; its header's "Up Axis" says so. Both readers, on request or when
// a C3D file says +Z is up.
void turnZUpToYUp(Recording& rec);

// Bytes of memory this process can still take: MemAvailable, within RLIMIT_AS (SIZE_MAX if unknown).
size_t availableMemory();
// Why a take of `frames` frames with these tracks would not fit in `budget` bytes (0: availableMemory()),
// or "" when it fits: what a reader refuses a take with before it reserves the tracks.
std::string takeMemoryShortfall(size_t frames, size_t bodies, size_t markers, size_t budget);

} // namespace nss
