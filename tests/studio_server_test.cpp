// anygeo-studio's server, started in-process on a free port and spoken to over HTTP as the page
// speaks to it (docs/studio.md): the workspace, files, runs in the mesh format, watches, exports
// and each of its refusals.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <httplib.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include <nlohmann/json.hpp>

#include "studio/server.hpp"
#include "support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSub43 = "rules/q12_t9_p2_o10.rules";

// A response in the mesh format, read as the page reads it.
struct Mesh {
  json header;
  std::string bytes;

  explicit Mesh(std::string body) : bytes(std::move(body)) {
    EXPECT_EQ(bytes.substr(0, 4), "AGEO");
    std::uint32_t words[3];
    std::memcpy(words, bytes.data() + 4, sizeof words);
    EXPECT_EQ(words[0], 1u);
    EXPECT_EQ(words[1] % 8, 0u);
    header = json::parse(bytes.substr(16, words[1]));
  }
  template <typename T>
  std::vector<T> array(const std::string& name) const {
    const json& a = header.at("arrays").at(name);
    const std::size_t offset = a.at("offset"), length = a.at("length");
    EXPECT_EQ(offset % 8, 0u) << name;
    EXPECT_LE(offset + length * sizeof(T), bytes.size()) << name;
    std::vector<T> out(length);
    std::memcpy(out.data(), bytes.data() + offset, length * sizeof(T));
    return out;
  }
};

// A request on a socket of the test's own, which it closes before the answer comes, as a tab that
// closes or a fetch that is aborted does.
class AbandonedRequest {
 public:
  AbandonedRequest(int port, const std::string& target, const std::string& body)
      : socket_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::connect(socket_, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
    const std::string request = "POST " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                                "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
                                "\r\n\r\n" + body;
    EXPECT_EQ(::send(socket_, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  }
  ~AbandonedRequest() { close(); }
  AbandonedRequest(const AbandonedRequest&) = delete;
  AbandonedRequest& operator=(const AbandonedRequest&) = delete;
  void close() {
    if (socket_ >= 0) ::close(socket_);
    socket_ = -1;
  }

 private:
  int socket_;
};

// Whether `holds` came true within `limit`, asked every 10 ms.
template <typename Condition>
bool eventually(Condition holds, std::chrono::seconds limit) {
  const auto give_up = std::chrono::steady_clock::now() + limit;
  while (!holds()) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

class Studio : public ::testing::Test {
 protected:
  // A workspace of its own: a copy of rules/ (the tests write into it) and a facade.
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("anygeo-studio-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(test::source_path("rules"), dir_ / "rules", fs::copy_options::recursive);
    std::ofstream(dir_ / "wall.facade")
        << "columns 2 of 1\nrows (1)\npanel all use \"rules/q3_t5.rules\" generation 2\n"
        << "panel columns 2 use \"rules/q12_t9_p2_o10.rules\" generation 3\n";
    std::ofstream(dir_ / "notes.txt") << "not a rule file\n";
  }
  void TearDown() override {
    if (server_) {
      server_->stop();
      thread_.join();
    }
    fs::remove_all(dir_);
  }
  void start(std::uint64_t face_budget = 2'000'000, std::uint64_t export_limit = 10'000'000,
             int waiting_limit = studio::kWaitingLimit) {
    studio::ServerOptions options;
    options.face_budget = face_budget;
    options.export_limit = export_limit;
    options.waiting_limit = waiting_limit;
    server_ = std::make_unique<studio::StudioServer>(dir_, options);
    port_ = server_->bind();
    thread_ = std::thread([this] { server_->listen(); });
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(60);
    return c;
  }
  static std::string rules_text(const std::string& path) { return test::read_text(test::source_path(path)); }
  static json run_body(const std::string& path, const std::string& text, int generation,
                       const std::string& channel = "tab") {
    return {{"path", path}, {"text", text}, {"generation", generation}, {"channel", channel}};
  }
  Mesh run(const json& body) const {
    const auto res = client().Post("/api/run", body.dump(), "application/json");
    EXPECT_TRUE(res);
    EXPECT_EQ(res->status, 200) << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/x-anygeo-mesh");
    return Mesh(res->body);
  }
  // A watch of PATH by a page whose editor has VERSION, waiting on a thread of its own.
  std::future<httplib::Result> watching(const std::string& path, const std::string& version) const {
    return std::async(std::launch::async, [this, path, version] {
      return client().Get("/api/watch?path=" + path + "&version=" + version);
    });
  }
  // anygeo-run in the workspace, as the studio's X-Anygeo-Command would run it.
  std::string cli(const std::string& arguments, int& status) const {
    std::string out;
    status = test::run_command("cd " + dir_.string() + " && " + ANYGEO_RUN + " " + arguments, out);
    return out;
  }

  fs::path dir_;
  std::unique_ptr<studio::StudioServer> server_;
  std::thread thread_;
  int port_ = 0;
};

TEST_F(Studio, ServesThePageAndListsTheWorkspacesRuleAndFacadeFiles) {
  start();
  const auto page = client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<title>anygeo studio</title>"), std::string::npos);
  EXPECT_EQ(client().Get("/app.js")->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(client().Get("/nothing.js")->status, 404);

  const json workspace = json::parse(client().Get("/api/workspace")->body);
  EXPECT_EQ(workspace["root"], dir_.filename().string());
  EXPECT_TRUE(workspace["open"].is_null());
  EXPECT_EQ(workspace["face_budget"], 2'000'000);
  std::set<std::string> paths;
  for (const json& f : workspace["files"]) {
    paths.insert(f["path"].get<std::string>());
    EXPECT_EQ(f["kind"], f["path"].get<std::string>().ends_with(".facade") ? "facade" : "rules");
  }
  EXPECT_TRUE(paths.count(kSub43));
  EXPECT_TRUE(paths.count("rules/lib/q12.rules"));
  EXPECT_TRUE(paths.count("wall.facade"));
  EXPECT_FALSE(paths.count("notes.txt"));
}

TEST_F(Studio, AFileGivenAsThePathIsOpenedInItsFolder) {
  studio::StudioServer server(dir_ / "rules/q3_t5.rules", studio::ServerOptions{});
  EXPECT_EQ(server.workspace().root(), fs::canonical(dir_ / "rules"));
  EXPECT_EQ(server.workspace().opened(), "q3_t5.rules");
  EXPECT_THROW(studio::StudioServer(dir_ / "notes.txt", studio::ServerOptions{}), std::runtime_error);
  EXPECT_THROW(studio::StudioServer(dir_ / "missing", studio::ServerOptions{}), std::runtime_error);
}

TEST_F(Studio, TheEquivalentCommandQuotesAPathAShellWouldSplit) {
  start();
  json body = run_body("rules/my q12.rules", rules_text(kSub43), 1);
  body["defines"] = {{"w1", 0.5}};
  const Mesh mesh = run(body);
  EXPECT_TRUE(mesh.header["ok"]) << mesh.header["text"];
  EXPECT_EQ(mesh.header["command"], "anygeo-run 'rules/my q12.rules' -g 1 -D w1=0.5");
  EXPECT_EQ(mesh.header["params"][0]["value"], 0.5);
}

TEST_F(Studio, ARunOfSubdivisionFortyThreeAnswersItsFacesCornersAndMeasuresAsTheLibraryRunsThem) {
  start();
  const Mesh mesh = run(run_body(kSub43, rules_text(kSub43), 5));
  const json& h = mesh.header;
  ASSERT_TRUE(h["ok"]) << h.dump();
  EXPECT_FALSE(h["cancelled"]);
  EXPECT_EQ(h["faces"], 5752);
  EXPECT_EQ(h["rule_names"], json({"Q12", "T9", "P2", "O10"}));
  EXPECT_EQ(h["command"], "anygeo-run rules/q12_t9_p2_o10.rules -g 5");
  EXPECT_EQ(h["predicted"][0]["generation"], 6);
  EXPECT_EQ(h["predicted"][0]["faces"], "33560");

  // An independent path to the same faces: the library's own arrays, unwelded through face_corners.
  const Compilation<Program> compiled = compile_file(test::source_path(kSub43));
  RunSettings settings;
  settings.generations = 5;
  Plan planned = plan(*compiled.value, settings);
  MeshArrays expected;
  ArrayOutput arrays(planned, expected, ArraySettings{});
  const RunReport report = execute(planned, {&arrays.sink()});
  arrays.close();

  const auto positions = mesh.array<float>("positions");
  const auto sizes = mesh.array<std::uint8_t>("face_sizes");
  ASSERT_EQ(sizes.size(), expected.face_sizes.size());
  ASSERT_EQ(positions.size(), expected.face_corners.size() * 3);
  EXPECT_EQ(h["corners"], expected.face_corners.size());
  for (std::size_t c = 0; c < expected.face_corners.size(); ++c)
    for (int axis = 0; axis < 3; ++axis)
      ASSERT_EQ(positions[c * 3 + axis], expected.positions[expected.face_corners[c]][axis]) << "corner " << c;
  EXPECT_TRUE(std::equal(sizes.begin(), sizes.end(), expected.face_sizes.begin()));
  const auto rules = mesh.array<std::uint32_t>("face_rule"), roots = mesh.array<std::uint32_t>("face_root");
  EXPECT_TRUE(std::equal(rules.begin(), rules.end(), expected.rule.begin()));
  EXPECT_TRUE(std::equal(roots.begin(), roots.end(), expected.root.begin()));

  // Fans and outlines index each face's own corners.
  const auto triangles = mesh.array<std::uint32_t>("triangles"), outline = mesh.array<std::uint32_t>("outline");
  EXPECT_EQ(triangles.size(), (expected.face_corners.size() - 2 * sizes.size()) * 3);
  EXPECT_EQ(h["triangles"], triangles.size() / 3);
  EXPECT_EQ(outline.size(), expected.face_corners.size() * 2);
  EXPECT_EQ(std::vector<std::uint32_t>(triangles.begin(), triangles.begin() + 3),
            (std::vector<std::uint32_t>{0, 1, 2}));
  const std::uint32_t first = sizes[0];
  EXPECT_EQ(outline[2 * first - 1], 0u);  // the first face's last edge closes it
  EXPECT_EQ(outline[2 * first], first);   // the second face's first edge starts at its own corner

  // Each face's measures are the bits --stats folds: their extremes are the document's.
  const auto area = mesh.array<float>("face_area"), jaggedness = mesh.array<float>("face_jaggedness");
  const json& g5 = h["stats"]["generations"][5];
  EXPECT_EQ(h["stats"]["document"], "stats");
  EXPECT_EQ(g5["faces"], 5752);
  EXPECT_EQ(*std::min_element(area.begin(), area.end()), g5["area"]["min"].get<float>());
  EXPECT_EQ(*std::max_element(area.begin(), area.end()), g5["area"]["max"].get<float>());
  EXPECT_EQ(*std::min_element(jaggedness.begin(), jaggedness.end()), g5["jaggedness"]["min"].get<float>());
  EXPECT_EQ(*std::max_element(jaggedness.begin(), jaggedness.end()), g5["jaggedness"]["max"].get<float>());
  EXPECT_EQ(report.generations[5].min_area, g5["area"]["min"].get<float>());
  const auto generation = mesh.array<std::uint8_t>("face_generation");
  EXPECT_TRUE(std::all_of(generation.begin(), generation.end(), [](std::uint8_t g) { return g == 5; }));
}

TEST_F(Studio, TextWithASyntaxErrorAnswersNotOkWithTheCommandLinesDiagnostics) {
  start();
  const std::string text = rules_text(kSub43) + "param = 0.5\n";
  std::ofstream(dir_ / "rules/broken.rules") << text;
  const Mesh mesh = run(run_body("rules/broken.rules", text, 5));
  EXPECT_FALSE(mesh.header["ok"]);
  EXPECT_FALSE(mesh.header.contains("arrays"));
  int status = 0;
  EXPECT_EQ(mesh.header["text"], cli("rules/broken.rules -g 5", status));
  EXPECT_EQ(status, 1);
  EXPECT_EQ(mesh.header["diagnostics"], json::parse(cli("rules/broken.rules -g 5 --diagnostics json", status)));
  EXPECT_GE(mesh.header["diagnostics"]["errors"], 1);
  // A missing import reads as the command line says it.
  const Mesh missing = run(run_body("rules/broken.rules", "import Q from \"lib/none.rules\"\n", 1));
  std::ofstream(dir_ / "rules/broken.rules") << "import Q from \"lib/none.rules\"\n";
  EXPECT_EQ(missing.header["text"], cli("rules/broken.rules", status));
}

TEST_F(Studio, ANewerRunOnAChannelCancelsTheOlderOne) {
  start(10'000'000);
  // The older run imports a FIFO: it is held inside its compilation (its place on the channel
  // taken) until the test writes the import, so the newer one surely comes while it is in progress.
  const fs::path fifo = dir_ / "rules/lib/held.rules";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string text = rules_text(kSub43);
  text.replace(text.find("lib/q12.rules"), 13, "lib/held.rules");
  auto older = std::async(std::launch::async, [&] { return run(run_body(kSub43, text, 9, "tab")); });
  int writer = -1;
  for (int tries = 0; writer < 0 && tries < 1000; ++tries) {
    writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // fails until the older run opens it to read
    if (writer < 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(writer, 0);
  const Mesh newer = run(run_body(kSub43, rules_text(kSub43), 2, "tab"));
  const std::string held = rules_text("rules/lib/q12.rules");
  ASSERT_EQ(::write(writer, held.data(), held.size()), static_cast<ssize_t>(held.size()));
  ::close(writer);
  const Mesh cancelled = older.get();
  EXPECT_TRUE(cancelled.header["cancelled"]) << cancelled.header.dump().substr(0, 300);
  EXPECT_FALSE(cancelled.header.contains("arrays"));
  EXPECT_TRUE(newer.header["ok"]);
  EXPECT_FALSE(newer.header["cancelled"]);
  EXPECT_EQ(newer.header["faces"], 32);  // Subdivision 43's generation 2
  // Another channel's run is not this one's to cancel.
  auto other =
      std::async(std::launch::async, [&] { return run(run_body(kSub43, rules_text(kSub43), 3, "other tab")); });
  EXPECT_TRUE(run(run_body(kSub43, rules_text(kSub43), 3, "tab")).header["ok"]);
  EXPECT_TRUE(other.get().header["ok"]);
}

TEST_F(Studio, ARunNumberedBelowTheChannelsLatestIsCancelledEvenWhenItArrivesLater) {
  start(10'000'000);
  json newer = run_body(kSub43, rules_text(kSub43), 2, "tab");
  newer["sequence"] = 7;
  EXPECT_TRUE(run(newer).header["ok"]);
  // The page's request for generation 9 came first and reaches the server last: it must not run.
  json older = run_body(kSub43, rules_text(kSub43), 9, "tab");
  older["sequence"] = 6;
  const Mesh late = run(older);
  EXPECT_TRUE(late.header["cancelled"]) << late.header.dump().substr(0, 300);
  EXPECT_FALSE(late.header.contains("arrays"));
  // A newer number runs, and another tab's numbers are its own.
  older["sequence"] = 8;
  older["generation"] = 3;
  EXPECT_EQ(run(older).header["faces"], 172);
  older["channel"] = "other tab";
  older["sequence"] = 1;
  EXPECT_TRUE(run(older).header["ok"]);
}

TEST_F(Studio, ABusyStudioAnswers503AndAClientThatGoesMidRunOrMidExportGivesItsSlotBackAtOnce) {
  // No room to wait: once the two slots are taken, a third request is refused at once. Generation
  // 11 (208 million faces) takes minutes to make: only the client's going can end it this soon.
  start(1'000'000'000, 1'000'000'000, 0);
  const std::string text = rules_text(kSub43);
  json exported = run_body(kSub43, text, 11, "");
  exported["format"] = "obj";
  AbandonedRequest running(port_, "/api/run", run_body(kSub43, text, 11, "gone").dump());
  AbandonedRequest exporting(port_, "/api/export", exported.dump());
  // Both must be in their slots before the first probe: a probe holding a slot for the moment it
  // runs would have one of them refused (no room to wait), and then no probe ever could be.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const json probe = run_body(kSub43, text, 1, "probe");
  httplib::Response refused;
  ASSERT_TRUE(eventually(
      [&] {
        const auto res = client().Post("/api/run", probe.dump(), "application/json");
        if (res) refused = *res;
        return res && res->status == 503;
      },
      std::chrono::seconds(60)));
  EXPECT_NE(json::parse(refused.body)["error"].get<std::string>().find("the studio is busy"), std::string::npos)
      << refused.body;
  EXPECT_EQ(refused.get_header_value("Retry-After"), "1");

  running.close();
  exporting.close();
  const auto closed = std::chrono::steady_clock::now();
  ASSERT_TRUE(eventually([&] { return client().Post("/api/run", probe.dump(), "application/json")->status == 200; },
                         std::chrono::seconds(60)));
  // Seconds at most, even under the sanitizers, where the runs themselves would take many minutes.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - closed).count(), 5.0);
  EXPECT_EQ(run(probe).header["faces"], 5);
}

TEST_F(Studio, ARunWaitingForASlotIsCancelledByANewerOneOnItsChannelWhichRunsOnceASlotFrees) {
  start();
  // Two exports hold the two slots: each imports a FIFO, and so waits inside its compilation, in
  // its slot, until the test writes the import.
  std::string text = rules_text(kSub43);
  std::vector<int> writers;
  std::vector<std::future<httplib::Result>> exports;
  for (const char* held : {"held1", "held2"}) {
    const fs::path fifo = dir_ / "rules/lib" / (std::string(held) + ".rules");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    json body = run_body(kSub43, text, 2, "");
    body["text"] = std::string(text).replace(text.find("lib/q12.rules"), 13, "lib/" + std::string(held) + ".rules");
    body["format"] = "obj";
    exports.push_back(std::async(std::launch::async, [this, body] {
      return client().Post("/api/export", body.dump(), "application/json");
    }));
    int writer = -1;
    for (int tries = 0; writer < 0 && tries < 1000; ++tries) {
      writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // fails until the export opens it to read
      if (writer < 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GE(writer, 0);
    writers.push_back(writer);
  }
  json older = run_body(kSub43, text, 2, "tab");
  older["sequence"] = 1;
  auto waiting = std::async(std::launch::async, [&] { return run(older); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // long enough to be waiting
  json newer = run_body(kSub43, text, 3, "tab");
  newer["sequence"] = 2;
  auto replacing = std::async(std::launch::async, [&] { return run(newer); });
  const Mesh cancelled = waiting.get();
  EXPECT_TRUE(cancelled.header["cancelled"]) << cancelled.header.dump().substr(0, 300);
  EXPECT_FALSE(cancelled.header.contains("arrays"));

  const std::string import = rules_text("rules/lib/q12.rules");
  for (const int writer : writers) {
    ASSERT_EQ(::write(writer, import.data(), import.size()), static_cast<ssize_t>(import.size()));
    ::close(writer);
  }
  for (auto& exported : exports) EXPECT_EQ(exported.get()->status, 200);
  EXPECT_EQ(replacing.get().header["faces"], 172);  // generation 3
}

TEST_F(Studio, ARunOverTheBudgetAnswersThePredictedCountAndNoArrays) {
  start();
  json body = run_body(kSub43, rules_text(kSub43), 5);
  body["max_faces"] = 1000;
  const Mesh mesh = run(body);
  EXPECT_TRUE(mesh.header["over_budget"]);
  EXPECT_EQ(mesh.header["predicted_faces"], "5752");
  EXPECT_EQ(mesh.header["max_faces"], 1000);
  EXPECT_FALSE(mesh.header.contains("arrays"));
  // The request cannot raise the server's own budget.
  body["max_faces"] = 100'000'000;
  body["generation"] = 9;
  EXPECT_TRUE(run(body).header["over_budget"]);
}

TEST_F(Studio, APutSavesAtomicallyAndAStaleVersionIsAConflict) {
  start();
  const json file = json::parse(client().Get("/api/file?path=rules/q3_t5.rules")->body);
  EXPECT_EQ(file["text"], rules_text("rules/q3_t5.rules"));
  const std::string edited = file["text"].get<std::string>() + "# edited\n";
  const auto saved = client().Put("/api/file?path=rules/q3_t5.rules",
                                  json({{"text", edited}, {"version", file["version"]}}).dump(), "application/json");
  ASSERT_EQ(saved->status, 200) << saved->body;
  EXPECT_EQ(test::read_text((dir_ / "rules/q3_t5.rules").string()), edited);
  const std::string version = json::parse(saved->body)["version"];
  EXPECT_NE(version, file["version"]);
  EXPECT_EQ(json::parse(client().Get("/api/file?path=rules/q3_t5.rules")->body)["version"], version);

  const auto stale = client().Put("/api/file?path=rules/q3_t5.rules",
                                  json({{"text", "lost"}, {"version", file["version"]}}).dump(), "application/json");
  EXPECT_EQ(stale->status, 409);
  EXPECT_EQ(test::read_text((dir_ / "rules/q3_t5.rules").string()), edited);
  const auto forced = client().Put("/api/file?path=new.rules", json({{"text", "# new\n"}, {"version", nullptr}}).dump(),
                                   "application/json");
  EXPECT_EQ(forced->status, 200);
  for (const auto& entry : fs::directory_iterator(dir_ / "rules"))  // no temporary file left beside it
    EXPECT_TRUE(entry.is_directory() || entry.path().extension() == ".rules" || entry.path().extension() == ".md")
        << entry.path();
}

TEST_F(Studio, AWatchAnswersWithinASecondOfAnEditOnDisk) {
  start();
  const json file = json::parse(client().Get("/api/file?path=rules/q3_t5.rules")->body);
  const auto begin = std::chrono::steady_clock::now();
  auto watch = watching("rules/q3_t5.rules", file["version"]);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto edited = std::chrono::steady_clock::now();
  std::ofstream(dir_ / "rules/q3_t5.rules", std::ios::app) << "# edited elsewhere\n";
  const auto res = watch.get();
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_LT(std::chrono::steady_clock::now() - edited, std::chrono::seconds(1));
  EXPECT_GT(edited - begin, std::chrono::milliseconds(150));  // it waited for the edit
  const json changed = json::parse(res->body);
  EXPECT_NE(changed["version"], file["version"]);
  EXPECT_NE(changed["text"].get<std::string>().find("# edited elsewhere"), std::string::npos);
}

TEST_F(Studio, ASaveThroughTheStudioWakesAWaitingWatchWithTheSavedText) {
  start();
  const json file = json::parse(client().Get("/api/file?path=rules/q3_t5.rules")->body);
  auto watch = watching("rules/q3_t5.rules", file["version"]);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string edited = file["text"].get<std::string>() + "# saved in another tab\n";
  const auto saved = client().Put("/api/file?path=rules/q3_t5.rules",
                                  json({{"text", edited}, {"version", file["version"]}}).dump(), "application/json");
  ASSERT_EQ(saved->status, 200) << saved->body;
  const auto res = watch.get();
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  const json changed = json::parse(res->body);
  EXPECT_EQ(changed["text"], edited);
  EXPECT_EQ(changed["version"], json::parse(saved->body)["version"]);
}

TEST_F(Studio, StoppingTheServerReleasesAWaitingWatchAtOnce) {
  start();
  const json file = json::parse(client().Get("/api/file?path=rules/q3_t5.rules")->body);
  auto watch = watching("rules/q3_t5.rules", file["version"]);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto stopped = std::chrono::steady_clock::now();
  server_->stop();
  const auto res = watch.get();
  thread_.join();
  server_.reset();
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 204);
  EXPECT_LT(std::chrono::steady_clock::now() - stopped, std::chrono::seconds(5));  // not the watch's 20 s
}

TEST_F(Studio, AnExportIsTheFileItsCommandWrites) {
  start();
  json body = run_body(kSub43, rules_text(kSub43), 4);
  body["format"] = "dxf";
  const auto res = client().Post("/api/export", body.dump(), "application/json");
  ASSERT_EQ(res->status, 200) << res->body;
  const std::string command = res->get_header_value("X-Anygeo-Command");
  EXPECT_EQ(command, "anygeo-run rules/q12_t9_p2_o10.rules -g 4 -o q12_t9_p2_o10.g4.dxf");
  EXPECT_EQ(res->get_header_value("Content-Disposition"), "attachment; filename=\"q12_t9_p2_o10.g4.dxf\"");
  int status = 0;
  cli(command.substr(std::strlen("anygeo-run ")), status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(res->body, test::read_text((dir_ / "q12_t9_p2_o10.g4.dxf").string()));
  // And a DXF reader reads it back: the faces of generation 4 and their outlines.
  std::ofstream(dir_ / "export.dxf", std::ios::binary) << res->body;
  std::string out;
  EXPECT_EQ(
      test::run_command("/usr/bin/python3 -c 'import ezdxf,sys; d=ezdxf.readfile(sys.argv[1]); "
                        "print(len(d.modelspace().query(\"3DFACE\")) + len(d.modelspace().query(\"POLYLINE\")))' " +
                            (dir_ / "export.dxf").string(),
                        out),
      0)
      << out;
  EXPECT_GT(std::stoi(out), 0) << out;
}

// The view colours and the inspector name each face's own generation: the glass of a framed
// panel was made in generation 1 and kept, its border in the generation shown.
TEST_F(Studio, EachFaceOfTheMeshSaysTheGenerationItWasMadeIn) {
  start();
  const Mesh mesh = run(run_body("rules/framed_centre.rules", rules_text("examples/choices/framed_centre.rules"), 4));
  ASSERT_TRUE(mesh.header["ok"]) << mesh.header.dump().substr(0, 300);
  const auto made = mesh.array<std::uint8_t>("face_generation");
  const auto materials = mesh.array<std::uint32_t>("face_material");
  const auto glass =
      static_cast<std::uint32_t>(std::find(mesh.header["materials"].begin(), mesh.header["materials"].end(), "glass") -
                                 mesh.header["materials"].begin());
  ASSERT_EQ(made.size(), 257u);
  for (std::size_t f = 0; f < made.size(); ++f) EXPECT_EQ(made[f], materials[f] == glass ? 1 : 4) << "face " << f;
}

// A rule of chance: the seed reaches the run, its command and its export, which is the file the
// command writes.
TEST_F(Studio, TheSeedPicksARuleOfChancesOutcomesInTheRunItsCommandAndItsExport) {
  start();
  const std::string text = rules_text("examples/choices/weathered.rules");
  json body = run_body("rules/weathered.rules", text, 4);
  const Mesh seed_0 = run(body);
  body["seed"] = 7;
  const Mesh seed_7 = run(body);
  ASSERT_TRUE(seed_7.header["ok"]) << seed_7.header.dump().substr(0, 300);
  EXPECT_EQ(seed_7.header["command"], "anygeo-run rules/weathered.rules -g 4 --seed 7");
  EXPECT_EQ(seed_0.header["command"], "anygeo-run rules/weathered.rules -g 4");
  EXPECT_NE(seed_7.array<float>("positions"), seed_0.array<float>("positions"));
  EXPECT_EQ(run(body).array<float>("positions"), seed_7.array<float>("positions"));
  // Each face's material, as the library's arrays have it.
  const Compilation<Program> compiled = compile_text("weathered.rules", text);
  RunSettings settings;
  settings.generations = 4;
  settings.seed = 7;
  Plan planned = plan(*compiled.value, settings);
  MeshArrays expected;
  ArrayOutput arrays(planned, expected, ArraySettings{});
  execute(planned, {&arrays.sink()});
  arrays.close();
  EXPECT_EQ(seed_7.header["materials"], json(compiled.value->material_names()));
  const auto materials = seed_7.array<std::uint32_t>("face_material");
  EXPECT_TRUE(std::equal(materials.begin(), materials.end(), expected.material.begin(), expected.material.end()));
  EXPECT_TRUE(std::count(materials.begin(), materials.end(), 0u) < static_cast<std::ptrdiff_t>(materials.size()));
  std::ofstream(dir_ / "rules/weathered.rules") << text;
  body["format"] = "obj";
  const auto res = client().Post("/api/export", body.dump(), "application/json");
  ASSERT_EQ(res->status, 200) << res->body;
  const std::string command = res->get_header_value("X-Anygeo-Command");
  EXPECT_EQ(command, "anygeo-run rules/weathered.rules -g 4 --seed 7 -o weathered.g4.obj");
  int status = 0;
  cli(command.substr(std::strlen("anygeo-run ")), status);
  ASSERT_EQ(status, 0);
  // With materials, the OBJ and the .mtl its mtllib names come as one zip (one download), each
  // stored as the command writes it.
  EXPECT_EQ(res->get_header_value("Content-Disposition"), "attachment; filename=\"weathered.g4.zip\"");
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/zip");
  const std::string zip = (dir_ / "download.zip").string();
  std::ofstream(zip, std::ios::binary) << res->body;
  std::string members;
  ASSERT_EQ(
      test::run_command("/usr/bin/python3 -c \"import sys, zipfile\nz = zipfile.ZipFile(sys.argv[1])\n"
                        "for n in z.namelist(): print(n, z.read(n) == open(sys.argv[2] + '/' + n, 'rb').read())\" " +
                            zip + " " + dir_.string(),
                        members),
      0)
      << members;
  EXPECT_EQ(members, "weathered.g4.obj True\nweathered.g4.mtl True\n");
  const std::string obj = test::read_text((dir_ / "weathered.g4.obj").string());
  EXPECT_NE(obj.find("\nmtllib weathered.g4.mtl\n"), std::string::npos);
  EXPECT_NE(obj.find("\nusemtl frame\n"), std::string::npos);
  // Other formats hold their materials in the one file.
  body["format"] = "dxf";
  EXPECT_EQ(client().Post("/api/export", body.dump(), "application/json")->get_header_value("Content-Disposition"),
            "attachment; filename=\"weathered.g4.dxf\"");
}

// A generation too large to draw can still be exported, up to the export limit; it is sent from
// its file, so its bytes are whole however large it is.
// Every format, and a facade, is the file its command writes, with its content type; an export
// the studio cannot make is a 400 saying why.
TEST_F(Studio, EachFormatAndAFacadeExportAsTheirCommandsFilesAndAnUnknownFormatOrColouringIsRefused) {
  start();
  const std::vector<std::pair<std::string, std::string>> formats = {{"png", "image/png"},
                                                                    {"svg", "image/svg+xml"},
                                                                    {"glb", "model/gltf-binary"},
                                                                    {"ply", "application/octet-stream"}};
  for (const auto& [format, type] : formats) {
    json body = run_body(kSub43, rules_text(kSub43), 3);
    body["format"] = format;
    const auto res = client().Post("/api/export", body.dump(), "application/json");
    ASSERT_EQ(res->status, 200) << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), type);
    int status = 0;
    cli(res->get_header_value("X-Anygeo-Command").substr(std::strlen("anygeo-run ")), status);
    ASSERT_EQ(status, 0);
    EXPECT_EQ(res->body, test::read_text((dir_ / ("q12_t9_p2_o10.g3." + format)).string())) << format;
  }
  json facade = run_body("wall.facade", test::read_text((dir_ / "wall.facade").string()), 0);
  facade["format"] = "obj";
  const auto wall = client().Post("/api/export", facade.dump(), "application/json");
  ASSERT_EQ(wall->status, 200) << wall->body;
  EXPECT_EQ(wall->get_header_value("Content-Disposition"), "attachment; filename=\"wall.obj\"");
  int status = 0;
  cli(wall->get_header_value("X-Anygeo-Command").substr(std::strlen("anygeo-run ")), status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(wall->body, test::read_text((dir_ / "wall.obj").string()));

  for (const char* format : {"stl", "3mf"}) {
    json solid = run_body(kSub43, rules_text(kSub43), 3);
    solid["format"] = format;
    solid["solid"] = {{"thickness", 0.05}, {"frame", 0.01}, {"scale", 2}};
    const auto made = client().Post("/api/export", solid.dump(), "application/json");
    ASSERT_EQ(made->status, 200) << made->body;
    const std::string command = made->get_header_value("X-Anygeo-Command");
    EXPECT_NE(command.find("--solid 0.05 --frame-width 0.01 --scale 2"), std::string::npos) << command;
    int status = 0;
    cli(command.substr(std::strlen("anygeo-run ")), status);
    ASSERT_EQ(status, 0);
    EXPECT_EQ(made->body, test::read_text((dir_ / fmt::format("q12_t9_p2_o10.g3.{}", format)).string())) << format;
    solid["solid"] = {{"thickness", -1}};
    const auto thin = client().Post("/api/export", solid.dump(), "application/json");
    EXPECT_EQ(thin->status, 400);
    EXPECT_NE(thin->body.find("the thickness must be a number more than 0"), std::string::npos) << thin->body;
  }
  for (const char* format : {"svg", "dxf"}) {
    json sheet = run_body(kSub43, rules_text(kSub43), 3);
    sheet["format"] = format;
    sheet["cut_sheet"] = {{"frame", 0.5}, {"scale", 93.5}, {"width", 300}, {"height", 200}};
    const auto made = client().Post("/api/export", sheet.dump(), "application/json");
    ASSERT_EQ(made->status, 200) << made->body;
    const std::string file = fmt::format("q12_t9_p2_o10.g3.cut.{}", format);
    EXPECT_EQ(made->get_header_value("Content-Disposition"), "attachment; filename=\"" + file + "\"");
    const std::string command = made->get_header_value("X-Anygeo-Command");
    EXPECT_NE(command.find("--cut-sheet " + file + " --frame-width 0.5 --scale 93.5 --sheet-size 300x200"),
              std::string::npos)
        << command;
    int status = 0;
    cli(command.substr(std::strlen("anygeo-run ")), status);
    ASSERT_EQ(status, 0);
    EXPECT_EQ(made->body, test::read_text((dir_ / file).string())) << format;
    sheet["format"] = "obj";
    const auto drawing = client().Post("/api/export", sheet.dump(), "application/json");
    EXPECT_EQ(drawing->status, 400);
    EXPECT_NE(drawing->body.find("a cut sheet is an svg or a dxf"), std::string::npos) << drawing->body;
  }
  json bad = run_body(kSub43, rules_text(kSub43), 3);
  bad["format"] = "stl";
  auto refused = client().Post("/api/export", bad.dump(), "application/json");
  EXPECT_EQ(refused->status, 400);
  EXPECT_NE(json::parse(refused->body)["error"].get<std::string>().find("stl"), std::string::npos) << refused->body;
  bad["format"] = "png";
  bad["color_by"] = "mood";
  refused = client().Post("/api/export", bad.dump(), "application/json");
  EXPECT_EQ(refused->status, 400);
  EXPECT_NE(json::parse(refused->body)["error"].get<std::string>().find("mood"), std::string::npos) << refused->body;
}

TEST_F(Studio, AnExportPastTheFaceBudgetIsMadeUpToTheExportLimit) {
  start(1'000, 40'000);
  json body = run_body(kSub43, rules_text(kSub43), 6);  // 33,560 faces
  const auto refused = client().Post("/api/run", body.dump(), "application/json");
  ASSERT_EQ(refused->status, 200);
  EXPECT_TRUE(Mesh(refused->body).header["over_budget"]);
  body["format"] = "ply";
  const auto res = client().Post("/api/export", body.dump(), "application/json");
  ASSERT_EQ(res->status, 200) << res->body;
  int status = 0;
  cli(res->get_header_value("X-Anygeo-Command").substr(std::strlen("anygeo-run ")), status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(res->body, test::read_text((dir_ / "q12_t9_p2_o10.g6.ply").string()));
  body["generation"] = 7;  // 190,696 faces
  const auto past = client().Post("/api/export", body.dump(), "application/json");
  EXPECT_EQ(past->status, 400) << past->body;
  EXPECT_NE(past->body.find("190,696"), std::string::npos) << past->body;
}

TEST_F(Studio, AFacadeRunAnswersItsPanelsAndEachFacesPanel) {
  start();
  const Mesh mesh = run(run_body("wall.facade", test::read_text((dir_ / "wall.facade").string()), 0));
  const json& h = mesh.header;
  ASSERT_TRUE(h["ok"]) << h.dump().substr(0, 500);
  ASSERT_EQ(h["panels"].size(), 2u);
  EXPECT_EQ(h["panels"][0]["file"], "rules/q3_t5.rules");
  EXPECT_EQ(h["panels"][1]["generation"], 3);
  const auto panel = mesh.array<std::uint32_t>("face_panel");
  EXPECT_EQ(panel.size(), h["faces"].get<std::size_t>());
  EXPECT_EQ(panel.front(), 0u);
  EXPECT_EQ(panel.back(), 1u);
  EXPECT_EQ(h["panels"][1]["bounds"][0], 1.0f);  // the second column starts at x = 1
  EXPECT_EQ(h["panels"][1]["bounds"][3], 2.0f);
  EXPECT_EQ(h["command"], "anygeo-run wall.facade");
}

TEST_F(Studio, AContactSheetIsAPicture) {
  start();
  const auto res = client().Get("/api/sheet?path=rules/q3_t5.rules");
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(res->body.substr(1, 3), "PNG");
  EXPECT_EQ(client().Get("/api/sheet?path=rules/q3_t5.rules")->body, res->body);  // cached by version
  EXPECT_EQ(client().Get("/api/sheet?path=wall.facade")->status, 400);
}

TEST_F(Studio, ARequestForAnotherHostIsRefused) {
  start();
  httplib::Headers rebound{{"Host", "attacker.example:" + std::to_string(port_)}};
  EXPECT_EQ(client().Get("/api/workspace", rebound)->status, 403);
  EXPECT_EQ(client().Get("/", rebound)->status, 403);
  EXPECT_EQ(client().Get("/api/workspace", {{"Host", "localhost:" + std::to_string(port_)}})->status, 200);
}

TEST_F(Studio, APutOrPostFromAnotherSiteIsRefused) {
  start();
  const std::string body = run_body(kSub43, rules_text(kSub43), 1).dump();
  EXPECT_EQ(client().Post("/api/run", {{"Origin", "https://attacker.example"}}, body, "application/json")->status, 403);
  EXPECT_EQ(client()
                .Put("/api/file?path=rules/q3_t5.rules", {{"Origin", "http://localhost:1"}},
                     R"({"text": "x", "version": null})", "application/json")
                ->status,
            403);
  EXPECT_EQ(test::read_text((dir_ / "rules/q3_t5.rules").string()), rules_text("rules/q3_t5.rules"));
  const std::string own = "http://127.0.0.1:" + std::to_string(port_);
  EXPECT_EQ(client().Post("/api/run", {{"Origin", own}}, body, "application/json")->status, 200);
}

TEST_F(Studio, PathsOutsideTheWorkspaceAreRefused) {
  start();
  std::ofstream(dir_.parent_path() / "outside.rules") << "# outside\n";
  fs::create_symlink(dir_.parent_path() / "outside.rules", dir_ / "link.rules");
  for (const std::string& path :
       std::vector<std::string>{"../outside.rules", "rules/../../outside.rules", (dir_ / "rules/q3_t5.rules").string(),
                                "/etc/passwd", "link.rules"}) {
    EXPECT_EQ(client().Get("/api/file", httplib::Params{{"path", path}}, httplib::Headers{})->status, 403) << path;
    const json body = run_body(path, "# x\n", 0);
    EXPECT_EQ(client().Post("/api/run", body.dump(), "application/json")->status, 403) << path;
  }
  EXPECT_EQ(client().Get("/api/file?path=rules%2Fq3_t5.rules%00.txt")->status, 400);
  EXPECT_EQ(client().Get("/api/file?path=notes.txt")->status, 403);
  // An import that climbs out is the compiler's error, read nowhere.
  const Mesh mesh = run(run_body("rules/q3_t5.rules", "import Q3 from \"../../outside.rules\"\n", 1));
  EXPECT_FALSE(mesh.header["ok"]);
  EXPECT_NE(mesh.header["text"].get<std::string>().find("leaves the workspace"), std::string::npos)
      << mesh.header["text"];
  fs::remove(dir_.parent_path() / "outside.rules");
}

TEST_F(Studio, WritesAreOfRuleAndFacadeFilesOnly) {
  start();
  for (const std::string& path : std::vector<std::string>{"notes.txt", "rules/evil.sh", "rules/lib", "x.obj"}) {
    const auto res = client().Put("/api/file?path=" + path, R"({"text": "x", "version": null})", "application/json");
    EXPECT_EQ(res->status, 403) << path;
  }
  EXPECT_EQ(test::read_text((dir_ / "notes.txt").string()), "not a rule file\n");
  EXPECT_FALSE(fs::exists(dir_ / "rules/evil.sh"));
}

TEST_F(Studio, ABodyOverFourMegabytesIsRefused) {
  start();
  const std::string text(studio::kMaxBodyBytes + 1, '#');
  const auto res =
      client().Put("/api/file?path=big.rules", json({{"text", text}, {"version", nullptr}}).dump(), "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 413);
  EXPECT_EQ(json::parse(res->body)["error"], "the request's body is over the studio's limit of 4 MB");
  EXPECT_FALSE(fs::exists(dir_ / "big.rules"));
}

TEST_F(Studio, HostileRuleTextAnswersWithAnErrorNotACrashOrAHang) {
  start();
  const std::string deep = "param w = " + std::string(100000, '(') + "1\nrule T <A B C> { face A B C }\n";
  const Mesh nested = run(run_body("deep.rules", deep, 1));
  EXPECT_FALSE(nested.header["ok"]);
  EXPECT_NE(nested.header["text"].get<std::string>().find("nested too deeply"), std::string::npos);
  const Mesh far = run(run_body(kSub43, rules_text(kSub43), 1000));
  EXPECT_FALSE(far.header["ok"]);
  EXPECT_NE(far.header["error"].get<std::string>().find("generation 24 at most"), std::string::npos)
      << far.header.dump();
  const Mesh huge = run(run_body(kSub43, rules_text(kSub43), 20));
  EXPECT_TRUE(huge.header["over_budget"]);
  const std::string facade = "columns 1 of 1\nrows (1)\npanel all use \"rules/q12_t9_p2_o10.rules\" generation ";
  const Mesh far_panel = run(run_body("wall.facade", facade + "1000\n", 0));
  EXPECT_FALSE(far_panel.header["ok"]);
  EXPECT_NE(far_panel.header["text"].get<std::string>().find("panels run generations 0 to 24"), std::string::npos);
  EXPECT_TRUE(run(run_body("wall.facade", facade + "24\n", 0)).header["over_budget"]);
  EXPECT_EQ(client().Post("/api/run", "{not json", "application/json")->status, 400);
  EXPECT_EQ(
      client().Post("/api/run", R"({"path": "a.rules", "text": "", "generation": -1})", "application/json")->status,
      400);
}

}  // namespace
}  // namespace anygeo
