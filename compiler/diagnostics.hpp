// Errors and warnings about a rule file, printed the way compilers print them:
//   file:line:col: error: message
//     the source line
//         ^
// An error in an imported file is preceded by the chain of imports that led to it, as C
// compilers print the chain of #includes.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "api/anygeo.hpp"
#include "compiler/name_table.hpp"
#include "program/source.hpp"

namespace anygeo {

// A message's list, "a, b, c": what `name` makes of each of `items`. A loop, not a view: clang 14
// (which the fuzzing builds with) cannot compose libstdc++ 12's range adaptors.
template <typename Items, typename Name>
std::string listed(const Items& items, Name name) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += ", ";
    out += name(item);
  }
  return out;
}

// An edit that would mend a diagnostic (FixRecord): `length` bytes at `pos` replaced.
struct Fix {
  std::string title;
  SourcePos pos;
  std::size_t length = 0;
  std::string replacement;
};

struct Diagnostic {
  Severity severity;
  const Source* source;
  SourcePos pos;
  std::string message;
  std::vector<Fix> fixes;
};

class Diagnostics {
 public:
  explicit Diagnostics(const Source* source) : source_(source) {}

  // The file that the positions reported from now on are in.
  void set_source(const Source* source) { source_ = source; }
  const Source* source() const { return source_; }
  // Keeps a file read while compiling (an import) for as long as its diagnostics may be printed.
  Source& keep(Source source) { return kept_.emplace_back(std::move(source)); }

  void error(SourcePos pos, std::string message);
  void warning(SourcePos pos, std::string message);
  void note(SourcePos pos, std::string message);
  // An error that belongs to no place in the file (a bad command-line value, say).
  void error_without_position(std::string message);
  // An edit that would mend the error or warning just reported, in its file.
  void fix(Fix fix) {
    if (!list_.empty()) list_.back().fixes.push_back(std::move(fix));
  }

  // Where the checks record the names they define and resolve, for a front end that asks
  // (an editor's); nothing is recorded otherwise.
  void record_names(NameTable* names) { names_ = names; }
  NameTable* names() const { return names_; }
  void defined(const std::string& name, NameKind kind, NamePlace at, std::string detail) const {
    if (names_) names_->definitions.push_back({std::string(base_name(name)), kind, at, std::move(detail)});
  }
  // A definition's detail once more is known (a parameter's value after the overrides).
  void redescribed(NamePlace at, std::string detail) const {
    if (!names_) return;
    for (auto d = names_->definitions.rbegin(); d != names_->definitions.rend(); ++d)
      if (d->at.source == at.source && d->at.pos.byte == at.pos.byte) {
        d->detail = std::move(detail);
        return;
      }
  }
  void used(NamePlace at, std::size_t length, NamePlace definition) const {
    if (names_) names_->uses.push_back({at, length, definition});
  }

  // Everything reported so far, as reported (to pass on a part of what a trial compile reported).
  const std::vector<Diagnostic>& entries() const { return list_; }

  bool has_errors() const { return error_count_ > 0; }
  std::size_t error_count() const { return error_count_; }

  // Everything reported so far, in the order reported, each with its source line and caret.
  std::string format() const;
  // The same as data.
  std::vector<DiagnosticRecord> records() const;

 private:
  const Source* source_;
  std::deque<Source> kept_;
  std::vector<Diagnostic> list_;
  std::size_t error_count_ = 0;
  NameTable* names_ = nullptr;
};

}  // namespace anygeo
