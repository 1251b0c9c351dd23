#include "lsp/message_stream.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>

#include <poll.h>
#include <unistd.h>

namespace anygeo::lsp {
namespace {

constexpr std::string_view kLengthHeader = "content-length:";

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(text[i])) != prefix[i]) return false;
  return true;
}

}  // namespace

std::optional<std::string> MessageReader::take() {
  const std::size_t end = buffer_.find("\r\n\r\n");
  if (end == std::string::npos) {
    if (buffer_.size() > 64 * 1024) {
      error_ = "a message's header runs past 64 KiB";
      broken_ = true;
    }
    return std::nullopt;
  }
  std::optional<std::size_t> length;
  for (std::size_t line = 0; line < end;) {
    std::size_t next = buffer_.find("\r\n", line);
    if (next == std::string::npos || next > end) next = end;
    const std::string_view header(buffer_.data() + line, next - line);
    if (starts_with_ignoring_case(header, kLengthHeader)) {
      std::string_view digits = header.substr(kLengthHeader.size());
      while (!digits.empty() && digits.front() == ' ') digits.remove_prefix(1);
      std::size_t value = 0;
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (ec != std::errc() || ptr != digits.data() + digits.size() || value > kMaxMessageBytes) {
        error_ = "a message's Content-Length is no length: " + std::string(header);
        broken_ = true;
        return std::nullopt;
      }
      length = value;
    }
    line = next + 2;
  }
  if (!length) {
    error_ = "a message has no Content-Length header";
    broken_ = true;
    return std::nullopt;
  }
  const std::size_t body_start = end + 4;
  if (buffer_.size() < body_start + *length) return std::nullopt;
  std::string body = buffer_.substr(body_start, *length);
  buffer_.erase(0, body_start + *length);
  return body;
}

MessageReader::Status MessageReader::next(int timeout_ms, std::string& body) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms < 0 ? 0 : timeout_ms);
  for (;;) {
    if (std::optional<std::string> message = take()) {
      body = std::move(*message);
      return Status::message;
    }
    if (broken_) return Status::closed;
    int wait = -1;
    if (timeout_ms >= 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) return Status::timeout;
      wait = static_cast<int>(left);
    }
    pollfd input{fd_, POLLIN, 0};
    const int ready = ::poll(&input, 1, wait);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return Status::timeout;
    char chunk[65536];
    const ssize_t got = ::read(fd_, chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return Status::closed;
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
}

bool write_message(int fd, const Json& message) {
  const std::string body = message.dump(-1, ' ', false, Json::error_handler_t::replace);
  const std::string framed = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  for (std::size_t written = 0; written < framed.size();) {
    const ssize_t n = ::write(fd, framed.data() + written, framed.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace anygeo::lsp
