#pragma once
// Geometric constraints between a geometry of the constrained object and one of the fixed object
// (the paper's Sec. III-D, Table I): what an operator reads and edits instead of nullspace parameters.
#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/manifolds/nullspace.h"

#include <string>
#include <vector>

namespace nss {

enum class ConstraintType { Coincident, Concentric, Parallel, Perpendicular, Distance, Angle };
const char* constraintTypeName(ConstraintType t);

// A geometry taking part in a constraint: an object's named geometry, or one derived from the fit
// (name "derived:..."). Its value, in its body's frame, is kept so that a skill stands on its own.
struct GeometryRef
{
    std::string body;
    std::string name;
    bool derived = false;
    Geometry geometry;
};

// One constraint; Distance (m) and Angle (rad) carry a value (min == max) or a [min, max] range.
struct Constraint
{
    ConstraintType type = ConstraintType::Coincident;
    GeometryRef constrained, fixed;
    bool hasValue = false;
    double min = 0, max = 0;
    // Angle: "spin" (a turn about the preceding direction pair's fixed direction, from the fixed reference
    // direction to the constrained one) or "arc" (the constrained point's angle about a circle's normal).
    std::string about;
    // Direction pairs (Parallel, Concentric, Coincident planes): the constrained direction lies on the
    // fixed one reversed (CAD's anti-aligned mate).
    bool opposite = false;
    // Concentric: a screw (CAD's screw mate). Metres of advance along the fixed axis per turn about it
    // (right-handed, negative for a left-hand advance); 0 for none. It couples the spin Angle's range with
    // the height Distance's: the way back checks that they agree.
    double lead = 0;
    // Distance ranges along an object's axis: the range is a share of the fixed object's height, the
    // `height` of its geometry `scalesWith` (its value when the range was written is `scaleHeight`).
    // Re-binding to an object of another height scales the range with it.
    std::string scalesWith;
    double scaleHeight = 0;
};

Json toJson(const Constraint& c);
// Reads a constraint written by toJson; throws JsonFieldError naming the field.
Constraint constraintFromJson(const Json& j);

struct InferenceOptions
{
    double matchDistance = 0.005;                     // a fitted geometry matches an object's within these
    double matchAngle = 2.0 * 3.14159265358979 / 180;
};

struct InferredConstraints
{
    std::vector<Constraint> constraints;
    std::vector<std::string> notes;  // which geometries had to be derived, and why
};

// Where the fitted frames sit on their bodies, and the objects bound to those bodies (may be null).
struct InferenceContext
{
    std::string fixedBody, constrainedBody;
    Pose fixedOffset, constrainedOffset;  // frame on body: x_body = offset * x_frame
    const ObjectLibrary* objects = nullptr;
};

// Maps a fitted nullspace to constraints between named geometries (DESIGN.md 3): the fitted axes,
// points and planes are matched to the objects' own geometries; where none matches, a derived
// geometry is created and a note says so.
InferredConstraints inferConstraints(const NullspaceModel& model, const InferenceContext& context,
                                     const InferenceOptions& options = {});

// How far a relative pose is from satisfying a constraint (m for positions, rad for directions; 0 when
// it holds). Spin and arc angles are measured by the models themselves and are always 0 here.
double violation(const Constraint& c, const Pose& relative, const InferenceContext& context);

// The way back: the nullspace a constraint set allows (for the solver, and to show the effect of an
// edit). Handles what inference writes for the translation x rotation products of point, line, plane,
// circle, cylinder, sphere and r3 with every rotation, the cylindrical, helical, revolute and spherical
// cosets (Table I's rows among them) and a revolute joint whose pivot runs on a line or a circle; bounds
// that are not constraints (of a free rotation, a cone, the place on a sphere, the turn about a ball
// joint) come back free, a superset. Constraints the model does not need are checked on it: redundant
// ones are listed in `redundant` (if given); contradictory ones make it throw JobError naming them, as
// does a set it cannot rebuild (saying what is missing). Only the offsets of the context are used.
std::unique_ptr<NullspaceModel> nullspaceFromConstraints(const std::vector<Constraint>& constraints,
                                                         const InferenceContext& context,
                                                         std::vector<std::string>* redundant = nullptr);
std::string describe(const Constraint& c);  // "Coincident(Bottle/bottom, Table/top)"

// Retargeting: the constraints' named geometries re-bound to the objects of other bodies (a wider cup),
// by geometry name; derived geometries keep their values; ranges that scale with an object's height
// scale with the new one's. Throws InputError (naming the library) when a new object lacks a geometry
// the constraints use. Returns notes on what was re-bound.
std::vector<std::string> rebindConstraints(std::vector<Constraint>& constraints, const ObjectLibrary& objects,
                                           const std::string& oldFixed, const std::string& newFixed,
                                           const std::string& oldConstrained, const std::string& newConstrained);

// A stand-off Distance(plane, cylinder) (a palm from a cup's wall) decides where the constrained
// axis of a Concentric with that cylinder's axis lies: wall radius + stand-off from the plane. After a
// re-binding or an edit changes either, this moves the Concentric's constrained axis to match (the
// way back does the same), so every constraint keeps holding literally. Returns what it moved.
std::vector<std::string> propagateStandOffs(std::vector<Constraint>& constraints);

// A new lead for the screw constraints[screw] (a Concentric with a lead): the height Distance across its
// axis keeps where the turn ends (the lid seated) and spans the new lead's advance over the same turn.
// Throws JobError when the set has no turn range or height range for the screw.
void setScrewLead(std::vector<Constraint>& constraints, size_t screw, double lead);

} // namespace nss
