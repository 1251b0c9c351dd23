// The native half of the npm package: the library API (api/anygeo.hpp) in embind's terms. The
// package's JavaScript half (index.js) gives it its shape: options objects with their defaults,
// typed arrays, CompileError and FaceLimitError.
//
// No C++ exception crosses into JavaScript: Emscripten 3.1.6 gives JavaScript a wasm exception
// without its message. Every call answers instead: a JSON document, or a Mesh, carrying
// {"error": {...}} where it failed.
//
// Imports and a facade's meshes are read from Emscripten's in-memory file system, where the
// JavaScript half puts the files a compile is given for as long as it takes.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <fmt/format.h>
#include <sys/stat.h>

#include <cmath>
#include <variant>

#include "api/anygeo.hpp"
#include "api/documents.hpp"

namespace anygeo::js {
namespace {

using emscripten::val;

// What a failed call answers: the error's kind (the JavaScript class the package throws), its
// message, and for a refused run the figures of the refusal.
Json error_document(const std::exception& e) {
  Json error = {{"kind", "Error"}, {"message", e.what()}};
  if (const auto* limit = dynamic_cast<const FaceLimitError*>(&e)) {
    error["kind"] = "FaceLimitError";
    error["subject"] = limit->subject;
    error["faces"] = limit->faces == ~Count(0) ? std::string("more than 2^128") : to_string(limit->faces);
    error["limit"] = limit->limit;
    error["bound"] = limit->bound;
    if (limit->expected) error["expected"] = *limit->expected;
  } else if (dynamic_cast<const std::invalid_argument*>(&e) || dynamic_cast<const std::out_of_range*>(&e)) {
    error["kind"] = "RangeError";
  }
  return Json{{"error", std::move(error)}};
}

template <typename Answer>
std::string answered(Answer&& answer) {
  try {
    return json_text(answer());
  } catch (const std::exception& e) {
    return json_text(error_document(e));
  }
}

// A count as JavaScript reads it into a BigInt: counts pass 2^53, where its numbers stop being exact.
std::string decimal(Count n) { return to_string(n); }

std::vector<ParamOverride> defines_of(const Json& defines) {
  std::vector<ParamOverride> out;
  for (const auto& [name, value] : defines.items()) {
    if (!value.is_number()) throw std::invalid_argument(fmt::format("defines: {} must be a number", name));
    out.push_back({name, value.get<float>()});
  }
  return out;
}

template <typename T>
T option(const Json& options, const char* name, T otherwise) {
  const auto at = options.find(name);
  if (at == options.end() || at->is_null()) return otherwise;
  try {
    return at->get<T>();
  } catch (const Json::exception&) {
    throw std::invalid_argument(fmt::format("option {}: {} is not of its type", name, at->dump()));
  }
}

// An array of integers (a typed array, or numbers), read as doubles: embind of Emscripten 3.1.6
// has no view of 64-bit integers.
std::vector<std::int64_t> whole_numbers(const val& array, const char* name) {
  std::vector<std::int64_t> out;
  for (const double d : emscripten::convertJSArrayToNumberVector<double>(array)) {
    if (d != std::floor(d) || std::abs(d) > 0x1p53)
      throw std::invalid_argument(fmt::format("start: {} holds {}, not a whole number", name, d));
    out.push_back(static_cast<std::int64_t>(d));
  }
  return out;
}

// A start given as typed arrays: positions (x, y, z per vertex), face sizes, face corners.
std::vector<Face> start_faces(const val& start) {
  const auto positions = emscripten::convertJSArrayToNumberVector<float>(start["positions"]);
  const std::vector<std::int64_t> sizes = whole_numbers(start["faceSizes"], "faceSizes");
  const std::vector<std::int64_t> corners = whole_numbers(start["faceCorners"], "faceCorners");
  if (positions.size() % 3)
    throw std::invalid_argument(fmt::format("start: positions hold {} numbers, not x, y, z triples", positions.size()));
  return faces_of_arrays(positions.data(), positions.size() / 3, sizes.data(), sizes.size(), corners.data(),
                         corners.size());
}

// The library's settings from an options object as index.js passes it on: the generation, the
// seed as decimal text (a 64-bit seed is past JavaScript's exact numbers), the face limit, what
// unmatched faces do, and a start mesh's faces (none: null) with their frame. The frame is
// checked with or without a start, as a misspelt one is a mistake either way, but applies to a
// start alone: the program's own start shape is in world coordinates, as on the command line.
RunSettings run_settings(const Json& o, const val& start = val::null()) {
  RunSettings s;
  s.generations = option(o, "generations", 0);
  if (s.generations < 0) throw std::invalid_argument(fmt::format("generations {}: expected 0 or more", s.generations));
  s.seed = std::stoull(option<std::string>(o, "seed", "0"));
  if (const auto max = option<double>(o, "maxFaces", -1); max >= 0) s.max_faces = static_cast<std::uint64_t>(max);
  const std::string unmatched = option<std::string>(o, "unmatched", "keep");
  if (unmatched != "keep" && unmatched != "drop")
    throw std::invalid_argument(fmt::format("unmatched '{}': expected 'keep' or 'drop'", unmatched));
  s.unmatched = unmatched == "drop" ? Unmatched::drop : Unmatched::keep;
  const std::string frame = option<std::string>(o, "frame", "face");
  StartFrame start_frame = StartFrame::face;
  if (frame == "world") {
    start_frame = StartFrame::world;
  } else if (frame == "direction") {
    start_frame = StartFrame::direction;
  } else if (frame != "face") {
    throw std::invalid_argument(fmt::format("frame '{}': expected 'face', 'world' or 'direction'", frame));
  }
  if (!start.isNull() && !start.isUndefined()) {
    s.start = start_faces(start);
    s.frame = start_frame;
    s.direction = option(o, "direction", s.direction);
  }
  return s;
}

Weld weld_of(const Json& o) {
  const std::string name = option<std::string>(o, "weld", "unit");
  if (const std::optional<Weld> weld = weld_named(name)) return *weld;
  throw std::invalid_argument(fmt::format("weld '{}': expected 'unit', 'global' or 'none'", name));
}

Json counts_json(const PredictedCounts& g) {
  Json by_size = Json::object();
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
    if (g.by_size[size]) by_size[std::to_string(size)] = decimal(g.by_size[size]);
  Json out = {{"bySize", std::move(by_size)},
              {"faces", decimal(g.faces)},
              {"corners", decimal(g.corners)},
              {"exact", g.exact},
              {"overflow", g.overflow}};
  if (g.expected) {
    Json mean = Json::object();
    for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
      if (g.expected->by_size[size] > 0) mean[std::to_string(size)] = g.expected->by_size[size];
    out["expected"] = {{"bySize", std::move(mean)}, {"faces", g.expected->faces}, {"corners", g.expected->corners}};
  }
  return out;
}

}  // namespace

// The last generation's faces as the columns of MeshArrays, which index.js copies out of the
// module's memory into typed arrays of its own.
class Mesh {
 public:
  explicit Mesh(std::string error) : error_(std::move(error)) {}
  explicit Mesh(MeshArrays arrays) : arrays_(std::move(arrays)) {}
  const std::string& error() const { return error_; }
  val positions() const {
    // Through the vector's pointer, not its first point's: an empty mesh has none.
    const float* first = reinterpret_cast<const float*>(arrays_.positions.data());
    return val(emscripten::typed_memory_view(3 * arrays_.positions.size(), first));
  }
  val face_sizes() const { return view(arrays_.face_sizes); }
  val face_corners() const { return view(arrays_.face_corners); }
  val rule() const { return view(arrays_.rule); }
  val root() const { return view(arrays_.root); }
  val material() const { return view(arrays_.material); }
  val generation_made() const { return view(arrays_.generation_made); }

 private:
  template <typename T>
  static val view(const MeshArray<T>& column) {
    return val(emscripten::typed_memory_view(column.size(), column.data()));
  }
  MeshArrays arrays_;
  std::string error_;
};

// The faces of an OBJ or PLY as start faces: every face's corners in order as positions of their own.
Mesh read_start(const std::string& path) {
  try {
    MeshArrays arrays;
    for (const Face& face : read_mesh(path)) {
      arrays.face_sizes.push_back(static_cast<std::uint8_t>(face.size()));
      for (const auto& corner : face) {
        arrays.face_corners.push_back(static_cast<std::uint32_t>(arrays.positions.size()));
        arrays.positions.push_back(corner);
      }
    }
    return Mesh(std::move(arrays));
  } catch (const std::exception& e) {
    return Mesh(json_text(error_document(e)));
  }
}

// A rule file or a facade, compiled, with what compiling it said.
class Compiled {
 public:
  Compiled(const std::string& name, std::string text, const std::string& defines_json) {
    try {
      const std::vector<ParamOverride> defines = defines_of(Json::parse(defines_json));
      if (is_facade_file(name)) {
        diagnosed(name, compile_facade_text(name, std::move(text), defines));
      } else {
        diagnosed(name, compile_text(name, std::move(text), defines));
      }
    } catch (const std::exception& e) {
      diagnostics_ = json_text(error_document(e));
    }
  }

  // {"errors": N, "diagnostics": [...], "text": as anygeo-run prints them}, or {"error": ...}
  // where the file could not be compiled at all (an import that is not there is a diagnostic).
  const std::string& diagnostics() const { return diagnostics_; }

  // The file's tables: its kind, name, rules, materials, parameters, and a facade's panels.
  std::string info() const {
    return answered([&] {
      require_compiled();
      Json out;
      if (const Program* program = std::get_if<Program>(&compiled_)) {
        out = {{"kind", "rules"},
               {"name", program->name()},
               {"rules", program->rule_names()},
               {"materials", program->material_names()},
               {"params", parameters_document(*program)}};
      } else {
        const Facade& facade = std::get<Facade>(compiled_);
        const Plan plan = anygeo::plan(facade, RunSettings{});
        Json panels = Json::array();
        for (const FacadePanelInfo& p : plan.panels())
          panels.push_back({{"file", p.file},
                            {"generation", p.generation},
                            {"faces", decimal(p.faces)},
                            {"corners", decimal(p.corners)},
                            {"exact", p.exact}});
        out = {{"kind", "facade"},
               {"name", facade.name()},
               {"rules", facade.rule_names()},
               {"materials", facade.material_names()},
               {"panels", std::move(panels)},
               {"generation", plan.generation()}};
      }
      return out;
    });
  }

  std::string counts(const std::string& options_json) const {
    return answered([&] {
      const Json options = Json::parse(options_json);
      Json out = Json::array();
      for (const PredictedCounts& g : predict(program(), run_settings(options))) out.push_back(counts_json(g));
      return out;
    });
  }

  // The generations of `--stats --format json`.
  std::string stats(const std::string& options_json) const {
    return answered([&] {
      const RunSettings settings = run_settings(Json::parse(options_json));
      const RunReport report = run(program(), settings);
      RunSummary summary;
      summary.generation = settings.generations;
      summary.seconds = report.seconds;
      return stats_document(program().name(), report.generations, summary);
    });
  }

  // `--check --format json`'s document, with the text --check prints.
  std::string check(const std::string& options_json) const {
    return answered([&] {
      const RunSettings settings = run_settings(Json::parse(options_json));
      const CheckReport report = check_expectations(program(), settings.max_faces, 1, settings.seed);
      Json out = check_document(program().name(), report);
      out["text"] = program().name() + "\n" + report.text(program().name());
      return out;
    });
  }

  std::string disassembly() const {
    return answered([&] { return Json{{"text", disassemble(program())}}; });
  }

  Mesh mesh(const std::string& options_json, const val& start) const {
    try {
      const Json options = Json::parse(options_json);
      RunSettings settings = run_settings(options, start);
      settings.statistics = false;  // a mesh wants its faces only: the measures would cost as much again
      Plan plan = planned(std::move(settings));
      MeshArrays arrays;
      ArrayOutput output(plan, arrays, ArraySettings{.weld = weld_of(options)});
      execute(plan, {&output.sink()});
      output.close();
      return Mesh(std::move(arrays));
    } catch (const std::exception& e) {
      return Mesh(json_text(error_document(e)));
    }
  }

  // The run into the command line's writer for the path's format, written to `path` (with an
  // OBJ's .mtl beside it), as `anygeo-run FILE -o path` writes it: {"summary": "wrote ..."}.
  std::string write(const std::string& options_json, const std::string& path, const val& start) const {
    return answered([&] {
      const Json options = Json::parse(options_json);
      RunSettings settings = run_settings(options, start);
      settings.statistics = false;
      Plan plan = planned(std::move(settings));
      WriterSettings w = output_settings(plan);
      w.weld = weld_of(options);
      w.color_by = parse_color_by(option<std::string>(options, "colorBy", "size"));
      w.picture.night = option(options, "night", false);
      w.outlines = w.picture.outlines = option(options, "outlines", true);
      w.synced = false;  // memory, which no power cut reaches
      Writer writer(path, plan, std::move(w));
      execute(plan, {&writer.sink()});
      writer.commit();
      return Json{{"summary", writer.summary()}};
    });
  }

 private:
  template <typename T>
  void diagnosed(const std::string& name, Compilation<T>&& c) {
    Json document = diagnostics_document(name, c.diagnostics, c.errors);
    document["text"] = c.text;
    diagnostics_ = json_text(document);
    if (c.value) compiled_ = std::move(*c.value);
  }

  // index.js asks nothing more of a file that did not compile: it throws its CompileError.
  void require_compiled() const {
    if (std::holds_alternative<std::monostate>(compiled_)) throw std::logic_error("the file did not compile");
  }

  const Program& program() const {
    require_compiled();
    if (const Program* p = std::get_if<Program>(&compiled_)) return *p;
    throw std::invalid_argument("a facade has no generations of its own to count, measure, check or list");
  }

  Plan planned(RunSettings settings) const {
    require_compiled();
    Plan plan = std::holds_alternative<Program>(compiled_)
                    ? anygeo::plan(std::get<Program>(compiled_), std::move(settings))
                    : anygeo::plan(std::get<Facade>(compiled_), settings);
    if (const FaceLimitError* refused = plan.refusal()) throw *refused;
    return plan;
  }

  std::variant<std::monostate, Program, Facade> compiled_;
  std::string diagnostics_;
};

}  // namespace anygeo::js

EMSCRIPTEN_BINDINGS(anygeo) {
  using namespace emscripten;
  // Emscripten starts with a umask of 0777: the files written would have no permissions, and
  // index.js could not read them back. A process's usual mask instead.
  ::umask(022);
  using anygeo::js::Compiled;
  using anygeo::js::Mesh;
  class_<Mesh>("Mesh")
      .function("error", &Mesh::error)
      .function("positions", &Mesh::positions)
      .function("faceSizes", &Mesh::face_sizes)
      .function("faceCorners", &Mesh::face_corners)
      .function("rule", &Mesh::rule)
      .function("root", &Mesh::root)
      .function("material", &Mesh::material)
      .function("generationMade", &Mesh::generation_made);
  function("readMesh", &anygeo::js::read_start);
  class_<Compiled>("Compiled")
      .constructor<const std::string&, std::string, const std::string&>()
      .function("diagnostics", &Compiled::diagnostics)
      .function("info", &Compiled::info)
      .function("counts", &Compiled::counts)
      .function("stats", &Compiled::stats)
      .function("check", &Compiled::check)
      .function("disassembly", &Compiled::disassembly)
      .function("mesh", &Compiled::mesh)
      .function("write", &Compiled::write);
}
