// Benchmark: C3D reading throughput (MB/s) beside a raw read of the same file, in the same run, for
// float and int16 data. Usage: bench_c3d_read [FRAMES]  (default 100,000 frames of 40 markers, ~64 MB float)
#include "../model/c3d_writer.h"

#include "nullspace_studio/io/c3d.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

using Clock = std::chrono::steady_clock;

namespace {

double rawRead(const std::string& path)
{
    const auto t0 = Clock::now();
    FILE* f = std::fopen(path.c_str(), "rb");
    std::vector<char> buf(size_t(8) << 20);
    size_t n;
    unsigned sum = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) sum += unsigned(buf[n / 2]);
    std::fclose(f);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (sum == 12345678u) std::printf(" ");  // keep the read
    return s;
}

} // namespace

int main(int argc, char** argv)
{
    const size_t frames = argc > 1 ? size_t(std::atol(argv[1])) : 100000;
    for (bool floats : {true, false}) {
        nss::test::C3dSpec s;
        s.floats = floats;
        s.processor = 84;
        for (int k = 0; k < 40; ++k) s.labels.push_back("M" + std::to_string(k));
        s.analogChannels = 8;
        s.analogSamples = 2;
        s.data.resize(frames);
        for (size_t f = 0; f < frames; ++f)
            for (int k = 0; k < 40; ++k)
                s.data[f].push_back({float(k + 0.001 * double(f)), float(500 - k), float(0.01 * double(f % 1000)), k % 17 == 0 && f % 3 == 0 ? -1.f : 1.f});
        const std::string path = (std::filesystem::temp_directory_path() / "nss_bench.c3d").string();
        nss::test::saveC3d(path, s);
        const double mb = double(std::filesystem::file_size(path)) / 1e6;
        rawRead(path);  // warm the page cache for both
        double raw = 1e9, parse = 1e9;
        for (int rep = 0; rep < 3; ++rep) {
            raw = std::min(raw, rawRead(path));
            const auto t0 = Clock::now();
            const nss::Recording rec = nss::readC3d(path);
            parse = std::min(parse, std::chrono::duration<double>(Clock::now() - t0).count());
            if (rec.frameCount() != frames) return 1;
        }
        std::printf("%s: %.1f MB, %zu frames x 40 markers + 16 analog: read %.0f MB/s, raw read %.0f MB/s (ratio %.3f)\n",
                    floats ? "float" : "int16", mb, frames, mb / parse, mb / raw, raw / parse);
        if (!std::getenv("NSS_BENCH_KEEP")) std::filesystem::remove(path);  // kept: to profile the reader alone
    }
    return 0;
}
