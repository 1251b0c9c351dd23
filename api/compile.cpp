// Compiling rule files and facades into programs, with their diagnostics as data and as text.
#include <map>

#include "api/program_state.hpp"
#include "compiler/compiler.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/disassembler.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

const Subdivision& Program::subdivision() const { return state_->subdivision; }
const std::string& Program::name() const { return subdivision().source_name; }

std::vector<std::string> Program::rule_names() const {
  std::vector<std::string> names;
  for (const RuleProgram& r : subdivision().rules) names.push_back(r.name);
  return names;
}

std::vector<std::string> Program::material_names() const {
  return subdivision().attributes.materials ? subdivision().materials : std::vector<std::string>{};
}

bool Program::uses_chance() const { return subdivision().attributes.paths; }

std::size_t Facade::panel_count() const { return state_->layout.panels.size(); }
std::size_t Facade::subdivision_count() const { return state_->layout.subdivisions.size(); }
const std::string& Facade::name() const { return state_->source.name(); }
const std::vector<std::string>& Facade::rule_names() const { return state_->rule_names; }
const std::vector<std::string>& Facade::material_names() const { return state_->materials; }
bool Facade::uses_chance() const {
  for (const auto& subdivision : state_->layout.subdivisions)
    if (subdivision->attributes.paths) return true;
  return false;
}

static void merge_materials(Facade::State& state) {
  std::map<std::string, std::uint32_t> index;
  for (const auto& subdivision : state.layout.subdivisions) {
    std::vector<std::uint32_t>& map = state.material_maps.emplace_back();
    if (!subdivision->attributes.materials) continue;
    if (state.materials.empty()) state.materials.push_back("");
    for (std::size_t m = 0; m < subdivision->materials.size(); ++m) {
      if (m == kNoMaterial) {
        map.push_back(kNoMaterial);
        continue;
      }
      const auto [at, fresh] =
          index.emplace(subdivision->materials[m], static_cast<std::uint32_t>(state.materials.size()));
      if (fresh) state.materials.push_back(subdivision->materials[m]);
      map.push_back(at->second);
    }
  }
}

template <typename T>
static Compilation<T> finish(const Diagnostics& diagnostics, std::optional<T> value) {
  return {diagnostics.has_errors() ? std::nullopt : std::move(value), diagnostics.records(), diagnostics.format(),
          diagnostics.error_count()};
}

Compilation<Program> compile_into(const std::shared_ptr<Program::State>& state,
                                  const std::vector<ParamOverride>& defines, const SourceReader& read,
                                  NameTable* names) {
  state->diagnostics.record_names(names);
  std::optional<Subdivision> compiled =
      compile(state->source, defines, state->diagnostics, read ? read : SourceReader(read_rule_text));
  state->diagnostics.record_names(nullptr);  // the program outlives the table
  if (compiled) state->subdivision = std::move(*compiled);
  const bool ok = compiled.has_value();
  return finish(state->diagnostics, ok ? std::optional<Program>(Program(state)) : std::nullopt);
}

Compilation<Program> compile_text(const std::string& name, std::string text, const std::vector<ParamOverride>& defines,
                                  const SourceReader& read) {
  return compile_into(std::make_shared<Program::State>(Source(name, std::move(text))), defines, read);
}

Compilation<Program> compile_file(const std::string& path, const std::vector<ParamOverride>& defines) {
  Source source = Source::read_file(path);
  return compile_text(source.name(), source.text(), defines);
}

Compilation<Facade> compile_facade_text(const std::string& name, std::string text,
                                        const std::vector<ParamOverride>& defines, const SourceReader& read,
                                        const MeshReader& meshes) {
  auto state = std::make_shared<Facade::State>(Source(name, std::move(text)));
  std::optional<FacadeLayout> layout =
      compile_facade(state->source, defines, state->diagnostics, meshes ? meshes : MeshReader(read_mesh),
                     read ? read : SourceReader(read_rule_text));
  if (!layout) return finish<Facade>(state->diagnostics, std::nullopt);
  state->layout = std::move(*layout);
  for (std::size_t i = 0; i < state->layout.subdivisions.size(); ++i) {
    state->rule_offsets.push_back(static_cast<std::uint32_t>(state->rule_names.size()));
    for (const RuleProgram& r : state->layout.subdivisions[i]->rules)
      state->rule_names.push_back(state->layout.subdivision_names[i] + "." + r.name);
  }
  merge_materials(*state);
  return finish(state->diagnostics, std::optional<Facade>(Facade(state)));
}

Compilation<Facade> compile_facade_file(const std::string& path, const std::vector<ParamOverride>& defines) {
  Source source = Source::read_file(path);
  return compile_facade_text(source.name(), source.text(), defines);
}

bool is_facade_file(const std::string& path) { return path.ends_with(".facade") && path.size() > 7; }

Program make_program(Subdivision subdivision) {
  auto state = std::make_shared<Program::State>(Source(subdivision.source_name, ""));
  state->subdivision = std::move(subdivision);
  return Program(state);
}

std::string disassemble(const Program& program) { return disassemble(program.subdivision()); }

}  // namespace anygeo
