#include "tests/support.hpp"

#include "compiler/facade.hpp"
#include "io/mesh_reader.hpp"
#include "runtime/placing_sink.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <bit>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace anygeo::test {

std::string source_path(const std::string& relative) { return std::string(ANYGEO_SOURCE_DIR) + "/" + relative; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return std::move(s).str();
}

Subdivision compile_text(const std::string& text, const std::vector<ParamOverride>& overrides) {
  Source source("test.rules", text);
  Diagnostics diagnostics(&source);
  auto sub = compile(source, overrides, diagnostics);
  EXPECT_TRUE(sub.has_value()) << diagnostics.format();
  return sub ? std::move(*sub) : Subdivision{};
}

Subdivision compile_file(const std::string& relative_path) {
  Source source = Source::read_file(source_path(relative_path));
  Diagnostics diagnostics(&source);
  auto sub = compile(source, {}, diagnostics);
  EXPECT_TRUE(sub.has_value()) << diagnostics.format();
  return sub ? std::move(*sub) : Subdivision{};
}

std::string diagnostics_of(const std::string& name, const std::string& text,
                           const std::vector<ParamOverride>& overrides, const SourceReader& read) {
  Source source(name, text);
  Diagnostics diagnostics(&source);
  compile(source, overrides, diagnostics, read);
  return diagnostics.format();
}

std::string facade_diagnostics_of(const std::string& name, const std::string& text, const SourceReader& read) {
  Source source(name, text);
  Diagnostics diagnostics(&source);
  compile_facade(source, {}, diagnostics, read_mesh, read);
  return diagnostics.format();
}

SourceReader files_under(const std::string& relative_folder) {
  return [folder = source_path(relative_folder)](const std::string& path) {
    try {
      return read_rule_text(folder + "/" + path);
    } catch (const std::runtime_error& e) {
      std::string message = e.what();  // said of the path as imported, as the real reader would
      message.replace(0, folder.size() + 1, "");
      throw std::runtime_error(message);
    }
  };
}

void CollectSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation_ >= 0 && generation != generation_) return;
  for (std::size_t i = begin; i < begin + count; ++i) {
    FaceRecord r{static_cast<std::uint32_t>(batch.size())};
    for (int p = 0; p < batch.planes(); ++p) r.push_back(std::bit_cast<std::uint32_t>(batch.plane(p)[i]));
    faces.push_back(
        {generation, std::move(r), batch.rule()[i], batch.root()[i], batch.generation_made_in(i, generation)});
  }
}

void CollectSink::join(Sink& part) {
  auto& p = static_cast<CollectSink&>(part);
  for (auto& f : p.faces) faces.push_back(std::move(f));
  p.faces.clear();
}

std::vector<FaceRecord> CollectSink::records() const {
  std::vector<FaceRecord> out;
  for (const Collected& f : faces) out.push_back(f.record);
  return out;
}

void run_vm(const Subdivision& subdivision, RunOptions options, Sink& sink, KernelFactory kernel) {
  RunSettings settings;
  settings.generations = options.generations;
  settings.unmatched = options.unmatched;
  settings.threads = options.threads;
  settings.units_per_task = options.units_per_task;
  settings.seed = options.seed;
  settings.statistics = false;
  settings.kernel = std::move(kernel);
  run(make_program(subdivision), settings, &sink);
}

std::vector<FaceRecord> run_generation(const Subdivision& subdivision, int generation, Unmatched unmatched, int threads,
                                       int units_per_task) {
  CollectSink sink(generation);
  run_vm(subdivision, RunOptions{generation, unmatched, threads, units_per_task}, sink);
  return sink.records();
}

std::vector<FaceRecord> run_placed(const Subdivision& subdivision, int generation,
                                   const std::vector<Placement>& placements) {
  CollectSink sink(generation);
  PlacingSink placing(sink, placements, generation, generation, Renumbering{});
  run_vm(subdivision, RunOptions{generation, Unmatched::keep, 1, 8}, placing);
  return sink.records();
}

std::vector<GenerationStats> run_stats(const Subdivision& subdivision, int generations, bool measure_geometry,
                                       int threads, int units_per_task) {
  RunSettings settings;
  settings.generations = generations;
  settings.threads = threads;
  settings.units_per_task = units_per_task;
  settings.measure = measure_geometry;
  return run(make_program(subdivision), settings).generations;
}

TempDir::TempDir(const std::string& purpose, const std::filesystem::path& parent)
    : dir_(parent / ("anygeo-" + purpose + "-" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

TempDir::~TempDir() { std::filesystem::remove_all(dir_); }

std::vector<FaceRecord> sorted(std::vector<FaceRecord> faces) {
  std::sort(faces.begin(), faces.end());
  return faces;
}

int run_command(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace anygeo::test
