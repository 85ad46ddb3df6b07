#pragma once
// A small C3D writer for the tests (the quirks of real files, each on demand): Intel, DEC or SGI/MIPS
// byte order and floats, float or int16 data, analog samples, a ROTATION section, long takes (frames
// past 65535 in POINT:FRAMES and TRIAL), a POINT:DATA_START that disagrees, a file cut short.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace nss::test {

struct C3dSpec
{
    int processor = 84;              // 84 Intel, 85 DEC, 86 SGI/MIPS
    bool floats = true;              // float data (negative POINT:SCALE), else int16 times scale
    float scale = 0.1f;              // POINT:SCALE for int16 data; float data write it negative
    float rate = 120;
    int64_t first = 1;
    std::string units = "mm";
    std::vector<std::string> labels;                      // one per point
    std::vector<std::vector<std::array<float, 4>>> data;  // per frame, per point: x, y, z (units), residual (< 0: invalid)
    int analogChannels = 0, analogSamples = 1;            // per 3D frame: channels x samples, written as a ramp
    std::vector<std::string> rotationLabels;
    std::vector<std::vector<std::array<float, 17>>> rotations;  // per frame, per segment: column-major 4x4, residual
    size_t framesWritten = SIZE_MAX;  // fewer: the file is cut short
    int dataStartParameter = -1;      // >= 0: POINT:DATA_START says this block instead
    std::string company = "Nullspace Studio tests";
};

class C3dBytes
{
public:
    explicit C3dBytes(int processor) : mProc(processor) {}
    std::vector<uint8_t> bytes;
    void u8(uint8_t v) { bytes.push_back(v); }
    void i8(int v) { bytes.push_back(uint8_t(int8_t(v))); }
    void u16(unsigned v)
    {
        if (mProc == 86) bytes.push_back(uint8_t(v >> 8)), bytes.push_back(uint8_t(v));
        else bytes.push_back(uint8_t(v)), bytes.push_back(uint8_t(v >> 8));
    }
    void f32(float v)
    {
        uint8_t b[4];
        if (mProc == 85) v *= 4;  // VAX F: the exponent biased by 2 more ...
        std::memcpy(b, &v, 4);
        if (mProc == 84) bytes.insert(bytes.end(), b, b + 4);
        else if (mProc == 86) bytes.insert(bytes.end(), {b[3], b[2], b[1], b[0]});
        else bytes.insert(bytes.end(), {b[2], b[3], b[0], b[1]});  // ... and the 16-bit halves swapped
    }
    void put16(size_t at, unsigned v)
    {
        if (mProc == 86) bytes[at] = uint8_t(v >> 8), bytes[at + 1] = uint8_t(v);
        else bytes[at] = uint8_t(v), bytes[at + 1] = uint8_t(v >> 8);
    }
    void pad() { bytes.resize((bytes.size() + 511) / 512 * 512, 0); }

private:
    int mProc;
};

// The parameter records, group by group.
class C3dParameters
{
public:
    explicit C3dParameters(int processor) : mOut(processor) {}
    void group(int id, const std::string& name)
    {
        begin(name, -id);
        mOut.u8(0);  // no description
    }
    void i16(int group, const std::string& name, std::vector<int> values, bool array = false)
    {
        begin(name, group);
        mOut.i8(2);
        dims(values.size() == 1 && !array ? std::vector<int>{} : std::vector<int>{int(values.size())});
        for (int v : values) mOut.u16(unsigned(uint16_t(int16_t(v))));
        mOut.u8(0);
    }
    void u16(int group, const std::string& name, unsigned v)
    {
        begin(name, group);
        mOut.i8(2);
        dims({});
        mOut.u16(v);
        mOut.u8(0);
    }
    void f32(int group, const std::string& name, float v)
    {
        begin(name, group);
        mOut.i8(4);
        dims({});
        mOut.f32(v);
        mOut.u8(0);
    }
    void text(int group, const std::string& name, const std::vector<std::string>& items, size_t width = 0)
    {
        for (const auto& s : items) width = std::max(width, s.size());
        begin(name, group);
        mOut.i8(-1);
        dims(items.size() == 1 ? std::vector<int>{int(width)} : std::vector<int>{int(width), int(items.size())});
        for (const auto& s : items) {
            std::string padded = s;
            padded.resize(width, ' ');
            mOut.bytes.insert(mOut.bytes.end(), padded.begin(), padded.end());
        }
        mOut.u8(0);
    }
    // Closes the chain (the last record's offset is 0) and returns the records.
    std::vector<uint8_t> finish()
    {
        if (mLastOffset != SIZE_MAX) mOut.put16(mLastOffset, 0);
        return mOut.bytes;
    }
    // Where a value of the last record starts (to patch DATA_START once it is known).
    size_t lastValue() const { return mLastValue; }

private:
    void begin(const std::string& name, int id)
    {
        if (mLastOffset != SIZE_MAX) mOut.put16(mLastOffset, unsigned(mOut.bytes.size() - mLastOffset));
        mOut.i8(int(name.size()));
        mOut.i8(id);
        mOut.bytes.insert(mOut.bytes.end(), name.begin(), name.end());
        mLastOffset = mOut.bytes.size();
        mOut.u16(0);
    }
    void dims(const std::vector<int>& d)
    {
        mOut.u8(uint8_t(d.size()));
        for (int v : d) mOut.u8(uint8_t(v));
        mLastValue = mOut.bytes.size();
    }
    C3dBytes mOut;
    size_t mLastOffset = SIZE_MAX, mLastValue = 0;
};

inline std::vector<uint8_t> writeC3d(const C3dSpec& s)
{
    const size_t points = s.labels.size(), frames = s.data.size(), segments = s.rotationLabels.size();
    const int64_t last = s.first + int64_t(frames) - 1;
    const bool longTake = last > 65535;
    const unsigned analogPerFrame = unsigned(s.analogChannels * s.analogSamples);
    const size_t bpv = s.floats ? 4 : 2;
    const size_t pointBytes = frames * (4 * points + analogPerFrame) * bpv;
    // Parameters, with DATA_START patched once the parameter blocks are counted.
    auto build = [&](unsigned dataStart, unsigned rotationStart) {
        C3dParameters p(s.processor);
        p.group(1, "POINT");
        p.u16(1, "USED", unsigned(points));
        p.f32(1, "SCALE", s.floats ? -std::abs(s.scale) : s.scale);
        p.f32(1, "RATE", s.rate);
        p.u16(1, "DATA_START", s.dataStartParameter >= 0 ? unsigned(s.dataStartParameter) : dataStart);
        if (longTake) p.f32(1, "FRAMES", float(frames));
        else p.u16(1, "FRAMES", unsigned(frames));
        p.text(1, "UNITS", {s.units});
        std::vector<std::string> first(s.labels.begin(), s.labels.begin() + long(std::min<size_t>(points, 255)));
        if (!first.empty()) p.text(1, "LABELS", first, 8);
        if (points > 255) p.text(1, "LABELS2", std::vector<std::string>(s.labels.begin() + 255, s.labels.end()), 8);
        p.text(1, "Y_SCREEN", {"+Y"});
        p.group(2, "ANALOG");
        p.u16(2, "USED", unsigned(s.analogChannels));
        p.f32(2, "RATE", s.rate * float(s.analogSamples));
        p.group(3, "MANUFACTURER");
        p.text(3, "COMPANY", {s.company});
        if (longTake) {
            p.group(4, "TRIAL");
            p.i16(4, "ACTUAL_START_FIELD", {int(s.first & 0xffff), int(s.first >> 16)}, true);
            p.i16(4, "ACTUAL_END_FIELD", {int(last & 0xffff), int(last >> 16)}, true);
        }
        if (segments) {
            p.group(5, "ROTATION");
            p.u16(5, "USED", unsigned(segments));
            p.u16(5, "DATA_START", rotationStart);
            p.f32(5, "RATE", s.rate);
            p.text(5, "LABELS", s.rotationLabels);
        }
        return p.finish();
    };
    std::vector<uint8_t> params = build(0, 0);
    const unsigned paramBlocks = unsigned((params.size() + 4 + 511) / 512);
    const unsigned dataStart = 2 + paramBlocks;
    const unsigned rotationStart = unsigned(dataStart + (pointBytes + 511) / 512);
    params = build(dataStart, rotationStart);

    C3dBytes out(s.processor);
    // Header block.
    out.u8(2), out.u8(0x50);
    out.u16(unsigned(points));
    out.u16(analogPerFrame);
    out.u16(unsigned(longTake ? 1 : s.first));
    out.u16(unsigned(longTake ? 65535 : last));
    out.u16(10);
    out.f32(s.floats ? -std::abs(s.scale) : s.scale);  // negative: float data, not scaled
    out.u16(dataStart);
    out.u16(unsigned(s.analogSamples));
    out.f32(s.rate);
    out.pad();
    // Parameter section: its 4-byte preamble, then the records.
    out.u8(1), out.u8(0x50), out.u8(uint8_t(paramBlocks)), out.u8(uint8_t(s.processor));
    out.bytes.insert(out.bytes.end(), params.begin(), params.end());
    out.pad();
    // Points and analog.
    const size_t written = std::min(frames, s.framesWritten);
    for (size_t f = 0; f < written; ++f) {
        for (size_t k = 0; k < points; ++k) {
            const auto& v = s.data[f][k];
            if (s.floats) {
                for (int a = 0; a < 3; ++a) out.f32(v[size_t(a)]);
                // The residual word as a float: camera mask in the high byte, residual in the low byte.
                out.f32(v[3] < 0 ? -1.0f : float(int(std::lround(v[3])) | 0x0300));
            } else {
                for (int a = 0; a < 3; ++a) out.u16(unsigned(uint16_t(int16_t(std::lround(v[size_t(a)] / s.scale)))));
                out.u16(v[3] < 0 ? 0xffffu : unsigned(int(std::lround(v[3] / s.scale)) | 0x0300));
            }
        }
        for (unsigned a = 0; a < analogPerFrame; ++a) {
            if (s.floats) out.f32(float(1000 + a));
            else out.u16(unsigned(1000 + a));
        }
    }
    if (segments && written == frames) {
        out.pad();
        for (size_t f = 0; f < frames; ++f)
            for (size_t k = 0; k < segments; ++k)
                for (float v : s.rotations[f][k]) out.f32(v);
    }
    if (written == frames) out.pad();
    return out.bytes;
}

inline void saveC3d(const std::string& path, const C3dSpec& s)
{
    const auto b = writeC3d(s);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

} // namespace nss::test
