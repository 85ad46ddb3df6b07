#include "nullspace_studio/io/json_util.h"

#include <fstream>
#include <sstream>

#include <cmath>

namespace nss {

Json vectorJson(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

std::string jsonText(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

bool validUtf8(const std::string& s)
{
    try {
        (void)Json(s).dump();
        return true;
    } catch (const Json::type_error&) {
        return false;
    }
}

Json quaternionJson(const Mat3& R)
{
    Quat q(R);
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    return Json::array({q.x(), q.y(), q.z(), q.w()});
}

static const Json& field(const Json& j, const char* key)
{
    if (!j.is_object() || !j.contains(key)) throw JsonFieldError(std::string("missing field '") + key + "'", key);
    return j.at(key);
}

double numberField(const Json& j, const char* key)
{
    const Json& v = field(j, key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw JsonFieldError(std::string("field '") + key + "' must be a finite number", key);
    return v.get<double>();
}

static void numbers(const Json& v, const char* key, size_t n, double* out)
{
    if (!v.is_array() || v.size() != n)
        throw JsonFieldError(std::string("field '") + key + "' must be an array of " + std::to_string(n) + " numbers", key);
    for (size_t i = 0; i < n; ++i) {
        if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
            throw JsonFieldError(std::string("field '") + key + "' must hold finite numbers", key);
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

Json poseArray(const Pose& p)
{
    const Json q = quaternionJson(p.R);
    return Json::array({p.t.x(), p.t.y(), p.t.z(), q[0], q[1], q[2], q[3]});
}

Pose poseValue(const Json& v, const char* what)
{
    if (!v.is_array() || v.size() != 7)
        throw JsonFieldError(std::string("'") + what + "' must be [x, y, z, qx, qy, qz, qw]", what);
    double x[7];
    numbers(v, what, 7, x);
    const Quat q(x[6], x[3], x[4], x[5]);
    if (std::abs(q.norm() - 1) > 1e-3) throw JsonFieldError(std::string("'") + what + "': the quaternion is not of unit length", what);
    return Pose::fromQuat(q.normalized(), Vec3(x[0], x[1], x[2]));
}

Vec3 unitField(const Json& j, const char* key)
{
    Vec3 r = vec3Field(j, key);
    if (r.norm() < 1e-9) throw JsonFieldError(std::string("field '") + key + "' must be a non-zero direction", key);
    return r.normalized();
}

Mat3 rotationField(const Json& j, const char* key) { return rotationValue(field(j, key), key); }

Mat3 rotationValue(const Json& v, const char* key)
{
    double q[4];
    numbers(v, key, 4, q);
    Quat quat(q[3], q[0], q[1], q[2]);
    if (std::abs(quat.norm() - 1.0) > 1e-3)
        throw JsonFieldError(std::string("field '") + key + "' must be a unit quaternion [qx, qy, qz, qw]", key);
    return quat.normalized().toRotationMatrix();
}

namespace {

// A minimal scanner over JSON text that knows lines: enough to find where a value starts.
struct LineScanner
{
    const std::string& t;
    size_t i = 0;
    long line = 1;
    bool ok = true;

    void space()
    {
        while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) {
            if (t[i] == '\n') ++line;
            ++i;
        }
    }
    std::string string()
    {
        std::string out;
        if (i >= t.size() || t[i] != '"') return ok = false, out;
        for (++i; i < t.size() && t[i] != '"'; ++i) {
            if (t[i] == '\\' && i + 1 < t.size()) ++i;
            if (t[i] == '\n') ++line;
            out += t[i];
        }
        ++i;
        return out;
    }
    void skip()  // one value
    {
        space();
        if (i >= t.size()) return void(ok = false);
        const char c = t[i];
        if (c == '"') return void(string());
        if (c == '{' || c == '[') {
            const char close = c == '{' ? '}' : ']';
            ++i;
            space();
            if (i < t.size() && t[i] == close) return void(++i);
            while (ok && i < t.size()) {
                if (c == '{') {
                    space();
                    string();
                    space();
                    if (i < t.size() && t[i] == ':') ++i;
                }
                skip();
                space();
                if (i < t.size() && t[i] == ',') { ++i; continue; }
                if (i < t.size() && t[i] == close) return void(++i);
                return void(ok = false);
            }
            return;
        }
        while (i < t.size() && t[i] != ',' && t[i] != '}' && t[i] != ']' && t[i] != '\n' && t[i] != ' ') ++i;
    }
    // The line of the value at path[depth...], starting at the current value.
    long find(const std::vector<JsonStep>& path, size_t depth)
    {
        space();
        const long here = line;
        if (depth == path.size() || i >= t.size()) return here;
        const JsonStep& step = path[depth];
        if (t[i] == '{' && step.index < 0) {
            ++i;
            while (ok) {
                space();
                if (i >= t.size() || t[i] == '}') return here;
                const std::string key = string();
                space();
                if (i < t.size() && t[i] == ':') ++i;
                if (key == step.key) return find(path, depth + 1);
                skip();
                space();
                if (i < t.size() && t[i] == ',') ++i;
                else return here;
            }
            return here;
        }
        if (t[i] == '[' && step.index >= 0) {
            ++i;
            for (long k = 0; ok; ++k) {
                space();
                if (i >= t.size() || t[i] == ']') return here;
                if (k == step.index) return find(path, depth + 1);
                skip();
                space();
                if (i < t.size() && t[i] == ',') ++i;
                else return here;
            }
        }
        return here;
    }
};

} // namespace

long jsonLine(const std::string& text, const std::vector<JsonStep>& path)
{
    LineScanner s{text};
    const long line = s.find(path, 0);
    return s.ok ? line : 0;
}

long jsonFileLine(const std::string& file, const std::vector<JsonStep>& path)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) return 0;
    std::stringstream ss;
    ss << in.rdbuf();
    return jsonLine(ss.str(), path);
}

} // namespace nss
