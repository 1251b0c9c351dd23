#include "runtime/placing_sink.hpp"

#include "runtime/face_geometry.hpp"

namespace anygeo {

PlacingSink::PlacingSink(Sink& downstream, const std::vector<Placement>& placements, int generation, int relabelled,
                         Renumbering renumbering)
    : downstream_(downstream),
      placements_(placements),
      generation_(generation),
      relabelled_(relabelled),
      renumbering_(renumbering) {}

PlacingSink::PlacingSink(std::unique_ptr<Sink> owned, const PlacingSink& like)
    : owned_(std::move(owned)),
      downstream_(*owned_),
      placements_(like.placements_),
      generation_(like.generation_),
      relabelled_(like.relabelled_),
      renumbering_(like.renumbering_) {}

std::unique_ptr<Sink> PlacingSink::fork() { return std::unique_ptr<Sink>(new PlacingSink(downstream_.fork(), *this)); }

void PlacingSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation != generation_) return;
  const int size = batch.size();
  auto& moved = moved_[size];
  if (!moved) moved = std::make_unique<FaceBatch>(size);
  moved->clear();
  moved->reserve(count);
  const std::uint32_t* rule = batch.rule() + begin;
  const std::uint32_t* root = batch.root() + begin;
  std::uint32_t* out_rule = moved->rule();
  std::uint32_t* out_root = moved->root();
  for (std::size_t i = 0; i < count; ++i) {
    const Placement& p = placements_[root[i]];
    const bool reverse = p.mirrors();
    for (int corner = 0; corner < size; ++corner) {
      const Corner point = p.apply(corner_of(batch, begin + i, corner));
      // Reversed from the second corner on, so the first corner stays first.
      const int to = reverse && corner > 0 ? size - corner : corner;
      for (int axis = 0; axis < 3; ++axis) moved->plane(to * 3 + axis)[i] = point[axis];
    }
    out_rule[i] = rule[i] == kStartShape ? kStartShape : rule[i] + renumbering_.rule_offset;
    out_root[i] = renumbering_.root >= 0 ? static_cast<std::uint32_t>(renumbering_.root) : root[i];
  }
  if (const std::vector<std::uint32_t>* map = renumbering_.materials) {
    const std::uint32_t* material = batch.material() + begin;
    std::uint32_t* out_material = moved->material();
    for (std::size_t i = 0; i < count; ++i)
      out_material[i] = map->empty() ? kNoMaterial : (*map)[material[i] < map->size() ? material[i] : kNoMaterial];
  }
  // Relabelled, each face still says its own generation: the panel's, or its making's.
  moved->keep_generations(true);
  for (std::size_t i = 0; i < count; ++i) moved->generation_made()[i] = batch.generation_made_in(begin + i, generation);
  moved->grow(count);
  downstream_.consume(relabelled_, *moved, 0, count);
}

}  // namespace anygeo
