// Inputs that are small on disk and huge in memory (issue #12): a glb holding a 16000 x 16000
// PNG of 775 KB (87 s and 5 GiB before), unused image entries (12 GiB), an SMD with more
// triangles than a submodel may have (2.5 GiB before compile said so). Each must be refused
// before the cost, naming the file, the image and its size or the SMD's line; a legal large
// texture (8192 x 8192, exactly the default budget) still converts. The PNGs are made here.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include <cstdint>
#include <cstring>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;
using nlohmann::json;

void put32_big(std::string& out, uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out += char((value >> shift) & 0xFF);
}

void put_chunk(std::string& png, const char* type, const std::string& data) {
  put32_big(png, uint32_t(data.size()));
  const std::string typed = type + data;
  png += typed;
  put32_big(png,
            uint32_t(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()))));
}

// A grey PNG of one value, its rows deflated one at a time (the raw image is never held).
std::string one_colour_png(uint32_t width, uint32_t height) {
  std::string header;
  put32_big(header, width);
  put32_big(header, height);
  header += std::string("\x08\x00\x00\x00\x00", 5); // 8-bit grey, deflate, no filter, no interlace
  z_stream z{};
  deflateInit(&z, Z_BEST_SPEED);
  std::string row(size_t(width) + 1, char(0x80));
  row[0] = 0; // filter type None
  std::string idat;
  char buffer[1 << 16];
  for (uint32_t y = 0; y <= height; ++y) {
    const bool last = y == height;
    z.next_in = reinterpret_cast<Bytef*>(last ? nullptr : row.data());
    z.avail_in = last ? 0 : uInt(row.size());
    do {
      z.next_out = reinterpret_cast<Bytef*>(buffer);
      z.avail_out = sizeof buffer;
      deflate(&z, last ? Z_FINISH : Z_NO_FLUSH);
      idat.append(buffer, sizeof buffer - z.avail_out);
    } while (z.avail_out == 0);
  }
  deflateEnd(&z);
  std::string png("\x89PNG\r\n\x1a\n", 8);
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", idat);
  put_chunk(png, "IEND", "");
  return png;
}

struct Glb {
  json document;
  std::string binary;
};

Glb crate() {
  const std::string& bytes = crate_glb();
  const uint32_t json_length = u32(bytes, 12);
  Glb glb{json::parse(bytes.substr(20, json_length)), {}};
  const size_t bin = 20 + json_length;
  glb.binary = bytes.substr(bin + 8, u32(bytes, bin));
  return glb;
}

std::string join(Glb glb) {
  glb.binary.append((4 - glb.binary.size() % 4) % 4, '\0'); // chunks end 4-byte aligned
  glb.document["buffers"][0]["byteLength"] = glb.binary.size();
  std::string text = glb.document.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  std::string out = "glTF";
  put32(out, 2);
  put32(out, uint32_t(12 + 8 + text.size() + 8 + glb.binary.size()));
  put32(out, uint32_t(text.size()));
  out += "JSON" + text;
  put32(out, uint32_t(glb.binary.size()));
  return out + std::string("BIN\0", 4) + glb.binary;
}

// Appends `png` to the BIN chunk as a new image; returns its index.
int add_image(Glb& glb, const std::string& png, const std::string& name) {
  glb.binary.append((4 - glb.binary.size() % 4) % 4, '\0');
  json view = {{"buffer", 0}, {"byteOffset", glb.binary.size()}, {"byteLength", png.size()}};
  glb.binary += png;
  glb.document["buffers"][0]["byteLength"] = glb.binary.size();
  glb.document["bufferViews"].push_back(view);
  const int view_index = int(glb.document["bufferViews"].size()) - 1;
  glb.document["images"].push_back(
      {{"bufferView", view_index}, {"mimeType", "image/png"}, {"name", name}});
  return int(glb.document["images"].size()) - 1;
}

// Another image with the bytes of image `of` (same buffer view).
int add_image_alias(Glb& glb, int of, const std::string& name) {
  json image = glb.document["images"][size_t(of)];
  image["name"] = name;
  glb.document["images"].push_back(image);
  return int(glb.document["images"].size()) - 1;
}

void use_image_for_every_texture(Glb& glb, int image) {
  for (auto& texture : glb.document["textures"]) texture["source"] = image;
}

TEST(MalformedBudget, OneHugePngIsRefusedBeforeDecoding) {
  ASSERT_FALSE(crate_glb().empty());
  Glb glb = crate();
  const int big = add_image(glb, one_colour_png(16000, 16000), "huge");
  use_image_for_every_texture(glb, big);
  const CaseDirs dirs = case_dirs("budget/huge_png");
  const fs::path input = dirs.in / "huge.glb";
  write_bytes(input, join(glb));
  EXPECT_LT(fs::file_size(input), size_t(2) << 20); // small on disk
  expect_info_and_convert_fail("huge png", input, "huge.mdl", Position::kObject, dirs.out);
  const RunResult run =
      run_cli("convert " + quoted(input.string()) + " " + quoted((dirs.out / "huge.mdl").string()));
  EXPECT_NE(run.output.find("image " + std::to_string(big) + " (huge): 16000 x 16000"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("--max-pixels"), std::string::npos) << run.output;
  // A larger budget lets the same file through the check (not decoded here: only the option).
  const RunResult help = run_cli("convert --help");
  EXPECT_NE(help.output.find("--max-pixels"), std::string::npos);
}

TEST(MalformedBudget, UnusedImagesAreNeverDecoded) {
  ASSERT_FALSE(crate_glb().empty());
  Glb glb = crate();
  const int big = add_image(glb, one_colour_png(16000, 16000), "unused0");
  for (int i = 1; i < 5; ++i) add_image_alias(glb, big, "unused" + std::to_string(i));
  const fs::path dir = scratch_dir("malformed/budget/unused");
  write_bytes(dir / "unused.glb", join(glb));
  // Five 16000 x 16000 images (1.3 billion pixels) that no material uses: the crate converts
  // as if they were not there, well within the time limit a decode of them would break.
  const RunResult run = run_shell("timeout -k 5 20 " + quoted(cli_path().string()) + " convert " +
                                  quoted((dir / "unused.glb").string()) + " " +
                                  quoted((dir / "unused.mdl").string()));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  write_bytes(dir / "plain.glb", crate_glb());
  ASSERT_EQ(run_cli("convert " + quoted((dir / "plain.glb").string()) + " " +
                    quoted((dir / "plain.mdl").string()))
                .exit_code,
            0);
  EXPECT_TRUE(gb::read_file(dir / "unused.mdl") == gb::read_file(dir / "plain.mdl"));
}

TEST(MalformedBudget, TwoImagesOverTheBudgetTogether) {
  ASSERT_FALSE(crate_glb().empty());
  Glb glb = crate();
  // Two materials' textures, 6000 x 6000 each: 72 million pixels, more than 64 x 2^20.
  const int first = add_image(glb, one_colour_png(6000, 6000), "first");
  const int second = add_image_alias(glb, first, "second");
  use_image_for_every_texture(glb, first);
  glb.document["textures"].push_back({{"source", second}});
  json material = glb.document["materials"][0];
  material["pbrMetallicRoughness"]["baseColorTexture"]["index"] =
      glb.document["textures"].size() - 1;
  glb.document["materials"].push_back(material);
  json& mesh = glb.document["meshes"][0];
  json primitive = mesh["primitives"][0];
  primitive["material"] = glb.document["materials"].size() - 1;
  mesh["primitives"].push_back(primitive);
  const CaseDirs dirs = case_dirs("budget/two_images");
  const fs::path input = dirs.in / "two.glb";
  write_bytes(input, join(glb));
  expect_info_and_convert_fail("two images", input, "two.mdl", Position::kObject, dirs.out);
  // Raising the budget lets it convert.
  const RunResult raised = run_cli("convert " + quoted(input.string()) + " " +
                                   quoted((dirs.out / "two.mdl").string()) + " --max-pixels 80");
  EXPECT_EQ(raised.exit_code, 0) << raised.output;
  fs::remove_all(dirs.out);
}

TEST(MalformedBudget, ALegal8192TextureStillConverts) {
  ASSERT_FALSE(crate_glb().empty());
  Glb glb = crate();
  use_image_for_every_texture(glb, add_image(glb, one_colour_png(8192, 8192), "large"));
  const fs::path dir = scratch_dir("malformed/budget/legal");
  write_bytes(dir / "large.glb", join(glb));
  const RunResult run = run_cli("convert " + quoted((dir / "large.glb").string()) + " " +
                                quoted((dir / "large.mdl").string()));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "large.mdl"));
}

TEST(MalformedBudget, ObjTextureOverTheBudget) {
  // The prop's texture replaced by a 16000 x 16000 PNG: refused before it is decoded.
  const CaseDirs dirs = case_dirs("budget/obj");
  for (const char* name : {"prop.obj", "prop.mtl"})
    write_bytes(dirs.in / name, gb::read_file(source_dir() / "fixtures/blender" / name));
  write_bytes(dirs.in / "prop_wood.png", one_colour_png(16000, 16000));
  const fs::path input = dirs.in / "prop.obj";
  expect_clean_failure(
      {"huge obj texture",
       "convert " + quoted(input.string()) + " " + quoted((dirs.out / "prop.mdl").string()),
       input.string(), Position::kNone, dirs.out});
  const RunResult run =
      run_cli("convert " + quoted(input.string()) + " " + quoted((dirs.out / "prop.mdl").string()));
  EXPECT_NE(run.output.find("16000 x 16000 pixels"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--max-pixels"), std::string::npos) << run.output;
}

// The crate's reference SMD with its triangles repeated until there are `count`.
std::string smd_with_triangles(size_t count) {
  const std::string smd = gb::read_file(source_dir() / "fixtures/crate/crate_ref.smd");
  const size_t begin = smd.find('\n', smd.find("triangles")) + 1;
  const size_t end = smd.rfind("end");
  const std::string block = smd.substr(begin, end - begin);
  size_t per_block = 0;
  for (size_t at = 0; at < block.size(); at = block.find('\n', at) + 1) ++per_block;
  per_block /= 4;
  std::string out = smd.substr(0, begin);
  for (size_t made = 0; made < count; made += per_block) out += block;
  return out + "end\n";
}

TEST(MalformedBudget, SmdOverTheTriangleLimitFailsAtItsLine) {
  const CaseDirs dirs = case_dirs("budget/triangles");
  for (const char* name : {"crate.qc", "crate.bmp", "crate_idle.smd", "crate_open.smd"})
    write_bytes(dirs.in / name, gb::read_file(source_dir() / "fixtures/crate" / name));
  write_bytes(dirs.in / "crate_ref.smd", smd_with_triangles(30000));
  const fs::path qc = dirs.in / "crate.qc";
  expect_clean_failure(
      {"compile",
       "compile " + quoted(qc.string()) + " -q -o " + quoted((dirs.out / "crate.mdl").string()),
       "crate_ref.smd", Position::kLine, dirs.out});
  const fs::path smd = dirs.in / "crate_ref.smd";
  expect_clean_failure(
      {"convert smd",
       "convert " + quoted(smd.string()) + " " + quoted((dirs.out / "crate.mdl").string()),
       "crate_ref.smd", Position::kLine, dirs.out});
  const RunResult run =
      run_cli("convert " + quoted(smd.string()) + " " + quoted((dirs.out / "crate.mdl").string()));
  EXPECT_NE(run.output.find("more than 20000 triangles"), std::string::npos) << run.output;
  // info still describes it, with the exact count, and convert to glTF has no such limit.
  const RunResult info = run_cli("info " + quoted(smd.string()) + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const json description = json::parse(info.output);
  EXPECT_GE(description["triangle_count"].get<size_t>(), 30000u);
  EXPECT_EQ(description["meshes"][0]["triangles"], description["triangle_count"]);
}

} // namespace
