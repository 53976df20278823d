// QCs naming files that are not there, and includes that include themselves, through `compile`
// and `info`: each must fail naming the QC (or include) and its line, with status 1 and
// nothing written.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

// The crate's sources in a case folder, crate.qc replaced by `qc` and `extra` files added;
// `drop` names a crate file left out.
fs::path crate_sources(const CaseDirs& dirs, const std::string& qc, const std::string& drop = "",
                       const std::vector<std::pair<std::string, std::string>>& extra = {}) {
  for (const char* name : {"crate.bmp", "crate_ref.smd", "crate_idle.smd", "crate_open.smd"})
    if (name != drop)
      write_bytes(dirs.in / name, gb::read_file(source_dir() / "fixtures/crate" / name));
  for (const auto& [name, text] : extra) write_bytes(dirs.in / name, text);
  write_bytes(dirs.in / "crate.qc", qc);
  return dirs.in / "crate.qc";
}

std::string crate_qc() {
  return gb::read_file(source_dir() / "fixtures/crate/crate.qc");
}

// `blamed` is the file whose line the message must give.
void expect_qc_fails(const std::string& label, const CaseDirs& dirs, const fs::path& qc,
                     const std::string& blamed) {
  expect_clean_failure(
      {label + " compile",
       "compile " + quoted(qc.string()) + " -q -o " + quoted((dirs.out / "crate.mdl").string()),
       blamed, Position::kLine, dirs.out});
  expect_clean_failure(
      {label + " info", "info " + quoted(qc.string()), blamed, Position::kLine, dirs.out});
}

TEST(MalformedQc, MissingSmd) {
  const CaseDirs dirs = case_dirs("qc/missing_smd");
  const fs::path qc = crate_sources(dirs, crate_qc(), "crate_ref.smd");
  expect_qc_fails("missing reference SMD", dirs, qc, "crate.qc");
  const CaseDirs anim = case_dirs("qc/missing_anim");
  expect_qc_fails("missing animation SMD", anim, crate_sources(anim, crate_qc(), "crate_open.smd"),
                  "crate.qc");
}

TEST(MalformedQc, MissingBmp) {
  const CaseDirs dirs = case_dirs("qc/missing_bmp");
  const fs::path qc = crate_sources(dirs, crate_qc(), "crate.bmp");
  // "crate.qc:7:14: cannot find texture 'crate.bmp' used by crate_ref.smd": the $body line.
  // Only compile needs the texture; info lists materials without loading them.
  expect_clean_failure(
      {"missing BMP compile",
       "compile " + quoted(qc.string()) + " -q -o " + quoted((dirs.out / "crate.mdl").string()),
       "crate.qc", Position::kLine, dirs.out});
}

TEST(MalformedQc, MissingInclude) {
  const CaseDirs dirs = case_dirs("qc/missing_include");
  const fs::path qc = crate_sources(dirs, crate_qc() + "$include \"nothing_here.qci\"\n");
  expect_qc_fails("missing include", dirs, qc, "crate.qc");
}

TEST(MalformedQc, IncludeThatIncludesItself) {
  const CaseDirs dirs = case_dirs("qc/self_include");
  const fs::path qc = crate_sources(dirs, crate_qc() + "$include \"crate.qc\"\n");
  expect_qc_fails("QC including itself", dirs, qc, "crate.qc");
  const CaseDirs qci = case_dirs("qc/self_include_qci");
  const fs::path via = crate_sources(qci, crate_qc() + "$include \"loop.qci\"\n", "",
                                     {{"loop.qci", "// again\n$include \"loop.qci\"\n"}});
  expect_qc_fails("include including itself", qci, via, "loop.qci");
  const CaseDirs pair = case_dirs("qc/include_cycle");
  const fs::path cycle =
      crate_sources(pair, crate_qc() + "$include \"a.qci\"\n", "",
                    {{"a.qci", "$include \"b.qci\"\n"}, {"b.qci", "$include \"A.QCI\"\n"}});
  expect_qc_fails("two includes including each other", pair, cycle, "b.qci");
}

} // namespace
