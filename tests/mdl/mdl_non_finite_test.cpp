// Regressions (issue #7 malformed suite): NaN and infinite floats are refused at the byte they
// are stored at; a companion that is there but empty is an error, not a missing companion.
#include "core/error.h"
#include "core/file_source.h"
#include "core/files.h"
#include "formats/mdl/mdl_layout.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace {

namespace fs = std::filesystem;
using namespace gb;

int32_t get32(const std::string& bytes, size_t at) {
  int32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

// The byte offset of the gb::Error that parsing `bytes` throws (-1 and a failure if none).
int64_t error_byte(const std::string& bytes, const std::string& needle) {
  try {
    parse_mdl(bytes, {}, {}, "m.mdl");
    ADD_FAILURE() << "parsed without error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    return e.where().byte_offset;
  }
  return -1;
}

std::string with_float(std::string bytes, size_t at, float value) {
  std::memcpy(bytes.data() + at, &value, 4);
  return bytes;
}

TEST(MdlNonFinite, NanAndInfinityAreRefusedAtTheirByte) {
  GB_REQUIRE_CORPUS(corpus);
  const std::string mdl = read_file(corpus / "mdl/assimp-hl1/chrome_sphere.mdl");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const size_t bone = size_t(get32(mdl, offsetof(mdl::Header, boneindex)));
  const size_t value = bone + offsetof(mdl::Bone, value) + 8;
  EXPECT_EQ(error_byte(with_float(mdl, value, nan), "is NaN"), int64_t(value));
  const size_t scale = bone + offsetof(mdl::Bone, scale) + 20;
  EXPECT_EQ(error_byte(with_float(mdl, scale, -inf), "is infinite"), int64_t(scale));
  const size_t eye = offsetof(mdl::Header, eyeposition) + 4;
  EXPECT_EQ(error_byte(with_float(mdl, eye, inf), "eyeposition"), int64_t(eye));
  const size_t fps =
      size_t(get32(mdl, offsetof(mdl::Header, seqindex))) + offsetof(mdl::SequenceDesc, fps);
  EXPECT_EQ(error_byte(with_float(mdl, fps, nan), "fps"), int64_t(fps));
}

TEST(MdlNonFinite, EmptyTextureCompanionIsAnError) {
  GB_REQUIRE_CORPUS(corpus);
  MemoryFileSource files;
  files.add("m/man.mdl", read_file(corpus / "mdl/assimp-hl1/man.mdl"));
  files.add("m/manT.mdl", "");
  try {
    read_mdl("m/man.mdl", files);
    ADD_FAILURE() << "an empty manT.mdl was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "m/manT.mdl") << e.what();
    EXPECT_EQ(e.where().byte_offset, 0) << e.what();
  }
}

} // namespace
