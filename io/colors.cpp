#include "io/colors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "api/anygeo.hpp"
#include "runtime/batch.hpp"

namespace anygeo {

// Tableau's ten colours: distinct at a glance, and none too dark to shade.
static const Rgb kCategories[] = {{0.306f, 0.475f, 0.655f}, {0.949f, 0.557f, 0.169f}, {0.882f, 0.341f, 0.349f},
                                  {0.463f, 0.718f, 0.698f}, {0.349f, 0.631f, 0.310f}, {0.929f, 0.788f, 0.282f},
                                  {0.690f, 0.478f, 0.631f}, {1.000f, 0.616f, 0.655f}, {0.612f, 0.459f, 0.373f},
                                  {0.729f, 0.690f, 0.675f}};

Rgb Coloring::ramp(float t) {
  // Viridis at six stops, interpolated linearly.
  static const Rgb stops[] = {{0.267f, 0.005f, 0.329f}, {0.255f, 0.267f, 0.529f}, {0.164f, 0.471f, 0.557f},
                              {0.134f, 0.659f, 0.518f}, {0.478f, 0.820f, 0.318f}, {0.993f, 0.906f, 0.144f}};
  t = std::clamp(t, 0.0f, 1.0f) * 5;
  const int i = std::min(4, static_cast<int>(t));
  const float u = t - i;
  return {stops[i].r + (stops[i + 1].r - stops[i].r) * u, stops[i].g + (stops[i + 1].g - stops[i].g) * u,
          stops[i].b + (stops[i + 1].b - stops[i].b) * u};
}

Rgb material_color(std::uint32_t material) {
  return material == kNoMaterial ? kCategories[9] : kCategories[(material - 1) % 9];
}

Rgb rule_color(std::uint32_t rule) { return rule == kStartShape ? kCategories[9] : kCategories[rule % 9]; }

Coloring::Coloring(ColorBy by, const Scene& scene, const std::vector<std::string>& rule_names,
                   const std::vector<std::string>& materials)
    : by_(by), scene_(scene) {
  switch (by) {
    case ColorBy::size: {
      legend_.title = "faces by size";
      by_key_.resize(kMaxFaceSize + 1);
      std::vector<bool> present(kMaxFaceSize + 1);
      for (std::size_t f = 0; f < scene.face_count(); ++f) present[scene.size(f)] = true;
      for (int size = 0; size <= kMaxFaceSize; ++size) {
        // Fixed per size, so that pictures of different generations agree.
        by_key_[size] = kCategories[(size + 7) % 10];
        if (!present[size]) continue;
        legend_.entries.push_back({size_name(size), by_key_[size]});
      }
      break;
    }
    case ColorBy::rule: {
      legend_.title = "made by rule";
      by_key_.push_back(rule_color(kStartShape));
      for (std::size_t r = 0; r < rule_names.size(); ++r) by_key_.push_back(rule_color(static_cast<std::uint32_t>(r)));
      std::vector<bool> present(by_key_.size());
      for (std::uint32_t m : scene.faces.rule) present[m == kStartShape ? 0 : m + 1] = true;
      if (present[0]) legend_.entries.push_back({"start shape", by_key_[0]});
      for (std::size_t r = 0; r < rule_names.size(); ++r)
        if (present[r + 1]) legend_.entries.push_back({rule_names[r], by_key_[r + 1]});
      break;
    }
    case ColorBy::material: {
      legend_.title = "material";
      const std::size_t known = std::max<std::size_t>(1, materials.size());
      for (std::uint32_t m = 0; m < known; ++m) by_key_.push_back(material_color(m));
      std::vector<bool> present(known);
      for (std::uint32_t m : scene.faces.material) present[m < known ? m : 0] = true;
      if (scene.faces.material.empty() && scene.face_count())
        present[kNoMaterial] = true;  // a program without materials
      for (std::uint32_t m = 0; m < known; ++m)
        if (present[m])
          legend_.entries.push_back({m == kNoMaterial ? std::string("no material") : materials[m], by_key_[m]});
      break;
    }
    case ColorBy::generation: {
      // Each face's own: a face kept, or left by its guards, keeps the colour of when it was made.
      legend_.title = "generation";
      const std::uint32_t last =
          scene.faces.generation_made.empty()
              ? 0
              : *std::max_element(scene.faces.generation_made.begin(), scene.faces.generation_made.end());
      std::vector<bool> present(last + 1);
      for (std::uint32_t g : scene.faces.generation_made) present[g] = true;
      for (std::uint32_t g = 0; g <= last; ++g) {
        by_key_.push_back(kCategories[g % 10]);
        if (present[g]) legend_.entries.push_back({fmt::format("{}", g), by_key_[g]});
      }
      break;
    }
    case ColorBy::area:
    case ColorBy::jaggedness: {
      const auto& values = by == ColorBy::area ? scene.faces.area : scene.faces.jaggedness;
      lo_ = INFINITY;
      hi_ = -INFINITY;
      for (float v : values)
        if (v > 0 && std::isfinite(v)) lo_ = std::min(lo_, v), hi_ = std::max(hi_, v);
      if (!(lo_ <= hi_)) lo_ = hi_ = 1;
      legend_.title = by == ColorBy::area ? "area (log scale)" : "jaggedness, perimeter / area (log scale)";
      legend_.ramp = true;
      legend_.entries = {{fmt::format("{:.3g}", lo_), ramp(0)}, {fmt::format("{:.3g}", hi_), ramp(1)}};
      break;
    }
  }
}

float Coloring::position(float v) const {
  if (!(v > 0)) return 0;
  if (!std::isfinite(v)) return 1;
  return hi_ > lo_ ? (std::log(v) - std::log(lo_)) / (std::log(hi_) - std::log(lo_)) : 0.5f;
}

Rgb Coloring::of(std::size_t f) const {
  switch (by_) {
    case ColorBy::size: return by_key_[scene_.size(f)];
    case ColorBy::rule: return by_key_[scene_.faces.rule[f] == kStartShape ? 0 : scene_.faces.rule[f] + 1];
    case ColorBy::material:
      return by_key_[f < scene_.faces.material.size() && scene_.faces.material[f] < by_key_.size()
                         ? scene_.faces.material[f]
                         : 0];
    case ColorBy::generation: return by_key_[scene_.faces.generation_made[f]];
    case ColorBy::area: return ramp(position(scene_.faces.area[f]));
    case ColorBy::jaggedness: return ramp(position(scene_.faces.jaggedness[f]));
  }
  return by_key_[0];
}

ColorBy parse_color_by(const std::string& name) {
  if (name == "size") return ColorBy::size;
  if (name == "generation") return ColorBy::generation;
  if (name == "rule") return ColorBy::rule;
  if (name == "material") return ColorBy::material;
  if (name == "area") return ColorBy::area;
  if (name == "jaggedness") return ColorBy::jaggedness;
  throw std::runtime_error("--color-by " + name +
                           ": the choices are size, generation, rule, material, area, jaggedness");
}

}  // namespace anygeo
