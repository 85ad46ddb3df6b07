// Nullspace -> constraints: the fitted model's geometry, matched to the objects' geometries.
#include "nullspace_studio/constraints/constraints.h"

#include <cmath>

namespace nss {

const char* constraintTypeName(ConstraintType t)
{
    switch (t) {
    case ConstraintType::Coincident: return "Coincident";
    case ConstraintType::Concentric: return "Concentric";
    case ConstraintType::Parallel: return "Parallel";
    case ConstraintType::Perpendicular: return "Perpendicular";
    case ConstraintType::Distance: return "Distance";
    case ConstraintType::Angle: return "Angle";
    }
    return "?";
}

static Json geometryJson(const GeometryRef& g)
{
    Json j = {{"body", g.body}, {"geometry", g.name}, {"type", g.geometry.type}, {"point", vectorJson(g.geometry.point)}};
    if (g.geometry.type == "line" || g.geometry.type == "cylinder") j["direction"] = vectorJson(g.geometry.direction);
    if (g.geometry.type == "plane" || g.geometry.type == "circle") j["normal"] = vectorJson(g.geometry.direction);
    if (g.geometry.radius > 0) j["radius"] = g.geometry.radius;
    if (g.derived) j["derived"] = true;
    return j;
}

Json toJson(const Constraint& c)
{
    Json j = {{"type", constraintTypeName(c.type)}, {"constrained", geometryJson(c.constrained)}, {"fixed", geometryJson(c.fixed)}};
    if (c.hasValue) {
        const char* unit = c.type == ConstraintType::Angle ? "rad" : "m";
        if (c.min == c.max) j["value"] = c.min;
        else j["range"] = {c.min, c.max};
        j["unit"] = unit;
    }
    if (!c.about.empty()) j["about"] = c.about;
    if (c.opposite) j["sense"] = "opposite";
    if (c.lead != 0) {
        j["lead"] = c.lead;
        j["lead_unit"] = "m/turn";
    }
    if (!c.scalesWith.empty()) j["scales_with"] = {{"geometry", c.scalesWith}, {"height", c.scaleHeight}};
    return j;
}

namespace {

// Model parameters are our own JSON: read them with the validating readers.
Vec3 vec3Of(const Json& j) { return vec3Value(j, "parameter"); }
Mat3 rotationOf(const Json& j) { return rotationValue(j, "parameter"); }

Geometry geometry(const char* type, const Vec3& point, const Vec3& direction = Vec3::UnitZ(), double radius = 0)
{
    Geometry g;
    g.type = type;
    g.point = point;
    g.direction = direction.normalized();
    g.radius = radius;
    return g;
}

// Finds, for fitted geometry in a frame, the matching geometry of the object on that frame's body.
class Matcher
{
public:
    Matcher(const InferenceContext& c, const InferenceOptions& o, InferredConstraints& out) : mC(c), mO(o), mOut(out) {}

    enum Side { Fixed, Constrained };

    // g is in the side's frame; the result is in its body frame.
    GeometryRef match(Side side, Geometry g, const std::string& what, bool directionOnly = false)
    {
        const Pose& offset = side == Fixed ? mC.fixedOffset : mC.constrainedOffset;
        g.point = offset * g.point;
        g.direction = offset.R * g.direction;
        GeometryRef ref;
        ref.body = side == Fixed ? mC.fixedBody : mC.constrainedBody;
        const ObjectDef* obj = mC.objects ? mC.objects->objectForBody(ref.body) : nullptr;
        // Of the object's geometries that match, the nearest (an object may carry several alike).
        const Geometry* best = nullptr;
        double bestMiss = HUGE_VAL;
        if (obj)
            for (const auto& cand : obj->geometries)
                if (matches(g, cand, directionOnly))
                    if (const double miss = mismatch(g, cand, directionOnly); miss < bestMiss - 1e-9) best = &cand, bestMiss = miss;
        if (best) {
            ref.name = best->name;
            ref.geometry = *best;
            return ref;
        }
        ref.derived = true;
        ref.name = "derived:" + what;
        ref.geometry = g;
        mOut.notes.push_back(ref.name + " on " + ref.body + ": " +
                             (obj ? "no geometry of object '" + obj->name + "' matches the fitted " + g.type
                                  : std::string("no object is bound to the body")));
        return ref;
    }

    // A derived geometry without looking for a match: bounding planes and reference directions are ours.
    GeometryRef derived(Side side, Geometry g, const std::string& what) const
    {
        const Pose& offset = side == Fixed ? mC.fixedOffset : mC.constrainedOffset;
        g.point = offset * g.point;
        g.direction = offset.R * g.direction;
        return {side == Fixed ? mC.fixedBody : mC.constrainedBody, "derived:" + what, true, g};
    }

    // A direction on each side, as a plane pair (normals) if both objects have one, else as lines.
    std::pair<GeometryRef, GeometryRef> directions(const Vec3& vc, const Vec3& vf, const std::string& what)
    {
        for (const char* kind : {"plane", "line"}) {
            auto c = find(Constrained, vc, kind), f = find(Fixed, vf, kind);
            if (c && f) return {ref(Constrained, *c), ref(Fixed, *f)};
        }
        return {match(Constrained, geometry("line", Vec3::Zero(), vc), what, true),
                match(Fixed, geometry("line", Vec3::Zero(), vf), what, true)};
    }

private:
    bool matches(const Geometry& g, const Geometry& c, bool directionOnly) const
    {
        const double d = mO.matchDistance, a = mO.matchAngle;
        if (directionOnly)
            return (c.type == "line" || c.type == "cylinder" || c.type == "plane") && lineAngle(g.direction, c.direction) <= a;
        if (g.type == "point") return c.type == "point" && (c.point - g.point).norm() <= d;
        if (g.type == "line")
            return (c.type == "line" || c.type == "cylinder") && lineAngle(g.direction, c.direction) <= a &&
                   distanceToLine(c.point, g.point, g.direction) <= d;
        if (g.type == "plane")
            return c.type == "plane" && lineAngle(g.direction, c.direction) <= a &&
                   std::abs((c.point - g.point).dot(g.direction)) <= d;
        if (g.type == "circle")
            return c.type == "circle" && lineAngle(g.direction, c.direction) <= a && (c.point - g.point).norm() <= d &&
                   std::abs(c.radius - g.radius) <= d;
        return false;
    }
    // How far a matching candidate is from the fitted geometry, in units of the match tolerances.
    double mismatch(const Geometry& g, const Geometry& c, bool directionOnly) const
    {
        double miss = g.type == "point" && !directionOnly ? 0 : lineAngle(g.direction, c.direction) / mO.matchAngle;
        if (directionOnly) return miss;
        if (g.type == "point" || g.type == "circle") miss += (c.point - g.point).norm() / mO.matchDistance;
        if (g.type == "line") miss += distanceToLine(c.point, g.point, g.direction) / mO.matchDistance;
        if (g.type == "plane") miss += std::abs((c.point - g.point).dot(g.direction)) / mO.matchDistance;
        return miss;
    }
    // The object's geometry of a kind nearest in direction, within the match angle.
    const Geometry* find(Side side, const Vec3& dirInFrame, const char* kind) const
    {
        const Pose& offset = side == Fixed ? mC.fixedOffset : mC.constrainedOffset;
        const ObjectDef* obj = mC.objects ? mC.objects->objectForBody(side == Fixed ? mC.fixedBody : mC.constrainedBody) : nullptr;
        if (!obj) return nullptr;
        const Geometry* best = nullptr;  // on a tie, the first the library lists (its bottom before its top)
        double bestAngle = HUGE_VAL;
        for (const auto& cand : obj->geometries)
            if (cand.type == kind || (std::string(kind) == "line" && cand.type == "cylinder"))
                if (const double a = lineAngle(offset.R * dirInFrame, cand.direction); a <= mO.matchAngle && a < bestAngle - 1e-9)
                    best = &cand, bestAngle = a;
        return best;
    }
public:
    // The fixed object's cylinder around a line given in the body frame (a cup's wall around its axis).
    const Geometry* coaxialCylinder(Side side, const Geometry& line) const
    {
        const ObjectDef* obj = mC.objects ? mC.objects->objectForBody(side == Fixed ? mC.fixedBody : mC.constrainedBody) : nullptr;
        if (!obj) return nullptr;
        for (const auto& cand : obj->geometries)
            if (cand.type == "cylinder" && cand.radius > 0 && lineAngle(cand.direction, line.direction) <= mO.matchAngle &&
                distanceToLine(cand.point, line.point, line.direction) <= mO.matchDistance)
                return &cand;
        return nullptr;
    }
    // An object's plane that a line (body frame) runs along, at a distance: a palm beside a grasp axis.
    const Geometry* planeAlong(Side side, const Geometry& line) const
    {
        const ObjectDef* obj = mC.objects ? mC.objects->objectForBody(side == Fixed ? mC.fixedBody : mC.constrainedBody) : nullptr;
        if (!obj) return nullptr;
        for (const auto& cand : obj->geometries)
            if (cand.type == "plane" && std::abs(M_PI / 2 - lineAngle(cand.direction, line.direction)) <= mO.matchAngle &&
                std::abs((line.point - cand.point).dot(cand.direction)) > mO.matchDistance)
                return &cand;
        return nullptr;
    }

    GeometryRef ref(Side side, const Geometry& g) const
    {
        return {side == Fixed ? mC.fixedBody : mC.constrainedBody, g.name, false, g};
    }

private:
    const InferenceContext& mC;
    InferenceOptions mO;
    InferredConstraints& mOut;
};

class Inference
{
public:
    Inference(const NullspaceModel& m, const InferenceContext& c, const InferenceOptions& o)
        : mModel(m), mP(m.parameters()), mMatch(c, o, mOut), mC(c), mO(o)
    {
    }

    InferredConstraints run()
    {
        const std::string name = mModel.name();
        if (name == "cylindrical") cylindrical();
        else if (name == "revolute") revolute();
        else if (name == "helical") helical();
        else if (name == "spherical") spherical();
        else if (name == "revolute-on-line" || name == "revolute-on-circle") revoluteOnPath(name == "revolute-on-circle");
        else product(name.substr(0, name.find("×")), name.substr(name.find("×") + std::string("×").size()));
        return std::move(mOut);
    }

private:
    using Side = Matcher::Side;
    static bool directed(const GeometryRef& g)
    {
        const std::string& t = g.geometry.type;
        return t == "line" || t == "plane" || t == "cylinder" || t == "circle";
    }
    void add(ConstraintType t, GeometryRef c, GeometryRef f, bool hasValue = false, double lo = 0, double hi = 0,
             std::string about = "")
    {
        Constraint k;
        k.type = t;
        k.constrained = std::move(c);
        k.fixed = std::move(f);
        k.hasValue = hasValue;
        k.min = std::min(lo, hi);
        k.max = std::max(lo, hi);
        k.about = std::move(about);
        if ((t == ConstraintType::Parallel || t == ConstraintType::Concentric || t == ConstraintType::Coincident) &&
            directed(k.constrained) && directed(k.fixed)) {
            const Vec3 dc = mC.constrainedOffset.inverse().R * k.constrained.geometry.direction;
            const Vec3 df = mC.fixedOffset.inverse().R * k.fixed.geometry.direction;
            k.opposite = (mRef * dc).dot(df) < 0;
            mPairFixed = df;
        }
        mOut.constraints.push_back(std::move(k));
    }
    const Coordinate* coord(const char* n) const
    {
        for (const auto& c : mModel.coordinates())
            if (c.name == n) return &c;
        return nullptr;
    }
    // A spin range about vf (skipped when the spin is free all round).
    // The spin range, measured about the last direction pair's fixed direction (so negated when that
    // points against the model's own spin axis).
    void spinRange(const Coordinate* spin, const Mat3& reference, const Vec3& vc, const Vec3& modelAxis)
    {
        if (!spin || spin->fullCircle()) return;
        const bool flip = mPairFixed.dot(modelAxis) < 0;
        Vec3 e1, e2;
        orthonormalBasis(vc, e1, e2);
        add(ConstraintType::Angle, mMatch.derived(Side::Constrained, geometry("line", Vec3::Zero(), e1), "spin reference"),
            mMatch.derived(Side::Fixed, geometry("line", Vec3::Zero(), reference * e1), "spin reference"), true,
            flip ? -spin->hi : spin->lo, flip ? -spin->lo : spin->hi, "spin");
    }
    // The path circle's normal as written (an object's may point against the model's), from the
    // constraint just added.
    void notePath() { mPathFixed = mC.fixedOffset.inverse().R * mOut.constraints.back().fixed.geometry.direction; }
    // An arc range, negated when the way back measures it about a direction against the model's.
    void arcRange(const Coordinate& phi, bool flip, const GeometryRef& on, const Vec3& centre, const Vec3& zero)
    {
        add(ConstraintType::Angle, on, mMatch.derived(Side::Fixed, geometry("line", centre, zero), "arc reference"), true,
            flip ? -phi.hi : phi.lo, flip ? -phi.lo : phi.hi, "arc");
    }
    // A plane of the object across the given axis (any offset; "bottom" first), else a derived one at `at`.
    GeometryRef planeAcross(Side side, const Vec3& axis, const Vec3& at, const std::string& what)
    {
        const std::string& body = side == Side::Fixed ? mC.fixedBody : mC.constrainedBody;
        const Pose& offset = side == Side::Fixed ? mC.fixedOffset : mC.constrainedOffset;
        const ObjectDef* obj = mC.objects ? mC.objects->objectForBody(body) : nullptr;
        const Geometry* best = nullptr;
        if (obj)
            for (const auto& g : obj->geometries)
                if (g.type == "plane" && lineAngle(offset.R * axis, g.direction) <= mO.matchAngle && (!best || g.name == "bottom"))
                    best = &g;
        if (best) return {body, best->name, false, *best};
        return mMatch.match(side, geometry("plane", at, axis), what);
    }
    GeometryRef origin() { return mMatch.match(Side::Constrained, geometry("point", Vec3::Zero()), "origin"); }

    void product(const std::string& t, const std::string& r)
    {
        const Json& pt = mP["translation"];
        const Json& pr = mP["rotation"];
        if (pr.contains("reference")) mRef = rotationOf(pr["reference"]);
        if (pr.contains("rotation")) mRef = rotationOf(pr["rotation"]);
        bool planeMate = false;
        if (t == "plane" && r == "oneparallel" && lineAngle(vec3Of(pt["normal"]), vec3Of(pr["fixed_vector"])) <= mO.matchAngle)
            planeMate = placePlanes(pt, pr);
        if (!planeMate) {
            if (t == "point") add(ConstraintType::Coincident, origin(), mMatch.match(Side::Fixed, geometry("point", vec3Of(pt["point"])), "point"));
            if (t == "line")
                add(ConstraintType::Coincident, origin(),
                    mMatch.match(Side::Fixed, geometry("line", vec3Of(pt["point"]), vec3Of(pt["direction"])), "path line"));
            if (t == "plane")
                add(ConstraintType::Coincident, origin(),
                    mMatch.match(Side::Fixed, geometry("plane", vec3Of(pt["point"]), vec3Of(pt["normal"])), "plane"));
            if (t == "circle") {
                add(ConstraintType::Coincident, origin(),
                    mMatch.match(Side::Fixed, geometry("circle", vec3Of(pt["center"]), vec3Of(pt["normal"]), pt["radius"].get<double>()), "circle"));
                notePath();
            }
            if (t == "cylinder") {
                double radius = pt["radius"].get<double>();
                add(ConstraintType::Distance, origin(), mMatch.match(Side::Fixed, geometry("line", vec3Of(pt["point"]), vec3Of(pt["axis"])), "axis"),
                    true, radius, radius);
            }
            if (t == "sphere") {
                double radius = pt["radius"].get<double>();
                add(ConstraintType::Distance, origin(), mMatch.match(Side::Fixed, geometry("point", vec3Of(pt["center"])), "centre"), true,
                    radius, radius);
            }
        }
        if (r == "fixed") {
            const Mat3 R0 = rotationOf(pr["rotation"]);
            for (int k = 0; k < 2; ++k) {
                auto [c, f] = mMatch.directions(Vec3::Unit(k), R0 * Vec3::Unit(k), std::string("axis ") + "xy"[k]);
                add(ConstraintType::Parallel, c, f);
            }
        } else if (r == "oneparallel") {
            const Vec3 vc = vec3Of(pr["constrained_vector"]), vf = vec3Of(pr["fixed_vector"]);
            if (!planeMate) {
                auto [c, f] = mMatch.directions(vc, vf, "upright axis");
                add(ConstraintType::Parallel, c, f);
            }
            spinRange(coord("spin"), rotationOf(pr["reference"]), vc, vf);
        } else if (r == "oneangle") {
            const Vec3 vc = vec3Of(pr["constrained_vector"]), vf = vec3Of(pr["fixed_vector"]);
            auto [c, f] = mMatch.directions(vc, vf, "tilt axis");
            double th = pr["angle"].get<double>();
            add(ConstraintType::Angle, c, f, true, th, th);
        }
        translationBounds(t, pt);  // the extents last: the relations above are the skill
    }

    // The demonstrated extent of a position coordinate, as the signed distance of the constrained frame's
    // origin from a plane across it (derived), or an arc angle about a circle's normal.
    void boundBy(const std::string& what, const Vec3& point, const Vec3& normal, const Coordinate* c)
    {
        if (!c) return;
        add(ConstraintType::Distance, origin(), mMatch.derived(Side::Fixed, geometry("plane", point, normal), what), true, c->lo, c->hi);
    }
    void translationBounds(const std::string& t, const Json& pt)
    {
        if (t == "line") boundBy("start plane", vec3Of(pt["point"]), vec3Of(pt["direction"]), coord("s"));
        if (t == "plane") {
            const Vec3 p = vec3Of(pt["point"]), n = vec3Of(pt["normal"]).normalized(), e1 = vec3Of(pt["u_axis"]).normalized();
            boundBy("u plane", p, e1, coord("u"));
            boundBy("v plane", p, n.cross(e1), coord("v"));
        }
        if (t == "r3")
            for (int k = 0; k < 3; ++k) boundBy(std::string(1, "xyz"[k]) + " plane", Vec3::Zero(), Vec3::Unit(k), coord(std::string(1, "xyz"[k]).c_str()));
        if (t == "circle" || t == "cylinder") {
            const Vec3 centre = vec3Of(pt[t == "circle" ? "center" : "point"]);
            const Coordinate* phi = coord("phi");
            // The way back turns a circle's arc about the circle's written normal, a cylinder's about the
            // derived height plane's normal (the model's own axis).
            const bool flip = t == "circle" && mPathFixed.dot(vec3Of(pt["normal"])) < 0;
            if (phi && !phi->fullCircle()) arcRange(*phi, flip, origin(), centre, vec3Of(pt["phi_zero"]));
            if (t == "cylinder") boundBy("plane across the axis", centre, vec3Of(pt["axis"]), coord("h"));
        }
    }

    // Place: the constrained object's plane lies on the fixed object's plane (paper: Coincident planes).
    bool placePlanes(const Json& pt, const Json& pr)
    {
        const Vec3 p = vec3Of(pt["point"]), n = vec3Of(pt["normal"]).normalized();
        Vec3 vc = vec3Of(pr["constrained_vector"]).normalized();
        if (vec3Of(pr["fixed_vector"]).dot(n) < 0) vc = -vc;  // R vc = n
        const ObjectDef* fixedObj = mC.objects ? mC.objects->objectForBody(mC.fixedBody) : nullptr;
        if (!fixedObj) return false;
        // Each plane of the fixed object parallel to the fitted one implies a plane on the constrained body.
        for (const auto& cand : fixedObj->geometries) {
            if (cand.type != "plane") continue;
            Vec3 nf = mC.fixedOffset.inverse().R * cand.direction, qf = mC.fixedOffset.inverse() * cand.point;
            if (lineAngle(nf, n) > mO.matchAngle) continue;
            double h = n.dot(qf - p);
            GeometryRef c = mMatch.match(Side::Constrained, geometry("plane", h * vc, vc), "contact plane");
            if (c.derived) {
                mOut.notes.pop_back();
                continue;
            }
            add(ConstraintType::Coincident, c, GeometryRef{mC.fixedBody, cand.name, false, cand});
            return true;
        }
        return false;
    }

    // Grasp: the constrained object's axis is the fixed object's; an axial range; a spin range.
    void cylindrical()
    {
        const Coordinate* h = coord("h");
        screwAxis(0, h->lo, h->hi);
    }

    // A screw (a lid on a jar): as the grasp, with the advance along the axis coupled to the turn.
    void helical()
    {
        const double pitch = mP["pitch_m_per_rad"].get<double>();
        const Coordinate* th = coord("theta");
        screwAxis(2 * M_PI * pitch, pitch * th->lo, pitch * th->hi);
    }

    // The shared axis (a Concentric, with the screw's lead), the palm's stand-off, the axial range
    // [hLo, hHi] of the model's own axis point and the spin range.
    void screwAxis(double lead, double hLo, double hHi)
    {
        mRef = rotationOf(mP["reference_rotation"]);
        const Vec3 p = vec3Of(mP["point"]), a = vec3Of(mP["axis"]), t0 = vec3Of(mP["reference_position"]);
        const Mat3 R0 = rotationOf(mP["reference_rotation"]);
        GeometryRef cl = mMatch.match(Side::Constrained, geometry("line", R0.transpose() * (p - t0), R0.transpose() * a),
                                      lead != 0 ? "screw axis" : "grasp axis");
        GeometryRef fl = mMatch.match(Side::Fixed, geometry("line", p, a), lead != 0 ? "screw axis" : "axis");
        add(ConstraintType::Concentric, cl, fl);
        mOut.constraints.back().lead = lead;
        // Where the fixed object has a wall around the axis and the constrained one a plane beside its own
        // axis (a palm), the radial placement is the plane's stand-off from the wall: a wider cup then
        // moves the hand out by the difference in radius (retargeting to other dimensions).
        const Geometry* wall = fl.derived ? nullptr : mMatch.coaxialCylinder(Matcher::Fixed, fl.geometry);
        if (!cl.derived && wall)
            if (const Geometry* palm = mMatch.planeAlong(Matcher::Constrained, cl.geometry)) {
                const double gap = std::abs((cl.geometry.point - palm->point).dot(palm->direction)) - wall->radius;
                add(ConstraintType::Distance, mMatch.ref(Matcher::Constrained, *palm), mMatch.ref(Matcher::Fixed, *wall),
                    true, gap, gap);
            }
        // The axial range: from a plane of the fixed object across its axis (its bottom, say) to the plane
        // across the grasp axis through the constrained frame's own origin. Without an object, the plane
        // goes through the fixed frame's origin (the foot of it on the axis), not through wherever the fit
        // put the axis point, so the range reads as heights on the object (a few cm, not -9.3 m).
        GeometryRef fp = planeAcross(Side::Fixed, a, p - a * (a.dot(p) / a.squaredNorm()), "plane across the axis");
        const Vec3 nf = mC.fixedOffset.inverse().R * fp.geometry.direction, qf = mC.fixedOffset.inverse() * fp.geometry.point;
        const Vec3 cp = R0.transpose() * (p - t0), dc = R0.transpose() * a;
        const double shift = -cp.dot(dc);  // from the axis point to the foot of the frame origin
        const double base = nf.dot(p - qf), s = nf.dot(a);
        GeometryRef cpl = planeAcross(Side::Constrained, dc, cp + shift * dc, "plane across the grasp axis");
        add(ConstraintType::Distance, cpl, fp, true, base + s * (hLo + shift), base + s * (hHi + shift));
        // Measured from an end of the object along its wall, the range is a share of the object's height.
        if (!fp.derived && wall && wall->height > 0) {
            mOut.constraints.back().scalesWith = wall->name;
            mOut.constraints.back().scaleHeight = wall->height;
        }
        spinRange(coord("theta"), R0, R0.transpose() * a, a);
    }

    // Pour: a point of the constrained object stays at a point of the fixed one; the tilt is bounded.
    void revolute()
    {
        mRef = rotationOf(mP["reference_rotation"]);
        const Vec3 p = vec3Of(mP["point"]), a = vec3Of(mP["axis"]), t0 = vec3Of(mP["reference_position"]);
        const Mat3 R0 = rotationOf(mP["reference_rotation"]);
        const Pose X0{R0, t0};
        // The hinge point: an object's point on the hinge line, else the line's point.
        Vec3 hinge = p;
        for (Side side : {Side::Fixed, Side::Constrained}) {
            const ObjectDef* obj = mC.objects ? mC.objects->objectForBody(side == Side::Fixed ? mC.fixedBody : mC.constrainedBody) : nullptr;
            if (!obj) continue;
            for (const auto& g : obj->geometries) {
                if (g.type != "point") continue;
                Vec3 q = side == Side::Fixed ? mC.fixedOffset.inverse() * g.point : X0 * (mC.constrainedOffset.inverse() * g.point);
                if (distanceToLine(q, p, a) <= mO.matchDistance) { hinge = p + (q - p).dot(a) * a; break; }
            }
        }
        add(ConstraintType::Coincident, mMatch.match(Side::Constrained, geometry("point", X0.inverse() * hinge), "hinge point"),
            mMatch.match(Side::Fixed, geometry("point", hinge), "hinge point"));
        auto [hc, hf] = mMatch.directions(R0.transpose() * a, a, "hinge axis");
        // The tilt: the angle between the objects' axes over the demonstrated turn.
        const Coordinate* th = coord("theta");
        auto axisOf = [&](const std::string& body) -> const Geometry* {
            const ObjectDef* obj = mC.objects ? mC.objects->objectForBody(body) : nullptr;
            if (obj)
                for (const auto& g : obj->geometries)
                    if (g.name == "axis" && g.type == "line") return &g;
            return nullptr;
        };
        const Geometry* ca = axisOf(mC.constrainedBody);
        const Geometry* fa = axisOf(mC.fixedBody);
        // An angle range between two axes names a turn only on one branch: the way back takes the turn
        // over which the angle rises while turning about the stored hinge direction. So the tilt is
        // written as that angle only where it is monotonic over the demonstrated turn, with a derived
        // hinge directed so that it rises; otherwise (an extremum inside, or object hinge geometries
        // whose sense is theirs) as the signed turn about the hinge, which is exact either way.
        std::vector<double> alpha;
        Vec3 dc, df;
        if (ca && fa && !th->fullCircle()) {
            dc = mC.constrainedOffset.inverse().R * ca->direction, df = mC.fixedOffset.inverse().R * fa->direction;
            for (int k = 0; k <= 256; ++k) alpha.push_back(angleBetween(rotAxis(a, th->lo + (th->hi - th->lo) * k / 256) * R0 * dc, df));
        }
        bool rises = !alpha.empty(), falls = !alpha.empty();
        for (size_t k = 1; k < alpha.size(); ++k) rises &= alpha[k] > alpha[k - 1], falls &= alpha[k] < alpha[k - 1];
        const bool storedAlongA = (mC.fixedOffset.inverse().R * hf.geometry.direction).dot(a) > 0;
        bool tilt = rises || falls;
        if (tilt && rises != storedAlongA) {
            if (hc.derived && hf.derived) {
                hc.geometry.direction = -hc.geometry.direction;
                hf.geometry.direction = -hf.geometry.direction;
            } else {
                tilt = false;
            }
        }
        add(ConstraintType::Parallel, hc, hf);
        if (tilt) {
            add(ConstraintType::Angle, GeometryRef{mC.constrainedBody, ca->name, false, *ca}, GeometryRef{mC.fixedBody, fa->name, false, *fa},
                true, std::min(alpha.front(), alpha.back()), std::max(alpha.front(), alpha.back()));
        } else {
            spinRange(th, R0, R0.transpose() * a, a);
        }
    }

    void spherical()
    {
        add(ConstraintType::Coincident, mMatch.match(Side::Constrained, geometry("point", vec3Of(mP["constrained_point"])), "pivot"),
            mMatch.match(Side::Fixed, geometry("point", vec3Of(mP["point"])), "pivot"));
    }

    void revoluteOnPath(bool circle)
    {
        mRef = rotationOf(mP["reference_rotation"]);
        const Json& path = mP["path"];
        const Vec3 a = vec3Of(mP["axis"]), c = vec3Of(mP["pivot_in_body"]);
        const Mat3 R0 = rotationOf(mP["reference_rotation"]);
        GeometryRef f = circle ? mMatch.match(Side::Fixed, geometry("circle", vec3Of(path["center"]), vec3Of(path["normal"]), path["radius"].get<double>()), "path circle")
                               : mMatch.match(Side::Fixed, geometry("line", vec3Of(path["point"]), vec3Of(path["direction"])), "path line");
        const GeometryRef pivot = mMatch.match(Side::Constrained, geometry("point", c), "pivot");
        add(ConstraintType::Coincident, pivot, f);
        notePath();
        auto [dc, df] = mMatch.directions(R0.transpose() * a, a, "spin axis");
        add(ConstraintType::Parallel, dc, df);
        spinRange(coord("theta"), R0, R0.transpose() * a, a);
        // How far the pivot travelled: along the line from a plane across it, or the arc about the circle.
        if (!circle) {
            const Coordinate* s = coord("s");
            add(ConstraintType::Distance, pivot, mMatch.derived(Side::Fixed, geometry("plane", vec3Of(path["point"]), vec3Of(path["direction"])), "start plane"),
                true, s->lo, s->hi);
        } else if (const Coordinate* phi = coord("phi"); phi && !phi->fullCircle()) {
            arcRange(*phi, mPathFixed.dot(vec3Of(path["normal"])) < 0, pivot, vec3Of(path["center"]), vec3Of(path["phi_zero"]));
        }
    }

    const NullspaceModel& mModel;
    Json mP;
    Mat3 mRef = Mat3::Identity();      // a rotation of the nullspace: how constrained directions land
    Vec3 mPairFixed = Vec3::UnitZ();  // the fixed direction of the last direction pair, in the fixed frame
    Vec3 mPathFixed = Vec3::UnitZ();  // the written normal of the path circle, in the fixed frame
    InferredConstraints mOut;
    Matcher mMatch;
    const InferenceContext& mC;
    InferenceOptions mO;
};

} // namespace

InferredConstraints inferConstraints(const NullspaceModel& model, const InferenceContext& context, const InferenceOptions& options)
{
    return Inference(model, context, options).run();
}

} // namespace nss
