// The library from a program of your own: compile a rule file, report its errors the way the
// command line does, plan a run to a generation with a progress callback, and execute it into an OBJ.
//
//   build/examples/api/grow rules/q12_t9_p2_o10.rules 6 sub43_g6.obj
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "api/anygeo.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: grow RULES GENERATION OUT.obj\n");
    return 2;
  }
  try {
    const anygeo::Compilation<anygeo::Program> compiled = anygeo::compile_file(argv[1]);
    std::fputs(compiled.text.c_str(), stderr);  // warnings, or the errors
    if (!compiled.value) return 1;
    const anygeo::Program& program = *compiled.value;

    anygeo::RunSettings settings;
    settings.generations = std::atoi(argv[2]);
    settings.max_faces = 10'000'000;
    settings.progress = [](std::uint64_t done, std::uint64_t total) {
      std::fprintf(stderr, "\r%llu / %llu faces", static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>(total));
    };
    // Decided before any face is made: the counts, and whether the run is within its face limit.
    anygeo::Plan plan = anygeo::plan(program, settings);
    if (const anygeo::FaceLimitError* refused = plan.refusal()) {
      std::fprintf(stderr, "grow: %s\n", refused->what());
      return 1;
    }
    anygeo::Writer obj(argv[3], plan, anygeo::WriterSettings{});
    const anygeo::RunReport report = anygeo::execute(plan, {&obj.sink()});
    obj.commit();
    std::printf("\n%s: %llu faces, %llu of them triangles; %s\n", program.name().c_str(),
                static_cast<unsigned long long>(report.faces), static_cast<unsigned long long>(report.faces_by_size[3]),
                obj.summary().c_str());
    return 0;
  } catch (const std::exception& e) {  // an unreadable file, a face limit, an unwritable output
    std::fprintf(stderr, "grow: %s\n", e.what());
    return 1;
  }
}
