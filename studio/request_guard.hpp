// What every request must pass before a route sees it: a Host that is the studio's own (a page of
// another site whose DNS name rebinds to 127.0.0.1 arrives with its own name), an Origin that is the
// studio's own on requests that change or run something, and a body of at most kMaxBodyBytes.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace anygeo::studio {

inline constexpr std::size_t kMaxBodyBytes = std::size_t(4) << 20;

// "127.0.0.1:8421", "[::1]:8421": an address and port as a Host header and a URL write them.
std::string authority(const std::string& host, int port);

class RequestGuard {
 public:
  // The address the server listens on (as --host gives it) and its port.
  RequestGuard(std::string host, int port);
  // Nothing when the request may go on; else the reason for a 403.
  std::optional<std::string> refusal(const std::string& method, const std::string& host_header,
                                     const std::optional<std::string>& origin) const;

 private:
  std::vector<std::string> hosts_;  // "127.0.0.1:N", "localhost:N", the --host address's
};

}  // namespace anygeo::studio
