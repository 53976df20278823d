// `batch --previews`: a picture beside every output and OUT_DIR/index.html, opened in Debian's
// headless Chromium, which must show every converted model's thumbnail (natural width > 0, as
// the page's own script records in the DOM) and the failed rows with their reasons, first.
#include "tests/render/render_fixture.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

size_t occurrences(const std::string& text, const std::string& word) {
  size_t n = 0;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

std::string chromium_path() {
  const RunResult which = run_shell("command -v chromium");
  if (which.exit_code != 0) return "";
  std::string path = which.output;
  while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
  return path;
}

// The tree: two glTF fixtures (one in a folder whose name needs URL escaping), the crate QC,
// and a damaged .glb that fails.
fs::path make_inputs(const fs::path& dir) {
  const fs::path in = dir / "in";
  fs::create_directories(in / "props & more #1");
  fs::copy_file(source_dir() / "fixtures" / "blender" / "character.glb", in / "character.glb");
  fs::copy_file(source_dir() / "fixtures" / "blender" / "prop.glb",
                in / "props & more #1" / "barrel 50%.glb");
  fs::copy(source_dir() / "fixtures" / "crate", in / "crate");
  std::ofstream(in / "broken.glb", std::ios::binary) << "glTF this is not";
  return in;
}

TEST(BatchPreviews, PicturesAndAnIndexThatChromiumShows) {
  const fs::path dir = scratch_dir("batch_previews");
  const fs::path in = make_inputs(dir), out = dir / "out";
  const RunResult run = run_cli("batch -q -j 2 --to mdl --previews " + quoted(in.string()) + " " +
                                quoted(out.string()));
  EXPECT_EQ(run.exit_code, 1) << run.output; // broken.glb failed
  for (const char* picture : {"character.preview.png", "props & more #1/barrel 50%.preview.png",
                              "crate/crate.preview.png"}) {
    const render::RgbaImage image = read_png(out / picture);
    EXPECT_EQ(image.width, 256) << picture;
    EXPECT_GT(covered_pixels(image, {64, 64, 64}), 1000u) << picture;
  }
  std::ifstream page_file(out / "index.html");
  std::stringstream page;
  page << page_file.rdbuf();
  const std::string html = page.str();
  // Failures first, with their reason; counts of the converted character (56 bones with the
  // rebinding helpers, 1340 triangles, idle and walk, one texture).
  const size_t failed = html.find("<tr class=\"failed\"><td>failed</td><td>broken.glb</td>");
  ASSERT_NE(failed, std::string::npos) << html;
  EXPECT_LT(failed, html.find("<tr class=\"converted\">"));
  EXPECT_NE(html.find("broken.glb: ", failed), std::string::npos);
  EXPECT_NE(html.find("<td>character.glb</td><td class=\"reason\"></td>"), std::string::npos);
  EXPECT_NE(html.find("props%20%26%20more%20%231/barrel%2050%25.preview.png"), std::string::npos);

  const std::string chromium = chromium_path();
  if (chromium.empty())
    GTEST_SKIP() << "no chromium on the PATH (scripts/install-deps.sh installs it)";
  const std::string url = "file://" + fs::absolute(out / "index.html").string();
  const std::string flags = " --headless --no-sandbox --disable-gpu --virtual-time-budget=10000 ";
  const RunResult dom =
      run_shell(quoted(chromium) + flags + "--dump-dom " + quoted(url) + " 2>/dev/null");
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  // The page's script ran after every image loaded (or failed to) and marked each one.
  EXPECT_NE(dom.output.find("data-loaded=\"3\" data-total=\"3\""), std::string::npos) << dom.output;
  EXPECT_EQ(occurrences(dom.output, "data-loaded=\"yes\""), 3u) << dom.output;
  EXPECT_EQ(occurrences(dom.output, "data-loaded=\"no\""), 0u);
  EXPECT_NE(dom.output.find("<td>broken.glb</td><td class=\"reason\">"), std::string::npos);
  EXPECT_EQ(occurrences(dom.output, "data-natural-width=\"256\""), 3u);

  const fs::path screenshot = dir / "page.png";
  const RunResult shot =
      run_shell("cd " + quoted(dir.string()) + " && " + quoted(chromium) + flags +
                "--window-size=1200,900 --screenshot=" + quoted(screenshot.string()) + " " +
                quoted(url) + " 2>&1");
  ASSERT_EQ(shot.exit_code, 0) << shot.output;
  EXPECT_EQ(read_png(screenshot).width, 1200);
}

TEST(BatchPreviews, QcAndGlbOutputsShowTheModelTheInputBecomes) {
  const fs::path dir = scratch_dir("batch_previews_kinds");
  const fs::path in = dir / "in";
  fs::create_directories(in);
  fs::copy_file(source_dir() / "fixtures" / "blender" / "character.glb", in / "character.glb");
  ASSERT_EQ(run_cli("batch -q --to qc --previews " + quoted(in.string()) + " " +
                    quoted((dir / "qc").string()))
                .exit_code,
            0);
  // A QC project per model: the picture goes beside its QC, drawn from the .mdl it compiles to.
  const render::RgbaImage qc_picture = read_png(dir / "qc" / "character" / "character.preview.png");
  EXPECT_EQ(qc_picture.width, 256);
  fs::copy_file(source_dir() / "fixtures" / "crate" / "crate.qc", in / "crate.qc");
  for (const char* file : {"crate.bmp", "crate_idle.smd", "crate_open.smd", "crate_ref.smd"})
    fs::copy_file(source_dir() / "fixtures" / "crate" / file, in / file);
  ASSERT_EQ(run_cli("batch -q --to glb --previews " + quoted(in.string()) + " " +
                    quoted((dir / "glb").string()))
                .exit_code,
            0);
  EXPECT_EQ(read_png(dir / "glb" / "crate.preview.png").pixels, [&] {
    // The crate drawn by `render` (three-quarter, first sequence, 256x256) is the same picture.
    EXPECT_EQ(run_cli("render -q " + quoted((in / "crate.qc").string()) + " " +
                      quoted((dir / "crate.png").string()) + " --size 256x256")
                  .exit_code,
              0);
    return read_png(dir / "crate.png").pixels;
  }());
  std::ifstream page(dir / "glb" / "index.html");
  std::stringstream html;
  html << page.rdbuf();
  // fixtures/make_crate.py: 2 bones, 24 triangles, idle and open, one texture.
  EXPECT_NE(html.str().find("<td>crate.qc</td><td class=\"reason\"></td><td class=\"n\">"),
            std::string::npos);
  EXPECT_NE(html.str().find("<td class=\"n\">2</td><td class=\"n\">24</td><td "
                            "class=\"n\">2</td><td class=\"n\">1</td>"),
            std::string::npos)
      << html.str();
}

TEST(BatchPreviews, ADamagedPictureIsMarkedNotShown) {
  // The page's own check is what the Chromium test relies on: a thumbnail that cannot be
  // decoded must come out as not loaded.
  const std::string chromium = chromium_path();
  if (chromium.empty())
    GTEST_SKIP() << "no chromium on the PATH (scripts/install-deps.sh installs it)";
  const fs::path dir = scratch_dir("batch_previews_damaged");
  const fs::path in = dir / "in", out = dir / "out";
  fs::create_directories(in);
  fs::copy_file(source_dir() / "fixtures" / "blender" / "prop.glb", in / "prop.glb");
  ASSERT_EQ(
      run_cli("batch -q --to mdl --previews " + quoted(in.string()) + " " + quoted(out.string()))
          .exit_code,
      0);
  std::ofstream(out / "prop.preview.png", std::ios::binary) << "not a png";
  const RunResult dom =
      run_shell(quoted(chromium) +
                " --headless --no-sandbox --disable-gpu "
                "--virtual-time-budget=10000 --dump-dom " +
                quoted("file://" + fs::absolute(out / "index.html").string()) + " 2>/dev/null");
  EXPECT_NE(dom.output.find("data-loaded=\"0\" data-total=\"1\""), std::string::npos) << dom.output;
  EXPECT_EQ(occurrences(dom.output, "data-loaded=\"no\""), 1u);
}

} // namespace
} // namespace gb::test
