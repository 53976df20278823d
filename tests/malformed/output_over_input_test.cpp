// An output that is a file the command reads (issue #12): `compile crate.qc -o crate.qc`
// overwrote the source with the model, `convert h.mdl h.mdl` rewrote the input in place. Both,
// and an output that is one of the QC's SMDs, or the input under another spelling, must be
// refused naming the input, with status 1 and the file unchanged.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

void expect_refused_unchanged(const std::string& label, const std::string& arguments,
                              const fs::path& kept, const std::string& input_name) {
  SCOPED_TRACE(label);
  const std::string before = gb::read_file(kept);
  const RunResult run =
      run_shell("timeout -k 5 60 " + quoted(cli_path().string()) + " " + arguments);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find(input_name + ": the output"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("refusing to write over it"), std::string::npos) << run.output;
  EXPECT_EQ(gb::read_file(kept), before) << kept << " was written over";
  for (const auto& entry : fs::directory_iterator(kept.parent_path()))
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

fs::path crate_copy(const std::string& name) {
  const CaseDirs dirs = case_dirs("over_input/" + name);
  fs::copy(source_dir() / "fixtures/crate", dirs.in, fs::copy_options::recursive);
  return dirs.in;
}

TEST(OutputOverInput, CompileRefusesToWriteOverTheQcOrWhatItPullsIn) {
  const fs::path in = crate_copy("compile");
  const std::string qc = quoted((in / "crate.qc").string());
  expect_refused_unchanged("qc", "compile " + qc + " -o " + qc, in / "crate.qc",
                           (in / "crate.qc").string());
  expect_refused_unchanged("smd",
                           "compile " + qc + " -o " + quoted((in / "crate_ref.smd").string()),
                           in / "crate_ref.smd", (in / "crate.qc").string());
  // The same file under another spelling.
  expect_refused_unchanged("spelling",
                           "compile " + qc + " -o " + quoted((in / "." / "crate.qc").string()),
                           in / "crate.qc", (in / "crate.qc").string());
}

TEST(OutputOverInput, ConvertRefusesToRewriteItsInput) {
  const fs::path in = crate_copy("convert");
  const fs::path mdl = in / "crate.mdl";
  ASSERT_EQ(
      run_cli("compile " + quoted((in / "crate.qc").string()) + " -q -o " + quoted(mdl.string()))
          .exit_code,
      0);
  expect_refused_unchanged("mdl", "convert " + quoted(mdl.string()) + " " + quoted(mdl.string()),
                           mdl, mdl.string());
  fs::create_symlink(mdl, in / "link.mdl");
  expect_refused_unchanged(
      "link", "convert " + quoted(mdl.string()) + " " + quoted((in / "link.mdl").string()), mdl,
      mdl.string());
  const fs::path glb = in / "crate.glb";
  ASSERT_EQ(run_cli("convert " + quoted(mdl.string()) + " " + quoted(glb.string())).exit_code, 0);
  expect_refused_unchanged("glb", "convert " + quoted(glb.string()) + " " + quoted(glb.string()),
                           glb, glb.string());
  // A QC project written beside the QC it came from: its SMDs would replace the sources.
  expect_refused_unchanged("qc project",
                           "convert " + quoted((in / "crate.qc").string()) + " " +
                               quoted((in / "crate2.qc").string()),
                           in / "crate_ref.smd", (in / "crate.qc").string());
  // A QC input: its SMDs are read too.
  expect_refused_unchanged("qc",
                           "convert " + quoted((in / "crate.qc").string()) + " " +
                               quoted((in / "crate.qc").string()),
                           in / "crate.qc", (in / "crate.qc").string());
}

} // namespace
