#pragma once
// The paper's nullspace model: a translation manifold times an independent rotation manifold.
#include "nullspace_studio/manifolds/manifolds.h"
#include "nullspace_studio/manifolds/nullspace.h"

namespace nss {

// Position and rotation vary independently (paper Eq. 1-3): fitted factor by factor.
class ProductModel final : public NullspaceModel
{
public:
    ProductModel(std::unique_ptr<TranslationManifold> t, std::unique_ptr<RotationManifold> r);
    ProductModel(const ProductModel& o);
    std::string name() const override { return mT->name() + "×" + mR->name(); }
    std::string subgroup() const override;
    int parameterCount() const override { return mT->parameterCount() + mR->parameterCount(); }
    void toCoordinates(const Pose& x, double* xi) const override;
    Pose fromCoordinates(const double* xi) const override;
    void fit(const std::vector<Pose>& samples, bool refine) override;
    Json parameters() const override;
    void setParameters(const Json& j) override;
    std::unique_ptr<NullspaceModel> clone() const override { return std::make_unique<ProductModel>(*this); }
    std::optional<JointChain> jointChain(std::string* whyNot = nullptr) const override;

    const TranslationManifold& translation() const { return *mT; }
    const RotationManifold& rotation() const { return *mR; }
    // Installs separately fitted factors (the selection fits each factor once for all products).
    void setFactors(const TranslationManifold& t, const RotationManifold& r);

protected:
    void sampleCoordinates(Rng& rng, double* xi) const override;
    void alignChart(const std::vector<Pose>& samples) override;

private:
    std::unique_ptr<TranslationManifold> mT;
    std::unique_ptr<RotationManifold> mR;
};

} // namespace nss
