// DXF, as the seed's Processing export wrote it (dxflib, AutoCAD 2000 format): every face
// fan-triangulated into 3DFACE entities (four points each, the fourth repeating the third, as
// Processing writes triangles), and every face's outline as LINE entities, one per edge, unless
// asked not to. Entities go on a layer per generation and rule ("g5_Q12"), so a designer can
// switch rules on and off in Rhino or AutoCAD. Streamed: parts are written as they are joined.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "io/atomic_file.hpp"
#include "io/dxf_document.hpp"
#include "program/bytecode.hpp"
#include "runtime/sink.hpp"

class DL_Dxf;
class DL_WriterA;

namespace anygeo {

class DxfSink final : public Sink {
 public:
  // Writes to the file's temporary path; commit the file after close().
  // `rule_names` by rule index name the layers; a face with a material (an index into
  // `materials`, which is empty where the program has none) is on its material's layer instead.
  DxfSink(AtomicFile& file, const std::vector<std::string>& rule_names, const std::vector<std::string>& materials,
          int generation, bool outlines);
  ~DxfSink() override;
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  std::unique_ptr<Sink> fork() override;
  void join(Sink& sink) override;
  void close();
  std::size_t face_entities() const { return faces_; }
  std::size_t line_entities() const { return lines_; }
  // Entities are numbered on from here (after the tables' and blocks' handles), one each, and the
  // OBJECTS section's new handles after them: what a merge of parts renumbers.
  unsigned long first_entity_handle() const { return document_->first_entity_handle(); }

 private:
  DxfSink(const std::vector<std::string>& rule_names, const std::vector<std::string>& materials, int generation);
  std::string layer(std::uint32_t rule) const;
  std::string layer(std::uint32_t rule, std::uint32_t material) const;
  void write_layers(DL_Dxf& dxf, DL_WriterA& dw);

  const std::vector<std::string>& rule_names_;
  const std::vector<std::string>& materials_;
  int generation_;
  bool outlines_ = true;
  std::unique_ptr<DxfDocument> document_;  // the root's; parts write none
  // A part's faces, as the library records faces (unindexed; materials where the program has some).
  MeshArrays columns_;
  std::size_t faces_ = 0, lines_ = 0;
};

}  // namespace anygeo
