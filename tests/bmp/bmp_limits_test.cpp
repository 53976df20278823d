// Regression (issue #7 malformed suite): a side longer than 8192 is a damaged or hostile
// header (a 100000 x 1 texture passed every other check and then overflowed the MDL's 16-bit
// texture coordinates in the compiler); 8192 itself is still read.
#include "core/error.h"
#include "importers/bmp/bmp_reader.h"

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

namespace {

void put_u32(std::string& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + size_t(i)] = char((v >> (8 * i)) & 0xff);
}

// An 8-bit BMP of width x |height| with a full palette and zero pixels.
std::string bmp(int32_t width, int32_t height) {
  const size_t stride = (size_t(width) + 3) / 4 * 4;
  const size_t rows = size_t(height < 0 ? -int64_t(height) : height);
  std::string s(54 + 1024 + stride * rows, '\0');
  s[0] = 'B', s[1] = 'M';
  put_u32(s, 2, uint32_t(s.size()));
  put_u32(s, 10, 54 + 1024);
  put_u32(s, 14, 40);
  put_u32(s, 18, uint32_t(width));
  put_u32(s, 22, uint32_t(height));
  s[26] = 1, s[28] = 8;
  return s;
}

int64_t refused_at(const std::string& bytes) {
  try {
    gb::parse_bmp(bytes, "big.bmp");
  } catch (const gb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 8192"), std::string::npos) << e.what();
    return e.where().byte_offset;
  }
  ADD_FAILURE() << "accepted";
  return -1;
}

TEST(BmpLimits, SidesAboveXashLimitAreRefusedAtTheirField) {
  EXPECT_EQ(refused_at(bmp(100000, 1)), 18);
  EXPECT_EQ(refused_at(bmp(8193, 1)), 18);
  EXPECT_EQ(refused_at(bmp(1, 100000)), 22);
  EXPECT_EQ(refused_at(bmp(1, -8193)), 22);
}

TEST(BmpLimits, SideOf8192IsRead) {
  const gb::Image wide = gb::parse_bmp(bmp(8192, 1), "wide.bmp");
  EXPECT_EQ(wide.width, 8192);
  const gb::Image tall = gb::parse_bmp(bmp(1, -8192), "tall.bmp");
  EXPECT_EQ(tall.height, 8192);
}

} // namespace
