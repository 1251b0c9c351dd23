#include "studio/request_guard.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace anygeo::studio {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

}  // namespace

std::string authority(const std::string& host, int port) {
  return host.find(':') != std::string::npos ? fmt::format("[{}]:{}", host, port) : fmt::format("{}:{}", host, port);
}

RequestGuard::RequestGuard(std::string host, int port) {
  hosts_ = {authority("127.0.0.1", port), authority("localhost", port), authority(lower(host), port)};
}

std::optional<std::string> RequestGuard::refusal(const std::string& method, const std::string& host_header,
                                                 const std::optional<std::string>& origin) const {
  if (std::find(hosts_.begin(), hosts_.end(), lower(host_header)) == hosts_.end())
    return fmt::format("Host '{}' is not the studio's address", host_header);
  if (origin && (method == "PUT" || method == "POST")) {
    const std::string o = lower(*origin);
    const bool own =
        std::any_of(hosts_.begin(), hosts_.end(), [&](const std::string& h) { return o == "http://" + h; });
    if (!own) return fmt::format("Origin '{}' is not the studio's own", *origin);
  }
  return std::nullopt;
}

}  // namespace anygeo::studio
