#include "conversions.h"

#include "nullspace_studio/error.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

namespace nss::python {

std::vector<Pose> posesFromArray(const Array& rows)
{
    const bool single = rows.ndim() == 1;
    if (!(single ? rows.shape(0) == 7 : rows.ndim() == 2 && rows.shape(1) == 7))
        throw py::value_error("poses must be an array of shape (n, 7): rows x, y, z, qx, qy, qz, qw");
    const py::ssize_t n = single ? 1 : rows.shape(0);
    const double* d = rows.data();
    std::vector<Pose> poses;
    poses.reserve(size_t(n));
    for (py::ssize_t i = 0; i < n; ++i) {
        const double* r = d + 7 * i;
        for (int k = 0; k < 7; ++k)
            if (!std::isfinite(r[k])) throw py::value_error("poses row " + std::to_string(i) + ": a value is not finite");
        const Quat q(r[6], r[3], r[4], r[5]);
        if (q.norm() < 1e-9) throw py::value_error("poses row " + std::to_string(i) + ": the quaternion has no length");
        poses.push_back(Pose::fromQuat(q.normalized(), Vec3(r[0], r[1], r[2])));
    }
    return poses;
}

Pose poseFromSequence(const py::object& row, const char* what)
{
    const Array a = Array::ensure(row);
    if (!a || a.ndim() != 1 || a.shape(0) != 7)
        throw py::value_error(std::string(what) + " must be 7 numbers: x, y, z, qx, qy, qz, qw");
    return posesFromArray(a).front();
}

Array posesToArray(const std::vector<Pose>& poses)
{
    Array out({py::ssize_t(poses.size()), py::ssize_t(7)});
    double* d = out.mutable_data();
    for (size_t i = 0; i < poses.size(); ++i) writePose(poses[i], d + 7 * i);
    return out;
}

void writePose(const Pose& p, double* row)
{
    Quat q = p.quat();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // the same rotation, written with qw >= 0 as the commands do
    const double r[7] = {p.t.x(), p.t.y(), p.t.z(), q.x(), q.y(), q.z(), q.w()};
    std::copy(r, r + 7, row);
}

py::object jsonToPython(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

Json pythonToJson(const py::handle& o)
{
    const std::string text = py::module_::import("json").attr("dumps")(o).cast<std::string>();
    return Json::parse(text);
}

std::function<bool()> untilInterrupted()
{
    auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    return [last] {
        const auto now = std::chrono::steady_clock::now();
        if (now - *last < std::chrono::milliseconds(10)) return true;
        *last = now;
        py::gil_scoped_acquire with;
        return PyErr_CheckSignals() == 0;
    };
}

void raisePending()
{
    if (PyErr_Occurred()) throw py::error_already_set();
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
}

void requireFile(const std::filesystem::path& path)
{
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) return;
    const std::string name = path.string();
    PyErr_SetObject(PyExc_FileNotFoundError, py::make_tuple(2, std::filesystem::exists(path, ec) ? "not a file" : "No such file or directory", name).ptr());
    throw py::error_already_set();
}

void registerExceptions(py::module_& m)
{
    static py::exception<InputError> input(m, "InputError", PyExc_ValueError);
    static py::exception<JobError> job(m, "JobError", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            PyErr_SetString(input.ptr(), e.message().c_str());
        } catch (const JobError& e) {
            PyErr_SetString(job.ptr(), e.what());
        }
    });
}

} // namespace nss::python
