// The public API as a front end uses it: compiling into structured diagnostics, planning a run
// and executing it into a caller's sinks with progress, cancellation and a face limit, executing
// a plan again, checking.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <stdexcept>
#include <vector>

#include "api/anygeo.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

const std::string kSub43 = "rules/q12_t9_p2_o10.rules";

// Faces by generation, from what a caller's own sink received.
std::vector<std::uint64_t> faces_by_generation(const test::CollectSink& sink) {
  std::vector<std::uint64_t> faces;
  for (const auto& f : sink.faces) {
    if (static_cast<std::size_t>(f.generation) >= faces.size()) faces.resize(f.generation + 1);
    ++faces[f.generation];
  }
  return faces;
}

Program compiled(const std::string& relative) {
  Compilation<Program> c = compile_file(test::source_path(relative));
  EXPECT_TRUE(c.value) << c.text;
  return *c.value;
}

TEST(Api, AnErrorInAnImportedFileComesAsDataWithItsImportChainAndAsTheCommandLinesText) {
  const std::string name = "import_error_inside.rules";
  const std::string text = test::read_text(test::source_path("tests/diagnostics/" + name));
  const auto reader = test::files_under("tests/diagnostics");
  const Compilation<Program> c = compile_text(name, text, {}, reader);
  EXPECT_FALSE(c.value);
  EXPECT_EQ(c.errors, 1u);
  EXPECT_EQ(c.text, test::diagnostics_of(name, text, {}, reader));
  ASSERT_EQ(c.diagnostics.size(), 1u);
  const DiagnosticRecord& d = c.diagnostics[0];
  EXPECT_EQ(d.severity, Severity::error);
  EXPECT_EQ(d.at.file, "imports/broken.rules");
  EXPECT_EQ(d.at.line, 3u);
  EXPECT_EQ(d.at.column, 19u);
  EXPECT_EQ(d.end_column, 22u);  // past "Bee"
  EXPECT_EQ(d.message, "unknown name 'Bee'");
  ASSERT_EQ(d.imported_from.size(), 2u);
  EXPECT_EQ(d.imported_from[0].file, "imports/outer.rules");
  EXPECT_EQ(d.imported_from[1].file, name);
  EXPECT_EQ(d.imported_from[1].line, 2u);
}

TEST(Api, NotesBelongToTheErrorBeforeThem) {
  const Compilation<Program> c =
      compile_text("t.rules", "rule T <A B C> { face A B C }\nexpect rule T { 1 triangle, 2 triangles }\n");
  ASSERT_EQ(c.diagnostics.size(), 1u) << c.text;
  ASSERT_EQ(c.diagnostics[0].notes.size(), 1u);
  EXPECT_EQ(c.diagnostics[0].notes[0].message, "counted here");
  EXPECT_EQ(c.diagnostics[0].notes[0].severity, Severity::note);
}

TEST(Api, ACallersSinkReceivesEveryGenerationAndTheStatisticsAgree) {
  const Program program = compiled(kSub43);
  RunSettings settings;
  settings.generations = 5;
  test::CollectSink sink;
  const RunReport report = run(program, settings, &sink);
  const auto predicted = predict(program, settings);
  const auto received = faces_by_generation(sink);
  ASSERT_EQ(received.size(), 6u);
  for (int g = 0; g <= 5; ++g) {
    EXPECT_EQ(received[g], static_cast<std::uint64_t>(predicted[g].faces));
    EXPECT_EQ(report.generations[g].faces, received[g]);
  }
  EXPECT_EQ(report.generations[5].faces, 5752u);
  EXPECT_FALSE(report.cancelled);
}

TEST(Api, ProgressCountsTheLastGenerationUpToItsTotal) {
  const Program program = compiled(kSub43);
  RunSettings settings;
  settings.generations = 8;
  std::uint64_t last_done = 0, last_total = 0, calls = 0;
  settings.progress = [&](std::uint64_t done, std::uint64_t total) {
    EXPECT_GE(done, last_done);
    last_done = done;
    last_total = total;
    ++calls;
  };
  run(program, settings);
  EXPECT_GT(calls, 1u);
  EXPECT_EQ(last_total, 1101704u);
  EXPECT_EQ(last_done, last_total);
}

// Chance opens 18% of the cells, and an opening stops, so the bound (every cell subdivided) is
// about four times what the run makes: the estimate starts at the mean over seeds, follows the run
// once a tenth of it is done, and ends at what it made.
TEST(Api, ProgressOfARunThatChoosesEstimatesItsTotalFromTheShareWalkedAndEndsAtTheFacesMade) {
  const Program program = compiled("examples/choices/weathered.rules");
  RunSettings settings;
  settings.generations = 10;
  settings.measure = false;
  const std::uint64_t bound = static_cast<std::uint64_t>(plan(program, settings).counts().faces);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> calls;  // (done, total)
  settings.progress = [&](std::uint64_t done, std::uint64_t total) { calls.emplace_back(done, total); };
  const RunReport report = run(program, settings);
  const std::uint64_t made = report.generations.back().faces;
  ASSERT_GT(calls.size(), 10u);
  ASSERT_LT(made, bound / 3) << "the bound should be loose here, or this test shows nothing";
  for (const auto& [done, total] : calls) {
    EXPECT_GE(total, done);
    EXPECT_LE(total, bound);
  }
  EXPECT_EQ(calls.back().first, made);
  EXPECT_EQ(calls.back().second, made);
  // The first calls say the mean, which this seed's run is within a tenth of; from halfway on,
  // each estimate is within a tenth of the faces made (the bound is nearly four times them).
  const double mean = predict(program, settings).back().expected.value().faces;
  EXPECT_EQ(calls.front().second, static_cast<std::uint64_t>(std::ceil(mean)));
  EXPECT_NEAR(mean, static_cast<double>(made), 0.1 * static_cast<double>(made));
  for (std::size_t i = calls.size() / 2; i < calls.size(); ++i)
    EXPECT_NEAR(static_cast<double>(calls[i].second), static_cast<double>(made), 0.1 * static_cast<double>(made))
        << "call " << i << " of " << calls.size() << ": " << calls[i].first << " done";
}

// A facade's total is its panels': the panels run, the estimate of the one running, and the
// estimates of those to come (a mean where chance decides, else the count); at the end, the faces
// made.
TEST(Api, ProgressOfAFacadeAddsItsPanelsAndEndsAtTheFacesMade) {
  const Compilation<Facade> facade =
      compile_facade_text("two.facade", "columns 3 of 1\nrows 1 of 1\npanel all use \"" +
                                            test::source_path("examples/choices/weathered.rules") +
                                            "\" generation 9\npanel columns 2 use \"" + test::source_path(kSub43) +
                                            "\" generation 6\n");
  ASSERT_TRUE(facade.value) << facade.text;
  RunSettings settings;
  settings.measure = false;
  const std::uint64_t bound = static_cast<std::uint64_t>(plan(*facade.value, settings).counts().faces);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> calls;  // (done, total)
  settings.progress = [&](std::uint64_t done, std::uint64_t total) { calls.emplace_back(done, total); };
  const RunReport report = run(*facade.value, settings);
  ASSERT_GT(calls.size(), 3u);
  // The weathered panels' means are well below their bounds, and near what their seeds make (a
  // seed's count of generation 9 is within about a tenth of the mean).
  EXPECT_LT(calls.front().second, bound * 0.9);
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_GE(calls[i].second, calls[i].first);
    EXPECT_LE(calls[i].second, bound);
    if (i > 0) {
      EXPECT_GE(calls[i].first, calls[i - 1].first);
    }
  }
  EXPECT_LT(report.faces, bound);
  EXPECT_NEAR(static_cast<double>(calls.front().second), static_cast<double>(report.faces),
              0.25 * static_cast<double>(report.faces));
  EXPECT_EQ(calls.back().first, report.faces);
  EXPECT_EQ(calls.back().second, report.faces);
}

TEST(Api, ACancelledRunStopsEarlyAndSaysSo) {
  const Program program = compiled(kSub43);
  std::atomic<bool> cancel = false;
  RunSettings settings;
  settings.generations = 10;
  settings.threads = 2;
  settings.cancel = &cancel;
  settings.progress = [&](std::uint64_t, std::uint64_t) { cancel = true; };  // after the first task
  test::CollectSink sink(10);
  const RunReport report = run(program, settings, &sink);
  EXPECT_TRUE(report.cancelled);
  EXPECT_GT(sink.faces.size(), 0u);
  EXPECT_LT(sink.faces.size(), 36000000u / 10);  // generation 10 has 35,958,128 faces
}

TEST(Api, TheFaceLimitRefusesARunBeforeAnyWork) {
  const Program program = compiled(kSub43);
  RunSettings settings;
  settings.generations = 6;
  settings.max_faces = 1000;
  test::CollectSink sink;
  try {
    run(program, settings, &sink);
    FAIL() << "no FaceLimitError";
  } catch (const FaceLimitError& e) {
    EXPECT_EQ(e.subject, "generation 6");
    EXPECT_EQ(e.faces, Count(33560));
    EXPECT_EQ(e.limit, 1000u);
    EXPECT_STREQ(e.what(), "generation 6 has 33,560 faces, more than the limit of 1,000");
    EXPECT_FALSE(e.expected);
  }
  EXPECT_TRUE(sink.faces.empty());
}

// Refused by the bound where chance decides, a run says the mean too, so that the limit can be
// set knowing what a seed will likely make; a facade says the sum of its panels'.
TEST(Api, TheFaceLimitOfARunThatChanceDecidesSaysTheMeanBesideTheBound) {
  RunSettings settings;
  settings.generations = 9;
  settings.max_faces = 1000;
  try {
    run(compiled("examples/choices/weathered.rules"), settings);
    FAIL() << "no FaceLimitError";
  } catch (const FaceLimitError& e) {
    EXPECT_TRUE(e.bound);
    EXPECT_EQ(e.faces, Count(262144));
    ASSERT_TRUE(e.expected);
    EXPECT_NEAR(*e.expected, 86000, 500);
    EXPECT_STREQ(e.what(),
                 "generation 9 may have up to 262,144 faces (about 86,000 by the mean over seeds), more than "
                 "the limit of 1,000");
  }
  const Compilation<Facade> facade =
      compile_facade_text("two.facade", "columns 2 of 1\nrows 1 of 1\npanel all use \"" +
                                            test::source_path("examples/choices/weathered.rules") +
                                            "\" generation 9\npanel columns 2 use \"" + test::source_path(kSub43) +
                                            "\" generation 6\n");
  ASSERT_TRUE(facade.value) << facade.text;
  const Plan refused = plan(*facade.value, settings);
  ASSERT_TRUE(refused.refusal()) << "no FaceLimitError";
  const FaceLimitError& e = *refused.refusal();
  EXPECT_EQ(e.faces, Count(262144 + 33560));
  ASSERT_TRUE(e.expected);
  EXPECT_NEAR(*e.expected, 86000 + 33560, 500);  // the weathered panel's mean, and the other's count
}

TEST(Api, APlanExecutesAgainWithTheSameResult) {
  const Program program = compiled(kSub43);
  RunSettings settings;
  settings.generations = 6;
  Plan p = plan(program, settings);
  const RunReport first = execute(p), second = execute(p);
  EXPECT_EQ(p.counts().faces, Count(33560));
  EXPECT_EQ(first.generations.back().faces, second.generations.back().faces);
  EXPECT_EQ(first.generations.back().min_area, second.generations.back().min_area);
  EXPECT_EQ(first.generations.back().all_nodes, 78569u);
}

TEST(Api, APlanSaysWhatTheRunWillMakeBeforeAnyFaceIsMade) {
  const Program program = compiled(kSub43);
  RunSettings settings;
  settings.generations = 6;
  const Plan p = plan(program, settings);
  EXPECT_FALSE(p.is_facade());
  EXPECT_EQ(p.generation(), 6);
  EXPECT_TRUE(p.counts().exact);
  EXPECT_EQ(p.counts().faces, Count(33560));
  const std::vector<PredictedCounts> by_generation = p.counts_by_generation();
  ASSERT_EQ(by_generation.size(), 7u);
  EXPECT_EQ(by_generation[0].faces, Count(1));  // the start shape, one quad
  EXPECT_EQ(by_generation[6].faces, p.counts().faces);
  // Past the run, from the counts the plan predicted for its stages, and past those, predicted then.
  EXPECT_EQ(p.counts_by_generation(9).back().faces, Count(6298648));
  RunSettings deep;
  deep.generations = 30;
  EXPECT_EQ(p.counts_by_generation(30).back().faces, predict(program, deep).back().faces);
  EXPECT_FALSE(p.refusal());
  ASSERT_TRUE(p.mesh());
  EXPECT_EQ(p.mesh()->faces, 33560u);
  EXPECT_EQ(p.mesh()->corners, static_cast<std::uint64_t>(p.counts().corners));
  EXPECT_DOUBLE_EQ(p.file_size(Format::ply).bytes,
                   static_cast<double>(p.counts().corners) * bytes_per_corner(Format::ply));
  EXPECT_FALSE(p.file_size(Format::ply).expected_bytes);
  EXPECT_EQ(p.rule_names(), program.rule_names());
  EXPECT_EQ(p.title(), program.name() + ", generation 6, 33,560 faces");
  EXPECT_TRUE(p.panels().empty());
}

TEST(Api, APlanOfARunThatChanceDecidesHasTheBoundTheMeanAndNoMeshCounts) {
  RunSettings settings;
  settings.generations = 9;
  const Plan p = plan(compiled("examples/choices/weathered.rules"), settings);
  EXPECT_FALSE(p.counts().exact);
  EXPECT_EQ(p.counts().faces, Count(262144));
  ASSERT_TRUE(p.counts().expected);
  EXPECT_NEAR(p.counts().expected->faces, 86000, 500);
  EXPECT_FALSE(p.mesh()) << "a bound is no vertex count";
  ASSERT_TRUE(p.file_size(Format::obj).expected_bytes);
  EXPECT_LT(*p.file_size(Format::obj).expected_bytes, p.file_size(Format::obj).bytes);
}

TEST(Api, APlanPastTheFaceLimitSaysSoAndExecutingItThrowsBeforeAnyWork) {
  RunSettings settings;
  settings.generations = 9;
  settings.max_faces = 1000;
  Plan p = plan(compiled(kSub43), settings);
  ASSERT_TRUE(p.refusal());
  EXPECT_STREQ(p.refusal()->what(), "generation 9 has 6,298,648 faces, more than the limit of 1,000");
  test::CollectSink sink;
  EXPECT_THROW(execute(p, {&sink}), FaceLimitError);
  EXPECT_TRUE(sink.faces.empty());
}

TEST(Api, ExecutingIntoTwoOutputsGivesEachTheFacesOfOneRun) {
  RunSettings settings;
  settings.generations = 4;
  settings.threads = 2;
  Plan p = plan(compiled(kSub43), settings);
  test::CollectSink first, second, alone;
  const RunReport both = execute(p, {&first, nullptr, &second});
  execute(p, {&alone});
  ASSERT_EQ(first.faces.size(), second.faces.size());
  EXPECT_TRUE(first.records() == second.records());
  EXPECT_TRUE(first.records() == alone.records());
  EXPECT_EQ(faces_by_generation(first).back(), both.faces);
  EXPECT_EQ(both.faces, both.generations.back().faces);
}

TEST(Api, AFacadesPlanAddsItsPanelsAndItsRunMakesWhatItPlanned) {
  const Compilation<Facade> facade = compile_facade_file(test::source_path("examples/crown-hall/prototype-1.facade"));
  ASSERT_TRUE(facade.value) << facade.text;
  Plan p = plan(*facade.value, RunSettings{});
  EXPECT_TRUE(p.is_facade());
  EXPECT_EQ(p.generation(), 5);
  ASSERT_EQ(p.panels().size(), 44u);
  Count faces = 0;
  for (const FacadePanelInfo& panel : p.panels()) faces += panel.faces;
  EXPECT_EQ(p.counts().faces, faces);
  EXPECT_TRUE(p.counts().exact);
  EXPECT_TRUE(p.counts_by_generation().empty());
  EXPECT_EQ(p.title(), facade.value->name() + ": 44 panels, 25,520 faces");
  test::CollectSink sink;
  const RunReport report = execute(p, {&sink});
  EXPECT_EQ(report.faces, 25520u);
  EXPECT_EQ(sink.faces.size(), 25520u);
  EXPECT_TRUE(report.generations.empty()) << "a facade's panels have generations of their own";
}

TEST(Api, ParametersComeWithTheirValuesDefaultsAndRanges) {
  const std::string text =
      "param w1 = 0.66 in 0.25 .. 0.75\n"
      "param w2 = w1 / 2\n"
      "param bay = 3\n"
      "param dip = -0.25\n"
      "rule T <A B C> { node m = edge(A, B, w2) + bay * dip face A m C }\n";
  Compilation<Program> c = compile_text("sliders.rules", text, {{"w1", 0.5f}});
  ASSERT_TRUE(c.value) << c.text;
  const std::vector<Parameter>& p = c.value->subdivision().params;
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].name, "w1");
  EXPECT_EQ(p[0].value, 0.5f);
  EXPECT_EQ(p[0].default_value, 0.66f);
  EXPECT_TRUE(p[0].range_declared);
  EXPECT_EQ(p[0].min, 0.25f);
  EXPECT_EQ(p[0].max, 0.75f);
  // Computed from an overridden parameter: the new value, the file's own default, the weight's range.
  EXPECT_EQ(p[1].value, 0.25f);
  EXPECT_EQ(p[1].default_value, 0.33f);
  EXPECT_FALSE(p[1].range_declared);
  EXPECT_EQ(p[1].min, 0.0f);
  EXPECT_EQ(p[1].max, 1.0f);
  EXPECT_EQ(p[2].min, 0.0f);
  EXPECT_EQ(p[2].max, 6.0f);
  EXPECT_EQ(p[3].min, -1.0f);
  EXPECT_EQ(p[3].max, 1.0f);
  EXPECT_EQ(p[3].pos.line, 4u);
}

TEST(Api, ExpectationsAreVerifiedAsData) {
  const Compilation<Program> c = compile_text(
      "t.rules",
      "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\nrule T <A B C> { node m = mid(A, B)  face A m C  face m B C }\n"
      "expect rule T { 2 triangles, tiles }\nexpect generation 2 { 5 triangles }\n");
  ASSERT_TRUE(c.value) << c.text;
  const CheckReport report = check_expectations(*c.value, 1000);
  ASSERT_EQ(report.results.size(), 2u);
  EXPECT_TRUE(report.results[0].passed()) << report.results[0].failures_text;
  EXPECT_EQ(report.results[0].expected, "2 triangles, tiles");
  ASSERT_FALSE(report.results[1].passed());
  EXPECT_EQ(report.results[1].failures[0].message, "generation 2 has 4 triangles, not 5");
  EXPECT_EQ(report.results[1].failures[0].at.line, 4u);
  EXPECT_EQ(report.passed(), 1u);
  EXPECT_EQ(report.failed(), 1u);
}

// A writer refuses what its file cannot hold before it makes a face, and leaves nothing behind.
TEST(Api, AWriterRefusesSettingsItsFileCannotHoldAndLeavesTheFolderAsItWas) {
  const test::TempDir dir("writer-refusals");
  const auto refusal = [&](const std::string& name, const WriterSettings& settings) {
    try {
      Writer(dir.path(name), {"T9"}, 1, settings);
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).substr(dir.path("").size());
    }
    return std::string("no error");
  };
  WriterSettings cut;
  cut.cut_sheet = CutSheetSettings{};
  EXPECT_EQ(refusal("sheet.png", cut), "sheet.png: a cut sheet is an .svg or a .dxf");
  EXPECT_EQ(refusal("sheet.obj", cut), "sheet.obj: a cut sheet is an .svg or a .dxf");
  cut.cut_sheet->width_mm = 10;
  EXPECT_EQ(refusal("sheet.svg", cut),
            "sheet.svg: a sheet must be more than 20 mm each way (it keeps 10 mm margins), got 10 x 400 mm");
  WriterSettings solid;
  EXPECT_EQ(refusal("print.stl", solid),
            "print.stl: an STL holds solids: give them a thickness (--solid T, or a base plane, --base Z)");
  EXPECT_EQ(refusal("print.3mf", solid),
            "print.3mf: a 3MF holds solids: give them a thickness (--solid T, or a base plane, --base Z)");
  solid.solid = SolidSettings{};
  solid.solid->thickness = -1;
  EXPECT_EQ(refusal("print.3mf", solid), "print.3mf: the thickness must be a number more than 0, got -1");
  std::vector<Plan> plans;
  plans.push_back(plan(compiled(kSub43), RunSettings{}));
  try {
    write_contact_sheet(plans, {"s43"}, dir.path("sheet.obj"), {});
    ADD_FAILURE() << "a contact sheet written as an OBJ";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "a contact sheet is a PNG: " + dir.path("sheet.obj"));
  }
  EXPECT_TRUE(dir.empty());
}

// Arrays from numpy or typed arrays: each wrong one named by its face, none run.
TEST(Api, StartArraysBecomeFacesOrOneErrorNamingTheFaceThatIsWrong) {
  const std::vector<float> square = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const auto faces = [&](std::vector<std::int64_t> sizes, std::vector<std::int64_t> corners) {
    try {
      const std::vector<Face> made =
          faces_of_arrays(square.data(), 4, sizes.data(), sizes.size(), corners.data(), corners.size());
      return fmt::format("{} faces, the first of {} corners", made.size(), made.empty() ? 0 : made[0].size());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(faces({4}, {0, 1, 2, 3}), "1 faces, the first of 4 corners");
  EXPECT_EQ(faces({3, 3}, {0, 1, 2, 0, 2, 3}), "2 faces, the first of 3 corners");
  EXPECT_EQ(faces({}, {}), "0 faces, the first of 0 corners");
  EXPECT_EQ(faces({3, 2}, {0, 1, 2, 0, 2}), "start: face 1 has 2 corners; faces have 3 to 64");
  EXPECT_EQ(faces({65}, {0}), "start: face 0 has 65 corners; faces have 3 to 64");
  EXPECT_EQ(faces({-3}, {}), "start: face 0 has -3 corners; faces have 3 to 64");
  EXPECT_EQ(faces({3, 3}, {0, 1, 2, 0}), "start: face 1 needs corners 3 to 5, but face_corners has 4");
  EXPECT_EQ(faces({3}, {0, 1, 4}), "start: face 0 refers to vertex 4, but there are 4");
  EXPECT_EQ(faces({3}, {0, -1, 2}), "start: face 0 refers to vertex -1, but there are 4");
  EXPECT_EQ(faces({3}, {0, 1, 2, 3}), "start: the faces use 3 corners, but face_corners has 4");
}

// Python's mesh.solid: the writers' shells in memory, faces left whole where a keep carried them.
TEST(Api, SolidsInMemoryAreTheWritersShellsFramedWhereNotWholeAndDegenerateFacesLeftOut) {
  const Face square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Face line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  SolidSettings settings;
  settings.thickness = 0.1f;
  settings.frame = 0.2f;
  const Solids solids = make_solids({square, line, square}, {true, false, false}, settings);
  EXPECT_EQ(solids.report.shells, 2u);
  EXPECT_EQ(solids.report.degenerate, 1u);
  std::map<std::uint64_t, std::size_t> triangles_of_face;
  for (const std::uint64_t f : solids.face) ++triangles_of_face[f];
  // The whole square: front and back of 2 triangles each and 4 walls of 2; the frame: the ring's
  // 8 on each side, 4 walls outside and 4 inside.
  EXPECT_EQ(triangles_of_face, (std::map<std::uint64_t, std::size_t>{{0, 12}, {2, 32}}));
  EXPECT_NEAR(solids.report.volume, 0.1 + 0.1 * (1 - 0.6 * 0.6), 1e-6);
  for (const auto& t : solids.triangles)
    for (const std::uint32_t v : t) EXPECT_LT(v, solids.positions.size());
  settings.thickness = 0;
  try {
    make_solids({square}, {}, settings);
    ADD_FAILURE() << "a solid of no thickness";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the thickness must be a number more than 0, got 0");
  }
}

TEST(Api, ARunWithoutStatisticsOrASinkIsRefusedAsMakingNothing) {
  RunSettings settings;
  settings.generations = 2;
  settings.statistics = false;
  Plan p = plan(compiled(kSub43), settings);
  try {
    execute(p, {});
    ADD_FAILURE() << "a run that keeps nothing";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a run without statistics needs a sink");
  }
  test::CollectSink sink;
  execute(p, {&sink});  // with a sink it runs, counting nothing
  EXPECT_EQ(sink.faces.size(), 38u);
}

}  // namespace
}  // namespace anygeo
