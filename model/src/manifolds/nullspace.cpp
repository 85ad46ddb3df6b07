#include "nullspace_studio/manifolds/nullspace.h"

#include "nullspace_studio/manifolds/manifolds.h"
#include "manifolds/path_models.h"
#include "manifolds/product_model.h"
#include "manifolds/subgroup_models.h"

namespace nss {

NullspaceModel::~NullspaceModel() = default;

Pose NullspaceModel::nearest(const Pose& x) const
{
    double xi[8];
    toCoordinates(x, xi);
    return fromCoordinates(xi);
}

Pose NullspaceModel::project(const Pose& x, bool bounded) const
{
    if (!bounded) return nearest(x);
    double xi[8];
    toCoordinates(x, xi);
    if (bounded)
        for (int i = 0; i < dof(); ++i) xi[i] = mCoords[i].clamp(xi[i]);
    return fromCoordinates(xi);
}

PoseResidual NullspaceModel::residual(const Pose& x, bool bounded) const
{
    Pose p = project(x, bounded);
    return {(p.t - x.t).norm(), rotationAngle(p.R, x.R)};
}

void NullspaceModel::sampleCoordinates(Rng& rng, double* xi) const
{
    for (int i = 0; i < dof(); ++i) xi[i] = mCoords[i].uniform(rng);
}

Pose NullspaceModel::sample(Rng& rng) const
{
    double xi[8];
    sampleCoordinates(rng, xi);
    return fromCoordinates(xi);
}

void NullspaceModel::setBoundsFrom(const std::vector<Pose>& samples, double trim)
{
    alignChart(samples);
    std::vector<std::vector<double>> values(dof());
    double xi[8];
    for (const auto& s : samples) {
        toCoordinates(s, xi);
        for (int i = 0; i < dof(); ++i) values[i].push_back(xi[i]);
    }
    for (int i = 0; i < dof(); ++i) nss::setBoundsFrom(mCoords[i], std::move(values[i]), trim);
}

Json NullspaceModel::toJson() const
{
    Json j;
    j["model"] = name();
    j["dof"] = dof();
    if (!subgroup().empty()) j["subgroup"] = subgroup();
    j["parameters"] = parameters();
    Json coords = Json::array();
    for (const auto& c : mCoords) {
        Json cj = {{"name", c.name}, {"unit", c.angle || c.radians ? "rad" : "m"}, {"min", c.lo}, {"max", c.hi}};
        if (c.angle) cj["full_circle"] = c.fullCircle();
        coords.push_back(cj);
    }
    j["coordinates"] = coords;
    return j;
}

std::vector<std::string> candidateModelNames()
{
    std::vector<std::string> names;
    for (const auto& t : translationManifoldNames())
        for (const auto& r : rotationManifoldNames()) names.push_back(t + "×" + r);
    for (const auto& s : subgroupModelNames()) names.push_back(s);
    for (const auto& s : pathModelNames()) names.push_back(s);
    return names;
}

std::unique_ptr<NullspaceModel> makeModel(const std::string& name, const PoseMetric& metric)
{
    for (const char* sep : {"×", "x", "*"}) {
        auto at = name.find(sep);
        if (at == std::string::npos) continue;
        auto t = makeTranslationManifold(name.substr(0, at));
        auto r = makeRotationManifold(name.substr(at + std::string(sep).size()));
        if (t && r) return std::make_unique<ProductModel>(std::move(t), std::move(r));
    }
    if (auto m = makePathModel(name)) return m;
    return makeSubgroupModel(name, metric);
}

std::unique_ptr<NullspaceModel> modelFromJson(const Json& j)
{
    if (!j.is_object()) throw JsonFieldError("'nullspace' must be an object");
    if (!j.contains("model") || !j["model"].is_string()) throw JsonFieldError("missing field 'nullspace.model'");
    PoseMetric metric;
    if (j.contains("length_scale_m")) metric.lengthScale = numberField(j, "length_scale_m");
    auto m = makeModel(j["model"].get<std::string>(), metric);
    if (!m) throw JsonFieldError("unknown nullspace model '" + j["model"].get<std::string>() + "'");
    if (!j.contains("parameters")) throw JsonFieldError("missing field 'nullspace.parameters'");
    try {
        m->setParameters(j["parameters"]);
    } catch (const JsonFieldError& e) {
        throw JsonFieldError(std::string("nullspace.parameters: ") + e.what());
    }
    if (!j.contains("coordinates") || !j["coordinates"].is_array() || int(j["coordinates"].size()) != m->dof())
        throw JsonFieldError("'nullspace.coordinates' must list " + std::to_string(m->dof()) + " coordinates for " +
                             m->name());
    for (int i = 0; i < m->dof(); ++i) {
        const Json& c = j["coordinates"][i];
        auto& coord = m->coordinates()[i];
        if (!c.is_object() || c.value("name", std::string()) != coord.name)
            throw JsonFieldError("nullspace.coordinates[" + std::to_string(i) + "] must be named '" + coord.name + "'");
        coord.lo = numberField(c, "min");
        coord.hi = numberField(c, "max");
        if (coord.hi < coord.lo)
            throw JsonFieldError("nullspace.coordinates[" + std::to_string(i) + "]: max is below min");
    }
    return m;
}

} // namespace nss
