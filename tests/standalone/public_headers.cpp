// Compiled by a test with no folder of the project on its include path but a copy of the two
// public headers: what a program of one's own sees. Only the standard library and nlohmann's
// JSON (for the documents header) are there besides.
#include "api/anygeo.hpp"
#include "api/documents.hpp"

int main() {
  anygeo::RunSettings settings{.generations = 6};
  anygeo::MeshArrays faces;
  anygeo::Json document = anygeo::Json::object();
  return settings.generations + static_cast<int>(faces.face_sizes.size() + document.size()) == 6 ? 0 : 1;
}
