#include "python/arrays.hpp"

#include <memory>

namespace py = pybind11;

namespace anygeo::python {
namespace {

// A numpy array over a vector's buffer, which the array now owns; `shape` is in elements of T,
// or of its scalars when T is a triple.
template <typename Scalar, typename Vector>
py::array owning(Vector&& values, std::vector<py::ssize_t> shape) {
  auto* owner = new Vector(std::move(values));
  py::capsule free(owner, [](void* p) { delete static_cast<Vector*>(p); });
  return py::array_t<Scalar>(shape, reinterpret_cast<const Scalar*>(owner->data()), free);
}

}  // namespace

py::dict to_numpy(MeshArrays&& mesh) {
  const auto faces = static_cast<py::ssize_t>(mesh.face_sizes.size());
  const auto corners = static_cast<py::ssize_t>(mesh.face_corners.size());
  const auto vertices = static_cast<py::ssize_t>(mesh.positions.size());
  static_assert(sizeof(std::array<float, 3>) == 3 * sizeof(float), "positions are contiguous floats, V x 3");
  py::dict out;
  out["positions"] = owning<float>(std::move(mesh.positions), {vertices, 3});
  out["face_sizes"] = owning<std::uint8_t>(std::move(mesh.face_sizes), {faces});
  out["face_corners"] = owning<std::uint32_t>(std::move(mesh.face_corners), {corners});
  out["face_starts"] = owning<std::uint64_t>(std::move(mesh.face_starts), {faces});
  out["rule"] = owning<std::uint32_t>(std::move(mesh.rule), {faces});
  out["root"] = owning<std::uint32_t>(std::move(mesh.root), {faces});
  out["material"] = owning<std::uint32_t>(std::move(mesh.material), {faces});
  out["generation_made"] = owning<std::uint8_t>(std::move(mesh.generation_made), {faces});
  return out;
}

std::vector<Face> faces_of(const py::object& positions_in, const py::object& sizes_in, const py::object& corners_in) {
  constexpr int kAnyNumbers = py::array::c_style | py::array::forcecast;
  const auto positions = py::array_t<float, kAnyNumbers>::ensure(positions_in);
  const auto sizes = py::array_t<std::int64_t, kAnyNumbers>::ensure(sizes_in);
  const auto corners = py::array_t<std::int64_t, kAnyNumbers>::ensure(corners_in);
  if (!positions || positions.ndim() != 2 || positions.shape(1) != 3)
    throw py::value_error("start: positions must be an array of V x 3 numbers");
  if (!sizes || sizes.ndim() != 1)
    throw py::value_error("start: face_sizes must be a one-dimensional array of integers");
  if (!corners || corners.ndim() != 1)
    throw py::value_error("start: face_corners must be a one-dimensional array of integers");
  return faces_of_arrays(positions.data(), static_cast<std::size_t>(positions.shape(0)), sizes.data(),
                         static_cast<std::size_t>(sizes.shape(0)), corners.data(),
                         static_cast<std::size_t>(corners.shape(0)));
}

}  // namespace anygeo::python
