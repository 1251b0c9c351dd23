#include "studio/routes/answers.hpp"

#include <fmt/format.h>

namespace anygeo::studio {

void json_answer(httplib::Response& res, const Json& body, int status) {
  res.status = status;
  res.set_content(json_text(body), "application/json");
}

void error_answer(httplib::Response& res, int status, const std::string& message) {
  json_answer(res, {{"error", message}}, status);
}

std::string parameter(const httplib::Request& req, const char* name) {
  if (!req.has_param(name)) throw Refusal(400, fmt::format("the request has no '{}'", name));
  return req.get_param_value(name);
}

Json file_json(const std::string& path, const VersionedText& file) {
  return {{"path", path}, {"text", file.text}, {"version", file.version}};
}

}  // namespace anygeo::studio
