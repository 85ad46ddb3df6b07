#pragma once
// A nullspace: a bounded set of relative poses (the constrained frame in the fixed frame) with a chart.
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/manifolds/coordinates.h"
#include "nullspace_studio/manifolds/joint_chain.h"
#include "nullspace_studio/pose.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nss {

// Offsets of a pose from a nullspace: position (m) and rotation (rad).
struct PoseResidual
{
    double translation = 0;
    double rotation = 0;
};

// Metric weights used when a model couples position and rotation.
struct PoseMetric
{
    double lengthScale = 0.1;  // metres per radian: 1 rad of rotation weighs as 10 cm of position
};

// A nullspace model: coordinates xi (one per DoF, each bounded) map to poses, and poses project back.
class NullspaceModel
{
public:
    virtual ~NullspaceModel();  // out of line: the library destroys what it allocates
    virtual std::string name() const = 0;       // e.g. "cylindrical", "plane×oneparallel"
    virtual std::string subgroup() const = 0;   // the displacement subgroup the set is a coset of, or ""
    int dof() const { return int(mCoords.size()); }
    // Free geometric parameters: the tie-break between models of equal DoF (fewer wins unless it fits worse).
    virtual int parameterCount() const = 0;
    const std::vector<Coordinate>& coordinates() const { return mCoords; }
    std::vector<Coordinate>& coordinates() { return mCoords; }

    // Coordinates of the nearest pose of the unbounded model.
    virtual void toCoordinates(const Pose& x, double* xi) const = 0;
    // The nearest pose of the unbounded model (models may override it with a faster direct form).
    virtual Pose nearest(const Pose& x) const;
    virtual Pose fromCoordinates(const double* xi) const = 0;
    // Fits the geometric parameters to poses (all assumed inliers); bounds are set separately. Without
    // refine, only the closed-form initialisation runs (for consensus and trimming rounds).
    virtual void fit(const std::vector<Pose>& samples, bool refine) = 0;
    virtual Json parameters() const = 0;
    virtual void setParameters(const Json& j) = 0;
    virtual std::unique_ptr<NullspaceModel> clone() const = 0;
    // The bounded nullspace as a chain of revolute and prismatic joints (mimic joints included), exactly:
    // every joint value within the limits gives a pose of the set and every pose is reached. None (and
    // why, in whyNot) for a model no such chain holds.
    virtual std::optional<JointChain> jointChain(std::string* whyNot = nullptr) const = 0;

    // The nearest pose in the model (bounded: coordinates clamped to their ranges).
    Pose project(const Pose& x, bool bounded = true) const;
    PoseResidual residual(const Pose& x, bool bounded = true) const;
    // A pose drawn uniformly over the bounded nullspace.
    Pose sample(Rng& rng) const;
    // Sets every coordinate's range to the extent of the given poses (less `trim` at each end).
    void setBoundsFrom(const std::vector<Pose>& samples, double trim = 0);

    Json toJson() const;

protected:
    virtual void sampleCoordinates(Rng& rng, double* xi) const;
    // Turns the chart so that coordinate bounds hug the samples (e.g. a plane's u/v axes).
    virtual void alignChart(const std::vector<Pose>&) {}
    std::vector<Coordinate> mCoords;
};

// Every model name the selection knows: products "T×R" and subgroup cosets.
std::vector<std::string> candidateModelNames();

// A product T×R: the position and the rotation are free of each other, so a pose's translation residual
// depends on its position alone and its rotation residual on its rotation alone (not so for the cosets).
bool positionAndRotationIndependent(const NullspaceModel& m);
// Such a product whose bounded set of positions is convex (a point, a segment, a rectangle of a plane, a
// box of r3): the distance of a position from it is convex, so over a box it is largest at a corner.
bool positionSetConvex(const NullspaceModel& m);
// Creates an unfitted model by name ("×" or "x" between the factors); nullptr if the name is unknown.
std::unique_ptr<NullspaceModel> makeModel(const std::string& name, const PoseMetric& metric = {});
// Reads a model written by toJson(); throws JsonFieldError naming the field.
std::unique_ptr<NullspaceModel> modelFromJson(const Json& j);

} // namespace nss
