#include "studio/client_connection.hpp"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace anygeo::studio {
namespace {

constexpr std::chrono::milliseconds kDisconnectPoll{20};

// A socket end's numeric address and port, as httplib writes a request's.
bool end_is(const sockaddr_storage& address, socklen_t length, const std::string& host, int port) {
  char name[NI_MAXHOST];
  char service[NI_MAXSERV];
  if (getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, name, sizeof name, service, sizeof service,
                  NI_NUMERICHOST | NI_NUMERICSERV) != 0)
    return false;
  return host == name && port == std::atoi(service);
}

bool is_connection(int fd, const httplib::Request& req) {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0 ||
      !end_is(address, length, req.remote_addr, req.remote_port))
    return false;
  length = sizeof address;
  return getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0 &&
         end_is(address, length, req.local_addr, req.local_port);
}

}  // namespace

ClientConnection ClientConnection::of(const httplib::Request& req) {
  if (req.remote_port < 0 || req.local_port < 0) return none();
  std::error_code error;
  // /dev/fd lists this process's open files on Linux and macOS alike.
  for (const auto& entry : std::filesystem::directory_iterator("/dev/fd", error)) {
    char* end = nullptr;
    const std::string name = entry.path().filename().string();
    const long fd = std::strtol(name.c_str(), &end, 10);
    if (*end == '\0' && is_connection(static_cast<int>(fd), req)) return ClientConnection(static_cast<int>(fd));
  }
  return none();
}

bool ClientConnection::gone() const {
  if (socket_ < 0) return false;
  pollfd watched{socket_, POLLIN, 0};
  if (poll(&watched, 1, 0) <= 0) return false;
  if (watched.revents & (POLLERR | POLLHUP | POLLNVAL)) return true;
  char byte;
  const ssize_t peeked = recv(socket_, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
  return peeked == 0 || (peeked < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR);
}

DisconnectWatch::DisconnectWatch(ClientConnection client, std::atomic<bool>& cancel) {
  if (!client.known()) return;
  thread_ = std::thread([this, client, &cancel] {
    std::unique_lock lock(mutex_);
    while (!done_.wait_for(lock, kDisconnectPoll, [this] { return finished_; }))
      if (client.gone()) {
        cancel.store(true);
        return;
      }
  });
}

DisconnectWatch::~DisconnectWatch() {
  {
    std::lock_guard lock(mutex_);
    finished_ = true;
  }
  done_.notify_one();
  if (thread_.joinable()) thread_.join();
}

}  // namespace anygeo::studio
