// BMP reader and writer on hand-built files: layouts the corpus lacks (top-down, V5 headers,
// short palettes, 24/32-bit, odd bfOffBits) and malformed input, which must be refused with a
// gb::Error naming the file and a byte offset.
#include "core/error.h"
#include "exporters/bmp/bmp_writer.h"
#include "importers/bmp/bmp_reader.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

void put_u16(std::string& s, size_t at, uint32_t v) {
  s[at] = char(v & 0xff);
  s[at + 1] = char((v >> 8) & 0xff);
}

void put_u32(std::string& s, size_t at, uint32_t v) {
  put_u16(s, at, v & 0xffff);
  put_u16(s, at + 2, v >> 16);
}

// Bytes of a BMP built by hand (not by the writer under test): 40-byte header, `colors`
// palette entries (colour i = (i, 2i, 3i) mod 256 as RGB), `rows` given bottom row first,
// each already padded by the caller.
std::string make_bmp(int width, int height, int bits, uint32_t colors,
                     const std::vector<std::string>& rows) {
  std::string s(54, '\0');
  s[0] = 'B';
  s[1] = 'M';
  uint32_t palette_entries = bits == 8 ? (colors ? colors : 256) : 0;
  put_u32(s, 10, 54 + 4 * palette_entries);
  put_u32(s, 14, 40);
  put_u32(s, 18, uint32_t(width));
  put_u32(s, 22, uint32_t(height));
  put_u16(s, 26, 1);
  put_u16(s, 28, uint32_t(bits));
  put_u32(s, 46, colors);
  for (uint32_t i = 0; i < palette_entries; ++i) {
    s.push_back(char((3 * i) & 0xff)); // B
    s.push_back(char((2 * i) & 0xff)); // G
    s.push_back(char(i & 0xff));       // R
    s.push_back('\0');
  }
  for (const std::string& row : rows) s += row;
  put_u32(s, 2, uint32_t(s.size()));
  return s;
}

// A 5x3 8-bit image: rows padded from 5 to 8 bytes. Pixel (x, y from top) = 10 * y + x.
std::vector<std::string> rows_5x3() {
  std::vector<std::string> rows;
  for (int y = 2; y >= 0; --y) {
    std::string row;
    for (int x = 0; x < 5; ++x) row.push_back(char(10 * y + x));
    row += std::string(3, '\0');
    rows.push_back(row);
  }
  return rows;
}

std::string small_bmp() {
  return make_bmp(5, 3, 8, 0, rows_5x3());
}

// Runs the parser and returns the error text; fails the test when nothing was thrown.
std::string error_of(const std::string& bytes) {
  try {
    gb::parse_bmp(bytes, "broken.bmp");
  } catch (const gb::Error& e) {
    EXPECT_GE(e.where().byte_offset, 0) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no gb::Error thrown";
  return {};
}

void expect_refused(const std::string& bytes, const std::string& words) {
  std::string what = error_of(bytes);
  EXPECT_NE(what.find("broken.bmp"), std::string::npos) << what;
  EXPECT_NE(what.find("byte"), std::string::npos) << what;
  EXPECT_NE(what.find(words), std::string::npos) << what;
}

TEST(BmpReader, PaddedBottomUpRowsBecomeTopDown) {
  gb::Image image = gb::parse_bmp(small_bmp(), "small.bmp");
  ASSERT_EQ(image.width, 5);
  ASSERT_EQ(image.height, 3);
  EXPECT_EQ(image.format, gb::PixelFormat::Indexed8);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(image.pixels[size_t(y * 5 + x)], 10 * y + x);
  EXPECT_EQ(image.palette[7 * 3 + 0], 7);
  EXPECT_EQ(image.palette[7 * 3 + 1], 14);
  EXPECT_EQ(image.palette[7 * 3 + 2], 21);
  EXPECT_EQ(image.palette_colors, 256);
}

TEST(BmpReader, TopDownNegativeHeight) {
  std::vector<std::string> rows = rows_5x3();
  std::vector<std::string> top_down(rows.rbegin(), rows.rend());
  std::string bytes = make_bmp(5, -3, 8, 0, top_down);
  gb::Image image = gb::parse_bmp(bytes, "t.bmp");
  gb::Image expected = gb::parse_bmp(small_bmp(), "t.bmp");
  EXPECT_EQ(image.height, 3);
  EXPECT_TRUE(image == expected);
}

TEST(BmpReader, ShortPaletteLeavesTheRestBlack) {
  std::string bytes = make_bmp(5, 3, 8, 16, rows_5x3());
  gb::Image image = gb::parse_bmp(bytes, "p.bmp");
  EXPECT_EQ(image.palette_colors, 16);
  EXPECT_EQ(image.palette[15 * 3 + 2], 45);
  for (size_t i = 16 * 3; i < 768; ++i) EXPECT_EQ(image.palette[i], 0) << i;
  EXPECT_EQ(image.pixels[size_t(2 * 5 + 4)], 24); // pixels read right after the 16 entries
}

TEST(BmpReader, V5InfoHeaderIsSkippedByBiSize) {
  std::string plain = small_bmp();
  std::string v5 = plain.substr(0, 54) + std::string(124 - 40, '\x5a') + plain.substr(54);
  put_u32(v5, 14, 124);
  put_u32(v5, 10, 14 + 124 + 1024);
  put_u32(v5, 2, uint32_t(v5.size()));
  EXPECT_TRUE(gb::parse_bmp(v5, "a.bmp") == gb::parse_bmp(plain, "a.bmp"));
}

TEST(BmpReader, HonoursBfOffBitsGapAndFallsBackWhenItPointsIntoThePalette) {
  std::string plain = small_bmp();
  gb::Image expected = gb::parse_bmp(plain, "a.bmp");
  std::string gap = plain.substr(0, 1078) + std::string(6, '\x77') + plain.substr(1078);
  put_u32(gap, 10, 1078 + 6);
  EXPECT_TRUE(gb::parse_bmp(gap, "a.bmp") == expected);
  std::string zero = plain;
  put_u32(zero, 10, 0);
  EXPECT_TRUE(gb::parse_bmp(zero, "a.bmp") == expected);
  std::string inside = plain;
  put_u32(inside, 10, 600);
  EXPECT_TRUE(gb::parse_bmp(inside, "a.bmp") == expected);
}

TEST(BmpReader, TwentyFourBitBecomesRgba) {
  // 2x2, rows of 6 bytes padded to 8; bottom row: blue, green; top row: red, white.
  std::string bottom = std::string("\xff\x00\x00\x00\xff\x00", 6) + std::string(2, '\0');
  std::string top = std::string("\x00\x00\xff\xff\xff\xff", 6) + std::string(2, '\0');
  gb::Image image = gb::parse_bmp(make_bmp(2, 2, 24, 0, {bottom, top}), "c.bmp");
  EXPECT_EQ(image.format, gb::PixelFormat::Rgba8);
  std::vector<uint8_t> expected = {255, 0, 0,   255, 255, 255, 255, 255,
                                   0,   0, 255, 255, 0,   255, 0,   255};
  EXPECT_EQ(image.pixels, expected);
}

TEST(BmpReader, ThirtyTwoBitKeepsAlphaOrTreatsAllZeroAsOpaque) {
  std::string row = std::string("\x01\x02\x03\x00\x04\x05\x06\x00", 8);
  gb::Image opaque = gb::parse_bmp(make_bmp(2, 1, 32, 0, {row}), "d.bmp");
  EXPECT_EQ(opaque.pixels, (std::vector<uint8_t>{3, 2, 1, 255, 6, 5, 4, 255}));
  row[3] = '\x80';
  gb::Image alpha = gb::parse_bmp(make_bmp(2, 1, 32, 0, {row}), "d.bmp");
  EXPECT_EQ(alpha.pixels, (std::vector<uint8_t>{3, 2, 1, 128, 6, 5, 4, 0}));
}

TEST(BmpReader, RefusesTruncationAtEveryHeaderStage) {
  std::string bytes = small_bmp();
  for (size_t size : {0, 1, 2, 10, 14, 17, 30, 53, 54, 500, 1077, 1078, 1090, 1101})
    expect_refused(bytes.substr(0, size), "");
  expect_refused(bytes.substr(0, 1), "truncated");
  expect_refused(bytes.substr(0, 40), "info header");
  expect_refused(bytes.substr(0, 500), "palette");
  expect_refused(bytes.substr(0, 1090), "pixel array too short");
}

TEST(BmpReader, RefusesBadMagic) {
  std::string bytes = small_bmp();
  bytes[0] = 'P';
  expect_refused(bytes, "BM");
}

TEST(BmpReader, RefusesUnpaddedRowsAndSaysSo) {
  // What mdldec writes for widths that are not a multiple of 4: 5 bytes a row.
  std::vector<std::string> rows = rows_5x3();
  for (std::string& row : rows) row.resize(5);
  expect_refused(make_bmp(5, 3, 8, 0, rows), "rows are unpadded");
}

TEST(BmpReader, RefusesHugeDimensions) {
  // Sides above 8192 are refused before the pixel array is measured (bmp_limits_test.cpp).
  std::string bytes = small_bmp();
  put_u32(bytes, 18, 0x7fffffff);
  put_u32(bytes, 22, 0x7fffffff);
  expect_refused(bytes, "more than 8192");
  std::string negative = small_bmp();
  put_u32(negative, 22, 0x80000000u); // INT32_MIN rows, top-down
  expect_refused(negative, "more than 8192");
  std::string wide24 = make_bmp(2, 1, 24, 0, {std::string(8, '\0')});
  put_u32(wide24, 18, 0x7fffffff);
  put_u32(wide24, 22, 0x7fffffff);
  expect_refused(wide24, "more than 8192");
}

TEST(BmpReader, RefusesZeroAndNegativeWidthAndZeroHeight) {
  std::string bytes = small_bmp();
  put_u32(bytes, 18, 0);
  expect_refused(bytes, "width 0");
  put_u32(bytes, 18, uint32_t(-5));
  expect_refused(bytes, "width -5");
  bytes = small_bmp();
  put_u32(bytes, 22, 0);
  expect_refused(bytes, "height is 0");
}

TEST(BmpReader, RefusesCompressionAndOtherDepths) {
  std::string rle = small_bmp();
  put_u32(rle, 30, 1);
  expect_refused(rle, "RLE8");
  put_u32(rle, 30, 2);
  expect_refused(rle, "RLE4");
  for (uint32_t bits : {1u, 4u, 16u}) {
    std::string bytes = small_bmp();
    put_u16(bytes, 28, bits);
    expect_refused(bytes, std::to_string(bits) + "-bit");
  }
  std::string planes = small_bmp();
  put_u16(planes, 26, 2);
  expect_refused(planes, "plane");
  std::string colors = small_bmp();
  put_u32(colors, 46, 257);
  expect_refused(colors, "257");
  std::string core_header = small_bmp();
  put_u32(core_header, 14, 12); // OS/2 BITMAPCOREHEADER
  expect_refused(core_header, "info header of 12");
}

TEST(BmpReader, RefusesPixelOffsetPastTheEnd) {
  std::string bytes = small_bmp();
  put_u32(bytes, 10, 5000);
  expect_refused(bytes, "past the end");
}

TEST(BmpReader, ReadBmpNamesTheMissingFile) {
  try {
    gb::read_bmp("/nonexistent/folder/missing.bmp");
    ADD_FAILURE() << "no error";
  } catch (const gb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.bmp"), std::string::npos);
  }
}

TEST(BmpWriter, RoundTripKeepsPixelsAndPalette) {
  for (int width : {1, 2, 3, 4, 5, 37}) {
    gb::Image image;
    image.name = "r.bmp";
    image.width = width;
    image.height = 7;
    for (int i = 0; i < width * 7; ++i) image.pixels.push_back(uint8_t(i * 37 + 11));
    for (size_t i = 0; i < 768; ++i) image.palette[i] = uint8_t(i * 7 + 3);
    std::string bytes = gb::write_bmp(image);
    size_t stride = size_t(width + 3) / 4 * 4;
    EXPECT_EQ(bytes.size(), 1078 + stride * 7);
    EXPECT_EQ(uint8_t(bytes[2]) | uint8_t(bytes[3]) << 8, int(bytes.size()));
    EXPECT_EQ(uint8_t(bytes[10]) | uint8_t(bytes[11]) << 8, 1078);
    // The last image row is the first file row; row padding is zero.
    EXPECT_EQ(uint8_t(bytes[1078]), image.pixels[size_t(6 * width)]);
    for (size_t x = size_t(width); x < stride; ++x) EXPECT_EQ(bytes[1078 + x], '\0');
    EXPECT_TRUE(gb::parse_bmp(bytes, "r.bmp") == image) << width;
  }
}

TEST(BmpWriter, RefusesWhatItCannotWrite) {
  gb::Image rgba;
  rgba.name = "x.bmp";
  rgba.format = gb::PixelFormat::Rgba8;
  rgba.width = rgba.height = 1;
  rgba.pixels.assign(4, 0);
  EXPECT_THROW(gb::write_bmp(rgba), gb::Error);
  gb::Image wrong;
  wrong.width = 3;
  wrong.height = 3;
  wrong.pixels.assign(8, 0);
  EXPECT_THROW(gb::write_bmp(wrong), gb::Error);
  gb::Image empty;
  EXPECT_THROW(gb::write_bmp(empty), gb::Error);
}

} // namespace
