#include "viewport/constraint_handles.h"

#include <cmath>

namespace nss::gui {
namespace {

// A geometry's point and direction in the world.
struct Placed
{
    Vec3 p, d;
};

bool isDirectionPair(const Constraint& c)
{
    if (c.type == ConstraintType::Concentric || c.type == ConstraintType::Parallel) return true;
    return c.type == ConstraintType::Coincident && c.fixed.geometry.type == "plane" && c.constrained.geometry.type == "plane";
}

// The component of v across the unit axis n, normalised; `fallback` when v runs along n.
Vec3 across(const Vec3& v, const Vec3& n, const Vec3& fallback)
{
    const Vec3 a = v - v.dot(n) * n;
    return a.norm() > 1e-9 ? Vec3(a.normalized()) : fallback;
}

// The angle of v about the unit axis n, from `zero` (right-handed).
double angleAbout(const Vec3& v, const Vec3& n, const Vec3& zero)
{
    return std::atan2(n.cross(zero).dot(v), zero.dot(v));
}

class HandleBuilder
{
public:
    HandleBuilder(const SkillState& s, const Pose& fixedWorld) : mS(s), mW(fixedWorld)
    {
        mFixedBody = mW * s.fixed.offset.inverse();
        Rng rng(7);
        for (int i = 0; i < 200; ++i) mSamples.push_back(mW * s.nullspace->sample(rng));
        std::vector<double> mid;
        for (const Coordinate& c : s.nullspace->coordinates()) mid.push_back(0.5 * (c.lo + c.hi));
        mid.push_back(0);  // a model without coordinates still gets a pointer
        mMid = mW * s.nullspace->fromCoordinates(mid.data());
    }

    std::vector<ConstraintHandle> build()
    {
        for (size_t i = 0; i < mS.constraints.size(); ++i) {
            const Constraint& c = mS.constraints[i];
            if (!c.hasValue || !std::isfinite(c.min) || !std::isfinite(c.max)) continue;
            ConstraintHandle h;
            h.constraint = i;
            bool ok = false;
            if (c.type == ConstraintType::Distance) ok = distance(c, h);
            else if (c.type == ConstraintType::Angle) ok = c.about == "spin" ? spin(i, h) : c.about == "arc" ? arc(c, h) : tilt(c, h);
            if (!ok) continue;
            if (c.min == c.max) add(h, ConstraintHandle::End::Value, c.min);
            else {
                add(h, ConstraintHandle::End::Min, c.min);
                add(h, ConstraintHandle::End::Max, c.max);
            }
        }
        return mOut;
    }

private:
    const SkillState& mS;
    Pose mW, mFixedBody;
    std::vector<Pose> mSamples;  // the constrained frame in the world
    Pose mMid;                   // ... at the middle of every coordinate's range
    std::vector<ConstraintHandle> mOut;

    Placed fixed(const GeometryRef& g) const
    {
        return {mFixedBody * g.geometry.point, (mFixedBody.R * g.geometry.direction).normalized()};
    }
    Placed constrainedAt(const GeometryRef& g, const Pose& frameWorld) const
    {
        const Pose body = frameWorld * mS.constrained.offset.inverse();
        return {body * g.geometry.point, (body.R * g.geometry.direction).normalized()};
    }
    // Where the constrained geometry's point is in the middle of the nullspace.
    Vec3 midPoint(const GeometryRef& g) const { return constrainedAt(g, mMid).p; }

    void add(ConstraintHandle h, ConstraintHandle::End end, double value)
    {
        h.end = end;
        h.value = value;
        h.position = pointAt(h, value);
        mOut.push_back(h);
    }

    // The measures of constraint_check's violation(): along a plane's normal, away from an axis or a
    // point, or a plane's stand-off from a cylinder's wall.
    bool distance(const Constraint& c, ConstraintHandle& h) const
    {
        const std::string &a = c.constrained.geometry.type, &b = c.fixed.geometry.type;
        const Placed f = fixed(c.fixed);
        const Vec3 anchor = midPoint(c.constrained);
        h.shape = ConstraintHandle::Shape::Line;
        if ((a == "point" || a == "plane") && b == "plane") {
            // A plane's distance is the same at each of its points: the handle goes where the constrained
            // frame's origin meets it (the hand, not the middle of the cup it holds).
            Vec3 at = anchor;
            if (a == "plane") {
                const Placed cp = constrainedAt(c.constrained, mMid);
                at = mMid.t - (mMid.t - cp.p).dot(cp.d) * cp.d;
            }
            h.origin = at - (at - f.p).dot(f.d) * f.d;
            h.axis = f.d;
        } else if ((a == "point" && (b == "line" || b == "cylinder")) || (a == "plane" && b == "cylinder")) {
            h.origin = f.p + (anchor - f.p).dot(f.d) * f.d;
            h.axis = across(anchor - f.p, f.d, f.d.unitOrthogonal());
            h.nonNegative = a == "point";
            if (a == "plane") h.offset = c.fixed.geometry.radius;
        } else if (a == "point" && b == "point") {
            h.origin = f.p;
            h.axis = (anchor - f.p).norm() > 1e-9 ? Vec3((anchor - f.p).normalized()) : mW.R * Vec3::UnitX();
            h.nonNegative = true;
        } else {
            return false;
        }
        return true;
    }

    // The turn about the preceding direction pair's fixed direction, from the fixed reference direction
    // to the constrained one. Drawn around that axis through the constrained frame's origin, at the
    // angle the origin itself has when the spin couples it to the turn (a hand around a cup).
    bool spin(size_t index, ConstraintHandle& h) const
    {
        const Constraint& c = mS.constraints[index];
        const Placed ref = fixed(c.fixed);
        // The direction pair it turns about: the one most across the reference (a fitted reference is
        // only nearly across), those before the spin first.
        const Constraint* pair = nullptr;
        double best = 0.5;
        for (int before = 1; before >= 0 && !pair; --before)
            for (size_t k = 0; k < mS.constraints.size(); ++k) {
                const double along = std::abs(fixed(mS.constraints[k].fixed).d.dot(ref.d));
                if (isDirectionPair(mS.constraints[k]) && (k < index) == bool(before) && along < best) {
                    best = along;
                    pair = &mS.constraints[k];
                }
            }
        if (!pair) return false;
        const Placed axis = fixed(pair->fixed);
        const Vec3 zero = across(ref.d, axis.d, axis.d.unitOrthogonal());
        // The origin's angle less the turn, per sample: constant when they are coupled.
        auto radialOf = [&](const Vec3& p) { return Vec3(p - axis.p - (p - axis.p).dot(axis.d) * axis.d); };
        double sumSin = 0, sumCos = 0;
        for (const Pose& x : mSamples) {
            const double turn = angleAbout(constrainedAt(c.constrained, x).d, axis.d, zero);
            const double phase = angleAbout(radialOf(x.t), axis.d, zero) - turn;
            sumSin += std::sin(phase);
            sumCos += std::cos(phase);
        }
        const double radius = radialOf(mMid.t).norm();
        const bool coupled = std::hypot(sumSin, sumCos) / double(mSamples.size()) > 0.9999 && radius > 0.01;
        h.shape = ConstraintHandle::Shape::Circle;
        h.origin = axis.p + (mMid.t - axis.p).dot(axis.d) * axis.d;
        h.axis = axis.d;
        h.zero = coupled ? Vec3(rotAxis(axis.d, std::atan2(sumSin, sumCos)) * zero) : zero;
        h.radius = coupled ? radius : std::max(radius, 0.08);
        return true;
    }

    // The constrained point's angle about a circle's normal (a pivot running on a circle): on the circle.
    bool arc(const Constraint& c, ConstraintHandle& h) const
    {
        const Placed zero = fixed(c.fixed);  // a line from the centre along the angle's zero
        for (const auto& other : mS.constraints)
            if (other.fixed.geometry.type == "circle" && (fixed(other.fixed).p - zero.p).norm() < 1e-6) {
                h.shape = ConstraintHandle::Shape::Circle;
                h.origin = zero.p;
                h.axis = fixed(other.fixed).d;
                h.zero = across(zero.d, h.axis, h.axis.unitOrthogonal());
                h.radius = other.fixed.geometry.radius;
                return true;
            }
        return false;
    }

    // The angle between the constrained direction and the fixed one: in the plane they span, around
    // where the constrained geometry is.
    bool tilt(const Constraint& c, ConstraintHandle& h) const
    {
        const Vec3 fd = fixed(c.fixed).d;
        const Vec3 w = across(constrainedAt(c.constrained, mMid).d, fd, fd.unitOrthogonal());
        h.shape = ConstraintHandle::Shape::Circle;
        h.origin = midPoint(c.constrained);
        h.zero = fd;
        h.axis = fd.cross(w).normalized();
        h.radius = 0.1;
        h.nonNegative = true;
        return true;
    }
};

} // namespace

Vec3 pointAt(const ConstraintHandle& h, double value)
{
    if (h.shape == ConstraintHandle::Shape::Line) return h.origin + h.axis * (value + h.offset);
    return h.origin + h.radius * (std::cos(value) * h.zero + std::sin(value) * h.axis.cross(h.zero));
}

std::vector<ConstraintHandle> constraintHandles(const SkillState& skill, const Pose& fixedWorld)
{
    if (!skill.nullspace) return {};
    return HandleBuilder(skill, fixedWorld).build();
}

std::optional<double> draggedValue(const ConstraintHandle& h, const Ray& ray)
{
    const Vec3 d = ray.direction.normalized();
    if (h.shape == ConstraintHandle::Shape::Line) {
        // The point of the line nearest the ray: minimise |o + u s - (p + d t)| over s and t.
        const Vec3 w = h.origin - ray.origin;
        const double b = h.axis.dot(d), denom = 1 - b * b;
        if (denom < 1e-6) return std::nullopt;
        const double s = (b * d.dot(w) - h.axis.dot(w)) / denom;
        const double v = s - h.offset;
        return h.nonNegative ? std::max(0.0, v) : v;
    }
    const double facing = h.axis.dot(d);
    if (std::abs(facing) < 1e-3) return std::nullopt;
    const Vec3 hit = ray.origin + d * ((h.origin - ray.origin).dot(h.axis) / facing);
    const double angle = angleAbout(hit - h.origin, h.axis, h.zero);
    if (h.nonNegative) return std::abs(angle);  // a tilt: 0 to pi either side of the fixed direction
    return h.value + wrapAngle(angle - h.value);
}

Constraint withHandleValue(const Constraint& c, const ConstraintHandle& h, double value)
{
    Constraint out = c;
    switch (h.end) {
    case ConstraintHandle::End::Value: out.min = out.max = value; break;
    case ConstraintHandle::End::Min: out.min = std::min(value, c.max); break;
    case ConstraintHandle::End::Max: out.max = std::max(value, c.min); break;
    }
    return out;
}

} // namespace nss::gui
