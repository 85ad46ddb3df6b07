// C3D, as its user guide specifies it: a 512-byte header block, the parameter blocks (groups and
// parameters), then per frame the 3D points (X, Y, Z, residual word) and the analog samples, as int16
// times POINT:SCALE or as floats (a negative scale), in the byte order and float format of the
// processor that wrote it. Markerless systems add a ROTATION group: per segment and frame a 4x4 pose
// and a residual, in a section of its own.
#include "nullspace_studio/io/c3d.h"

#include "nullspace_studio/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cerrno>
#include <fstream>
#include <map>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace nss {
namespace {

enum class Processor { Intel = 84, Dec = 85, Mips = 86 };

// The file mapped read-only: its bytes are decoded where they lie, never copied.
class MappedFile
{
public:
    MappedFile() = default;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile()
    {
        if (mData) ::munmap(const_cast<uint8_t*>(mData), mSize);
    }
    // Returns "" or why the file cannot be read.
    std::string open(const std::string& path)
    {
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) return std::string("cannot open: ") + std::strerror(errno);
        struct stat st {};
        std::string why;
        if (::fstat(fd, &st) != 0) why = std::string("cannot read: ") + std::strerror(errno);
        else if (S_ISDIR(st.st_mode)) why = "is a directory, not a take";
        else if (st.st_size > 0) {
            void* p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
            if (p == MAP_FAILED) why = std::string("cannot read: ") + std::strerror(errno);
            else mData = static_cast<const uint8_t*>(p), mSize = size_t(st.st_size);
            if (mData) ::madvise(p, mSize, MADV_SEQUENTIAL);
        }
        ::close(fd);
        return why;
    }
    const uint8_t& operator[](size_t i) const { return mData[i]; }
    const uint8_t* data() const { return mData; }
    size_t size() const { return mSize; }

private:
    const uint8_t* mData = nullptr;
    size_t mSize = 0;
};

struct Parameter
{
    int group = 0;
    std::string name;
    int type = 0;               // -1 char, 1 byte, 2 int16, 4 float
    std::vector<int> dims;
    size_t data = 0;            // byte offset of its values
    size_t count() const
    {
        size_t n = 1;
        for (int d : dims) n *= size_t(d);
        return n;
    }
};

class Reader
{
public:
    Reader(std::string path, const C3dReadOptions& o) : mPath(std::move(path)), mOpt(o) {}

    Recording read()
    {
        load();
        Recording rec;
        rec.file = mPath;
        rec.format = "c3d";
        readHeaderAndParameters();
        rec.frameRate = mRate;
        rec.header["Format"] = "C3D";
        rec.header["Processor"] = mProc == Processor::Intel ? "Intel" : mProc == Processor::Dec ? "DEC" : "SGI/MIPS";
        rec.header["Length Units"] = mUnitsText;
        if (auto* p = param("MANUFACTURER:COMPANY")) rec.header["Manufacturer"] = text(*p);
        if (auto* p = param("MANUFACTURER:SOFTWARE")) rec.header["Software"] = text(*p);
        if (auto* p = param("POINT:Y_SCREEN"); p && p->type == -1) rec.header["Screen Up"] = text(*p);
        rec.warnings = mWarnings;
        readPoints(rec);
        readRotations(rec);
        for (const auto& w : mLateWarnings) rec.warnings.push_back(w);
        return rec;
    }

private:
    [[noreturn]] void fail(size_t byte, const std::string& what) const
    {
        throw InputError(mPath, 0, "byte " + std::to_string(byte) + ": " + what);
    }
    [[noreturn]] void failParam(const std::string& name, const std::string& what) const
    {
        throw InputError(mPath, 0, "parameter " + name + ": " + what);
    }
    void warn(const std::string& what) { mWarnings.push_back(mPath + ": warning: " + what); }

    void load()
    {
        if (const std::string why = mBuf.open(mPath); !why.empty()) throw InputError(mPath, 0, why);
        if (mBuf.size() < 512) throw InputError(mPath, 0, "not a C3D file: shorter than its 512-byte header");
    }

    // ---- values in the writer's byte order and float format ----
    void need(size_t at, size_t n) const
    {
        if (at > mBuf.size() || n > mBuf.size() - at) fail(at, "the file ends inside a value (" + std::to_string(mBuf.size()) + " bytes)");
    }
    uint16_t u16(size_t at) const
    {
        need(at, 2);
        return mProc == Processor::Mips ? uint16_t(mBuf[at] << 8 | mBuf[at + 1]) : uint16_t(mBuf[at + 1] << 8 | mBuf[at]);
    }
    int16_t i16(size_t at) const { return int16_t(u16(at)); }
    float f32(size_t at) const
    {
        need(at, 4);
        const uint8_t* b = &mBuf[at];
        uint8_t ieee[4];
        if (mProc == Processor::Intel) std::memcpy(ieee, b, 4);
        else if (mProc == Processor::Mips) ieee[0] = b[3], ieee[1] = b[2], ieee[2] = b[1], ieee[3] = b[0];
        else ieee[0] = b[2], ieee[1] = b[3], ieee[2] = b[0], ieee[3] = b[1];  // DEC: the 16-bit halves swapped ...
        float v;
        std::memcpy(&v, ieee, 4);
        if (mProc == Processor::Dec) {
            uint32_t bits;
            std::memcpy(&bits, ieee, 4);
            if ((bits & 0x7f800000u) == 0) return 0.0f;  // ... exponent 0 is zero in VAX F
            v /= 4;  // ... and the exponent biased by 2 more
        }
        return v;
    }

    // Unchecked decoders for the data loop (its bytes are checked once).
    int16_t raw16(const uint8_t* b) const
    {
        return int16_t(mProc == Processor::Mips ? uint16_t(b[0] << 8 | b[1]) : uint16_t(b[1] << 8 | b[0]));
    }
    float raw32(const uint8_t* b) const
    {
        float v;
        if (mProc == Processor::Intel) {
            std::memcpy(&v, b, 4);
            return v;
        }
        return f32(size_t(b - mBuf.data()));
    }

    // ---- header and parameters ----
    void readHeaderAndParameters()
    {
        if (mBuf[1] != 0x50) fail(1, "not a C3D file: its second byte is not the key 0x50");
        const size_t pblock = mBuf[0];
        if (pblock < 2) fail(0, "the parameter section starts at block " + std::to_string(pblock) + " (blocks count from 1 and 1 is the header)");
        mParamStart = (pblock - 1) * 512;
        need(mParamStart, 4);
        const int proc = mBuf[mParamStart + 3];
        if (proc < 84 || proc > 86)
            fail(mParamStart + 3, "unknown processor type " + std::to_string(proc) + " (84 Intel, 85 DEC, 86 SGI/MIPS)");
        mProc = Processor(proc);
        mPoints = u16(2);
        mAnalogPerFrame = u16(4);
        mFirst = u16(6);
        mLast = u16(8);
        mScale = f32(12);
        mDataStart = u16(16);
        mRate = f32(20);
        if (!std::isfinite(mScale) || mScale == 0) fail(12, "the point scale factor is " + std::to_string(mScale));
        walkParameters();
        // The header's rate, or POINT:RATE.
        if (auto* p = param("POINT:RATE"); p && !(mRate > 0)) mRate = number(*p);
        if (!(mRate > 0) || !std::isfinite(mRate)) fail(20, "the frame rate is not a positive number");
        if (auto* p = param("POINT:USED"); p && unsigned16(*p) != mPoints)
            warn("POINT:USED says " + std::to_string(unsigned16(*p)) + " points, the header " + std::to_string(mPoints) +
                 ": the header is trusted");
        if (auto* p = param("POINT:DATA_START"); p && unsigned16(*p) != mDataStart)
            warn("POINT:DATA_START says block " + std::to_string(unsigned16(*p)) + ", the header block " +
                 std::to_string(mDataStart) + ": the header is trusted");
        if (mDataStart < 2) fail(16, "the data section starts at block " + std::to_string(mDataStart));
        // Frames: the header holds 16 bits; longer takes say it in TRIAL or a float POINT:FRAMES.
        int64_t frames = int64_t(mLast) - int64_t(mFirst) + 1;
        if (auto* p = param("POINT:FRAMES")) {
            const double n = p->type == 4 ? number(*p) : double(unsigned16(*p));
            if (n > double(frames) && n < 1e9) frames = int64_t(n);
        }
        if (auto* p = param("POINT:LONG_FRAMES"); p && p->type == 4 && number(*p) > double(frames) && number(*p) < 1e9)
            frames = int64_t(number(*p));
        const Parameter* start = param("TRIAL:ACTUAL_START_FIELD");
        const Parameter* end = param("TRIAL:ACTUAL_END_FIELD");
        if (start && end && start->type == 2 && end->type == 2 && start->count() >= 2 && end->count() >= 2) {
            const int64_t s = int64_t(u16(start->data)) | int64_t(u16(start->data + 2)) << 16;
            const int64_t e = int64_t(u16(end->data)) | int64_t(u16(end->data + 2)) << 16;
            if (e >= s && s > 0) {
                mFirst = s;
                if (e - s + 1 > frames) frames = e - s + 1;
            }
        }
        if (frames < 0) fail(8, "the last frame (" + std::to_string(mLast) + ") comes before the first (" + std::to_string(mFirst) + ")");
        mFrames = frames;
        // Units of length.
        mUnitsText = "mm";
        if (auto* p = param("POINT:UNITS")) mUnitsText = text(*p);
        std::string u = mUnitsText;
        std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (u == "mm" || u == "millimeters" || u == "millimetres") mToMetres = 0.001;
        else if (u == "m" || u == "meters" || u == "metres") mToMetres = 1;
        else if (u == "cm" || u == "centimeters" || u == "centimetres") mToMetres = 0.01;
        else {
            warn("POINT:UNITS is '" + mUnitsText + "', not mm, cm or m: read as millimetres");
            mToMetres = 0.001;
        }
    }

    void walkParameters()
    {
        const size_t blocks = mBuf[mParamStart + 2];
        const size_t endOfSection = std::min(mBuf.size(), mParamStart + std::max<size_t>(1, blocks) * 512);
        size_t p = mParamStart + 4;
        std::map<int, std::string> groups;
        std::vector<Parameter> params;
        while (p + 2 <= endOfSection) {
            const int nameLen = std::abs(int(int8_t(mBuf[p])));
            const int id = int8_t(mBuf[p + 1]);
            if (nameLen == 0 || id == 0) break;
            need(p + 2, size_t(nameLen) + 2);
            std::string name(reinterpret_cast<const char*>(&mBuf[p + 2]), size_t(nameLen));
            for (auto& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
            const size_t q = p + 2 + size_t(nameLen);
            const int next = i16(q);
            if (id < 0) {
                groups[-id] = name;
            } else {
                Parameter par;
                par.group = id;
                par.name = name;
                need(q + 2, 2);
                par.type = int8_t(mBuf[q + 2]);
                const int nd = mBuf[q + 3];
                if (par.type != -1 && par.type != 1 && par.type != 2 && par.type != 4)
                    fail(q + 2, "parameter " + name + " has type " + std::to_string(par.type) + " (not -1, 1, 2 or 4)");
                need(q + 4, size_t(nd));
                for (int k = 0; k < nd; ++k) par.dims.push_back(mBuf[q + 4 + size_t(k)]);
                par.data = q + 4 + size_t(nd);
                need(par.data, par.count() * size_t(std::abs(par.type)));
                params.push_back(std::move(par));
            }
            if (next <= 0) break;  // the last record
            p = q + size_t(next);
        }
        for (auto& par : params) {
            auto g = groups.find(par.group);
            mParams[(g == groups.end() ? "#" + std::to_string(par.group) : g->second) + ":" + par.name] = par;
        }
    }

    const Parameter* param(const std::string& key) const
    {
        auto it = mParams.find(key);
        return it == mParams.end() ? nullptr : &it->second;
    }
    double number(const Parameter& p) const
    {
        if (p.count() == 0) failParam(p.name, "holds no value");
        if (p.type == 4) return f32(p.data);
        if (p.type == 2) return i16(p.data);
        if (p.type == 1) return int8_t(mBuf[p.data]);
        failParam(p.name, "is text, not a number");
    }
    unsigned unsigned16(const Parameter& p) const
    {
        if (p.type == 2 && p.count() > 0) return u16(p.data);
        const double v = number(p);
        return v >= 0 && v < 65536 ? unsigned(v) : 0u;
    }
    static std::string trimmed(std::string s)
    {
        for (auto& c : s)
            if (c == '\0') c = ' ';
        const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
        return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    }
    std::string text(const Parameter& p) const
    {
        if (p.type != -1) return std::to_string(number(p));
        return trimmed(std::string(reinterpret_cast<const char*>(&mBuf[p.data]), p.count()));
    }
    // A char array of labels: LABELS, then LABELS2, LABELS3... until `n` are read.
    std::vector<std::string> labels(const std::string& group, size_t n) const
    {
        std::vector<std::string> out;
        for (int k = 1; out.size() < n; ++k) {
            const Parameter* p = param(group + ":LABELS" + (k == 1 ? std::string() : std::to_string(k)));
            if (!p || p->type != -1) break;
            const size_t len = p->dims.empty() ? 0 : size_t(p->dims[0]);
            const size_t count = p->dims.size() > 1 ? size_t(p->dims[1]) : (len ? 1 : 0);
            for (size_t i = 0; i < count && out.size() < n; ++i)
                out.push_back(trimmed(std::string(reinterpret_cast<const char*>(&mBuf[p->data + i * len]), len)));
        }
        std::map<std::string, int> seen;
        for (size_t i = 0; i < n; ++i) {
            if (i >= out.size()) out.push_back(std::string());
            if (out[i].empty()) out[i] = "Point " + std::to_string(i + 1);
            if (int k = seen[out[i]]++; k > 0) out[i] += " (" + std::to_string(k + 1) + ")";
        }
        return out;
    }

    void reserveOrRefuse(size_t frames, size_t bodies, size_t markers) const
    {
        if (const std::string shortfall = takeMemoryShortfall(frames, bodies, markers, mOpt.memoryBudget); !shortfall.empty())
            throw InputError(mPath, 0, shortfall);
    }

    // ---- data ----
    void readPoints(Recording& rec)
    {
        const bool floats = mScale < 0;
        const size_t bpv = floats ? 4 : 2;
        const size_t stride = (4 * size_t(mPoints) + size_t(mAnalogPerFrame)) * bpv;
        const size_t start = (size_t(mDataStart) - 1) * 512;
        size_t held = 0;
        if (stride > 0 && start <= mBuf.size()) held = (mBuf.size() - start) / stride;
        size_t n = size_t(mFrames);
        if (held < n) {
            mLateWarnings.push_back(mPath + ": warning: the file is cut short: its header promises " + std::to_string(mFrames) +
                                    " frames, the file holds " + std::to_string(held) + "; frames " +
                                    std::to_string(mFirst + int64_t(held)) + "-" + std::to_string(mFirst + mFrames - 1) + " are missing");
            n = held;
        }
        // No points and no analog (a markerless file: its poses are in the ROTATION section): the frames
        // the header says, bounded by what the file could hold (each needs bytes of its own).
        if (stride == 0) n = std::min(size_t(mFrames), mBuf.size());
        const std::vector<std::string> names = labels("POINT", mPoints);
        reserveOrRefuse(n, 0, mOpt.markers ? mPoints : 0);
        if (mOpt.markers)
            for (size_t k = 0; k < mPoints; ++k) {
                rec.markers.push_back(MarkerTrack{names[k], std::to_string(k + 1), "Marker", {}});
            }
        rec.frames.reserve(n), rec.times.reserve(n), rec.lines.reserve(n);
        if (mOpt.markers && mPoints > 0) need(start, n * stride);  // every frame's bytes are there: the loop reads unchecked
        for (auto& m : rec.markers) m.xyz.resize(3 * n);
        const double unit = floats ? mToMetres : mToMetres * std::abs(double(mScale));
        const double nan = std::nan("");
        size_t bad = 0;
        for (size_t f = 0; f < n; ++f) {
            const int64_t frame = mFirst + int64_t(f);
            rec.frames.push_back(frame);
            rec.times.push_back(double(frame) / mRate);
            rec.lines.push_back(0);
        }
        if (mOpt.markers && mPoints > 0) {
            for (size_t f = 0; f < n; ++f) {
                const uint8_t* at = &mBuf[start + f * stride];
                for (size_t k = 0; k < mPoints; ++k, at += 4 * bpv) {
                    double x, y, z, residual;
                    if (floats) x = raw32(at), y = raw32(at + 4), z = raw32(at + 8), residual = raw32(at + 12);
                    else x = raw16(at), y = raw16(at + 2), z = raw16(at + 4), residual = raw16(at + 6);
                    double* out = &rec.markers[k].xyz[3 * f];
                    // A negative residual marks a point that is not valid (occluded); a value that is not a
                    // number is missing too, never a position.
                    if (residual < 0 || !std::isfinite(x + y + z + residual)) {
                        bad += !(residual < 0);
                        out[0] = out[1] = out[2] = nan;
                    } else {
                        out[0] = x * unit, out[1] = y * unit, out[2] = z * unit;
                    }
                }
            }
        }
        if (bad) mLateWarnings.push_back(mPath + ": warning: " + std::to_string(bad) + " point samples are not numbers: read as missing");
    }

    void readRotations(Recording& rec)
    {
        const Parameter* used = param("ROTATION:USED");
        const Parameter* start = param("ROTATION:DATA_START");
        if (!used || !start) return;
        const size_t segments = unsigned16(*used);
        if (segments == 0) return;
        const size_t block = unsigned16(*start);
        if (block < 2) failParam("ROTATION:DATA_START", "is block " + std::to_string(block));
        double ratioValue = 1;
        if (auto* p = param("ROTATION:RATIO")) ratioValue = number(*p);
        else if (auto* p = param("ROTATION:RATE"); p && number(*p) > 0) ratioValue = std::round(number(*p) / mRate);
        if (!(ratioValue >= 1 && ratioValue <= 1000))
            failParam("ROTATION:RATIO", "is " + std::to_string(ratioValue) + " rotation samples per frame (1 to 1000)");
        const int ratio = int(ratioValue);
        const std::vector<std::string> names = labels("ROTATION", segments);
        double unit = mToMetres;
        if (auto* p = param("ROTATION:UNITS"); p && p->type == -1) {
            const std::string u = text(*p);
            unit = u == "m" ? 1 : u == "cm" ? 0.01 : 0.001;
        }
        const size_t at0 = (block - 1) * 512, perSample = segments * 17 * 4;
        const size_t frames = rec.frames.size();
        size_t held = at0 <= mBuf.size() ? (mBuf.size() - at0) / (perSample * size_t(ratio)) : 0;
        if (held == 0) {
            mLateWarnings.push_back(mPath + ": warning: the ROTATION section holds no frame: its " + std::to_string(segments) +
                                    " segments are left out");
            return;
        }
        if (held < frames)
            mLateWarnings.push_back(mPath + ": warning: the ROTATION section is cut short: it holds " + std::to_string(held) + " of " +
                                    std::to_string(frames) + " frames; the rest are missing");
        reserveOrRefuse(frames, segments, rec.markers.size());
        const double nan = std::nan("");
        size_t notRigid = 0;
        for (size_t s = 0; s < segments; ++s) {
            BodyTrack b{names[s], std::to_string(s + 1), "Rigid Body", {}};
            b.data.reserve(7 * frames);
            for (size_t f = 0; f < frames; ++f) {
                if (f >= held) { b.data.insert(b.data.end(), 7, nan); continue; }
                const size_t v = at0 + (f * size_t(ratio)) * perSample + s * 17 * 4;
                Eigen::Matrix4d M;
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r) M(r, c) = f32(v + size_t(4 * (c * 4 + r)));  // column-major
                const double residual = f32(v + 64);
                const Mat3 R = M.topLeftCorner<3, 3>();
                if (residual < 0 || !M.allFinite() || std::abs(R.determinant() - 1) > 0.05 ||
                    (R.transpose() * R - Mat3::Identity()).norm() > 0.05) {
                    notRigid += residual >= 0 && M.allFinite() && !M.isZero();
                    b.data.insert(b.data.end(), 7, nan);
                    continue;
                }
                const Quat q(nearestRotation(R));
                const Vec3 t = M.topRightCorner<3, 1>() * unit;
                b.data.insert(b.data.end(), {q.x(), q.y(), q.z(), q.w(), t.x(), t.y(), t.z()});
            }
            rec.bodies.push_back(std::move(b));
        }
        if (notRigid)
            mLateWarnings.push_back(mPath + ": warning: " + std::to_string(notRigid) +
                                    " ROTATION samples are not rigid poses (not a rotation matrix): read as missing");
    }

    std::string mPath;
    C3dReadOptions mOpt;
    MappedFile mBuf;
    Processor mProc = Processor::Intel;
    size_t mParamStart = 0;
    unsigned mPoints = 0, mAnalogPerFrame = 0, mDataStart = 0;
    int64_t mFirst = 1, mLast = 0, mFrames = 0;
    float mScale = -1, mRate = 0;
    double mToMetres = 0.001;
    std::string mUnitsText;
    std::map<std::string, Parameter> mParams;
    std::vector<std::string> mWarnings, mLateWarnings;
};

} // namespace

Recording readC3d(const std::string& path, const C3dReadOptions& options) { return Reader(path, options).read(); }

bool looksLikeC3d(const std::string& path)
{
    // Word 1: the parameter section's block and 0x50; that section's header then names a processor
    // (84 Intel, 85 DEC, 86 MIPS). Both, so that another binary file starting "?P" (a PNG: 89 50) is no C3D.
    std::ifstream in(path, std::ios::binary);
    char b[2] = {0, 0};
    if (!in.read(b, 2) || uint8_t(b[1]) != 0x50 || uint8_t(b[0]) < 2) return false;
    char header[4] = {0, 0, 0, 0};
    in.seekg(std::streamoff(uint8_t(b[0]) - 1) * 512);
    if (!in.read(header, 4)) return false;
    const uint8_t processor = uint8_t(header[3]);
    return processor >= 84 && processor <= 86;
}

} // namespace nss
