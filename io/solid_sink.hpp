// The last generation as solids to print, streamed as a mesh file is (io/mesh_sink.hpp): each part
// of the run makes its faces' shells (io/solid_shell.hpp) and encodes them in parallel, and the
// file writes the parts in order, so that its bytes are the same for every thread count and task
// size. STL and 3MF share this; each face is its own shell.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/mesh_sink.hpp"
#include "io/solid_shell.hpp"

namespace anygeo {

struct SolidInfo {
  MeshInfo mesh;
  SolidSettings solid;
  // A facade's panels, by root: 3MF writes an object of each. Empty: one object of every face.
  std::vector<std::string> panels;
};

class SolidSink : public MeshSink {
 public:
  explicit SolidSink(const SolidInfo& info);
  // What the file holds; once joined, the whole run's.
  const SolidReport& report() const { return report_; }
  // Each unit's volume in the file's order, as the report's volume adds them: what a split run's
  // part tells its merge, whose volume is then bit for bit the whole run's.
  const std::vector<double>& unit_volumes() const { return file_unit_volumes_; }

 protected:
  // Before a part's shells: its faces have `corners` corners, and each face of n corners makes at
  // most 8n triangles (a frame's), so that a format can make room once.
  virtual void expect(std::size_t corners) = 0;
  // A format's encoding of one unit of work's shells (a 3MF object, a run of STL facets). `face`
  // indexes the part's columns_ (its rule, material and root).
  virtual void begin_unit(std::uint32_t root) = 0;
  virtual void add_shell(const Shell& shell, std::size_t face) = 0;
  virtual void end_unit() = 0;
  // Writes a part's encoded shells to the file, and forgets them.
  virtual void write_solids(SolidSink& part) = 0;
  const SolidInfo& info() const { return info_; }
  // At close, for both formats: a file of no solid is nothing a printer or a slicer can take.
  void refuse_without_shells(const std::string& target) const;

 private:
  void encode() final;
  void write(MeshSink& sink) final;
  SolidInfo info_;
  ShellMaker maker_;
  Shell shell_;
  SolidReport report_;
  // Each unit's volume, added into the report's in the file's order: the sum is then the same for
  // every grouping of units into parts.
  std::vector<double> unit_volumes_;
  std::vector<double> file_unit_volumes_;
};

std::unique_ptr<SolidSink> make_stl_sink(class AtomicFile& file, const SolidInfo& info);
// A binary STL's 84 bytes before its facets: the comment (never beginning "solid", which readers
// take for ASCII) and the triangle count.
std::string binary_stl_header(const std::string& comment, std::uint32_t triangles);
// An ASCII STL's first line, "solid COMMENT", and its last, "endsolid COMMENT".
std::string ascii_stl_line(const char* word, const std::string& comment);
// The 3MF core specification's package: the model (streamed to a scratch file beside the output,
// then zipped with its content types and relationship at close), an object per unit of work,
// gathered into an object of components per panel, each panel a build item; base materials from
// the program's materials or, without, from the rule that made each face.
std::unique_ptr<SolidSink> make_threemf_sink(class AtomicFile& file, const SolidInfo& info);

}  // namespace anygeo
