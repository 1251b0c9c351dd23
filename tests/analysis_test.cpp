// The analysis of a rule file (api/anygeo.hpp, analyze): every name with its definition and uses,
// as the compile resolves them, across imports; and anygeo-run --symbols, its document.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "api/anygeo.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

// Files by name, as an editor's unsaved buffers are.
SourceReader reader_of(std::map<std::string, std::string> files) {
  return [files = std::move(files)](const std::string& path) {
    const auto it = files.find(path);
    if (it == files.end()) throw std::runtime_error(path + ": no such file");
    return it->second;
  };
}

const SymbolRecord& symbol(const Analysis& a, const std::string& name, SymbolKind kind) {
  for (const SymbolRecord& s : a.symbols)
    if (s.name == name && s.kind == kind) return s;
  throw std::runtime_error("no " + std::string(symbol_kind_name(kind)) + " " + name);
}

// "file:line:column-end" of each place.
std::vector<std::string> places(const std::vector<SymbolPlace>& places) {
  std::vector<std::string> out;
  for (const SymbolPlace& p : places)
    out.push_back(p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + "-" +
                  std::to_string(p.end_column));
  return out;
}
std::string place(const SymbolPlace& p) { return places({p}).front(); }

const std::string kLibrary =
    "param weight = 0.5\n"             // 1
    "rule T <A B C> {\n"               // 2
    "  node m = edge(B, C, weight)\n"  // 3
    "  face m A B\n"                   // 4
    "  face m C A -> T\n"              // 5
    "}\n";
const std::string kMain =
    "param w = 0.25\n"                              // 1
    "import T from \"lib/t.rules\" (weight = w)\n"  // 2
    "rule Q <A B C D> when area > w {\n"            // 3
    "  let s = length_xy(A) / 10\n"                 // 4
    "  node c = centroid(A, B, C, D) + s\n"         // 5
    "  face A B c -> T\n"                           // 6
    "  face B C D c\n"                              // 7
    "}\n";

TEST(Analysis, EachNameHasItsDefinitionAndEveryUseAcrossTheImportsAsTheCompileResolvesThem) {
  const Analysis a = analyze("main.rules", kMain, {}, reader_of({{"lib/t.rules", kLibrary}}));
  EXPECT_EQ(a.compiled.errors, 0u);
  const SymbolRecord& w = symbol(a, "w", SymbolKind::param);
  EXPECT_EQ(place(w.definition), "main.rules:1:7-8");
  EXPECT_EQ(places(w.uses), (std::vector<std::string>{"main.rules:2:39-40", "main.rules:3:30-31"}));
  const SymbolRecord& weight = symbol(a, "weight", SymbolKind::param);
  EXPECT_EQ(place(weight.definition), "lib/t.rules:1:7-13");
  // The import's argument names the imported file's parameter; the rule reads it.
  EXPECT_EQ(places(weight.uses), (std::vector<std::string>{"lib/t.rules:3:23-29", "main.rules:2:30-36"}));
  const SymbolRecord& t = symbol(a, "T", SymbolKind::rule);
  EXPECT_EQ(place(t.definition), "lib/t.rules:2:6-7");
  // The import, this file's label and the imported rule's own label.
  EXPECT_EQ(places(t.uses),
            (std::vector<std::string>{"lib/t.rules:5:17-18", "main.rules:2:8-9", "main.rules:6:17-18"}));
  const SymbolRecord& c = symbol(a, "c", SymbolKind::node);
  EXPECT_EQ(place(c.definition), "main.rules:5:8-9");
  EXPECT_EQ(places(c.uses), (std::vector<std::string>{"main.rules:6:12-13", "main.rules:7:14-15"}));
  EXPECT_EQ(places(symbol(a, "s", SymbolKind::let).uses), (std::vector<std::string>{"main.rules:5:35-36"}));
  const SymbolRecord& corner = symbol(a, "D", SymbolKind::corner);
  EXPECT_EQ(place(corner.definition), "main.rules:3:15-16");
  EXPECT_EQ(places(corner.uses), (std::vector<std::string>{"main.rules:5:30-31", "main.rules:7:12-13"}));
  EXPECT_TRUE(symbol(a, "Q", SymbolKind::rule).uses.empty());
}

TEST(Analysis, ARuleForAnyPolygonHasItsArraysOnceThoughItIsCheckedAtEverySize) {
  const Analysis a = analyze("ring.rules",
                             "rule Ring <P...> {\n"
                             "  for i { node e[i] = edge(P[i], P[i+1], 0.5) }\n"
                             "  face e...\n"
                             "  for i { face P[i] e[i] e[i-1] }\n"
                             "}\n");
  EXPECT_EQ(a.compiled.errors, 0u);
  std::size_t arrays = 0;
  for (const SymbolRecord& s : a.symbols) arrays += s.name == "e";
  EXPECT_EQ(arrays, 1u);
  const SymbolRecord& e = symbol(a, "e", SymbolKind::node);
  EXPECT_EQ(place(e.definition), "ring.rules:2:16-17");
  EXPECT_EQ(places(e.uses), (std::vector<std::string>{"ring.rules:3:8-9", "ring.rules:4:21-22", "ring.rules:4:26-27"}));
}

TEST(Analysis, AFileWithAnErrorKeepsTheNamesBeforeItAndTheErrorsRecord) {
  const Analysis a =
      analyze("typing.rules", "param w = 0.5\nrule T <A B C> {\n  node m = mid(A, B) + w\n  face A m nowhere\n}\n");
  EXPECT_EQ(a.compiled.errors, 1u);
  ASSERT_EQ(a.compiled.diagnostics.size(), 1u);
  EXPECT_EQ(a.compiled.diagnostics[0].message, "unknown name 'nowhere'");
  EXPECT_EQ(places(symbol(a, "w", SymbolKind::param).uses), (std::vector<std::string>{"typing.rules:3:24-25"}));
  EXPECT_EQ(places(symbol(a, "m", SymbolKind::node).uses), (std::vector<std::string>{"typing.rules:4:10-11"}));
}

TEST(Analysis, TheCommandLinePrintsTheSymbolsAsOneDocumentAndSaysWhenTheFileHasErrors) {
  std::string out;
  int status =
      test::run_command(std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") + " --symbols",
                        out);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json document = nlohmann::json::parse(out);
  EXPECT_EQ(document["diagnostics"]["errors"], 0);
  bool found = false;
  for (const auto& s : document["symbols"])
    if (s["name"] == "w1" && s["kind"] == "param" &&
        s["definition"]["file"].get<std::string>().ends_with("rules/q12_t9_p2_o10.rules")) {
      found = true;
      EXPECT_EQ(s["definition"]["line"], 9);
      EXPECT_EQ(s["uses"].size(), 2u) << s;  // the arguments of Q12's and T9's imports
    }
  EXPECT_TRUE(found) << out.substr(0, 400);
  status = test::run_command(std::string(ANYGEO_RUN) + " " + test::source_path("examples/crown-hall/building.facade") +
                                 " --symbols",
                             out);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("facades are not analysed yet"), std::string::npos) << out;
}

}  // namespace
}  // namespace anygeo
