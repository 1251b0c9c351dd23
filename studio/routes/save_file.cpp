#include <fmt/format.h>

#include <optional>

#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {

Route save_file_route(Workspace& workspace, FileChanges& changes) {
  return [&workspace, &changes](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      std::string text;
      std::optional<std::string> version;
      try {
        const Json body = Json::parse(req.body);
        text = body.at("text").get<std::string>();
        if (body.contains("version") && !body.at("version").is_null()) version = body.at("version").get<std::string>();
      } catch (const Json::exception& e) {
        throw Refusal(400, fmt::format("expected {{\"text\", \"version\"}}: {}", e.what()));
      }
      json_answer(res, {{"version", workspace.save(path, text, version)}});
      changes.notify();
    });
  };
}

}  // namespace anygeo::studio
