// The seed's Subdivision 43 as plain scalar C++, one object per node as its Processing sketch
// has them (*Facade, Any Geometry*, "Class of Subdivision 43"), with the listing's slips
// resolved: the quad branch declares its shift like the others, the pentagon's unused w2 is
// dropped. The runtime is compared against this bit for bit.
#pragma once

#include <memory>
#include <vector>

namespace anygeo::seed {

struct Node {
  float x, y, z;
  int g;
};

struct Face {
  std::vector<const Node*> nodes;
  int g;
};

class Subdivision43 {
 public:
  Subdivision43();
  void subdivide(int g);  // replaces every face of generation g by its children in g + 1
  const std::vector<Face>& faces() const { return faces_; }
  std::size_t node_count() const { return nodes_.size(); }

 private:
  const Node* node(float x, float y, float z, int g);
  void face(std::vector<const Node*> nodes, int g);

  std::vector<std::unique_ptr<Node>> nodes_;  // allNodes
  std::vector<Face> faces_;                   // allFaces
};

}  // namespace anygeo::seed

namespace anygeo::seed {

// The seed's Face.getArea() and getPerimeter(), one face at a time.
float area(const Face& f);
float perimeter(const Face& f);

}  // namespace anygeo::seed
