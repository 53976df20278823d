// Damaged and absurd 8-bit BMPs through `info` and through `compile` of the crate's QC, whose
// texture they replace: each must fail with "crate.bmp: byte N", status 1 and nothing written.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

struct BmpShape {
  int32_t width = 4, height = 4;
  uint16_t bits = 8;
  uint32_t compression = 0;
  uint32_t colors_used = 256;
  int64_t pixel_bytes = -1;  // -1: as many as width, height and row padding need
  uint32_t pixel_offset = 0; // 0: right after the palette
};

void put(std::string& out, uint32_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out += char((value >> (8 * i)) & 0xff);
}

std::string make_bmp(const BmpShape& s) {
  const int64_t stride = (int64_t(s.width) * s.bits / 8 + 3) / 4 * 4;
  const int64_t rows = s.height < 0 ? -int64_t(s.height) : s.height;
  const int64_t pixels = s.pixel_bytes >= 0 ? s.pixel_bytes : std::max<int64_t>(0, stride * rows);
  const uint32_t palette_end = 14 + 40 + 4 * std::min<uint32_t>(s.colors_used, 256);
  std::string out = "BM";
  put(out, uint32_t(palette_end + pixels), 4);
  put(out, 0, 4);
  put(out, s.pixel_offset ? s.pixel_offset : palette_end, 4);
  put(out, 40, 4), put(out, uint32_t(s.width), 4), put(out, uint32_t(s.height), 4);
  put(out, 1, 2), put(out, s.bits, 2), put(out, s.compression, 4), put(out, uint32_t(pixels), 4);
  put(out, 2835, 4), put(out, 2835, 4), put(out, s.colors_used, 4), put(out, 0, 4);
  for (uint32_t i = 0; i < std::min<uint32_t>(s.colors_used, 256); ++i) put(out, i * 0x010101, 4);
  out.append(size_t(pixels), '\x01');
  return out;
}

void expect_bmp_fails(const std::string& label, const std::string& bmp) {
  const CaseDirs dirs = case_dirs("bmp/" + label);
  const fs::path texture = dirs.in / "crate.bmp";
  write_bytes(texture, bmp);
  expect_clean_failure({label + " info", "info " + quoted(texture.string()), texture.string(),
                        Position::kByte, dirs.out});
  for (const char* name : {"crate.qc", "crate_ref.smd", "crate_idle.smd", "crate_open.smd"})
    write_bytes(dirs.in / name, gb::read_file(source_dir() / "fixtures/crate" / name));
  expect_clean_failure({label + " compile",
                        "compile " + quoted((dirs.in / "crate.qc").string()) + " -q -o " +
                            quoted((dirs.out / "crate.mdl").string()),
                        texture.string(), Position::kByte, dirs.out});
}

TEST(MalformedBmp, ZeroByZero) {
  expect_bmp_fails("zero_by_zero", make_bmp({.width = 0, .height = 0}));
  expect_bmp_fails("zero_width", make_bmp({.width = 0, .height = 4}));
  expect_bmp_fails("zero_height", make_bmp({.width = 4, .height = 0}));
}

TEST(MalformedBmp, HundredThousandByOne) {
  expect_bmp_fails("wide_100000x1", make_bmp({.width = 100000, .height = 1}));
  expect_bmp_fails("tall_1x100000", make_bmp({.width = 1, .height = 100000}));
  expect_bmp_fails("huge_unbacked",
                   make_bmp({.width = 100000, .height = 100000, .pixel_bytes = 64}));
}

TEST(MalformedBmp, NegativeSizes) {
  expect_bmp_fails("negative_width", make_bmp({.width = -4, .height = 4, .pixel_bytes = 16}));
  expect_bmp_fails("min_height", make_bmp({.width = 4, .height = INT32_MIN, .pixel_bytes = 16}));
}

TEST(MalformedBmp, CountsAndOffsetsOutOfRange) {
  expect_bmp_fails("colors_1000", make_bmp({.colors_used = 1000}));
  expect_bmp_fails("pixels_past_end", make_bmp({.pixel_offset = 0x7fffffff}));
  expect_bmp_fails("pixels_short", make_bmp({.pixel_bytes = 5}));
  expect_bmp_fails("rle8", make_bmp({.compression = 1}));
  expect_bmp_fails("four_bit", make_bmp({.bits = 4}));
}

TEST(MalformedBmp, TruncatedAtEverySection) {
  const std::string bmp = make_bmp({});
  for (const size_t cut :
       {size_t(0), size_t(2), size_t(14), size_t(30), size_t(54), size_t(54 + 512)})
    expect_bmp_fails("trunc_" + std::to_string(cut), bmp.substr(0, cut));
}

} // namespace
