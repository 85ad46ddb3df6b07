#pragma once
// Small OpenSceneGraph builders for what the 3D view draws: frames, lines, points, meshes, surfaces.
// CPU-only (no GL calls): safe to use outside the GL callbacks.
#include "nullspace_studio/io/mesh.h"
#include "nullspace_studio/pose.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>

#include <vector>

namespace nss::gui::shapes {

osg::Matrixd toOsg(const Pose& p);
osg::Vec3 toOsg(const Vec3& v);

// Three coloured axes (x red, y green, z blue) of the given length.
osg::ref_ptr<osg::Geometry> axes(double length, float width = 2.f);
// Lines: mode GL_LINE_STRIP, GL_LINE_LOOP or GL_LINES.
osg::ref_ptr<osg::Geometry> lines(const std::vector<Vec3>& points, const osg::Vec4& colour, float width, GLenum mode);
// Points, one colour each (or one colour for all when colours has one entry).
osg::ref_ptr<osg::Geometry> points(const std::vector<Vec3>& points, const std::vector<osg::Vec4>& colours, float size);
// A lit triangle mesh in one colour; translucent when alpha < 1.
osg::ref_ptr<osg::Geometry> mesh(const Mesh& mesh, const osg::Vec4& colour);
// A lit solid primitive (box, cylinder, sphere) in one colour.
osg::ref_ptr<osg::Drawable> solid(osg::Shape* shape, const osg::Vec4& colour);
// A translucent surface over a rows x cols grid of points (row-major), drawn from both sides.
osg::ref_ptr<osg::Geometry> surface(const std::vector<Vec3>& grid, int rows, int cols, const osg::Vec4& colour);
// The same with a colour per grid point (the reach map).
osg::ref_ptr<osg::Geometry> surface(const std::vector<Vec3>& grid, int rows, int cols, const std::vector<osg::Vec4>& colours);
// A simple two-finger gripper in the tool frame (as the demonstrator's hand is described: the palm
// facing z, the fingers reaching 9 cm along z, 9 cm apart along x, closing on the grasp axis along y).
osg::ref_ptr<osg::Geometry> gripperOutline(const osg::Vec4& colour, float width = 3.f);
// A text label that faces the camera, in screen-size pixels.
osg::ref_ptr<osg::Drawable> label(const std::string& text, const osg::Vec4& colour);
// The floor: a square grid in Motive's XZ plane (Y up).
osg::ref_ptr<osg::Geode> floorGrid(double halfSize, double step);

// Blending for what is drawn with alpha < 1.
void translucent(osg::StateSet* s);

// Residual colour: green at 0, yellow at half the threshold, red at the threshold and above.
osg::Vec4 residualColour(double share);

} // namespace nss::gui::shapes
