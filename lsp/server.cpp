#include "lsp/server.hpp"

#include <exception>

#include "lsp/features.hpp"

namespace anygeo::lsp {
namespace {

// JSON-RPC's and the protocol's error codes.
constexpr int kParseError = -32700;
constexpr int kInvalidRequest = -32600;
constexpr int kMethodNotFound = -32601;
constexpr int kInternalError = -32603;
constexpr int kServerNotInitialized = -32002;

using Feature = Json (*)(Workspace&, const Json&);
const std::map<std::string, Feature>& features() {
  static const std::map<std::string, Feature> table = {
      {"textDocument/hover", &hover},
      {"textDocument/definition", &definition},
      {"textDocument/references", &references},
      {"textDocument/prepareRename", &prepare_rename},
      {"textDocument/rename", &rename},
      {"textDocument/completion", &completion},
      {"textDocument/documentSymbol", &document_symbols},
      {"textDocument/codeAction", &code_actions},
      {"textDocument/formatting", &formatting},
  };
  return table;
}

void read_defines(Workspace& workspace, const Json& settings) {
  const Json* defines = settings.is_object() && settings.contains("defines") ? &settings["defines"] : nullptr;
  if (!defines) return;
  workspace.defines.clear();
  if (defines->is_object())
    for (const auto& [name, value] : defines->items())
      if (value.is_number()) workspace.defines[name] = value.get<float>();
}

}  // namespace

void Server::receive(const std::string& body, Clock::time_point now) {
  Json message;
  try {
    message = Json::parse(body);
  } catch (const Json::exception& e) {
    return respond_error(nullptr, kParseError, std::string("the message is no JSON: ") + e.what());
  }
  if (!message.is_object()) return respond_error(nullptr, kInvalidRequest, "a message is a JSON object");
  dispatch(message, now);
}

void Server::dispatch(const Json& message, Clock::time_point now) {
  const std::string method = message.value("method", std::string());
  const Json params = message.value("params", Json::object());
  const bool request = message.contains("id");
  if (method.empty()) return;  // a response to a request of ours: we send none
  if (!request) return notification(method, params, now);
  const Json& id = message["id"];
  try {
    if (method == "initialize") return respond(id, initialize(params));
    if (!initialized_) return respond_error(id, kServerNotInitialized, "initialize comes first");
    if (shut_down_) return respond_error(id, kInvalidRequest, "the server is shut down; exit is all that is left");
    if (method == "shutdown") {
      shut_down_ = true;
      return respond(id, nullptr);
    }
    const auto feature = features().find(method);
    if (feature == features().end()) return respond_error(id, kMethodNotFound, "anygeo-lsp does not answer " + method);
    respond(id, feature->second(workspace_, params));
  } catch (const RequestError& e) {
    respond_error(id, e.code, e.what());
  } catch (const std::exception& e) {
    // A malformed request (a missing field, say): its answer, not the server's end.
    respond_error(id, kInternalError, std::string(method) + ": " + e.what());
  }
}

Json Server::initialize(const Json& params) {
  initialized_ = true;
  const Json encodings = params.value("/capabilities/general/positionEncodings"_json_pointer, Json::array());
  for (const Json& e : encodings)
    if (e == "utf-8") workspace_.encoding = PositionEncoding::utf8;
  if (params.contains("workspaceFolders") && params["workspaceFolders"].is_array()) {
    for (const Json& folder : params["workspaceFolders"])
      if (const std::string path = path_of_uri(folder.value("uri", "")); !path.empty())
        workspace_.folders.push_back(path);
  } else if (params.contains("rootUri") && params["rootUri"].is_string()) {
    if (const std::string path = path_of_uri(params["rootUri"].get<std::string>()); !path.empty())
      workspace_.folders.push_back(path);
  }
  read_defines(workspace_, params.value("initializationOptions", Json::object()));
  return {{"capabilities",
           {{"positionEncoding", workspace_.encoding == PositionEncoding::utf8 ? "utf-8" : "utf-16"},
            {"textDocumentSync", {{"openClose", true}, {"change", 2}, {"save", {{"includeText", false}}}}},
            {"hoverProvider", true},
            {"definitionProvider", true},
            {"referencesProvider", true},
            {"renameProvider", {{"prepareProvider", true}}},
            {"completionProvider", {{"triggerCharacters", {">", "(", " "}}}},
            {"documentSymbolProvider", true},
            {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
            {"documentFormattingProvider", true}}},
          {"serverInfo", {{"name", "anygeo-lsp"}, {"version", "0.1.0"}}}};
}

void Server::notification(const std::string& method, const Json& params, Clock::time_point now) {
  if (method == "exit") {
    exited_ = true;
    return;
  }
  if (!initialized_ || shut_down_) return;
  try {
    if (method == "textDocument/didOpen") {
      const Json& d = params.at("textDocument");
      const std::string uri = d.at("uri").get<std::string>();
      workspace_.open(uri, d.value("text", std::string()), d.value("version", 0L));
      // The files that import this one read its buffer now; it is answered at once.
      publish_all_after(now + kQuietTime);
      due_[uri] = now;
    } else if (method == "textDocument/didChange") {
      const std::string uri = params.at("textDocument").at("uri").get<std::string>();
      workspace_.change(uri, params.at("contentChanges"), params["textDocument"].value("version", 0L));
      // The files that import this one change with it.
      publish_all_after(now + kQuietTime);
    } else if (method == "textDocument/didClose") {
      const std::string uri = params.at("textDocument").at("uri").get<std::string>();
      workspace_.close(uri);
      due_.erase(uri);
      send_({{"jsonrpc", "2.0"},
             {"method", "textDocument/publishDiagnostics"},
             {"params", {{"uri", uri}, {"diagnostics", Json::array()}}}});
      publish_all_after(now + kQuietTime);
    } else if (method == "textDocument/didSave" || method == "workspace/didChangeWatchedFiles") {
      workspace_.files_changed();
      publish_all_after(now + kQuietTime);
    } else if (method == "workspace/didChangeConfiguration") {
      read_defines(workspace_, params.value("/settings/anygeo"_json_pointer, Json::object()));
      workspace_.files_changed();
      publish_all_after(now);
    }
  } catch (const std::exception& e) {
    send_({{"jsonrpc", "2.0"},
           {"method", "window/logMessage"},
           {"params", {{"type", 1}, {"message", method + ": " + e.what()}}}});
  }
}

void Server::publish_all_after(Clock::time_point when) {
  for (const std::string& uri : workspace_.open_uris()) due_[uri] = when;
}

void Server::publish_due(Clock::time_point now) {
  for (auto it = due_.begin(); it != due_.end();) {
    if (it->second > now || !workspace_.document(it->first)) {
      it = workspace_.document(it->first) ? std::next(it) : due_.erase(it);
      continue;
    }
    const std::string uri = it->first;
    it = due_.erase(it);
    try {
      send_({{"jsonrpc", "2.0"},
             {"method", "textDocument/publishDiagnostics"},
             {"params", published_diagnostics(workspace_, uri)}});
    } catch (const std::exception& e) {
      send_({{"jsonrpc", "2.0"},
             {"method", "window/logMessage"},
             {"params", {{"type", 1}, {"message", "diagnostics of " + uri + ": " + e.what()}}}});
    }
  }
}

std::optional<Server::Clock::time_point> Server::next_due() const {
  std::optional<Clock::time_point> out;
  for (const auto& [uri, when] : due_)
    if (!out || when < *out) out = when;
  return out;
}

void Server::respond(const Json& id, Json result) {
  send_({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
}

void Server::respond_error(const Json& id, int code, const std::string& message) {
  send_({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

}  // namespace anygeo::lsp
