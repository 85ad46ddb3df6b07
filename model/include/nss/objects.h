#pragma once
// Object libraries (OBJECTS.json): objects bound to tracked bodies, with named geometries in the body frame.
#include "nss/pose.h"

#include <string>
#include <vector>

namespace nss {

// A geometry riding on a tracked body: point, line, plane, circle, cylinder or sphere.
struct Geometry
{
    std::string name, type;
    Vec3 point = Vec3::Zero();
    Vec3 direction = Vec3::UnitZ();  // line direction, plane/circle normal, cylinder axis
    double radius = 0, height = 0;
    // The geometry as a frame on its body: origin at its point, z along its direction.
    Pose frame() const;
};

struct ObjectDef
{
    std::string name, body, mesh;
    std::vector<Geometry> geometries;
    const Geometry* geometry(const std::string& n) const;
};

struct ObjectLibrary
{
    std::string file;
    std::vector<ObjectDef> objects;
    const ObjectDef* objectForBody(const std::string& body) const;
};

// Reads OBJECTS.json; throws InputError naming the file (and the line for syntax errors).
ObjectLibrary readObjectLibrary(const std::string& path);

} // namespace nss
