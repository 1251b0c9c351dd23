// The last generation held whole, with each face's attributes and the seed's measures: what the
// pictures (PNG, SVG) and glTF need, since they sort, scale or index the whole mesh at once.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "runtime/sink.hpp"

namespace anygeo {

struct Scene {
  int generation = 0;
  std::vector<std::array<float, 3>> corners;  // face after face
  std::vector<std::uint32_t> starts{0};       // face f owns corners[starts[f] .. starts[f+1])
  std::vector<std::uint32_t> rule, root;
  std::vector<std::uint32_t> material;         // by Subdivision::materials, when the program has materials; else empty
  std::vector<std::uint32_t> generation_made;  // the generation each face was made in (FaceBatch::generation_made)
  std::vector<float> area, jaggedness;         // the seed's getArea and getJaggedness, when measured

  std::size_t face_count() const { return starts.size() - 1; }
  std::uint32_t size(std::size_t f) const { return starts[f + 1] - starts[f]; }
};

class SceneSink final : public Sink {
 public:
  // `measured`: also the seed's area and jaggedness of every face, which only colouring by them reads.
  // `materials`: also each face's material, which batches keep only when the program has materials.
  explicit SceneSink(int generation, bool measured = false, bool materials = false)
      : measured_(measured), materials_(materials) {
    scene_.generation = generation;
  }
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  std::unique_ptr<Sink> fork() override {
    return std::make_unique<SceneSink>(scene_.generation, measured_, materials_);
  }
  void join(Sink& sink) override;
  const Scene& scene() const { return scene_; }

 private:
  Scene scene_;
  bool measured_, materials_;
  std::vector<float> area_, perimeter_, jaggedness_;
  std::vector<std::uint8_t> non_finite_;
};

}  // namespace anygeo
