#include "studio/server.hpp"

#include <fmt/format.h>
#include <httplib.h>

#include "studio/exports.hpp"
#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {
namespace {

// Long polls each hold a thread: room for many tabs' watches beside the runs.
constexpr std::size_t kServerThreads = 32;

}  // namespace

StudioServer::StudioServer(const std::filesystem::path& path, ServerOptions options)
    : options_(std::move(options)),
      workspace_(path),
      runs_(workspace_, options_.face_budget, options_.waiting_limit),
      http_(std::make_unique<httplib::Server>()) {
  remove_stale_scratch_folders();
  http_->new_task_queue = [] { return new httplib::ThreadPool(kServerThreads); };
  http_->set_payload_max_length(kMaxBodyBytes);  // httplib answers 413 past it, before reading it
  // Not httplib's default SO_REUSEPORT, which lets a second studio share the port with the first
  // (the kernel then splits their requests): reusing the address only restarts at once.
  http_->set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  route();
}

StudioServer::~StudioServer() { stop(); }

int StudioServer::bind() {
  if (options_.port == 0) {
    port_ = http_->bind_to_any_port(options_.host);
    if (port_ < 0) throw std::runtime_error(fmt::format("cannot listen on {}: no free port there", options_.host));
  } else {
    if (!http_->bind_to_port(options_.host, options_.port))
      throw std::runtime_error(
          fmt::format("cannot listen on {}: the port is in use (or the address is not this "
                      "machine's); give another with --port, or --port 0 for any free one",
                      authority(options_.host, options_.port)));
    port_ = options_.port;
  }
  guard_.emplace(options_.host, port_);
  return port_;
}

bool StudioServer::listen() { return http_->listen_after_bind(); }

void StudioServer::stop() {
  changes_.stop();
  runs_.cancel_all();
  http_->stop();
}

std::string StudioServer::url() const { return fmt::format("http://{}/", authority(options_.host, port_)); }

void StudioServer::route() {
  http_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const std::optional<std::string> origin =
        req.has_header("Origin") ? std::optional(req.get_header_value("Origin")) : std::nullopt;
    const std::optional<std::string> refused = guard_->refusal(req.method, req.get_header_value("Host"), origin);
    if (!refused) return httplib::Server::HandlerResponse::Unhandled;
    error_answer(res, 403, *refused);
    return httplib::Server::HandlerResponse::Handled;
  });

  // What httplib answers itself (a body past the limit, a request it cannot parse) as the routes do.
  http_->set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    error_answer(res, res.status,
                 res.status == 413
                     ? fmt::format("the request's body is over the studio's limit of {} MB", kMaxBodyBytes >> 20)
                     : fmt::format("HTTP {}", res.status));
    return httplib::Server::HandlerResponse::Handled;
  }));

  http_->Get("/api/workspace", workspace_route(workspace_, options_));
  http_->Get("/api/file", read_file_route(workspace_));
  http_->Put("/api/file", save_file_route(workspace_, changes_));
  http_->Get("/api/watch", watch_route(workspace_, changes_));
  http_->Post("/api/run", run_route(workspace_, runs_));
  http_->Post("/api/export", export_route(workspace_, runs_, options_.export_limit));
  http_->Get("/api/sheet", sheet_route(workspace_, runs_, options_.face_budget));
  http_->Get(".*", page_route());
}

}  // namespace anygeo::studio
