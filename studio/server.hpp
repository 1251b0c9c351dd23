// The studio's HTTP server: the embedded page and the protocol of docs/studio.md, each request
// through the RequestGuard first.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "studio/live_run.hpp"
#include "studio/request_guard.hpp"
#include "studio/routes/file_changes.hpp"
#include "studio/run_slots.hpp"
#include "studio/workspace.hpp"

namespace httplib {
class Server;
}

namespace anygeo::studio {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 0;                             // 0: any free port
  std::uint64_t face_budget = 2'000'000;    // live runs: what the page may be asked to draw
  std::uint64_t export_limit = 10'000'000;  // exports: anygeo-run's own --max-faces default
  int waiting_limit = kWaitingLimit;        // runs and exports waiting for a slot, past which: 503
};

class StudioServer {
 public:
  // Throws std::runtime_error when PATH is not a folder or a rule or facade file.
  StudioServer(const std::filesystem::path& path, ServerOptions options);
  ~StudioServer();
  // Takes the port (the free one chosen for port 0); std::runtime_error saying why when it cannot.
  int bind();
  // Serves until stop() (from another thread); false when it could not serve at all.
  bool listen();
  void stop();
  std::string url() const;  // "http://127.0.0.1:8421/"
  const Workspace& workspace() const { return workspace_; }

 private:
  void route();

  ServerOptions options_;
  Workspace workspace_;
  LiveRuns runs_;
  std::unique_ptr<httplib::Server> http_;
  std::optional<RequestGuard> guard_;
  int port_ = 0;
  FileChanges changes_;
};

}  // namespace anygeo::studio
