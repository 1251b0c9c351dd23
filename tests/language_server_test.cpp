// The language server (lsp/), driven in-process as an editor drives it: messages in, the
// server's answers and notifications out, the clock in the test's hands. The stdio framing has
// tests of its own below; tests/lsp/ drives the executable from Neovim and from node.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "api/anygeo.hpp"
#include "lsp/message_stream.hpp"
#include "lsp/server.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

using lsp::Json;
using lsp::Server;
namespace fs = std::filesystem;

// A folder of rule files on the disk, removed after the test.
class Folder {
 public:
  Folder() : dir_("anygeo-lsp") {}
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path file = dir_.path(name);
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  std::string path() const { return fs::path(dir_.path("x")).parent_path().string(); }
  std::string uri(const std::string& name) const { return lsp::uri_of_path(dir_.path(name)); }

 private:
  test::TempDir dir_;
};

// A message as an editor sends it: UTF-8, a fuzz input's stray bytes replaced as an editor would.
std::string text_of(const Json& message) { return message.dump(-1, ' ', false, Json::error_handler_t::replace); }

// An editor's side of a session.
class Editor {
 public:
  explicit Editor(const Folder& folder, Json capabilities = Json::object(), Json options = Json::object())
      : server_([this](const Json& m) { received_.push_back(m); }) {
    const Json init = request("initialize", {{"capabilities", std::move(capabilities)},
                                             {"rootUri", lsp::uri_of_path(folder.path())},
                                             {"initializationOptions", std::move(options)}});
    EXPECT_TRUE(init.contains("capabilities")) << init.dump();
    notify("initialized", Json::object());
  }

  Json request(const std::string& method, const Json& params) {
    const int id = next_id_++;
    server_.receive(text_of(Json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}}), now);
    for (auto it = received_.begin(); it != received_.end(); ++it)
      if (it->contains("id") && (*it)["id"] == id) {
        Json response = *it;
        received_.erase(it);
        return response.contains("error") ? Json{{"error", response["error"]}} : response["result"];
      }
    ADD_FAILURE() << method << " was not answered";
    return nullptr;
  }
  void notify(const std::string& method, const Json& params) {
    server_.receive(text_of(Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", params}}), now);
  }
  void open(const std::string& uri, const std::string& text) {
    notify("textDocument/didOpen",
           {{"textDocument", {{"uri", uri}, {"languageId", "anygeo-rules"}, {"version", ++version_}, {"text", text}}}});
  }
  void replace_all(const std::string& uri, const std::string& text) {
    notify("textDocument/didChange",
           {{"textDocument", {{"uri", uri}, {"version", ++version_}}}, {"contentChanges", {{{"text", text}}}}});
  }
  // The diagnostics published by now, of `uri`, the latest first; the clock moved on by `wait`.
  std::vector<Json> published(const std::string& uri, std::chrono::milliseconds wait = Server::kQuietTime) {
    now += wait;
    server_.publish_due(now);
    std::vector<Json> out;
    for (auto it = received_.begin(); it != received_.end();)
      if ((*it).value("method", "") == "textDocument/publishDiagnostics" && (*it)["params"]["uri"] == uri) {
        out.insert(out.begin(), (*it)["params"]["diagnostics"]);
        it = received_.erase(it);
      } else {
        ++it;
      }
    return out;
  }
  static Json at(const std::string& uri, int line, int character) {
    return {{"textDocument", {{"uri", uri}}}, {"position", {{"line", line}, {"character", character}}}};
  }

  Server::Clock::time_point now = Server::Clock::time_point{};
  Server server_;
  std::vector<Json> received_;

 private:
  int next_id_ = 1;
  long version_ = 0;
};

Json range(int line, int start, int end) {
  return {{"start", {{"line", line}, {"character", start}}}, {"end", {{"line", line}, {"character", end}}}};
}

std::vector<std::string> labels(const Json& items) {
  std::vector<std::string> out;
  for (const Json& i : items) out.push_back(i["label"]);
  return out;
}

::testing::AssertionResult begins(const std::string& text, const std::string& prefix) {
  if (text.rfind(prefix, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not begin with \"" << prefix << "\"";
}

bool has(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

const std::string kLibrary =
    "param weight = 0.5 in 0.1 .. 0.9\n"  // 0
    "rule Split <A B C> {\n"              // 1
    "  node ab = edge(A, B, weight)\n"    // 2
    "  face A ab C\n"                     // 3
    "  face ab B C\n"                     // 4
    "}\n"
    "expect rule Split { 2 triangles, 1 nodes, tiles }\n";

const std::string kMain =
    "import Split from \"lib/split.rules\" (weight = w)\n"      // 0
    "param w = 0.25\n"                                          // 1
    "start { face (0, 0, 0) (1, 0, 0) (1, 1, 0) (0, 1, 0) }\n"  // 2
    "rule Q <A B C D> {\n"                                      // 3
    "  node c = centroid(A, B, C, D)\n"                         // 4
    "  face A B c -> Split\n"                                   // 5
    "}\n";

TEST(LanguageServer, OpeningAFilePublishesTheCompilersMessagesAtOnceFromTheirColumnToTheirEndColumn) {
  Folder folder;
  const std::string text = "rule T <A B C> {\n  node m = mid(A, B)\n  face A m Cc\n}\n";
  const std::string path = folder.write("t.rules", text);
  Editor editor(folder);
  editor.open(folder.uri("t.rules"), text);
  const std::vector<Json> published = editor.published(folder.uri("t.rules"), std::chrono::milliseconds(0));
  ASSERT_EQ(published.size(), 1u);
  const Compilation<Program> compiled = compile_text(path, text);
  ASSERT_EQ(published[0].size(), compiled.diagnostics.size());
  for (std::size_t i = 0; i < compiled.diagnostics.size(); ++i) {
    const DiagnosticRecord& d = compiled.diagnostics[i];
    EXPECT_EQ(published[0][i]["message"], d.message);
    EXPECT_EQ(published[0][i]["range"], range(static_cast<int>(d.at.line) - 1, static_cast<int>(d.at.column) - 1,
                                              static_cast<int>(*d.end_column) - 1));
  }
  EXPECT_EQ(published[0][0]["message"], "unknown name 'Cc'; did you mean 'C'?");
  EXPECT_EQ(published[0][0]["severity"], 1);
}

TEST(LanguageServer, ChangesArePublishedOnceTheDocumentHasBeenQuietNotKeystrokeByKeystroke) {
  Folder folder;
  Editor editor(folder);
  const std::string uri = folder.uri("t.rules");
  editor.open(uri, "");
  editor.published(uri, std::chrono::milliseconds(0));
  const std::string text = "rule T <A B C> { face A B C }\n";
  for (std::size_t typed = 1; typed <= text.size(); ++typed) {
    editor.replace_all(uri, text.substr(0, typed));
    EXPECT_TRUE(editor.published(uri, std::chrono::milliseconds(20)).empty()) << "after " << typed << " characters";
  }
  const std::vector<Json> published = editor.published(uri, Server::kQuietTime);
  ASSERT_EQ(published.size(), 1u);
  EXPECT_EQ(published[0], Json::array());
}

TEST(LanguageServer, AnErrorInAnImportedFileIsOnTheImportLineNamingTheFileAndItsPlace) {
  Folder folder;
  folder.write("lib/split.rules", "rule Split <A B C> {\n  face A B D\n}\n");
  Editor editor(folder);
  const std::string uri = folder.uri("main.rules");
  editor.open(uri, "import Split from \"lib/split.rules\"\n");
  const Json d = editor.published(uri, std::chrono::milliseconds(0)).at(0).at(0);
  EXPECT_EQ(d["message"], "lib/split.rules:2:12: unknown name 'D'");
  EXPECT_EQ(d["range"]["start"]["line"], 0);
  EXPECT_EQ(d["relatedInformation"][0]["location"]["uri"], folder.uri("lib/split.rules"));
  EXPECT_EQ(d["relatedInformation"][0]["location"]["range"], range(1, 11, 12));
}

TEST(LanguageServer, AnOpenImportedFilesUnsavedTextIsWhatItsImporterSees) {
  Folder folder;
  folder.write("lib/split.rules", kLibrary);
  Editor editor(folder);
  const std::string main = folder.uri("main.rules"), library = folder.uri("lib/split.rules");
  editor.open(main, kMain);
  EXPECT_EQ(editor.published(main, std::chrono::milliseconds(0)).at(0), Json::array());
  editor.open(library, "rule Other <A B C> { face A B C }\n");
  const std::vector<Json> published = editor.published(main);
  ASSERT_FALSE(published.empty());
  ASSERT_FALSE(published[0].empty());
  EXPECT_EQ(published[0][0]["message"],
            folder.path() + "/lib/split.rules has no parameter 'weight' (it declares none)");
}

TEST(LanguageServer, HoverShowsADeclarationAsWrittenAParametersValueAsTheImportSetsItAndARulesExpectation) {
  Folder folder;
  folder.write("lib/split.rules", kLibrary);
  Editor editor(folder);
  const std::string main = folder.uri("main.rules"), library = folder.uri("lib/split.rules");
  editor.open(main, kMain);
  const auto hover = [&](const std::string& uri, int line, int character) {
    return editor.request("textDocument/hover", Editor::at(uri, line, character))["contents"]["value"]
        .get<std::string>();
  };
  EXPECT_EQ(hover(main, 5, 11), "```anygeo\nnode c = centroid(A, B, C, D)\n```\n\nnode `c`, line 5; used once");
  EXPECT_EQ(editor.request("textDocument/hover", Editor::at(main, 5, 11))["range"], range(5, 11, 12));
  EXPECT_EQ(hover(main, 5, 18),
            "```anygeo\nrule Split <A B C>; expect rule Split { 2 triangles, 1 nodes, tiles }\n```\n\n"
            "rule `Split`, from split.rules, line 2; used 3 times");
  // The import's argument is the library's parameter, at the value the import gives it.
  EXPECT_TRUE(begins(hover(main, 0, 39), "```anygeo\nparam weight = 0.5 in 0.1 .. 0.9, here 0.25\n```"));
  editor.open(library, kLibrary);
  EXPECT_TRUE(begins(hover(library, 2, 25), "```anygeo\nparam weight = 0.5 in 0.1 .. 0.9\n```\n\nparameter `weight`"));
  const Json word = editor.request("textDocument/hover", Editor::at(main, 4, 13));
  EXPECT_NE(word["contents"]["value"].get<std::string>().find("centroid(A, B, C)"), std::string::npos) << word.dump();
}

TEST(LanguageServer, HoverInARuleForAnyPolygonShowsTheLoopsDeclarationOnceAndTheCornersAsTheirArray) {
  Folder folder;
  Editor editor(folder);
  const std::string uri = folder.uri("ring.rules");
  editor.open(uri,
              "rule Ring <P...> {\n"
              "  for i { node e[i] = edge(P[i], P[i+1], 0.5) }\n"
              "  face e...\n"
              "  for i { face P[i] e[i] e[i-1] }\n"
              "}\n");
  const auto hover = [&](int line, int character) {
    return editor.request("textDocument/hover", Editor::at(uri, line, character))["contents"]["value"]
        .get<std::string>();
  };
  EXPECT_EQ(hover(2, 7), "```anygeo\nnode e[i] = edge(P[i], P[i+1], 0.5)\n```\n\nnode `e`, line 2; used 3 times");
  EXPECT_TRUE(
      begins(hover(3, 15), "```anygeo\nthe corners of rule Ring <P...>, P[0] to P[n - 1] on a face of n corners\n```"));
  // Each loop's variable is a name of its own, used in its loop's indices.
  EXPECT_EQ(hover(3, 17),
            "```anygeo\nfor i { ... }: the loop's variable, each corner's index, 0 to n - 1\n```\n\n"
            "loop variable `i`, line 4; used 3 times");
  const Json references = editor.request("textDocument/references", Editor::at(uri, 1, 6));
  EXPECT_EQ(references.size(), 4u) << references.dump();  // `for i` and e[i], P[i], P[i+1] of line 2
}

TEST(LanguageServer, TheSettingsParametersReachTheFilesThatHaveThemAsDashDDoes) {
  Folder folder;
  Editor editor(folder, Json::object(), {{"defines", {{"w", 0.5}, {"elsewhere", 1}}}});
  const std::string uri = folder.uri("t.rules");
  editor.open(uri, "param w = 0.25\nrule T <A B C> { node m = edge(A, B, w) face A m C }\n");
  EXPECT_EQ(editor.published(uri, std::chrono::milliseconds(0)).at(0), Json::array());
  const Json hover = editor.request("textDocument/hover", Editor::at(uri, 0, 6));
  EXPECT_TRUE(begins(hover["contents"]["value"], "```anygeo\nparam w = 0.25, here 0.5\n```"));
}

TEST(LanguageServer, DefinitionAndReferencesOfAnImportedRuleReachTheFileThatDefinesItAndEveryImporter) {
  Folder folder;
  const std::string library_path = folder.write("lib/split.rules", kLibrary);
  folder.write("other.rules", "import Split from \"lib/split.rules\"\n");
  Editor editor(folder);
  const std::string main = folder.uri("main.rules");
  folder.write("main.rules", kMain);
  editor.open(main, kMain);
  const Json definition = editor.request("textDocument/definition", Editor::at(main, 5, 17));
  EXPECT_EQ(definition["uri"], lsp::uri_of_path(library_path));
  EXPECT_EQ(definition["range"], range(1, 5, 10));
  const Json references = editor.request("textDocument/references", {{"textDocument", {{"uri", main}}},
                                                                     {"position", {{"line", 0}, {"character", 8}}},
                                                                     {"context", {{"includeDeclaration", true}}}});
  std::vector<std::string> found;
  for (const Json& r : references)
    found.push_back(fs::path(lsp::path_of_uri(r["uri"])).filename().string() + ":" +
                    std::to_string(r["range"]["start"]["line"].get<int>()));
  // By path: lib/split.rules before main.rules.
  EXPECT_EQ(found, (std::vector<std::string>{"split.rules:1", "split.rules:6", "main.rules:0", "main.rules:5",
                                             "other.rules:0"}));
}

TEST(LanguageServer, RenamingAParameterEditsTheFilesThatImportItAndAKeywordOrATakenNameIsRefused) {
  Folder folder;
  folder.write("lib/split.rules", kLibrary);
  folder.write("main.rules", kMain);
  Editor editor(folder);
  const std::string library = folder.uri("lib/split.rules");
  editor.open(library, kLibrary);
  const Json prepared = editor.request("textDocument/prepareRename", Editor::at(library, 0, 8));
  EXPECT_EQ(prepared["placeholder"], "weight");
  Json params = Editor::at(library, 0, 8);
  params["newName"] = "share";
  const Json edit = editor.request("textDocument/rename", params);
  ASSERT_TRUE(edit.contains("changes")) << edit.dump();
  EXPECT_EQ(edit["changes"][library].size(), 2u);
  EXPECT_EQ(edit["changes"][folder.uri("main.rules")],
            Json::array({{{"range", range(0, 37, 43)}, {"newText", "share"}}}));
  params["newName"] = "face";
  EXPECT_EQ(editor.request("textDocument/rename", params)["error"]["message"], "'face' is a keyword of the language");
  params = Editor::at(library, 2, 8);
  params["newName"] = "A";
  EXPECT_NE(editor.request("textDocument/rename", params)["error"]["message"].get<std::string>().find(
                "'A' is already the corner of line 2"),
            std::string::npos);
}

TEST(LanguageServer, CompletionOffersRulesAfterAnArrowTheImportedParametersInItsArgumentsAndTheNamesAboveTheCursor) {
  Folder folder;
  folder.write("lib/split.rules", kLibrary);
  Editor editor(folder);
  const std::string uri = folder.uri("main.rules");
  editor.open(uri, kMain);
  const std::vector<std::string> after_arrow =
      labels(editor.request("textDocument/completion", Editor::at(uri, 5, 16)));
  EXPECT_EQ(after_arrow, (std::vector<std::string>{"Split", "Q", "keep", "drop"}));
  const std::vector<std::string> arguments = labels(editor.request("textDocument/completion", Editor::at(uri, 0, 38)));
  EXPECT_EQ(arguments, (std::vector<std::string>{"weight"}));
  const std::vector<std::string> in_rule = labels(editor.request("textDocument/completion", Editor::at(uri, 5, 2)));
  for (const char* word : {"node", "face", "edge", "length_xy", "area", "w", "A", "D", "c"})
    EXPECT_TRUE(has(in_rule, word)) << word;
  const std::vector<std::string> above = labels(editor.request("textDocument/completion", Editor::at(uri, 4, 2)));
  EXPECT_FALSE(has(above, "c")) << "a node below the cursor is not yet defined";
  const std::vector<std::string> top = labels(editor.request("textDocument/completion", Editor::at(uri, 7, 0)));
  EXPECT_EQ(top, (std::vector<std::string>{"param", "import", "start", "rule", "default", "expect"}));
  EXPECT_TRUE(editor.request("textDocument/completion", Editor::at(uri, 0, 22)).empty()) << "inside a string";
  // In an expectation, what it counts.
  const std::string library = folder.uri("lib/split.rules");
  editor.open(library, kLibrary);
  const std::vector<std::string> counted =
      labels(editor.request("textDocument/completion", Editor::at(library, 6, 20)));
  for (const char* unit : {"triangles", "quads", "nodes", "tiles"}) EXPECT_TRUE(has(counted, unit)) << unit;
  EXPECT_FALSE(has(counted, "node"));
}

TEST(LanguageServer, AFileBeingTypedStillOffersTheNamesItHadAKeystrokeAgo) {
  Folder folder;
  Editor editor(folder);
  const std::string uri = folder.uri("t.rules");
  const std::string text = "param w = 0.5\nrule T <A B C> {\n  node m = edge(A, B, w)\n  face A m C\n}\n";
  editor.open(uri, text);
  editor.published(uri, std::chrono::milliseconds(0));
  editor.replace_all(uri,
                     "param w = 0.5\nrule T <A B C> {\n  node m = edge(A, B, w)\n  face A m C\n  node q = edge(\n}\n");
  const std::vector<std::string> offered = labels(editor.request("textDocument/completion", Editor::at(uri, 4, 16)));
  for (const char* word : {"w", "A", "m"}) EXPECT_TRUE(has(offered, word)) << word << " in " << Json(offered).dump();
}

TEST(LanguageServer, QuickFixesChangeAMisspeltNameAndDeclareAMissingParameter) {
  Folder folder;
  Editor editor(folder);
  const std::string uri = folder.uri("t.rules");
  editor.open(uri, "param w = 0.5\nrule T <A B C> { node m = edge(A, B, ww + v) face A m C }\n");
  const Json actions = editor.request("textDocument/codeAction", {{"textDocument", {{"uri", uri}}},
                                                                  {"range", range(1, 0, 0)},
                                                                  {"context", {{"diagnostics", Json::array()}}}});
  std::vector<std::string> titles;
  for (const Json& a : actions) titles.push_back(a["title"]);
  EXPECT_EQ(titles,
            (std::vector<std::string>{"change 'ww' to 'w'", "declare parameter 'ww'", "declare parameter 'v'"}));
  EXPECT_EQ(actions[0]["edit"]["changes"][uri][0], (Json{{"range", range(1, 37, 39)}, {"newText", "w"}}));
  EXPECT_EQ(actions[2]["edit"]["changes"][uri][0], (Json{{"range", range(0, 0, 0)}, {"newText", "param v = 0\n"}}));
}

TEST(LanguageServer, FormattingIsOneEditToAnygeoFmtsLayoutNoneWhereItIsLaidOutAndAnErrorWhereItDoesNotParse) {
  Folder folder;
  Editor editor(folder);
  const std::string uri = folder.uri("t.rules");
  const std::string messy = "rule T<A B C>{ face A B C }  # é𝑥\n";
  editor.open(uri, messy);
  const Json edits =
      editor.request("textDocument/formatting", {{"textDocument", {{"uri", uri}}}, {"options", Json::object()}});
  ASSERT_EQ(edits.size(), 1u) << edits.dump();
  EXPECT_EQ(edits[0]["newText"], format_rule_text("t.rules", messy).text.value());
  EXPECT_EQ(edits[0]["range"],
            (Json{{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 1}, {"character", 0}}}}));
  editor.replace_all(uri, edits[0]["newText"]);
  EXPECT_EQ(editor.request("textDocument/formatting", {{"textDocument", {{"uri", uri}}}}), Json::array());
  editor.replace_all(uri, "rule T <A B C> {");
  EXPECT_EQ(editor.request("textDocument/formatting", {{"textDocument", {{"uri", uri}}}})["error"]["code"], -32803);
}

TEST(LanguageServer, TheOutlineNestsARulesCornersNodesAndLetsUnderIt) {
  Folder folder;
  folder.write("lib/split.rules", kLibrary);
  Editor editor(folder);
  const std::string uri = folder.uri("main.rules");
  editor.open(uri, kMain);
  const Json outline = editor.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}});
  ASSERT_EQ(outline.size(), 2u) << outline.dump();
  EXPECT_EQ(outline[0]["name"], "w");
  EXPECT_EQ(outline[1]["name"], "Q");
  std::vector<std::string> children;
  for (const Json& c : outline[1]["children"]) children.push_back(c["name"]);
  EXPECT_EQ(children, (std::vector<std::string>{"A", "B", "C", "D", "c"}));
  EXPECT_EQ(outline[1]["range"],
            (Json{{"start", {{"line", 3}, {"character", 5}}}, {"end", {{"line", 4}, {"character", 8}}}}));
}

TEST(LanguageServer, ColumnsAreUtf16CodeUnitsUnlessTheClientAgreesToUtf8) {
  Folder folder;
  // "é" is 2 bytes and 1 UTF-16 unit; "𝑥" 4 bytes and 2 units.
  const std::string text = "rule T <A B C> {\n  node m = mid(A, B) # é𝑥\n  face A m C material \"é𝑥\" -> Tt\n}\n";
  for (const bool utf8 : {false, true}) {
    SCOPED_TRACE(utf8 ? "utf-8" : "utf-16");
    Editor editor(folder, utf8 ? Json{{"general", {{"positionEncodings", {"utf-8", "utf-16"}}}}} : Json::object());
    const std::string uri = folder.uri("t.rules");
    editor.open(uri, text);
    const Json d = editor.published(uri, std::chrono::milliseconds(0)).at(0);
    ASSERT_FALSE(d.empty());
    EXPECT_EQ(d[0]["range"], utf8 ? range(2, 34, 36) : range(2, 31, 33)) << d.dump();
    // An edit after the wide characters lands where the editor means it: at the end of line 2.
    const int end = utf8 ? 29 : 26;
    editor.notify("textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", 10}}},
                                             {"contentChanges", {{{"range", range(1, end, end)}, {"text", "!"}}}}});
    const std::string& now = editor.server_.workspace().document(uri)->text();
    EXPECT_NE(now.find("# é𝑥!\n"), std::string::npos) << now;
  }
}

TEST(LanguageServer, EveryFuzzInputTypedIntoItChunkByChunkIsAnsweredWithoutACrash) {
  Folder folder;
  Editor editor(folder);
  const std::string uri = folder.uri("fuzz.rules");
  editor.open(uri, "");
  std::size_t inputs = 0;
  for (const auto& e : fs::directory_iterator(test::source_path("fuzz/corpus/parse_compile"))) {
    const std::string text = test::read_text(e.path().string());
    SCOPED_TRACE(e.path().string());
    ++inputs;
    // A few prefixes of each, as typing reaches them, and at each a request of every kind.
    for (const std::size_t cut : {text.size() / 3, text.size() / 2, text.size()}) {
      editor.replace_all(uri, text.substr(0, cut));
      editor.published(uri);
      const std::string& typed = editor.server_.workspace().document(uri)->text();
      const std::size_t lines = static_cast<std::size_t>(std::count(typed.begin(), typed.end(), '\n'));
      const Json position = Editor::at(uri, static_cast<int>(lines / 2), 7);
      for (const char* method : {"textDocument/hover", "textDocument/definition", "textDocument/completion",
                                 "textDocument/references", "textDocument/prepareRename"}) {
        const Json answer = editor.request(method, position);
        EXPECT_FALSE(answer.is_object() && answer.contains("error")) << method << ": " << answer.dump();
      }
      editor.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}});
      editor.request("textDocument/codeAction", {{"textDocument", {{"uri", uri}}},
                                                 {"range", range(0, 0, 0)},
                                                 {"context", {{"diagnostics", Json::array()}}}});
    }
  }
  EXPECT_GT(inputs, 100u);
}

TEST(LanguageServer, ShutdownThenExitEndsWithZeroExitAloneWithOneAndRequestsAfterShutdownAreRefused) {
  Folder folder;
  {
    Editor editor(folder);
    EXPECT_EQ(editor.request("shutdown", nullptr), nullptr);
    EXPECT_EQ(editor.request("textDocument/hover", Editor::at("file:///x.rules", 0, 0))["error"]["code"], -32600);
    editor.notify("exit", nullptr);
    EXPECT_TRUE(editor.server_.exited());
    EXPECT_EQ(editor.server_.exit_code(), 0);
  }
  Editor editor(folder);
  editor.notify("exit", nullptr);
  EXPECT_TRUE(editor.server_.exited());
  EXPECT_EQ(editor.server_.exit_code(), 1);
}

TEST(LanguageServer, ABodyThatIsNoJsonAnUnknownMethodAndAMissingDocumentAreErrorResponsesNotItsEnd) {
  Folder folder;
  Editor editor(folder);
  editor.server_.receive("{not json", editor.now);
  ASSERT_FALSE(editor.received_.empty());
  EXPECT_EQ(editor.received_.back()["error"]["code"], -32700);
  EXPECT_EQ(editor.request("textDocument/signatureHelp", Editor::at("file:///x.rules", 0, 0))["error"]["code"], -32601);
  EXPECT_EQ(editor.request("textDocument/hover", Editor::at("file:///not-open.rules", 0, 0))["error"]["code"], -32602);
  EXPECT_EQ(editor.request("textDocument/hover", {{"textDocument", 3}})["error"]["code"], -32603);
  EXPECT_FALSE(editor.server_.exited());
}

TEST(MessageStream, AMessageSplitAcrossReadsIsOneMessageAndABrokenHeaderEndsTheStream) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  lsp::MessageReader reader(fds[0]);
  const std::string body = R"({"jsonrpc":"2.0","method":"initialized","params":{}})";
  const std::string framed = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  std::string got;
  ASSERT_EQ(::write(fds[1], framed.data(), 10), 10);
  EXPECT_EQ(reader.next(10, got), lsp::MessageReader::Status::timeout);
  ASSERT_EQ(::write(fds[1], framed.data() + 10, framed.size() - 10), static_cast<ssize_t>(framed.size() - 10));
  ASSERT_EQ(reader.next(1000, got), lsp::MessageReader::Status::message);
  EXPECT_EQ(got, body);
  const std::string broken = "Content-Length: many\r\n\r\n{}";
  ASSERT_EQ(::write(fds[1], broken.data(), broken.size()), static_cast<ssize_t>(broken.size()));
  EXPECT_EQ(reader.next(1000, got), lsp::MessageReader::Status::closed);
  EXPECT_EQ(reader.error(), "a message's Content-Length is no length: Content-Length: many");
  ::close(fds[0]);
  ::close(fds[1]);
}

}  // namespace
}  // namespace anygeo
