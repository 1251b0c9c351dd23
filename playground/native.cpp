// The playground worker's native half: the studio's answers (studio/live_answer, export_writer,
// workspace) made in WebAssembly, over a workspace in Emscripten's in-memory file system that
// worker.js fills with the bundled catalog and the user's own files. The page then reads the very
// bytes the studio's server sends (docs/studio.md, "The mesh format").
//
// As in the npm package (js/native.cpp), no C++ exception crosses into JavaScript: every call
// answers a JSON document, or bytes, and {"error", "status"} where it failed, as the server would.
#include <emscripten/bind.h>
#include <emscripten/val.h>
#include <sys/stat.h>

#include <atomic>
#include <filesystem>
#include <memory>

#include "api/documents.hpp"
#include "studio/export_writer.hpp"
#include "studio/live_answer.hpp"
#include "studio/run_request.hpp"
#include "studio/workspace.hpp"

namespace anygeo::playground {
namespace {

using emscripten::val;
using studio::Refusal;

// A page's thread has no server's cores to spare: the budget of what one run may draw is the
// studio's default, and so is the export limit.
constexpr std::uint64_t kFaceBudget = 2'000'000;
constexpr std::uint64_t kExportLimit = 10'000'000;

std::string error_text(int status, const std::string& message) {
  return json_text(Json{{"error", message}, {"status", status}});
}

template <typename Answer>
std::string answered(Answer&& answer) {
  try {
    return json_text(answer());
  } catch (const Refusal& r) {
    return error_text(r.status, r.what());
  } catch (const FaceLimitError& e) {
    return error_text(400, e.what());
  } catch (const std::exception& e) {
    return error_text(500, e.what());
  }
}

}  // namespace

// The workspace and the answers about it, one request at a time (a worker runs one at once).
class Studio {
 public:
  explicit Studio(const std::string& root) : workspace_(root) {}

  std::string workspace() const {
    return answered([&] {
      Json files = Json::array();
      for (const studio::WorkspaceFile& f : workspace_.files()) files.push_back({{"path", f.path}, {"kind", f.kind}});
      return Json{{"root", "playground"},         {"open", nullptr},
                  {"files", std::move(files)},    {"face_budget", kFaceBudget},
                  {"export_limit", kExportLimit}, {"words", language_words_document()}};
    });
  }

  std::string read(const std::string& path) const {
    return answered([&] {
      const studio::VersionedText file = workspace_.read(path);
      return Json{{"path", path}, {"text", file.text}, {"version", file.version}};
    });
  }

  std::string save(const std::string& path, const std::string& text, const std::string& version) {
    return answered([&] {
      const std::optional<std::string> expected = version.empty() ? std::nullopt : std::optional(version);
      return Json{{"version", workspace_.save(path, text, expected)}};
    });
  }

  // The mesh format's bytes, kept here until the next run: a view of them for the worker to copy.
  val run(const std::string& body) {
    answer_.clear();
    try {
      const studio::RunRequest request = studio::parse_run_request(body, workspace_);
      const std::atomic<bool> never{false};
      const studio::LiveRunPlace place{.mesh = [this] { return mesh_; }};
      const studio::EncodedMesh encoded = studio::live_answer(request, workspace_, kFaceBudget, never, place);
      answer_.resize(encoded.size);
      encoded.write(0, encoded.size, [&, at = std::size_t(0)](const char* data, std::size_t n) mutable {
        std::copy(data, data + n, answer_.data() + at);
        at += n;
      });
      return val(emscripten::typed_memory_view(answer_.size(), answer_.data()));
    } catch (const Refusal& r) {
      return val(error_text(r.status, r.what()));
    } catch (const std::exception& e) {
      return val(error_text(500, e.what()));
    }
  }

  // The export written into `folder` as the studio sends it (an OBJ with materials: a zip of it and
  // its .mtl), and what the page needs to offer it: {filename, content_type, command}.
  std::string write_export(const std::string& body, const std::string& folder) const {
    return answered([&] {
      const studio::RunRequest request = studio::parse_run_request(body, workspace_);
      const studio::ExportName name = studio::export_name(request);
      const std::atomic<bool> never{false};
      std::filesystem::create_directories(folder);
      const std::string path = folder + "/" + name.filename;
      studio::write_export(request, workspace_, kExportLimit, never, path);
      Json out = {{"filename", name.filename}, {"content_type", name.content_type}, {"command", name.command}};
      if (const std::optional<std::string> zipped = studio::zipped_name(name, path)) {
        studio::zip_with_library(path, folder + "/" + *zipped);
        std::filesystem::remove(path);
        std::filesystem::remove(std::filesystem::path(path).replace_extension(".mtl"));
        out["filename"] = *zipped;
        out["content_type"] = "application/zip";
      }
      return out;
    });
  }

 private:
  studio::Workspace workspace_;
  // Kept from run to run, for their memory: fresh pages are slow to touch.
  std::shared_ptr<studio::StudioMesh> mesh_ = std::make_shared<studio::StudioMesh>();
  std::vector<char> answer_;
};

}  // namespace anygeo::playground

EMSCRIPTEN_BINDINGS(playground) {
  using anygeo::playground::Studio;
  // Emscripten starts with a umask of 0777, which would leave every file written unreadable.
  ::umask(022);
  emscripten::class_<Studio>("Studio")
      .constructor<const std::string&>()
      .function("workspace", &Studio::workspace)
      .function("read", &Studio::read)
      .function("save", &Studio::save)
      .function("run", &Studio::run)
      .function("writeExport", &Studio::write_export);
}
