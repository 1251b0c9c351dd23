#include <chrono>

#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {
namespace {

// Then 204, and the page watches again.
constexpr auto kWatchTimeout = std::chrono::seconds(20);

}  // namespace

Route watch_route(const Workspace& workspace, FileChanges& changes) {
  return [&workspace, &changes](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      const std::string seen = req.has_param("version") ? req.get_param_value("version") : std::string();
      workspace.resolve(path, Access::rules);
      if (changes.wait(kWatchTimeout, [&] { return workspace.version(path) != seen; }))
        json_answer(res, file_json(path, workspace.read(path)));
      else
        res.status = 204;
    });
  };
}

}  // namespace anygeo::studio
