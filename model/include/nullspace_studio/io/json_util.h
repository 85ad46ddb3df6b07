#pragma once
// Small helpers to read and write our types in JSON, with errors naming the field.
#include "nullspace_studio/pose.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace nss {

using Json = nlohmann::json;

// A semantic error in a JSON document: names the field path (e.g. "nullspace.parameters.axis").
class JsonFieldError : public std::runtime_error
{
public:
    explicit JsonFieldError(const std::string& what, std::string field = {})
        : std::runtime_error(what), mField(std::move(field)) {}
    // The member of the object being read that is wrong ("" when the object itself is).
    const std::string& field() const { return mField; }

private:
    std::string mField;
};

// A step of a path into a JSON document: a member name or an array index.
struct JsonStep
{
    std::string key;
    long index = -1;  // >= 0: an array element
    JsonStep(std::string k) : key(std::move(k)) {}
    JsonStep(const char* k) : key(k) {}
    JsonStep(size_t i) : index(long(i)) {}
};

// The line (1-based) where the value at `path` starts in JSON text, or where its deepest existing
// ancestor starts when part of the path is missing; 0 when the text is not JSON. For FILE:LINE
// errors about values that parse but are wrong.
long jsonLine(const std::string& text, const std::vector<JsonStep>& path);
// The same for a file (read again: errors are rare, documents small).
long jsonFileLine(const std::string& file, const std::vector<JsonStep>& path);

// The text of a document as we write it (indent 2, newline at the end). Strings that are not valid
// UTF-8 (a file name in another encoding) are written with U+FFFD in place of the bad bytes.
std::string jsonText(const Json& j);
bool validUtf8(const std::string& s);

Json vectorJson(const Vec3& v);
Json quaternionJson(const Mat3& R);  // as a quaternion [qx, qy, qz, qw]
Vec3 vec3Field(const Json& j, const char* key);
Vec3 unitField(const Json& j, const char* key);
Mat3 rotationField(const Json& j, const char* key);
double numberField(const Json& j, const char* key);
// A pose as the task, scene and project files write it: [x, y, z, qx, qy, qz, qw] (a unit quaternion).
Json poseArray(const Pose& p);
Pose poseValue(const Json& v, const char* what);
// The same for a value itself ([x, y, z], [qx, qy, qz, qw]), `what` naming it in errors.
Vec3 vec3Value(const Json& v, const char* what);
Mat3 rotationValue(const Json& v, const char* what);

} // namespace nss
