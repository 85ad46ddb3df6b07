#pragma once
// Shared by the model fits: non-linear least squares (Eigen's Levenberg-Marquardt, numerical Jacobian),
// principal axes, subsampling.
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <vector>

namespace nss::detail {

using ResidualFn = std::function<void(const Eigen::VectorXd& params, Eigen::VectorXd& residuals)>;

// Minimises the sum of squared residuals over params (in place); returns the final cost.
double refineLeastSquares(const ResidualFn& f, Eigen::VectorXd& params, int residualCount, int maxEvaluations = 400);

// Principal axes of a point cloud: mean, and eigenvectors sorted by decreasing variance (columns).
void principalAxes(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& mean, Eigen::Matrix3d& axes,
                   Eigen::Vector3d& variances);

// The dominant axis of rotations relative to a reference (their rotation vectors' principal direction):
// the spin axis of a revolute or a OneParallel set, defined up to sign.
Eigen::Vector3d dominantRotationAxis(const std::vector<Eigen::Matrix3d>& rotations, const Eigen::Matrix3d& reference);

// At most n items, evenly spread over the sequence (fits run on these; all items are scored).
template <class T>
std::vector<T> evenSubsample(const std::vector<T>& items, size_t n)
{
    if (items.size() <= n) return items;
    std::vector<T> out;
    out.reserve(n);
    for (size_t i = 0; i < n; ++i) out.push_back(items[i * items.size() / n]);
    return out;
}

// v normalised, or the fallback when v is (numerically) zero or not finite.
inline Eigen::Vector3d unitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback)
{
    const double n = v.norm();
    return n > 1e-12 && std::isfinite(n) ? Eigen::Vector3d(v / n) : fallback;
}

} // namespace nss::detail
