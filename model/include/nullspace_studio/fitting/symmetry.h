#pragma once
// DESIGN.md 2d: where the fixed object is rotationally symmetric, a turn about its axis demonstrated
// over part of the circle may be generalised to the whole circle.
#include "nullspace_studio/constraints/constraints.h"

#include <string>
#include <vector>

namespace nss {

// One bound that was widened, and what it had been.
struct Generalisation
{
    std::string coordinate;
    std::string about;  // body/geometry of the symmetric geometry
    double demonstratedMin = 0, demonstratedMax = 0;
};

// Widens to the full circle every angle coordinate of the model that turns about an axis of a cylinder
// or circle geometry of the fixed object (within the matching tolerances). Returns what it widened.
std::vector<Generalisation> generaliseSymmetricTurns(NullspaceModel& model, const InferenceContext& context,
                                                     const InferenceOptions& options = {});

} // namespace nss
