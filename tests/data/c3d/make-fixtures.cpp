// Writes the C3D seed fixtures of this folder (fuzz corpus, `info` examples) with the tests' writer:
//   g++ -std=c++17 -Itests/model tests/data/c3d/make-fixtures.cpp -o /tmp/mk && /tmp/mk tests/data/c3d
#include "c3d_writer.h"
#include <cmath>
using namespace nss::test;
C3dSpec base(int proc, bool floats, size_t frames) {
  C3dSpec s; s.processor = proc; s.floats = floats; s.labels = {"Cup:1","Cup:2","Hand:1"}; s.first = 705;
  for (size_t f = 0; f < frames; ++f) { std::vector<std::array<float,4>> row;
    for (int k = 0; k < 3; ++k) row.push_back({float(100*std::cos(0.1*f+k)), float(100*std::sin(0.1*f+k)), float(500+20*k), (k==1 && f%4==0) ? -1.f : 1.f});
    s.data.push_back(row);} return s; }
int main(int, char** argv) {
  std::string d = argv[1];
  saveC3d(d + "/intel_float.c3d", base(84, true, 12));
  saveC3d(d + "/dec_int_analog.c3d", [] { auto s = base(85, false, 10); s.analogChannels = 2; s.analogSamples = 3; return s; }());
  saveC3d(d + "/mips_float.c3d", base(86, true, 8));
  saveC3d(d + "/cut_short.c3d", [] { auto s = base(84, true, 40); s.framesWritten = 7; return s; }());
  saveC3d(d + "/data_start_disagrees.c3d", [] { auto s = base(85, true, 6); s.dataStartParameter = 0; return s; }());
  saveC3d(d + "/rotation.c3d", [] { auto s = base(84, true, 5); s.rotationLabels = {"pelvis_4X4"};
    for (int f = 0; f < 5; ++f) { std::array<float,17> m{}; m[0]=m[5]=m[10]=m[15]=1; m[12]=float(f); m[16]=0.5f; s.rotations.push_back({m}); } return s; }());
}
