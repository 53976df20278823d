// An output that is a file the command reads (issue #12): `compile crate.qc -o crate.qc`
// overwrote the source with the model, `convert h.mdl h.mdl` rewrote the input in place. Both,
// and an output that is one of the QC's SMDs, or the input under another spelling, must be
// refused naming the input, with status 1 and the file unchanged. `decompile` too, and a QC
// project (QC + SMDs + BMPs) is refused whole: nothing of it written before the refusal.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <set>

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

// The names of the entries of `dir`.
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

fs::path compiled_crate(const fs::path& in) {
  const fs::path mdl = in / "crate.mdl";
  const RunResult run =
      run_cli("compile " + quoted((in / "crate.qc").string()) + " -q -o " + quoted(mdl.string()));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return mdl;
}

TEST(OutputOverInput, DecompileRefusesToWriteOverItsInput) {
  const fs::path in = crate_copy("decompile");
  const fs::path mdl = compiled_crate(in);
  const std::string model = quoted(mdl.string());
  // The output folder is the model itself.
  expect_refused_unchanged("folder", "decompile " + model + " " + model, mdl, mdl.string());
  // The QC's place holds the model under another name (a hard link, a symbolic link): as for
  // convert, and nothing else of the sources may be written before the refusal.
  for (const std::string kind : {"hard", "symbolic"}) {
    const fs::path out = in.parent_path() / ("out_" + kind);
    fs::create_directories(out);
    if (kind == "hard")
      fs::create_hard_link(mdl, out / "crate.qc");
    else
      fs::create_symlink(mdl, out / "crate.qc");
    expect_refused_unchanged(kind + " link", "decompile " + model + " " + quoted(out.string()), mdl,
                             mdl.string());
    EXPECT_EQ(entries(out), std::set<std::string>{"crate.qc"}) << kind << ": written into " << out;
  }
}

TEST(OutputOverInput, QcProjectIsRefusedWholeBeforeAnythingIsWritten) {
  // A lone SMD beside its texture, converted into its own folder: the texture written last
  // would replace the one read; the SMDs written before it (Box.smd, idle.smd) stayed.
  const CaseDirs dirs = case_dirs("over_input/qc_project");
  fs::copy_file(source_dir() / "fixtures/crate/crate_ref.smd", dirs.in / "Box.SMD");
  fs::copy_file(source_dir() / "fixtures/crate/crate.bmp", dirs.in / "crate.bmp");
  expect_refused_unchanged("texture read",
                           "convert " + quoted((dirs.in / "Box.SMD").string()) + " " +
                               quoted((dirs.in / "box.qc").string()),
                           dirs.in / "crate.bmp", (dirs.in / "Box.SMD").string());
  EXPECT_EQ(entries(dirs.in), (std::set<std::string>{"Box.SMD", "crate.bmp"}));
  // A folder where the texture goes: found before the SMDs are written, not after.
  const fs::path in = crate_copy("qc_project_folder");
  const fs::path out = in.parent_path() / "out";
  fs::create_directories(out / "crate.bmp");
  for (const std::string& command :
       {"convert " + quoted((in / "crate.qc").string()) + " " + quoted((out / "x.qc").string()),
        "decompile " + quoted(compiled_crate(in).string()) + " " + quoted(out.string())}) {
    SCOPED_TRACE(command);
    const RunResult run =
        run_shell("timeout -k 5 60 " + quoted(cli_path().string()) + " " + command);
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("crate.bmp: is a folder"), std::string::npos) << run.output;
    EXPECT_EQ(entries(out), std::set<std::string>{"crate.bmp"}) << run.output;
    EXPECT_TRUE(fs::is_empty(out / "crate.bmp"));
  }
}

} // namespace
