// The zip archive a download carries an OBJ and its .mtl in, read back by two readers of their
// own: Info-ZIP's `unzip -t` (it checks every CRC) and Python's zipfile.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "api/anygeo.hpp"
#include "io/crc32.hpp"
#include "support.hpp"

namespace anygeo {
namespace {

// The standard's check value, and a CRC carried on across pieces of every length around the
// eight bytes a step: what the whole gives, as a member read in pieces of a megabyte is.
TEST(Crc32, GivesTheCheckValueAndTheSameAcrossPiecesOfAnyLength) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32(0, reinterpret_cast<const unsigned char*>(check.data()), check.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(0, nullptr, 0), 0u);
  std::vector<unsigned char> bytes(1000);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i * 131 + (i >> 3));
  const std::uint32_t whole = crc32(0, bytes.data(), bytes.size());
  for (std::size_t cut = 0; cut <= 17; ++cut)
    EXPECT_EQ(crc32(crc32(0, bytes.data(), cut), bytes.data() + cut, bytes.size() - cut), whole) << cut;
  EXPECT_EQ(whole, 0x298A27D5u);  // Python's zlib.crc32 of the same bytes
}

class ZipArchive : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_.path("shape.obj"), std::ios::binary) << "mtllib shape.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream bytes(dir_.path("every.bin"), std::ios::binary);
    for (int i = 0; i < 70000; ++i) bytes.put(static_cast<char>(i * 7 % 256));
    std::ofstream(dir_.path("empty.mtl"), std::ios::binary);
  }
  std::vector<ZipMember> members() const {
    return {{"shape.obj", dir_.path("shape.obj")},
            {"every.bin", dir_.path("every.bin")},
            {"empty.mtl", dir_.path("empty.mtl")}};
  }
  // Each member's name, size and whether its bytes are those of the file it was made from.
  std::string read_back(const std::string& zip) const {
    std::string out;
    EXPECT_EQ(test::run_command("/usr/bin/python3 -c \"import sys, zipfile\nz = zipfile.ZipFile(sys.argv[1])\n"
                                "assert z.testzip() is None\nfor i in z.infolist():\n"
                                "  print(i.filename, i.file_size, i.compress_type, z.read(i) == open(sys.argv[2] + '/' "
                                "+ i.filename, 'rb').read())\" " +
                                    zip + " " + dir_.path(""),
                                out),
              0)
        << out;
    return out;
  }
  std::string unzip_test(const std::string& zip) const {
    std::string out;
    EXPECT_EQ(test::run_command("unzip -t " + zip, out), 0) << out;
    return out;
  }
  test::TempDir dir_{"zip"};
};

TEST_F(ZipArchive, HoldsEachFileStoredAsItIsForUnzipAndPythonToReadBack) {
  const std::string zip = dir_.path("both.zip");
  write_zip(zip, members());
  EXPECT_EQ(read_back(zip), "shape.obj 49 0 True\nevery.bin 70000 0 True\nempty.mtl 0 0 True\n");
  EXPECT_NE(unzip_test(zip).find("No errors detected"), std::string::npos);
  EXPECT_EQ(test::read_text(zip).find("PK\x06\x06"), std::string::npos) << "a small archive needs no ZIP64 records";
}

TEST_F(ZipArchive, PastTheZip64ThresholdWritesZip64RecordsThatReadersFollow) {
  const std::string zip = dir_.path("big.zip");
  write_zip(zip, members(), 0);
  const std::string bytes = test::read_text(zip);
  EXPECT_NE(bytes.find("PK\x06\x06"), std::string::npos);  // the ZIP64 end of central directory
  EXPECT_NE(bytes.find("PK\x06\x07"), std::string::npos);  // and its locator
  EXPECT_EQ(read_back(zip), "shape.obj 49 0 True\nevery.bin 70000 0 True\nempty.mtl 0 0 True\n");
  EXPECT_NE(unzip_test(zip).find("No errors detected"), std::string::npos);
}

TEST_F(ZipArchive, AMemberThatCannotBeReadIsAnErrorThatLeavesNoArchive) {
  const std::string zip = dir_.path("none.zip");
  std::vector<ZipMember> with_missing = members();
  with_missing.push_back({"gone.obj", dir_.path("gone.obj")});
  try {
    write_zip(zip, with_missing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gone.obj: cannot read"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(zip));
}

}  // namespace
}  // namespace anygeo
