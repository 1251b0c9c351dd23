#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <memory>
#include <vector>

#include "studio/exports.hpp"
#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {

Route export_route(const Workspace& workspace, LiveRuns& runs, std::uint64_t export_limit) {
  return [&workspace, &runs, export_limit](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const RunRequest request = parse_run_request(req.body, workspace);
      const ExportedFile file = runs.in_slot(ClientConnection::of(req), [&](const std::atomic<bool>& cancel) {
        return export_file(request, workspace, export_limit, cancel);
      });
      res.set_header("Content-Disposition", fmt::format("attachment; filename=\"{}\"", file.filename));
      res.set_header("X-Anygeo-Command", file.command);
      // Sent from its file as the client reads (an export may be a gigabyte), which lives until then.
      struct Sending {
        std::shared_ptr<const ScratchFile> file;
        std::ifstream in;
        std::vector<char> buffer = std::vector<char>(std::size_t(1) << 20);
      };
      auto sending = std::make_shared<Sending>(Sending{file.file, std::ifstream(file.file->path(), std::ios::binary)});
      res.set_content_provider(file.file->size(), file.content_type,
                               [sending](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                                 std::vector<char>& buffer = sending->buffer;
                                 sending->in.seekg(static_cast<std::streamoff>(offset));
                                 sending->in.read(buffer.data(),
                                                  static_cast<std::streamsize>(std::min(length, buffer.size())));
                                 const auto got = static_cast<std::size_t>(sending->in.gcount());
                                 return got > 0 && sink.write(buffer.data(), got);
                               });
    });
  };
}

}  // namespace anygeo::studio
