// What a Program and a Facade hold: the files they were compiled from, kept where their
// expectations and diagnostics point, and what the compiler made of them. Private to api/.
#pragma once

#include "api/anygeo.hpp"
#include "compiler/facade.hpp"

namespace anygeo {

struct Program::State {
  explicit State(Source s) : source(std::move(s)) {}
  Source source;
  Diagnostics diagnostics{&source};  // also keeps the imported files
  Subdivision subdivision;
};

// Compiles the state's source into its subdivision, recording the names the checks define and
// resolve into `names` where given: compile_text's compile, and analyze's.
Compilation<Program> compile_into(const std::shared_ptr<Program::State>& state,
                                  const std::vector<ParamOverride>& defines, const SourceReader& read,
                                  NameTable* names = nullptr);

struct Facade::State {
  explicit State(Source s) : source(std::move(s)) {}
  Source source;
  Diagnostics diagnostics{&source};
  FacadeLayout layout;
  std::vector<std::string> rule_names;
  std::vector<std::uint32_t> rule_offsets;  // by subdivision: where its rules start in rule_names
  // Every panel's materials in one table, merged by name ("brass" is one material on every panel);
  // empty where no panel has any. By subdivision, its material indices' places in it (empty: none).
  std::vector<std::string> materials;
  std::vector<std::vector<std::uint32_t>> material_maps;
};

}  // namespace anygeo
