// The language server's answer to a keystroke: a change to a catalog file (a character typed
// at its end, then taken away) and its diagnostics published, as the editor waits for them.
// Each file's median over repetitions, in-process (the pipe's microseconds aside); the issue's
// budget is 10 ms for the catalog's largest file. Usage: bench_lsp [repetitions]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bench/measure.hpp"
#include "lsp/server.hpp"

namespace fs = std::filesystem;
using anygeo::lsp::Json;
using anygeo::lsp::Server;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Milliseconds from a change's arrival to its diagnostics' going out, the median of `repetitions`.
double change_to_diagnostics_ms(const fs::path& file, int repetitions) {
  std::size_t sent = 0;
  Server server([&](const Json&) { ++sent; });
  const auto now = Server::Clock::now();
  const auto message = [&](const char* method, Json params) {
    server.receive(Json{{"jsonrpc", "2.0"}, {"id", 1}, {"method", method}, {"params", std::move(params)}}.dump(), now);
  };
  message("initialize", {{"capabilities", Json::object()}});
  const std::string uri = anygeo::lsp::uri_of_path(fs::absolute(file).string());
  const std::string text = read(file);
  server.receive(Json{{"jsonrpc", "2.0"},
                      {"method", "textDocument/didOpen"},
                      {"params", {{"textDocument", {{"uri", uri}, {"version", 0}, {"text", text}}}}}}
                     .dump(),
                 now);
  server.publish_due(now);
  std::vector<double> ms;
  for (int i = 1; i <= repetitions; ++i) {
    const std::string edited = i % 2 ? text + " " : text;
    const auto start = std::chrono::steady_clock::now();
    server.receive(Json{{"jsonrpc", "2.0"},
                        {"method", "textDocument/didChange"},
                        {"params",
                         {{"textDocument", {{"uri", uri}, {"version", i}}}, {"contentChanges", {{{"text", edited}}}}}}}
                       .dump(),
                   start);
    const std::size_t before = sent;
    server.publish_due(start + Server::kQuietTime);
    ms.push_back(anygeo::bench::seconds_since(start) * 1000);
    if (sent == before) std::fprintf(stderr, "%s: no diagnostics were published\n", file.c_str());
  }
  return anygeo::bench::median(ms);
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 41;
  const fs::path catalog = fs::path(ANYGEO_SOURCE_DIR) / "rules";
  fs::path largest, slowest;
  double slowest_ms = 0;
  for (const auto& e : fs::recursive_directory_iterator(catalog)) {
    if (e.path().extension() != ".rules") continue;
    if (largest.empty() || fs::file_size(e.path()) > fs::file_size(largest)) largest = e.path();
    const double ms = change_to_diagnostics_ms(e.path(), 9);
    if (ms > slowest_ms) {
      slowest_ms = ms;
      slowest = e.path();
    }
  }
  const double largest_ms = change_to_diagnostics_ms(largest, repetitions);
  const double again_ms = change_to_diagnostics_ms(slowest, repetitions);
  std::printf("the largest file, %s (%ju bytes): a change answered in %.2f ms (median of %d; budget 10 ms)\n",
              fs::relative(largest, catalog).c_str(), static_cast<std::uintmax_t>(fs::file_size(largest)), largest_ms,
              repetitions);
  std::printf("the slowest file, %s: %.2f ms\n", fs::relative(slowest, catalog).c_str(), again_ms);
  return 0;
}
