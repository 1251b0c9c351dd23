// The server's answers, a file each: what a request asks of the workspace, as the protocol's JSON.
// The library's analysis (anygeo::analyze) is the one source of names, places and diagnostics.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "lsp/workspace.hpp"

namespace anygeo::lsp {

// A request the server understands but cannot answer as asked (a rename to a keyword, say):
// its error response.
struct RequestError : std::runtime_error {
  RequestError(int code, const std::string& message) : std::runtime_error(message), code(code) {}
  int code;
};
inline constexpr int kInvalidParams = -32602;
inline constexpr int kRequestFailed = -32803;

// textDocument/publishDiagnostics's params for an open document.
Json published_diagnostics(Workspace& workspace, const std::string& uri);
// One of the library's diagnostics as the protocol's, placed in the file `path`: one from a file
// it imports goes on the import statement that brought that file in.
Json diagnostic_json(Workspace& workspace, const std::string& path, const DiagnosticRecord& record);

Json hover(Workspace& workspace, const Json& params);
Json definition(Workspace& workspace, const Json& params);
Json references(Workspace& workspace, const Json& params);
Json prepare_rename(Workspace& workspace, const Json& params);
Json rename(Workspace& workspace, const Json& params);
Json completion(Workspace& workspace, const Json& params);
Json document_symbols(Workspace& workspace, const Json& params);
Json code_actions(Workspace& workspace, const Json& params);
Json formatting(Workspace& workspace, const Json& params);

}  // namespace anygeo::lsp
