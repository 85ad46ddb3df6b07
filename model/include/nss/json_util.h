#pragma once
// Small helpers to read and write our types in JSON, with errors naming the field.
#include "nss/pose.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace nss {

using Json = nlohmann::json;

// A semantic error in a JSON document: names the field path (e.g. "nullspace.parameters.axis").
class JsonFieldError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

Json vectorJson(const Vec3& v);
Json quaternionJson(const Mat3& R);  // as a quaternion [qx, qy, qz, qw]
Vec3 vec3Field(const Json& j, const char* key);
Vec3 unitField(const Json& j, const char* key);
Mat3 rotationField(const Json& j, const char* key);
double numberField(const Json& j, const char* key);
// The same for a value itself ([x, y, z], [qx, qy, qz, qw]), `what` naming it in errors.
Vec3 vec3Value(const Json& v, const char* what);
Mat3 rotationValue(const Json& v, const char* what);

} // namespace nss
