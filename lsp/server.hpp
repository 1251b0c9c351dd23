// The language server: the protocol's lifecycle (initialize, shutdown, exit), each request
// handed to its feature (lsp/features.hpp), and diagnostics published once a document has been
// quiet for a moment, so that typing is not answered keystroke by keystroke. It does no I/O of
// its own: messages come in as text and go out through `send`, so that the tests drive it as
// the editor does.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "lsp/workspace.hpp"

namespace anygeo::lsp {

class Server {
 public:
  using Clock = std::chrono::steady_clock;
  // How long a changed document waits, with no further change, before its diagnostics are made:
  // about the pause between words when typing, well under what reads as lag.
  static constexpr std::chrono::milliseconds kQuietTime{150};

  explicit Server(std::function<void(const Json&)> send) : send_(std::move(send)) {}

  // One message's body. A body that is no JSON is answered with the protocol's parse error.
  void receive(const std::string& body, Clock::time_point now);
  // Publishes the diagnostics of the documents quiet for kQuietTime by `now`.
  void publish_due(Clock::time_point now);
  // When publish_due next has something to do.
  std::optional<Clock::time_point> next_due() const;

  bool exited() const { return exited_; }
  // As the protocol says: 0 where shutdown came before exit (or the input's end), else 1.
  int exit_code() const { return shut_down_ ? 0 : 1; }
  // The input ended: the editor is gone.
  void input_closed() { exited_ = true; }

  Workspace& workspace() { return workspace_; }

 private:
  void dispatch(const Json& message, Clock::time_point now);
  Json initialize(const Json& params);
  void notification(const std::string& method, const Json& params, Clock::time_point now);
  void respond(const Json& id, Json result);
  void respond_error(const Json& id, int code, const std::string& message);
  void publish_all_after(Clock::time_point when);

  std::function<void(const Json&)> send_;
  Workspace workspace_;
  std::map<std::string, Clock::time_point> due_;  // by URI: when its diagnostics are published
  bool initialized_ = false, shut_down_ = false, exited_ = false;
};

}  // namespace anygeo::lsp
