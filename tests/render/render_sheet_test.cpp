// `render --sheet`: its layout (a row per sequence, a tile per skin family and bodygroup
// choice, labels), and render + sheet on every corpus model and fixture.
#include "tests/render/render_fixture.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

constexpr int kTile = 160, kLabel = 12; // exporters/render/sheet.h, sheet.cpp

// White label ink in the strip that starts at row `y`.
size_t ink_in_strip(const render::RgbaImage& image, int y) {
  size_t ink = 0;
  for (int row = y; row < y + kLabel; ++row)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = &image.pixels[(size_t(row) * size_t(image.width) + size_t(x)) * 4];
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) ++ink;
    }
  return ink;
}

TEST(RenderSheet, ARowPerSequenceAndATilePerSkinAndBody) {
  const fs::path dir = scratch_dir("render_sheet_layout");
  const fs::path character = source_dir() / "fixtures" / "blender" / "character.glb";
  const RunResult run = run_cli("render -q " + quoted(character.string()) + " --sheet " +
                                quoted((dir / "sheet.png").string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const render::RgbaImage sheet = read_png(dir / "sheet.png");
  // idle and walk (three frames each), then the skins row (one family): no bodygroup choice.
  EXPECT_EQ(sheet.width, 3 * kTile);
  EXPECT_EQ(sheet.height, 3 * (kTile + kLabel));
  for (int row = 0; row < 3; ++row) EXPECT_GT(ink_in_strip(sheet, row * (kTile + kLabel)), 40u);

  const fs::path qc = write_plate_model(dir / "plate", PlateTexture::Skins);
  const RunResult plate = run_cli("render -q " + quoted(qc.string()) + " --sheet " +
                                  quoted((dir / "plate.png").string()));
  ASSERT_EQ(plate.exit_code, 0) << plate.output;
  const render::RgbaImage two = read_png(dir / "plate.png");
  // idle; skins (2 tiles); bodygroups (plate, spike).
  EXPECT_EQ(two.width, 3 * kTile);
  EXPECT_EQ(two.height, 3 * (kTile + kLabel));
  // The two skin tiles: red then blue at their centres (lit, so compare channels).
  const int y = (kTile + kLabel) + kLabel + kTile / 2;
  const uint8_t* red = &two.pixels[(size_t(y) * size_t(two.width) + kTile / 2) * 4];
  const uint8_t* blue = &two.pixels[(size_t(y) * size_t(two.width) + kTile + kTile / 2) * 4];
  EXPECT_GT(red[0], red[2]);
  EXPECT_GT(blue[2], blue[0]);
}

bool is_companion(const fs::path& file) {
  const std::string stem = file.stem().string();
  if (stem.size() < 2) return false;
  const fs::path folder = file.parent_path();
  auto exists_mdl = [&](const std::string& s) { return fs::exists(folder / (s + ".mdl")); };
  const char last = stem.back();
  if ((last == 'T' || last == 't') && exists_mdl(stem.substr(0, stem.size() - 1))) return true;
  return stem.size() > 2 && std::isdigit(static_cast<unsigned char>(stem[stem.size() - 1])) &&
         std::isdigit(static_cast<unsigned char>(stem[stem.size() - 2])) &&
         exists_mdl(stem.substr(0, stem.size() - 2));
}

TEST(RenderSheet, EveryCorpusModelAndFixture) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<fs::path> models;
  for (const auto& entry : fs::recursive_directory_iterator(corpus / "mdl"))
    if (entry.path().extension() == ".mdl" && !is_companion(entry.path()))
      models.push_back(entry.path());
  for (const char* fixture : {"blender/character.glb", "blender/prop.glb", "blender/turret.glb",
                              "blender/walker.fbx", "blender/prop.obj", "crate/crate.qc"})
    models.push_back(source_dir() / "fixtures" / fixture);
  std::sort(models.begin(), models.end());
  ASSERT_GT(models.size(), 10u);
  const fs::path dir = scratch_dir("render_every_model");
  int n = 0;
  for (const fs::path& model : models) {
    const fs::path png = dir / (std::to_string(n) + ".png");
    const fs::path sheet = dir / (std::to_string(n++) + "_sheet.png");
    const RunResult run =
        run_cli("render -q " + quoted(model.string()) + " " + quoted(png.string()) +
                " --size 96x96 --sheet " + quoted(sheet.string()));
    // A model the reader refuses (null.mdl has no bones) is refused by render the same way.
    if (run.exit_code != 0) {
      EXPECT_EQ(run.exit_code, 1) << model << run.output;
      EXPECT_NE(run.output.find(model.filename().string()), std::string::npos) << run.output;
      continue;
    }
    EXPECT_EQ(read_png(png).width, 96) << model;
    EXPECT_GE(read_png(sheet).width, 3 * kTile) << model;
  }
}

// Every corpus source (glTF, FBX, OBJ, QC) is drawn as the .mdl it becomes: render and sheet
// succeed wherever convert does, and a source convert refuses is refused with the same words.
TEST(RenderSheet, EveryCorpusSourceRendersWhereItConverts) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<fs::path> sources;
  for (const char* kind : {"gltf", "fbx", "obj", "hl-sources"})
    for (const auto& entry : fs::recursive_directory_iterator(corpus / kind)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".glb" || ext == ".gltf" || ext == ".fbx" || ext == ".FBX" || ext == ".obj" ||
          ext == ".qc")
        sources.push_back(fs::absolute(entry.path()));
    }
  std::sort(sources.begin(), sources.end());
  ASSERT_GT(sources.size(), 20u);
  const fs::path dir = fs::absolute(scratch_dir("render_every_source"));
  size_t drawn = 0;
  for (const fs::path& source : sources) {
    // From the source's folder, as a QC's paths expect.
    const std::string in_folder =
        "cd " + quoted(source.parent_path().string()) + " && " + quoted(cli_path().string()) + " ";
    const RunResult run = run_shell(in_folder + "render -q " + quoted(source.string()) + " " +
                                    quoted((dir / "x.png").string()) + " --size 64x64 --sheet " +
                                    quoted((dir / "sheet.png").string()) + " 2>&1");
    if (run.exit_code == 0) {
      ++drawn;
      EXPECT_EQ(read_png(dir / "x.png").width, 64) << source;
      continue;
    }
    const RunResult convert = run_shell(in_folder + "convert " + quoted(source.string()) + " " +
                                        quoted((dir / "x.mdl").string()) + " 2>&1");
    EXPECT_NE(convert.exit_code, 0) << source << " converts but does not render: " << run.output;
    const std::string first_line = run.output.substr(0, run.output.find('\n'));
    EXPECT_NE(convert.output.find(first_line), std::string::npos)
        << source << "\nrender: " << run.output << "\nconvert: " << convert.output;
  }
  EXPECT_GT(drawn, sources.size() * 3 / 4);
}

} // namespace
} // namespace gb::test
