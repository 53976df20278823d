// Damaged binary FBX files through `info` and `convert x.fbx out/x.mdl`: record and property
// lengths that run past their parent or wrap around, a file cut in half, counts x1000. Each
// must fail with "x.fbx: byte N", status 1 and nothing written. The first case made Debian's
// libassimp 5.2.5 abort the whole process (ai_assert in its binary FBX tokenizer).
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <utility>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

constexpr size_t first_record = 27; // after the magic, 0x1A 0x00 and the version

void put(std::string& out, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out += char((value >> (8 * i)) & 0xff);
}
void overwrite(std::string& bytes, size_t at, uint64_t value, int size) {
  std::string field;
  put(field, value, size);
  bytes.replace(at, size_t(size), field);
}
uint64_t read(const std::string& bytes, size_t at, int size) {
  uint64_t value = 0;
  std::memcpy(&value, bytes.data() + at, size_t(size));
  return value;
}

// A version 7500 file (64-bit record fields) holding one record with one integer property,
// whose property list length is `list_length`.
std::string one_record_7500(uint64_t list_length) {
  std::string out("Kaydara FBX Binary  \0\x1a\0", 23);
  put(out, 7500, 4);
  const std::string name = "FBXHeaderExtension";
  const uint64_t end = first_record + 25 + name.size() + 5;
  put(out, end, 8), put(out, 1, 8), put(out, list_length, 8), put(out, name.size(), 1);
  out += name + 'I';
  put(out, 1000, 4);
  out.append(25 + 200, '\0'); // the closing null record and room for a footer
  return out;
}

const std::string& character_fbx() {
  static const std::string bytes = gb::read_file(source_dir() / "fixtures/blender/character.fbx");
  return bytes;
}

void expect_fbx_fails(const std::string& label, const std::string& fbx) {
  const CaseDirs dirs = case_dirs("fbx/" + label);
  const fs::path input = dirs.in / (label + ".fbx");
  write_bytes(input, fbx);
  expect_info_and_convert_fail(label, input, label + ".mdl", Position::kByte, dirs.out);
}

TEST(MalformedFbx, PropertyListLengthThatWrapsAround) {
  // 2^64 - 371: a pointer plus this lands before the list's start (libassimp aborted).
  expect_fbx_fails("list_length_wraps", one_record_7500(~uint64_t(0) - 370));
  expect_fbx_fails("list_length_huge", one_record_7500(uint64_t(1) << 40));
}

TEST(MalformedFbx, RecordsPastTheFile) {
  ASSERT_EQ(read(character_fbx(), 23, 4), 7400u); // 32-bit record fields
  std::string end_x1000 = character_fbx();
  overwrite(end_x1000, first_record, read(end_x1000, first_record, 4) * 1000, 4);
  expect_fbx_fails("node_end_x1000", end_x1000);
  std::string count_x1000 = character_fbx();
  overwrite(count_x1000, first_record + 4, 1000, 4);
  expect_fbx_fails("property_count_x1000", count_x1000);
  expect_fbx_fails("truncated_half", character_fbx().substr(0, character_fbx().size() / 2));
}

// A mutation of the corpus's Kenney character (26 bytes, found by fuzz_assimp) on which
// libassimp 5.2.5 frees memory twice inside its own aiScene destructor: glibc aborts the
// import. The record walk finds nothing wrong (the damage is in values, not lengths), so this
// is the child process's case: the file is refused and the command lives. Assimp says nothing
// of where, so the message names the file alone.
TEST(MalformedFbx, LibraryCrashEndsOnlyTheChildImport) {
  GB_REQUIRE_CORPUS(corpus);
  std::string fbx = gb::read_file(corpus / "fbx/maya_kenney_character_7700_binary.fbx");
  const std::pair<size_t, uint8_t> mutation[] = {
      {48907, 0x30},  {109112, 0x4b}, {109113, 0x6e}, {109114, 0x65}, {109115, 0x65},
      {109116, 0x43}, {109117, 0x74}, {109118, 0x72}, {109119, 0x6c}, {232149, 0xd7},
      {268046, 0x24}, {268047, 0x63}, {268048, 0x6c}, {268049, 0x72}, {268050, 0x2e},
      {268051, 0x64}, {268052, 0x69}, {268053, 0x66}, {268054, 0x66}, {344525, 0x2e},
      {404815, 0x32}, {461864, 0x08}, {700943, 0xf9}, {700944, 0x66}, {703309, 0x32},
      {739847, 0x32}};
  ASSERT_EQ(fbx.size(), 741936u);
  for (const auto& [at, value] : mutation) fbx[at] = char(value);
  const CaseDirs dirs = case_dirs("fbx/assimp_double_free");
  const fs::path input = dirs.in / "double_free.fbx";
  write_bytes(input, fbx);
  const std::string mdl = quoted((dirs.out / "double_free.mdl").string());
  // Checked here rather than by expect_clean_failure: under AddressSanitizer the child prints
  // its report of libassimp's double free, which is the library's, not a finding in ours.
  for (const std::string& command :
       {"info " + quoted(input.string()), "convert " + quoted(input.string()) + " " + mdl}) {
    const RunResult run = run_cli(command);
    EXPECT_EQ(run.exit_code, 1) << command << run.output;
    EXPECT_NE(run.output.find("double_free.fbx: Assimp cannot read it: the import was stopped "
                              "by signal"),
              std::string::npos)
        << run.output;
    EXPECT_TRUE(fs::is_empty(dirs.out)) << command;
  }
}

} // namespace
