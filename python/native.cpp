// The native half of the Python module: the library API (api/anygeo.hpp) in pybind11's terms.
// The package's Python half (anygeo/__init__.py) gives it its shape: keyword arguments with their
// defaults, the Mesh and Program classes, the generator of `stream`.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "api/anygeo.hpp"
#include "api/documents.hpp"
#include "python/arrays.hpp"
#include "python/documents.hpp"
#include "python/interruptible.hpp"
#include "python/mesh_stream.hpp"
#include "python/runnable.hpp"

namespace py = pybind11;

namespace anygeo::python {
namespace {

std::vector<ParamOverride> overrides(const std::map<std::string, float>& defines) {
  std::vector<ParamOverride> out;
  for (const auto& [name, value] : defines) out.push_back({name, value});
  return out;
}

// (program or facade or None, diagnostics, text): the Python half raises CompileError on None, its text
// what anygeo-run prints, the tally included.
template <typename T>
py::tuple compiled(Compilation<T>&& c, const std::string& name) {
  std::string text = c.text;
  if (c.errors) text += fmt::format("{} error{} in {}\n", c.errors, c.errors == 1 ? "" : "s", name);
  return py::make_tuple(c.value ? py::cast(std::move(*c.value)) : py::none(),
                        python_value(diagnostics_document(name, c.diagnostics, c.errors)["diagnostics"]), text);
}

py::int_ exact(Count n) { return py::int_(py::str(to_string(n))); }

StartFrame frame_of(const std::string& name) {
  if (name == "face") return StartFrame::face;
  if (name == "world") return StartFrame::world;
  if (name == "direction") return StartFrame::direction;
  throw py::value_error(fmt::format("frame '{}': expected 'face', 'world' or 'direction'", name));
}

Weld weld_of(const std::string& name) {
  if (const std::optional<Weld> weld = weld_named(name)) return *weld;
  throw py::value_error(fmt::format("weld '{}': expected 'unit', 'global' or 'none'", name));
}

// What `run`, `stream` and `save` are given, as the library's settings.
struct RunArguments {
  int generations = 0;
  py::object start = py::none();  // None or (positions, face_sizes, face_corners)
  std::string frame = "face";
  std::array<double, 3> direction{0, 0, 1};
  std::string unmatched = "keep";
  int threads = 0;
  std::optional<std::uint64_t> max_faces;
  std::uint64_t seed = 0;

  RunSettings settings() const {
    if (generations < 0) throw py::value_error(fmt::format("generations {}: expected 0 or more", generations));
    RunSettings s;
    s.generations = generations;
    s.threads = threads;
    s.seed = seed;
    if (unmatched != "keep" && unmatched != "drop")
      throw py::value_error(fmt::format("unmatched '{}': expected 'keep' or 'drop'", unmatched));
    s.unmatched = unmatched == "drop" ? Unmatched::drop : Unmatched::keep;
    if (max_faces) s.max_faces = *max_faces;
    // Checked with or without a start: a misspelt frame is a mistake even where it changes nothing.
    const StartFrame start_frame = frame_of(frame);
    if (!start.is_none()) {
      const auto arrays = start.cast<py::tuple>();
      if (arrays.size() != 3) throw py::value_error("start: expected (positions, face_sizes, face_corners)");
      s.start = faces_of(arrays[0], arrays[1], arrays[2]);
      s.frame = start_frame;
      s.direction = direction;
    }
    return s;
  }
};

RunArguments run_arguments(int generations, py::object start, std::string frame, std::array<double, 3> direction,
                           std::string unmatched, int threads, std::optional<std::uint64_t> max_faces,
                           std::uint64_t seed) {
  return {generations, std::move(start), std::move(frame), direction, std::move(unmatched), threads, max_faces, seed};
}

// A Program or a Facade, as Python hands either (pybind11's variant needs alternatives it can
// make empty, which these are not).
Runnable runnable_of(const py::handle& compiled) {
  if (py::isinstance<Facade>(compiled)) return compiled.cast<Facade>();
  return compiled.cast<Program>();
}

// The plan of a run that Ctrl+C cancels through `cancel`; refused past its face limit.
Plan cancellable_plan(const py::handle& compiled, RunSettings settings, const std::atomic<bool>& cancel) {
  settings.cancel = &cancel;
  Plan plan = plan_of(runnable_of(compiled), std::move(settings));
  if (const FaceLimitError* refused = plan.refusal()) throw *refused;
  return plan;
}

py::dict run_mesh(const py::object& compiled, const RunArguments& arguments, const std::string& weld) {
  RunSettings settings = arguments.settings();
  settings.statistics = false;  // a mesh wants its faces only: the measures would cost as much again
  std::atomic<bool> cancel{false};
  Plan plan = cancellable_plan(compiled, std::move(settings), cancel);
  MeshArrays mesh;
  ArrayOutput arrays(plan, mesh, ArraySettings{.weld = weld_of(weld)});
  const RunReport report = interruptible(cancel, [&] { return execute(plan, {&arrays.sink()}); });
  if (report.cancelled) throw std::logic_error("the run stopped without being interrupted");
  arrays.close();
  return to_numpy(std::move(mesh));
}

// The counts of each generation, whether they are exact (else upper bounds: guards that read the
// face or chance decide during the run), and where chance alone decides, each generation's mean
// faces by size (else None).
py::tuple counts(const Program& program, int generations, const std::string& unmatched) {
  RunArguments arguments;
  arguments.generations = generations;
  arguments.unmatched = unmatched;
  py::list out, means;
  bool exact_counts = true, by_chance = true;
  for (const PredictedCounts& g : predict(program, arguments.settings())) {
    exact_counts = g.exact;
    if (g.overflow) throw py::value_error("the counts pass 2^128 faces, where the library's exact counts end");
    py::dict by_size, mean;
    for (int size = 0; size <= kMaxFaceSize; ++size) {
      if (g.by_size[size]) by_size[py::int_(size)] = exact(g.by_size[size]);
      if (g.expected && g.expected->by_size[size] > 0) mean[py::int_(size)] = g.expected->by_size[size];
    }
    out.append(by_size);
    by_chance &= g.expected.has_value();
    means.append(mean);
  }
  return py::make_tuple(out, exact_counts, by_chance ? py::object(means) : py::none());
}

// The generations of `--stats --format json`.
py::object stats(const Program& program, const RunArguments& arguments) {
  RunSettings settings = arguments.settings();
  std::atomic<bool> cancel{false};
  settings.cancel = &cancel;
  const RunReport report = interruptible(cancel, [&] { return run(program, settings); });
  RunSummary summary;
  summary.generation = settings.generations;
  summary.seconds = report.seconds;
  return python_value(stats_document(program.name(), report.generations, summary)["generations"]);
}

// `--check --format json`'s document, and the text --check prints.
py::object check(const Program& program, int threads) {
  const CheckReport report = check_expectations(program, std::numeric_limits<std::uint64_t>::max(), threads);
  py::object out = python_value(check_document(program.name(), report));
  out["text"] = program.name() + "\n" + report.text(program.name());
  return out;
}

py::object params(const Program& program) { return python_value(parameters_document(program)); }

// The keywords solids and cut sheets share (frame, units, scale, min_feature) into either's settings.
template <typename Settings>
void read_shape(const py::dict& keywords, Settings& s) {
  if (!keywords["frame"].is_none()) s.frame = keywords["frame"].cast<float>();
  const auto units = units_named(keywords["units"].cast<std::string>());
  if (!units) throw py::value_error("units must be \"mm\", \"cm\" or \"m\"");
  s.units = *units;
  s.scale = keywords["scale"].cast<float>();
  s.min_feature_mm = keywords["min_feature"].cast<double>();
}

// Python's keywords of a solid (thickness, base, frame, units, scale, min_feature, ascii_stl), as
// the writers take them; ValueError saying what is wrong.
SolidSettings solid_settings_of(const py::dict& keywords) {
  SolidSettings s;
  if (!keywords["thickness"].is_none()) s.thickness = keywords["thickness"].cast<float>();
  if (!keywords["base"].is_none()) s.base = keywords["base"].cast<float>();
  read_shape(keywords, s);
  s.ascii_stl = keywords["ascii_stl"].cast<bool>();
  if (const std::string problem = solid_settings_problem(s); !problem.empty()) throw py::value_error(problem);
  return s;
}

py::dict report_of(const SolidReport& r, const SolidSettings& s) {
  py::dict d;
  d["shells"] = r.shells;
  d["triangles"] = r.triangles;
  d["degenerate"] = r.degenerate;
  d["frames_whole"] = r.frames_whole;
  d["narrow"] = r.narrow;
  d["volume"] = r.volume;
  d["warnings"] = solid_warnings(r, s);
  return d;
}

// Mesh.solid: the shells of a mesh's faces, as arrays.
py::dict solid(const py::object& positions, const py::object& face_sizes, const py::object& face_corners,
               const py::array_t<bool, py::array::c_style | py::array::forcecast>& whole, const py::dict& keywords) {
  const SolidSettings settings = solid_settings_of(keywords);
  const std::vector<Face> faces = python::faces_of(positions, face_sizes, face_corners);
  std::vector<bool> kept(whole.data(), whole.data() + whole.size());
  Solids made = [&] {
    py::gil_scoped_release release;
    return make_solids(faces, kept, settings);
  }();
  py::dict out;
  const auto n = static_cast<py::ssize_t>(made.positions.size()), m = static_cast<py::ssize_t>(made.triangles.size());
  py::array_t<float> vertices({n, py::ssize_t{3}});
  std::memcpy(vertices.mutable_data(), made.positions.data(), made.positions.size() * sizeof(made.positions[0]));
  py::array_t<std::uint32_t> triangles({m, py::ssize_t{3}});
  std::memcpy(triangles.mutable_data(), made.triangles.data(), made.triangles.size() * sizeof(made.triangles[0]));
  py::array_t<std::uint64_t> face(m);
  std::memcpy(face.mutable_data(), made.face.data(), made.face.size() * sizeof(made.face[0]));
  out["positions"] = vertices;
  out["triangles"] = triangles;
  out["face"] = face;
  out["report"] = report_of(made.report, settings);
  return out;
}

// Python's keywords of a cut sheet (frame, units, scale, min_feature, width, height), as the
// writers take them; ValueError saying what is wrong.
CutSheetSettings cut_sheet_settings_of(const py::dict& keywords) {
  CutSheetSettings s;
  read_shape(keywords, s);
  s.width_mm = keywords["width"].cast<double>();
  s.height_mm = keywords["height"].cast<double>();
  if (const std::string problem = cut_sheet_settings_problem(s); !problem.empty()) throw py::value_error(problem);
  return s;
}

// The run again, into the CLI's writer for the path's format, named as `anygeo-run -o` names it
// (or as --cut-sheet names a cut sheet).
std::string save(const py::object& compiled, const RunArguments& arguments, const std::string& path,
                 const std::string& weld, const std::string& color_by, const py::object& solid,
                 const py::object& cut_sheet) {
  RunSettings settings = arguments.settings();
  settings.statistics = false;
  std::atomic<bool> cancel{false};
  Plan plan = cancellable_plan(compiled, std::move(settings), cancel);
  WriterSettings w = output_settings(plan);
  w.weld = weld_of(weld);
  w.color_by = parse_color_by(color_by);
  if (!solid.is_none()) w.solid = solid_settings_of(solid.cast<py::dict>());
  if (!cut_sheet.is_none()) w.cut_sheet = cut_sheet_settings_of(cut_sheet.cast<py::dict>());
  Writer writer(path, plan, std::move(w));
  const RunReport report = interruptible(cancel, [&] { return execute(plan, {&writer.sink()}); });
  if (report.cancelled) return {};
  writer.commit();
  return writer.summary();
}

py::bytes png(const py::object& compiled, const RunArguments& arguments, const std::string& color_by) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      fmt::format("anygeo-{}-{}.png", ::getpid(), static_cast<const void*>(compiled.ptr()));
  save(compiled, arguments, path.string(), "unit", color_by, py::none(), py::none());
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  std::filesystem::remove(path);
  return py::bytes(bytes.str());
}

}  // namespace
}  // namespace anygeo::python

PYBIND11_MODULE(_native, m) {
  using namespace anygeo;
  using namespace anygeo::python;
  m.doc() = "anygeo's library API; use the package `anygeo`, which wraps it.";

  py::register_exception<FaceLimitError>(m, "FaceLimitError", PyExc_ValueError).attr("__doc__") =
      "A run whose last generation would hold more faces than its max_faces, refused before any work.";

  py::class_<Program>(m, "Program")
      .def_property_readonly("name", &Program::name)
      .def_property_readonly("rule_names", &Program::rule_names)
      .def_property_readonly("materials", &Program::material_names)
      .def("disassemble", [](const Program& p) { return disassemble(p); });

  py::class_<Facade>(m, "Facade")
      .def_property_readonly("name", &Facade::name)
      .def_property_readonly("rule_names", &Facade::rule_names)
      .def_property_readonly("materials", &Facade::material_names)
      .def("panels", [](const Facade& f) {
        const Plan plan = anygeo::plan(f, RunSettings{});
        py::list out;
        for (const FacadePanelInfo& p : plan.panels()) {
          py::dict d;
          d["file"] = p.file;
          d["generation"] = p.generation;
          d["faces"] = exact(p.faces);
          d["corners"] = exact(p.corners);
          d["exact"] = p.exact;
          out.append(d);
        }
        return py::make_tuple(out, plan.generation());
      });

  py::class_<RunArguments>(m, "RunArguments")
      .def(py::init(&run_arguments), py::arg("generations"), py::arg("start"), py::arg("frame"), py::arg("direction"),
           py::arg("unmatched"), py::arg("threads"), py::arg("max_faces"), py::arg("seed"))
      .def_readonly("generations", &RunArguments::generations);

  m.def("compile_file", [](const std::string& path, const std::map<std::string, float>& defines) {
    return compiled(compile_file(path, overrides(defines)), path);
  });
  m.def("compile_text", [](const std::string& name, std::string text, const std::map<std::string, float>& defines) {
    return compiled(compile_text(name, std::move(text), overrides(defines)), name);
  });
  m.def("compile_facade_file", [](const std::string& path, const std::map<std::string, float>& defines) {
    return compiled(compile_facade_file(path, overrides(defines)), path);
  });
  m.def("is_facade_file", &is_facade_file);
  m.def("run", &run_mesh);
  m.def("counts", &counts);
  m.def("stats", &stats);
  m.def("check", &check);
  m.def("params", &params);
  m.def("save", &save);
  m.def("solid", &solid);
  m.def("png", &png);

  py::class_<MeshStream>(m, "MeshStream")
      .def(py::init([](const py::object& compiled, const RunArguments& arguments, const std::string& weld,
                       std::size_t chunk_faces) {
        return std::make_unique<MeshStream>(runnable_of(compiled), arguments.settings(), weld_of(weld), chunk_faces);
      }))
      .def("next", &MeshStream::next)
      .def("close", [](MeshStream& s) {
        py::gil_scoped_release release;
        s.close();
      });
}
