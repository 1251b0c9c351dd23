// The library's documents (api/documents.hpp) as Python's own values: objects as dicts (in their
// order), arrays as lists, numbers as int or float, null as None. What Python's diagnostics,
// check reports, statistics and parameters are, so that they are the command line's documents.
#pragma once

#include <pybind11/pybind11.h>

#include "api/documents.hpp"

namespace anygeo::python {

pybind11::object python_value(const Json& value);

}  // namespace anygeo::python
