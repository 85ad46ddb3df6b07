#pragma once
// The paper's translation manifolds (Table II, plus Sphere) and rotation manifolds (Table III, plus Fixed).
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/manifolds/coordinates.h"
#include "nullspace_studio/manifolds/joint_chain.h"
#include "nullspace_studio/pose.h"

#include <memory>
#include <string>
#include <vector>

namespace nss {

// A set of positions u of the constrained frame in the fixed frame, with chart coordinates.
class TranslationManifold
{
public:
    virtual ~TranslationManifold();  // out of line: the library destroys what it allocates
    virtual std::string name() const = 0;
    virtual std::vector<Coordinate> coordinateSpecs() const = 0;
    int dof() const { return int(coordinateSpecs().size()); }
    // Number of free geometric parameters (for comparing models of equal DoF).
    virtual int parameterCount() const = 0;
    // Coordinates of the nearest point of the unbounded manifold.
    virtual void toCoordinates(const Vec3& u, double* xi) const = 0;
    virtual Vec3 fromCoordinates(const double* xi) const = 0;
    // Distance from the unbounded manifold (the paper's distT), without going through coordinates.
    virtual double distance(const Vec3& u) const;
    // Uniform over the bounded manifold's area/length.
    virtual void sample(Rng& rng, const Coordinate* c, double* xi) const;
    // Least-squares fit to the points (all assumed inliers); without refine only the closed-form start
    // (cheap enough for the trimming rounds of a robust fit).
    virtual void fit(const std::vector<Vec3>& points, bool refine) = 0;
    // Turns the chart (not the set) so that a box of coordinates hugs the points; before bounds are set.
    virtual void alignChart(const std::vector<Vec3>&) {}
    virtual Json parameters() const = 0;
    virtual void setParameters(const Json& j) = 0;
    virtual std::unique_ptr<TranslationManifold> clone() const = 0;
    // Appends joints that move a frame over the bounded manifold (coordinates `first`... of the model,
    // bounds `c`) and leave it in the fixed frame's orientation; false (and why) where no chain holds it.
    virtual bool appendJoints(JointChain& chain, const Coordinate* c, int first, std::string* whyNot) const = 0;
};

// A set of rotations R of the constrained frame in the fixed frame, with chart coordinates.
class RotationManifold
{
public:
    virtual ~RotationManifold();  // out of line: the library destroys what it allocates
    virtual std::string name() const = 0;
    virtual std::vector<Coordinate> coordinateSpecs() const = 0;
    int dof() const { return int(coordinateSpecs().size()); }
    virtual int parameterCount() const = 0;
    virtual void toCoordinates(const Mat3& R, double* xi) const = 0;
    virtual Mat3 fromCoordinates(const double* xi) const = 0;
    // Geodesic angle to the unbounded manifold (the paper's distR), without going through coordinates.
    virtual double distance(const Mat3& R) const;
    virtual void sample(Rng& rng, const Coordinate* c, double* xi) const;
    virtual void fit(const std::vector<Mat3>& rotations, bool refine) = 0;
    virtual Json parameters() const = 0;
    virtual void setParameters(const Json& j) = 0;
    virtual std::unique_ptr<RotationManifold> clone() const = 0;
    // Appends joints that turn a frame over the bounded manifold (coordinates `first`... of the model,
    // bounds `c`), starting from the fixed frame's orientation; false (and why) where no chain holds it.
    virtual bool appendJoints(JointChain& chain, const Coordinate* c, int first, std::string* whyNot) const = 0;
};

std::unique_ptr<TranslationManifold> makeTranslationManifold(const std::string& name);  // nullptr if unknown
std::unique_ptr<RotationManifold> makeRotationManifold(const std::string& name);
const std::vector<std::string>& translationManifoldNames();  // "point", "line", ...
const std::vector<std::string>& rotationManifoldNames();     // "fixed", "oneparallel", ...

} // namespace nss
