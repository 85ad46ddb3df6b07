#include "manifolds/product_model.h"

#include <cmath>

namespace nss {

ProductModel::ProductModel(std::unique_ptr<TranslationManifold> t, std::unique_ptr<RotationManifold> r)
    : mT(std::move(t)), mR(std::move(r))
{
    mCoords = mT->coordinateSpecs();
    for (auto& c : mR->coordinateSpecs()) mCoords.push_back(c);
}

bool positionAndRotationIndependent(const NullspaceModel& m) { return dynamic_cast<const ProductModel*>(&m) != nullptr; }

bool positionSetConvex(const NullspaceModel& m)
{
    const auto* p = dynamic_cast<const ProductModel*>(&m);
    if (!p) return false;
    const std::string t = p->translation().name();
    return t == "point" || t == "line" || t == "plane" || t == "r3";
}

ProductModel::ProductModel(const ProductModel& o) : NullspaceModel(o), mT(o.mT->clone()), mR(o.mR->clone()) {}

std::string ProductModel::subgroup() const
{
    const std::string t = mT->name(), r = mR->name();
    if (r == "fixed") {
        if (t == "point") return "identity";
        if (t == "line") return "prismatic";
        if (t == "plane") return "planar-translation";
        if (t == "r3") return "translation";
    }
    if (t == "r3" && r == "oneparallel") return "schoenflies";
    if (t == "r3" && r == "so3") return "se3";
    if (t == "plane" && r == "oneparallel") {
        Vec3 n = vec3Field(mT->parameters(), "normal"), v = vec3Field(mR->parameters(), "fixed_vector");
        if (std::abs(n.dot(v)) > std::cos(2.0 * M_PI / 180)) return "planar";
    }
    return "";
}

void ProductModel::toCoordinates(const Pose& x, double* xi) const
{
    mT->toCoordinates(x.t, xi);
    mR->toCoordinates(x.R, xi + mT->dof());
}

Pose ProductModel::fromCoordinates(const double* xi) const
{
    return {mR->fromCoordinates(xi + mT->dof()), mT->fromCoordinates(xi)};
}

// The translation's joints (which keep the frame's orientation), then the rotation's.
std::optional<JointChain> ProductModel::jointChain(std::string* whyNot) const
{
    JointChain c;
    if (!mT->appendJoints(c, mCoords.data(), 0, whyNot)) return std::nullopt;
    if (!mR->appendJoints(c, mCoords.data() + mT->dof(), mT->dof(), whyNot)) return std::nullopt;
    return c;
}

void ProductModel::sampleCoordinates(Rng& rng, double* xi) const
{
    mT->sample(rng, mCoords.data(), xi);
    mR->sample(rng, mCoords.data() + mT->dof(), xi + mT->dof());
}

void ProductModel::alignChart(const std::vector<Pose>& samples)
{
    std::vector<Vec3> ts;
    for (const auto& s : samples) ts.push_back(s.t);
    mT->alignChart(ts);
}

void ProductModel::fit(const std::vector<Pose>& samples, bool refine)
{
    std::vector<Vec3> ts;
    std::vector<Mat3> Rs;
    for (const auto& s : samples) {
        ts.push_back(s.t);
        Rs.push_back(s.R);
    }
    mT->fit(ts, refine);
    mR->fit(Rs, refine);
}

void ProductModel::setFactors(const TranslationManifold& t, const RotationManifold& r)
{
    mT = t.clone();
    mR = r.clone();
}

Json ProductModel::parameters() const
{
    return {{"translation", mT->parameters()}, {"rotation", mR->parameters()}};
}

void ProductModel::setParameters(const Json& j)
{
    if (!j.is_object() || !j.contains("translation") || !j.contains("rotation"))
        throw JsonFieldError("a product model needs 'translation' and 'rotation' parameters");
    mT->setParameters(j["translation"]);
    mR->setParameters(j["rotation"]);
}

} // namespace nss
