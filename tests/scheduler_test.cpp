// The parallel, streaming scheduler: the same faces in the same order for every thread count and
// task size, counts as predicted, memory bounded by stages.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "runtime/face_counts.hpp"
#include "runtime/stats.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

TEST(Scheduler, DeliversTheSameFacesInTheSameOrderForEveryThreadCountAndTaskSize) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  for (int g : {0, 1, 5, 7}) {
    const auto reference = test::run_generation(s, g, Unmatched::keep, 1, 8);
    for (int threads : {2, 3})
      for (int units : {1, 2, 5, 64}) {
        SCOPED_TRACE(testing::Message() << "generation " << g << ", threads " << threads << ", units " << units);
        EXPECT_TRUE(test::run_generation(s, g, Unmatched::keep, threads, units) == reference);
      }
  }
}

TEST(Scheduler, StatisticsAreIdenticalForEveryThreadCountAndTaskSize) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  const auto reference = test::run_stats(s, 8, true, 1, 8);
  for (int threads : {2, 4})
    for (int units : {1, 7}) {
      const auto other = test::run_stats(s, 8, true, threads, units);
      for (std::size_t g = 0; g < reference.size(); ++g) {
        SCOPED_TRACE(testing::Message() << "generation " << g << ", threads " << threads << ", units " << units);
        EXPECT_EQ(other[g].faces_by_size, reference[g].faces_by_size);
        EXPECT_EQ(other[g].all_nodes, reference[g].all_nodes);
        for (auto [a, b] : {std::pair{other[g].min_area, reference[g].min_area},
                            {other[g].max_area, reference[g].max_area},
                            {other[g].min_perimeter, reference[g].min_perimeter},
                            {other[g].max_perimeter, reference[g].max_perimeter},
                            {other[g].min_jaggedness, reference[g].min_jaggedness},
                            {other[g].max_jaggedness, reference[g].max_jaggedness}})
          EXPECT_EQ(std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(b));
      }
    }
}

TEST(Scheduler, PredictedCountsEqualOrBoundTheCountsProducedForEveryRuleFileAndExampleUpToGenerationSeven) {
  std::vector<std::filesystem::path> files;
  for (const char* dir : {"rules", "examples"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(test::source_path(dir)))
      if (entry.path().extension() == ".rules") files.push_back(entry.path());
  ASSERT_GE(files.size(), 88u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const Subdivision s = test::compile_file(std::filesystem::relative(path, test::source_path("")).string());
    const auto predicted = predict_counts(s, 7, Unmatched::keep);
    const auto produced = test::run_stats(s, 7, false, 2);
    // Where faces choose by their geometry or by chance, the prediction is a bound, size by size.
    for (int g = 0; g <= 7; ++g) {
      if (!predicted[g].exact) {
        EXPECT_GE(static_cast<std::uint64_t>(predicted[g].faces), produced[g].faces);
        for (int size = 0; size <= kMaxFaceSize; ++size)
          EXPECT_GE(static_cast<std::uint64_t>(predicted[g].by_size[size]), produced[g].faces_by_size[size]);
        continue;
      }
      EXPECT_EQ(static_cast<std::uint64_t>(predicted[g].faces), produced[g].faces);
      for (int size = 0; size <= kMaxFaceSize; ++size)
        EXPECT_EQ(static_cast<std::uint64_t>(predicted[g].by_size[size]), produced[g].faces_by_size[size]);
    }
  }
}

TEST(Scheduler, PredictedCountsOfUnmatchedFacesFollowThePolicy) {
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
      "rule T <A B C> { node m = mid(A, B)  face A m C  face m B C A }\n");
  for (Unmatched unmatched : {Unmatched::keep, Unmatched::drop}) {
    const auto predicted = predict_counts(s, 6, unmatched);
    for (int g = 0; g <= 6; ++g)
      EXPECT_EQ(static_cast<std::uint64_t>(predicted[g].faces), test::run_generation(s, g, unmatched).size());
  }
}

TEST(Scheduler, CountsPastSixtyFourBitsAreExactAndPastOneHundredTwentyEightAreFlagged) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  const auto counts = predict_counts(s, 60, Unmatched::keep);
  EXPECT_FALSE(counts[30].overflow);
  EXPECT_GT(counts[30].faces, Count(1) << 64);
  // The recurrence holds exactly in 128 bits: generation g+1 from generation g.
  const Count tri = counts[30].by_size[3], quad = counts[30].by_size[4], pent = counts[30].by_size[5],
              oct = counts[30].by_size[8];
  EXPECT_EQ(counts[31].by_size[3], 3 * tri + 4 * quad + 5 * pent);
  EXPECT_EQ(counts[31].by_size[4], 3 * tri + 4 * oct);
  EXPECT_EQ(counts[31].by_size[5], 4 * oct);
  EXPECT_EQ(counts[31].by_size[8], quad);
  EXPECT_TRUE(counts[60].overflow);
  EXPECT_EQ(to_string(counts[12].faces, true), "1,193,728,904");
}

// What the child prints before its peak memory.
constexpr std::string_view kPeakPrefix = "peak resident kB: ";

// The peak resident memory of this process since it began, in kB: its VmHWM, which is of its own
// address space. (The rusage of a spawned child is not: posix_spawn's child borrows its parent's
// address space until exec, and its ru_maxrss counts the parent's peak, whatever tests the parent
// ran before.)
long own_peak_memory_kb() {
  const std::string status = test::read_text("/proc/self/status");
  const std::size_t at = status.find("VmHWM:");
  return at == std::string::npos ? -1 : std::stol(status.substr(at + 6));
}

// Runs this test again in a process of its own, with `ANYGEO_IN_CHILD=1` set, and returns the
// peak resident memory it reports (own_peak_memory_kb) in MB, or -1 if the child failed;
// `output` gets what it printed.
long child_peak_memory_mb(std::string& output) {
  const testing::TestInfo& self = *testing::UnitTest::GetInstance()->current_test_info();
  const std::string filter = std::string("--gtest_filter=") + self.test_suite_name() + "." + self.name();
  char* const argv[] = {const_cast<char*>("/proc/self/exe"), const_cast<char*>(filter.c_str()), nullptr};
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) env.push_back(*e);
  std::string in_child = "ANYGEO_IN_CHILD=1";
  env.push_back(in_child.data());
  env.push_back(nullptr);
  test::TempDir dir("child");
  const std::string log = dir.path("output");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv, env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status;
  const bool waited = ::waitpid(pid, &status, 0) == pid;
  output = test::read_text(log);
  const std::size_t at = output.find(kPeakPrefix);
  if (!waited || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || at == std::string::npos) return -1;
  return std::stol(output.substr(at + kPeakPrefix.size())) / 1024;
}

TEST(Scheduler, ADeepRunKeepsOnlyAFewStagesOfFacesInMemory) {
  // Generation 11 is 208 million faces, 9.2 GB of positions; a run that held a whole generation
  // would need more than that. The run is measured in a process of its own, so that its peak is
  // not that of the tests run before it in this one.
  if (std::getenv("ANYGEO_IN_CHILD")) {
    const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
    EXPECT_EQ(test::run_stats(s, 11, false, 2)[11].faces, 207745048u);
    std::printf("%s%ld\n", kPeakPrefix.data(), own_peak_memory_kb());
    return;
  }
  std::string output;
  const long peak_mb = child_peak_memory_mb(output);
  ASSERT_GE(peak_mb, 0) << "the run in a process of its own failed:\n" << output;
  EXPECT_LT(peak_mb, 256);  // the bound the CLI tests set on anygeo-run's own report of generation 11
}

}  // namespace
}  // namespace anygeo
