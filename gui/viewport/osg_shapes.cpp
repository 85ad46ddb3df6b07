#include "viewport/osg_shapes.h"

#include <osg/BlendFunc>
#include <osg/LineWidth>
#include <osg/Point>
#include <osg/PolygonMode>
#include <osg/ShapeDrawable>
#include <osg/LightModel>
#include <osgText/Text>

#include <algorithm>

namespace nss::gui::shapes {

osg::Matrixd toOsg(const Pose& p)
{
    // Eigen is column-major with column vectors; OSG uses row vectors (v * M): M = [R^T 0; t 1].
    osg::Matrixd m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(c, r) = p.R(r, c);
    m(0, 3) = m(1, 3) = m(2, 3) = 0;
    m(3, 0) = p.t.x();
    m(3, 1) = p.t.y();
    m(3, 2) = p.t.z();
    m(3, 3) = 1;
    return m;
}

osg::Vec3 toOsg(const Vec3& v) { return osg::Vec3(float(v.x()), float(v.y()), float(v.z())); }

namespace {

void unlit(osg::StateSet* s)
{
    s->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
}

} // namespace

void translucent(osg::StateSet* s)
{
    s->setMode(GL_BLEND, osg::StateAttribute::ON);
    s->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    s->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
}

osg::ref_ptr<osg::Geometry> axes(double length, float width)
{
    std::vector<Vec3> p;
    auto g = lines({}, {1, 1, 1, 1}, width, GL_LINES);
    auto* v = new osg::Vec3Array;
    auto* c = new osg::Vec4Array;
    const osg::Vec4 col[3] = {{0.9f, 0.2f, 0.2f, 1}, {0.2f, 0.8f, 0.2f, 1}, {0.25f, 0.45f, 1.0f, 1}};
    for (int k = 0; k < 3; ++k) {
        osg::Vec3 e;
        e[k] = float(length);
        v->push_back({0, 0, 0});
        v->push_back(e);
        c->push_back(col[k]);
        c->push_back(col[k]);
    }
    g->setVertexArray(v);
    g->setColorArray(c, osg::Array::BIND_PER_VERTEX);
    g->removePrimitiveSet(0, g->getNumPrimitiveSets());
    g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 6));
    return g;
}

osg::ref_ptr<osg::Geometry> lines(const std::vector<Vec3>& pts, const osg::Vec4& colour, float width, GLenum mode)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    auto* v = new osg::Vec3Array;
    for (const auto& p : pts) v->push_back(toOsg(p));
    auto* c = new osg::Vec4Array;
    c->push_back(colour);
    g->setVertexArray(v);
    g->setColorArray(c, osg::Array::BIND_OVERALL);
    g->addPrimitiveSet(new osg::DrawArrays(mode, 0, GLsizei(pts.size())));
    auto* s = g->getOrCreateStateSet();
    s->setAttributeAndModes(new osg::LineWidth(width));
    unlit(s);
    if (colour.a() < 1) translucent(s);
    return g;
}

osg::ref_ptr<osg::Geometry> points(const std::vector<Vec3>& pts, const std::vector<osg::Vec4>& colours, float size)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    auto* v = new osg::Vec3Array;
    for (const auto& p : pts) v->push_back(toOsg(p));
    auto* c = new osg::Vec4Array;
    for (const auto& col : colours) c->push_back(col);
    g->setVertexArray(v);
    g->setColorArray(c, colours.size() == 1 ? osg::Array::BIND_OVERALL : osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, GLsizei(pts.size())));
    auto* s = g->getOrCreateStateSet();
    s->setAttributeAndModes(new osg::Point(size));
    unlit(s);
    if (std::any_of(colours.begin(), colours.end(), [](const osg::Vec4& c) { return c.a() < 1; })) translucent(s);
    return g;
}

osg::ref_ptr<osg::Geometry> mesh(const Mesh& m, const osg::Vec4& colour)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    // Flat shading: each triangle gets its own vertices and normal, so CAD edges stay crisp.
    auto* v = new osg::Vec3Array;
    auto* n = new osg::Vec3Array;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const osg::Vec3 normal = toOsg(m.normal(t));
        for (uint32_t i : m.triangles[t]) {
            v->push_back(toOsg(m.vertices[i]));
            n->push_back(normal);
        }
    }
    auto* c = new osg::Vec4Array;
    c->push_back(colour);
    g->setVertexArray(v);
    g->setNormalArray(n, osg::Array::BIND_PER_VERTEX);
    g->setColorArray(c, osg::Array::BIND_OVERALL);
    g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, GLsizei(v->size())));
    if (colour.a() < 1) translucent(g->getOrCreateStateSet());
    return g;
}

osg::ref_ptr<osg::Drawable> solid(osg::Shape* shape, const osg::Vec4& colour)
{
    osg::ref_ptr<osg::ShapeDrawable> d = new osg::ShapeDrawable(shape);
    d->setColor(colour);
    if (colour.a() < 1) translucent(d->getOrCreateStateSet());
    return d;
}

osg::ref_ptr<osg::Geometry> surface(const std::vector<Vec3>& grid, int rows, int cols, const std::vector<osg::Vec4>& colours)
{
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    auto* v = new osg::Vec3Array;
    for (const auto& p : grid) v->push_back(toOsg(p));
    auto* idx = new osg::DrawElementsUInt(GL_TRIANGLES);
    for (int r = 0; r + 1 < rows; ++r)
        for (int c = 0; c + 1 < cols; ++c) {
            const unsigned a = unsigned(r * cols + c), b = a + 1, d = a + unsigned(cols), e = d + 1;
            for (unsigned k : {a, b, e, a, e, d}) idx->push_back(k);
        }
    auto* col = new osg::Vec4Array;
    for (const auto& c : colours) col->push_back(c);
    g->setVertexArray(v);
    g->setColorArray(col, colours.size() == 1 ? osg::Array::BIND_OVERALL : osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(idx);
    auto* s = g->getOrCreateStateSet();
    unlit(s);
    translucent(s);
    s->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
    return g;
}

osg::ref_ptr<osg::Geometry> surface(const std::vector<Vec3>& grid, int rows, int cols, const osg::Vec4& colour)
{
    return surface(grid, rows, cols, std::vector<osg::Vec4>{colour});
}

osg::ref_ptr<osg::Geometry> gripperOutline(const osg::Vec4& colour, float width)
{
    const double half = 0.045, reach = 0.09, stem = 0.04;
    return lines({{0, 0, -stem}, {0, 0, 0},                      // the wrist
                  {-half, 0, 0}, {half, 0, 0},                    // the palm
                  {-half, 0, 0}, {-half, 0, reach},               // one finger
                  {half, 0, 0}, {half, 0, reach},                 // the other
                  {-half, 0, reach}, {-half + 0.012, 0, reach},   // finger pads, turned in
                  {half, 0, reach}, {half - 0.012, 0, reach}},
                 colour, width, GL_LINES);
}

osg::ref_ptr<osg::Drawable> label(const std::string& text, const osg::Vec4& colour)
{
    osg::ref_ptr<osgText::Text> t = new osgText::Text;
    t->setText(text, osgText::String::ENCODING_UTF8);
    t->setCharacterSizeMode(osgText::Text::SCREEN_COORDS);
    t->setCharacterSize(14);
    t->setAxisAlignment(osgText::Text::SCREEN);
    t->setColor(colour);
    t->setPosition({0.01f, 0.01f, 0});
    // Drawn over everything, outlined: a label behind a surface still reads (issue 15).
    t->setBackdropType(osgText::Text::OUTLINE);
    t->setBackdropColor({0.05f, 0.05f, 0.08f, 0.9f});
    osg::StateSet* ss = t->getOrCreateStateSet();
    unlit(ss);
    ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
    ss->setRenderBinDetails(1000, "RenderBin");
    return t;
}

osg::ref_ptr<osg::Geode> floorGrid(double half, double step)
{
    std::vector<Vec3> p;
    for (double x = -half; x <= half + 1e-9; x += step) {
        p.push_back({x, 0, -half});
        p.push_back({x, 0, half});
        p.push_back({-half, 0, x});
        p.push_back({half, 0, x});
    }
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    g->addDrawable(lines(p, {0.55f, 0.58f, 0.62f, 0.45f}, 1.f, GL_LINES));
    g->setName("floor");
    return g;
}

osg::Vec4 residualColour(double share)
{
    const float s = float(std::clamp(share, 0.0, 1.0));
    return s < 0.5f ? osg::Vec4(2 * s, 0.8f, 0.15f, 1) : osg::Vec4(1, 0.8f * (2 - 2 * s), 0.15f, 1);
}

} // namespace nss::gui::shapes
