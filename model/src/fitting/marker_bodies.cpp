// Kabsch/Horn: the rotation that best maps the template's markers onto those seen (SVD of their
// cross-covariance), the translation between their centroids, and the residual that tells a good fit.
#include "nullspace_studio/fitting/marker_bodies.h"

#include "nullspace_studio/error.h"
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/io/json_util.h"

#include <Eigen/SVD>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace nss {
namespace {

struct Fit
{
    Pose pose;
    double rms = HUGE_VAL;
    size_t worst = 0;  // the marker (index into the inputs) farthest from the fit
};

Fit kabsch(const std::vector<Vec3>& model, const std::vector<Vec3>& seen)
{
    Fit f;
    const size_t n = model.size();
    Vec3 cm = Vec3::Zero(), cs = Vec3::Zero();
    for (size_t i = 0; i < n; ++i) cm += model[i], cs += seen[i];
    cm /= double(n), cs /= double(n);
    Mat3 H = Mat3::Zero();
    for (size_t i = 0; i < n; ++i) H += (model[i] - cm) * (seen[i] - cs).transpose();
    Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    // Collinear markers leave the turn about their line undetermined: no pose.
    if (svd.singularValues()[1] < 1e-10 * std::max(1.0, svd.singularValues()[0])) return f;
    Mat3 D = Mat3::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    f.pose.R = svd.matrixV() * D * svd.matrixU().transpose();
    f.pose.t = cs - f.pose.R * cm;
    double sum = 0, worst = -1;
    for (size_t i = 0; i < n; ++i) {
        const double e = (f.pose * model[i] - seen[i]).squaredNorm();
        sum += e;
        if (e > worst) worst = e, f.worst = i;
    }
    f.rms = std::sqrt(sum / double(n));
    return f;
}

} // namespace

bool hasMarkerBodies(const ObjectLibrary& objects)
{
    for (const auto& o : objects.objects)
        if (!o.markers.empty()) return true;
    return false;
}

std::vector<MarkerBodyReport> addMarkerBodies(Recording& rec, const ObjectLibrary& objects, const MarkerBodyOptions& o)
{
    std::vector<MarkerBodyReport> reports;
    const size_t frames = rec.frameCount();
    for (const auto& obj : objects.objects) {
        if (obj.markers.empty()) continue;
        std::vector<const MarkerTrack*> tracks;
        for (const auto& name : obj.markers) {
            const MarkerTrack* t = nullptr;
            for (const auto& m : rec.markers)
                if (m.name == name) t = &m;
            if (!t) throw InputError(objects.file, 0, "object '" + obj.name + "': marker '" + name + "' is not in " + rec.file);
            tracks.push_back(t);
        }
        // The template: as given, or the markers where all are first seen, about their centroid.
        std::vector<Vec3> model = obj.markerPositions;
        if (model.empty()) {
            for (size_t f = 0; f < frames && model.empty(); ++f) {
                bool all = true;
                for (const auto* t : tracks) all &= t->valid(f);
                if (!all) continue;
                Vec3 c = Vec3::Zero();
                for (const auto* t : tracks) c += t->position(f);
                c /= double(tracks.size());
                for (const auto* t : tracks) model.push_back(t->position(f) - c);
            }
            if (model.empty())
                throw InputError(objects.file, 0, "object '" + obj.name + "': its markers are never all seen in one frame of " + rec.file +
                                                      ": give their 'marker_positions'");
        }
        if (kabsch(model, model).rms == HUGE_VAL)
            throw InputError(objects.file, 0, "object '" + obj.name + "': its markers lie on a line, which fixes no frame");
        MarkerBodyReport r;
        r.body = obj.body;
        BodyTrack body{obj.body, "markers", "Rigid Body", {}};
        body.data.reserve(7 * frames);
        const double nan = std::nan("");
        for (size_t f = 0; f < frames; ++f) {
            std::vector<Vec3> m, s;
            for (size_t k = 0; k < tracks.size(); ++k)
                if (tracks[k]->valid(f)) m.push_back(model[k]), s.push_back(tracks[k]->position(f));
            Fit fit;
            if (m.size() >= 3) {
                fit = kabsch(m, s);
                if (fit.rms > o.maxResidual && m.size() >= 4) {
                    m.erase(m.begin() + long(fit.worst)), s.erase(s.begin() + long(fit.worst));
                    fit = kabsch(m, s);
                    if (fit.rms <= o.maxResidual) ++r.leftOut;
                }
            }
            if (m.size() < 3) ++r.tooFew;
            else if (!(fit.rms <= o.maxResidual)) ++r.rejected;
            if (m.size() < 3 || !(fit.rms <= o.maxResidual)) {
                body.data.insert(body.data.end(), 7, nan);
                continue;
            }
            ++r.fitted;
            const Quat q(fit.pose.R);
            body.data.insert(body.data.end(), {q.x(), q.y(), q.z(), q.w(), fit.pose.t.x(), fit.pose.t.y(), fit.pose.t.z()});
        }
        bool replaced = false;
        for (auto& b : rec.bodies)
            if (b.name == obj.body) b = body, replaced = true;
        if (replaced)
            rec.warnings.push_back(rec.file + ": warning: body '" + obj.body + "' is built from the markers of object '" + obj.name +
                                   "', not taken from the file");
        else
            rec.bodies.push_back(std::move(body));
        if (r.rejected)
            rec.warnings.push_back(rec.file + ": warning: body '" + obj.body + "': " + std::to_string(r.rejected) +
                                   " frames left missing, their markers do not fit the template within " +
                                   std::to_string(int(std::lround(o.maxResidual * 1000))) + " mm (a swapped or lost marker)");
        reports.push_back(r);
    }
    return reports;
}

void addMarkerObject(const std::string& path, const std::string& name, const std::vector<std::string>& markers,
                     const Recording& take)
{
    if (name.empty()) throw std::invalid_argument("a body built from markers needs a name");
    if (markers.size() < 3) throw std::invalid_argument("a rigid body needs three or more markers");
    for (const auto& b : take.bodies)
        if (b.name == name) throw InputError(path, 0, "the take already has a rigid body named '" + name + "'");
    Json doc = {{"objects", Json::array()}};
    if (std::filesystem::exists(path)) {
        const ObjectLibrary current = readObjectLibrary(path);  // refuses a broken library, naming its line
        for (const auto& o : current.objects)
            if (o.name == name || o.body == name) throw InputError(path, 0, "there is already an object or body named '" + name + "'");
        std::ifstream in(path);
        doc = Json::parse(in);
    }
    ObjectLibrary trial;
    trial.file = path;
    ObjectDef def;
    def.name = def.body = name;
    def.markers = markers;
    trial.objects.push_back(def);
    Recording copy = take;
    addMarkerBodies(copy, trial);  // throws, naming the library, for a marker not in the take or never all seen
    Json object = {{"name", name}, {"body", name}, {"markers", markers}, {"geometries", Json::array()}};
    doc["objects"].push_back(object);
    writeFileAtomically(path, jsonText(doc));
}

} // namespace nss
