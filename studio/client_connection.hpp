// Whether the client of a request is still there while its run or export is made. One that closed
// its connection (a tab closed, a fetch aborted, a script killed) gives its slot back at once
// instead of when a run nobody will read ends.
//
// Debian's cpp-httplib (0.11) hands a handler no socket (later ones have
// Request::is_connection_closed), so the connection is found among this process's open files by
// its two ends, which the request does give and which no other connection shares.
#pragma once

#include <httplib.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace anygeo::studio {

// The status a request whose client is gone is answered with, which nobody reads: nginx's 499.
inline constexpr int kClientClosedRequest = 499;

class ClientConnection {
 public:
  // The request's connection; one that is not found (a test's in-process request) is never gone.
  static ClientConnection of(const httplib::Request& req);
  static ClientConnection none() { return ClientConnection(-1); }
  bool known() const { return socket_ >= 0; }
  // True once the client has closed or reset its end. Bytes it sent ahead (a next request on the
  // same connection) are not a close; a client that half-closes to say it is done sending is
  // taken as gone, which no browser does.
  bool gone() const;

 private:
  explicit ClientConnection(int socket) : socket_(socket) {}
  int socket_;
};

// While it lives, sets `cancel` as soon as the client is seen gone (looked at every 20 ms). A
// connection not known is not watched.
class DisconnectWatch {
 public:
  DisconnectWatch(ClientConnection client, std::atomic<bool>& cancel);
  ~DisconnectWatch();
  DisconnectWatch(const DisconnectWatch&) = delete;
  DisconnectWatch& operator=(const DisconnectWatch&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace anygeo::studio
