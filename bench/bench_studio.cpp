// The studio's answer to the page against the command line: Subdivision 43 at generation 7
// compiled, run and encoded into the page's mesh format (LiveRuns::run, in-process; and the same
// request over HTTP on loopback), against `anygeo-run -g 7 --stats` started as a process, in the
// same repetition. Medians of the times and of the per-repetition ratios (studio / anygeo-run)
// are printed; the page's target is an answer under 100 ms.
//
//   build/bench/bench_studio [repetitions] [generation]
#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/measure.hpp"
#include "studio/live_run.hpp"
#include "studio/server.hpp"

extern char** environ;

using namespace anygeo;
using bench::median;
using bench::seconds_since;

namespace {

// anygeo-run as a shell would start it, its output discarded, waited for.
double time_cli(const std::string& rules, int generation) {
  const std::string g = std::to_string(generation);
  const char* argv[] = {ANYGEO_RUN, rules.c_str(), "-g", g.c_str(), "--stats", nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, ANYGEO_RUN, &actions, nullptr, const_cast<char**>(argv), environ) != 0)
    throw std::runtime_error("cannot start " + std::string(ANYGEO_RUN));
  int status = 0;
  waitpid(pid, &status, 0);
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("anygeo-run failed");
  return seconds_since(start);
}

// One POST over loopback as a browser makes it, read into a buffer kept between requests in large
// reads (httplib's client reads 4 kB at a time, which would time the client, not the server).
// Returns the body's first bytes' offset in `buffer`.
std::size_t post(int port, const std::string& path, const std::string& body, std::vector<char>& buffer,
                 std::size_t& received) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0)
    throw std::runtime_error("cannot connect to the studio");
  const std::string request = fmt::format(
      "POST {} HTTP/1.1\r\nHost: 127.0.0.1:{}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n"
      "Connection: close\r\n\r\n{}",
      path, port, body.size(), body);
  if (::send(fd, request.data(), request.size(), 0) != static_cast<ssize_t>(request.size()))
    throw std::runtime_error("cannot send the request");
  received = 0;
  for (;;) {
    if (received == buffer.size()) buffer.resize(buffer.size() * 2);
    const ssize_t n = ::recv(fd, buffer.data() + received, buffer.size() - received, 0);
    if (n <= 0) break;
    received += static_cast<std::size_t>(n);
  }
  ::close(fd);
  const std::string_view answer(buffer.data(), received);
  const std::size_t body_at = answer.find("\r\n\r\n");
  if (!answer.starts_with("HTTP/1.1 200") || body_at == std::string_view::npos ||
      answer.substr(body_at + 4, 4) != "AGEO")
    throw std::runtime_error("the HTTP run failed: " + std::string(answer.substr(0, 200)));
  return body_at + 4;
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 11;
  const int generation = argc > 2 ? std::atoi(argv[2]) : 7;
  const std::string folder = std::string(ANYGEO_SOURCE_DIR) + "/rules";
  const std::string path = "q12_t9_p2_o10.rules";

  studio::Workspace workspace(folder);
  studio::LiveRuns runs(workspace, 2'000'000, studio::kWaitingLimit);
  studio::RunRequest request;
  request.path = path;
  request.text = workspace.read(path).text;
  request.generation = generation;
  request.channel = "bench";

  studio::StudioServer server(folder, studio::ServerOptions{});
  const int port = server.bind();
  std::thread serving([&] { server.listen(); });
  std::vector<char> buffer(std::size_t(64) << 20);
  const std::string body =
      nlohmann::json({{"path", path}, {"text", request.text}, {"generation", generation}, {"channel", "bench"}}).dump();

  std::vector<double> live, http, cli, live_ratio, http_ratio;
  std::size_t bytes = 0;
  std::uint64_t faces = 0;
  runs.run(request);  // the first run touches the buffers that the next ones reuse, as a page's redraws do
  for (int r = 0; r < repetitions; ++r) {
    auto start = std::chrono::steady_clock::now();
    const studio::EncodedMesh answer = runs.run(request);
    live.push_back(seconds_since(start));
    bytes = answer.size;

    start = std::chrono::steady_clock::now();
    std::size_t received = 0;
    const std::size_t at = post(port, "/api/run", body, buffer, received);
    http.push_back(seconds_since(start));
    std::uint32_t header_bytes = 0;
    std::memcpy(&header_bytes, buffer.data() + at + 8, 4);
    faces = nlohmann::json::parse(std::string_view(buffer.data() + at + 16, header_bytes)).at("faces");

    cli.push_back(time_cli(folder + "/" + path, generation));
    live_ratio.push_back(live.back() / cli.back());
    http_ratio.push_back(http.back() / cli.back());
  }
  server.stop();
  serving.join();
  fmt::print("Subdivision 43, generation {}: {} faces, {:.1f} MB of mesh; {} repetitions, medians\n", generation, faces,
             bytes / 1e6, repetitions);
  fmt::print("{:>34} {:>9} {:>14}\n", "", "ms", "/ anygeo-run");
  fmt::print("{:>34} {:>9.1f} {:>14.2f}\n", "studio, in-process (LiveRuns::run)", median(live) * 1e3,
             median(live_ratio));
  fmt::print("{:>34} {:>9.1f} {:>14.2f}\n", "studio, over HTTP on loopback", median(http) * 1e3, median(http_ratio));
  fmt::print("{:>34} {:>9.1f} {:>14}\n", fmt::format("anygeo-run -g {} --stats (process)", generation),
             median(cli) * 1e3, "1");
}
