// anygeo-lsp: the language server for rule files, over stdin and stdout (docs/editors.md).
#include <csignal>
#include <cstdio>
#include <cstring>

#include "lsp/message_stream.hpp"
#include "lsp/server.hpp"

int main(int argc, char** argv) {
  using namespace anygeo::lsp;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--stdio") == 0) continue;  // what clients pass; stdio is all it speaks
    if (std::strcmp(argv[i], "--version") == 0) {
      std::puts("anygeo-lsp 0.1.0");
      return 0;
    }
    std::fprintf(stderr,
                 "usage: anygeo-lsp [--stdio]\n"
                 "The Language Server Protocol (3.17) for anygeo's .rules files, over stdin and stdout;\n"
                 "an editor starts it (docs/editors.md).\n");
    return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
  }
  // An editor that goes away closes the pipe: the write fails, and the server ends, not the signal.
  std::signal(SIGPIPE, SIG_IGN);
  bool output_gone = false;
  Server server([&](const Json& message) { output_gone |= !write_message(1, message); });
  MessageReader reader(0);
  std::string body;
  while (!server.exited() && !output_gone) {
    int timeout = -1;
    if (const auto due = server.next_due()) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*due - Server::Clock::now()).count();
      timeout = left < 0 ? 0 : static_cast<int>(left);
    }
    const MessageReader::Status status = reader.next(timeout, body);
    if (status == MessageReader::Status::closed) {
      if (!reader.error().empty()) std::fprintf(stderr, "anygeo-lsp: %s\n", reader.error().c_str());
      server.input_closed();
      break;
    }
    if (status == MessageReader::Status::message) server.receive(body, Server::Clock::now());
    server.publish_due(Server::Clock::now());
  }
  return server.exit_code();
}
