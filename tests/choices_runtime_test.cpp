// The runtime of rules that choose: guards, labels, keep and chance, partitioned over a slice's
// lanes. The subdivisions are compiled from today's syntax with guards and labels set by hand
// (bench/plugins/hand_guards.hpp), as the front end's compiler would set them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "bench/plugins/hand_guards.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

using bench::GuardInput;

const Subdivision& sub43() {
  static const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  return s;
}

std::uint32_t rule_of_size(const Subdivision& s, int size) { return s.rules_for_size[size].at(0); }

// Every face of `generation` as delivered, with its rule: what a file written from it holds.
struct Delivered {
  std::vector<test::FaceRecord> records;
  std::vector<std::uint32_t> rules;
  bool operator==(const Delivered&) const = default;
};

Delivered deliver(const Subdivision& s, int generation, RunOptions options = {}) {
  options.generations = generation;
  if (options.threads == 0) options.threads = 1;
  test::CollectSink sink(generation);
  test::run_vm(s, options, sink);
  Delivered out;
  for (const auto& f : sink.faces) {
    out.records.push_back(f.record);
    out.rules.push_back(f.rule);
  }
  return out;
}

std::size_t made_by(const Delivered& d, std::uint32_t rule) {
  return static_cast<std::size_t>(std::count(d.rules.begin(), d.rules.end(), rule));
}

// A copy of `rule` that only a label reaches.
std::uint32_t add_copy(Subdivision& s, std::uint32_t rule, const std::string& name) {
  RuleProgram copy = s.rules[rule];
  copy.id = static_cast<std::uint32_t>(s.rules.size());
  copy.name = name;
  s.rules.push_back(std::move(copy));
  return s.rules.back().id;
}

// Every child of `rule` of `size` corners sent to `target`.
void label_children(Subdivision& s, std::uint32_t rule, int size, std::uint32_t target) {
  RuleProgram& r = s.rules[rule];
  std::size_t k = 0;
  for (std::size_t pc = 0; pc < r.code.size(); pc += instruction_length(static_cast<Op>(r.code[pc]), &r.code[pc + 1]))
    if (static_cast<Op>(r.code[pc]) == Op::EMIT && static_cast<int>(r.code[pc + 1]) == size)
      r.children.at(k++).target = target;
    else if (static_cast<Op>(r.code[pc]) == Op::EMIT)
      ++k;
  s.attributes.targets = true;
}

void expect_counts_as_run(const Subdivision& s, int generations, Unmatched unmatched, bool exact) {
  const auto predicted = predict_counts(s, generations, unmatched);
  for (int g = 0; g <= generations; ++g) {
    SCOPED_TRACE(testing::Message() << "generation " << g);
    const Delivered d = deliver(s, g, RunOptions{g, unmatched});
    EXPECT_EQ(predicted[g].exact, exact || g == 0);
    if (exact)
      EXPECT_EQ(static_cast<std::uint64_t>(predicted[g].faces), d.records.size());
    else
      EXPECT_GE(static_cast<std::uint64_t>(predicted[g].faces), d.records.size());
  }
}

TEST(ChoicesRuntime, AGuardThatAlwaysHoldsGivesTheUnguardedOutputBitForBit) {
  const Subdivision guarded = bench::with_generation_guards(sub43());
  for (int g : {1, 4, 6}) {
    SCOPED_TRACE(testing::Message() << "generation " << g);
    EXPECT_TRUE(deliver(guarded, g) == deliver(sub43(), g));
  }
  const auto a = test::run_stats(guarded, 6), b = test::run_stats(sub43(), 6);
  for (int g = 0; g <= 6; ++g) EXPECT_EQ(a[g].all_nodes, b[g].all_nodes);
}

TEST(ChoicesRuntime, ARandomSplitSendsEachFaceToExactlyOneOfTwoCopiesOfARuleReproducibly) {
  const Subdivision split = bench::with_random_split(sub43());
  const Delivered plain = deliver(sub43(), 6);
  const Delivered chosen = deliver(split, 6);
  // The copies make the same faces, so each face expanded once gives the plain run's faces.
  EXPECT_EQ(test::sorted(chosen.records), test::sorted(plain.records));
  const std::uint32_t q = rule_of_size(sub43(), 4);
  const std::uint32_t q_other = split.rules_for_size[4].at(1);
  const std::size_t by_q = made_by(chosen, q), by_other = made_by(chosen, q_other);
  EXPECT_EQ(by_q + by_other, made_by(plain, q));
  EXPECT_GT(by_q, made_by(plain, q) * 4 / 10);
  EXPECT_GT(by_other, made_by(plain, q) * 4 / 10);
  EXPECT_TRUE(deliver(split, 6) == chosen);
  const auto a = test::run_stats(split, 6), b = test::run_stats(sub43(), 6);
  for (int g = 0; g <= 6; ++g) EXPECT_EQ(a[g].all_nodes, b[g].all_nodes);
}

// A quad taken by its rule only by chance, carried otherwise: the output depends on the seed.
Subdivision chance_quads() {
  Subdivision s = sub43();
  bench::set_guard(s, rule_of_size(s, 4), GuardInput::random, Op::LT, 0.5f);
  return s;
}

TEST(ChoicesRuntime, OutputWithRandomRulesIsTheSameForEveryThreadCountAndTaskSize) {
  for (const Subdivision& s : {bench::with_random_split(sub43()), chance_quads()}) {
    const Delivered reference = deliver(s, 7, RunOptions{7, Unmatched::keep, 1, 1});
    for (int threads : {1, 2, 3})
      for (int units : {1, 3}) {
        SCOPED_TRACE(testing::Message() << "threads " << threads << ", units " << units);
        EXPECT_TRUE(deliver(s, 7, RunOptions{7, Unmatched::keep, threads, units}) == reference);
      }
  }
}

TEST(ChoicesRuntime, TheSeedChangesTheOutputAndTheSameSeedReproducesIt) {
  const Subdivision s = chance_quads();
  RunOptions seeded{5};
  seeded.seed = 12345;
  const Delivered zero = deliver(s, 5), other = deliver(s, 5, seeded);
  EXPECT_FALSE(other == zero);
  EXPECT_TRUE(deliver(s, 5, seeded) == other);
  EXPECT_TRUE(deliver(s, 5) == zero);
}

TEST(ChoicesRuntime, AKeptFaceSurvivesDropUnmatchedUnchanged) {
  Subdivision s = sub43();
  const std::uint32_t o = rule_of_size(s, 8);
  label_children(s, o, 4, kKept);  // O10's quads stay as they are
  const int quads = s.rules[o].children_by_size[4];
  ASSERT_GT(quads, 0);
  // Generation 1 holds one octagon (made from the start quad); its quads are kept from generation 2 on.
  const Delivered two = deliver(s, 2, RunOptions{2, Unmatched::drop});
  const Delivered five = deliver(s, 5, RunOptions{5, Unmatched::drop});
  std::vector<test::FaceRecord> kept_two, kept_five;
  for (std::size_t f = 0; f < two.records.size(); ++f)
    if (two.rules[f] == o && two.records[f][0] == 4) kept_two.push_back(two.records[f]);
  for (std::size_t f = 0; f < five.records.size(); ++f)
    if (five.rules[f] == o && five.records[f][0] == 4) kept_five.push_back(five.records[f]);
  EXPECT_FALSE(kept_two.empty());
  // Every quad O10 made in generation 2 is still there in generation 5, bit for bit.
  for (const auto& q : kept_two) EXPECT_NE(std::find(kept_five.begin(), kept_five.end(), q), kept_five.end());
  expect_counts_as_run(s, 6, Unmatched::drop, true);
}

TEST(ChoicesRuntime, LabelsRouteChildrenToTheirRuleAndCountsStayExact) {
  Subdivision s = sub43();
  const std::uint32_t q = rule_of_size(s, 4), t = rule_of_size(s, 3);
  const std::uint32_t q_label = add_copy(s, q, "QLabelled");
  label_children(s, t, 4, q_label);  // T9's quads go to the copy; other quads to Q12
  const Delivered plain = deliver(sub43(), 5), labelled = deliver(s, 5);
  EXPECT_EQ(test::sorted(labelled.records), test::sorted(plain.records));
  EXPECT_GT(made_by(labelled, q_label), 0u);
  EXPECT_EQ(made_by(labelled, q_label) + made_by(labelled, q), made_by(plain, q));
  expect_counts_as_run(s, 6, Unmatched::keep, true);
}

TEST(ChoicesRuntime, AnUnmatchedFaceKeepsItsLabelAndIsOfferedItAgainNextGeneration) {
  Subdivision s = sub43();
  const std::uint32_t q = rule_of_size(s, 4), o = rule_of_size(s, 8);
  const std::uint32_t late = add_copy(s, q, "Late");
  bench::set_guard(s, late, GuardInput::generation, Op::GE, 3);
  label_children(s, o, 4, late);  // O10's quads (made in generation 2) wait for generation 3
  const auto quads_of_o = static_cast<std::size_t>(s.rules[o].children_by_size[4]);
  const Delivered three = deliver(s, 3), four = deliver(s, 4);
  // In generation 3 the labelled quads are carried, still O10's; in 4 the copy has taken them.
  int children = 0;
  for (int c : s.rules[q].children_by_size) children += c;
  EXPECT_EQ(made_by(four, late), quads_of_o * static_cast<std::size_t>(children));
  EXPECT_EQ(made_by(three, late), 0u);
  EXPECT_GT(made_by(four, late), 0u);
  expect_counts_as_run(s, 6, Unmatched::keep, true);
  expect_counts_as_run(s, 6, Unmatched::drop, true);
}

TEST(ChoicesRuntime, CountsAreExactWithGenerationGuardsAndBoundsMarkedSoWithAreaGuards) {
  expect_counts_as_run(bench::with_generation_guards(sub43()), 6, Unmatched::keep, true);
  Subdivision area = sub43();
  bench::set_guard(area, rule_of_size(area, 4), GuardInput::area, Op::GT, 0.01f);
  expect_counts_as_run(area, 6, Unmatched::keep, false);
  expect_counts_as_run(chance_quads(), 6, Unmatched::drop, false);
  // A face no rule may take for sure is a bound too, even where none goes unmatched.
  expect_counts_as_run(bench::with_random_split(sub43()), 5, Unmatched::keep, false);
}

// A bound adds up a face's possible rules no more than it must: each face's subtree is the larger
// of its rules' subtrees, so a guard that always holds, or a split between rules that make alike,
// is bounded by exactly the faces and corners the run makes (and is still marked a bound).
TEST(ChoicesRuntime, TheBoundOfAChoiceIsItsLargestOutcomeNotTheSumOfAll) {
  const auto plain = predict_counts(sub43(), 6, Unmatched::keep);
  for (const Subdivision& chosen : {bench::with_random_guards(sub43()), bench::with_random_split(sub43())}) {
    const auto bound = predict_counts(chosen, 6, Unmatched::keep);
    for (int g = 0; g <= 6; ++g) {
      EXPECT_EQ(bound[g].faces, plain[g].faces) << "generation " << g;
      EXPECT_EQ(bound[g].corners, plain[g].corners) << "generation " << g;
      EXPECT_EQ(bound[g].exact, g == 0);
      // Each size's bound is the most of that size alone, which a carried face may be.
      for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
        EXPECT_GE(bound[g].by_size[size], plain[g].by_size[size]);
    }
  }
  // A cell either opens into four frames kept for good, or splits into four cells: the bound is
  // the cells' four a generation, not the frames' and the cells' eight.
  const Subdivision weathered = test::compile_file("examples/choices/weathered.rules");
  const auto bound = predict_counts(weathered, 6, Unmatched::keep);
  EXPECT_EQ(bound[6].faces, 4096u);
  EXPECT_LT(test::run_stats(weathered, 6).back().faces, 4096u);
}

// Where no guard decides by the generation alone, each generation's bound comes from one pass down
// the depths; a guard of the generation makes each walk back from its own generation. A rule of
// a size that never occurs, with such a guard, switches the second way on without changing what
// the file makes: both give the same bounds, generation by generation.
TEST(ChoicesRuntime, BoundsAreTheSameFromOnePassDownAsFromAWalkBackForEachGeneration) {
  const std::string rules =
      "rule Q <A B C D> when random < 0.3 { node m = centroid(A, B, C, D)  face A B m  face B C m  face C D m  face D "
      "A m }\n"
      "rule Q2 <A B C D> when area > 0.01 { node ab = mid(A, B)  node cd = mid(C, D)  face A ab cd D  face ab B C cd "
      "}\n"
      "rule T <A B C> when random(2) < 0.5 or index == 1 { node m = centroid(A, B, C)  face A B m  face B C m -> L  "
      "face C A m -> keep }\n"
      "rule L <A B C> when random < 0.7 { node ab = mid(A, B)  face A ab C  face ab B C }\n";
  const std::string never = "rule Never <A B C D E F G> when generation >= 0 { face A B C }\n";
  const auto down = predict_counts(test::compile_text(rules), 14, Unmatched::keep);
  const auto back = predict_counts(test::compile_text(rules + never), 14, Unmatched::keep);
  for (int g = 0; g <= 14; ++g) {
    EXPECT_EQ(down[g].exact, g == 0);
    EXPECT_EQ(down[g].faces, back[g].faces) << "generation " << g;
    EXPECT_EQ(down[g].corners, back[g].corners) << "generation " << g;
    EXPECT_EQ(down[g].by_size, back[g].by_size) << "generation " << g;
  }
  EXPECT_GT(down[14].faces, 50000u);  // a bound of some size, over four rules and both kinds of guard
}

// The scheduler sizes its stages by the bound: a file whose guarded rule stops (an opening kept
// for good) still has units to share among threads, as the file without the guard has.
TEST(ChoicesRuntime, TheStagesOfAFileWhoseChoicesStopAreSizedByItsLargestOutcome) {
  const Subdivision weathered = test::compile_file("examples/choices/weathered.rules");
  const Scheduler scheduler(
      weathered, [&] { return std::make_unique<Vm>(weathered); }, RunOptions{10},
      predict_counts(weathered, scheduled_generations(10), Unmatched::keep, /*means=*/false));
  EXPECT_LT(scheduler.stage_depth(), 10);
  EXPECT_GT(scheduler.slice().total, 1u);
}

// Labels, keep, drop and rules for any polygon are known before the run; only guards may not be.
// Whether the counts' recurrence says a run of `generations` may carry a face as it was.
bool may_carry(const Subdivision& s, int generations, Unmatched unmatched) {
  return predict_counts(s, generations, unmatched).back().carried;
}

// A face kept for good, or left by its guards, is carried into later generations as it was: it
// says the generation it was made in, and is a face of that generation's own run.
TEST(ChoicesRuntime, AFaceCarriedIntoLaterGenerationsSaysTheGenerationItWasMadeIn) {
  for (const auto& [file, last] :
       {std::pair{"examples/choices/framed_centre.rules", 5}, std::pair{"examples/choices/adaptive.rules", 8}}) {
    SCOPED_TRACE(file);
    const Subdivision s = test::compile_file(file);
    ASSERT_TRUE(may_carry(s, last, Unmatched::keep));
    RunOptions options;
    options.generations = last;
    options.threads = 2;
    options.units_per_task = 1;
    test::CollectSink sink(last);
    test::run_vm(s, options, sink);
    std::map<std::uint32_t, std::vector<test::FaceRecord>> runs;  // by generation: its run's faces, sorted
    std::size_t carried = 0;
    for (const auto& face : sink.faces) {
      ASSERT_LE(face.generation_made, static_cast<std::uint32_t>(last));
      if (face.generation_made == static_cast<std::uint32_t>(last)) continue;
      ++carried;
      if (!runs.count(face.generation_made))
        runs[face.generation_made] = test::sorted(test::run_generation(s, static_cast<int>(face.generation_made)));
      EXPECT_TRUE(std::binary_search(runs[face.generation_made].begin(), runs[face.generation_made].end(), face.record))
          << "a face said to be of generation " << face.generation_made << " is not in its run";
    }
    EXPECT_GT(carried, 0u);
    EXPECT_GE(runs.size(), file == std::string("examples/choices/adaptive.rules") ? 3u : 1u);
  }
  // A file for the seed's model carries no face: its batches keep no more than they did; nor does
  // a split whose chains all end in a rule without a guard.
  EXPECT_FALSE(may_carry(sub43(), 12, Unmatched::keep));
  EXPECT_FALSE(may_carry(bench::with_random_split(sub43()), 12, Unmatched::keep));
  EXPECT_FALSE(may_carry(bench::with_generation_guards(sub43()), 12, Unmatched::keep));
}

// A start face of a size that no rule takes is carried through every generation: it says it was
// made in generation 0 (unless unmatched faces are dropped, when nothing is carried).
TEST(ChoicesRuntime, AStartFaceThatNoRuleTakesSaysItWasMadeInGenerationZero) {
  const Subdivision s = test::compile_text(
      "start {\n  face (0, 0, 0) (1, 0, 0) (1, 1, 0) (0, 1, 0)\n  face (2, 0, 0) (3, 0, 0) (2, 1, 0)\n}\n"
      "rule Q <A B C D> {\n  node m = centroid(A, B, C, D)\n  face A B m\n  face B C D m\n}\n");
  EXPECT_TRUE(may_carry(s, 3, Unmatched::keep));
  EXPECT_FALSE(may_carry(s, 3, Unmatched::drop));
  EXPECT_FALSE(may_carry(s, 0, Unmatched::keep));
  RunOptions options;
  options.generations = 3;
  test::CollectSink sink(3);
  test::run_vm(s, options, sink);
  // Each generation the quad makes a triangle, carried from then on, and a quad divided again.
  std::map<std::uint32_t, std::size_t> by_made;
  for (const auto& face : sink.faces) {
    ++by_made[face.generation_made];
    EXPECT_EQ(face.rule == kStartShape, face.generation_made == 0);
  }
  EXPECT_EQ(by_made, (std::map<std::uint32_t, std::size_t>{{0, 1}, {1, 1}, {2, 1}, {3, 2}}));
}

TEST(ChoicesRuntime, CountsOfEveryFileWithoutGuardsAreExact) {
  for (const char* dir : {"rules", "examples"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(test::source_path(dir)))
      if (entry.path().extension() == ".rules") {
        SCOPED_TRACE(entry.path().string());
        const Subdivision s =
            test::compile_file(std::filesystem::relative(entry.path(), test::source_path("")).string());
        if (std::any_of(s.rules.begin(), s.rules.end(), [](const RuleProgram& r) { return r.guarded(); })) continue;
        EXPECT_TRUE(predict_counts(s, 8, Unmatched::keep).back().exact);
      }
}

TEST(ChoicesRuntime, NonFiniteFacesAreCountedByRuleProgramWhateverTheirNumber) {
  const Subdivision split = bench::with_random_split(sub43());
  const auto stats = test::run_stats(split, 3);
  for (const GenerationStats& g : stats) EXPECT_EQ(g.non_finite_by_rule.size(), split.rules.size() + 1);
}

}  // namespace
}  // namespace anygeo
