// Text that is not what it seems (issue #12): a QC that is empty, random bytes, a compiled
// model, UTF-16 (by its byte order mark or by its NUL bytes) must be refused by name; CR-only
// line ends and a UTF-8 byte order mark (SMD, QC, OBJ) are text as studiomdl-era editors
// wrote it. Names that are not UTF-8, or that hold newlines and escape sequences, must reach
// the report and the terminal escaped, never raw.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

const char* const kBom = "\xEF\xBB\xBF";

std::string crate_file(const std::string& name) {
  return gb::read_file(source_dir() / "fixtures/crate" / name);
}

// The crate's sources in `dir`, with `qc` as crate.qc.
fs::path write_crate(const fs::path& dir, const std::string& qc) {
  for (const char* name : {"crate.bmp", "crate_ref.smd", "crate_idle.smd", "crate_open.smd"})
    write_bytes(dir / name, crate_file(name));
  write_bytes(dir / "crate.qc", qc);
  return dir / "crate.qc";
}

std::string compile_command(const fs::path& qc, const fs::path& mdl) {
  return "compile " + quoted(qc.string()) + " -q -o " + quoted(mdl.string());
}

// The crate compiled from a copy of its sources laid out as the variants are, once: what every
// tolerated variant must give.
const std::string& copied_crate_mdl() {
  static const std::string bytes = [] {
    const fs::path dir = scratch_dir("malformed/text_crate");
    const fs::path qc = write_crate(dir, crate_file("crate.qc"));
    const RunResult run = run_cli(compile_command(qc, dir / "crate.mdl"));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return run.exit_code == 0 ? gb::read_file(dir / "crate.mdl") : std::string();
  }();
  return bytes;
}

void expect_qc_refused(const std::string& label, const std::string& bytes, Position position,
                       const std::string& phrase) {
  const CaseDirs dirs = case_dirs("text/" + label);
  const fs::path qc = dirs.in / (label + ".qc");
  write_bytes(qc, bytes);
  expect_clean_failure({label + " compile", compile_command(qc, dirs.out / "x.mdl"), qc.string(),
                        position, dirs.out});
  const RunResult run = run_cli(compile_command(qc, dirs.out / "x.mdl"));
  EXPECT_NE(run.output.find(phrase), std::string::npos) << label << ": " << run.output;
}

TEST(MalformedText, QcThatDescribesNoModel) {
  expect_qc_refused("empty", "", Position::kNone, "no $body, $model or $bodygroup");
  expect_qc_refused("comments_only", "// nothing here\nversion 1\nnodes\n$notacommand 1\n",
                    Position::kNone, "no $body, $model or $bodygroup");
}

TEST(MalformedText, QcThatIsNotText) {
  std::mt19937 random(12);
  std::string noise(4096, '\0');
  for (char& c : noise) c = char(random() & 0xFF);
  expect_qc_refused("random", noise, Position::kByte, "binary data");
  ASSERT_FALSE(copied_crate_mdl().empty());
  expect_qc_refused("compiled_model", copied_crate_mdl(), Position::kByte, "binary data");
}

std::string utf16le(const std::string& ascii) {
  std::string out;
  for (char c : ascii) out += std::string{c, '\0'};
  return out;
}

TEST(MalformedText, QcInUtf16) {
  const std::string qc = crate_file("crate.qc");
  expect_qc_refused("utf16_bom", "\xFF\xFE" + utf16le(qc), Position::kByte, "UTF-16");
  expect_qc_refused("utf16_nul", utf16le(qc), Position::kByte, "UTF-16");
  std::string big_endian;
  for (char c : qc) big_endian += std::string{'\0', c};
  expect_qc_refused("utf16_be", "\xFE\xFF" + big_endian, Position::kByte, "UTF-16");
}

// Compiles the crate with its QC and SMDs changed by `change`; the model must be the crate's.
void expect_same_crate(const std::string& label,
                       const std::function<void(std::string& name, std::string& text)>& change) {
  ASSERT_FALSE(copied_crate_mdl().empty());
  const fs::path dir = scratch_dir("malformed/text/" + label);
  for (std::string name : {"crate.qc", "crate_ref.smd", "crate_idle.smd", "crate_open.smd"}) {
    std::string text = crate_file(name);
    change(name, text);
    write_bytes(dir / name, text);
  }
  write_bytes(dir / "crate.bmp", crate_file("crate.bmp"));
  const RunResult run = run_cli(compile_command(dir / "crate.qc", dir / "crate.mdl"));
  ASSERT_EQ(run.exit_code, 0) << label << ": " << run.output;
  EXPECT_TRUE(gb::read_file(dir / "crate.mdl") == copied_crate_mdl()) << label << ": another model";
}

std::string with_line_ends(std::string text, const std::string& end) {
  std::string out;
  for (char c : text) {
    if (c == '\r') continue;
    if (c == '\n')
      out += end;
    else
      out += c;
  }
  return out;
}

TEST(MalformedText, CrOnlyQcIsTheSameModel) {
  expect_same_crate("cr_qc", [](std::string& name, std::string& text) {
    if (name == "crate.qc") text = with_line_ends(text, "\r");
  });
  expect_same_crate("crlf_qc", [](std::string& name, std::string& text) {
    if (name == "crate.qc") text = with_line_ends(text, "\r\n");
  });
}

// Old Mac editors end SMD lines with CR alone: the same model, and an error names its line as
// an editor counts it.
TEST(MalformedText, CrOnlySmdIsTheSameModel) {
  expect_same_crate("cr_smd", [](std::string& name, std::string& text) {
    if (name.ends_with(".smd")) text = with_line_ends(text, "\r");
  });
  expect_same_crate("cr_and_lf_smd", [](std::string& name, std::string& text) {
    if (name == "crate_ref.smd") text = with_line_ends(text, "\r");
    if (name == "crate_idle.smd") text = with_line_ends(text, "\r\n");
  });
}

TEST(MalformedText, CrOnlySmdErrorNamesItsLine) {
  std::string text = with_line_ends(crate_file("crate_ref.smd"), "\r");
  // Line 14 is the second vertex of the first triangle.
  size_t at = 0;
  for (int line = 1; line < 14; ++line) at = text.find('\r', at) + 1;
  text.replace(at, text.find('\r', at) - at, "0 nonsense");
  const CaseDirs dirs = case_dirs("text/cr_smd_error");
  const fs::path smd = dirs.in / "cr.smd";
  write_bytes(smd, text);
  expect_info_and_convert_fail("cr-only smd", smd, "cr.mdl", Position::kLine, dirs.out);
  const RunResult run = run_cli("info " + quoted(smd.string()));
  EXPECT_NE(run.output.find("cr.smd:14:"), std::string::npos) << run.output;
}

// A damaged SMD can hold one line of a gigabyte; the message quoted it whole, escaped (4 GB of
// message and 12 GB of memory for a 1 GB line). It shows the field's start.
TEST(MalformedText, SmdMessageShowsTheStartOfALongField) {
  const CaseDirs dirs = case_dirs("text/long_field");
  const fs::path smd = dirs.in / "long.smd";
  write_bytes(smd, "version 1\nnodes\n" + std::string(1 << 20, '\x7f') + "\nend\n");
  expect_info_and_convert_fail("long field", smd, "long.mdl", Position::kLine, dirs.out);
  const RunResult run = run_cli("info " + quoted(smd.string()));
  EXPECT_LT(run.output.size(), 1000u);
  EXPECT_NE(run.output.find("long.smd:3:1: expected a bone index or 'end' of the nodes block, "
                            "found '\\x7F\\x7F"),
            std::string::npos)
      << run.output.substr(0, 300);
  EXPECT_NE(run.output.find("...'"), std::string::npos) << run.output.substr(0, 300);
}

TEST(MalformedText, Utf8ByteOrderMarkInSmdAndQc) {
  expect_same_crate("bom_smd", [](std::string& name, std::string& text) {
    if (name.ends_with(".smd")) text = kBom + text;
  });
  expect_same_crate("bom_qc", [](std::string& name, std::string& text) {
    if (name == "crate.qc") text = kBom + text;
  });
  // An SMD on its own, too.
  const fs::path dir = scratch_dir("malformed/text/bom_smd_info");
  write_bytes(dir / "crate_ref.smd", kBom + crate_file("crate_ref.smd"));
  const RunResult info = run_cli("info " + quoted((dir / "crate_ref.smd").string()));
  EXPECT_EQ(info.exit_code, 0) << info.output;
}

TEST(MalformedText, Utf8ByteOrderMarkInObj) {
  const fs::path dir = scratch_dir("malformed/text/bom_obj");
  for (const char* name : {"prop.mtl", "prop_wood.png"})
    write_bytes(dir / "plain" / name, gb::read_file(source_dir() / "fixtures/blender" / name));
  for (const char* name : {"prop.mtl", "prop_wood.png"})
    write_bytes(dir / "bom" / name, gb::read_file(source_dir() / "fixtures/blender" / name));
  const std::string obj = gb::read_file(source_dir() / "fixtures/blender/prop.obj");
  write_bytes(dir / "plain/prop.obj", obj);
  write_bytes(dir / "bom/prop.obj", kBom + obj);
  const RunResult plain = run_cli("info " + quoted((dir / "plain/prop.obj").string()) + " --json");
  const RunResult bom = run_cli("info " + quoted((dir / "bom/prop.obj").string()) + " --json");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  ASSERT_EQ(bom.exit_code, 0) << bom.output;
  const RunResult converted = run_cli("convert " + quoted((dir / "bom/prop.obj").string()) + " " +
                                      quoted((dir / "bom/prop.mdl").string()));
  ASSERT_EQ(converted.exit_code, 0) << converted.output;
  const RunResult reference = run_cli("convert " + quoted((dir / "plain/prop.obj").string()) + " " +
                                      quoted((dir / "plain/prop.mdl").string()));
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  EXPECT_TRUE(gb::read_file(dir / "bom/prop.mdl") == gb::read_file(dir / "plain/prop.mdl"));
}

TEST(MalformedText, ReportOfANameThatIsNotUtf8) {
  const CaseDirs dirs = case_dirs("text/report_latin1");
  // A Latin-1 file name (cafe with e-acute as the single byte 0xE9): valid on Linux, not UTF-8.
  write_bytes(dirs.in / "caf\xE9.smd", crate_file("crate_ref.smd"));
  write_bytes(dirs.in / "bad\xFF.smd", "version 1\nnodes\n");
  const fs::path report = dirs.out / "report.json";
  const RunResult run =
      run_cli("batch " + quoted(dirs.in.string()) + " " + quoted((dirs.out / "tree").string()) +
              " --to mdl -j 2 --report " + quoted(report.string()));
  EXPECT_EQ(run.exit_code, 1) << run.output; // bad\xFF.smd is damaged; the report still exists
  ASSERT_TRUE(fs::exists(report)) << run.output;
  const nlohmann::json doc = nlohmann::json::parse(gb::read_file(report), nullptr, false);
  ASSERT_FALSE(doc.is_discarded()) << "the report is not valid JSON";
  ASSERT_EQ(doc["files"].size(), 2u);
  for (const auto& file : doc["files"]) {
    ASSERT_TRUE(file.contains("input_bytes")) << file.dump();
    EXPECT_NE(file["input"].get<std::string>().find("\xEF\xBF\xBD"), std::string::npos);
  }
  const auto& bad = doc["files"][0];
  const auto& good = doc["files"][1];
  EXPECT_NE(bad["input_bytes"].get<std::string>().find("bad\\xFF.smd"), std::string::npos);
  EXPECT_EQ(bad["status"], "failed");
  EXPECT_NE(good["input_bytes"].get<std::string>().find("caf\\xE9.smd"), std::string::npos);
  EXPECT_EQ(good["status"], "converted");
  EXPECT_TRUE(good.contains("output_bytes"));
}

TEST(MalformedText, ControlCharactersInNamesAreEscaped) {
  const CaseDirs dirs = case_dirs("text/control");
  // A damaged SMD whose name would print a fake success line and a terminal escape sequence.
  const std::string name = "evil\n[1/1] ok fake.mdl (0.01 s)\x1B[2K.smd";
  write_bytes(dirs.in / name, "version 1\nnodes\n");
  const RunResult convert = run_cli("convert " + quoted((dirs.in / name).string()) + " " +
                                    quoted((dirs.out / "x.mdl").string()));
  EXPECT_EQ(convert.exit_code, 1) << convert.output;
  EXPECT_EQ(convert.output.find('\x1B'), std::string::npos) << convert.output;
  EXPECT_NE(convert.output.find("evil\\n[1/1] ok fake.mdl (0.01 s)\\e[2K.smd"), std::string::npos)
      << convert.output;
  const RunResult batch = run_cli("batch " + quoted(dirs.in.string()) + " " +
                                  quoted((dirs.out / "tree").string()) + " --to mdl -j 1");
  EXPECT_EQ(batch.exit_code, 1) << batch.output;
  EXPECT_EQ(batch.output.find('\x1B'), std::string::npos) << batch.output;
  EXPECT_EQ(batch.output.find("\n[1/1] ok fake"), std::string::npos) << batch.output;
  // A bone name holding a newline: the warning about it stays on one line.
  std::string smd = crate_file("crate_ref.smd");
  const size_t quote = smd.find('"', smd.find("nodes"));
  smd.insert(quote + 1, "x\nwarning: fake\x1B[0m");
  write_bytes(dirs.in / "bone.smd", smd);
  const RunResult info = run_cli("info " + quoted((dirs.in / "bone.smd").string()));
  EXPECT_EQ(info.output.find('\x1B'), std::string::npos) << info.output;
  EXPECT_EQ(info.output.find("\nwarning: fake"), std::string::npos) << info.output;
  fs::remove_all(dirs.out / "tree");
}

} // namespace
