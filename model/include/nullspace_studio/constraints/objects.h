#pragma once
// Object libraries (OBJECTS.json): objects bound to tracked bodies, with named geometries in the body frame.
#include "nullspace_studio/pose.h"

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
    std::string name, body, mesh;       // mesh: a path relative to the library file ("" if none)
    std::string meshUnits = "m";        // the mesh file's length unit: m, cm, mm or in
    bool meshZUp = false;               // the mesh file is Z-up (turned Y-up on loading)
    std::vector<Geometry> geometries;
    // A rigid body built from markers of the take (three or more), whose frame the marker positions
    // fix (in the body frame; empty: taken from the first frame where all are seen).
    std::vector<std::string> markers;
    std::vector<Vec3> markerPositions;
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
// The path of an object's mesh (resolved against the library's folder); "" if it has none.
std::string meshPath(const ObjectLibrary& lib, const ObjectDef& object);

} // namespace nss
