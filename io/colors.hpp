// `--color-by size|generation|rule|material|area|jaggedness`: a colour per face and the legend that
// explains it. Categories get a qualitative palette; area and jaggedness, which span orders of
// magnitude, a perceptual ramp (viridis) on a log scale.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "io/scene.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

struct Rgb {
  float r, g, b;
};

struct Legend {
  std::string title;
  std::vector<std::pair<std::string, Rgb>> entries;  // categories, or the ramp's ends
  bool ramp = false;
};

class Coloring {
 public:
  // `rule_names` by rule index: the rules the faces record; `materials` by material index (0: none).
  Coloring(ColorBy by, const Scene& scene, const std::vector<std::string>& rule_names,
           const std::vector<std::string>& materials = {});
  Rgb of(std::size_t face) const;
  const Legend& legend() const { return legend_; }
  ColorBy by() const { return by_; }
  static Rgb ramp(float t);  // t in [0, 1]

 private:
  float position(float value) const;  // on the log ramp
  ColorBy by_;
  const Scene& scene_;
  std::vector<Rgb> by_key_;  // categorical: indexed by size, rule (+1) or generation
  float lo_ = 0, hi_ = 1;
  Legend legend_;
};

// A material's colour wherever it is shown (pictures, .mtl, glTF, DXF layers), fixed by its index
// so that every format and picture of one program agrees; 0 (no material) is the neutral grey.
Rgb material_color(std::uint32_t material);
// A rule's colour (--color-by rule, a 3MF's base materials without materials), by its index;
// kStartShape's is the neutral grey.
Rgb rule_color(std::uint32_t rule);

// Whether a colouring reads the seed's measures, which a SceneSink then has to compute.
inline bool needs_measures(ColorBy by) { return by == ColorBy::area || by == ColorBy::jaggedness; }

}  // namespace anygeo
