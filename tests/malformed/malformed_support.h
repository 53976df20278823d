// What every malformed-input case checks: the goldbridge command, run with a time limit on a
// damaged file, exits with status 1, its message names the file and a position in it, and the
// output folder stays empty (no output, no temporary file).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace gb::test {

// How a message must say where the damage is, right after the file name.
enum class Position {
  kLine,   // "file:12" or "file:12:3"
  kByte,   // "file: byte 345"
  kObject, // "file" ... "accessor 3" / "bufferView 0" / "image 1" (glTF objects)
  kNone,   // the file name alone (a file that is missing names no position in itself)
};

struct MalformedCase {
  std::string label;     // shown when the case fails
  std::string arguments; // goldbridge arguments, already quoted
  std::string file;      // the file the message must name (its file name is enough)
  Position position = Position::kNone;
  std::filesystem::path output_dir; // must be empty afterwards
};

// Runs the case under `timeout`; records a failure for each broken promise.
void expect_clean_failure(const MalformedCase& c);

// The two cases every damaged input gets: `info input` and `convert input out_dir/output_name`,
// each failing cleanly and naming `input` at `position`.
void expect_info_and_convert_fail(const std::string& label, const std::filesystem::path& input,
                                  const std::string& output_name, Position position,
                                  const std::filesystem::path& out_dir);

// A scratch folder with empty in/ and out/ subfolders.
struct CaseDirs {
  std::filesystem::path in, out;
};
CaseDirs case_dirs(const std::string& name);

// Writes `bytes` to `path` (creating folders).
void write_bytes(const std::filesystem::path& path, const std::string& bytes);

// fixtures/crate compiled to .mdl, and that converted to .glb, once per test program: the
// undamaged files the cases start from (empty, with a failure recorded, if either fails).
const std::string& crate_mdl();
const std::string& crate_glb();

// Little-endian 32-bit values inside binary files (MDL, GLB) being damaged.
uint32_t u32(const std::string& bytes, size_t at);
void put32(std::string& out, uint32_t value);

} // namespace gb::test
