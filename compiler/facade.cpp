#include "compiler/facade.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "api/anygeo.hpp"
#include "compiler/compiler.hpp"
#include "compiler/constant_folding.hpp"
#include "compiler/parser.hpp"
#include "program/bit_cast.hpp"
#include "program/parse_number.hpp"

namespace anygeo {
namespace {

struct CheckedRange {
  int first = 1, last = 1, step = 1;
  bool contains(int i) const { return i >= first && i <= last && (i - first) % step == 0; }
};

// The panel statement as checked: ranges as numbers, the used file read.
struct CheckedPanel {
  const ast::Panel* panel;
  std::optional<CheckedRange> columns, rows, faces;
  const Source* use = nullptr;
  std::string use_path;
};

class FacadeCompiler {
 public:
  FacadeCompiler(const Source& source, Diagnostics& diagnostics, const MeshReader& read_mesh, const SourceReader& read)
      : source_(source), diag_(diagnostics), read_mesh_(read_mesh), read_(read) {}

  std::optional<FacadeLayout> run(const std::vector<ParamOverride>& overrides) {
    diag_.set_source(&source_);
    facade_ = parse_facade(source_, diag_);
    if (diag_.has_errors()) return std::nullopt;
    for (const ast::MisplacedItem& m : facade_.misplaced)
      diag_.error(m.pos,
                  fmt::format("a facade holds panels, not {}: write them in a subdivision file and 'use' it", m.what));
    globals_ = check_params(facade_.params, overrides, diag_);
    layout();
    for (const ast::Panel& p : facade_.panels) panels_.push_back(check_panel(p));
    if (facade_.panels.empty())
      diag_.error(SourcePos{0, 1, 1}, "the facade has no panels: add 'panel all use \"FILE\" generation N'");
    if (diag_.has_errors()) return std::nullopt;
    assign();
    diag_.set_source(&source_);
    if (diag_.has_errors()) return std::nullopt;
    layout_.source_name = source_.name();
    return std::move(layout_);
  }

 private:
  std::vector<double> tracks(const ast::Tracks& t, const char* what) {
    std::vector<double> sizes;
    for (const ast::ExprPtr& e : t.sizes) {
      const std::size_t errors = diag_.error_count();
      const auto v = check_constant(*e, *globals_, diag_);
      if (!v && diag_.error_count() == errors) diag_.error(e->pos, fmt::format("a {} size must be a constant", what));
      if (v && !(*v > 0 && std::isfinite(*v)))
        diag_.error(e->pos, fmt::format("a {} size must be positive, not {}", what, *v));
      sizes.push_back(v.value_or(1));
    }
    if (!t.count.empty()) {
      const auto count = parse_number<int>(t.count);
      if (!count || *count < 1 || *count > kMaxFacadePanels) {
        diag_.error(t.pos, fmt::format("{} {}s: a facade has 1 to {} of them", t.count, what, kMaxFacadePanels));
        return {};
      }
      sizes.assign(static_cast<std::size_t>(*count), sizes.empty() ? 1.0 : sizes[0]);
    }
    return sizes;
  }

  void layout() {
    if (facade_.mesh) {
      if (facade_.columns || facade_.rows)
        diag_.error(facade_.mesh->pos, "a facade is laid out by 'columns' and 'rows' or by a 'mesh', not both");
      const std::string path = source_.resolve(facade_.mesh->path);
      try {
        faces_ = read_mesh_(path);
      } catch (const std::exception& e) {
        diag_.error(facade_.mesh->path_pos, fmt::format("cannot read the mesh: {}", e.what()));
        mesh_unread_ = true;
      }
      return;
    }
    if (!facade_.columns || !facade_.rows) {
      diag_.error(facade_.columns ? facade_.columns->pos
                  : facade_.rows  ? facade_.rows->pos
                                  : SourcePos{0, 1, 1},
                  "a facade needs both 'columns' and 'rows' (or a 'mesh' whose faces are its panels)");
      return;
    }
    widths_ = tracks(*facade_.columns, "column");
    heights_ = tracks(*facade_.rows, "row");
    if (widths_.size() * heights_.size() > static_cast<std::size_t>(kMaxFacadePanels))
      diag_.error(facade_.rows->pos, fmt::format("{} x {} panels: a facade has at most {}", widths_.size(),
                                                 heights_.size(), kMaxFacadePanels));
  }

  std::optional<CheckedRange> range(const std::optional<ast::Range>& r, std::size_t count, const char* what) {
    if (!r) return std::nullopt;
    CheckedRange out;
    const auto first = parse_number<int>(r->first);
    const auto last = r->last.empty() ? first : parse_number<int>(r->last);
    const auto step = r->step.empty() ? std::optional<int>(1) : parse_number<int>(r->step);
    if (!first || !last || !step || *first < 1 || *last < *first || *step < 1) {
      diag_.error(r->pos, fmt::format("a range of {} runs from 1 up, first to last, with a step of 1 or more", what));
      return out;
    }
    if (static_cast<std::size_t>(*last) > count)
      diag_.error(r->pos, fmt::format("the facade has {} {}, so {} {} is not one of them", count, what, what, *last));
    out.first = *first, out.last = *last, out.step = *step;
    return out;
  }

  // A scope as every panel sees it, with the panel's own place as parameters.
  std::unique_ptr<Scope> panel_scope(double column, double row, double face) const {
    auto scope = std::make_unique<Scope>(globals_.get());
    auto define = [&](const char* name, double value) {
      scope->define(name, Symbol{Symbol::Kind::param, SourcePos{}, 0, static_cast<float>(value)});
    };
    if (facade_.mesh) {
      define("face", face);
      define("faces", static_cast<double>(faces_.size()));
    } else {
      define("column", column);
      define("row", row);
      define("columns", static_cast<double>(widths_.size()));
      define("rows", static_cast<double>(heights_.size()));
    }
    return scope;
  }

  CheckedPanel check_panel(const ast::Panel& p) {
    CheckedPanel out{&p, {}, {}, {}, nullptr, {}};
    if (facade_.mesh && (p.columns || p.rows))
      diag_.error(p.pos, "the panels of a mesh facade are its faces: select them with 'faces A..B'");
    if (!facade_.mesh && p.faces)
      diag_.error(p.pos, "the panels of a grid facade are selected by 'columns' and 'rows'");
    if (!facade_.mesh) out.columns = range(p.columns, widths_.size(), "columns");
    if (!facade_.mesh) out.rows = range(p.rows, heights_.size(), "rows");
    // Without the mesh, every face number would be reported out of range: an echo of one error.
    if (facade_.mesh && !mesh_unread_) out.faces = range(p.faces, faces_.size(), "faces");
    // Names are checked once, in a scope like every panel's; values are folded per panel.
    auto scope = panel_scope(1, 1, 1);
    if (p.generation) constant(*p.generation, *scope, "a generation");
    if (!p.use) return out;
    out.use_path = source_.resolve(p.use->path);
    if (auto it = used_.find(out.use_path); it != used_.end()) {
      out.use = it->second;
    } else {
      try {
        Source& kept = diag_.keep(Source(out.use_path, read_(out.use_path)));
        kept.set_importer(&source_, p.use->pos);
        out.use = used_[out.use_path] = &kept;
      } catch (const std::exception& e) {
        diag_.error(p.use->path_pos, fmt::format("cannot use: {}", e.what()));
      }
    }
    const auto names = out.use ? parameter_names(*out.use) : std::nullopt;
    for (const ast::ImportArgument& a : p.use->arguments) {
      if (names && std::find(names->begin(), names->end(), a.name.text) == names->end())
        report_unknown_argument(a.name, out.use_path, *names, diag_);
      constant(*a.value, *scope, "an argument");
    }
    return out;
  }

  void constant(const ast::Expr& e, Scope& scope, const char* what) {
    const std::size_t errors = diag_.error_count();
    if (!check_constant(e, scope, diag_) && diag_.error_count() == errors)
      diag_.error(e.pos,
                  fmt::format("{} must be a constant: numbers, parameters, column, row, + - * / and sqrt", what));
  }

  void assign() {
    const bool mesh = facade_.mesh.has_value();
    const std::size_t count = mesh ? faces_.size() : widths_.size() * heights_.size();
    std::vector<std::string> uncovered;
    double y = 0;
    for (std::size_t i = 0; i < count; ++i) {
      FacadePanel panel;
      if (mesh) {
        panel.face = static_cast<int>(i) + 1;
        panel.mesh_face = faces_[i];
      } else {
        const std::size_t c = i % widths_.size(), r = i / widths_.size();
        if (c == 0 && r > 0) y += heights_[r - 1];
        panel.column = static_cast<int>(c) + 1;
        panel.row = static_cast<int>(r) + 1;
        panel.y = y;
        panel.width = widths_[c];
        panel.height = heights_[r];
        for (std::size_t k = 0; k < c; ++k) panel.x += widths_[k];
      }
      const auto scope = panel_scope(panel.column, panel.row, panel.face);
      const CheckedPanel* use = nullptr;
      const CheckedPanel* generation = nullptr;
      for (const CheckedPanel& p : panels_) {
        const bool selected = p.panel->all || (p.faces && p.faces->contains(panel.face)) ||
                              ((p.columns || p.rows) && (!p.columns || p.columns->contains(panel.column)) &&
                               (!p.rows || p.rows->contains(panel.row)));
        if (!selected) continue;
        if (p.panel->use) use = &p;
        if (p.panel->generation) generation = &p;
        if (p.panel->mirror) panel.mirror = p.panel->mirror;
        if (p.panel->rotate) panel.rotate = *p.panel->rotate;
      }
      const std::string where =
          mesh ? fmt::format("face {}", panel.face) : fmt::format("column {}, row {}", panel.column, panel.row);
      if (!use || !generation) {
        uncovered.push_back(fmt::format("{} ({})", where, !use ? "no 'use'" : "no 'generation'"));
        continue;
      }
      const float g = fold_constant(*generation->panel->generation, *scope).value_or(0);
      if (!(g >= 0 && g < kMaxRunGenerations + 1)) {
        diag_.error(generation->panel->generation_pos,
                    fmt::format("the panel at {} would be generation {}: panels run generations 0 to {}", where, g,
                                kMaxRunGenerations));
        continue;
      }
      panel.generation = static_cast<int>(std::floor(g));
      panel.subdivision = subdivision(*use, *scope);
      layout_.panels.push_back(std::move(panel));
    }
    if (!uncovered.empty()) {
      std::string list;
      for (std::size_t i = 0; i < uncovered.size() && i < 4; ++i) list += (i ? "; " : "") + uncovered[i];
      if (uncovered.size() > 4) list += fmt::format("; and {} more", uncovered.size() - 4);
      diag_.error(facade_.panels.front().pos, fmt::format("{} panel{} not covered: {}", uncovered.size(),
                                                          uncovered.size() == 1 ? " is" : "s are", list));
    }
  }

  // The compiled subdivision for this file and these argument values, compiled once.
  int subdivision(const CheckedPanel& p, const Scope& scope) {
    if (!p.use) return -1;
    std::vector<ParamOverride> arguments;
    std::string key = p.use_path, name = std::filesystem::path(p.use_path).stem().string(), values;
    for (const ast::ImportArgument& a : p.panel->use->arguments) {
      const float v = fold_constant(*a.value, scope).value_or(0);
      arguments.push_back({a.name.text, v});
      key += fmt::format("|{}={:08x}", a.name.text, bit_cast<std::uint32_t>(v));
      values += fmt::format("{}{}={:g}", values.empty() ? "" : ",", a.name.text, v);
    }
    if (!values.empty()) name += "(" + values + ")";
    if (auto it = compiled_.find(key); it != compiled_.end()) return it->second;
    auto sub = compile(*p.use, arguments, diag_, read_);
    diag_.set_source(&source_);
    const int index = static_cast<int>(layout_.subdivisions.size());
    compiled_[key] = sub ? index : -1;
    if (!sub) return -1;
    layout_.subdivisions.push_back(std::make_unique<Subdivision>(std::move(*sub)));
    layout_.subdivision_names.push_back(name);
    return index;
  }

  const Source& source_;
  Diagnostics& diag_;
  const MeshReader& read_mesh_;
  const SourceReader& read_;
  ast::Facade facade_;
  std::unique_ptr<Scope> globals_;
  std::vector<double> widths_, heights_;
  std::vector<Face> faces_;
  bool mesh_unread_ = false;
  std::vector<CheckedPanel> panels_;
  std::map<std::string, const Source*> used_;
  std::map<std::string, int> compiled_;
  FacadeLayout layout_;
};

}  // namespace

std::optional<FacadeLayout> compile_facade(const Source& source, const std::vector<ParamOverride>& overrides,
                                           Diagnostics& diagnostics, const MeshReader& read_mesh,
                                           const SourceReader& read) {
  return FacadeCompiler(source, diagnostics, read_mesh, read).run(overrides);
}

}  // namespace anygeo
