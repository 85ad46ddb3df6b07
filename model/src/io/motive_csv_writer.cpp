// Motive CSV writer (1.23 layout), used by the demo generator and to export edited takes.
#include "nullspace_studio/io/atomic_file.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/motive_csv.h"

#include <charconv>

namespace nss {
namespace {

void appendFixed(std::string& out, double v, int decimals = 6)
{
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    out.append(buf, r.ptr);
}

std::string quoted(const std::string& s) { return '"' + s + '"'; }

} // namespace

void writeMotiveCsv(const std::string& path, const Recording& rec, const MotiveWriteOptions& o)
{
    double toUnits = o.lengthUnits == "Millimeters" ? 1000.0 : o.lengthUnits == "Centimeters" ? 100.0 : 1.0;
    if (o.lengthUnits != "Meters" && toUnits == 1.0) throw InputError(path, 0, "unknown length units " + o.lengthUnits);
    const size_t nf = rec.frameCount();
    std::string out;
    out.reserve(256 + nf * (16 + rec.bodies.size() * 80 + rec.markers.size() * 30));
    std::string rate;
    appendFixed(rate, rec.frameRate);
    out += "Format Version,1.23,Take Name," + o.takeName + ",Take Notes,,Capture Frame Rate," + rate +
           ",Export Frame Rate," + rate + ",Capture Start Time,2026-01-01 10.00.00.000 AM,Total Frames in Take," +
           std::to_string(nf) + ",Total Exported Frames," + std::to_string(nf) +
           ",Rotation Type,Quaternion,Length Units," + o.lengthUnits + ",Coordinate Space,Global\r\n\r\n";
    std::string type = ",Type", name = ",Name", id = ",ID", comp = ",", axis = "Frame,Time (Seconds)";
    for (const auto& b : rec.bodies) {
        int n = o.meanMarkerError ? 8 : 7;
        for (int k = 0; k < n; ++k) {
            type += "," + b.type;
            name += "," + b.name;
            id += "," + quoted(b.id);
        }
        comp += ",Rotation,Rotation,Rotation,Rotation,Position,Position,Position";
        axis += ",X,Y,Z,W,X,Y,Z";
        if (o.meanMarkerError) { comp += ",Mean Marker Error"; axis += ","; }
    }
    for (const auto& m : rec.markers) {
        for (int k = 0; k < 3; ++k) {
            type += "," + m.type;
            name += "," + m.name;
            id += "," + quoted(m.id);
        }
        comp += ",Position,Position,Position";
        axis += ",X,Y,Z";
    }
    out += type + "\r\n" + name + "\r\n" + id + "\r\n" + comp + "\r\n" + axis + "\r\n";
    for (size_t i = 0; i < nf; ++i) {
        out += std::to_string(rec.frames[i]);
        out += ',';
        appendFixed(out, rec.times[i]);
        for (const auto& b : rec.bodies) {
            if (!b.valid(i)) {
                out.append(o.meanMarkerError ? 8 : 7, ',');
                continue;
            }
            const double* d = &b.data[7 * i];
            for (int k = 0; k < 7; ++k) {
                out += ',';
                appendFixed(out, k < 4 ? d[k] : d[k] * toUnits);
            }
            if (o.meanMarkerError) { out += ','; appendFixed(out, 0.00012 * toUnits); }
        }
        for (const auto& m : rec.markers) {
            if (!m.valid(i)) { out += ",,,"; continue; }
            for (int k = 0; k < 3; ++k) { out += ','; appendFixed(out, m.xyz[3 * i + k] * toUnits); }
        }
        out += "\r\n";
    }
    writeFileAtomically(path, out);
}

} // namespace nss
