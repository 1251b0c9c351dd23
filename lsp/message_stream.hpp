// JSON-RPC's base protocol, as the Language Server Protocol frames it over stdio: each message a
// header ("Content-Length: N", a blank line) and N bytes of JSON.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace anygeo::lsp {

using Json = nlohmann::json;

// A body larger than this is no message an editor sends (a rule file is at most 64 MiB, and it
// comes escaped in JSON): the stream is taken as broken rather than its memory exhausted.
inline constexpr std::size_t kMaxMessageBytes = std::size_t(256) << 20;

class MessageReader {
 public:
  explicit MessageReader(int fd) : fd_(fd) {}

  enum class Status { message, timeout, closed };
  // Waits up to `timeout_ms` (-1: for ever) for the next message's body. `closed` once the
  // input ends, or its framing is broken (then `error` says how).
  Status next(int timeout_ms, std::string& body);
  const std::string& error() const { return error_; }

 private:
  // A whole message in the buffer, taken out of it; nothing where more bytes are needed.
  std::optional<std::string> take();

  int fd_;
  std::string buffer_;
  std::string error_;
  bool broken_ = false;
};

// Writes one message whole (retrying short writes); false where the output is gone.
bool write_message(int fd, const Json& message);

}  // namespace anygeo::lsp
