#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {

Route workspace_route(const Workspace& workspace, const ServerOptions& options) {
  return [&workspace, &options](const httplib::Request&, httplib::Response& res) {
    answering(res, [&] {
      Json files = Json::array();
      for (const WorkspaceFile& f : workspace.files()) files.push_back({{"path", f.path}, {"kind", f.kind}});
      const auto& opened = workspace.opened();
      json_answer(res, {{"root", workspace.root().filename().string()},
                        {"open", opened ? Json(*opened) : Json(nullptr)},
                        {"files", files},
                        {"face_budget", options.face_budget},
                        {"export_limit", options.export_limit},
                        {"words", language_words_document()}});
    });
  };
}

}  // namespace anygeo::studio
