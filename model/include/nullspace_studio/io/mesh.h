#pragma once
// Triangle meshes of objects (CAD or scanned), in metres in their body frame; loaded and saved via assimp.
#include "nullspace_studio/pose.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nss {

struct Mesh
{
    std::vector<Vec3> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;

    // Area-weighted unit normal and area of a triangle.
    Vec3 normal(size_t t) const;
    double area(size_t t) const;
    void append(const Mesh& other, const Pose& where = {});
};

// How a mesh file's numbers become metres in the body frame: a unit scale, and Z-up files turned Y-up.
struct MeshUnits
{
    double scale = 1.0;
    bool zUp = false;
};

// "m", "cm", "mm" (also "meters", "millimeters"...) to a scale; throws std::invalid_argument.
double meshUnitScale(const std::string& units);

// Loads every mesh of the file (STL, OBJ, PLY, Collada, glTF, ... what assimp reads), node transforms
// applied; a Collada file's <unit> scales it to metres, its <up_axis> is not applied (as ROS tools do).
// Throws InputError("FILE", 0, why) when the file cannot be read or holds no triangles.
Mesh loadMesh(const std::string& path, const MeshUnits& units = {});

// The same, split by material, with each material's diffuse colour (for drawing).
struct ColouredMesh
{
    struct Part
    {
        Mesh mesh;
        std::optional<std::array<float, 4>> colour;  // rgba, where the file gives one
    };
    std::vector<Part> parts;
};
ColouredMesh loadColouredMesh(const std::string& path, const MeshUnits& units = {});

// Writes the mesh atomically; format: an assimp exporter id ("stlb", "stl", "objnomtl", "ply", "collada",
// "glb2"...). Throws InputError on failure.
void saveMesh(const std::string& path, const Mesh& mesh, const std::string& format);

} // namespace nss
