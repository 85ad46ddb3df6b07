#pragma once
// Non-linear least squares (Eigen's Levenberg-Marquardt, numerical Jacobian) for model refinement.
#include <Eigen/Core>
#include <functional>

namespace nss::detail {

using ResidualFn = std::function<void(const Eigen::VectorXd& params, Eigen::VectorXd& residuals)>;

// Minimises the sum of squared residuals over params (in place); returns the final cost.
double refineLeastSquares(const ResidualFn& f, Eigen::VectorXd& params, int residualCount, int maxEvaluations = 400);

// Principal axes of a point cloud: mean, and eigenvectors sorted by decreasing variance (columns).
void principalAxes(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& mean, Eigen::Matrix3d& axes,
                   Eigen::Vector3d& variances);

} // namespace nss::detail
