// --target goldsrc|xash end to end: a mesh over GoldSrc's 2048 vertices is one body part for
// Xash3D and split for GoldSrc; a texture size the target cannot hold is refused before the
// input is read; `info --target` prints the pre-flight.
#include "cli/load_scene.h"
#include "tests/support/test_support.h"
#include "tests/targets/capsule_smd.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace gb {
namespace {

namespace fs = std::filesystem;
using test::quoted;
using test::run_cli;

// An OBJ grid of n x n quads sharing their corners: (n + 1)^2 vertices, 2 n^2 triangles.
fs::path write_grid_obj(const fs::path& dir, int n) {
  const fs::path path = dir / "grid.obj";
  std::ofstream out(path);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) out << "v " << x * 0.02 << " " << y * 0.02 << " 0\n";
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) out << "vt " << double(x) / n << " " << double(y) / n << "\n";
  out << "vn 0 0 1\n";
  auto corner = [&](int i) { return std::to_string(i) + "/" + std::to_string(i) + "/1"; };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
      out << "f " << corner(a) << " " << corner(b) << " " << corner(c) << "\n";
      out << "f " << corner(a) << " " << corner(c) << " " << corner(d) << "\n";
    }
  return path;
}

size_t body_parts_of(const fs::path& mdl) {
  return cli::load_scene(mdl).game.body_parts.size();
}

TEST(TargetsCli, AMeshOver2048VerticesIsOneBodyPartUnderXashAndSplitUnderGoldsrc) {
  const fs::path dir = test::scratch_dir("targets_grid");
  const fs::path obj = write_grid_obj(dir, 50); // 2601 vertices
  const test::RunResult goldsrc =
      run_cli("convert " + quoted(obj.string()) + " " + quoted((dir / "goldsrc.mdl").string()));
  ASSERT_EQ(goldsrc.exit_code, 0) << goldsrc.output;
  EXPECT_NE(goldsrc.output.find("split into 2 body parts"), std::string::npos) << goldsrc.output;
  EXPECT_EQ(body_parts_of(dir / "goldsrc.mdl"), 2u);

  const test::RunResult xash = run_cli("convert " + quoted(obj.string()) + " " +
                                       quoted((dir / "xash.mdl").string()) + " --target xash");
  ASSERT_EQ(xash.exit_code, 0) << xash.output;
  EXPECT_EQ(xash.output.find("split into"), std::string::npos) << xash.output;
  const Scene model = cli::load_scene(dir / "xash.mdl");
  ASSERT_EQ(model.game.body_parts.size(), 1u);
  ASSERT_EQ(model.meshes.size(), 1u);
  EXPECT_EQ(model.meshes[0].triangles.size(), 5000u);

  // compile and batch take the target too: the xash batch keeps the grid whole.
  fs::create_directories(dir / "in");
  fs::copy_file(obj, dir / "in" / "grid.obj");
  const test::RunResult batch =
      run_cli("batch " + quoted((dir / "in").string()) + " " + quoted((dir / "out").string()) +
              " --to mdl --target xash -j 1 --quiet");
  ASSERT_EQ(batch.exit_code, 0) << batch.output;
  EXPECT_EQ(body_parts_of(dir / "out" / "grid.mdl"), 1u);
}

TEST(TargetsCli, CompileTargetXashStoresWhatGoldsrcRefuses) {
  const fs::path dir = test::scratch_dir("targets_compile");
  test::Capsule capsule;
  capsule.segments = 60;
  capsule.rings = 60; // 7080 triangles, 3602 vertices in one submodel
  ASSERT_EQ(test::write_capsule_smd(dir / "capsule.smd", capsule), 7080);
  fs::copy_file(test::source_dir() / "fixtures" / "crate" / "crate.bmp", dir / "skin.bmp");
  std::ofstream(dir / "capsule.qc") << "$modelname capsule.mdl\n$cd .\n$body body capsule\n"
                                       "$sequence idle capsule\n";
  const std::string qc = quoted((dir / "capsule.qc").string());
  const test::RunResult goldsrc =
      run_cli("compile " + qc + " -o " + quoted((dir / "goldsrc.mdl").string()));
  EXPECT_EQ(goldsrc.exit_code, 1) << goldsrc.output;
  EXPECT_NE(goldsrc.output.find("unique vertices, the engine limit is 2048"), std::string::npos)
      << goldsrc.output;
  EXPECT_FALSE(fs::exists(dir / "goldsrc.mdl"));
  const test::RunResult xash =
      run_cli("compile " + qc + " --target xash -o " + quoted((dir / "xash.mdl").string()));
  ASSERT_EQ(xash.exit_code, 0) << xash.output;
  const Scene model = cli::load_scene(dir / "xash.mdl");
  ASSERT_EQ(model.meshes.size(), 1u);
  EXPECT_EQ(model.meshes[0].triangles.size(), 7080u);
}

TEST(TargetsCli, MaxTextureOverTheTargetIsRefusedBeforeTheInputIsRead) {
  const fs::path dir = test::scratch_dir("targets_texture");
  std::ofstream(dir / "broken.obj") << "v 0 0 0\nf 1 2 3 nonsense\n";
  const std::string args =
      quoted((dir / "broken.obj").string()) + " " + quoted((dir / "out.mdl").string());
  const test::RunResult refused = run_cli("convert " + args + " --max-texture 1024");
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("--max-texture 1024"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("512"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(dir / "out.mdl"));

  // Under xash 1024 is fine: what fails now is the input itself.
  const test::RunResult xash = run_cli("convert " + args + " --max-texture 1024 --target xash");
  EXPECT_EQ(xash.exit_code, 1) << xash.output;
  EXPECT_EQ(xash.output.find("--max-texture"), std::string::npos) << xash.output;

  fs::create_directories(dir / "in");
  const test::RunResult batch =
      run_cli("batch " + quoted((dir / "in").string()) + " " + quoted((dir / "out").string()) +
              " --to mdl --max-texture 1024");
  EXPECT_EQ(batch.exit_code, 1) << batch.output;
  EXPECT_NE(batch.output.find("--max-texture 1024"), std::string::npos) << batch.output;
}

TEST(TargetsCli, InfoTargetPrintsEachLimitExceededAndWhatWouldBeDone) {
  const fs::path dir = test::scratch_dir("targets_info");
  const fs::path obj = write_grid_obj(dir, 50);
  const test::RunResult goldsrc = run_cli("info --target goldsrc " + quoted(obj.string()));
  ASSERT_EQ(goldsrc.exit_code, 0) << goldsrc.output;
  EXPECT_NE(goldsrc.output.find("pre-flight for goldsrc"), std::string::npos) << goldsrc.output;
  EXPECT_NE(goldsrc.output.find("vertices per submodel: 2601, limit 2048: split into 2 body "
                                "parts"),
            std::string::npos)
      << goldsrc.output;
  const test::RunResult xash = run_cli("info --target xash " + quoted(obj.string()));
  EXPECT_NE(xash.output.find("pre-flight for xash (Xash3D FWGS): within every limit"),
            std::string::npos)
      << xash.output;

  // A compiled model is checked as it is: what exceeds a limit is refused, not fitted.
  ASSERT_EQ(run_cli("convert " + quoted(obj.string()) + " " + quoted((dir / "x.mdl").string()) +
                    " --target xash")
                .exit_code,
            0);
  const test::RunResult json =
      run_cli("info --json --target goldsrc " + quoted((dir / "x.mdl").string()));
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto doc = nlohmann::json::parse(json.output);
  ASSERT_EQ(doc["preflight"]["target"], "goldsrc");
  ASSERT_FALSE(doc["preflight"]["exceeded"].empty()) << json.output;
  const auto& first = doc["preflight"]["exceeded"][0];
  EXPECT_EQ(first["count"], 2601);
  EXPECT_EQ(first["limit"], 2048);
  EXPECT_EQ(first["action"], "refuse");
  EXPECT_EQ(run_cli("info --target quake " + quoted(obj.string())).exit_code, 2);
}

} // namespace
} // namespace gb
