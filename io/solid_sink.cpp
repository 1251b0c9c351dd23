#include "io/solid_sink.hpp"

#include <stdexcept>

namespace anygeo {

SolidSink::SolidSink(const SolidInfo& info)
    : MeshSink(info.mesh.generation, Weld::none, !info.mesh.materials.empty()), info_(info), maker_(info.solid) {
  keep_no_indices();
  report_ = empty_solid_report();
}

void SolidSink::encode() {
  expect(columns_.positions.size());
  std::size_t face = 0, corner = 0;
  for (const UnitEnd& unit : unit_ends_) {
    if (face == unit.faces) continue;
    begin_unit(columns_.root[face]);
    double volume = 0;
    for (; face < unit.faces; ++face) {
      const int size = columns_.face_sizes[face];
      const bool framed = columns_.generation_made[face] == generation();
      const ShellMade made = maker_.make(columns_.positions.data() + corner, size, framed, shell_);
      corner += static_cast<std::size_t>(size);
      volume += record_shell(report_, made, maker_, shell_, info_.solid);
      if (made == ShellMade::degenerate) continue;
      add_shell(shell_, face);
    }
    unit_volumes_.push_back(volume);
    end_unit();
  }
}

void SolidSink::refuse_without_shells(const std::string& target) const {
  if (report_.shells == 0)
    throw std::runtime_error(target + ": no face of the output makes a shell, so there is nothing to print");
}

void SolidSink::write(MeshSink& sink) {
  auto& part = static_cast<SolidSink&>(sink);
  add_solid_report(report_, part.report_, part.unit_volumes_);
  file_unit_volumes_.insert(file_unit_volumes_.end(), part.unit_volumes_.begin(), part.unit_volumes_.end());
  write_solids(part);
  part.unit_volumes_.clear();
  part.report_ = empty_solid_report();
}

}  // namespace anygeo
