// File access shared by every reader and writer: whole-file reads, atomic writes (no
// half-written output ever), and the case-insensitive lookup real model sources need.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace gb {

// The whole file as bytes; throws gb::Error naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

// Writes to "<path>.tmp-<pid>" in the same folder, then renames it to `path` (an existing
// `path` is moved aside to "<path>.old-<pid>" first and deleted after). On any failure the
// temporary file is removed, the old file is put back, and gb::Error is thrown; `path` is
// never left half-written.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// Resolves `relative` (which may use '/' or '\\') below `base`, matching every path component
// ignoring ASCII case when the exact name does not exist. Empty when nothing matches.
// Exact matches win; among case-insensitive matches the lexicographically first one wins, so
// the answer does not depend on directory order.
std::optional<std::filesystem::path> find_file_ignore_case(const std::filesystem::path& base,
                                                           std::string_view relative);

// Path text with every '\\' turned into '/'.
std::string normalize_separators(std::string_view path);

} // namespace gb
