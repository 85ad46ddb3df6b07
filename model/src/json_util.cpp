#include "nss/json_util.h"

#include <cmath>

namespace nss {

Json vectorJson(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json quaternionJson(const Mat3& R)
{
    Quat q(R);
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    return Json::array({q.x(), q.y(), q.z(), q.w()});
}

static const Json& field(const Json& j, const char* key)
{
    if (!j.is_object() || !j.contains(key)) throw JsonFieldError(std::string("missing field '") + key + "'");
    return j.at(key);
}

double numberField(const Json& j, const char* key)
{
    const Json& v = field(j, key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw JsonFieldError(std::string("field '") + key + "' must be a finite number");
    return v.get<double>();
}

static void numbers(const Json& v, const char* key, size_t n, double* out)
{
    if (!v.is_array() || v.size() != n)
        throw JsonFieldError(std::string("field '") + key + "' must be an array of " + std::to_string(n) + " numbers");
    for (size_t i = 0; i < n; ++i) {
        if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
            throw JsonFieldError(std::string("field '") + key + "' must hold finite numbers");
        out[i] = v[i].get<double>();
    }
}

Vec3 vec3Value(const Json& v, const char* what)
{
    Vec3 r;
    numbers(v, what, 3, r.data());
    return r;
}

Vec3 vec3Field(const Json& j, const char* key) { return vec3Value(field(j, key), key); }

Vec3 unitField(const Json& j, const char* key)
{
    Vec3 r = vec3Field(j, key);
    if (r.norm() < 1e-9) throw JsonFieldError(std::string("field '") + key + "' must be a non-zero direction");
    return r.normalized();
}

Mat3 rotationField(const Json& j, const char* key) { return rotationValue(field(j, key), key); }

Mat3 rotationValue(const Json& v, const char* key)
{
    double q[4];
    numbers(v, key, 4, q);
    Quat quat(q[3], q[0], q[1], q[2]);
    if (std::abs(quat.norm() - 1.0) > 1e-3)
        throw JsonFieldError(std::string("field '") + key + "' must be a unit quaternion [qx, qy, qz, qw]");
    return quat.normalized().toRotationMatrix();
}

} // namespace nss
