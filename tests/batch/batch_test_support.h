// Helpers for the batch tests: running the real binary, building input folders out of the
// corpus, and looking at output trees.
#pragma once

#include "tests/support/test_support.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace gb::test::batch {

using gb::test::run_cli;
using gb::test::RunResult;
inline std::string quoted(const std::filesystem::path& path) {
  return gb::test::quoted(path.string());
}
RunResult run_batch(const std::filesystem::path& in, const std::filesystem::path& out,
                    const std::string& options);
// The batch, sent SIGINT as soon as it has printed its first progress line.
RunResult run_interrupted(const std::filesystem::path& in, const std::filesystem::path& out,
                          const std::string& options);

// QC projects (cube, man, duplicate_sequence_groups with its sibling shared_* folders),
// fixtures/crate, compiled models with T.mdl / NN.mdl companions, a .glb, a .gltf, an .obj;
// with `broken`: broken/truncated.mdl, broken/garbage.qc, loose/bad.smd (bad line 7).
void make_mixed_input(const std::filesystem::path& in, const std::filesystem::path& corpus,
                      bool broken);
// `copies` folders copy_NN/ of symlinks to a few sizeable corpus models.
void make_replicated_input(const std::filesystem::path& in, const std::filesystem::path& corpus,
                           int copies);

nlohmann::json read_json(const std::filesystem::path& path);
// The report without what legitimately differs between runs (timings, the output folder).
nlohmann::json without_seconds(nlohmann::json report);

// Relative path -> contents / mtime, of every file below `dir`.
std::map<std::string, std::string> file_bytes(const std::filesystem::path& dir);
std::map<std::string, std::filesystem::file_time_type> mtimes(const std::filesystem::path& dir);
std::vector<std::string> temp_files(const std::filesystem::path& dir);
void touch_later(const std::filesystem::path& file);

// A .glb whose header length is the file's size: never half-written.
bool is_complete_glb(const std::filesystem::path& file);

} // namespace gb::test::batch
