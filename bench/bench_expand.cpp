// One rule applied to one slice, by the bytecode VM and by the hand-written kernel, for slices of
// 1 to 1024 lanes: what a call costs whatever its size (binding, dispatch, each loop's setup and
// tail) against what each lane costs, which bench_sub43's whole runs mix (most of a run's calls
// are small: a unit's first generations, a level's last slice of each size).
// Calls alternate, medians are printed, in nanoseconds per call and per lane.
//
//   build/bench/bench_expand [repetitions [lanes...]]
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <random>
#include <vector>

#include "api/anygeo.hpp"
#include "bench/measure.hpp"
#include "bench/plugins/bytecode_vm.hpp"
#include "bench/plugins/hand_kernel.hpp"

using namespace anygeo;
using bench::median;

namespace {

// A unit's next-to-last level in bench_sub43's generation 9 has about this many faces.
constexpr std::size_t kLevelFaces = 8192;

// Faces of `size` corners round the origin, jittered, as a level of Subdivision 43 has them.
FaceBatch faces(int size, std::size_t count) {
  FaceBatch batch(size);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> jitter(-0.1f, 0.1f);
  LooseFace face;
  face.corners.resize(static_cast<std::size_t>(size));
  for (std::size_t f = 0; f < count; ++f) {
    for (int c = 0; c < size; ++c)
      face.corners[c] = {std::cos(6.2832f * c / size) + jitter(random), std::sin(6.2832f * c / size) + jitter(random),
                         jitter(random)};
    batch.append(face);
  }
  return batch;
}

// Nanoseconds per call of `expander` on slices of `lanes` faces walked through `in`, their
// children appended to `out` until it holds what a unit's last generation does, as in a run:
// the inputs come from a level larger than L2, the children go to fresh lanes.
double time_calls(Expander& expander, const RuleProgram& rule, const FaceBatch& in, std::size_t lanes, Level& out) {
  const int calls = static_cast<int>(std::max<std::size_t>(16, 65536 / lanes));
  std::size_t at = 0;
  out.clear();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) {
    if (at + lanes > in.count()) {
      at = 0;
      out.clear();
    }
    expander.expand(rule, in, at, lanes, 5, FaceAttributes{}, out);
    at += lanes;
  }
  return bench::seconds_since(start) * 1e9 / calls;
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 11;
  std::vector<std::size_t> slices{1, 4, 16, 64, 256, 1024};
  if (argc > 2) slices.clear();
  for (int k = 2; k < argc; ++k) slices.push_back(std::min<std::size_t>(kVectorLanes, std::atoi(argv[k])));
  const Compilation<Program> compiled = compile_file(std::string(ANYGEO_SOURCE_DIR) + "/rules/q12_t9_p2_o10.rules");
  if (!compiled.value) {
    fmt::print(stderr, "{}", compiled.text);
    return 1;
  }
  const Subdivision& sub = compiled.value->subdivision();
  const std::unique_ptr<Expander> vm = bench::bytecode_vm(sub);
  bench::HandKernel hand(sub);
  fmt::print("One slice through one rule, {} alternating repetitions, medians\n", repetitions);
  fmt::print("{:<5} {:>6} {:>11} {:>11} {:>12} {:>12} {:>8}\n", "rule", "lanes", "vm ns", "hand ns", "vm ns/lane",
             "hand ns/lane", "vm/hand");
  for (int size : {3, 4, 5, 8}) {
    const RuleProgram& rule = *sub.rule(size);
    const FaceBatch in = faces(size, kLevelFaces);
    Level out;
    for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s) out[s].reserve(kLevelFaces * 8);
    for (std::size_t lanes : slices) {
      std::vector<double> a, b;
      for (int r = 0; r <= repetitions; ++r) {
        const double ta = time_calls(*vm, rule, in, lanes, out), tb = time_calls(hand, rule, in, lanes, out);
        if (r == 0) continue;  // the first warms the children's pages
        a.push_back(ta);
        b.push_back(tb);
      }
      const auto n = static_cast<double>(lanes);
      fmt::print("{:<5} {:>6} {:>11.0f} {:>11.0f} {:>12.2f} {:>12.2f} {:>8.3f}\n", rule.name, lanes, median(a),
                 median(b), median(a) / n, median(b) / n, median(a) / median(b));
    }
  }
}
