#pragma once
// The solver's time budgets (IK, the prioritised solver, NLopt's maxtime) are wall-clock limits that keep
// the editor responsive. A sanitized build runs every step several times slower, so there they stretch by
// NSS_TIME_BUDGET_SCALE (set by the build, 1 otherwise) and the solver searches as far as in a release build.
#ifndef NSS_TIME_BUDGET_SCALE
#define NSS_TIME_BUDGET_SCALE 1
#endif

namespace nss::detail {

// A budget of `ms` as this build's wall-clock milliseconds.
constexpr double budgetMs(double ms) { return ms * NSS_TIME_BUDGET_SCALE; }

} // namespace nss::detail
