// Damaged copies of the crate as .glb (compiled and converted here) through `info` and
// `convert x.glb out/x.mdl`: accessors and buffer views pointing outside their buffers, counts
// x1000, missing objects, node cycles. Each must fail naming the file and the glTF object
// ("accessor 3", "buffer view 0"), with status 1 and nothing written.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <functional>
#include <utility>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;
using nlohmann::json;

struct Glb {
  json document;
  std::string binary; // the BIN chunk
};

Glb split_glb(const std::string& bytes) {
  const uint32_t json_length = u32(bytes, 12);
  Glb glb{json::parse(bytes.substr(20, json_length)), {}};
  const size_t bin = 20 + json_length;
  if (bin + 8 <= bytes.size()) glb.binary = bytes.substr(bin + 8, u32(bytes, bin));
  return glb;
}

std::string join_glb(const Glb& glb) {
  std::string text = glb.document.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  std::string out = "glTF";
  put32(out, 2);
  put32(out, uint32_t(12 + 8 + text.size() + (glb.binary.empty() ? 0 : 8 + glb.binary.size())));
  put32(out, uint32_t(text.size()));
  out += "JSON" + text;
  if (!glb.binary.empty()) {
    put32(out, uint32_t(glb.binary.size()));
    out += std::string("BIN\0", 4) + glb.binary;
  }
  return out;
}

void expect_glb_fails(const std::string& label, const std::function<void(Glb&)>& damage) {
  ASSERT_FALSE(crate_glb().empty());
  Glb glb = split_glb(crate_glb());
  damage(glb);
  const CaseDirs dirs = case_dirs("gltf/" + label);
  const fs::path input = dirs.in / (label + ".glb");
  write_bytes(input, join_glb(glb));
  expect_info_and_convert_fail(label, input, label + ".mdl", Position::kObject, dirs.out);
}

// The accessor holding the first primitive's positions.
json& position_accessor(Glb& glb) {
  const int index = glb.document["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  return glb.document["accessors"][size_t(index)];
}

TEST(MalformedGltf, AccessorOutsideItsBuffer) {
  expect_glb_fails("accessor_offset", [](Glb& g) { position_accessor(g)["byteOffset"] = 1 << 20; });
  expect_glb_fails("accessor_count_x1000", [](Glb& g) {
    json& a = position_accessor(g);
    a["count"] = a["count"].get<int64_t>() * 1000;
  });
  expect_glb_fails("accessor_count_huge",
                   [](Glb& g) { position_accessor(g)["count"] = int64_t(1) << 40; });
  expect_glb_fails("accessor_view_missing",
                   [](Glb& g) { position_accessor(g)["bufferView"] = 999; });
}

TEST(MalformedGltf, BufferViewOutsideItsBuffer) {
  expect_glb_fails("view_length", [](Glb& g) {
    for (json& view : g.document["bufferViews"]) view["byteLength"] = 1 << 26;
  });
  expect_glb_fails("view_offset", [](Glb& g) {
    for (json& view : g.document["bufferViews"]) view["byteOffset"] = uint32_t(1) << 31;
  });
  expect_glb_fails("view_buffer_missing", [](Glb& g) {
    for (json& view : g.document["bufferViews"]) view["buffer"] = 7;
  });
  expect_glb_fails("buffer_longer_than_chunk",
                   [](Glb& g) { g.document["buffers"][0]["byteLength"] = g.binary.size() * 1000; });
  expect_glb_fails("binary_chunk_truncated", [](Glb& g) { g.binary.resize(g.binary.size() / 2); });
  expect_glb_fails("binary_chunk_truncated_aligned",
                   [](Glb& g) { g.binary.resize(g.binary.size() / 8 * 4); });
}

TEST(MalformedGltf, NodeCycles) {
  expect_glb_fails("node_cycle", [](Glb& g) {
    json& nodes = g.document["nodes"];
    nodes[0]["children"] = json::array({1});
    nodes[1]["children"] = json::array({0});
  });
  expect_glb_fails("node_own_child",
                   [](Glb& g) { g.document["nodes"][0]["children"] = json::array({0}); });
}

// The bytes of image 0's PNG inside the BIN chunk: offset and length.
std::pair<size_t, size_t> first_png(const Glb& glb) {
  const int view = glb.document["images"][0]["bufferView"];
  const json& v = glb.document["bufferViews"][size_t(view)];
  return {v.value("byteOffset", size_t(0)), v["byteLength"].get<size_t>()};
}

void put_big_endian(std::string& bytes, size_t at, uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + size_t(i)] = char(value >> (24 - 8 * i));
}

TEST(MalformedGltf, AbsurdTextureSizes) {
  // The PNG's IHDR width and height (bytes 16 and 20 of the PNG) rewritten.
  struct Size {
    const char* label;
    uint32_t width, height;
  };
  for (const Size size : {Size{"png_0x0", 0, 0}, Size{"png_100000x1", 100000, 1},
                          Size{"png_1x100000", 1, 100000}, Size{"png_60000x60000", 60000, 60000}}) {
    expect_glb_fails(size.label, [&](Glb& g) {
      const size_t at = first_png(g).first;
      ASSERT_EQ(g.binary.substr(at + 12, 4), "IHDR");
      put_big_endian(g.binary, at + 16, size.width);
      put_big_endian(g.binary, at + 20, size.height);
    });
  }
}

TEST(MalformedGltf, DamagedTexture) {
  expect_glb_fails("png_pixels_garbage", [](Glb& g) {
    const auto [at, length] = first_png(g);
    for (size_t i = 40; i < length; ++i) g.binary[at + i] = char(i * 7);
  });
  expect_glb_fails("png_cut_after_header", [](Glb& g) {
    const auto [at, length] = first_png(g);
    for (size_t i = 33; i < length; ++i) g.binary[at + i] = 0;
  });
}

} // namespace
