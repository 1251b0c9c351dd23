// Errors and warnings about a rule file, printed the way compilers print them:
//   file:line:col: error: message
//     the source line
//         ^
// An error in an imported file is preceded by the chain of imports that led to it, as C
// compilers print the chain of #includes.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "compiler/source.hpp"

namespace anygeo {

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity;
  const Source* source;
  SourcePos pos;
  std::string message;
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

  bool has_errors() const { return error_count_ > 0; }
  std::size_t error_count() const { return error_count_; }

  // Everything reported so far, in the order reported, each with its source line and caret.
  std::string format() const;

 private:
  const Source* source_;
  std::deque<Source> kept_;
  std::vector<Diagnostic> list_;
  std::size_t error_count_ = 0;
};

}  // namespace anygeo
