// `--color-by size|generation|rule|area|jaggedness`: a colour per face and the legend that
// explains it. Categories get a qualitative palette; area and jaggedness, which span orders of
// magnitude, a perceptual ramp (viridis) on a log scale.
#pragma once

#include <string>
#include <vector>

#include "program/bytecode.hpp"
#include "io/scene.hpp"

namespace anygeo {

enum class ColorBy { size, generation, rule, area, jaggedness };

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
  // `rule_names` by rule index: the makers the faces record.
  Coloring(ColorBy by, const Scene& scene, const std::vector<std::string>& rule_names);
  Rgb of(std::size_t face) const;
  const Legend& legend() const { return legend_; }
  static Rgb ramp(float t);  // t in [0, 1]

 private:
  float position(float value) const;  // on the log ramp
  ColorBy by_;
  const Scene& scene_;
  std::vector<Rgb> by_key_;  // categorical: indexed by size, rule (+1) or generation
  float lo_ = 0, hi_ = 1;
  Legend legend_;
};

// Parses "size", "rule", ...; throws std::runtime_error naming the choices.
ColorBy parse_color_by(const std::string& name);
// Whether a colouring reads the seed's measures, which a SceneSink then has to compute.
inline bool needs_measures(ColorBy by) { return by == ColorBy::area || by == ColorBy::jaggedness; }

}  // namespace anygeo
