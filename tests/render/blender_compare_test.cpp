// goldbridge render held against an independent renderer (issue #13): each case is drawn by
// `goldbridge render --unlit` and, from `goldbridge convert`'s glTF export of the same .mdl,
// by Debian's Blender (Workbench, flat texture colour, blender_render.py) with an
// orthographic camera of the same framing. The silhouettes must overlap (intersection over
// union >= 0.97) and the mean colours inside them agree within kColourTolerance.
#include "core/file_source.h"
#include "core/scene.h"
#include "exporters/render/render.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/render/render_fixture.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 256;
constexpr double kMinIou = 0.97;
// Mean colour difference allowed inside the common silhouette, per channel out of 255. Both
// renderers show the same palette texels unlit and nearest-sampled, so what remains is where
// texel and triangle edges fall (1/16-pixel fixed point here, Blender's float rasterizer
// there) on small textures, and Blender's sRGB -> linear -> sRGB round trip (+-1): a few
// units (at most 0.6 on these cases with Blender 3.4.1). Wrong texture coordinates, a wrong
// skin or a missing palette give tens of units.
constexpr double kColourTolerance = 4.0;
constexpr double kMetresPerUnit = 0.0254; // convert's default --scale

struct Case {
  std::string label;
  fs::path model;       // what the user renders
  std::string sequence; // name
  int frame = 0;
  render::View view;
};

// Engine axes (X forward, Y left, Z up, units) -> Blender's axes of the imported glTF (the
// SMD frame in metres): the inverse of studiomdl's 90 degree turn.
std::array<double, 3> to_blender(const glm::vec3& v, double scale) {
  return {double(v.y) * scale, -double(v.x) * scale, double(v.z) * scale};
}

std::string json_vector(const std::array<double, 3>& v) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.9g, %.9g, %.9g]", v[0], v[1], v[2]);
  return text;
}

// The Blender job of one case: the camera goldbridge's framing chose, moved with the walk's
// travel (the glTF export gives walks their extracted travel back; the engine draws them in
// place and moves the entity).
std::string blender_job(const compiled::Model& model, const Case& c, int sequence,
                        const render::Camera& camera, const fs::path& glb, const fs::path& png) {
  const compiled::Sequence& seq = model.sequences[size_t(sequence)];
  glm::vec3 centre = camera.centre;
  if ((seq.motion_type & (kMotionLX | kMotionLY | kMotionLZ)) && seq.frame_count > 1)
    centre += seq.linear_movement * (float(c.frame) / float(seq.frame_count - 1));
  const std::string animation = seq.blends.size() > 1 ? seq.name + "_blend0" : seq.name;
  return "{\"glb\": \"" + glb.string() + "\", \"png\": \"" + png.string() +
         "\", \"width\": " + std::to_string(kSize) + ", \"height\": " + std::to_string(kSize) +
         ", \"right\": " + json_vector(to_blender(camera.right, 1.0)) +
         ", \"up\": " + json_vector(to_blender(camera.up, 1.0)) +
         ", \"toward\": " + json_vector(to_blender(camera.toward, 1.0)) +
         ", \"centre\": " + json_vector(to_blender(centre, kMetresPerUnit)) +
         ", \"ortho_scale\": " +
         std::to_string(double(kSize) / camera.pixels_per_unit * kMetresPerUnit) +
         ", \"animation\": \"" + animation + "\", \"frame\": " + std::to_string(c.frame) +
         ", \"fps\": " + std::to_string(seq.fps) + "}\n";
}

bool is_background(const uint8_t* p) {
  return p[0] < 40 && p[1] < 40 && p[2] > 215;
}

// Pixels a chrome texture covers: chrome is mapped from the normal here (the engine's rule)
// and by the stored texture coordinates in Blender, so those pixels cannot agree in colour.
// Found by drawing the model through the library as the command does and again with the
// chrome flag cleared.
std::vector<bool> chrome_pixels(compiled::Model model, const render::PoseChoice& pose,
                                const render::Camera& camera) {
  render::Style style;
  style.lit = false;
  style.background = {0, 0, 255, 255};
  const render::RgbaImage with = render::render_model(model, pose, camera, style);
  for (compiled::Texture& texture : model.textures) texture.flags &= ~int32_t(kChrome);
  const render::RgbaImage without = render::render_model(model, pose, camera, style);
  std::vector<bool> chrome(with.pixels.size() / 4);
  for (size_t i = 0; i < chrome.size(); ++i)
    chrome[i] = !std::equal(&with.pixels[i * 4], &with.pixels[i * 4 + 3], &without.pixels[i * 4]);
  return chrome;
}

struct Comparison {
  double iou = 0.0;
  std::array<double, 3> ours{}, theirs{};
  double colour_difference = 0.0; // largest channel difference of the means
  double chrome_share = 0.0;      // of the common silhouette, left out of the colour means
};

Comparison compare(const render::RgbaImage& ours, const render::RgbaImage& theirs,
                   const std::vector<bool>& chrome) {
  Comparison result;
  size_t both = 0, either = 0, coloured = 0;
  for (size_t i = 0; i + 3 < ours.pixels.size() && i + 3 < theirs.pixels.size(); i += 4) {
    const bool a = !is_background(&ours.pixels[i]), b = !is_background(&theirs.pixels[i]);
    either += a || b;
    both += a && b;
    if (!(a && b) || chrome[i / 4]) continue;
    ++coloured;
    for (size_t c = 0; c < 3; ++c) {
      result.ours[c] += ours.pixels[i + c];
      result.theirs[c] += theirs.pixels[i + c];
    }
  }
  result.iou = either ? double(both) / double(either) : 0.0;
  result.chrome_share = both ? 1.0 - double(coloured) / double(both) : 0.0;
  for (size_t c = 0; c < 3; ++c) {
    result.ours[c] /= double(std::max<size_t>(coloured, 1));
    result.theirs[c] /= double(std::max<size_t>(coloured, 1));
    result.colour_difference =
        std::max(result.colour_difference, std::abs(result.ours[c] - result.theirs[c]));
  }
  return result;
}

std::string find_blender() {
  if (const char* env = std::getenv("GOLDBRIDGE_BLENDER")) return env;
  const RunResult which = run_shell("command -v blender");
  if (which.exit_code != 0) return "";
  std::string path = which.output;
  while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
  return path;
}

// The command run from `folder`: a QC's paths are relative to its folder, as for studiomdl.
RunResult run_in(const fs::path& folder, const std::string& arguments) {
  return run_shell("cd " + quoted(folder.string()) + " && " + quoted(cli_path().string()) + " " +
                   arguments);
}

int sequence_named(const compiled::Model& model, const std::string& name) {
  for (size_t i = 0; i < model.sequences.size(); ++i)
    if (model.sequences[i].name == name) return int(i);
  ADD_FAILURE() << "no sequence " << name;
  return 0;
}

TEST(RenderVsBlender, SilhouettesAndColoursAgree) {
  GB_REQUIRE_CORPUS(corpus);
  const std::string blender = find_blender();
  if (blender.empty())
    GTEST_SKIP() << "no blender on the PATH (scripts/install-deps.sh installs it)";
  const fs::path dir = scratch_dir("render_vs_blender");
  const fs::path character = source_dir() / "fixtures" / "blender" / "character.glb";
  const std::vector<Case> cases = {
      {"character idle", character, "idle", 25, render::named_view("three-quarter")},
      {"character walk", character, "walk", 15, render::named_view("side")},
      {"masked plate", write_plate_model(dir / "masked", PlateTexture::Masked), "idle", 0,
       render::View{30.0f, 10.0f}},
      {"v_shotgun 3 body parts",
       corpus / "hl-sources" / "v_shotgun_guard_ld" / "models" / "v_shotgun" /
           "v_shotgun_guard_ld.qc",
       "sm_idle", 10, render::named_view("three-quarter")},
      {"hive", corpus / "mdl" / "ns" / "hive.mdl", "idle1", 0, render::named_view("three-quarter")},
      {"man walk (T.mdl)", corpus / "mdl" / "assimp-hl1" / "man.mdl", "walk", 10,
       render::named_view("three-quarter")},
      {"crate open", source_dir() / "fixtures" / "crate" / "crate.qc", "open", 6,
       render::View{-35.0f, 25.0f}},
  };
  std::string jobs;
  std::vector<std::vector<bool>> chrome; // per case
  for (size_t i = 0; i < cases.size(); ++i) {
    Case c = cases[i];
    c.model = fs::absolute(c.model); // the commands run from the model's folder
    const std::string n = std::to_string(i);
    fs::path mdl = c.model;
    if (mdl.extension() != ".mdl") {
      mdl = dir / (n + ".mdl");
      const RunResult run = run_in(c.model.parent_path(), "convert " + quoted(c.model.string()) +
                                                              " " + quoted(mdl.string()));
      ASSERT_EQ(run.exit_code, 0) << c.label << ": " << run.output;
    }
    char view[64];
    std::snprintf(view, sizeof view, "--yaw %g --pitch %g", double(c.view.yaw_degrees),
                  double(c.view.pitch_degrees));
    const RunResult ours =
        run_in(c.model.parent_path(), "render -q --unlit --background 0,0,255 --size " +
                                          std::to_string(kSize) + "x" + std::to_string(kSize) +
                                          " " + view + " --seq " + c.sequence + " --frame " +
                                          std::to_string(c.frame) + " " + quoted(c.model.string()) +
                                          " " + quoted((dir / (n + "_ours.png")).string()));
    ASSERT_EQ(ours.exit_code, 0) << c.label << ": " << ours.output;
    const fs::path glb = dir / (n + ".glb");
    const RunResult gltf = run_cli("convert " + quoted(mdl.string()) + " " + quoted(glb.string()));
    ASSERT_EQ(gltf.exit_code, 0) << c.label << ": " << gltf.output;
    DiskFileSource disk;
    const compiled::Model model = read_mdl(mdl, disk);
    render::PoseChoice pose;
    pose.sequence = sequence_named(model, c.sequence), pose.frame = c.frame;
    const render::Camera camera = render::frame_camera(model, pose, c.view, kSize, kSize);
    chrome.push_back(chrome_pixels(model, pose, camera));
    jobs += blender_job(model, c, pose.sequence, camera, glb, dir / (n + "_blender.png"));
  }
  std::ofstream(dir / "jobs.jsonl") << jobs;
  const fs::path script = source_dir() / "tests" / "render" / "blender_render.py";
  const RunResult run =
      run_shell("nice " + quoted(blender) + " -b --factory-startup --python-exit-code 1 --python " +
                quoted(script.string()) + " -- " + quoted((dir / "jobs.jsonl").string()) + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output.substr(
      run.output.size() > 4000 ? run.output.size() - 4000 : 0);
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string n = std::to_string(i);
    const Comparison result =
        compare(read_png(dir / (n + "_ours.png")), read_png(dir / (n + "_blender.png")), chrome[i]);
    std::printf("%-22s IoU %.4f  mean colour ours (%.1f %.1f %.1f) Blender (%.1f %.1f %.1f)  "
                "largest difference %.2f (chrome %.0f%% left out)\n",
                cases[i].label.c_str(), result.iou, result.ours[0], result.ours[1], result.ours[2],
                result.theirs[0], result.theirs[1], result.theirs[2], result.colour_difference,
                100.0 * result.chrome_share);
    EXPECT_GE(result.iou, kMinIou) << cases[i].label;
    EXPECT_LE(result.colour_difference, kColourTolerance) << cases[i].label;
  }
}

} // namespace
} // namespace gb::test
