#pragma once
// Which pairs of a robot's links are never checked against each other, and why: MoveIt Setup Assistant's
// rules (adjacent over the links that carry geometry, in collision at rest, always or never in collision
// over random configurations) and an SRDF's disable_collisions. Computed once per robot file and cached
// by the file's content hash.
#include "nullspace_studio/kinematics/robot_model.h"

#include <map>
#include <optional>
#include <string>
#include <utility>

namespace nss {

struct AllowedCollisions
{
    enum class Reason { Adjacent, Default, Always, Never, Srdf };
    std::map<std::pair<std::string, std::string>, Reason> pairs;  // (a, b) with a < b

    bool allowed(const std::string& a, const std::string& b) const;
    void allow(const std::string& a, const std::string& b, Reason why);
    size_t count(Reason why) const;
};

const char* reasonName(AllowedCollisions::Reason why);

// The links with collision geometry that are adjacent in the tree once the links without any are taken
// out (a chain of geometry-less frames between two links makes them adjacent), as (a, b) with a < b.
std::vector<std::pair<std::string, std::string>> adjacentGeometryLinks(const RobotModel& model);

struct CollisionMatrixOptions
{
    int samples = 2000;               // random configurations of every joint within its limits
    double alwaysFraction = 0.95;     // in collision in at least this share of them: "always"
    std::optional<std::string> srdf;  // MoveIt's SRDF: its disable_collisions pairs are added
    std::string cacheDir;             // "" : $NSS_CACHE_DIR, else $XDG_CACHE_HOME or ~/.cache, /nullspace-studio
    bool useCache = true;
    unsigned long long seed = 1;
};

// Adjacent and default pairs only: no sampling (what a robot needs before its matrix is known).
AllowedCollisions basicAllowedCollisions(const RobotModel& model);

// The whole matrix: adjacent, default, always and never (sampled), and the SRDF's pairs. The sampled part
// is read from the cache when the robot file's content (and the options) are unchanged; otherwise
// computed and written there (a cache that cannot be written is no error). `fromCache`, when given, says
// which happened. Throws InputError for a bad SRDF.
AllowedCollisions robotAllowedCollisions(const RobotModel& model, const CollisionMatrixOptions& options = {},
                                         bool* fromCache = nullptr);

} // namespace nss
