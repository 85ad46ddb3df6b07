#pragma once
// Between Python and the core: pose rows (x, y, z, qx, qy, qz, qw) as NumPy arrays, JSON documents as
// Python objects, and our errors as the module's exceptions.
#include "nullspace_studio/io/json_util.h"
#include "nullspace_studio/pose.h"

#include <pybind11/numpy.h>

#include <filesystem>
#include <functional>
#include <pybind11/pybind11.h>

#include <vector>

namespace nss::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (n, 7) array (or one row of 7) as poses; ValueError naming the row for a wrong shape, a value that is
// not finite or a quaternion of zero length.
std::vector<Pose> posesFromArray(const Array& rows);
Pose poseFromSequence(const py::object& row, const char* what);
Array posesToArray(const std::vector<Pose>& poses);
// One pose as a row x, y, z, qx, qy, qz, qw (qw >= 0, as the commands write it).
void writePose(const Pose& p, double* row);

py::object jsonToPython(const Json& j);
Json pythonToJson(const py::handle& o);

// For a long call with the GIL released: true while it should go on. At most every 10 ms it takes the GIL
// and lets Python handle its signals; after Ctrl+C (a KeyboardInterrupt pending) it says stop, the call
// throws Cancelled, and raisePending() turns that into the KeyboardInterrupt once the GIL is back.
std::function<bool()> untilInterrupted();
[[noreturn]] void raisePending();

// FileNotFoundError (an OSError, as Python users expect) naming the path when there is no such file.
void requireFile(const std::filesystem::path& path);

// InputError (a file's FILE:LINE message) and JobError (the job cannot be done) as Python exceptions.
void registerExceptions(py::module_& m);

} // namespace nss::python
