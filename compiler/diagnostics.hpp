// Errors and warnings about a rule file, printed the way compilers print them:
//   file:line:col: error: message
//     the source line
//         ^
#pragma once

#include <string>
#include <vector>

#include "compiler/source.hpp"

namespace anygeo {

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity;
  SourcePos pos;
  std::string message;
};

class Diagnostics {
 public:
  explicit Diagnostics(const Source* source) : source_(source) {}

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
  std::vector<Diagnostic> list_;
  std::size_t error_count_ = 0;
};

}  // namespace anygeo
