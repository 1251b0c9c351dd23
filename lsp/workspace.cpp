#include "lsp/workspace.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace anygeo::lsp {
namespace {

bool is_rule_file(const std::filesystem::path& p) { return p.extension() == ".rules"; }

// Folders no rule author keeps rules in, and which can hold thousands of files.
bool skipped_folder(const std::filesystem::path& p) {
  const std::string name = p.filename().string();
  return name.empty() || name[0] == '.' || name == "node_modules" || name.rfind("build", 0) == 0;
}

}  // namespace

void Workspace::open(const std::string& uri, std::string text, long version) {
  documents_[uri] = std::make_unique<Document>(std::move(text), version);
  files_changed();
}

void Workspace::change(const std::string& uri, const Json& changes, long version) {
  const auto found = documents_.find(uri);
  if (found == documents_.end()) return;
  found->second->text.apply(changes, version, encoding);
  files_changed();
}

void Workspace::close(const std::string& uri) {
  documents_.erase(uri);
  files_changed();
}

void Workspace::files_changed() {
  ++state_;
  disk_.clear();
}

const TextDocument* Workspace::document(const std::string& uri) const {
  const auto found = documents_.find(uri);
  return found == documents_.end() ? nullptr : &found->second->text;
}

std::vector<std::string> Workspace::open_uris() const {
  std::vector<std::string> out;
  for (const auto& [uri, document] : documents_) out.push_back(uri);
  return out;
}

Workspace::Document* Workspace::open_document(const std::string& path) {
  const std::string wanted = normal_path(path);
  for (auto& [uri, document] : documents_)
    if (normal_path(path_of_uri(uri)) == wanted) return document.get();
  return nullptr;
}

Workspace::DiskFile& Workspace::disk_file(const std::string& path) {
  const std::string key = normal_path(path);
  auto [it, inserted] = disk_.try_emplace(key);
  if (inserted) {
    try {
      it->second.text = read_rule_text(key);
    } catch (const std::runtime_error& e) {
      it->second.error = e.what();
    }
    it->second.lines = std::make_unique<LineIndex>(it->second.text);
  }
  return it->second;
}

std::string Workspace::uri_of(const std::string& path) const {
  const std::string wanted = normal_path(path);
  for (const auto& [uri, document] : documents_)
    if (normal_path(path_of_uri(uri)) == wanted) return uri;
  return uri_of_path(wanted);
}

const std::string& Workspace::text_of(const std::string& path) {
  if (Document* d = open_document(path)) return d->text.text();
  return disk_file(path).text;
}

const LineIndex& Workspace::lines_of(const std::string& path) {
  if (Document* d = open_document(path)) return d->text.index();
  return *disk_file(path).lines;
}

Analysis Workspace::analyze_file(const std::string& path, const std::string& text) {
  // An import as the editor has it, else as this state of the disk has it: each file read once.
  const SourceReader read = [this](const std::string& imported) {
    if (Document* d = open_document(imported)) return d->text.text();
    const DiskFile& file = disk_file(imported);
    if (file.error) throw std::runtime_error(*file.error);
    return file.text;
  };
  Analysis plain = analyze(path, text, {}, read);
  // The settings' parameters reach the files that have them, as -D would.
  std::vector<ParamOverride> overrides;
  for (const SymbolRecord& s : plain.symbols)
    if (s.kind == SymbolKind::param && s.definition.file == path)
      if (const auto d = defines.find(s.name); d != defines.end()) overrides.push_back({d->first, d->second});
  return overrides.empty() ? plain : analyze(path, text, overrides, read);
}

const Analysis& Workspace::analysis(const std::string& uri) {
  Document& d = *documents_.at(uri);
  if (!d.analysis || d.analysed_in != state_) {
    d.analysis = analyze_file(normal_path(path_of_uri(uri)), d.text.text());
    d.analysed_in = state_;
    if (!d.analysis->symbols.empty()) d.recent_symbols = d.analysis->symbols;
  }
  return *d.analysis;
}

const std::vector<SymbolRecord>& Workspace::recent_symbols(const std::string& uri) {
  analysis(uri);
  return documents_.at(uri)->recent_symbols;
}

const Analysis& Workspace::analysis_of_path(const std::string& path) {
  for (const auto& [uri, document] : documents_)
    if (normal_path(path_of_uri(uri)) == normal_path(path)) return analysis(uri);
  DiskFile& file = disk_file(path);
  if (!file.analysis) file.analysis = analyze_file(normal_path(path), file.text);
  return *file.analysis;
}

std::vector<std::string> Workspace::rule_files() {
  std::vector<std::string> out;
  for (const auto& [uri, document] : documents_)
    if (const std::string path = path_of_uri(uri); !path.empty()) out.push_back(normal_path(path));
  std::error_code error;
  for (const std::string& folder : folders) {
    namespace fs = std::filesystem;
    for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
      if (it->is_directory(error) && skipped_folder(it->path())) {
        it.disable_recursion_pending();
        continue;
      }
      if (!it->is_regular_file(error) || !is_rule_file(it->path())) continue;
      if (out.size() >= kMaxWorkspaceFiles) return out;
      const std::string path = normal_path(it->path().string());
      if (std::find(out.begin(), out.end(), path) == out.end()) out.push_back(path);
    }
  }
  return out;
}

}  // namespace anygeo::lsp
