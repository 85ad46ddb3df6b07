// Motive CSV reader: header rows describe every column; data rows are parsed in one pass.
#include "io/csv_lines.h"
#include "nullspace_studio/error.h"
#include "nullspace_studio/io/motive_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <algorithm>
#include <cstdint>
#include <new>
#include <set>
#include <sys/stat.h>

namespace nss {
namespace {

using detail::LineReader;
using detail::splitCsv;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string trim(const std::string& s)
{
    size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// Parses a number cell [p, e); returns false if it is not a finite number.
inline bool parseNumber(const char* p, const char* e, double& v)
{
    while (p < e && *p == ' ') ++p;
    while (e > p && e[-1] == ' ') --e;
    if (p < e && *p == '+') ++p;
    auto r = std::from_chars(p, e, v);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

struct BodyColumns
{
    size_t track;
    std::array<int, 4> rot{{-1, -1, -1, -1}};  // X, Y, Z, W columns
    std::array<int, 3> pos{{-1, -1, -1}};
};
struct MarkerColumns
{
    size_t track;
    std::array<int, 3> pos{{-1, -1, -1}};
};

struct Layout
{
    size_t columns = 0;
    std::vector<BodyColumns> bodies;
    std::vector<MarkerColumns> markers;
};

int axisIndex(const std::string& axis)
{
    if (axis == "X") return 0;
    if (axis == "Y") return 1;
    if (axis == "Z") return 2;
    if (axis == "W") return 3;
    return -1;
}

class Reader
{
public:
    Reader(const std::string& path, const MotiveReadOptions& o) : mPath(path), mOpt(o) {}
    Recording read();

private:
    [[noreturn]] void fail(long line, const std::string& what) const { throw InputError(mPath, line, what); }
    void parseHeaderLine(std::string_view line, Recording& rec);
    Layout parseColumnRows(const std::vector<std::vector<std::string>>& rows, const std::vector<long>& lineNos,
                           Recording& rec);
    void keepOnlyWanted(Layout& layout, Recording& rec, long line) const;
    void reserveOrRefuse(Recording& rec, size_t expectedFrames, long line) const;
    void parseDataRow(std::string_view line, long lineNo, const Layout& layout, Recording& rec);

    std::string mPath;
    MotiveReadOptions mOpt;
    double mLengthScale = 1;
    std::string mRotationType;
    std::vector<double> mRow;
};

void Reader::parseHeaderLine(std::string_view line, Recording& rec)
{
    auto cells = splitCsv(line);
    for (size_t i = 0; i + 1 < cells.size(); i += 2) rec.header[trim(cells[i])] = trim(cells[i + 1]);
    auto units = rec.header.find("Length Units");
    if (units == rec.header.end()) fail(1, "header has no 'Length Units'");
    if (units->second == "Meters") mLengthScale = 1;
    else if (units->second == "Centimeters") mLengthScale = 0.01;
    else if (units->second == "Millimeters") mLengthScale = 0.001;
    else fail(1, "unknown Length Units '" + units->second + "' (expected Meters, Centimeters or Millimeters)");
    auto rot = rec.header.find("Rotation Type");
    if (rot == rec.header.end()) fail(1, "header has no 'Rotation Type'");
    mRotationType = rot->second;
    static const char* known[] = {"Quaternion", "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    bool ok = false;
    for (const char* k : known) ok = ok || mRotationType == k;
    if (!ok) fail(1, "unknown Rotation Type '" + mRotationType + "' (expected Quaternion or an Euler order such as XYZ)");
    auto rate = rec.header.find("Export Frame Rate");
    if (rate == rec.header.end()) rate = rec.header.find("Capture Frame Rate");
    if (rate != rec.header.end()) {
        double r = 0;
        const std::string& s = rate->second;
        if (!parseNumber(s.data(), s.data() + s.size(), r) || r <= 0)
            fail(1, "frame rate '" + s + "' is not a positive number");
        rec.frameRate = r;
    }
}

// A header that promises more frames than the file holds: the take was cut short (an export stopped, a
// copy interrupted). Motive numbers frames from the first one exported without gaps, so the missing ones
// are those after the last read.
void warnIfCutShort(Recording& rec)
{
    auto total = rec.header.find("Total Exported Frames");
    if (total == rec.header.end()) return;
    double promised = 0;
    const std::string& t = total->second;
    if (!parseNumber(t.data(), t.data() + t.size(), promised) || promised < 1 || promised > 1e12) return;
    const int64_t expected = int64_t(promised);
    if (int64_t(rec.frameCount()) >= expected) return;
    const int64_t last = rec.frames.back(), lastExpected = rec.frames.front() + expected - 1;
    std::string which = last < lastExpected ? "; frames " + std::to_string(last + 1) + "-" + std::to_string(lastExpected) + " are missing"
                                            : " (frames are missing within the take)";
    rec.warnings.push_back(rec.file + ": warning: the take is cut short: its header promises " + std::to_string(expected) +
                           " frames (Total Exported Frames), the file holds " + std::to_string(rec.frameCount()) + which);
}

Layout Reader::parseColumnRows(const std::vector<std::vector<std::string>>& rows, const std::vector<long>& lineNos,
                               Recording& rec)
{
    // rows: Type, Name, ID (optional), Component, Axis. Labels in column 1 are optional (1.21 has none).
    const auto& axis = rows.back();
    const size_t n = axis.size();
    for (size_t r = 0; r < rows.size(); ++r)
        if (rows[r].size() != n)
            fail(lineNos[r], "header row has " + std::to_string(rows[r].size()) + " fields, the axis row has " +
                                 std::to_string(n));
    const auto& type = rows[0];
    const auto& name = rows[1];
    const std::vector<std::string>* id = rows.size() == 5 ? &rows[2] : nullptr;
    const auto& comp = rows[rows.size() - 2];
    if (n < 2 || trim(axis[0]) != "Frame") fail(lineNos.back(), "axis row must start with 'Frame'");

    Layout layout;
    layout.columns = n;
    std::string prevKey;
    std::map<std::string, int> seen;  // (type, name) -> 1 once its column group has ended
    for (size_t c = 2; c < n; ++c) {
        std::string t = trim(type[c]), nm = trim(name[c]), cp = trim(comp[c]), ax = trim(axis[c]);
        if (t.empty()) continue;
        std::string key = t + '\x1f' + nm;
        bool isBody = t == "Rigid Body" || t == "Bone";
        bool isMarker = t == "Marker" || t == "Rigid Body Marker" || t == "Bone Marker";
        if (key != prevKey) {
            if (seen.count(key))
                fail(lineNos[1], "duplicate " + t + " name '" + nm + "' (columns must be unique per asset)");
            if (!prevKey.empty()) seen[prevKey] = 1;
            prevKey = key;
            if (isBody) {
                for (const auto& b : rec.bodies)
                    if (b.name == nm) fail(lineNos[1], "duplicate rigid body name '" + nm + "'");
                BodyTrack bt;
                bt.name = nm;
                bt.type = t;
                bt.id = id ? trim((*id)[c]) : std::string();
                rec.bodies.push_back(std::move(bt));
                layout.bodies.push_back({rec.bodies.size() - 1});
            } else if (isMarker) {
                MarkerTrack mt;
                mt.name = nm;
                mt.type = t;
                mt.id = id ? trim((*id)[c]) : std::string();
                rec.markers.push_back(std::move(mt));
                layout.markers.push_back({rec.markers.size() - 1});
            }
        }
        int ai = axisIndex(ax);
        // Two assets with one name in adjacent columns show up as a repeated column (or a second ID).
        auto claim = [&](int& slot) {
            if (slot >= 0) fail(lineNos[1], "duplicate " + t + " name '" + nm + "' (its " + cp + " " + ax + " column appears twice)");
            slot = int(c);
        };
        std::string cid = id ? trim((*id)[c]) : std::string();
        if (isBody) {
            auto& bc = layout.bodies.back();
            if (cid != rec.bodies[bc.track].id) fail(lineNos[1], "duplicate rigid body name '" + nm + "' (two IDs)");
            if (cp == "Rotation" && ai >= 0) claim(bc.rot[ai]);
            else if (cp == "Position" && ai >= 0 && ai < 3) claim(bc.pos[ai]);
        } else if (isMarker) {
            if (cp == "Position" && ai >= 0 && ai < 3) claim(layout.markers.back().pos[ai]);
        }
    }
    bool quat = mRotationType == "Quaternion";
    for (const auto& bc : layout.bodies) {
        const auto& b = rec.bodies[bc.track];
        bool rotOk = bc.rot[0] >= 0 && bc.rot[1] >= 0 && bc.rot[2] >= 0 && (!quat || bc.rot[3] >= 0);
        if (!rotOk || bc.pos[0] < 0 || bc.pos[1] < 0 || bc.pos[2] < 0)
            fail(lineNos.back(), "rigid body '" + b.name + "' lacks Rotation " + (quat ? "X,Y,Z,W" : "X,Y,Z") +
                                     " or Position X,Y,Z columns (Rotation Type is " + mRotationType + ")");
        if (!quat && bc.rot[3] >= 0)
            fail(lineNos.back(), "rigid body '" + b.name + "' has a W rotation column but Rotation Type is " +
                                     mRotationType);
    }
    for (const auto& mc : layout.markers)
        if (mc.pos[0] < 0 || mc.pos[1] < 0 || mc.pos[2] < 0)
            fail(lineNos.back(), "marker '" + rec.markers[mc.track].name + "' lacks Position X,Y,Z columns");
    return layout;
}

Mat3 eulerToMatrix(const std::string& order, const double deg[3])
{
    // Motive's Euler columns are X, Y, Z in degrees; "XYZ" composes as R = Rx * Ry * Rz.
    Mat3 R = Mat3::Identity();
    for (char a : order) {
        int i = a - 'X';
        R = R * rotAxis(Vec3::Unit(i), deg[i] * M_PI / 180.0);
    }
    return R;
}

void Reader::parseDataRow(std::string_view line, long lineNo, const Layout& layout, Recording& rec)
{
    const size_t n = layout.columns;
    const char* p = line.data();
    const char* end = p + line.size();
    size_t c = 0;
    int64_t frame = 0;
    for (;; ++c) {
        const char *text = p, *textEnd, *cellEnd;
        if (p < end && *p == '"') {  // rare: a quoted data cell
            auto close = static_cast<const char*>(std::memchr(p + 1, '"', end - p - 1));
            if (!close) fail(lineNo, "unterminated quote in column " + std::to_string(c + 1));
            text = p + 1;
            textEnd = close;
            cellEnd = close + 1;
            if (cellEnd < end && *cellEnd != ',')
                fail(lineNo, "text after a closing quote in column " + std::to_string(c + 1));
        } else {
            cellEnd = static_cast<const char*>(std::memchr(p, ',', end - p));
            if (!cellEnd) cellEnd = end;
            textEnd = cellEnd;
        }
        if (c >= n) fail(lineNo, "row has more than the " + std::to_string(n) + " fields of the header");
        if (c == 0) {
            auto r = std::from_chars(text, textEnd, frame);
            if (r.ec != std::errc() || r.ptr != textEnd)
                fail(lineNo, "Frame '" + std::string(text, textEnd) + "' is not an integer");
            mRow[0] = double(frame);
        } else if (text == textEnd) {
            mRow[c] = kNaN;
        } else if (!parseNumber(text, textEnd, mRow[c])) {
            fail(lineNo, "column " + std::to_string(c + 1) + ": '" + std::string(text, textEnd) +
                             "' is not a finite number");
        }
        if (cellEnd == end) break;
        p = cellEnd + 1;
    }
    if (c + 1 != n)
        fail(lineNo, "row has " + std::to_string(c + 1) + " fields, the header has " + std::to_string(n));
    if (!(mRow[1] == mRow[1])) fail(lineNo, "Time cell is empty");

    rec.frames.push_back(frame);
    rec.times.push_back(rec.frameRate > 0 ? double(frame) / rec.frameRate : mRow[1]);
    rec.lines.push_back(lineNo);
    const bool quat = mRotationType == "Quaternion";
    for (const auto& bc : layout.bodies) {
        auto& track = rec.bodies[bc.track].data;
        double v[7];
        int present = 0;
        for (int k = 0; k < (quat ? 4 : 3); ++k) present += mRow[bc.rot[k]] == mRow[bc.rot[k]];
        for (int k = 0; k < 3; ++k) present += mRow[bc.pos[k]] == mRow[bc.pos[k]];
        if (present != (quat ? 7 : 6)) {
            for (double& x : v) x = kNaN;  // occluded (or partly written): missing, never zero
        } else {
            Quat q;
            if (quat) {
                q = Quat(mRow[bc.rot[3]], mRow[bc.rot[0]], mRow[bc.rot[1]], mRow[bc.rot[2]]);
                double norm = q.norm();
                if (std::abs(norm - 1.0) > 0.01)
                    fail(lineNo, "rigid body '" + rec.bodies[bc.track].name + "': quaternion norm " +
                                     std::to_string(norm) + " is not 1");
                q.coeffs() /= norm;
            } else {
                double deg[3] = {mRow[bc.rot[0]], mRow[bc.rot[1]], mRow[bc.rot[2]]};
                q = Quat(eulerToMatrix(mRotationType, deg));
            }
            // Keep the sign continuous along the take (q and -q are the same rotation).
            size_t nf = track.size() / 7;
            if (nf > 0 && track[7 * (nf - 1) + 3] == track[7 * (nf - 1) + 3]) {
                const double* pq = &track[7 * (nf - 1)];
                if (pq[0] * q.x() + pq[1] * q.y() + pq[2] * q.z() + pq[3] * q.w() < 0) q.coeffs() = -q.coeffs();
            }
            v[0] = q.x(); v[1] = q.y(); v[2] = q.z(); v[3] = q.w();
            for (int k = 0; k < 3; ++k) v[4 + k] = mRow[bc.pos[k]] * mLengthScale;
        }
        track.insert(track.end(), v, v + 7);
    }
    for (const auto& mc : layout.markers) {
        auto& xyz = rec.markers[mc.track].xyz;
        bool ok = true;
        double v[3];
        for (int k = 0; k < 3; ++k) {
            v[k] = mRow[mc.pos[k]] * mLengthScale;
            ok = ok && v[k] == v[k];
        }
        if (!ok) v[0] = v[1] = v[2] = kNaN;
        xyz.insert(xyz.end(), v, v + 3);
    }
}

Recording Reader::read()
{
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(mPath.c_str(), "rb"), &std::fclose);
    if (!f) fail(0, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    ::fstat(::fileno(f.get()), &st);
    if (S_ISDIR(st.st_mode)) fail(0, "is a directory, not a take");
    const size_t fileSize = size_t(st.st_size);

    Recording rec;
    rec.file = mPath;
    rec.format = "motive-csv";
    LineReader lines(f.get(), mPath);
    std::string_view line;
    if (!lines.next(line)) fail(0, "empty file: not a Motive CSV take");
    if (line.size() >= 3 && static_cast<unsigned char>(line[0]) == 0xEF) line.remove_prefix(3);  // UTF-8 BOM
    if (line.substr(0, 14) != "Format Version")
        fail(1, "not a Motive CSV export: line 1 must start with 'Format Version' (enable the header "
                "information when exporting)");
    parseHeaderLine(line, rec);

    std::vector<std::vector<std::string>> rows;
    std::vector<long> lineNos;
    for (;;) {
        if (!lines.next(line)) fail(lines.lineNumber(), "file ends inside the header (no 'Frame' axis row)");
        if (line.find_first_not_of(", ") == std::string_view::npos) continue;  // blank separator line
        rows.push_back(splitCsv(line));
        lineNos.push_back(lines.lineNumber());
        if (trim(rows.back()[0]) == "Frame") break;
        if (rows.size() > 5) fail(lines.lineNumber(), "expected the Type, Name, ID, Component and Axis rows");
    }
    if (rows.size() < 4)
        fail(lineNos.back(), "expected the Type, Name, ID, Component and Axis rows before the data");
    Layout layout = parseColumnRows(rows, lineNos, rec);
    keepOnlyWanted(layout, rec, lineNos.back());
    mRow.assign(layout.columns, kNaN);

    // Reserve from the size of the first rows so the tracks never reallocate on big takes.
    bool reserved = false;
    size_t firstDataByte = lines.bytesConsumed();
    while (lines.next(line)) {
        if (line.empty()) {
            if (!lines.lastLineTerminated()) break;
            continue;
        }
        if (!lines.lastLineTerminated() && std::count(line.begin(), line.end(), ',') + 1 < long(layout.columns)) {
            // The export (or a copy) stopped in the middle of a row: what came before is a take.
            rec.warnings.push_back(rec.file + ":" + std::to_string(lines.lineNumber()) +
                                   ": warning: the file is cut short: its last row is incomplete and was dropped");
            break;
        }
        parseDataRow(line, lines.lineNumber(), layout, rec);
        if (!reserved && rec.frames.size() == 64) {
            reserved = true;
            double perRow = double(lines.bytesConsumed() - firstDataByte) / 64.0;
            reserveOrRefuse(rec, size_t(double(fileSize - firstDataByte) / perRow * 1.02) + 64, lines.lineNumber());
        }
    }
    if (rec.frames.empty()) fail(lines.lineNumber(), "take has no data rows");
    if (rec.bodies.empty() && rec.markers.empty()) fail(lineNos.front(), "take has no rigid bodies or markers");
    warnIfCutShort(rec);
    if (mOpt.zUpToYUp) turnZUpToYUp(rec);
    return rec;
}

} // namespace

void Reader::keepOnlyWanted(Layout& layout, Recording& rec, long line) const
{
    if (!mOpt.markers) {
        layout.markers.clear();
        rec.markers.clear();
    }
    if (mOpt.bodies.empty()) return;
    const std::set<std::string> wanted(mOpt.bodies.begin(), mOpt.bodies.end());
    for (const auto& name : wanted) {
        bool found = false;
        for (const auto& b : rec.bodies) found = found || b.name == name;
        if (!found) {
            std::string have;
            for (const auto& b : rec.bodies) have += (have.empty() ? "'" : ", '") + b.name + "'";
            fail(line, "no rigid body '" + name + "' in the take (it has: " + (have.empty() ? "none" : have) + ")");
        }
    }
    std::vector<BodyTrack> kept;
    std::vector<BodyColumns> columns;
    for (auto bc : layout.bodies) {
        if (!wanted.count(rec.bodies[bc.track].name)) continue;
        kept.push_back(std::move(rec.bodies[bc.track]));
        bc.track = kept.size() - 1;
        columns.push_back(bc);
    }
    rec.bodies = std::move(kept);
    layout.bodies = std::move(columns);
}

// Reserves the tracks for the expected frames so they never reallocate, unless they would not fit.
void Reader::reserveOrRefuse(Recording& rec, size_t expect, long line) const
{
    const std::string shortfall = takeMemoryShortfall(expect, rec.bodies.size(), rec.markers.size(), mOpt.memoryBudget);
    if (!shortfall.empty()) fail(line, shortfall + ": split the take, or export only the bodies needed without markers");
    rec.frames.reserve(expect); rec.times.reserve(expect); rec.lines.reserve(expect);
    for (auto& b : rec.bodies) b.data.reserve(7 * expect);
    for (auto& m : rec.markers) m.xyz.reserve(3 * expect);
}

Recording readMotiveCsv(const std::string& path, const MotiveReadOptions& options)
{
    try {
        return Reader(path, options).read();
    } catch (const std::bad_alloc&) {
        throw InputError(path, 0, "ran out of memory reading the take: split it, or export only the bodies needed without markers");
    }
}

} // namespace nss
