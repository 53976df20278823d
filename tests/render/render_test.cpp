// `goldbridge render` as a user runs it: the same bytes every time, what each option changes
// in the picture, and clear refusals of bad options.
#include "tests/render/render_fixture.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

const std::array<uint8_t, 3> kBlue{0, 0, 255};

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path character_glb() {
  return source_dir() / "fixtures" / "blender" / "character.glb";
}

// Renders `model` with `options` (unlit, 128x128, blue background unless said) and reads the
// picture back; an image of the size asked for whatever happened, so tests can index it.
render::RgbaImage render_to(const fs::path& model, const fs::path& png, const std::string& options,
                            const std::string& view = "front",
                            const std::string& background = "0,0,255") {
  const RunResult run = run_cli("render -q " + quoted(model.string()) + " " + quoted(png.string()) +
                                " --unlit --size 128x128 --view " + view + " --background " +
                                background + " " + options);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  render::RgbaImage image = read_png(png);
  if (image.width != 128 || image.height != 128 || image.pixels.size() != 128 * 128 * 4) {
    ADD_FAILURE() << png << " is not a 128x128 picture";
    image = render::RgbaImage{128, 128, std::vector<uint8_t>(128 * 128 * 4, 0)};
  }
  return image;
}

TEST(Render, SameBytesEveryTime) {
  const fs::path dir = scratch_dir("render_same_bytes");
  for (const char* name : {"a.png", "b.png"}) {
    const RunResult run = run_cli("render -q " + quoted(character_glb().string()) + " " +
                                  quoted((dir / name).string()) + " --seq walk --frame 7");
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const std::string a = bytes_of(dir / "a.png");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, bytes_of(dir / "b.png"));
  const render::RgbaImage image = read_png(dir / "a.png");
  EXPECT_EQ(image.width, 512); // the default size
  EXPECT_EQ(image.height, 512);
}

TEST(Render, MaskedTextureLeavesTheBackground) {
  const fs::path dir = scratch_dir("render_masked");
  const fs::path masked = write_plate_model(dir / "masked", PlateTexture::Masked);
  const fs::path plain = write_plate_model(dir / "plain", PlateTexture::Skins);
  const render::RgbaImage holes = render_to(masked, dir / "holes.png", "");
  const render::RgbaImage whole = render_to(plain, dir / "whole.png", "");
  const size_t hole_cover = covered_pixels(holes, kBlue),
               whole_cover = covered_pixels(whole, kBlue);
  // The plate fills most of the picture; half of its texture is index 255, cut out.
  EXPECT_GT(whole_cover, 128u * 128u / 3) << whole_cover;
  EXPECT_NEAR(double(hole_cover) / double(whole_cover), 0.5, 0.05) << hole_cover;
  // The drawn half keeps the texture's green; the cut half is the background.
  const uint8_t* right = &holes.pixels[(64 * 128 + 100) * 4];
  const uint8_t* left = &holes.pixels[(64 * 128 + 28) * 4];
  EXPECT_EQ(std::vector<uint8_t>(right, right + 3), (std::vector<uint8_t>{30, 200, 30}));
  EXPECT_EQ(std::vector<uint8_t>(left, left + 3), (std::vector<uint8_t>{0, 0, 255}));
}

TEST(Render, SkinChangesTheColours) {
  const fs::path dir = scratch_dir("render_skin");
  const fs::path qc = write_plate_model(dir / "model", PlateTexture::Skins);
  const render::RgbaImage red = render_to(qc, dir / "skin0.png", "");
  const render::RgbaImage blue = render_to(qc, dir / "skin1.png", "--skin 1", "front", "0,0,0");
  const uint8_t* a = &red.pixels[(64 * 128 + 64) * 4];
  const uint8_t* b = &blue.pixels[(64 * 128 + 64) * 4];
  EXPECT_EQ(std::vector<uint8_t>(a, a + 3), (std::vector<uint8_t>{220, 30, 30}));
  EXPECT_EQ(std::vector<uint8_t>(b, b + 3), (std::vector<uint8_t>{30, 30, 220}));
}

TEST(Render, BodyChangesTheSilhouette) {
  const fs::path dir = scratch_dir("render_body");
  const fs::path qc = write_plate_model(dir / "model", PlateTexture::Skins);
  // The same camera for both: --bind frames the chosen body, so compare the covered share.
  const render::RgbaImage plate = render_to(qc, dir / "body0.png", "");
  const render::RgbaImage spike = render_to(qc, dir / "body1.png", "--body 1");
  const size_t plate_cover = covered_pixels(plate, kBlue),
               spike_cover = covered_pixels(spike, kBlue);
  EXPECT_GT(plate_cover, 128u * 128u / 3);
  // The spike is a thin triangle: framed to the same height, it covers far less.
  EXPECT_LT(spike_cover, plate_cover / 3) << spike_cover;
  EXPECT_GT(spike_cover, 100u);
}

// Every pixel on the picture's border is the background: the figure is inside the frame.
bool border_is_background(const render::RgbaImage& image) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (x != 0 && y != 0 && x != image.width - 1 && y != image.height - 1) continue;
      const uint8_t* p = &image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
      if (p[0] != kBlue[0] || p[1] != kBlue[1] || p[2] != kBlue[2]) return false;
    }
  return true;
}

TEST(Render, TheWalkStaysInsideTheFrame) {
  const fs::path dir = scratch_dir("render_walk");
  // fixtures/blender/make_fixtures.py: the walk has 31 frames.
  for (int frame : {0, 5, 10, 15, 20, 25, 30})
    for (const char* view : {"front", "side"}) {
      const fs::path png = dir / ("walk" + std::to_string(frame) + view + ".png");
      const render::RgbaImage image =
          render_to(character_glb(), png, "--seq walk --frame " + std::to_string(frame), view);
      EXPECT_TRUE(border_is_background(image)) << frame << " " << view;
      EXPECT_GT(covered_pixels(image, kBlue), 500u) << frame << " " << view;
    }
  const RunResult past = run_cli("render -q " + quoted(character_glb().string()) + " " +
                                 quoted((dir / "x.png").string()) + " --seq walk --frame 31");
  EXPECT_EQ(past.exit_code, 1);
  EXPECT_NE(past.output.find("frame 31 is out of range (0..30) of sequence 'walk'"),
            std::string::npos)
      << past.output;
}

TEST(Render, BadOptionsAreRefusedWithTheirReason) {
  const fs::path dir = scratch_dir("render_bad_options");
  const fs::path qc = write_plate_model(dir / "model", PlateTexture::Skins);
  const fs::path png = dir / "out.png";
  const std::pair<const char*, const char*> cases[] = {
      {"--size 0x10", "--size: '0x10': each side must be 1..4096 pixels"},
      {"--size 5000x10", "--size: '5000x10': each side must be 1..4096 pixels"},
      {"--pitch 91", "--pitch: '91': must be -90..90 degrees"},
      {"--yaw nan", "--yaw: 'nan': must be a finite number of degrees"},
      {"--size big", "--size: 'big': expected WIDTHxHEIGHT"},
      {"--background 300,0,0", "--background: '300,0,0': expected R,G,B"},
      {"--background red", "--background: 'red': expected R,G,B"},
      {"--view diagonal", "--view: 'diagonal': expected front, side, top or three-quarter"},
      {"--seq nosuch", "no sequence named 'nosuch' (1 sequences)"},
      {"--seq 4", "sequence 4 is out of range (0..0)"},
      {"--skin 2", "skin 2 is out of range (0..1)"},
      {"--body 2", "body 2 is out of range (0..1)"},
      {"--frame -1", "--frame: '-1': must be >= 0"},
  };
  for (const auto& [option, message] : cases) {
    const RunResult run =
        run_cli("render " + quoted(qc.string()) + " " + quoted(png.string()) + " " + option);
    EXPECT_EQ(run.exit_code, 1) << option << ": " << run.output;
    EXPECT_NE(run.output.find(message), std::string::npos) << option << ": " << run.output;
    EXPECT_FALSE(fs::exists(png)) << option;
  }
  const RunResult nothing = run_cli("render " + quoted(qc.string()));
  EXPECT_EQ(nothing.exit_code, 1);
  EXPECT_NE(nothing.output.find("nothing to write"), std::string::npos) << nothing.output;
  const RunResult over = run_cli("render " + quoted(qc.string()) + " " + quoted(qc.string()));
  EXPECT_EQ(over.exit_code, 1) << over.output;
  EXPECT_NE(over.output.find("a picture is written as .png"), std::string::npos) << over.output;
  EXPECT_NE(bytes_of(qc).find("$modelname"), std::string::npos); // the QC is still there
}

TEST(Render, NeverWritesOverATextureItReads) {
  const fs::path dir = scratch_dir("render_over_texture");
  const fs::path blender = source_dir() / "fixtures" / "blender";
  for (const char* file :
       {"character_separate.gltf", "character_separate.bin", "character_skin.png"})
    fs::copy_file(blender / file, dir / file);
  const std::string texture = bytes_of(dir / "character_skin.png");
  const RunResult gltf = run_cli("render -q " + quoted((dir / "character_separate.gltf").string()) +
                                 " " + quoted((dir / "character_skin.png").string()));
  EXPECT_EQ(gltf.exit_code, 1) << gltf.output;
  EXPECT_NE(gltf.output.find("is a file this command reads"), std::string::npos) << gltf.output;
  EXPECT_EQ(bytes_of(dir / "character_skin.png"), texture);
  // An SMD's texture is found beside it with a picture's extension.
  std::ofstream(dir / "box.smd") << "version 1\nnodes\n0 \"root\" -1\nend\nskeleton\ntime 0\n"
                                    "0 0 0 0 0 0 0\nend\ntriangles\nskin\n"
                                    "0 0 0 0 0 -1 0 0 0\n0 8 0 0 0 -1 0 1 0\n"
                                    "0 8 0 8 0 -1 0 1 1\nend\n";
  fs::copy_file(dir / "character_skin.png", dir / "skin.png");
  const RunResult smd = run_cli("render -q " + quoted((dir / "box.smd").string()) + " " +
                                quoted((dir / "skin.png").string()));
  EXPECT_EQ(smd.exit_code, 1) << smd.output;
  EXPECT_EQ(bytes_of(dir / "skin.png"), texture);
  // A new picture beside them is fine, and so is drawing it again over itself.
  for (int run = 0; run < 2; ++run)
    EXPECT_EQ(run_cli("render -q " + quoted((dir / "box.smd").string()) + " " +
                      quoted((dir / "box.png").string()))
                  .exit_code,
              0);
}

} // namespace
} // namespace gb::test
