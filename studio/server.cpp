#include "studio/server.hpp"

#include <fmt/format.h>
#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <chrono>
#include <fstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "studio/exports.hpp"
#include "studio/page_assets.hpp"

namespace anygeo::studio {
namespace {

using Clock = std::chrono::steady_clock;

// Long polls each hold a thread: room for many tabs' watches beside the runs.
constexpr std::size_t kServerThreads = 32;
constexpr auto kWatchTimeout = std::chrono::seconds(20);
constexpr auto kWatchInterval = std::chrono::milliseconds(100);
constexpr std::size_t kProvidedBytes = std::size_t(4) << 20;  // handed to the socket at a time

void json_answer(httplib::Response& res, const nlohmann::json& body, int status = 200) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

void error_answer(httplib::Response& res, int status, const std::string& message) {
  json_answer(res, {{"error", message}}, status);
}

// A route's work, its refusals turned into answers: a Refusal's status, 400 past the face budget
// (the answer says the count), 500 for anything else, never a dropped connection.
template <typename Work>
void answering(httplib::Response& res, Work work) {
  try {
    work();
  } catch (const Refusal& r) {
    error_answer(res, r.status, r.what());
  } catch (const FaceLimitError& e) {
    error_answer(res, 400, e.what());
  } catch (const std::exception& e) {
    error_answer(res, 500, e.what());
  }
}

std::string parameter(const httplib::Request& req, const char* name) {
  if (!req.has_param(name)) throw Refusal(400, fmt::format("the request has no '{}'", name));
  return req.get_param_value(name);
}

nlohmann::json file_json(const std::string& path, const VersionedText& file) {
  return {{"path", path}, {"text", file.text}, {"version", file.version}};
}

}  // namespace

StudioServer::StudioServer(const std::filesystem::path& path, ServerOptions options)
    : options_(std::move(options)),
      workspace_(path),
      runs_(workspace_, options_.face_budget),
      http_(std::make_unique<httplib::Server>()) {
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
      throw std::runtime_error(fmt::format("cannot listen on {}: the port is in use (or the address is not this "
                                           "machine's); give another with --port, or --port 0 for any free one",
                                           authority(options_.host, options_.port)));
    port_ = options_.port;
  }
  guard_.emplace(options_.host, port_);
  return port_;
}

bool StudioServer::listen() { return http_->listen_after_bind(); }

void StudioServer::stop() {
  stopping_ = true;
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
                 res.status == 413 ? fmt::format("the request's body is over the studio's limit of {} MB", kMaxBodyBytes >> 20)
                                   : fmt::format("HTTP {}", res.status));
    return httplib::Server::HandlerResponse::Handled;
  }));

  http_->Get("/api/workspace", [this](const httplib::Request&, httplib::Response& res) {
    answering(res, [&] {
      nlohmann::json files = nlohmann::json::array();
      for (const WorkspaceFile& f : workspace_.files()) files.push_back({{"path", f.path}, {"kind", f.kind}});
      const auto& opened = workspace_.opened();
      json_answer(res, {{"root", workspace_.root().filename().string()},
                        {"open", opened ? nlohmann::json(*opened) : nlohmann::json(nullptr)},
                        {"files", files},
                        {"face_budget", options_.face_budget}, {"export_limit", options_.export_limit}});
    });
  });

  http_->Get("/api/file", [this](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      json_answer(res, file_json(path, workspace_.read(path)));
    });
  });

  http_->Put("/api/file", [this](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      std::string text;
      std::optional<std::string> version;
      try {
        const nlohmann::json body = nlohmann::json::parse(req.body);
        text = body.at("text").get<std::string>();
        if (body.contains("version") && !body.at("version").is_null()) version = body.at("version").get<std::string>();
      } catch (const nlohmann::json::exception& e) {
        throw Refusal(400, fmt::format("expected {{\"text\", \"version\"}}: {}", e.what()));
      }
      json_answer(res, {{"version", workspace_.save(path, text, version)}});
    });
  });

  http_->Get("/api/watch", [this](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      const std::string seen = req.has_param("version") ? req.get_param_value("version") : std::string();
      workspace_.resolve(path, Access::rules);
      const auto until = Clock::now() + kWatchTimeout;
      while (!stopping_ && Clock::now() < until) {
        if (workspace_.version(path) != seen) {
          json_answer(res, file_json(path, workspace_.read(path)));
          return;
        }
        std::this_thread::sleep_for(kWatchInterval);
      }
      res.status = 204;
    });
  });

  http_->Post("/api/run", [this](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const RunRequest request = parse_run_request(req.body, workspace_);
      auto mesh = std::make_shared<const EncodedMesh>(runs_.run(request));
      res.set_content_provider(mesh->size, "application/x-anygeo-mesh",
                               [mesh](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                                 bool written = true;
                                 mesh->write(offset, std::min(length, kProvidedBytes), [&](const char* data, std::size_t n) {
                                   written = written && sink.write(data, n);
                                 });
                                 return written;
                               });
    });
  });

  http_->Post("/api/export", [this](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const RunRequest request = parse_run_request(req.body, workspace_);
      const ExportedFile file = runs_.in_slot([&] { return export_file(request, workspace_, options_.export_limit); });
      res.set_header("Content-Disposition", fmt::format("attachment; filename=\"{}\"", file.filename));
      res.set_header("X-Anygeo-Command", file.command);
      // Sent from its file as the client reads (an export may be a gigabyte), which lives until then.
      struct Sending {
        std::shared_ptr<const ScratchFile> file;
        std::ifstream in;
        std::vector<char> buffer = std::vector<char>(std::size_t(1) << 20);
      };
      auto sending = std::make_shared<Sending>(Sending{file.file, std::ifstream(file.file->path(), std::ios::binary)});
      res.set_content_provider(file.file->size(), file.content_type,
                               [sending](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                                 std::vector<char>& buffer = sending->buffer;
                                 sending->in.seekg(static_cast<std::streamoff>(offset));
                                 sending->in.read(buffer.data(), static_cast<std::streamsize>(std::min(length, buffer.size())));
                                 const auto got = static_cast<std::size_t>(sending->in.gcount());
                                 return got > 0 && sink.write(buffer.data(), got);
                               });
    });
  });

  http_->Get("/api/sheet", [this](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      if (is_facade_file(path)) throw Refusal(400, fmt::format("{}: contact sheets are of rule files", path));
      const std::string version = workspace_.version(path);
      {
        std::lock_guard lock(sheets_mutex_);
        const auto it = sheets_.find(path);
        if (it != sheets_.end() && it->second.first == version) {
          res.set_content(it->second.second, "image/png");
          return;
        }
      }
      std::string png = runs_.in_slot([&] { return contact_sheet(path, workspace_, 0, 4, options_.face_budget); });
      res.set_content(png, "image/png");
      std::lock_guard lock(sheets_mutex_);
      sheets_[path] = {version, std::move(png)};
    });
  });

  http_->Get(".*", [](const httplib::Request& req, httplib::Response& res) {
    const PageAsset* asset = page_asset(req.path);
    if (!asset) return error_answer(res, 404, fmt::format("{}: no such page", req.path));
    res.set_content(asset->bytes.data(), asset->bytes.size(), content_type_of(asset->name));
  });
}

}  // namespace anygeo::studio
