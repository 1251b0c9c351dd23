#include "runtime/face_counts.hpp"

namespace anygeo {

static bool add_product(Count& sum, Count a, Count b) {
  Count product;
  return __builtin_mul_overflow(a, b, &product) || __builtin_add_overflow(sum, product, &sum);
}

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, int generations, Unmatched unmatched) {
  return predict_counts(subdivision, subdivision.start, generations, unmatched);
}

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, const std::vector<Face>& start,
                                            int generations, Unmatched unmatched) {
  std::vector<PredictedCounts> out(generations + 1);
  for (const Face& f : start) ++out[0].by_size[f.size()];
  for (int g = 0; g <= generations; ++g) {
    PredictedCounts& now = out[g];
    if (g > 0) {
      const PredictedCounts& before = out[g - 1];
      now.overflow = before.overflow;
      for (int t = 0; t <= kMaxFaceSize; ++t) {
        if (!before.by_size[t]) continue;
        if (const RuleProgram* rule = subdivision.rule(t)) {
          for (int s = 0; s <= kMaxFaceSize; ++s)
            if (rule->children_by_size[s])
              now.overflow |= add_product(now.by_size[s], before.by_size[t], static_cast<Count>(rule->children_by_size[s]));
        } else if (unmatched == Unmatched::keep) {
          now.overflow |= add_product(now.by_size[t], before.by_size[t], 1);
        }
      }
    }
    for (int s = 0; s <= kMaxFaceSize; ++s) {
      now.overflow |= add_product(now.faces, now.by_size[s], 1);
      now.overflow |= add_product(now.corners, now.by_size[s], static_cast<Count>(s));
    }
  }
  return out;
}

}  // namespace anygeo
