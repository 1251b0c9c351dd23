#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {

Route read_file_route(const Workspace& workspace) {
  return [&workspace](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      json_answer(res, file_json(path, workspace.read(path)));
    });
  };
}

}  // namespace anygeo::studio
