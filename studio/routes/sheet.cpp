#include <fmt/format.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "studio/exports.hpp"
#include "studio/routes/answers.hpp"
#include "studio/routes/routes.hpp"

namespace anygeo::studio {
namespace {

// Each rule file's last sheet: drawn again only once the file's version changes.
struct Sheets {
  std::mutex mutex;
  std::map<std::string, std::pair<std::string, std::string>> by_path;  // version, PNG
};

}  // namespace

Route sheet_route(const Workspace& workspace, LiveRuns& runs, std::uint64_t face_budget) {
  auto sheets = std::make_shared<Sheets>();
  return [&workspace, &runs, face_budget, sheets](const httplib::Request& req, httplib::Response& res) {
    answering(res, [&] {
      const std::string path = parameter(req, "path");
      if (is_facade_file(path)) throw Refusal(400, fmt::format("{}: contact sheets are of rule files", path));
      const std::string version = workspace.version(path);
      {
        std::lock_guard lock(sheets->mutex);
        const auto it = sheets->by_path.find(path);
        if (it != sheets->by_path.end() && it->second.first == version) {
          res.set_content(it->second.second, "image/png");
          return;
        }
      }
      // Five small generations, made in a blink: not cancelled once begun.
      std::string png = runs.in_slot(ClientConnection::of(req), [&](const std::atomic<bool>&) {
        return contact_sheet(path, workspace, 0, 4, face_budget);
      });
      res.set_content(png, "image/png");
      std::lock_guard lock(sheets->mutex);
      sheets->by_path[path] = {version, std::move(png)};
    });
  };
}

}  // namespace anygeo::studio
