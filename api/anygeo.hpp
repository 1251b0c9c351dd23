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
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace anygeo {

// ---- The vocabulary ---------------------------------------------------------------------------
//
// The value types below are the library's own: every layer inside speaks them too (as Lua's
// internals include lua.h), so nothing is converted at this boundary. The internal ones (the
// bytecode, the face batches, the sinks a run feeds) are only named here, never opened.

struct Subdivision;  // a compiled rule file's bytecode (program/bytecode.hpp)
class Sink;          // where a run's faces go, batch by batch (runtime/sink.hpp)
class Expander;      // what applies a rule to a batch: the VM, or a benchmark's hand-written kernel

// The runtime keeps one face batch per polygon size in every generation, indexed by size; 64
// corners is far beyond any rule in the seed's catalog (octagons at most) and keeps that table small.
inline constexpr int kMaxFaceSize = 64;
// Faces are polygons: fewer than three corners enclose nothing.
inline constexpr int kMinFaceSize = 3;
// Runs count faces in 64 bits; Subdivision 43 passes 2^64 at generation 26.
inline constexpr int kMaxRunGenerations = 24;
// The rule of a start face: no rule made it.
inline constexpr std::uint32_t kStartShape = 0xFFFFFFFF;

// The material of a start face, and of every face no rule gave one: the writers' default.
inline constexpr std::uint32_t kNoMaterial = 0;

// A face outside a run: its corners in order, each x, y, z in float32 as the seed computes them.
using Face = std::vector<std::array<float, 3>>;

// A parameter's value set from outside its file: `-D w1=0.5` on the command line, an import's or
// a facade panel's argument. It replaces the default in the file's own `param` statement.
struct ParamOverride {
  std::string name;
  float value;
};

// The text of a file that another names (an import, a facade's subdivision); throws
// std::runtime_error saying why it cannot. Tests and in-memory front ends (an editor's unsaved
// buffers) read from elsewhere than the disk.
using SourceReader = std::function<std::string(const std::string& path)>;
// The faces of a mesh file (a facade's `mesh`); throws std::runtime_error saying why it cannot.
using MeshReader = std::function<std::vector<Face>(const std::string& path)>;

// Faces that no rule takes: carried into the next generation unchanged (the default), or dropped,
// as the seed's sketch does. A face labelled `keep` is carried whatever this says.
enum class Unmatched { keep, drop };

// ---- Diagnostics -------------------------------------------------------------------------------

enum class Severity { error, warning, note };

struct SourceLocation {
  std::string file;
  std::size_t line = 0, column = 0;  // 1-based, as editors show them
};

// A diagnostic as data, for front ends that place it themselves (an editor's squiggle, a
// Python exception): notes belong to the error or warning before them, and a file brought in by
// imports carries the chain of imports, innermost first.
// An edit that mends what a diagnostic reports, as clang's fix-its: on one line, the text from
// column to end_column (past it) replaced, or inserted where they are equal. An editor's quick fix.
struct FixRecord {
  std::string title;  // "change 'ab' to 'ab1'"
  SourceLocation at;
  std::size_t end_column = 0;
  std::string replacement;
};

struct DiagnosticRecord {
  Severity severity = Severity::error;
  SourceLocation at;                      // line 0: about the file as a whole
  std::optional<std::size_t> end_column;  // past the word or number the diagnostic points at
  std::string message;
  std::vector<DiagnosticRecord> notes;
  std::vector<SourceLocation> imported_from;
  std::vector<FixRecord> fixes;  // in the file of `at`
};

// ---- Counts ------------------------------------------------------------------------------------

// Faces counted without running, exact to about 3.4e38 (Subdivision 43 passes 2^64 at generation 26).
__extension__ typedef unsigned __int128 Count;

// Counts' mean over seeds: by size, in all, and their corners.
struct ExpectedCounts {
  std::array<double, kMaxFaceSize + 1> by_size{};
  double faces = 0;
  double corners = 0;
};

// One generation's faces by size, predicted (runtime/face_counts.hpp says how).
struct PredictedCounts {
  std::array<Count, kMaxFaceSize + 1> by_size{};
  Count faces = 0;
  Count corners = 0;
  bool overflow = false;  // the true counts exceed 128 bits; the numbers above are meaningless
  bool exact = true;      // false: the numbers above are upper bounds, the run's depend on the geometry
  // Some face may have been carried into this generation, or an earlier one, as it was: kept for
  // good, or taken by no rule (of a size without one, or refused by every guard it was offered)
  // where unmatched faces are kept.
  bool carried = false;
  // The mean over seeds of the faces, as each face's rule is chosen with the probability its guards
  // hold: where the counts are bounds because of chance alone (every guard that decides reads no
  // more than `random`, `generation` and constants), and the counts themselves where exact. Absent
  // where a guard reads the face.
  std::optional<ExpectedCounts> expected;
};

// The last generation's faces and corners, where known before the run.
struct MeshCounts {
  std::uint64_t faces = 0, corners = 0;
};

// ---- Statistics --------------------------------------------------------------------------------

// A running minimum or maximum (the seed's getMinMaxValues) as the function it is of the value
// before the faces it saw: the identity (none), the seed's min or max with `value`, or the
// constant `value` (after a NaN). Such functions compose, so the parts of a run split across
// machines combine into the very figures one sequential run gives (runtime/seed_fold.hpp).
struct ExtremeFold {
  enum class Kind : std::uint8_t { identity, monotone, constant };
  Kind kind = Kind::identity;
  float value = 0;
};

struct StatsFolds {
  ExtremeFold min_area, min_perimeter, min_jaggedness;
  ExtremeFold max_area, max_perimeter, max_jaggedness;
};

// `--stats`, per generation: faces by size, corners, the seed's cumulative node count (allNodes)
// and its extremes of area, perimeter and jaggedness (= perimeter / area).
struct GenerationStats {
  std::array<std::uint64_t, kMaxFaceSize + 1> faces_by_size{};
  std::uint64_t faces = 0;
  std::uint64_t corners = 0;
  std::uint64_t all_nodes = 0;
  float min_area = 0, max_area = 0;
  float min_perimeter = 0, max_perimeter = 0;
  float min_jaggedness = 0, max_jaggedness = 0;
  // Processor seconds making the generation, summed over threads; the last generation's include
  // measuring its faces, which happens as they are made, while they are in cache.
  double seconds = 0;
  // Faces with a NaN or infinite coordinate (a rule dividing by zero on a degenerate face, say):
  // kept, with IEEE arithmetic's results, and counted here, by the rule that made them.
  std::uint64_t non_finite = 0;
  std::vector<std::uint64_t> non_finite_by_rule;  // by rule index, then the start shape
  StatsFolds folds;                               // what the extremes above are read from
};

// ---- A generation's faces in memory -------------------------------------------------------------

// Fresh pages are slow to touch here: a mesh's arrays of generation 9 (320 MB) took 85,000 page
// faults and 0.3 s of the kernel's time in 4 kB pages. So large arrays are asked for in huge pages
// (2 MB, where the kernel gives them on request), and resize() leaves new elements uninitialised:
// each page is touched once, by the thread that fills it, instead of first zeroed on one thread.
void* allocate_large(std::size_t bytes);
void free_large(void* p, std::size_t bytes) noexcept;
inline constexpr std::size_t kLargeArrayBytes = std::size_t(4) << 20;

template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n * sizeof(T) < kLargeArrayBytes) return std::allocator<T>::allocate(n);
    return static_cast<T*>(allocate_large(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kLargeArrayBytes) return std::allocator<T>::deallocate(p, n);
    free_large(p, n * sizeof(T));
  }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <typename T>
using MeshArray = std::vector<T, UninitialisedAllocator<T>>;

// The one record of a generation's faces as columns, which the Python module's arrays and the
// studio's page are made of: the vertices, each face's size and corners, and per face what the
// writers record of it. Faces are in the files' order; a facade's face's root is its panel.
struct MeshArrays {
  MeshArray<std::array<float, 3>> positions;  // welded vertices, or (unindexed) every face's corners in order
  MeshArray<std::uint8_t> face_sizes;
  MeshArray<std::uint32_t> face_corners;    // 0-based into the positions of every chunk so far; empty unindexed
  MeshArray<std::uint64_t> face_starts;     // each face's first entry in this chunk's face_corners; empty unindexed
  MeshArray<std::uint32_t> rule, root;      // per face: its rule (kStartShape for a start face), its start face
  MeshArray<std::uint32_t> material;        // per face, by material index (kNoMaterial where the program has none)
  MeshArray<std::uint8_t> generation_made;  // per face, the generation it was made in (a kept face's is earlier)
  MeshArray<float> area, jaggedness;        // per face, the seed's getArea and getJaggedness, where measured
};

// ---- Compiling -------------------------------------------------------------------------------

// A rule file compiled. Cheap to copy; it keeps the files it was compiled from (imports too),
// which its expectations point into.
class Program {
 public:
  const std::string& name() const;
  // By rule index: the rule recorded in every face.
  std::vector<std::string> rule_names() const;
  // By material index (0 is "", none): what WriterSettings::materials takes. Empty where no face
  // names a material, and the files then say nothing of materials.
  std::vector<std::string> material_names() const;
  // Whether some rule draws `random`: then RunSettings::seed chooses among the file's variants.
  bool uses_chance() const;
  // The bytecode, for the runtime's plugins (a benchmark's hand-written kernel); opaque here.
  const Subdivision& subdivision() const;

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
  // Whether some panel's rules draw `random`, as Program::uses_chance.
  bool uses_chance() const;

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
// diagnostic. Imports are read relative to the importing file, through `read` where given (else
// from the disk), and a facade's meshes through `meshes` (else read_mesh).
Compilation<Program> compile_file(const std::string& path, const std::vector<ParamOverride>& defines = {});
Compilation<Program> compile_text(const std::string& name, std::string text,
                                  const std::vector<ParamOverride>& defines = {}, const SourceReader& read = {});
Compilation<Facade> compile_facade_file(const std::string& path, const std::vector<ParamOverride>& defines = {});
Compilation<Facade> compile_facade_text(const std::string& name, std::string text,
                                        const std::vector<ParamOverride>& defines = {}, const SourceReader& read = {},
                                        const MeshReader& meshes = {});
bool is_facade_file(const std::string& path);

// ---- Analysis: what an editor shows of a rule file ---------------------------------------------

// Every name a rule file and the files it imports define, where, and every place it is used: what
// go to definition, find references and rename answer from. Made by the compile itself, so that
// a name means in the editor what it means in a run. Facades are not analysed yet.
enum class SymbolKind { param, rule, corner, node, let, loop };
const char* symbol_kind_name(SymbolKind kind);

// A name as written: its file, line, column and the column past it (1-based, in bytes).
struct SymbolPlace {
  std::string file;
  std::size_t line = 0, column = 0, end_column = 0;
};

struct SymbolRecord {
  std::string name;
  SymbolKind kind;
  SymbolPlace definition;
  std::vector<SymbolPlace> uses;  // by file name, line and column
  // One line for a hover: the declaration as written on one line ("node ab1 = edge(A, B, w1) + s"),
  // with a parameter's value where an override or an import's argument sets it ("..., here 0.5"), a
  // let's where it is known before the run; a corner's rule; a rule's corners and expectations.
  std::string detail;
};

struct Analysis {
  // The compile that found the names, as compile_text gives it: the program where there are no
  // errors, the diagnostics and their text. A front end that runs the file runs this program, so
  // that what it shows and what it runs come from one reading of the files.
  Compilation<Program> compiled;
  // Those defined before the first error stopped a check, where there are errors: a file being
  // typed still has its names.
  std::vector<SymbolRecord> symbols;
};

// `text` as the file `name`, its imports read as compile_text reads them.
Analysis analyze(const std::string& name, std::string text, const std::vector<ParamOverride>& defines = {},
                 const SourceReader& read = {});

// ---- Formatting: the one layout of a rule file -------------------------------------------------

// A rule file laid out as anygeo-fmt and the language server write it (docs/language.md#layout):
// comments kept where they were, every other token as it was, in order (so the meaning cannot
// change), and laying it out again changes nothing. A file with syntax errors is not laid out:
// its diagnostics say why.
struct Formatting {
  std::optional<std::string> text;
  std::vector<DiagnosticRecord> diagnostics;
  std::string diagnostics_text;  // the same, as printed
};
Formatting format_rule_text(const std::string& name, const std::string& text);

// The language's own words, for an editor's completion and hover: the keywords, the node
// constructions, the functions of scalar expressions and the per-face values, each with how it is
// written and one line of what it means. In the order a reference lists them.
enum class WordKind { keyword, construction, function, face_value };
struct LanguageWord {
  std::string_view name;
  WordKind kind;
  std::string_view written;  // "edge(N, M, w)"
  std::string_view meaning;  // "w*N + (1-w)*M per coordinate, as the seed writes it"
};
const std::vector<LanguageWord>& language_words();

// A program from a subdivision made or changed in code (a test's, a benchmark's variant).
Program make_program(Subdivision subdivision);

// `--dump`: each rule's bytecode, as `luac -l` prints it.
std::string disassemble(const Program& program);

// ---- Running ---------------------------------------------------------------------------------

// Where the start faces are subdivided: in world coordinates (the seed's z is the relief), each in
// its own frame (relief along the face's normal), or in one frame whose z runs along a direction.
enum class StartFrame { world, face, direction };

// A run split across machines: part K of N does the K-th of N contiguous slices of the run's
// units of work, or of a sweep's variants. The whole run is part 1 of 1.
struct RunPart {
  int index = 1;  // 1-based
  int count = 1;
};
// Items [begin, end) of `total`: the part's contiguous slice, the same for every thread count.
struct PartSlice {
  std::uint64_t begin = 0, end = 0, total = 0;
};
// Throws std::invalid_argument unless 1 <= index <= count.
PartSlice slice_of(RunPart part, std::uint64_t total);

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
  std::function<void(std::uint64_t done, std::uint64_t total)> progress{};
  // Set from any thread to stop the run; it then stops within a task (a few milliseconds).
  const std::atomic<bool>* cancel = nullptr;
  KernelFactory kernel{};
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

enum class Format { none, obj, ply, dxf, glb, svg, png, stl, threemf };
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

// Welding (making bit-identical corners one vertex) is a choice of cost:
//   unit   (the default) welds within each unit of work, the subtree of one face a stage above
//          the last generation (a few thousand faces), in parallel; a vertex on the border
//          between two units is written once for each.
//   global welds across the whole mesh, every shared corner written once, on one thread, with a
//          hash table of every vertex (48 bytes each).
//   none   writes every face's corners as vertices of their own: the vertex count is the corner
//          count, known in advance.
// Whichever, the file is the same for every thread count and task size.
enum class Weld { unit, global, none };
// "unit", "global", "none": as the command line, the Python module and part manifests spell them.
const char* weld_name(Weld weld);
std::optional<Weld> weld_named(std::string_view name);

// `--color-by`: a colour per face and the legend that explains it. Categories get a qualitative
// palette; area and jaggedness, which span orders of magnitude, a perceptual ramp on a log scale.
enum class ColorBy { size, generation, rule, material, area, jaggedness };
// Parses "size", "rule", ...; throws std::runtime_error naming the choices.
ColorBy parse_color_by(const std::string& name);

// How a picture sees the faces: rotated by azimuth (about the vertical axis) and elevation
// (about the horizontal), orthographic or in perspective. Azimuth 0, elevation 0 is the front
// elevation: the facade's xy plane, its relief (z) towards the viewer.
struct View {
  float azimuth = 0, elevation = 0;  // degrees
  bool perspective = false;
};

struct PictureStyle {
  int width = 1600, height = 1200;
  bool night = false;  // the seed's dark night view, else white as in the seed
  bool outlines = true;
  std::string title;  // written under the picture
  // The title ends ", N faces" with the count of the faces drawn: a run whose faces choose by
  // their geometry or by chance knows its count only once it has run.
  bool count_in_title = false;
};

// ---- Solids: what a printer and a laser cutter take -----------------------------------------
//
// STL and 3MF hold closed shells, one per face of the output (each face its own shell: the seed's
// shift lifts a face's new nodes by its own first corner, so neighbours do not meet edge to edge
// and no exact stitching joins them; docs/decisions.md says what a slicer makes of that).
enum class Units { mm, cm, m };
// "mm", "cm", "m"; std::nullopt for any other name.
std::optional<Units> units_named(std::string_view name);
const char* units_name(Units units);
double millimetres_per_unit(Units units);

struct SolidSettings {
  // Lengths are the file's, after `scale`: the shell's depth behind each face, against its normal,
  // so that the face the rule made stays the visible front, bit for bit (at scale 1).
  float thickness = 0;
  // The back on the plane z = base instead (a relief plate whose back is flat): the shell reaches
  // from each face straight down (or up) to it.
  std::optional<float> base;
  // Each face a frame: the ring between its outline and the outline shrunk towards the face's
  // centroid, at least this wide, its opening through. Faces a `keep` carried over from an
  // earlier generation stay whole.
  std::optional<float> frame;
  float scale = 1;  // every coordinate times this
  Units units = Units::mm;
  // Walls, frames and faces narrower than this many millimetres (a common nozzle) are counted in a
  // warning.
  double min_feature_mm = 0.4;
  bool ascii_stl = false;  // STL as text (what admesh and PrusaSlicer here read) instead of binary
};
// What is wrong with the settings ("the thickness must be more than 0, got -1"), or empty.
std::string solid_settings_problem(const SolidSettings& solid);

// What a solid's writer made, and what it left out.
struct SolidReport {
  std::uint64_t shells = 0, triangles = 0;
  std::uint64_t degenerate = 0;        // faces skipped: no area, collinear or repeated corners, crossing edges
  std::uint64_t frames_whole = 0;      // frames that would vanish or cross themselves, written whole
  std::uint64_t narrow = 0;            // faces, frames or openings narrower than the minimum feature
  double volume = 0;                   // in the file's units, cubed: every shell's, added up
  std::array<float, 3> low{}, high{};  // the bounding box of what was written
};
// The warnings a designer reads of it: "3 faces of no area were left out", one line each.
std::vector<std::string> solid_warnings(const SolidReport& report, const SolidSettings& solid);
// What a run or a merge says it wrote: "wrote g.stl: 1028 shells, 11152 triangles, 0.031 mm^3".
std::string solid_summary(const std::string& path, const SolidReport& report, const SolidSettings& solid);

// The shells an STL or a 3MF holds of these faces, in memory, made as the writers make them: what a
// front end with arrays of its own shows or hands on (Python's mesh.solid). `whole`, by face
// (empty: none), marks those a frame leaves whole (faces carried from an earlier generation).
// Throws std::invalid_argument for settings solid_settings_problem refuses.
struct Solids {
  std::vector<std::array<float, 3>> positions;          // each shell's own vertices, shell after shell
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<std::uint64_t> face;                      // per triangle: the face whose shell it is of
  SolidReport report;
};
Solids make_solids(const std::vector<Face>& faces, const std::vector<bool>& whole, const SolidSettings& settings);

// ---- Cut sheets: what a laser cutter takes ---------------------------------------------------
//
// Each panel as it is cut from a flat sheet, seen in plan (the front elevation, as the seed draws
// it): its outline (the boundary of the union of its faces, each line cut once where faces meet),
// the holes that faces which `drop` leave, and each face's frame opening; panel after panel on as
// many sheets as it takes, each labelled with its panel and the file's name on a layer of its own.
struct CutSheetSettings {
  // Each face's frame this wide, in the file's units after `scale` (SolidSettings::frame's
  // opening, found in plan); none: only outlines and the holes of dropped faces are cut.
  std::optional<float> frame;
  float scale = 1;
  Units units = Units::mm;
  double min_feature_mm = 0.4;             // frames and openings narrower than this are counted
  double width_mm = 600, height_mm = 400;  // one sheet of the material
};
// What is wrong with the settings ("a sheet must be more than 20 mm each way (it keeps 10 mm
// margins), got 10 x 400 mm"), or empty.
std::string cut_sheet_settings_problem(const CutSheetSettings& sheet);

struct CutSheetReport {
  std::uint64_t panels = 0, sheets = 0;
  std::uint64_t outlines = 0, holes = 0, openings = 0;  // closed cut paths, of each kind
  std::uint64_t frames_whole = 0;                       // frames that would vanish or cross themselves: no opening
  std::uint64_t narrow = 0;                             // frames or openings narrower than the minimum feature
  std::uint64_t turned = 0;                             // panels turned a quarter, as only that fits them
};
std::vector<std::string> cut_sheet_warnings(const CutSheetReport& report, const CutSheetSettings& sheet);

struct WriterSettings {
  Weld weld = Weld::unit;
  std::optional<MeshCounts> predicted;  // Plan::mesh(): lets an unwelded PLY write in place
  ColorBy color_by = ColorBy::size;
  View view{25, 30, false};
  PictureStyle picture;  // its title heads pictures
  bool outlines = true;  // DXF's LINE entities
  std::string comment;   // OBJ and PLY
  // The file on disk before commit() returns, and its name (fsync of it, then of its folder);
  // false: a scratch output, which a power cut may lose (a 534 MB OBJ of generation 9 commits
  // about 0.4 s sooner).
  bool synced = true;
  // Program::material_names() (or the facade's): OBJ's usemtl and .mtl, glTF's materials, DXF's
  // layers, PLY's material property, --color-by material. Empty: none of them.
  std::vector<std::string> materials;
  // STL and 3MF (which need it): how each face becomes a solid.
  std::optional<SolidSettings> solid;
  // An SVG or a DXF as a laser's cut sheet instead of a drawing of the faces.
  std::optional<CutSheetSettings> cut_sheet;
};

// What anygeo-run writes a plan's output with when no option says otherwise: pictures headed
// "rules/x.rules, generation 6, 33,560 faces" (the count the run made; a facade's: its plan's
// title), OBJ and PLY commented "anygeo rules/x.rules generation 6". Every front end starts from
// these, so that its files are the command line's, byte for byte.
WriterSettings output_settings(const Plan& plan);

struct PartManifest;  // what a part of a split run says of itself (below)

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
  // An STL's or 3MF's, after commit(); none for the other formats.
  std::optional<SolidReport> solid_report() const;
  // A cut sheet's, after commit(); none for the other files.
  std::optional<CutSheetReport> cut_sheet_report() const;
  // Fills in what a part's manifest says of its file: format, counts, comment, settings.
  void describe(PartManifest& manifest) const;

 private:
  // `panels`: by root, what a 3MF names each panel's object (a facade's); `labels`: by root (or
  // one for every face), what a cut sheet writes beside each panel.
  Writer(const std::string& path, std::vector<std::string> rule_names, int generation, WriterSettings settings,
         std::vector<std::string> panels, std::vector<std::string> labels);
  struct State;
  std::unique_ptr<State> state_;
};

// The last generation as arrays in memory (MeshArrays), welded exactly as the OBJ and PLY writers
// weld: the same vertices, in the same order, as the file would hold. Each part of the run copies
// its faces into its own place in parallel, as the writers format theirs.
struct ArraySettings {
  Weld weld = Weld::unit;
  bool indexed = true;    // false: no face_corners nor face_starts; the positions are the corners in order
  bool measured = false;  // also each face's area and jaggedness, the same bits --stats folds
};
class ArrayOutput {
 public:
  // The whole mesh into `into`, sized from the plan's counts (a bound's room cut at close()): its
  // arrays are resized, never zeroed, so that memory kept from an earlier run is reused as it is.
  ArrayOutput(const Plan& plan, MeshArrays& into, ArraySettings settings);
  // Chunks of at least `chunk_faces` faces (the last may hold fewer), in the file's order, handed
  // over from one thread at a time: for runs too large to hold.
  using Deliver = std::function<void(MeshArrays&& chunk)>;
  ArrayOutput(const Plan& plan, std::size_t chunk_faces, Deliver deliver, ArraySettings settings);
  ~ArrayOutput();
  Sink& sink();
  // After a whole run: cuts a bounded mesh to what the run made (throws std::logic_error where it
  // made fewer faces than exact counts say), or delivers the last chunk.
  void close();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Generations first..last, each run on its own, drawn side by side into a PNG.
void write_contact_sheet(const Program& program, const RunSettings& settings, int first, int last,
                         const std::string& path, const WriterSettings& writer);
// Plans (variants of a rule file compiled with different parameters, say), each executed and drawn
// side by side into a PNG, each tile under its label ("w1 = 0.4"; empty: its generation). Throws
// the first refusal among them before the file is opened.
void write_contact_sheet(std::vector<Plan>& plans, const std::vector<std::string>& labels, const std::string& path,
                         const WriterSettings& writer);

// ---- Splitting a run across machines ---------------------------------------------------------
//
//   anygeo-run FILE -g 9 --part 2/4 -o g9.2.ply     (on each machine, K = 1 .. 4)
//   anygeo-merge g9.ply g9.1.ply g9.2.ply g9.3.ply g9.4.ply
//
// Each part writes its file and, beside it, its manifest (FILE.part), which merge_parts reads to
// join the files into the one the whole run writes, byte for byte.

// What a part says of itself: what a merge needs to join the parts into the whole run's file and
// statistics, exactly, and to refuse parts that are not of one run.
struct PartManifest {
  int index = 1, count = 1;                               // part K of N
  std::uint64_t first_unit = 0, end_unit = 0, units = 0;  // its slice of the run's units of work
  std::string identity;  // a hash of what was run: compiled rules, start faces, generation, options
  std::string file;      // the rule file, as the command line named it
  std::string run;       // what was run, for people: "rules/q3_t5.rules, generation 9, -D w=0.3"
  int generation = 0;
  std::vector<std::string> rule_names;
  std::vector<std::string> materials;  // by index, 0 ""; empty where the program has none
  // The part's file; the format is empty when the part wrote none (statistics only).
  std::string format;  // "obj", "ply", "dxf", "stl"
  std::string comment;
  Weld weld = Weld::unit;
  bool outlines = true;
  std::uint64_t vertices = 0, faces = 0;  // OBJ and PLY; DXF: faces are its 3DFACE entities
  std::uint64_t lines = 0;                // DXF: LINE entities
  std::uint64_t first_handle = 0;         // DXF: the first entity's handle
  // STL: what the shells were made with, what the part's file holds of them, and each of its
  // units' volume in the file's order (the whole run's volume adds them all in that order).
  std::optional<SolidSettings> solid;
  SolidReport solid_report;
  std::vector<double> unit_volumes;
  bool measured = false;               // the extremes were gathered (--stats)
  std::vector<GenerationStats> stats;  // of the part's faces, generation by generation
  double seconds = 0;                  // the part's wall clock
};

// "K/N", as --part takes it; throws std::invalid_argument saying what is wrong.
RunPart parse_part(const std::string& text);
// The manifest of a part that `plan` ran (with `report`) into `writer`'s file (none: statistics
// only). `file` is the rule file as named; `run` describes the run to people:
// "rules/q3_t5.rules, generation 9, -D w=0.3".
PartManifest part_manifest(const Plan& plan, const RunReport& report, const Writer* writer, std::string file,
                           std::string run);
// Writes FILE.part, whole or not at all.
void write_manifest(const std::string& file, const PartManifest& manifest);
// `paths` in any order, each a part's file (its manifest beside it, FILE.part) or, with no `out`,
// a part's --stats --format json document. Writes `out` (none: statistics only) whole or not at
// all, and returns the whole run's manifest: part 1 of 1, its counts and statistics the run's.
// Throws std::runtime_error for a missing, repeated or damaged part, or parts of different runs.
PartManifest merge_parts(const std::string& out, const std::vector<std::string>& paths);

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

// ---- Files and numbers -----------------------------------------------------------------------
// Start faces from the columns of MeshArrays: `vertices` x, y, z triples, each face's size, and its
// corners as indices into the vertices, face after face. What a front end with arrays of its own
// hands a run (Python's numpy, JavaScript's typed arrays). Throws std::invalid_argument naming the
// face that is wrong: a size outside kMinFaceSize..kMaxFaceSize, a corner past the vertices, more
// or fewer corners than the sizes add up to.
std::vector<Face> faces_of_arrays(const float* positions, std::size_t vertices, const std::int64_t* face_sizes,
                                  std::size_t faces, const std::int64_t* face_corners, std::size_t corners);

// The faces of a Wavefront OBJ (n-gons) or a PLY (ascii or binary), in file order, each a start
// face; throws std::runtime_error("mesh.obj:12: a face refers to vertex 9, but there are 8") and
// the like, naming the file, the line or element, and what is wrong.
std::vector<Face> read_mesh(const std::string& path);
// A rule file's text, as compiling reads it: whole, within a size limit (a device or a pipe that
// never ends is no rule file); throws std::runtime_error with the OS's reason when it cannot.
std::string read_rule_text(const std::string& path);
// Writes `bytes` to `path` whole or not at all: into a temporary beside it, renamed over it.
void write_file(const std::string& path, std::string_view bytes);
// Makes SIGINT, SIGTERM and SIGHUP remove every temporary file still open before the process
// ends, so an interrupted run leaves nothing behind. Call once, early in main().
void remove_temporaries_on_signals();

// A zip archive of files stored as they are (an OBJ and the .mtl its mtllib line names, in one
// download), ZIP64 past 4 GiB, written whole or not at all; throws std::runtime_error naming the
// file that could not be read or written.
struct ZipMember {
  std::string name;  // its path in the archive, '/'-separated
  std::string file;  // the file on disk whose bytes it holds
};
// Sizes and offsets at or past this get ZIP64 records: the largest a 32-bit field holds, since
// 0xFFFFFFFF itself says "see the ZIP64 record".
inline constexpr std::uint64_t kZip64From = 0xFFFFFFFF;
// `zip64_from` is lowered only by tests, which cannot afford 4 GiB files to reach the ZIP64 records.
void write_zip(const std::string& path, const std::vector<ZipMember>& members, std::uint64_t zip64_from = kZip64From);

// Numbers as people read them in pictures and on the command line: decimal, with a comma between
// groups of three digits when `grouped` ("1,193,728,904").
std::string to_string(Count n, bool grouped = false);
// A mean, to three significant figures, grouped as to_string(): "275,000", "2,380", "52.5", "0.18".
std::string about(double n);
// "1.2 GB", "72 MB", "3 kB": a size to one or two significant figures, for an estimate.
std::string gigabytes(double bytes);
// "triangles" for 3 (or "triangle" when count is 1), "9-gons" for 9.
std::string size_name(int size, std::uint64_t count = 2);
// "tri", "quad", ..., "oct", "9-gon": a column heading.
std::string size_abbreviation(int size);
// The size named by "triangle", "quad", ..., "9-gon" (singular); nothing for other words.
std::optional<int> size_of_name(std::string_view word);

}  // namespace anygeo
