// A DXF file as dxflib writes one for AutoCAD 2000 (AC1015), with what AutoCAD and ezdxf need
// that dxflib leaves out: its header, tables and blocks, an entities section the caller fills,
// and the objects section and end, checked for a short write. The seed's drawing (dxf_sink) and
// the laser's cut sheet (cut_sheet) are both written through it.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "io/atomic_file.hpp"

class DL_Dxf;
class DL_WriterA;

namespace anygeo {

class OwnedObjectsWriter;

class DxfDocument {
 public:
  // Writes to the file's temporary path (commit the file after close()), up to its entities:
  // `write_layers` writes the LAYER table (dxflib's tableLayers .. tableEnd); `units`, where
  // given, is the header's $INSUNITS (4: millimetres).
  DxfDocument(AtomicFile& file, const std::function<void(DL_Dxf&, DL_WriterA&)>& write_layers,
              std::optional<int> units = std::nullopt);
  ~DxfDocument();
  DxfDocument(const DxfDocument&) = delete;
  DxfDocument& operator=(const DxfDocument&) = delete;
  DL_Dxf& dxf() { return *dxf_; }
  DL_WriterA& writer();
  // Entities are numbered on from here (after the tables' and blocks' handles), one each.
  unsigned long first_entity_handle() const { return first_handle_; }
  // Ends the entities, writes the objects and the end; throws where the file came out short.
  void close();

 private:
  AtomicFile& file_;
  std::unique_ptr<DL_Dxf> dxf_;
  std::unique_ptr<OwnedObjectsWriter> writer_;
  unsigned long first_handle_ = 0;
};

}  // namespace anygeo
