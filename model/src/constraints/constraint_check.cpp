// Evaluating a constraint on a relative pose: the residual of the relation it states.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/error.h"

#include <cmath>
#include <cstdio>

namespace nss {

std::string describe(const Constraint& c)
{
    return std::string(constraintTypeName(c.type)) + "(" + c.constrained.body + "/" + c.constrained.name + ", " + c.fixed.body +
           "/" + c.fixed.name + ")";
}

namespace {

struct G
{
    std::string type;
    Vec3 p, d;
    double r;
};

double toCircle(const Vec3& q, const G& c)
{
    Vec3 v = q - c.p;
    double axial = v.dot(c.d), radial = (v - axial * c.d).norm();
    return std::hypot(axial, radial - c.r);
}
double outside(double v, double lo, double hi) { return v < lo ? lo - v : v > hi ? v - hi : 0.0; }

// A range that is a share of the fixed object's height follows the new object's height.
void scaleWithHeight(Constraint& c, const ObjectLibrary& objects, std::vector<std::string>& notes)
{
    const ObjectDef* obj = objects.objectForBody(c.fixed.body);
    const Geometry* geo = obj ? obj->geometry(c.scalesWith) : nullptr;
    if (!geo || !(geo->height > 0))
        throw InputError(objects.file, 0, "the range of " + describe(c) + " scales with the height of '" + c.scalesWith + "', which object '" +
                                              (obj ? obj->name : c.fixed.body) + "' does not give");
    if (geo->height == c.scaleHeight) return;
    const double f = geo->height / c.scaleHeight;
    c.min *= f;
    c.max *= f;
    char what[160];
    std::snprintf(what, sizeof what, " range scaled x%.3g with the height of %s/%s (%.1f -> %.1f mm)", f, c.fixed.body.c_str(),
                  c.scalesWith.c_str(), 1000 * c.scaleHeight, 1000 * geo->height);
    c.scaleHeight = geo->height;
    notes.push_back(describe(c) + what);
}

} // namespace

std::vector<std::string> rebindConstraints(std::vector<Constraint>& constraints, const ObjectLibrary& objects,
                                           const std::string& oldFixed, const std::string& newFixed,
                                           const std::string& oldConstrained, const std::string& newConstrained)
{
    std::vector<std::string> notes;
    auto rebind = [&](GeometryRef& g, const std::string& from, const std::string& to) {
        if (g.body != from) return;
        g.body = to;
        if (g.derived) return;
        const ObjectDef* obj = objects.objectForBody(to);
        if (!obj) throw InputError(objects.file, 0, "no object is bound to body '" + to + "'");
        const Geometry* geo = obj->geometry(g.name);
        if (!geo) throw InputError(objects.file, 0, "object '" + obj->name + "' has no geometry '" + g.name + "', which the skill uses");
        if (geo->type != g.geometry.type)
            throw InputError(objects.file, 0, "geometry '" + obj->name + "/" + g.name + "' is a " + geo->type + ", the skill needs a " + g.geometry.type);
        g.geometry = *geo;
        notes.push_back(from + "/" + g.name + " -> " + to + "/" + g.name);
    };
    for (auto& c : constraints) {
        const bool moved = c.fixed.body == oldFixed && oldFixed != newFixed;
        rebind(c.fixed, oldFixed, newFixed);
        rebind(c.constrained, oldConstrained, newConstrained);
        if (moved && !c.scalesWith.empty()) scaleWithHeight(c, objects, notes);
    }
    for (auto& n : propagateStandOffs(constraints)) notes.push_back(n);
    return notes;
}

std::vector<std::string> propagateStandOffs(std::vector<Constraint>& constraints)
{
    std::vector<std::string> notes;
    for (const auto& d : constraints) {
        if (d.type != ConstraintType::Distance || !d.hasValue || d.constrained.geometry.type != "plane" ||
            d.fixed.geometry.type != "cylinder")
            continue;
        const Geometry& plane = d.constrained.geometry;
        const Geometry& wall = d.fixed.geometry;
        for (auto& c : constraints) {
            if (c.type != ConstraintType::Concentric || c.constrained.body != d.constrained.body ||
                c.fixed.body != d.fixed.body || lineAngle(c.fixed.geometry.direction, wall.direction) > 1e-6 ||
                distanceToLine(wall.point, c.fixed.geometry.point, c.fixed.geometry.direction) > 1e-6)
                continue;
            Geometry& axis = c.constrained.geometry;
            const Vec3 n = plane.direction.normalized();
            const double now = (axis.point - plane.point).dot(n);
            const double want = (now < 0 ? -1.0 : 1.0) * (wall.radius + 0.5 * (d.min + d.max));
            if (std::abs(want - now) < 1e-12) continue;
            axis.point += (want - now) * n;
            char mm[32];
            std::snprintf(mm, sizeof mm, "%+.1f", 1000 * (std::abs(want) - std::abs(now)));
            notes.push_back(c.constrained.body + "/" + c.constrained.name + " moved " + mm + " mm from " +
                            d.constrained.body + "/" + d.constrained.name + " for " + d.fixed.body + "/" + d.fixed.name +
                            " (radius and stand-off)");
        }
    }
    return notes;
}

void setScrewLead(std::vector<Constraint>& constraints, size_t screw, double lead)
{
    Constraint& c = constraints.at(screw);
    if (c.type != ConstraintType::Concentric || c.lead == 0) throw JobError(describe(c) + " is not a screw");
    if (lead == 0 || !std::isfinite(lead)) throw JobError("a screw needs a finite lead other than 0");
    const Constraint* turn = nullptr;
    Constraint* height = nullptr;
    for (auto& d : constraints) {
        if (d.type == ConstraintType::Angle && d.about == "spin") turn = &d;
        if (d.type == ConstraintType::Distance && d.hasValue && d.constrained.geometry.type == "plane" && d.fixed.geometry.type == "plane" &&
            d.fixed.body == c.fixed.body)
            height = &d;
    }
    if (!turn || !height) throw JobError(describe(c) + " needs a turn range (a spin Angle) and a height range (a Distance between planes)");
    // The height Distance grows with the turn where the lead advances along its plane's normal.
    const double s = height->fixed.geometry.direction.dot(c.fixed.geometry.direction) < 0 ? -1.0 : 1.0;
    const double seated = s * c.lead > 0 ? height->max : height->min;
    const double span = std::abs(lead) / (2 * M_PI) * (turn->max - turn->min);
    c.lead = lead;
    if (s * lead > 0) {
        height->min = seated - span;
        height->max = seated;
    } else {
        height->min = seated;
        height->max = seated + span;
    }
}

double violation(const Constraint& c, const Pose& X, const InferenceContext& ctx)
{
    // Both geometries in the fixed frame, the constrained one carried by the relative pose.
    const Pose cf = X * ctx.constrainedOffset.inverse(), ff = ctx.fixedOffset.inverse();
    const G a{c.constrained.geometry.type, cf * c.constrained.geometry.point, (cf.R * c.constrained.geometry.direction).normalized(),
              c.constrained.geometry.radius};
    const G b{c.fixed.geometry.type, ff * c.fixed.geometry.point, (ff.R * c.fixed.geometry.direction).normalized(), c.fixed.geometry.radius};
    const Vec3 da = c.opposite ? Vec3(-a.d) : a.d;
    const bool aPoint = a.type == "point", bPoint = b.type == "point";
    switch (c.type) {
    case ConstraintType::Coincident:
        if (aPoint && bPoint) return (a.p - b.p).norm();
        if (aPoint && (b.type == "line" || b.type == "cylinder")) return distanceToLine(a.p, b.p, b.d);
        if (aPoint && b.type == "plane") return std::abs((a.p - b.p).dot(b.d));
        if (aPoint && b.type == "circle") return toCircle(a.p, b);
        if (a.type == "plane" && b.type == "plane") return std::max(angleBetween(da, b.d), std::abs((a.p - b.p).dot(b.d)));
        return 0;
    case ConstraintType::Concentric: return std::max(angleBetween(da, b.d), distanceToLine(a.p, b.p, b.d));
    case ConstraintType::Parallel: return angleBetween(da, b.d);
    case ConstraintType::Perpendicular: return std::abs(M_PI / 2 - lineAngle(a.d, b.d));
    case ConstraintType::Distance: {
        double d;
        if (aPoint && b.type == "plane") d = (a.p - b.p).dot(b.d);
        else if (aPoint && (b.type == "line" || b.type == "cylinder")) d = distanceToLine(a.p, b.p, b.d);
        else if (aPoint && bPoint) d = (a.p - b.p).norm();
        else if (a.type == "plane" && b.type == "cylinder") d = std::abs((b.p - a.p).dot(a.d)) - b.r;  // stand-off from the wall
        else if (a.type == "plane" && b.type == "plane") {
            // From the fixed plane to the constrained plane's point on the relation's axis (a pair of parallel
            // planes): measured at the constrained plane's own point.
            d = (a.p - b.p).dot(b.d);
        } else return 0;
        return outside(d, c.min, c.max);
    }
    case ConstraintType::Angle:
        if (!c.about.empty()) return 0;  // spin and arc: angles about an axis, kept by the model's bounds
        return outside(angleBetween(a.d, b.d), c.min, c.max);
    }
    return 0;
}

} // namespace nss
