// What the routes answer with: JSON bodies, errors as {"error": …}, and each route's refusals turned
// into answers rather than dropped connections.
#pragma once

#include <httplib.h>

#include <string>

#include "api/documents.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

void json_answer(httplib::Response& res, const Json& body, int status = 200);
void error_answer(httplib::Response& res, int status, const std::string& message);

// A route's work, its refusals turned into answers: a Refusal's status (503 says when to come back), 400 past the face
// budget (the answer says the count), 500 for anything else, never a dropped connection.
template <typename Work>
void answering(httplib::Response& res, Work work) {
  try {
    work();
  } catch (const Refusal& r) {
    error_answer(res, r.status, r.what());
    if (r.status == 503) res.set_header("Retry-After", "1");  // busy: the slots free within seconds
  } catch (const FaceLimitError& e) {
    error_answer(res, 400, e.what());
  } catch (const std::exception& e) {
    error_answer(res, 500, e.what());
  }
}

// The query parameter NAME, or a Refusal (400) when the request has none.
std::string parameter(const httplib::Request& req, const char* name);

// A file as GET /api/file and GET /api/watch answer it.
Json file_json(const std::string& path, const VersionedText& file);

}  // namespace anygeo::studio
