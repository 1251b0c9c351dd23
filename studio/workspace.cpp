#include "studio/workspace.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

namespace anygeo::studio {
namespace fs = std::filesystem;

std::optional<std::string> kind_of(const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  if (extension == ".rules") return "rules";
  if (extension == ".facade") return "facade";
  return std::nullopt;
}

namespace {

bool allowed(const std::string& path, Access access) {
  if (kind_of(path)) return true;
  const std::string extension = fs::path(path).extension().string();
  return access == Access::imports && (extension == ".obj" || extension == ".ply");
}

// FNV-1a of the bytes: a version that changes exactly when the text does, whatever the clock says.
std::string version_of(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
  return fmt::format("{:016x}", hash);
}

std::optional<std::string> read_whole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

bool inside(const fs::path& root, const fs::path& path) {
  const fs::path relative = path.lexically_relative(root);
  return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

Workspace::Workspace(const fs::path& path) {
  std::error_code error;
  const fs::path given = fs::canonical(path, error);
  if (error) throw std::runtime_error(fmt::format("{}: {}", path.string(), error.message()));
  if (fs::is_directory(given)) {
    root_ = given;
    return;
  }
  if (!kind_of(given.string()))
    throw std::runtime_error(fmt::format("{}: not a .rules or .facade file, nor a folder", path.string()));
  root_ = given.parent_path();
  opened_ = given.filename().string();
}

fs::path Workspace::resolve(const std::string& relative, Access access) const {
  if (relative.empty()) throw Refusal(400, "no path given");
  if (relative.find('\0') != std::string::npos) throw Refusal(400, "a path with a NUL character");
  const fs::path path(relative);
  if (path.is_absolute() || path.has_root_name() || relative.front() == '/')
    throw Refusal(403, fmt::format("{}: paths are relative to the workspace", relative));
  for (const fs::path& part : path)
    if (part == "..") throw Refusal(403, fmt::format("{}: a path with '..' leaves the workspace", relative));
  if (!allowed(relative, access))
    throw Refusal(403, fmt::format("{}: the studio {} only .rules and .facade files", relative,
                                   access == Access::write ? "writes" : "reads"));
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(root_ / path, error);
  if (error || !inside(root_, resolved))
    throw Refusal(403, fmt::format("{}: it resolves outside the workspace", relative));
  return resolved;
}

std::vector<WorkspaceFile> Workspace::files() const {
  std::vector<WorkspaceFile> out;
  std::error_code error;
  fs::recursive_directory_iterator it(root_, fs::directory_options::skip_permission_denied, error), end;
  for (; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    // Hidden folders and the page's packages hold no rule files of the user's, and may hold many files.
    if (it->is_directory(error)) {
      if (name.starts_with('.') || name == "node_modules") it.disable_recursion_pending();
      continue;
    }
    const std::string relative = it->path().lexically_relative(root_).generic_string();
    const std::optional<std::string> kind = kind_of(relative);
    if (!kind) continue;
    try {
      resolve(relative, Access::rules);  // a symlink that points out is not the workspace's
    } catch (const Refusal&) {
      continue;
    }
    out.push_back({relative, *kind});
  }
  std::sort(out.begin(), out.end(), [](const WorkspaceFile& a, const WorkspaceFile& b) { return a.path < b.path; });
  return out;
}

VersionedText Workspace::read(const std::string& path) const {
  std::optional<std::string> text = read_whole(resolve(path, Access::rules));
  if (!text) throw Refusal(404, fmt::format("{}: no such file", path));
  std::string version = version_of(*text);
  return {std::move(*text), std::move(version)};
}

std::string Workspace::version(const std::string& path) const {
  const std::optional<std::string> text = read_whole(resolve(path, Access::rules));
  return text ? version_of(*text) : std::string();
}

std::string Workspace::save(const std::string& path, const std::string& text,
                            const std::optional<std::string>& expected) {
  const fs::path target = resolve(path, Access::write);
  std::lock_guard lock(saving_);
  if (expected) {
    const std::optional<std::string> now = read_whole(target);
    if (now && version_of(*now) != *expected)
      throw Refusal(409, fmt::format("{} changed on disk since it was opened", path));
  }
  write_file(target.string(), text);
  return version_of(text);
}

SourceReader Workspace::reader() const {
  return [this](const std::string& path) {
    fs::path file;
    try {
      file = resolve(path, Access::imports);
    } catch (const Refusal& refusal) {
      throw std::runtime_error(refusal.what());
    }
    // Read as the command line reads it (its limits, its messages), named as the workspace names it.
    try {
      return read_rule_text(file.string());
    } catch (const std::runtime_error& e) {
      std::string message = e.what();
      if (message.starts_with(file.string())) message.replace(0, file.string().size(), path);
      throw std::runtime_error(message);
    }
  };
}

MeshReader Workspace::mesh_reader() const {
  return [this](const std::string& path) {
    try {
      return read_mesh(resolve(path, Access::imports).string());
    } catch (const Refusal& refusal) {
      throw std::runtime_error(refusal.what());
    }
  };
}

}  // namespace anygeo::studio
