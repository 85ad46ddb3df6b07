#include "manifolds/least_squares.h"

#include "nullspace_studio/pose.h"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>

namespace nss::detail {
namespace {

struct Functor : Eigen::DenseFunctor<double>
{
    Functor(const ResidualFn& f, int n, int m) : Eigen::DenseFunctor<double>(n, m), fn(f) {}
    int operator()(const InputType& x, ValueType& fvec) const
    {
        Eigen::VectorXd r(values());
        fn(x, r);
        fvec = r;
        return 0;
    }
    const ResidualFn& fn;
};

} // namespace

double refineLeastSquares(const ResidualFn& f, Eigen::VectorXd& params, int m, int maxEvaluations)
{
    if (m < params.size()) return 0;
    Functor functor(f, int(params.size()), m);
    Eigen::NumericalDiff<Functor> nd(functor);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Functor>> lm(nd);
    lm.setMaxfev(maxEvaluations);
    lm.setXtol(1e-10);
    lm.setFtol(1e-10);
    Eigen::VectorXd x = params;
    lm.minimize(x);
    if (x.allFinite()) params = x;
    Eigen::VectorXd r(m);
    f(params, r);
    return r.squaredNorm();
}

Eigen::Vector3d dominantRotationAxis(const std::vector<Eigen::Matrix3d>& rotations, const Eigen::Matrix3d& reference)
{
    std::vector<Eigen::Vector3d> omega;
    omega.reserve(rotations.size());
    for (const auto& R : rotations) omega.push_back(nss::logSO3(R * reference.transpose()));
    Eigen::Vector3d mean, var;
    Eigen::Matrix3d axes;
    principalAxes(omega, mean, axes, var);
    return axes.col(0);
}

void principalAxes(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& mean, Eigen::Matrix3d& axes,
                   Eigen::Vector3d& variances)
{
    mean.setZero();
    for (const auto& p : pts) mean += p;
    mean /= double(std::max<size_t>(1, pts.size()));
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) C += (p - mean) * (p - mean).transpose();
    C /= double(std::max<size_t>(1, pts.size()));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    // Eigen sorts increasing; we want decreasing.
    for (int i = 0; i < 3; ++i) {
        axes.col(i) = es.eigenvectors().col(2 - i);
        variances[i] = es.eigenvalues()[2 - i];
    }
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
}

} // namespace nss::detail
