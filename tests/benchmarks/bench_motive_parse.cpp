// Benchmark: Motive CSV parsing speed and memory on a ~300 MB take, against a raw read of the same file.
// Usage: bench_motive_parse [FILE] [MEGABYTES]   (the take is generated first when FILE does not exist)
#include "nullspace_studio/io/motive_csv.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace nss;
using Clock = std::chrono::steady_clock;

namespace {

void generate(const std::string& path, double megabytes)
{
    // 6 rigid bodies and 20 markers per frame, random-walk motion, 2% occlusion: ~1 kB per row.
    Recording rec;
    rec.frameRate = 240;
    const size_t frames = size_t(megabytes * 1e6 / 1010);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g(0, 0.001);
    std::uniform_real_distribution<double> u(0, 1);
    for (int b = 0; b < 6; ++b) rec.bodies.push_back({"Body " + std::to_string(b), std::to_string(1000 + b), "Rigid Body", {}});
    for (int m = 0; m < 20; ++m) rec.markers.push_back({"Body:Marker" + std::to_string(m), std::to_string(m), "Marker", {}});
    std::vector<Pose> p(6);
    for (size_t f = 0; f < frames; ++f) {
        rec.frames.push_back(int64_t(f));
        rec.times.push_back(double(f) / rec.frameRate);
        for (int b = 0; b < 6; ++b) {
            p[b].t += Vec3(g(rng), g(rng), g(rng));
            p[b].R = p[b].R * expSO3(Vec3(g(rng), g(rng), g(rng)) * 5);
            Quat q(p[b].R);
            double v[7] = {q.x(), q.y(), q.z(), q.w(), p[b].t.x(), p[b].t.y(), p[b].t.z()};
            if (u(rng) < 0.02) for (double& x : v) x = std::nan("");
            rec.bodies[b].data.insert(rec.bodies[b].data.end(), v, v + 7);
        }
        for (int m = 0; m < 20; ++m) {
            Vec3 x = p[m % 6].t + Vec3(0.01 * m, 0.02, -0.01);
            rec.markers[m].xyz.insert(rec.markers[m].xyz.end(), {x.x(), x.y(), x.z()});
        }
    }
    MotiveWriteOptions o;
    o.lengthUnits = "Millimeters";
    writeMotiveCsv(path, rec, o);
}

double rawRead(const std::string& path)
{
    auto t0 = Clock::now();
    FILE* f = std::fopen(path.c_str(), "rb");
    std::vector<char> buf(size_t(8) << 20);
    size_t total = 0, n;
    unsigned sum = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
        total += n;
        sum += unsigned(buf[n / 2]);  // keep the read from being optimised away
    }
    std::fclose(f);
    if (sum == 1234567u) std::puts("");
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

long maxRssKb()
{
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

} // namespace

int main(int argc, char** argv)
{
    std::string path = argc > 1 ? argv[1] : (std::filesystem::temp_directory_path() / "nss_bench_take.csv").string();
    double mb = argc > 2 ? std::atof(argv[2]) : 300;
    if (!std::filesystem::exists(path)) {
        // Generate in a child so that the generator's memory does not count against the parser's.
        pid_t pid = fork();
        if (pid == 0) { generate(path, mb); _exit(0); }
        int st = 0;
        waitpid(pid, &st, 0);
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) { std::fprintf(stderr, "generation failed\n"); return 1; }
    }
    const double bytes = double(std::filesystem::file_size(path));
    rawRead(path);  // warm the page cache: both runs then measure CPU, not the disk
    double raw = 1e9, parse = 1e9;
    long rssBefore = maxRssKb();
    size_t doubles = 0;
    for (int rep = 0; rep < 3; ++rep) {
        raw = std::min(raw, rawRead(path));
        auto t0 = Clock::now();
        Recording r = readMotiveCsv(path);
        parse = std::min(parse, std::chrono::duration<double>(Clock::now() - t0).count());
        doubles = r.frames.size() * 3;  // frame, time, line
        for (const auto& b : r.bodies) doubles += b.data.size();
        for (const auto& m : r.markers) doubles += m.xyz.size();
    }
    long rssKb = maxRssKb() - rssBefore;
    const double decodedMb = double(doubles) * 8 / 1e6;
    std::printf("take: %.1f MB, %zu decoded values (%.1f MB)\n", bytes / 1e6, doubles, decodedMb);
    std::printf("raw read   : %.3f s  %8.1f MB/s  (baseline)\n", raw, bytes / 1e6 / raw);
    std::printf("parse      : %.3f s  %8.1f MB/s  ratio to raw read %.2fx\n", parse, bytes / 1e6 / parse, parse / raw);
    std::printf("peak memory: %.1f MB = %.2fx the decoded values (target <= 2x)\n", double(rssKb) / 1e3,
                double(rssKb) / 1e3 / decodedMb);
    std::printf("target >= 200 MB/s: %s\n", bytes / 1e6 / parse >= 200 ? "met" : "NOT met");
    return 0;
}
