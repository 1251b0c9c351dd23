// The folder the studio serves, and the only files it reads or writes: every path a request names
// is confined to it here (relative, no `..`, no NUL, symlinks followed and still inside).
#pragma once

#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo::studio {

// A request the workspace refuses: `status` is the HTTP answer (400 malformed, 403 outside or not
// allowed, 404 missing, 409 changed on disk since the version the editor had).
class Refusal : public std::runtime_error {
 public:
  Refusal(int status, const std::string& message) : std::runtime_error(message), status(status) {}
  int status;
};

// What a path is wanted for: reading rule and facade files; reading what they import (those, and
// the .obj and .ply start meshes of facade panels); writing rule and facade files.
enum class Access { rules, imports, write };

struct WorkspaceFile {
  std::string path;  // relative, with '/'
  std::string kind;  // "rules" or "facade"
};

struct VersionedText {
  std::string text;
  std::string version;
};

class Workspace {
 public:
  // PATH as given on the command line: a folder, or a rule or facade file in the folder served.
  explicit Workspace(const std::filesystem::path& path);

  const std::filesystem::path& root() const { return root_; }
  // The file PATH named, relative to the root, when it was a file.
  const std::optional<std::string>& opened() const { return opened_; }

  // The file a request names, or a Refusal.
  std::filesystem::path resolve(const std::string& relative, Access access) const;
  std::vector<WorkspaceFile> files() const;
  VersionedText read(const std::string& path) const;
  // The version of the file as it is on disk now ("" when it does not exist).
  std::string version(const std::string& path) const;
  // Saves atomically; a Refusal (409) when `expected` is given and the file changed since.
  std::string save(const std::string& path, const std::string& text, const std::optional<std::string>& expected);
  // Imports and facade panels as the compiler reads them, by paths relative to the root.
  SourceReader reader() const;
  MeshReader mesh_reader() const;

 private:
  std::filesystem::path root_;
  std::optional<std::string> opened_;
  std::mutex saving_;
};

// "rules", "facade", or nothing for any other file.
std::optional<std::string> kind_of(const std::string& path);

}  // namespace anygeo::studio
