// Solids in memory, shell by shell, through the writers' own ShellMaker.
#include <stdexcept>

#include "api/anygeo.hpp"
#include "io/solid_shell.hpp"

namespace anygeo {

Solids make_solids(const std::vector<Face>& faces, const std::vector<bool>& whole, const SolidSettings& settings) {
  if (const std::string problem = solid_settings_problem(settings); !problem.empty())
    throw std::invalid_argument(problem);
  Solids out;
  out.report = empty_solid_report();
  ShellMaker maker(settings);
  Shell shell;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const bool framed = whole.empty() || !whole[f];
    const ShellMade made = maker.make(faces[f].data(), static_cast<int>(faces[f].size()), framed, shell);
    out.report.volume += record_shell(out.report, made, maker, shell, settings);
    if (made == ShellMade::degenerate) continue;
    const auto first = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), shell.vertices.begin(), shell.vertices.end());
    for (const auto& [a, b, c] : shell.triangles) {
      out.triangles.push_back({first + a, first + b, first + c});
      out.face.push_back(f);
    }
  }
  return out;
}

}  // namespace anygeo
