// Helpers shared by the tests: compiling rule text, running it, and faces as comparable records.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "compiler/compiler.hpp"
#include "runtime/placement.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/sink.hpp"
#include "runtime/stats.hpp"

#include <filesystem>

namespace anygeo::test {

std::string source_path(const std::string& relative);  // inside the repository
std::string read_text(const std::string& path);

// Compiles, failing the test (with the diagnostics) on any error.
Subdivision compile_text(const std::string& text, const std::vector<ParamOverride>& overrides = {});
Subdivision compile_file(const std::string& relative_path);
// The diagnostics of compiling `text`, as printed, under the file name `name`.
std::string diagnostics_of(const std::string& name, const std::string& text,
                           const std::vector<ParamOverride>& overrides = {}, const SourceReader& read = read_rule_text);
// The same for a facade file.
std::string facade_diagnostics_of(const std::string& name, const std::string& text, const SourceReader& read);
// Reads imports from a folder of the repository, naming each file by the path it was imported as.
SourceReader files_under(const std::string& relative_folder);

// A face as its raw float32 bits: size, then x y z per corner. Sorted vectors of these compare
// two runs as multisets, whatever order each produced its faces in.
using FaceRecord = std::vector<std::uint32_t>;
// The one collecting sink of the tests: every face a run delivers (of one generation, or of all
// when `generation` is -1), in the order delivered, with the rule that made it and its root.
class CollectSink final : public Sink {
 public:
  struct Collected {
    int generation;
    FaceRecord record;
    std::uint32_t rule, root;
    std::uint32_t generation_made;  // the generation it was made in: FaceBatch::generation_made, or `generation`
  };
  explicit CollectSink(int generation = -1) : generation_(generation) {}
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  std::unique_ptr<Sink> fork() override { return std::make_unique<CollectSink>(generation_); }
  void join(Sink& part) override;
  std::vector<FaceRecord> records() const;
  std::vector<Collected> faces;

 private:
  int generation_;
};

// The faces of `generation`, in the order the run delivers them.
std::vector<FaceRecord> run_generation(const Subdivision& subdivision, int generation,
                                       Unmatched unmatched = Unmatched::keep, int threads = 1, int units_per_task = 8);
std::vector<FaceRecord> sorted(std::vector<FaceRecord> faces);
// The faces of `generation`, each moved by the placement of its root, as a facade or --start moves them.
std::vector<FaceRecord> run_placed(const Subdivision& subdivision, int generation,
                                   const std::vector<Placement>& placements);

// The statistics of a run of `generations` generations through the VM.
std::vector<GenerationStats> run_stats(const Subdivision& subdivision, int generations, bool measure_geometry = true,
                                       int threads = 1, int units_per_task = 8);
// Runs the VM into `sink` through the library's one run path, statistics off.
void run_vm(const Subdivision& subdivision, RunOptions options, Sink& sink, KernelFactory kernel = {});

// A fresh directory for one test's files, removed with everything in it afterwards.
class TempDir {
 public:
  // In the temporary folder, or under `parent` (another file system, say).
  explicit TempDir(const std::string& purpose,
                   const std::filesystem::path& parent = std::filesystem::temp_directory_path());
  ~TempDir();
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  bool empty() const { return std::filesystem::is_empty(dir_); }

 private:
  std::filesystem::path dir_;
};

// Runs a command, returning its exit status and what it printed on stdout and stderr together.
int run_command(const std::string& command, std::string& output);

}  // namespace anygeo::test
