// Imports. A subdivision file may take rules from other files:
//   import Q10 from "lib/q10.rules" (u = 0.25, v = 0.5)
// The imported file is read (relative to the importer), parsed and checked on its own, with the
// import's arguments (values in the importer's terms) in place of its parameters' defaults; the
// named rules then belong to the importer as if written there. A file imported twice with other
// arguments is two separate sets of rules. The linker also holds what spans files: the chain of
// rules each polygon size is offered, the rules that labels name, one rule per name, and the
// expectations of the rules that end up in the run.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ast.hpp"
#include "compiler/checker.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/expectations.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

struct LinkedRule {
  const ast::Rule* rule;
  const Scope* scope;    // its own file's parameters, as imported
  const Source* source;  // the file it is written in
  SourcePos use;         // where the main file has it: its name, or the import's
};

struct LinkedSubdivision {
  std::vector<LinkedRule> rules;  // imported rules in import order, then the file's own
  // What an unlabelled face of each size is offered, in order (indexes into `rules`).
  std::array<std::vector<std::uint32_t>, kMaxFaceSize + 1> rules_for_size;
  std::vector<Expectation> expectations;  // `rule` indexes `rules`
  std::vector<Face> start;
  bool start_written = false;     // the main file has a `start` (else the start is the seed's quad)
  std::vector<Parameter> params;  // the main file's
  // The main file's parameters as its checks resolved them, marked where something reads them;
  // valid as long as the linker that made it.
  const Scope* globals = nullptr;
};

// The names of a file's parameters, to check the arguments given for them (by an import or a
// facade's panel); nothing when the file does not parse (its own errors will say why).
std::optional<std::vector<std::string>> parameter_names(const Source& source);

// "lib.rules has no parameter 'x' (its parameters: u, v)", at the argument.
void report_unknown_argument(const ast::Name& argument, const std::string& path, const std::vector<std::string>& names,
                             Diagnostics& diagnostics);

class Linker {
 public:
  Linker(Diagnostics& diagnostics, SourceReader read);
  ~Linker();

  // Nothing when any error was reported.
  std::optional<LinkedSubdivision> link(const Source& main, const std::vector<ParamOverride>& overrides);

 private:
  struct Module;
  Module& load(const Source& source, const std::vector<ParamOverride>& overrides);
  void import(Module& into, const ast::Import& import);
  void check_rule_set(Module& module);
  void check_labels(Module& module);
  void warn_unreached(const Module& module);
  void check_expectations(Module& module);

  Diagnostics& diagnostics_;
  SourceReader read_;
  std::deque<Module> modules_;                  // every file loaded, with stable addresses
  std::vector<std::filesystem::path> loading_;  // the chain of imports being loaded, to catch cycles
};

}  // namespace anygeo
