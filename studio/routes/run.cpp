#include <algorithm>
#include <memory>

#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {
namespace {

constexpr std::size_t kProvidedBytes = std::size_t(4) << 20;  // handed to the socket at a time

}  // namespace

Route run_route(const Workspace& workspace, LiveRuns& runs) {
  return [&workspace, &runs](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const RunRequest request = parse_run_request(req.body, workspace);
      auto mesh = std::make_shared<const EncodedMesh>(runs.run(request, ClientConnection::of(req)));
      res.set_content_provider(mesh->size, "application/x-anygeo-mesh",
                               [mesh](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                                 bool written = true;
                                 mesh->write(offset, std::min(length, kProvidedBytes),
                                             [&](const char* data, std::size_t n) {
                                               written = written && sink.write(data, n);
                                             });
                                 return written;
                               });
    });
  };
}

}  // namespace anygeo::studio
