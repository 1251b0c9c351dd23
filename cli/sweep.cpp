#include "cli/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "cli/report.hpp"
#include "cli/run_settings.hpp"

namespace anygeo::cli {
namespace {

// A sheet stays readable with twelve tiles (four by three), as --sheet's generations do.
constexpr std::size_t kMaxCompiledVariants = 12;

std::string value_text(float v) { return fmt::format("{}", v); }

int refuse(const std::string& message) {
  fmt::print(stderr, "anygeo-run: {}\n", message);
  return 2;
}

// What -o asks for: nothing, a file per variant (a pattern with braces) or one sheet (a .png).
enum class SweepOutput { none, files, sheet };

// The reason the output cannot take these variants, or nothing.
std::string output_problem(const Options& o, SweepOutput kind,
                           const std::vector<std::vector<ParamOverride>>& variants) {
  if (kind == SweepOutput::sheet) {
    if (format_of(o.output) != Format::png)
      return "with --sweep, -o is one contact sheet (.png) or a file per variant, its name a pattern such as 'out/{" +
             o.sweeps.front().name + "}.obj'";
    if (variants.size() > kMaxCompiledVariants)
      return fmt::format(
          "a sheet draws {} variants at most; this sweep has {}: sweep fewer values, or write a file "
          "per variant with -o 'out/{{{}}}.png'",
          kMaxCompiledVariants, variants.size(), o.sweeps.front().name);
  }
  if (kind == SweepOutput::files) {
    for (const Sweep& s : o.sweeps)
      if (o.output.find("{" + s.name + "}") == std::string::npos)
        return "-o " + o.output + " does not name {" + s.name + "}: the variants' files would overwrite each other";
    std::set<std::string> paths;
    for (const auto& v : variants) {
      const std::string path = variant_path(o.output, v);
      if (const std::size_t open = path.find('{'); open != std::string::npos)
        return "-o " + o.output + ": " + path.substr(open, path.find('}', open) - open + 1) +
               " is no swept parameter (only those go in braces)";
      if (!paths.insert(path).second) return "two variants would both write " + path + ": a value is swept twice";
    }
  }
  return {};
}

}  // namespace

std::vector<float> sweep_values(const Sweep& sweep) {
  std::vector<float> values;
  for (int i = 0; i < sweep.count; ++i)
    values.push_back(sweep.count == 1
                         ? static_cast<float>(sweep.from)
                         : static_cast<float>(sweep.from + (sweep.to - sweep.from) * i / (sweep.count - 1)));
  return values;
}

std::vector<std::vector<ParamOverride>> sweep_variants(const std::vector<Sweep>& sweeps) {
  std::vector<std::vector<ParamOverride>> variants{{}};
  for (const Sweep& sweep : sweeps) {
    std::vector<std::vector<ParamOverride>> longer;
    for (const auto& variant : variants)
      for (float v : sweep_values(sweep)) {
        longer.push_back(variant);
        longer.back().push_back({sweep.name, v});
      }
    variants = std::move(longer);
  }
  return variants;
}

std::string variant_label(const std::vector<ParamOverride>& variant) {
  std::string label;
  for (const ParamOverride& p : variant) label += (label.empty() ? "" : ", ") + p.name + " = " + value_text(p.value);
  return label;
}

std::string variant_path(const std::string& pattern, const std::vector<ParamOverride>& variant) {
  std::string path = pattern;
  for (const ParamOverride& p : variant)
    for (std::size_t at; (at = path.find("{" + p.name + "}")) != std::string::npos;)
      path.replace(at, p.name.size() + 2, value_text(p.value));
  return path;
}

namespace {

// A variant run into its file (where there is one): its report, the writer's summary, or what stopped it.
struct VariantRun {
  RunReport report;
  std::optional<std::string> wrote;
  std::vector<std::string> warnings;  // a solid's
  std::exception_ptr failure;
};

// Variants run side by side, as many at once as there are threads (the machine's cores, or -j),
// the threads shared out among them: a small variant is one unit of work, which one run cannot
// spread over two cores, and many of them keep every core busy. Each file is the -D run's, byte for
// byte, whoever runs it; what is printed comes after, in the sweep's order. A build without
// threads (WebAssembly) runs them one after another.
int threads_of(const Options& o) {
  if (!ANYGEO_THREADS) return 1;
  return o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::vector<VariantRun> run_variants(const Options& o, std::vector<Plan>& plans,
                                     const std::vector<std::string>& paths) {
  const int at_once = static_cast<int>(std::min<std::size_t>(threads_of(o), plans.size()));
  std::vector<VariantRun> runs(plans.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < plans.size();) {
      try {
        Plan& plan = plans[i];
        std::unique_ptr<Writer> writer;
        // Titled as a single run titles its picture.
        if (!paths[i].empty())
          writer = std::make_unique<Writer>(paths[i], plan, writer_settings(o, output_settings(plan)));
        runs[i].report = execute(plan, {writer ? &writer->sink() : nullptr});
        if (writer) {
          writer->commit();
          runs[i].wrote = writer->summary();
          runs[i].warnings = writer_warnings(*writer, o);
        }
      } catch (...) {
        runs[i].failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < at_once; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();
  return runs;
}

// The variants a sweep runs: every combination of the swept values, or a part's slice of them, in
// the sweep's order (perhaps none, with more parts than variants): the parts' files together are
// the sweep's.
std::vector<std::vector<ParamOverride>> variants_to_run(const Options& o) {
  auto variants = sweep_variants(o.sweeps);
  if (!o.part) return variants;
  const PartSlice slice = slice_of(*o.part, variants.size());
  return {variants.begin() + static_cast<std::ptrdiff_t>(slice.begin),
          variants.begin() + static_cast<std::ptrdiff_t>(slice.end)};
}

// A variant as compiled, under its label ("w1 = 0.4").
struct CompiledVariant {
  Program program;
  std::string label;
};

// Every variant compiled, the first one's warnings shown and any one's errors; nothing where one fails.
std::optional<std::vector<CompiledVariant>> compiled_variants(const Options& o,
                                                              const std::vector<std::vector<ParamOverride>>& variants) {
  std::vector<CompiledVariant> programs;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    std::vector<ParamOverride> defines = o.defines;
    defines.insert(defines.end(), variants[i].begin(), variants[i].end());
    Compilation<Program> compiled = compile_file(o.rule_file, defines);
    if ((i == 0 || !compiled.value) && !reported(compiled, o.rule_file, o.diagnostics_json)) return std::nullopt;
    programs.push_back({std::move(*compiled.value), variant_label(variants[i])});
  }
  return programs;
}

// What the variants made, in the sweep's order: a table and a line each, or one JSON document.
void report_variants(const Options& o, const std::vector<std::vector<ParamOverride>>& variants,
                     const std::vector<CompiledVariant>& programs, const std::vector<VariantRun>& runs,
                     const std::vector<std::string>& paths) {
  const bool json = o.stats && o.format == OutputFormat::json;
  std::vector<SweepRecord> records;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].failure) std::rethrow_exception(runs[i].failure);  // the first in the sweep's order
    const RunReport& report = runs[i].report;
    std::fputs(non_finite_warnings(report.generations, programs[i].program.rule_names()).c_str(), stderr);
    const GenerationStats& last = report.generations.back();
    const RunSummary summary{o.generations,    report.seconds,
                             peak_memory_mb(), runs[i].wrote ? std::optional(paths[i]) : std::nullopt,
                             runs[i].wrote,    std::nullopt};
    if (json) {
      records.push_back({variants[i], report.generations, summary});
      print_warnings(runs[i].warnings);
      continue;
    }
    if (o.stats) fmt::print("{}{}:\n{}", i ? "\n" : "", programs[i].label, format_stats(report.generations));
    fmt::print("{}: generation {}: {} face{} ({}), {} corners, in {:.3f} s{}\n", programs[i].label, o.generations,
               last.faces, last.faces == 1 ? "" : "s", faces_by_size(last.faces_by_size), last.corners, report.seconds,
               summary.wrote ? ", " + *summary.wrote : std::string());
    print_warnings(runs[i].warnings);
  }
  if (json) std::fputs(document_text(sweep_document(o.rule_file, records)).c_str(), stdout);
}

}  // namespace

int run_sweep(const Options& o) {
  if (is_facade_file(o.rule_file)) return refuse("--sweep runs a rule file's parameters, not a facade's");
  const std::vector<std::vector<ParamOverride>> variants = variants_to_run(o);
  const SweepOutput kind = o.output.empty()                          ? SweepOutput::none
                           : o.output.find('{') != std::string::npos ? SweepOutput::files
                                                                     : SweepOutput::sheet;
  if (kind == SweepOutput::sheet && o.part)
    return refuse("a contact sheet is one picture: with --part, write a file per variant (-o 'out/{" +
                  o.sweeps.front().name + "}.png') or --stats");
  if (std::string problem = output_problem(o, kind, variants); !problem.empty()) return refuse(problem);

  // Every variant compiled and planned (so sized) before any is run.
  const std::optional<std::vector<CompiledVariant>> programs = compiled_variants(o, variants);
  if (!programs) return 1;
  RunSettings settings = run_settings(o);
  if (kind != SweepOutput::none) settings.max_faces = o.max_faces;  // the limit of each output file
  settings.measure = o.stats;
  settings.threads =
      std::max(1, threads_of(o) / static_cast<int>(std::min<std::size_t>(threads_of(o), programs->size())));
  std::vector<Plan> plans;
  for (const CompiledVariant& v : *programs) {
    plans.push_back(plan(v.program, settings));
    if (!within_face_limit(o, "write it", plans.back(), " (" + v.label + ")")) return 1;
  }

  if (kind == SweepOutput::sheet) {
    std::vector<std::string> labels;
    for (const CompiledVariant& v : *programs) labels.push_back(v.label);
    WriterSettings sheet;
    sheet.picture.title = fmt::format("{}: generation {}", o.rule_file, o.generations);
    write_contact_sheet(plans, labels, o.output, writer_settings(o, std::move(sheet)));
    fmt::print("wrote {}: {} variants, generation {}\n", o.output, programs->size(), o.generations);
    return 0;
  }
  std::vector<std::string> paths(programs->size());
  if (kind == SweepOutput::files)
    for (std::size_t i = 0; i < programs->size(); ++i) paths[i] = variant_path(o.output, variants[i]);
  report_variants(o, variants, *programs, run_variants(o, plans, paths), paths);
  return 0;
}

}  // namespace anygeo::cli
