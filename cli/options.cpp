#include "cli/options.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdio>

#include "cli/option_declarations.hpp"
#include "cli/option_validation.hpp"

namespace anygeo::cli {

std::optional<Options> parse_options(int argc, char** argv, int& exit_code) {
  Options o;
  RawOptions raw;
  CLI::App app;
  declare_options(app, o, raw);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e);
    return std::nullopt;
  }
  if (const std::optional<std::string> refusal = validate_options(raw, o)) {
    fmt::print(stderr, "anygeo-run: {}\n", *refusal);
    exit_code = 2;
    return std::nullopt;
  }
  return o;
}

}  // namespace anygeo::cli
