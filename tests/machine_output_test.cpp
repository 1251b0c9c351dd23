// anygeo-run for programs: --stats --format json|csv, --check --format json and --diagnostics
// json, each read back as a program would, and validated against docs/schema/anygeo-output.schema.json
// by an independent reader (Python's jsonschema).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "api/documents.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, separator);) parts.push_back(part);
  return parts;
}

float as_float32(const Json& number) { return static_cast<float>(number.get<double>()); }

class MachineOutput : public testing::Test {
 protected:
  // Runs anygeo-run in `cwd` (the repository when empty) with stdout and stderr kept apart.
  int run(const std::string& arguments, const std::string& cwd = {}) {
    const std::string in = cwd.empty() ? test::source_path("") : cwd;
    std::string ignored;
    const int status = test::run_command("(cd '" + in + "' && " + ANYGEO_RUN + " " + arguments + " >'" +
                                             path("stdout") + "' 2>'" + path("stderr") + "')",
                                         ignored);
    out = test::read_text(path("stdout"));
    err = test::read_text(path("stderr"));
    return status;
  }
  std::string path(const std::string& name) const { return dir_.path(name); }
  std::string save(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  // The first line of stderr: where --diagnostics json puts its document.
  Json diagnostics() const { return Json::parse(err.substr(0, err.find('\n'))); }

  static constexpr const char* kRules = "rules/q12_t9_p2_o10.rules";
  std::string out, err;
  test::TempDir dir_{"machine-output"};
};

TEST_F(MachineOutput, JsonStatsOfSubdivisionFortyThreeCarryTheReferenceCountsAndFloatsThatReadBackExactly) {
  ASSERT_EQ(run(std::string(kRules) + " -g 6 --stats --format json"), 0) << err;
  const Json doc = Json::parse(out);
  ASSERT_EQ(doc["generations"].size(), 7u);
  const Json& g6 = doc["generations"][6];
  EXPECT_EQ(g6["g"], 6);
  EXPECT_EQ(g6["faces"], 33560);
  EXPECT_EQ(g6["faces_by_size"], (Json{{"3", 17928}, {"4", 12280}, {"5", 1696}, {"8", 1656}}));
  EXPECT_EQ(g6["corners"], 124632);
  EXPECT_EQ(g6["all_nodes"], 78569);
  EXPECT_EQ(doc["summary"]["generation"], 6);
  EXPECT_EQ(doc["summary"]["faces"], 33560);
  EXPECT_EQ(doc["summary"]["nodes"], 78569);
  EXPECT_TRUE(doc["summary"]["output"].is_null());

  const auto stats = test::run_stats(test::compile_file(kRules), 6);
  for (std::size_t g = 0; g < stats.size(); ++g) {
    const Json& row = doc["generations"][g];
    EXPECT_EQ(as_float32(row["area"]["min"]), stats[g].min_area) << g;
    EXPECT_EQ(as_float32(row["area"]["max"]), stats[g].max_area) << g;
    EXPECT_EQ(as_float32(row["perimeter"]["min"]), stats[g].min_perimeter) << g;
    EXPECT_EQ(as_float32(row["perimeter"]["max"]), stats[g].max_perimeter) << g;
    EXPECT_EQ(as_float32(row["jaggedness"]["min"]), stats[g].min_jaggedness) << g;
    EXPECT_EQ(as_float32(row["jaggedness"]["max"]), stats[g].max_jaggedness) << g;
  }
  // The shortest text that reads back, not the float widened to a double's 17 digits.
  EXPECT_NE(out.find("\"min\": 0.058547717"), std::string::npos) << out;
}

TEST_F(MachineOutput, StdoutInJsonModeIsExactlyOneDocumentWithTheSummaryInside) {
  ASSERT_EQ(run(std::string(kRules) + " -g 6 --stats --format json -o " + path("g6.obj")), 0) << err;
  Json doc;
  ASSERT_NO_THROW(doc = Json::parse(out)) << out;  // the whole of stdout: nothing before or after it
  EXPECT_EQ(doc["summary"]["output"], path("g6.obj"));
  EXPECT_EQ(doc["summary"]["wrote"], "wrote " + path("g6.obj") + ": 33560 faces, 50749 vertices");
  EXPECT_GT(doc["summary"]["peak_memory_mb"].get<int>(), 0);
  EXPECT_EQ(out.find("generation 6:"), std::string::npos) << out;
  EXPECT_TRUE(std::ifstream(path("g6.obj")).good());
}

TEST_F(MachineOutput, CsvHasTheTablesColumnsAndRows) {
  ASSERT_EQ(run(std::string(kRules) + " -g 6 --stats"), 0) << err;
  const std::vector<std::string> table = split(out, '\n');
  ASSERT_EQ(run(std::string(kRules) + " -g 6 --stats --format csv"), 0) << err;
  const std::vector<std::string> csv = split(out, '\n');
  ASSERT_EQ(csv.size(), 8u) << out;  // the header and generations 0 to 6, nothing else
  EXPECT_EQ(csv[0],
            "g,faces,tri,quad,pent,oct,corners,allNodes,area.min,area.max,perim.min,perim.max,jagged.min,"
            "jagged.max,cpu ms");
  EXPECT_NE(err.find("generation 6: 33560 faces"), std::string::npos) << err;  // the closing line, off stdout

  const auto stats = test::run_stats(test::compile_file(kRules), 6);
  for (std::size_t g = 0; g <= 6; ++g) {
    const std::vector<std::string> row = split(csv[g + 1], ',');
    ASSERT_EQ(row.size(), 15u) << csv[g + 1];
    std::istringstream cells(table[g + 1]);
    for (int column = 0; column < 8; ++column) {  // g, faces, the sizes, corners, allNodes: the table's own
      std::string cell;
      cells >> cell;
      EXPECT_EQ(row[column], cell) << "generation " << g << ", column " << column;
    }
    const std::array<float, 6> measures{stats[g].min_area,      stats[g].max_area,       stats[g].min_perimeter,
                                        stats[g].max_perimeter, stats[g].min_jaggedness, stats[g].max_jaggedness};
    for (int m = 0; m < 6; ++m) EXPECT_EQ(std::strtof(row[8 + m].c_str(), nullptr), measures[m]) << csv[g + 1];
  }
}

TEST_F(MachineOutput, NonFiniteMeasuresAreNullInJson) {
  GenerationStats s;
  s.faces = s.faces_by_size[3] = 1;
  s.min_area = std::numeric_limits<float>::infinity();
  s.max_area = std::numeric_limits<float>::quiet_NaN();
  s.min_perimeter = -std::numeric_limits<float>::infinity();
  const Json doc = stats_document("x.rules", {s}, {});
  EXPECT_TRUE(doc["generations"][0]["area"]["min"].is_null());
  EXPECT_TRUE(doc["generations"][0]["area"]["max"].is_null());
  EXPECT_TRUE(doc["generations"][0]["perimeter"]["min"].is_null());
  EXPECT_EQ(doc["generations"][0]["perimeter"]["max"], 0.0);
}

TEST_F(MachineOutput, ABrokenRuleFilesJsonDiagnosticsCarryTheirPlaceMessageAndImportChain) {
  EXPECT_EQ(run("import_error_inside.rules --diagnostics json", test::source_path("tests/diagnostics")), 1);
  EXPECT_EQ(out, "");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;  // the document and nothing else
  const Json doc = diagnostics();
  EXPECT_EQ(doc["file"], "import_error_inside.rules");
  EXPECT_EQ(doc["errors"], 1);
  ASSERT_EQ(doc["diagnostics"].size(), 1u);
  const Json& error = doc["diagnostics"][0];
  EXPECT_EQ(error["severity"], "error");
  EXPECT_EQ(error["file"], "imports/broken.rules");
  EXPECT_EQ(error["line"], 3);
  EXPECT_EQ(error["column"], 19);
  EXPECT_EQ(error["end_column"], 22);
  EXPECT_EQ(error["message"], "unknown name 'Bee'");
  EXPECT_EQ(error["imported_from"], (Json{{{"file", "imports/outer.rules"}, {"line", 2}, {"column", 1}},
                                          {{"file", "import_error_inside.rules"}, {"line", 2}, {"column", 1}}}));
}

TEST_F(MachineOutput, ANoteIsInsideTheErrorItExplains) {
  EXPECT_EQ(run("duplicate_name.rules --diagnostics json", test::source_path("tests/diagnostics")), 1);
  const Json doc = diagnostics();
  ASSERT_EQ(doc["diagnostics"].size(), 2u);
  const Json& note = doc["diagnostics"][0]["notes"][0];
  EXPECT_EQ(note["severity"], "note");
  EXPECT_EQ(note["line"], 3);
  EXPECT_EQ(note["column"], 8);
  EXPECT_EQ(note["message"], "'ab' was defined here");
}

TEST_F(MachineOutput, AFacadesDiagnosticsAreJsonToo) {
  EXPECT_EQ(run("facade_errors.facade --diagnostics json", test::source_path("tests/diagnostics")), 1);
  const Json doc = diagnostics();
  EXPECT_EQ(doc["errors"], 6);
  EXPECT_EQ(doc["diagnostics"].size(), 6u);
  EXPECT_EQ(doc["diagnostics"][0]["file"], "facade_errors.facade");
}

TEST_F(MachineOutput, CheckAsJsonMarksTheFailingBlockAndKeepsTheExitCode) {
  const std::string file = save("wrong.rules",
                                "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
                                "rule T <A B C> { node m = mid(B, C)  face m A B  face m C A }\n"
                                "expect rule T { 2 triangles, 4 nodes, tiles }\n"
                                "expect generation 2 { 5 triangles, 2 quads }\n");
  EXPECT_EQ(run(file + " --check --format json"), 1) << err;
  const Json doc = Json::parse(out);
  EXPECT_EQ(doc["file"], file);
  EXPECT_EQ(doc["passed"], 1);
  EXPECT_EQ(doc["failed"], 1);
  ASSERT_EQ(doc["results"].size(), 2u);
  EXPECT_EQ(doc["results"][0]["label"], "rule T (" + file + ")");
  EXPECT_EQ(doc["results"][0]["passed"], true);
  const Json& failing = doc["results"][1];
  EXPECT_EQ(failing["label"], "generation 2");
  EXPECT_EQ(failing["expected"], "5 triangles, 2 quads");
  EXPECT_EQ(failing["passed"], false);
  ASSERT_EQ(failing["failures"].size(), 2u);
  EXPECT_EQ(failing["failures"][0]["line"], 4);
  EXPECT_EQ(failing["failures"][0]["column"], 23);
  EXPECT_EQ(failing["failures"][0]["message"], "generation 2 has 4 triangles, not 5");
}

TEST_F(MachineOutput, FormatIsRefusedWhereThereIsNoDocumentToPrint) {
  EXPECT_EQ(run(std::string(kRules) + " -g 2 --format json"), 2);
  EXPECT_NE(err.find("--format json is for --stats, --check and --count"), std::string::npos) << err;
  EXPECT_EQ(run(std::string(kRules) + " --check --format csv"), 2);
  EXPECT_EQ(run(std::string(kRules) + " --count --format csv"), 2);
  EXPECT_EQ(run(std::string(kRules) + " -g 2 --stats --count --format json"), 2);
}

// --count's document: the counts, exact or bounds, and the means where chance decides; integers
// in full to 2^128 (past 64 bits, where a JSON library's integers end), and where they stop.
TEST_F(MachineOutput, CountsAreOneDocumentWithBoundsMeansAndIntegersTo2To128) {
  ASSERT_EQ(run("examples/choices/weathered.rules -g 4 --count --format json"), 0) << err;
  const Json chance = Json::parse(out);
  EXPECT_EQ(chance["document"], "counts");
  ASSERT_EQ(chance["generations"].size(), 5u);
  const Json& g4 = chance["generations"][4];
  EXPECT_EQ(g4["g"], 4);
  EXPECT_FALSE(g4["exact"].get<bool>());
  EXPECT_EQ(g4["faces"], 256);
  EXPECT_EQ(g4["faces_by_size"]["4"], 256);
  EXPECT_NEAR(g4["expected"]["faces"].get<double>(), 221.4, 0.1);  // as --count's "about 221"
  EXPECT_EQ(chance["generations"][0]["expected"]["faces"], 1);
  EXPECT_TRUE(chance["overflow"].is_null());

  ASSERT_EQ(run("examples/choices/adaptive.rules -g 4 --count --format json"), 0) << err;
  EXPECT_TRUE(Json::parse(out)["generations"][4]["expected"].is_null());

  ASSERT_EQ(run(std::string(kRules) + " -g 80 --count --format json"), 0) << err;
  const Json deep = Json::parse(out);
  EXPECT_NE(out.find("\"faces\": 54651101826052752052040,"), std::string::npos);  // generation 30, past 2^64
  ASSERT_TRUE(deep["overflow"].is_number_integer());
  EXPECT_EQ(deep["generations"].size(), deep["overflow"].get<std::size_t>());
}

// Every kind of document, checked by Python's jsonschema against the schema; and a document
// missing a field, to show that the check can fail.
TEST_F(MachineOutput, EveryDocumentIsValidAgainstTheSchema) {
  std::vector<std::string> documents;
  ASSERT_EQ(run(std::string(kRules) + " -g 4 --stats --format json"), 0) << err;
  documents.push_back(save("stats.json", out));
  ASSERT_EQ(run(std::string(kRules) + " -g 3 --stats --format json --diagnostics json -o " + path("g3.ply")), 0);
  documents.push_back(save("stats_written.json", out));
  documents.push_back(save("no_diagnostics.json", err.substr(0, err.find('\n'))));
  ASSERT_EQ(run(std::string(kRules) + " -g 2 --stats --format json --sweep w1=0.5:0.7:2 --sweep w2=0.3:0.4:2"), 0)
      << err;
  documents.push_back(save("sweep.json", out));
  ASSERT_EQ(run(std::string(kRules) + " -g 4 --stats --format json --part 2/3"), 0) << err;
  documents.push_back(save("part.json", out));
  EXPECT_EQ(run("rules/q12_t1_p2_o10.rules --check --format json"), 0) << err;
  documents.push_back(save("check.json", out));
  for (const std::string file : {"examples/choices/weathered.rules", "examples/choices/adaptive.rules"}) {
    ASSERT_EQ(run(file + " -g 6 --count --format json"), 0) << err;
    documents.push_back(save(std::filesystem::path(file).stem().string() + "_counts.json", out));
  }
  ASSERT_EQ(run(std::string(kRules) + " -g 80 --count --format json"), 0) << err;
  documents.push_back(save("counts_past_2_128.json", out));
  const std::string diagnostics = test::source_path("tests/diagnostics");
  for (const std::string file : {"import_error_inside.rules", "duplicate_name.rules", "facade_errors.facade"}) {
    EXPECT_EQ(run(std::string(file) + " --diagnostics json", diagnostics), 1);
    documents.push_back(save(file + ".json", err));
  }
  Json broken = Json::parse(test::read_text(documents[0]));
  broken["generations"][1].erase("all_nodes");
  const std::string invalid = save("invalid.json", broken.dump());

  std::string script =
      "import json, sys, jsonschema\nfrom jsonschema.exceptions import best_match\n"
      "schema = json.load(open(sys.argv[1]))\n"
      "jsonschema.Draft202012Validator.check_schema(schema)\n"
      "v = jsonschema.Draft202012Validator(schema)\n"
      "for f in sys.argv[2:]:\n"
      "    errors = list(v.iter_errors(json.load(open(f))))\n"
      "    print(f.rsplit('/', 1)[-1], 'valid' if not errors else 'invalid: ' + best_match(errors).message)\n";
  std::string command = "/usr/bin/python3 " + save("validate.py", script) + " " +
                        test::source_path("docs/schema/anygeo-output.schema.json");
  for (const std::string& d : documents) command += " " + d;
  std::string output;
  ASSERT_EQ(test::run_command(command + " " + invalid, output), 0) << output;
  for (const std::string& d : documents)
    EXPECT_NE(output.find(d.substr(d.rfind('/') + 1) + " valid\n"), std::string::npos) << output;
  EXPECT_NE(output.find("invalid.json invalid: 'all_nodes' is a required property"), std::string::npos) << output;
}

}  // namespace
}  // namespace anygeo
