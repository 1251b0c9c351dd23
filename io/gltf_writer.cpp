#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include "io/gltf_writer.hpp"

#include <fmt/format.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <vector>

#include "runtime/batch.hpp"
#include "runtime/face_geometry.hpp"

namespace anygeo {
namespace {

// Appends a vertex attribute (or the indices) to the one buffer, as its own view and accessor.
int add_accessor(tinygltf::Model& model, const void* data, std::size_t bytes, std::size_t count, int type,
                 int component, int target, std::vector<double> min = {}, std::vector<double> max = {}) {
  auto& buffer = model.buffers[0].data;
  while (buffer.size() % 4) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  buffer.insert(buffer.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
  model.bufferViews.push_back(view);
  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(model.bufferViews.size() - 1);
  accessor.componentType = component;
  accessor.count = count;
  accessor.type = type;
  accessor.minValues = std::move(min);
  accessor.maxValues = std::move(max);
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

// tinygltf writes to a stream: this one hands the bytes to the file a megabyte at a time (large
// blocks straight through), rather than growing a string of the whole file and copying it out.
class FileStream final : public std::streambuf {
 public:
  explicit FileStream(AtomicFile& file) : file_(file), buffer_(1 << 20) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }

 protected:
  int_type overflow(int_type c) override {
    sync();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n < epptr() - pptr()) return std::streambuf::xsputn(s, n);
    sync();
    file_.write(s, static_cast<std::size_t>(n));
    return n;
  }
  int sync() override {
    file_.write(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return 0;
  }

 private:
  AtomicFile& file_;
  std::vector<char> buffer_;
};

std::array<float, 3> unit_normal(const Scene& scene, std::size_t f) {
  const auto n = newell_normal(&scene.faces.positions[scene.starts[f]], scene.size(f));
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 1e-30)) return {0, 0, 1};  // a degenerate face still needs a unit normal
  return {static_cast<float>(n[0] / len), static_cast<float>(n[1] / len), static_cast<float>(n[2] / len)};
}

// What each corner carries beside its position, its box, and by material (one list without
// materials) each face's fan of size - 2 triangles, in face order.
struct CornerColumns {
  std::vector<float> normals, colors, rules, roots;
  std::vector<double> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  bool by_material = false;
  std::vector<std::vector<std::uint32_t>> indices;
};

CornerColumns corner_columns(const Scene& scene, const Coloring& coloring, const std::vector<std::string>& materials) {
  const std::size_t vertices = scene.faces.positions.size();
  CornerColumns c;
  c.normals.reserve(vertices * 3);
  c.colors.reserve(vertices * 3);
  c.rules.reserve(vertices);
  c.roots.reserve(vertices);
  c.by_material = !materials.empty() && scene.faces.material.size() == scene.face_count();
  c.indices.resize(c.by_material ? materials.size() : 1);
  c.indices[0].reserve(c.by_material ? 0 : 3 * (vertices - std::min(vertices, 2 * scene.face_count())));
  for (const auto& p : scene.faces.positions)
    for (int a = 0; a < 3; ++a) c.lo[a] = std::min<double>(c.lo[a], p[a]), c.hi[a] = std::max<double>(c.hi[a], p[a]);
  for (std::size_t f = 0; f < scene.face_count(); ++f) {
    const auto n = unit_normal(scene, f);
    // Viewers multiply the vertex colour into the material's: coloured by material, the material says it all.
    const Rgb rgb = c.by_material && coloring.by() == ColorBy::material ? Rgb{1, 1, 1} : coloring.of(f);
    const float rule = scene.faces.rule[f] == kStartShape ? -1.0f : static_cast<float>(scene.faces.rule[f]);
    for (std::uint32_t v = scene.starts[f]; v < scene.starts[f + 1]; ++v) {
      c.normals.insert(c.normals.end(), n.begin(), n.end());
      c.colors.insert(c.colors.end(), {rgb.r, rgb.g, rgb.b});
      c.rules.push_back(rule);
      c.roots.push_back(static_cast<float>(scene.faces.root[f]));
    }
    auto& to = c.indices[c.by_material && scene.faces.material[f] < materials.size() ? scene.faces.material[f] : 0];
    for (std::uint32_t k = 1; k + 1 < scene.size(f); ++k)
      to.insert(to.end(), {scene.starts[f], scene.starts[f] + k, scene.starts[f] + k + 1});
  }
  return c;
}

// A material per name, in the pictures' colour of it (faces of none keep the plain one), and a
// primitive of each material's faces over the shared vertices.
void add_materials(tinygltf::Model& model, tinygltf::Mesh& mesh, tinygltf::Primitive primitive,
                   const CornerColumns& columns, const std::vector<std::string>& materials) {
  for (std::uint32_t m = 0; m < columns.indices.size(); ++m) {
    tinygltf::Material material;
    material.name = m == kNoMaterial ? "faces" : materials[m];
    material.doubleSided = true;
    material.pbrMetallicRoughness.metallicFactor = 0;
    material.pbrMetallicRoughness.roughnessFactor = 0.8;
    if (m != kNoMaterial) {
      const Rgb c = material_color(m);
      material.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, 1.0};
    }
    model.materials.push_back(material);
    const std::vector<std::uint32_t>& indices = columns.indices[m];
    if (indices.empty()) continue;
    primitive.indices = add_accessor(model, indices.data(), indices.size() * 4, indices.size(), TINYGLTF_TYPE_SCALAR,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive.material = static_cast<int>(m);
    mesh.primitives.push_back(primitive);
  }
}

// What anygeo says of the mesh beyond glTF: its generation, rule and material names, faces.
tinygltf::Value mesh_extras(const Scene& scene, const std::vector<std::string>& rule_names,
                            const std::vector<std::string>& materials, bool by_material) {
  tinygltf::Value::Array names;
  for (const std::string& name : rule_names) names.emplace_back(name);
  tinygltf::Value::Object extras;
  extras["generation"] = tinygltf::Value(scene.generation);
  extras["rules"] = tinygltf::Value(names);
  if (by_material) {
    tinygltf::Value::Array material_names;
    for (const std::string& name : materials) material_names.emplace_back(name);
    extras["materials"] = tinygltf::Value(material_names);
  }
  extras["faces"] = tinygltf::Value(static_cast<int>(scene.face_count()));
  return tinygltf::Value(extras);
}

}  // namespace

void write_glb(const Scene& scene, const Coloring& coloring, const std::vector<std::string>& rule_names,
               const std::vector<std::string>& materials, AtomicFile& file) {
  const std::size_t vertices = scene.faces.positions.size();
  const CornerColumns c = corner_columns(scene, coloring, materials);
  if (scene.face_count() == 0) throw std::runtime_error("nothing to write: the generation has no faces");

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "anygeo";
  model.buffers.resize(1);
  // Every view's size is a multiple of 4, so they follow without padding: reserved whole, the
  // buffer is never copied to grow.
  std::size_t index_count = 0;
  for (const auto& list : c.indices) index_count += list.size();
  model.buffers[0].data.reserve(vertices * (12 + 12 + 12 + 4 + 4) + index_count * 4);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  constexpr int kArray = TINYGLTF_TARGET_ARRAY_BUFFER, kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
  primitive.attributes["POSITION"] = add_accessor(model, scene.faces.positions.data(), vertices * 12, vertices,
                                                  TINYGLTF_TYPE_VEC3, kFloat, kArray, c.lo, c.hi);
  primitive.attributes["NORMAL"] =
      add_accessor(model, c.normals.data(), c.normals.size() * 4, vertices, TINYGLTF_TYPE_VEC3, kFloat, kArray);
  primitive.attributes["COLOR_0"] =
      add_accessor(model, c.colors.data(), c.colors.size() * 4, vertices, TINYGLTF_TYPE_VEC3, kFloat, kArray);
  primitive.attributes["_RULE"] =
      add_accessor(model, c.rules.data(), c.rules.size() * 4, vertices, TINYGLTF_TYPE_SCALAR, kFloat, kArray);
  primitive.attributes["_ROOT"] =
      add_accessor(model, c.roots.data(), c.roots.size() * 4, vertices, TINYGLTF_TYPE_SCALAR, kFloat, kArray);
  tinygltf::Mesh mesh;
  mesh.name = fmt::format("generation {}", scene.generation);
  add_materials(model, mesh, primitive, c, materials);
  mesh.extras = mesh_extras(scene, rule_names, materials, c.by_material);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene gltf_scene;
  gltf_scene.nodes.push_back(0);
  model.scenes.push_back(gltf_scene);
  model.defaultScene = 0;

  FileStream to_file(file);
  std::ostream out(&to_file);
  out.exceptions(std::ios::badbit);  // the file's own error, not a silent bad stream
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw std::runtime_error(file.target() + ": cannot encode the glTF");
  out.flush();
}

}  // namespace anygeo
