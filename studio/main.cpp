// anygeo-studio: the rule files of a folder in a page (code editor beside a 3D view) served on
// this machine. The page and its protocol are docs/studio.md; this file turns options into a server.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <spawn.h>

#include <csignal>
#include <cstdio>

#include "studio/server.hpp"

extern char** environ;

namespace {

// The browser opens beside the server, which does not wait for it.
void open_in_browser(const std::string& url) {
  std::signal(SIGCHLD, SIG_IGN);  // not waited for: the kernel reaps it
  pid_t pid = 0;
  const char* argv[] = {"xdg-open", url.c_str(), nullptr};
  if (posix_spawnp(&pid, "xdg-open", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    fmt::print(stderr, "anygeo-studio: could not run xdg-open; open {} yourself\n", url);
}

}  // namespace

int main(int argc, char** argv) {
  anygeo::remove_temporaries_on_signals();
  CLI::App app("anygeo-studio: edit rule files beside their live 3D view, in a browser");
  std::string path;
  anygeo::studio::ServerOptions options;
  options.port = 8421;
  bool open = false;
  app.add_option("PATH", path, "a .rules or .facade file, or a folder of them: the workspace")->required();
  app.add_option("--port", options.port, "the port to listen on; 0 picks a free one")->check(CLI::Range(0, 65535));
  app.add_option("--host", options.host, "the address to listen on (this machine only, unless you say otherwise)");
  app.add_flag("--open", open, "open the page in the browser (xdg-open)");
  app.add_option("--face-budget", options.face_budget, "refuse live runs of more faces than this, before any work");
  app.add_option("--export-limit", options.export_limit,
                 "refuse exports of more faces than this, before any work (anygeo-run's --max-faces default)");
  CLI11_PARSE(app, argc, argv);
  try {
    anygeo::studio::StudioServer server(path, options);
    server.bind();
    fmt::print("anygeo-studio: serving {} at {}\n", path, server.url());
    std::fflush(stdout);
    if (open) open_in_browser(server.url());
    // Ctrl-C ends it as it ends anygeo-run: an export's temporary file removed on the way out.
    if (server.listen()) return 0;
    fmt::print(stderr, "anygeo-studio: the server stopped: it could not accept connections on {}\n", server.url());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "anygeo-studio: {}\n", e.what());
    return 1;
  }
}
