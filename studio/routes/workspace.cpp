#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {

Route workspace_route(const Workspace& workspace, const ServerOptions& options) {
  return [&workspace, &options](const httplib::Request&, httplib::Response& res) {
    answering(res, [&] {
      nlohmann::json files = nlohmann::json::array();
      for (const WorkspaceFile& f : workspace.files()) files.push_back({{"path", f.path}, {"kind", f.kind}});
      const auto& opened = workspace.opened();
      json_answer(res, {{"root", workspace.root().filename().string()},
                        {"open", opened ? nlohmann::json(*opened) : nlohmann::json(nullptr)},
                        {"files", files},
                        {"face_budget", options.face_budget}, {"export_limit", options.export_limit}});
    });
  };
}

}  // namespace anygeo::studio
