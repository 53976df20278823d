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
  expect_clean_failure({label + " info", "info " + quoted(input.string()), input.string(),
                        Position::kByte, dirs.out});
  expect_clean_failure(
      {label + " convert",
       "convert " + quoted(input.string()) + " " + quoted((dirs.out / (label + ".mdl")).string()),
       input.string(), Position::kByte, dirs.out});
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

} // namespace
