// Constraint handles in the 3D view: every value of the six skills has its handles, each handle stands
// where its constraint holds at that end (checked with the constraint's own measure, violation()), and
// dragging one sets the value that puts the geometry under the cursor.
#include "gui_test_main.h"

#include "viewport/constraint_handles.h"

#include "nullspace_studio/constraints/objects.h"
#include "nullspace_studio/synth/synth.h"

using namespace nss;
using namespace nss::gui;

class TestHandles : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void everyValueOfTheSixSkillsHasItsHandles();
    void aHandleStandsWhereItsConstraintHoldsAtThatEnd();
    void aSpinHandleIsWhereTheModelTurnsTo();
    void draggingAHandleSetsTheValueUnderTheCursor();
    void draggingTheStandOffOutMovesEveryGraspOut();
    void anEndDraggedPastTheOtherStopsThere();

private:
    ObjectLibrary mObjects;
};

namespace {

const Pose kWorld{rotAxis(Vec3(1, 2, 3).normalized(), 0.7), Vec3(0.4, 0.9, -1.2)};  // the fixed frame somewhere

struct Skill
{
    const char *name, *fixed, *constrained;
    Vec3 point;
    int handles;  // ends of the Distance and Angle values
};
const Skill kSkills[] = {{"grasp", "Cup", "Hand", Vec3::Zero(), 5},      {"place", "Table", "Bottle", Vec3::Zero(), 6},
                         {"move", "Table", "Cup", Vec3::Zero(), 8},      {"pull", "Table", "Hand", Vec3(0.03, 0, 0.08), 4},
                         {"mix", "Cup", "Spoon", Vec3(0, -0.13, 0), 2}, {"pour", "Cup", "Bottle", Vec3::Zero(), 2}};

SkillState stateOf(const Skill& s, const ObjectLibrary& objects)
{
    SkillState st;
    st.fixed = {s.fixed, "", Pose{}};
    st.constrained = {s.constrained, "", Pose{Mat3::Identity(), s.point}};
    const InferenceContext ctx = st.context(&objects);
    st.constraints = inferConstraints(*skillTruth(s.name), ctx).constraints;
    st.nullspace = nullspaceFromConstraints(st.constraints, ctx);
    return st;
}

// A relative pose whose constrained geometry has its point at `world` and its direction along `dir`
// (world; zero: the sample's own).
Pose relativeWith(const SkillState& st, const GeometryRef& g, const Vec3& world, const Vec3& dir)
{
    Rng rng(3);
    Pose x = st.nullspace->sample(rng);
    const Pose inv = st.constrained.offset.inverse();
    const Vec3 pIn = inv * g.geometry.point, dIn = inv.R * g.geometry.direction;
    if (dir.norm() > 0) x.R = rotationBetween(dIn.normalized(), (kWorld.R.transpose() * dir).normalized());
    x.t = kWorld.inverse() * world - x.R * pIn;
    return x;
}

// A ray from a camera up and to the side through a world point.
Ray rayThrough(const Vec3& p)
{
    const Vec3 eye = p + Vec3(0.3, 0.5, 0.8);
    return {eye, p - eye};
}

} // namespace

void TestHandles::initTestCase() { mObjects = readObjectLibrary(NSS_OBJECTS "/objects.json"); }

void TestHandles::everyValueOfTheSixSkillsHasItsHandles()
{
    for (const Skill& s : kSkills) {
        const SkillState st = stateOf(s, mObjects);
        const auto handles = constraintHandles(st, kWorld);
        QVERIFY2(int(handles.size()) == s.handles, qPrintable(QString("%1: %2 handles").arg(s.name).arg(handles.size())));
        for (const auto& h : handles) {
            const Constraint& c = st.constraints[h.constraint];
            QVERIFY(c.type == ConstraintType::Distance || c.type == ConstraintType::Angle);
            QCOMPARE(h.value, h.end == ConstraintHandle::End::Max ? c.max : c.min);
            QVERIFY(std::isfinite(h.position.norm()));
        }
    }
}

void TestHandles::aHandleStandsWhereItsConstraintHoldsAtThatEnd()
{
    int checked = 0;
    for (const Skill& s : kSkills) {
        const SkillState st = stateOf(s, mObjects);
        const InferenceContext ctx = st.context(&mObjects);
        for (const auto& h : constraintHandles(st, kWorld)) {
            Constraint c = st.constraints[h.constraint];
            if (c.type == ConstraintType::Angle && !c.about.empty()) continue;  // spins: aSpinHandleIsWhereTheModelTurnsTo
            Pose x;
            double step;
            if (c.type == ConstraintType::Angle) {  // the constrained direction from the circle's centre to the handle
                x = relativeWith(st, c.constrained, h.origin, h.position - h.origin);
                step = 2 * M_PI / 180;
            } else {
                const bool standOff = c.constrained.geometry.type == "plane" && c.fixed.geometry.type == "cylinder";
                x = relativeWith(st, c.constrained, h.position, standOff ? h.axis : Vec3::Zero());
                step = 0.002;
            }
            c.min = c.max = h.value;
            QVERIFY2(violation(c, x, ctx) < 1e-9, qPrintable(QString::fromStdString(s.name + std::string(": ") + describe(c))));
            c.min = c.max = h.value + step;  // and not at another value
            QVERIFY2(std::abs(violation(c, x, ctx) - step) < 1e-9, qPrintable(QString::fromStdString(describe(c))));
            ++checked;
        }
    }
    QCOMPARE(checked, 27 - 10);  // all but the spins' ends
}

void TestHandles::aSpinHandleIsWhereTheModelTurnsTo()
{
    int checked = 0;
    for (const Skill& s : kSkills) {
        const SkillState st = stateOf(s, mObjects);
        const NullspaceModel& ns = *st.nullspace;
        for (const auto& h : constraintHandles(st, kWorld)) {
            const Constraint& c = st.constraints[h.constraint];
            if (c.about != "spin") continue;
            // The model's pose with its spin coordinate at this end (the others in the middle).
            std::vector<double> xi;
            int spin = -1;
            for (int k = 0; k < ns.dof(); ++k) {
                const Coordinate& co = ns.coordinates()[size_t(k)];
                xi.push_back(0.5 * (co.lo + co.hi));
                if (co.lo == c.min && co.hi == c.max) spin = k;
            }
            QVERIFY2(spin >= 0, s.name);
            xi[size_t(spin)] = h.value;
            const Pose x = kWorld * ns.fromCoordinates(xi.data());
            // The constrained reference direction points from the axis the way the handle does.
            const Vec3 ref = x.R * (st.constrained.offset.inverse().R * c.constrained.geometry.direction);
            const Vec3 refAcross = (ref - ref.dot(h.axis) * h.axis).normalized();
            const Vec3 toHandle = (h.position - h.origin).normalized();
            if (std::string(s.name) == "grasp") {
                // The hand turns around the cup with the spin: the handle is where the hand is.
                QVERIFY2((h.position - x.t).norm() < 1e-6, qPrintable(QString::number((h.position - x.t).norm())));
            } else {
                QVERIFY2(refAcross.dot(toHandle) > 1 - 1e-9, qPrintable(QString("%1: %2").arg(s.name).arg(refAcross.dot(toHandle))));
            }
            ++checked;
        }
    }
    QCOMPARE(checked, 10);
}

void TestHandles::draggingAHandleSetsTheValueUnderTheCursor()
{
    for (const Skill& s : kSkills) {
        const SkillState st = stateOf(s, mObjects);
        const auto handles = constraintHandles(st, kWorld);
        for (size_t i = 0; i < handles.size(); ++i) {
            const ConstraintHandle& h = handles[i];
            const bool line = h.shape == ConstraintHandle::Shape::Line;
            // Inwards for a range's ends (so the edit stays a range), outwards for a single value.
            const double delta = (line ? 0.003 : 2 * M_PI / 180) * (h.end == ConstraintHandle::End::Max ? -1 : 1);
            const Vec3 target = line ? Vec3(h.position + h.axis * delta)
                                     : Vec3(h.origin + h.radius * (std::cos(h.value + delta) * h.zero +
                                                                    std::sin(h.value + delta) * h.axis.cross(h.zero)));
            const auto v = draggedValue(h, rayThrough(target));
            QVERIFY(v);
            QVERIFY2(std::abs(*v - (h.value + delta)) < 1e-9, qPrintable(QString("%1 handle %2: %3 for %4").arg(s.name).arg(i).arg(*v).arg(h.value + delta)));
            // A ray a little off the handle's line or circle still finds its nearest value.
            // (for a line: across both it and the ray, so the nearest point stays; for a circle: in its plane)
            const Vec3 aside = line ? Vec3(h.axis.cross(rayThrough(target).direction).normalized())
                                    : Vec3((target - h.origin).normalized());
            const auto off = draggedValue(h, rayThrough(target + 0.004 * aside));
            QVERIFY(off);
            QVERIFY(std::abs(*off - (h.value + delta)) < 1e-9);
            // The edit is a valid skill, and its handle has moved to the cursor.
            const Constraint edited = withHandleValue(st.constraints[h.constraint], h, *v);
            std::shared_ptr<const SkillState> next;
            try {
                next = withConstraint(st, h.constraint, edited);
            } catch (const std::exception& e) {
                QFAIL(qPrintable(QString("%1: %2").arg(s.name, e.what())));
            }
            const auto moved = constraintHandles(*next, kWorld);
            QCOMPARE(moved.size(), handles.size());
            if (line) QVERIFY2(std::abs((moved[i].position - target).dot(h.axis)) < 1e-6, s.name);
            else QVERIFY2(std::abs(moved[i].value - (h.value + delta)) < 1e-12, s.name);
        }
    }
}

void TestHandles::draggingTheStandOffOutMovesEveryGraspOut()
{
    const SkillState st = stateOf(kSkills[0], mObjects);
    const auto handles = constraintHandles(st, kWorld);
    const ConstraintHandle* standOff = nullptr;
    for (const auto& h : handles)
        if (st.constraints[h.constraint].constrained.geometry.type == "plane" &&
            st.constraints[h.constraint].fixed.geometry.type == "cylinder")
            standOff = &h;
    QVERIFY(standOff);
    const auto v = draggedValue(*standOff, rayThrough(standOff->position + 0.005 * standOff->axis));
    QVERIFY(v);
    QVERIFY(std::abs(*v - (standOff->value + 0.005)) < 1e-9);
    auto next = withConstraint(st, standOff->constraint, withHandleValue(st.constraints[standOff->constraint], *standOff, *v));
    // Every grasp's palm now stands 5 mm further from the cup's axis (the cup's y axis).
    const Geometry& palm = *mObjects.objectForBody("Hand")->geometry("palm");
    Rng a(4), b(4);
    for (int i = 0; i < 200; ++i) {
        auto palmToAxis = [&](const Pose& x) {
            const Vec3 p = x * palm.point, n = x.R * palm.direction;
            return std::abs(Vec3(p.x(), 0, p.z()).dot(Vec3(n.x(), 0, n.z()).normalized()));
        };
        const double before = palmToAxis(st.nullspace->sample(a)), after = palmToAxis(next->nullspace->sample(b));
        QVERIFY2(std::abs(after - before - 0.005) < 1e-9, qPrintable(QString::number(after - before)));
    }
}

void TestHandles::anEndDraggedPastTheOtherStopsThere()
{
    const SkillState st = stateOf(kSkills[0], mObjects);
    for (const auto& h : constraintHandles(st, kWorld)) {
        const Constraint& c = st.constraints[h.constraint];
        if (h.end == ConstraintHandle::End::Min) {
            const Constraint e = withHandleValue(c, h, c.max + 1);
            QCOMPARE(e.min, c.max);
            QCOMPARE(e.max, c.max);
        }
    }
    // A distance from an axis is never negative: dragged through the axis it stops at 0.
    ConstraintHandle radial;
    radial.shape = ConstraintHandle::Shape::Line;
    radial.origin = Vec3::Zero();
    radial.axis = Vec3::UnitX();
    radial.nonNegative = true;
    const auto v = draggedValue(radial, rayThrough(Vec3(-0.05, 0, 0)));
    QVERIFY(v);
    QCOMPARE(*v, 0.0);
    // A ray along the line gives no value.
    QVERIFY(!draggedValue(radial, Ray{Vec3(1, 0, 0), Vec3(-1, 0, 0)}));
}

NSS_GUI_TEST_MAIN(TestHandles)
#include "test_handles.moc"
