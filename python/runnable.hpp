// What a Python program or facade runs: either compiled file, planned alike.
#pragma once

#include <variant>

#include "api/anygeo.hpp"

namespace anygeo::python {

using Runnable = std::variant<Program, Facade>;

inline Plan plan_of(const Runnable& runnable, RunSettings settings) {
  return std::visit([&](const auto& compiled) { return plan(compiled, std::move(settings)); }, runnable);
}

}  // namespace anygeo::python
