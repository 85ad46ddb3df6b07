#include "nullspace_studio/collision/collision_matrix.h"

#include "collision/fcl_shapes.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/kinematics/kinematics.h"
#include "nullspace_studio/kinematics/robot_files.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace nss {

namespace {

std::pair<std::string, std::string> ordered(const std::string& a, const std::string& b)
{
    return a < b ? std::pair{a, b} : std::pair{b, a};
}

// The parts of each link, and link poses at a configuration.
struct Links
{
    const RobotModel* model;
    std::vector<fclshapes::RobotPart> parts;
    std::vector<std::vector<size_t>> partsOf;  // per link

    explicit Links(const RobotModel& m) : model(&m), parts(fclshapes::robotParts(m, nullptr)), partsOf(m.links.size())
    {
        for (size_t k = 0; k < parts.size(); ++k) partsOf[size_t(parts[k].link)].push_back(k);
    }
    bool touch(int a, int b, const std::vector<Pose>& poses) const
    {
        for (size_t i : partsOf[size_t(a)])
            for (size_t j : partsOf[size_t(b)])
                if (fclshapes::collide(*parts[i].geometry, poses[size_t(a)] * parts[i].offset, *parts[j].geometry,
                                       poses[size_t(b)] * parts[j].offset))
                    return true;
        return false;
    }
    std::vector<int> withGeometry() const
    {
        std::vector<int> out;
        for (size_t l = 0; l < partsOf.size(); ++l)
            if (!partsOf[l].empty()) out.push_back(int(l));
        return out;
    }
};

std::string cacheFolder(const CollisionMatrixOptions& o)
{
    if (!o.cacheDir.empty()) return o.cacheDir;
    if (const char* d = std::getenv("NSS_CACHE_DIR"); d && *d) return d;
    if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/nullspace-studio";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/nullspace-studio";
    return "";
}

// FNV-1a over the robot file and the sampling options: the cache key.
std::string contentKey(const RobotModel& m, const CollisionMatrixOptions& o)
{
    std::ifstream in(m.file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf() << "|v1|" << o.samples << "|" << o.alwaysFraction << "|" << o.seed;
    unsigned long long h = 1469598103934665603ull;
    for (unsigned char c : ss.str()) h = (h ^ c) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", h);
    return hex;
}

// Random configurations of every joint; a pair that collided once is never "never", one that missed more
// often than the always-share allows is never "always": both stop being checked.
void samplePairs(const Links& links, const CollisionMatrixOptions& o, AllowedCollisions& out)
{
    const RobotModel& m = *links.model;
    const std::vector<int> geo = links.withGeometry();
    struct Candidate
    {
        int a, b;
        long hits = 0, misses = 0;
        bool open = true;
    };
    std::vector<Candidate> pairs;
    for (size_t i = 0; i < geo.size(); ++i)
        for (size_t j = i + 1; j < geo.size(); ++j)
            if (!out.allowed(m.links[size_t(geo[i])].name, m.links[size_t(geo[j])].name)) pairs.push_back({geo[i], geo[j]});
    const long maxMisses = long(std::floor((1 - o.alwaysFraction) * o.samples));
    std::mt19937_64 rng(o.seed);
    std::vector<double> q = restJointValues(m);
    for (int s = 0; s < o.samples; ++s) {
        for (size_t j = 0; j < m.joints.size(); ++j) {
            const RobotJoint& joint = m.joints[j];
            if (joint.type == JointType::Fixed || joint.mimic) continue;
            const double lo = joint.limits ? joint.limits->lower : -M_PI, hi = joint.limits ? joint.limits->upper : M_PI;
            q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        const std::vector<Pose> poses = linkPoses(m, q);
        for (Candidate& c : pairs) {
            if (!c.open) continue;
            if (links.touch(c.a, c.b, poses)) ++c.hits;
            else ++c.misses;
            c.open = !(c.hits > 0 && c.misses > maxMisses);
        }
    }
    for (const Candidate& c : pairs) {
        const std::string &a = m.links[size_t(c.a)].name, &b = m.links[size_t(c.b)].name;
        if (c.hits == 0) out.allow(a, b, AllowedCollisions::Reason::Never);
        else if (c.misses <= maxMisses) out.allow(a, b, AllowedCollisions::Reason::Always);
    }
}

std::optional<AllowedCollisions> readCache(const std::string& file)
{
    std::ifstream in(file);
    if (!in) return std::nullopt;
    try {
        const Json j = Json::parse(in);
        AllowedCollisions out;
        for (const Json& p : j.at("pairs")) {
            const std::string why = p.at(2).get<std::string>();
            out.allow(p.at(0).get<std::string>(), p.at(1).get<std::string>(),
                      why == "always" ? AllowedCollisions::Reason::Always : AllowedCollisions::Reason::Never);
        }
        return out;
    } catch (const std::exception&) {
        return std::nullopt;  // a damaged cache entry is computed again
    }
}

void writeCache(const std::string& file, const AllowedCollisions& sampled, const RobotModel& m)
{
    Json pairs = Json::array();
    for (const auto& [p, why] : sampled.pairs) pairs.push_back({p.first, p.second, reasonName(why)});
    const Json j = {{"format", "nullspace-studio.collision-matrix"}, {"version", 1}, {"robot", m.file}, {"pairs", pairs}};
    try {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(file).parent_path(), ec);
        writeFileAtomically(file, j.dump(1) + "\n");
    } catch (const InputError&) {
        // A read-only or full cache folder costs the next run the sampling, nothing else.
    }
}

} // namespace

bool AllowedCollisions::allowed(const std::string& a, const std::string& b) const { return pairs.count(ordered(a, b)) > 0; }

void AllowedCollisions::allow(const std::string& a, const std::string& b, Reason why)
{
    pairs.emplace(ordered(a, b), why);  // the first reason found stays
}

size_t AllowedCollisions::count(Reason why) const
{
    size_t n = 0;
    for (const auto& [p, r] : pairs) n += r == why;
    return n;
}

const char* reasonName(AllowedCollisions::Reason why)
{
    switch (why) {
    case AllowedCollisions::Reason::Adjacent: return "adjacent";
    case AllowedCollisions::Reason::Default: return "default";
    case AllowedCollisions::Reason::Always: return "always";
    case AllowedCollisions::Reason::Never: return "never";
    case AllowedCollisions::Reason::Srdf: return "srdf";
    }
    return "";
}

std::vector<std::pair<std::string, std::string>> adjacentGeometryLinks(const RobotModel& m)
{
    std::vector<std::pair<std::string, std::string>> out;
    for (size_t l = 0; l < m.links.size(); ++l) {
        if (m.links[l].collisions.empty()) continue;
        // Up through the links that carry no collision geometry to the first that does.
        int link = int(l);
        for (size_t steps = 0; steps <= m.links.size(); ++steps) {
            const int j = m.links[size_t(link)].parentJoint;
            if (j < 0) break;
            link = m.joints[size_t(j)].parentLink;
            if (!m.links[size_t(link)].collisions.empty()) {
                out.push_back(ordered(m.links[l].name, m.links[size_t(link)].name));
                break;
            }
        }
    }
    return out;
}

AllowedCollisions basicAllowedCollisions(const RobotModel& m)
{
    AllowedCollisions out;
    for (const auto& [a, b] : adjacentGeometryLinks(m)) out.allow(a, b, AllowedCollisions::Reason::Adjacent);
    const Links links(m);
    const std::vector<Pose> rest = linkPoses(m, restJointValues(m));
    const std::vector<int> geo = links.withGeometry();
    for (size_t i = 0; i < geo.size(); ++i)
        for (size_t j = i + 1; j < geo.size(); ++j) {
            const std::string &a = m.links[size_t(geo[i])].name, &b = m.links[size_t(geo[j])].name;
            if (!out.allowed(a, b) && links.touch(geo[i], geo[j], rest)) out.allow(a, b, AllowedCollisions::Reason::Default);
        }
    return out;
}

AllowedCollisions robotAllowedCollisions(const RobotModel& m, const CollisionMatrixOptions& o, bool* fromCache)
{
    AllowedCollisions out = basicAllowedCollisions(m);
    const std::string folder = o.useCache ? cacheFolder(o) : "";
    const std::string file = folder.empty() ? "" : folder + "/collision-matrix-" + contentKey(m, o) + ".json";
    std::optional<AllowedCollisions> sampled = file.empty() ? std::nullopt : readCache(file);
    if (fromCache) *fromCache = sampled.has_value();
    if (!sampled && o.samples <= 0) sampled = AllowedCollisions{};
    if (!sampled) {
        AllowedCollisions fresh = out;
        samplePairs(Links(m), o, fresh);
        sampled = AllowedCollisions{};
        for (const auto& [p, why] : fresh.pairs)
            if (why == AllowedCollisions::Reason::Always || why == AllowedCollisions::Reason::Never) sampled->pairs.emplace(p, why);
        if (!file.empty()) writeCache(file, *sampled, m);
    }
    for (const auto& [p, why] : sampled->pairs) out.allow(p.first, p.second, why);
    if (o.srdf)
        for (const auto& [a, b] : readDisabledCollisions(*o.srdf)) out.allow(a, b, AllowedCollisions::Reason::Srdf);
    return out;
}

} // namespace nss
