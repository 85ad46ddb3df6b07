// The only file that includes assimp.
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/mesh.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <cctype>
#include <map>
#include <cmath>
#include <stdexcept>

namespace nss {

Vec3 Mesh::normal(size_t t) const
{
    const auto& f = triangles[t];
    Vec3 n = (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
    double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double Mesh::area(size_t t) const
{
    const auto& f = triangles[t];
    return 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
}

void Mesh::append(const Mesh& o, const Pose& where)
{
    const uint32_t base = uint32_t(vertices.size());
    for (const auto& v : o.vertices) vertices.push_back(where * v);
    for (const auto& t : o.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

double meshUnitScale(const std::string& u)
{
    std::string s;
    for (char c : u) s += char(std::tolower(static_cast<unsigned char>(c)));
    if (s == "m" || s == "meters" || s == "metres") return 1.0;
    if (s == "cm" || s == "centimeters" || s == "centimetres") return 0.01;
    if (s == "mm" || s == "millimeters" || s == "millimetres") return 0.001;
    if (s == "in" || s == "inches") return 0.0254;
    throw std::invalid_argument("unknown mesh units '" + u + "' (m, cm, mm or in)");
}

namespace {

// Reads a mesh file with every node transform applied. Collada's <unit> scales to metres, its <up_axis>
// is not applied: ROS tools (rviz, MoveIt, FCL users) draw a Y_UP file as written, and robot packages are
// made for them (the iCub's Y_UP hands fit their links only so).
const aiScene* importMesh(Assimp::Importer& importer, const std::string& path)
{
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                       aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        std::string why = importer.GetErrorString();
        throw InputError(path, 0, "cannot read the mesh: " + (why.empty() ? std::string("unknown format") : why));
    }
    return scene;
}

void appendMesh(const std::string& path, const aiMesh* am, const MeshUnits& units, Mesh& mesh)
{
    const Mat3 R = units.zUp ? rotAxis(Vec3::UnitX(), -M_PI / 2) : Mat3::Identity();  // z up -> y up
    const uint32_t base = uint32_t(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
        Vec3 p(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
        if (!p.allFinite()) throw InputError(path, 0, "mesh '" + std::string(am->mName.C_Str()) + "' has a non-finite vertex");
        mesh.vertices.push_back(R * (units.scale * p));
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
        const aiFace& face = am->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        mesh.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
}

} // namespace

Mesh loadMesh(const std::string& path, const MeshUnits& units)
{
    Assimp::Importer importer;
    const aiScene* scene = importMesh(importer, path);
    Mesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) appendMesh(path, scene->mMeshes[m], units, mesh);
    if (mesh.triangles.empty()) throw InputError(path, 0, "the mesh file holds no triangles");
    return mesh;
}

ColouredMesh loadColouredMesh(const std::string& path, const MeshUnits& units)
{
    Assimp::Importer importer;
    const aiScene* scene = importMesh(importer, path);
    ColouredMesh out;
    std::map<unsigned, size_t> partOfMaterial;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* am = scene->mMeshes[m];
        auto [it, fresh] = partOfMaterial.emplace(am->mMaterialIndex, out.parts.size());
        if (fresh) {
            ColouredMesh::Part part;
            aiColor4D c;
            if (am->mMaterialIndex < scene->mNumMaterials &&
                scene->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
                float opacity = 1;
                scene->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_OPACITY, opacity);
                part.colour = std::array<float, 4>{c.r, c.g, c.b, std::min(c.a, opacity)};
            }
            out.parts.push_back(std::move(part));
        }
        appendMesh(path, am, units, out.parts[it->second].mesh);
    }
    size_t triangles = 0;
    for (const auto& p : out.parts) triangles += p.mesh.triangles.size();
    if (triangles == 0) throw InputError(path, 0, "the mesh file holds no triangles");
    return out;
}

void saveMesh(const std::string& path, const Mesh& mesh, const std::string& format)
{
    aiScene scene;
    scene.mRootNode = new aiNode();
    scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
    scene.mNumMaterials = 1;
    auto* am = new aiMesh();
    scene.mMeshes = new aiMesh*[1]{am};
    scene.mNumMeshes = 1;
    scene.mRootNode->mMeshes = new unsigned[1]{0};
    scene.mRootNode->mNumMeshes = 1;
    am->mMaterialIndex = 0;
    am->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    am->mNumVertices = unsigned(mesh.vertices.size());
    am->mVertices = new aiVector3D[am->mNumVertices];
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        am->mVertices[i] = aiVector3D(float(mesh.vertices[i].x()), float(mesh.vertices[i].y()), float(mesh.vertices[i].z()));
    am->mNumFaces = unsigned(mesh.triangles.size());
    am->mFaces = new aiFace[am->mNumFaces];
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
        am->mFaces[i].mNumIndices = 3;
        am->mFaces[i].mIndices = new unsigned[3]{mesh.triangles[i][0], mesh.triangles[i][1], mesh.triangles[i][2]};
    }
    Assimp::Exporter exporter;
    const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
    if (!blob) throw InputError(path, 0, "cannot export the mesh as '" + format + "': " + exporter.GetErrorString());
    writeFileAtomically(path, std::string(static_cast<const char*>(blob->data), blob->size));
}

} // namespace nss
