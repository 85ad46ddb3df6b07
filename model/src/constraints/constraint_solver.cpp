// Constraints -> nullspace: recognise what the constraints fix (a shared axis, a point on a line, parallel
// directions...) and build the model, its bounds from the ranges; the model's own JSON reader validates it.
#include "nullspace_studio/constraints/constraints.h"
#include "nullspace_studio/error.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace nss {

namespace {

ConstraintType typeFromName(const std::string& n)
{
    for (auto t : {ConstraintType::Coincident, ConstraintType::Concentric, ConstraintType::Parallel, ConstraintType::Perpendicular,
                   ConstraintType::Distance, ConstraintType::Angle})
        if (n == constraintTypeName(t)) return t;
    throw JsonFieldError("unknown constraint type '" + n + "'", "type");
}

GeometryRef geometryFromJson(const Json& j, const char* side)
{
    if (!j.is_object()) throw JsonFieldError(std::string("'") + side + "' must be an object");
    GeometryRef g;
    auto str = [&](const char* k) {
        if (!j.contains(k) || !j[k].is_string()) throw JsonFieldError(std::string(side) + ": missing string field '" + k + "'");
        return j[k].get<std::string>();
    };
    g.body = str("body");
    g.name = str("geometry");
    g.geometry.name = g.name;
    g.geometry.type = str("type");
    g.derived = j.value("derived", false);
    g.geometry.point = vec3Field(j, "point");
    if (j.contains("direction")) g.geometry.direction = unitField(j, "direction");
    if (j.contains("normal")) g.geometry.direction = unitField(j, "normal");
    if (j.contains("radius")) g.geometry.radius = numberField(j, "radius");
    return g;
}

// A geometry in its frame (the fitted frame on its body).
struct FrameGeometry
{
    std::string type;
    Vec3 point, dir;
    double radius;
};

// The rotation taking c1 -> f1 exactly and c2 towards f2 (both pairs need not be unit or orthogonal).
Mat3 triad(Vec3 c1, Vec3 c2, Vec3 f1, Vec3 f2)
{
    c1.normalize();
    f1.normalize();
    Vec3 c3 = c1.cross(c2), f3 = f1.cross(f2);
    if (c3.norm() < 1e-9 || f3.norm() < 1e-9) return rotationBetween(c1, f1);
    c3.normalize();
    f3.normalize();
    Mat3 C, F;
    C << c1, c3.cross(c1), c3;
    F << f1, f3.cross(f1), f3;
    return F * C.transpose();
}

class Rebuild
{
public:
    Rebuild(const std::vector<Constraint>& cs, const InferenceContext& ctx) : mCs(cs), mCtx(ctx) {}
    // The constraints the model was built from; the others are checked against it.
    std::set<const Constraint*> used;

    std::unique_ptr<NullspaceModel> run()
    {
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Concentric) return cylindrical(c);
        if (const Constraint* hinge = findHinge()) return revolute(*hinge);
        if (const Constraint* pivot = findPivot()) return spherical(*pivot);
        if (const Constraint* onPath = findPathPivot()) return revoluteOnPath(*onPath);
        return product();
    }

private:
    [[noreturn]] void unsupported(const std::string& what) const
    {
        throw JobError("cannot rebuild a nullspace from these constraints: " + what);
    }
    FrameGeometry fixedG(const GeometryRef& g) const { return inFrame(g, mCtx.fixedOffset); }
    FrameGeometry constrainedG(const GeometryRef& g) const { return inFrame(g, mCtx.constrainedOffset); }
    static FrameGeometry inFrame(const GeometryRef& g, const Pose& offset)
    {
        const Pose inv = offset.inverse();
        return {g.geometry.type, inv * g.geometry.point, (inv.R * g.geometry.direction).normalized(), g.geometry.radius};
    }
    const Constraint* spin()
    {
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Angle && c.about == "spin") {
                used.insert(&c);
                return &c;
            }
        return nullptr;
    }
    Json coordinate(const char* name, double lo, double hi) const { return {{"name", name}, {"min", lo}, {"max", hi}}; }
    Json spinCoordinate(const char* name)
    {
        const Constraint* s = spin();
        return s ? coordinate(name, s->min, s->max) : coordinate(name, -M_PI, M_PI);
    }
    // The reference rotation: constrained direction dc onto the fixed df, the spin references onto each other.
    Mat3 reference(const Vec3& dc, const Vec3& df)
    {
        const Constraint* s = spin();
        if (!s) return rotationBetween(dc.normalized(), df.normalized());
        return triad(dc, constrainedG(s->constrained).dir, df, fixedG(s->fixed).dir);
    }
    static bool isOrigin(const FrameGeometry& g) { return g.type == "point" && g.point.norm() < 1e-9; }
    // A direction pair: the constrained direction (its sense applied) that lands on the fixed one.
    std::pair<Vec3, Vec3> pairDirs(const Constraint& c) const
    {
        const Vec3 dc = constrainedG(c.constrained).dir;
        return {c.opposite ? Vec3(-dc) : dc, fixedG(c.fixed).dir};
    }

    std::unique_ptr<NullspaceModel> cylindrical(const Constraint& concentric)
    {
        const FrameGeometry lc = constrainedG(concentric.constrained);
        const FrameGeometry lf = fixedG(concentric.fixed);
        // A stand-off of a constrained plane from a fixed cylinder (palm from the cup's wall) has already
        // placed the constrained axis (propagateStandOffs, before the rebuild): it is part of the model.
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Distance && c.constrained.geometry.type == "plane" &&
                c.fixed.geometry.type == "cylinder" && c.hasValue)
                used.insert(&c);
        const Constraint* dist = nullptr;
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Distance && c.fixed.geometry.type == "plane" && c.constrained.geometry.type == "plane") dist = &c;
        if (!dist) unsupported("a Concentric needs a Distance range between planes across the axes (the height range)");
        used.insert(&concentric);
        used.insert(dist);
        const FrameGeometry pc = constrainedG(dist->constrained), pf = fixedG(dist->fixed);
        const auto [dc, a] = pairDirs(concentric);
        const double s = a.dot(pf.dir);
        if (std::abs(s) < 1e-6) unsupported("the plane of the height range is parallel to the axis");
        // Where the fixed plane crosses the fixed axis, and the constrained plane the constrained axis.
        const Vec3 p = lf.point + ((pf.point - lf.point).dot(pf.dir) / s) * a;
        const double sc = dc.dot(pc.dir);
        if (std::abs(sc) < 1e-6) unsupported("the constrained plane of the height range is parallel to its axis");
        const Vec3 qc = lc.point + ((pc.point - lc.point).dot(pc.dir) / sc) * dc;
        const Mat3 R0 = reference(dc, a);
        if (concentric.lead != 0) return helical(concentric, *dist, p, a, R0, qc, s);
        const Vec3 t0 = p - R0 * qc;
        Json j = {{"model", "cylindrical"},
                  {"parameters", {{"point", vectorJson(p)}, {"axis", vectorJson(a)}, {"reference_rotation", quaternionJson(R0)},
                                  {"reference_position", vectorJson(t0)}}},
                  {"coordinates", {spinCoordinate("theta"), coordinate("h", std::min(dist->min / s, dist->max / s),
                                                                     std::max(dist->min / s, dist->max / s))}}};
        return modelFromJson(j);
    }

    // A screw: the turn's range (the spin Angle) and the lead give the advance; the height Distance says
    // where along the axis the turn starts, and its extent must be the lead's advance over the turn.
    // p: where the height planes' zero is on the fixed axis a; qc: the constrained axis point; s: the
    // height per unit along a.
    std::unique_ptr<NullspaceModel> helical(const Constraint& screw, const Constraint& dist, const Vec3& p, const Vec3& a,
                                            const Mat3& R0, const Vec3& qc, double s)
    {
        const Constraint* turn = spin();
        if (!turn) unsupported("a screw (a Concentric with a lead) needs the range of its turn (a spin Angle)");
        const double pitch = screw.lead / (2 * M_PI);
        const double hLo = std::min(dist.min / s, dist.max / s), hHi = std::max(dist.min / s, dist.max / s);
        const double advance = std::abs(pitch) * (turn->max - turn->min);
        if (std::abs(advance - (hHi - hLo)) > 1e-9 + 1e-6 * advance) {
            char what[200];
            std::snprintf(what, sizeof what, "the lead of %s (%.3g mm per turn) over the turn of %s advances %.4g mm, but %s spans %.4g mm",
                          describe(screw).c_str(), 1000 * screw.lead, describe(*turn).c_str(), 1000 * advance,
                          describe(dist).c_str(), 1000 * (hHi - hLo));
            throw JobError(std::string("contradictory constraints: ") + what);
        }
        // The constrained axis point at the start of the turn: the low end for a thread advancing along a.
        const Vec3 p0 = p + ((pitch > 0 ? hLo : hHi) - pitch * turn->min) * a;
        Json j = {{"model", "helical"},
                  {"parameters", {{"point", vectorJson(p0)}, {"axis", vectorJson(a)}, {"reference_rotation", quaternionJson(R0)},
                                  {"reference_position", vectorJson(Vec3(p0 - R0 * qc))}, {"pitch_m_per_rad", pitch}}},
                  {"coordinates", {coordinate("theta", turn->min, turn->max)}}};
        return modelFromJson(j);
    }

    // A point of the constrained object (not its frame's origin) on a line or circle of the fixed one,
    // with a Parallel spin axis: a revolute joint whose pivot travels along the path.
    const Constraint* findPathPivot() const
    {
        const Constraint* on = nullptr;
        bool parallel = false;
        for (const auto& c : mCs) {
            if (c.type == ConstraintType::Coincident && c.constrained.geometry.type == "point" &&
                (c.fixed.geometry.type == "line" || c.fixed.geometry.type == "circle") && !isOrigin(constrainedG(c.constrained)))
                on = &c;
            parallel = parallel || c.type == ConstraintType::Parallel;
        }
        return parallel ? on : nullptr;
    }

    std::unique_ptr<NullspaceModel> revoluteOnPath(const Constraint& on)
    {
        used.insert(&on);
        const Constraint* par = nullptr;
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Parallel && !par) par = &c;
        used.insert(par);
        const FrameGeometry pivot = constrainedG(on.constrained), path = fixedG(on.fixed);
        const auto dirs = pairDirs(*par);
        const Mat3 R0 = reference(dirs.first, dirs.second);
        const Json theta = spinCoordinate("theta");
        // The extent along the path: a Distance of the same pivot from a plane across the line, or its arc.
        const Constraint* extent = nullptr;
        for (const auto& c : mCs)
            if ((c.type == ConstraintType::Distance && c.hasValue && c.fixed.geometry.type == "plane" &&
                 c.constrained.name == on.constrained.name && c.constrained.body == on.constrained.body) ||
                (c.type == ConstraintType::Angle && c.about == "arc"))
                extent = &c;
        if (extent) used.insert(extent);
        Json pathJson, along;
        if (path.type == "line") {
            if (!extent || extent->type != ConstraintType::Distance)
                unsupported("a pivot on a line needs a Distance range of the pivot from a plane across the line");
            const FrameGeometry b = fixedG(extent->fixed);
            Vec3 d = path.dir;
            if (d.dot(b.dir) < 0) d = -d;
            if (d.dot(b.dir) < 1 - 1e-9) unsupported("the plane bounding the pivot's travel is not across its line");
            const Vec3 q = path.point + ((b.point - path.point).dot(b.dir) / d.dot(b.dir)) * d;  // s = 0 on the plane
            pathJson = {{"point", vectorJson(q)}, {"direction", vectorJson(d)}};
            along = coordinate("s", extent->min, extent->max);
        } else {
            const bool arc = extent && extent->type == ConstraintType::Angle;
            const Vec3 zero = arc ? fixedG(extent->fixed).dir : Vec3(path.dir.unitOrthogonal());
            pathJson = {{"center", vectorJson(path.point)}, {"normal", vectorJson(path.dir)}, {"radius", path.radius},
                        {"phi_zero", vectorJson(zero)}};
            along = arc ? coordinate("phi", extent->min, extent->max) : coordinate("phi", -M_PI, M_PI);
        }
        Json j = {{"model", path.type == "line" ? "revolute-on-line" : "revolute-on-circle"},
                  {"parameters", {{"path", pathJson}, {"axis", vectorJson(dirs.second)}, {"reference_rotation", quaternionJson(R0)},
                                  {"pivot_in_body", vectorJson(pivot.point)}}},
                  {"coordinates", {along, theta}}};
        return modelFromJson(j);
    }

    // A point of the constrained object held at a point of the fixed one, with nothing on the
    // directions: a ball joint (the spherical coset).
    const Constraint* findPivot() const
    {
        const Constraint* pivot = nullptr;
        for (const auto& c : mCs) {
            if (c.type == ConstraintType::Coincident && c.fixed.geometry.type == "point" && c.constrained.geometry.type == "point" &&
                !isOrigin(constrainedG(c.constrained)))
                pivot = &c;
            if (c.type == ConstraintType::Parallel || c.type == ConstraintType::Concentric ||
                c.type == ConstraintType::Perpendicular || c.type == ConstraintType::Angle)
                return nullptr;
        }
        return pivot;
    }

    // The rotation about the pivot is free; demonstrated bounds on it are not constraints, so the way back
    // gives the whole ball (a superset of a bounded fit, as for so3).
    std::unique_ptr<NullspaceModel> spherical(const Constraint& pivot)
    {
        used.insert(&pivot);
        Json j = {{"model", "spherical"},
                  {"parameters", {{"point", vectorJson(fixedG(pivot.fixed).point)},
                                  {"constrained_point", vectorJson(constrainedG(pivot.constrained).point)},
                                  {"reference_rotation", quaternionJson(Mat3::Identity())}}},
                  {"coordinates", {coordinate("wx", -M_PI, M_PI), coordinate("wy", -M_PI, M_PI), coordinate("wz", -M_PI, M_PI)}}};
        return modelFromJson(j);
    }

    const Constraint* findHinge() const
    {
        bool pointPair = false;
        for (const auto& c : mCs)
            pointPair = pointPair || (c.type == ConstraintType::Coincident && c.fixed.geometry.type == "point" &&
                                      c.constrained.geometry.type == "point" && !isOrigin(constrainedG(c.constrained)));
        if (!pointPair) return nullptr;
        // The hinge: the one Parallel beside the held point, whatever its geometries are called (an
        // object's own spout axis, say); of several, the derived one named so.
        const Constraint* only = nullptr;
        int parallels = 0;
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Parallel) {
                ++parallels, only = &c;
                if (c.fixed.name.find("hinge") != std::string::npos) return &c;
            }
        return parallels == 1 ? only : nullptr;
    }

    std::unique_ptr<NullspaceModel> revolute(const Constraint& hinge)
    {
        const Constraint* pt = nullptr;
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Coincident && c.fixed.geometry.type == "point") pt = &c;
        used.insert(pt);
        used.insert(&hinge);
        const Vec3 Pf = fixedG(pt->fixed).point, Pc = constrainedG(pt->constrained).point;
        const auto dirs = pairDirs(hinge);
        const Vec3 ac = dirs.first, a = dirs.second;  // plain names: lambdas below capture them
        Mat3 R0 = reference(ac, a);
        Json theta = spinCoordinate("theta");
        const Constraint* tilt = nullptr;
        for (const auto& c : mCs)
            if (c.type == ConstraintType::Angle && c.about.empty()) tilt = &c;
        if (!spin() && tilt) {
            used.insert(tilt);
            // The turn over which the angle between the objects' axes rises from min to max.
            const Vec3 dc = constrainedG(tilt->constrained).dir, df = fixedG(tilt->fixed).dir;
            auto alpha = [&](double th) {
                Vec3 u = rotAxis(a, th) * R0 * dc;
                return std::atan2(u.cross(df).norm(), u.dot(df));
            };
            auto solve = [&](double target) {  // the rising crossing of alpha = target
                const int n = 3600;
                for (int k = 0; k < n; ++k) {
                    double t1 = -M_PI + 2 * M_PI * k / n, t2 = t1 + 2 * M_PI / n;
                    if ((alpha(t1) - target) * (alpha(t2) - target) <= 0 && alpha(t2) >= alpha(t1)) {
                        for (int it = 0; it < 60; ++it) {
                            double m = 0.5 * (t1 + t2);
                            ((alpha(t1) - target) * (alpha(m) - target) <= 0 ? t2 : t1) = m;
                        }
                        return 0.5 * (t1 + t2);
                    }
                }
                unsupported("the tilt range cannot be reached by turning about the hinge");
            };
            double lo = solve(tilt->min + 1e-12), hi = solve(tilt->max - 1e-12);
            if (hi < lo) hi += 2 * M_PI;
            theta = coordinate("theta", lo, hi);
        }
        const Vec3 t0 = Pf - R0 * Pc;
        Json j = {{"model", "revolute"},
                  {"parameters", {{"point", vectorJson(Pf)}, {"axis", vectorJson(a)}, {"reference_rotation", quaternionJson(R0)},
                                  {"reference_position", vectorJson(t0)}}},
                  {"coordinates", {theta}}};
        return modelFromJson(j);
    }

    // The parts of a product model as the constraints give them, filled in three steps.
    struct ProductDraft
    {
        std::string tName = "r3", rName = "so3";
        Json tp = Json::object(), rp = Json::object(), tCoords = Json::array(), rCoords = Json::array();
        std::vector<std::pair<Vec3, Vec3>> parallels;  // (constrained, fixed) directions
        const Constraint* planeMate = nullptr;
        const Constraint* cone = nullptr;
    };

    std::unique_ptr<NullspaceModel> product()
    {
        ProductDraft pd;
        translationAndDirections(pd);
        rotationFactor(pd);
        translationBounds(pd);
        if (pd.rName == "so3") {  // the rotation is free: the whole group
            pd.rp = {{"reference", quaternionJson(Mat3::Identity())}};
            for (const char* w : {"wx", "wy", "wz"}) pd.rCoords.push_back(coordinate(w, -M_PI, M_PI));
        }
        Json coords = pd.tCoords;
        for (const auto& c : pd.rCoords) coords.push_back(c);
        Json j = {{"model", pd.tName + "×" + pd.rName}, {"parameters", {{"translation", pd.tp}, {"rotation", pd.rp}}}, {"coordinates", coords}};
        try {
            return modelFromJson(j);
        } catch (const JsonFieldError& e) {
            unsupported(e.what());
        }
    }

    // The translation manifold from point, plane and distance relations; the direction pairs and the
    // cone the rotation is built from.
    void translationAndDirections(ProductDraft& pd)
    {
        for (const auto& c : mCs) {
            const FrameGeometry gc = constrainedG(c.constrained), gf = fixedG(c.fixed);
            if (c.type == ConstraintType::Coincident && gc.type == "plane" && gf.type == "plane") {
                if (pd.planeMate) continue;  // a second mate is checked against the first
                pd.planeMate = &c;
                used.insert(&c);
                pd.tName = "plane";
                // The constrained origin stays at the height that puts its plane on the fixed one.
                const auto [vc, vf] = pairDirs(c);
                pd.tp = {{"point", vectorJson(Vec3(gf.point - vc.dot(gc.point) * vf))}, {"normal", vectorJson(vf)}};
                pd.parallels.push_back({vc, vf});
            } else if (c.type == ConstraintType::Coincident && isOrigin(gc)) {
                if (pd.tName != "r3") continue;  // the first point relation decides; the rest are checked
                used.insert(&c);
                pd.tName = gf.type;
                if (gf.type == "point") pd.tp = {{"point", vectorJson(gf.point)}};
                else if (gf.type == "line") pd.tp = {{"point", vectorJson(gf.point)}, {"direction", vectorJson(gf.dir)}};
                else if (gf.type == "plane") pd.tp = {{"point", vectorJson(gf.point)}, {"normal", vectorJson(gf.dir)}};
                else if (gf.type == "circle") pd.tp = {{"center", vectorJson(gf.point)}, {"normal", vectorJson(gf.dir)}, {"radius", gf.radius}};
                else unsupported("a point coincident with a " + gf.type);
            } else if (c.type == ConstraintType::Distance && c.hasValue && c.min == c.max && isOrigin(gc) &&
                       (gf.type == "line" || gf.type == "cylinder") && pd.tName == "r3") {
                used.insert(&c);  // at a fixed distance from an axis: on a cylinder
                pd.tName = "cylinder";
                pd.tp = {{"point", vectorJson(gf.point)}, {"axis", vectorJson(gf.dir)}, {"radius", c.min}};
            } else if (c.type == ConstraintType::Distance && c.hasValue && c.min == c.max && isOrigin(gc) &&
                       gf.type == "point" && pd.tName == "r3") {
                used.insert(&c);  // at a fixed distance from a point: on a sphere
                pd.tName = "sphere";
                pd.tp = {{"center", vectorJson(gf.point)}, {"pole", vectorJson(Vec3::UnitZ())}, {"radius", c.min},
                      {"azimuth_zero", vectorJson(Vec3::UnitX())}};
            } else if (c.type == ConstraintType::Angle && c.about.empty() && c.hasValue && c.min == c.max && !pd.cone) {
                used.insert(&c);  // a fixed angle between directions: a cone, spun about the constrained one
                pd.cone = &c;
            } else if (c.type == ConstraintType::Parallel) {
                if (pd.parallels.size() >= 2) continue;
                used.insert(&c);
                pd.parallels.push_back(pairDirs(c));
            } else if (c.type == ConstraintType::Coincident || c.type == ConstraintType::Concentric) {
                unsupported(std::string(constraintTypeName(c.type)) + " of a " + gc.type + " off the constrained frame's origin");
            }
        }
    }

    void rotationFactor(ProductDraft& pd)
    {
        // Rotation: one parallel direction pair spins about the fixed direction, two fix the rotation.
        if (pd.cone) {
            if (!pd.parallels.empty()) unsupported("an Angle between directions together with a Parallel pair");
            pd.rName = "oneangle";
            const Vec3 vc = constrainedG(pd.cone->constrained).dir, vf = fixedG(pd.cone->fixed).dir;
            const Mat3 A = rotAxis(vf.unitOrthogonal(), pd.cone->min) * rotationBetween(vc, vf);
            pd.rp = {{"fixed_vector", vectorJson(vf)}, {"constrained_vector", vectorJson(vc)}, {"angle", pd.cone->min}, {"reference", quaternionJson(A)}};
            pd.rCoords.push_back(coordinate("cone", -M_PI, M_PI));
            pd.rCoords.push_back(coordinate("spin", -M_PI, M_PI));
        } else if (pd.parallels.size() == 1) {
            pd.rName = "oneparallel";
            const auto [vc, vf] = pd.parallels[0];
            pd.rp = {{"fixed_vector", vectorJson(vf)}, {"constrained_vector", vectorJson(vc)}, {"reference", quaternionJson(reference(vc, vf))}};
            pd.rCoords.push_back(spinCoordinate("spin"));
        } else if (pd.parallels.size() >= 2) {
            pd.rName = "fixed";
            pd.rp = {{"rotation", quaternionJson(triad(pd.parallels[0].first, pd.parallels[1].first, pd.parallels[0].second, pd.parallels[1].second))}};
        }
    }

    void translationBounds(ProductDraft& pd)
    {
        // Translation bounds: signed distances of the origin from planes across the free directions.
        std::vector<const Constraint*> bounds;
        const Constraint* arc = nullptr;
        for (const auto& c : mCs) {
            if (c.type == ConstraintType::Distance && c.hasValue && c.fixed.geometry.type == "plane" && isOrigin(constrainedG(c.constrained)))
                bounds.push_back(&c);
            if (c.type == ConstraintType::Angle && c.about == "arc") arc = &c;
        }
        for (const Constraint* b : bounds) used.insert(b);
        if (arc) used.insert(arc);
        auto plane = [&](size_t k) { return fixedG(bounds[k]->fixed); };
        if (pd.tName == "line") {
            if (bounds.size() != 1) unsupported("a point on a line needs one Distance range from a plane across the line");
            const FrameGeometry b = plane(0);
            Vec3 p = vec3Field(pd.tp, "point"), d = vec3Field(pd.tp, "direction");
            if (d.dot(b.dir) < 0) d = -d;
            p += ((b.point - p).dot(b.dir) / d.dot(b.dir)) * d;  // s = 0 on the bounding plane
            pd.tp = {{"point", vectorJson(p)}, {"direction", vectorJson(d)}};
            pd.tCoords.push_back(coordinate("s", bounds[0]->min, bounds[0]->max));
        } else if (pd.tName == "plane") {
            if (bounds.size() != 2) unsupported("a point on a plane needs two Distance ranges from planes across it");
            const Vec3 n = vec3Field(pd.tp, "normal");
            const FrameGeometry b1 = plane(0), b2 = plane(1);
            Eigen::Matrix3d A;
            A << n.transpose(), b1.dir.transpose(), b2.dir.transpose();
            const Vec3 rhs(n.dot(vec3Field(pd.tp, "point")), b1.dir.dot(b1.point), b2.dir.dot(b2.point));
            const Vec3 p = A.fullPivLu().solve(rhs);
            if (!b1.dir.cross(b2.dir).allFinite() || std::abs(A.determinant()) < 1e-9) unsupported("the plane's bounding planes are not independent");
            if (std::abs(b1.dir.dot(b2.dir)) > 1e-6) unsupported("the plane's bounding planes are not perpendicular");
            // u along b1's normal, v along b2's: (e1, e2, n) must be right-handed.
            const double sign = n.cross(b1.dir).dot(b2.dir) > 0 ? 1 : -1;
            pd.tp = {{"point", vectorJson(p)}, {"normal", vectorJson(Vec3(sign * n))}, {"u_axis", vectorJson(b1.dir)}};
            pd.tCoords.push_back(coordinate("u", bounds[0]->min, bounds[0]->max));
            pd.tCoords.push_back(coordinate("v", bounds[1]->min, bounds[1]->max));
        } else if (pd.tName == "circle") {
            const Vec3 n = vec3Field(pd.tp, "normal");
            Vec3 ref = arc ? fixedG(arc->fixed).dir : Vec3(n.unitOrthogonal());
            pd.tp["phi_zero"] = vectorJson(ref);
            pd.tCoords.push_back(arc ? coordinate("phi", arc->min, arc->max) : coordinate("phi", -M_PI, M_PI));
        } else if (pd.tName == "cylinder") {
            if (bounds.size() != 1) unsupported("a point on a cylinder needs one Distance range from a plane across its axis");
            const FrameGeometry b = plane(0);
            Vec3 p = vec3Field(pd.tp, "point"), a = vec3Field(pd.tp, "axis");
            if (a.dot(b.dir) < 0) a = -a;
            p += ((b.point - p).dot(b.dir) / a.dot(b.dir)) * a;  // h = 0 on the bounding plane
            const double r = pd.tp["radius"].get<double>();
            Vec3 ref = arc ? fixedG(arc->fixed).dir : Vec3(a.unitOrthogonal());
            if (a.dot(b.dir) < 1 - 1e-9) unsupported("the cylinder's height plane is not across its axis");
            pd.tp = {{"point", vectorJson(p)}, {"axis", vectorJson(a)}, {"radius", r}, {"phi_zero", vectorJson(ref)}};
            pd.tCoords.push_back(arc ? coordinate("phi", arc->min, arc->max) : coordinate("phi", -M_PI, M_PI));
            pd.tCoords.push_back(coordinate("h", bounds[0]->min, bounds[0]->max));
        } else if (pd.tName == "r3") {
            if (bounds.size() != 3) unsupported("free positions need three Distance ranges from planes across x, y and z");
            double lo[3], hi[3];
            for (size_t k = 0; k < 3; ++k) {
                const FrameGeometry b = plane(k);
                int axis = -1;
                for (int i = 0; i < 3; ++i)
                    if (lineAngle(b.dir, Vec3::Unit(i)) < 1e-6) axis = i;
                if (axis < 0) unsupported("the bounds of free positions must be planes across the fixed frame's axes");
                const double sgn = b.dir[axis] > 0 ? 1 : -1, off = b.point.dot(b.dir);
                lo[axis] = sgn > 0 ? bounds[k]->min + off : -(bounds[k]->max + off);
                hi[axis] = sgn > 0 ? bounds[k]->max + off : -(bounds[k]->min + off);
            }
            for (int i = 0; i < 3; ++i) pd.tCoords.push_back(coordinate(std::string(1, "xyz"[i]).c_str(), lo[i], hi[i]));
        } else if (pd.tName == "sphere") {
            // Where on the sphere was demonstrated is not a constraint: the way back gives the whole sphere.
            pd.tCoords.push_back(coordinate("polar", 0, M_PI));
            pd.tCoords.push_back(coordinate("azimuth", -M_PI, M_PI));
        }
    }

    const std::vector<Constraint>& mCs;
    const InferenceContext& mCtx;
};

} // namespace

Constraint constraintFromJson(const Json& j)
{
    if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) throw JsonFieldError("a constraint needs a string 'type'");
    Constraint c;
    c.type = typeFromName(j["type"].get<std::string>());
    c.constrained = geometryFromJson(j.value("constrained", Json()), "constrained");
    c.fixed = geometryFromJson(j.value("fixed", Json()), "fixed");
    if (j.contains("value")) {
        c.hasValue = true;
        c.min = c.max = numberField(j, "value");
    } else if (j.contains("range")) {
        const Json& r = j["range"];
        if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
            throw JsonFieldError("'range' must be [min, max]", "range");
        c.hasValue = true;
        c.min = r[0].get<double>();
        c.max = r[1].get<double>();
        if (!(c.min <= c.max)) throw JsonFieldError("'range' must have min <= max", "range");
    }
    c.about = j.value("about", std::string());
    const std::string sense = j.value("sense", std::string("same"));
    if (sense != "same" && sense != "opposite") throw JsonFieldError("'sense' must be \"same\" or \"opposite\"", "sense");
    c.opposite = sense == "opposite";
    if (j.contains("lead")) {
        if (c.type != ConstraintType::Concentric) throw JsonFieldError("only a Concentric has a 'lead'", "lead");
        c.lead = numberField(j, "lead");
    }
    if (j.contains("scales_with")) {
        const Json& s = j["scales_with"];
        if (!s.is_object() || !s.contains("geometry") || !s["geometry"].is_string())
            throw JsonFieldError("'scales_with' needs a string 'geometry'", "scales_with");
        c.scalesWith = s["geometry"].get<std::string>();
        c.scaleHeight = numberField(s, "height");
        if (!(c.scaleHeight > 0)) throw JsonFieldError("'scales_with' needs a positive 'height'", "scales_with");
    }
    return c;
}

namespace {

// A stand-off of a plane from a cylinder's wall (the palm from the cup) that no grasp can have: into the
// object further than tracking noise, or a metre or more away from it. Taken as it stands, the first
// would flip the grasp to the far side of the axis (a stand-off of -5 m builds a cylinder of 4.96 m), the
// second would build a skill no hand performs.
void refuseImpossibleStandOffs(const std::vector<Constraint>& constraints)
{
    constexpr double kInto = -0.005, kAway = 1.0;  // metres
    for (const Constraint& d : constraints) {
        if (d.type != ConstraintType::Distance || !d.hasValue || d.constrained.geometry.type != "plane" || d.fixed.geometry.type != "cylinder")
            continue;
        char range[96];
        std::snprintf(range, sizeof range, "a stand-off of %.4g..%.4g m", d.min, d.max);
        if (d.min < kInto)
            throw JobError("contradictory constraints: " + describe(d) + " is " + range + ", which puts " + d.constrained.body + "/" +
                           d.constrained.name + " inside " + d.fixed.body + "/" + d.fixed.name + " (at most 5 mm into it)");
        if (d.max >= kAway)
            throw JobError("contradictory constraints: " + describe(d) + " is " + range + ", which puts " + d.constrained.body + "/" +
                           d.constrained.name + " a metre or more away from " + d.fixed.body + "/" + d.fixed.name);
    }
}

} // namespace

std::unique_ptr<NullspaceModel> nullspaceFromConstraints(const std::vector<Constraint>& constraints, const InferenceContext& context,
                                                         std::vector<std::string>* redundant)
{
    if (constraints.empty()) throw JobError("there are no constraints to rebuild a nullspace from");
    refuseImpossibleStandOffs(constraints);
    // Stand-offs decide where the constrained axis of a Concentric lies (one computation, shared with
    // edits and re-binding); the rebuild then reads the axis as it is.
    std::vector<Constraint> placed = constraints;
    propagateStandOffs(placed);
    Rebuild rebuild(placed, context);
    auto model = rebuild.run();
    // The constraints it did not need must hold on it: then they are redundant; else they contradict it.
    std::vector<std::string> conflicts;
    Rng rng(7);
    std::vector<Pose> samples;
    for (int i = 0; i < 200; ++i) samples.push_back(model->sample(rng));
    for (const auto& c : placed) {
        if (rebuild.used.count(&c)) continue;
        double worst = 0;
        for (const auto& x : samples) worst = std::max(worst, violation(c, x, context));
        if (worst <= 1e-6) {
            if (redundant) redundant->push_back(describe(c));
        } else {
            conflicts.push_back(describe(c) + " (off by up to " + std::to_string(worst) + ")");
        }
    }
    if (!conflicts.empty()) {
        std::string list;
        for (const auto& c : conflicts) list += (list.empty() ? "" : "; ") + c;
        throw JobError("contradictory constraints: " + list + " cannot hold together with the others");
    }
    return model;
}

} // namespace nss
