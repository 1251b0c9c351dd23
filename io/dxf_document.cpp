#include "io/dxf_document.hpp"

#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace anygeo {
namespace {

// What dxfEOF() writes, the last bytes of every DXF.
constexpr std::string_view kDxfEnd = "  0\nEOF\n";

bool ends_with(const std::string& path, std::string_view end) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  if (!in || size < static_cast<std::streamoff>(end.size())) return false;
  std::string tail(end.size(), '\0');
  in.seekg(size - static_cast<std::streamoff>(end.size()));
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  return in && tail == end;
}

}  // namespace

// dxflib writes the OBJECTS section's dictionaries, layouts and variables without their owners
// (group 330 after the handle), and AutoCAD and ezdxf take such a file for a damaged one. Every
// object there comes after the dictionary that lists it, so this writer notes which dictionary
// holds which handle and writes each object's owner after its handle; the root's owner is 0.
// It also writes reals as dxflib does but without its flush after each one, which made a system
// call of every coordinate (nine tenths of a DXF export's time).
class OwnedObjectsWriter final : public DL_WriterA {
 public:
  using DL_WriterA::DL_WriterA;
  void objects_follow() { objects_ = true; }

  // dxflib's text for AutoCAD 2000: 16 decimals, trailing zeros cut but one kept after the point.
  void dxfReal(int gc, double value) const override {
    char text[400];
    const int length = std::snprintf(text, sizeof text, "%.16f", value);
    const char* point = std::strchr(text, '.');
    int end = length;
    if (point) {
      const int dot = static_cast<int>(point - text);
      end = dot + 2;
      for (int i = dot + 1; i < length; ++i)
        if (text[i] != '0') end = i + 1;
      end = std::min(end, length);
    }
    text[end] = '\0';
    dxfString(gc, text);
  }

  void dxfString(int gc, const char* value) const override {
    DL_WriterA::dxfString(gc, value);
    if (objects_) note(gc, value);
  }
  void dxfString(int gc, const std::string& value) const override {
    DL_WriterA::dxfString(gc, value);
    if (objects_) note(gc, value);
  }

 private:
  void note(int gc, const std::string& value) const {
    if (gc == 0) {
      listing_ = value == "DICTIONARY" || value == "ACDBDICTIONARYWDFLT";
    } else if (gc == 5) {
      handle_ = value;
      const auto owner = owners_.find(value);
      DL_WriterA::dxfString(330, owner == owners_.end() ? std::string("0") : owner->second);
    } else if (gc == 350 && listing_) {
      owners_.emplace(value, handle_);
    }
  }

  bool objects_ = false;
  // dxflib's writing functions are const, and call these through a const writer.
  mutable bool listing_ = false;  // the object being written is a dictionary
  mutable std::string handle_;
  mutable std::map<std::string, std::string> owners_;
};

DxfDocument::DxfDocument(AtomicFile& file, const std::function<void(DL_Dxf&, DL_WriterA&)>& write_layers,
                         std::optional<int> units)
    : file_(file), dxf_(std::make_unique<DL_Dxf>()) {
  // DL_Dxf writes AutoCAD 2000 (AC1015) unless out() is asked for another version.
  writer_ = std::make_unique<OwnedObjectsWriter>(file.temporary_path().c_str(), DL_Codes::AC1015);
  if (writer_->openFailed()) throw std::runtime_error(file.target() + ": cannot write");
  DL_WriterA& dw = *writer_;
  dxf_->writeHeader(dw);
  if (units) {
    dw.dxfString(9, "$INSUNITS");
    dw.dxfInt(70, *units);
  }
  dw.sectionEnd();
  dw.sectionTables();
  dxf_->writeVPort(dw);
  dw.tableLinetypes(3);
  dxf_->writeLinetype(dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf_->writeLinetype(dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf_->writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  write_layers(*dxf_, dw);
  dw.tableStyle(1);
  // Named "Standard", as dxflib expects: only then does it keep the style's handle, which the
  // DIMSTYLE below refers to (without it the reference is whatever memory held).
  dxf_->writeStyle(dw, DL_StyleData("Standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw.tableEnd();
  dxf_->writeView(dw);
  dxf_->writeUcs(dw);
  dw.tableAppid(1);
  dxf_->writeAppid(dw, "ACAD");
  dw.tableEnd();
  dxf_->writeDimStyle(dw, 1, 1, 1, 1, 1);
  dxf_->writeBlockRecord(dw);
  dw.tableEnd();
  dw.sectionEnd();
  dw.sectionBlocks();
  for (const char* block : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
    dxf_->writeBlock(dw, DL_BlockData(block, 0, 0.0, 0.0, 0.0));
    dxf_->writeEndBlock(dw, block);
  }
  dw.sectionEnd();
  dw.sectionEntities();
  first_handle_ = dw.getNextHandle();
}

DxfDocument::~DxfDocument() = default;

DL_WriterA& DxfDocument::writer() { return *writer_; }

void DxfDocument::close() {
  DL_WriterA& dw = *writer_;
  dw.sectionEnd();
  writer_->objects_follow();
  dxf_->writeObjects(dw);
  dxf_->writeObjectsEnd(dw);
  dw.dxfEOF();
  dw.close();
  // dxflib's stream drops what it cannot write without a word (a full disk, a file size limit),
  // and writes nothing more once it failed: a file that does not end with the EOF it wrote last
  // was cut short.
  if (!ends_with(file_.temporary_path(), kDxfEnd))
    throw std::runtime_error(file_.target() + ": cannot write: the file came out short (is the disk full?)");
}

}  // namespace anygeo
