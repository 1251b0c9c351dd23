// anygeo's public API: everything a front end does with rule files, in one header. The command
// line, the benchmarks and the fuzz targets include only this (a test holds them to it), and so
// will the studio and the Python module.
//
//   Compilation<Program> c = compile_file("rules/q12_t9_p2_o10.rules");
//   if (!c.value) { std::fputs(c.text.c_str(), stderr); return 1; }
//   Plan p = plan(*c.value, RunSettings{.generations = 6, .max_faces = 10'000'000});
//   if (p.refusal()) { std::fputs(p.refusal()->what(), stderr); return 1; }
//   Writer obj("g6.obj", p, WriterSettings{});
//   RunReport r = execute(p, {&obj.sink()});
//   obj.commit();
//
// Compiling gives a program or structured diagnostics (which also render as the command line
// prints them). A plan decides a run before any face is made: the start shape (the program's own
// or a mesh, in world or face frames; a facade's panels), the counts, the face limit's verdict,
// the files' sizes. Executing it goes through one pipeline: the scheduler over the bytecode VM,
// progress, cancellation, and statistics gathered beside the outputs.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "compiler/diagnostics.hpp"
#include "io/array_mesh_sink.hpp"  // MeshArrays: the last generation in memory (the Python module's meshes)
#include "io/atomic_file.hpp"      // AtomicFile::remove_temporaries_on_signals, for main()
#include "io/colors.hpp"
#include "io/mesh_reader.hpp"  // read_mesh: the faces of an OBJ or PLY, for RunSettings::start
#include "io/mesh_sink.hpp"
#include "io/number_format.hpp"
#include "io/part_manifest.hpp"
#include "io/part_merge.hpp"  // merge_parts: a split run's parts joined into its file
#include "io/picture.hpp"
#include "io/projection.hpp"
#include "io/zip_archive.hpp"  // write_zip: an OBJ and its .mtl in one download (the studio's)
#include "program/bytecode.hpp"
#include "program/face_sizes.hpp"
#include "program/param_override.hpp"
#include "program/source.hpp"
#include "runtime/expander.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/face_measures.hpp"  // measure_faces: each face's area and jaggedness, as --stats sees them
#include "runtime/run_part.hpp"
#include "runtime/sink.hpp"
#include "runtime/stats.hpp"

namespace anygeo {

// ---- Compiling -------------------------------------------------------------------------------

// A rule file compiled. Cheap to copy; it keeps the files it was compiled from (imports too),
// which its expectations point into.
class Program {
 public:
  const Subdivision& subdivision() const;
  const std::string& name() const { return subdivision().source_name; }
  // By rule index: the rule recorded in every face.
  std::vector<std::string> rule_names() const;
  // By material index (0 is "", none): what WriterSettings::materials takes. Empty where no face
  // names a material, and the files then say nothing of materials.
  std::vector<std::string> material_names() const;

  struct State;
  explicit Program(std::shared_ptr<const State> state) : state_(std::move(state)) {}

 private:
  std::shared_ptr<const State> state_;
};

// A `.facade` file compiled: panels of subdivisions, each with its generation and placement.
class Facade {
 public:
  std::size_t panel_count() const;
  std::size_t subdivision_count() const;
  const std::string& name() const;
  // Every panel's rules in one table, named after their files ("q3_t5.Q3"): the rules in the output.
  const std::vector<std::string>& rule_names() const;
  // Every panel's materials, merged by name, as Program::material_names gives one program's.
  const std::vector<std::string>& material_names() const;

  struct State;
  explicit Facade(std::shared_ptr<const State> state) : state_(std::move(state)) {}
  const State& state() const { return *state_; }

 private:
  std::shared_ptr<const State> state_;
};

template <typename T>
struct Compilation {
  std::optional<T> value;                     // nothing when any error was reported
  std::vector<DiagnosticRecord> diagnostics;  // errors, warnings and their notes, in order
  std::string text;                           // the same, as printed: file:line:col, the line, a caret
  std::size_t errors = 0;
};

// Throws std::runtime_error when the file cannot be read at all; everything wrong inside it is a
// diagnostic. Imports are read relative to the importing file, through `read` where given.
Compilation<Program> compile_file(const std::string& path, const std::vector<ParamOverride>& defines = {});
Compilation<Program> compile_text(const std::string& name, std::string text,
                                  const std::vector<ParamOverride>& defines = {},
                                  const SourceReader& read = Source::read_file);
Compilation<Facade> compile_facade_file(const std::string& path, const std::vector<ParamOverride>& defines = {});
Compilation<Facade> compile_facade_text(const std::string& name, std::string text,
                                        const std::vector<ParamOverride>& defines = {},
                                        const SourceReader& read = Source::read_file,
                                        const MeshReader& meshes = read_mesh);
bool is_facade_file(const std::string& path);

// A program from a subdivision made or changed in code (a test's, a generator's).
Program make_program(Subdivision subdivision);

// `--dump`: each rule's bytecode, as `luac -l` prints it.
std::string disassemble(const Program& program);

// ---- Running ---------------------------------------------------------------------------------

// Where the start faces are subdivided: in world coordinates (the seed's z is the relief), each in
// its own frame (relief along the face's normal), or in one frame whose z runs along a direction.
enum class StartFrame { world, face, direction };

// Face batches are applied a rule by an expander: the bytecode VM unless a caller (a benchmark's
// hand-written kernel) brings its own.
using KernelFactory = std::function<std::unique_ptr<Expander>(const Subdivision&)>;

struct RunSettings {
  int generations = 0;
  Unmatched unmatched = Unmatched::keep;
  int threads = 0;  // 0: all cores
  int units_per_task = 1;
  // A run whose last generation would hold more faces is refused before any work (FaceLimitError).
  std::uint64_t max_faces = std::numeric_limits<std::uint64_t>::max();
  // Statistics are gathered beside the output (RunReport::generations): counts by size always,
  // the seed's area, perimeter and jaggedness when `measure`. A benchmark timing only the rules
  // turns them off and brings a sink of its own.
  bool statistics = true;
  bool measure = true;
  std::optional<std::vector<Face>> start{};  // instead of the program's start shape (a mesh's faces)
  StartFrame frame = StartFrame::world;
  std::array<double, 3> direction{0, 0, 1};  // for StartFrame::direction
  // Called from one thread with the faces of the last generation delivered so far, and the total:
  // the count where it is exact; where guards decide it in the run, an estimate that starts at the
  // mean over seeds where chance alone decides (PredictedCounts::expected), else at the bound, and
  // follows the run (the faces delivered over the share of the units that made them),
  // never below `done` nor above the bound, and `done` itself at the end.
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
  // Set from any thread to stop the run; it then stops within a task (a few milliseconds).
  const std::atomic<bool>* cancel = nullptr;
  KernelFactory kernel;
  // Only the part's slice of the run's units of work, and the faces the generator makes on the
  // way to them: the parts' outputs and statistics, merged, are the whole run's.
  RunPart part{};
  // What `random` draws from (`--seed`): the same seed gives the same output, another seed another.
  std::uint64_t seed = 0;
};

// A run refused before any work: its last generation would hold more faces than
// RunSettings::max_faces.
class FaceLimitError : public std::runtime_error {
 public:
  FaceLimitError(std::string subject, Count faces, std::uint64_t limit, bool bound = false,
                 std::optional<double> expected = std::nullopt);
  std::string subject;  // "generation 10", "the facade"
  Count faces;          // ~Count(0): more than 2^128
  std::uint64_t limit;
  bool bound;                      // `faces` is an upper bound: guards decide in the run how many there are
  std::optional<double> expected;  // where chance alone decides: the mean over seeds of the faces
};

// Each panel of a facade, in the order its run delivers them (its faces' root is the panel's
// index), with the counts of its last generation: what a front end lays out before the run.
struct FacadePanelInfo {
  std::string file;  // the rule file it subdivides with
  int generation = 0;
  Count faces = 0, corners = 0;
  bool exact = true;  // false: faces and corners are upper bounds (guards decide in the run)
};

enum class Format { none, obj, ply, dxf, glb, svg, png };
// By the file's extension; throws std::runtime_error, listing the formats, for one it does not know.
Format format_of(const std::string& path);
const char* format_name(Format format);
// Bytes per corner of Subdivision 43 at generation 5 to 10, measured: enough to say "about".
double bytes_per_corner(Format format);

// The size of the file a format would write, by the corners it will hold.
struct FileSize {
  double bytes = 0;                      // at most, where the counts are bounds
  std::optional<double> expected_bytes;  // where chance alone decides: by the mean over seeds
};

// A run decided before any face is made, as a prepared statement is: the start (the program's
// shape or a mesh, in its frames; a facade's panels), the counts of every generation (exact, or
// bound and mean), the face limit's verdict, the sizes of the files it would write, its rule and
// material tables. Counts are predicted here, once; execute() and the scheduler read them. A plan
// executes again and again, keeping a rule file's buffers between runs (fresh pages are slow): a
// live view that redraws, a benchmark.
class Plan {
 public:
  Plan(Plan&&) noexcept;
  Plan& operator=(Plan&&) noexcept;
  ~Plan();

  const std::string& name() const;  // the rule file or facade, as compiled
  bool is_facade() const;
  // The generation of the output: the run's last, or a facade's deepest panel's, whose label
  // every panel's faces carry so that one file holds them all.
  int generation() const;
  // The last generation's faces and corners by size (a facade's: its panels', added up).
  const PredictedCounts& counts() const;
  // A rule file's generations 0 .. `last` (the run's own last generation where negative), from
  // the counts the plan predicted (as deep as the scheduler's stages reach, at least 16
  // generations) or, past them, predicted now; empty for a facade (its panels differ).
  std::vector<PredictedCounts> counts_by_generation(int last = -1) const;
  const std::vector<FacadePanelInfo>& panels() const;  // empty for a rule file
  // The settings' face limit passed: what execute() throws. A front end says it before it
  // opens a file.
  const FaceLimitError* refusal() const;
  FileSize file_size(Format format) const;
  // The faces and corners an unwelded PLY is written in place by: where the counts are exact and
  // the run is whole, not a part.
  std::optional<MeshCounts> mesh() const;
  // By rule index: the rule recorded in every face ("q3_t5.Q3" for a facade's).
  const std::vector<std::string>& rule_names() const;
  // By material index (0 is "", none); empty where no face names one.
  const std::vector<std::string>& material_names() const;
  // What a picture is headed with: "rules/x.rules, generation 6, 33,560 faces",
  // "crown.facade: 12 panels, 40,272 faces" (the bound where guards decide).
  std::string title() const;
  const RunSettings& settings() const;
  // The units of work of the settings' part, of the run's (a rule file's).
  PartSlice slice() const;

  struct State;
  explicit Plan(std::unique_ptr<State> state);
  State& state() const { return *state_; }

 private:
  std::unique_ptr<State> state_;
};

// Throws std::runtime_error for a generation past kMaxRunGenerations (predict() counts any); a
// run past the face limit is planned, with its refusal().
Plan plan(const Program& program, RunSettings settings);
// `generations`, `start`, `frame` and `part` of the settings do not apply: each panel has its own.
Plan plan(const Facade& facade, const RunSettings& settings);

struct RunReport {
  // 0 .. the last, with the processor time per generation; none without RunSettings::statistics
  // nor for a facade (its panels' generations differ).
  std::vector<GenerationStats> generations;
  // The last generation's faces (a facade's: every panel's last), statistics or not.
  std::uint64_t faces = 0;
  std::array<std::uint64_t, kMaxFaceSize + 1> faces_by_size{};
  double seconds = 0;      // wall clock
  bool cancelled = false;  // the outputs then hold part of the run: do not commit them
};

// Runs the plan into every output at once (null ones are skipped; none: statistics only; a
// Writer's sink, arrays in memory, a caller's own). Throws the plan's FaceLimitError.
RunReport execute(Plan& plan, std::initializer_list<Sink*> outputs = {});

// plan, then execute, for a run made once.
RunReport run(const Program& program, const RunSettings& settings, Sink* output = nullptr);
RunReport run(const Facade& facade, const RunSettings& settings, Sink* output = nullptr);

// Faces by size of every generation up to `generations`, without running: exactly, or where
// faces choose by their geometry, at most so many (PredictedCounts::exact). Any generation: the
// counts stop at 2^128 (PredictedCounts::overflow).
std::vector<PredictedCounts> predict(const Program& program, const RunSettings& settings);

// ---- Writing ---------------------------------------------------------------------------------

struct WriterSettings {
  Weld weld = Weld::unit;
  std::optional<MeshCounts> predicted;  // Plan::mesh(): lets an unwelded PLY write in place
  ColorBy color_by = ColorBy::size;
  View view{25, 30, false};
  PictureStyle picture;  // its title heads pictures
  bool outlines = true;  // DXF's LINE entities
  std::string comment;   // OBJ and PLY
  // Program::material_names() (or the facade's): OBJ's usemtl and .mtl, glTF's materials, DXF's
  // layers, PLY's material property, --color-by material. Empty: none of them.
  std::vector<std::string> materials;
};

// The file of one generation, whatever its format: opened at once (an unwritable path fails before
// any work), fed as a sink, then committed (written whole, or not at all).
class Writer {
 public:
  // The file of the plan's output: its rules, generation, materials and predicted mesh.
  Writer(const std::string& path, const Plan& plan, WriterSettings settings);
  // Of faces that no plan made (a caller's own): as they say.
  Writer(const std::string& path, std::vector<std::string> rule_names, int generation, WriterSettings settings);
  ~Writer();
  Sink& sink();
  void commit();
  // "wrote g6.obj: 33560 faces, 78569 vertices"
  std::string summary() const;
  // Fills in what a part's manifest says of its file: format, counts, comment, settings.
  void describe(PartManifest& manifest) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Generations first..last, each run on its own, drawn side by side into a PNG.
void write_contact_sheet(const Program& program, const RunSettings& settings, int first, int last,
                         const std::string& path, const WriterSettings& writer);
// Variants of a rule file (compiled with different parameters), each run to settings.generations
// and drawn side by side into a PNG, each tile under its label ("w1 = 0.4").
struct SheetVariant {
  Program program;
  std::string label;
};
void write_contact_sheet(const std::vector<SheetVariant>& variants, const RunSettings& settings,
                         const std::string& path, const WriterSettings& writer);

// ---- Splitting a run across machines ---------------------------------------------------------
//
//   anygeo-run FILE -g 9 --part 2/4 -o g9.2.ply     (on each machine, K = 1 .. 4)
//   anygeo-merge g9.ply g9.1.ply g9.2.ply g9.3.ply g9.4.ply
//
// Each part writes its file and, beside it, its manifest (FILE.part: io/part_manifest.hpp), which
// merge_parts (io/part_merge.hpp) reads to join the files into the one the whole run writes.

// "K/N", as --part takes it; throws std::invalid_argument saying what is wrong.
RunPart parse_part(const std::string& text);
// The manifest of a part that `plan` ran (with `report`) into `writer`'s file (none: statistics
// only). `file` is the rule file as named; `run` describes the run to people:
// "rules/q3_t5.rules, generation 9, -D w=0.3".
PartManifest part_manifest(const Plan& plan, const RunReport& report, const Writer* writer, std::string file,
                           std::string run);

// ---- Checking --------------------------------------------------------------------------------

struct ExpectationResult {
  std::string label;                       // "rule Q12 (lib/q12.rules)", "generation 2"
  std::string expected;                    // "4 triangles, 1 octagon, 12 nodes, tiles"
  std::vector<DiagnosticRecord> failures;  // each at the count it belies
  std::string failures_text;               // the same, as printed
  bool passed() const { return failures.empty(); }
};

struct CheckReport {
  std::vector<ExpectationResult> results;  // rule blocks, then generation blocks
  std::size_t passed() const;
  std::size_t failed() const;
  // As `--check` prints it under the file's name: a line per block, the failures under it, then
  // the tally, which names `file`.
  std::string text(const std::string& file) const;
};

// Verifies the program's `expect` blocks: each rule block on one regular polygon (its guard aside),
// the generation blocks in one run, of `seed` where rules draw chances. Throws FaceLimitError when a generation they
// name exceeds `max_faces`.
CheckReport check_expectations(const Program& program, std::uint64_t max_faces, int threads = 0,
                               std::uint64_t seed = 0);

}  // namespace anygeo
