// File access shared by every reader and writer: whole-file reads, atomic writes (no
// half-written output ever), and the case-insensitive lookup real model sources need.
#pragma once

#include "core/input_limits.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gb {

// The largest file a reader takes whole: by kind (core/input_limits.h), or one value for
// every kind (--max-input-size). Process-wide, set once by the command line; 0 = by kind.
void set_max_input_size(uint64_t bytes);
uint64_t max_input_size();                                  // what was set: 0 = by kind
uint64_t max_input_size(const std::filesystem::path& path); // the limit for that file

// A check of a file's kind from its first bytes (at most the count it was installed with,
// fewer when the file is shorter; `size` is the whole file's): throws gb::Error naming
// `name` and the byte when the file is no file of that kind.
using KindCheck = void (*)(std::string_view head, uint64_t size, const std::string& name);

// Installs the check read_file runs on every file whose lower-case extension is `extension`
// (".glb"), before its size is checked and the rest is read. Set at start-up, before any
// thread reads (the table is not locked); a second call for an extension replaces the first.
void set_kind_check(std::string_view extension, size_t head_bytes, KindCheck check);

// The whole file as bytes; throws gb::Error naming the file when it cannot be read, is not a
// regular file (or a link to one: a FIFO or a device would block or never end, a folder is
// no file), fails the kind check of its extension, or is larger than max_input_size(path).
// The checks are made on the opened file, so nothing can be swapped in between.
std::string read_file(const std::filesystem::path& path);

// The first `count` bytes (fewer when the file is shorter), with read_file's refusals except
// the kind check and the size limit.
std::string read_file_head(const std::filesystem::path& path, size_t count);

// Why `path` is not a file a reader may open ("is a folder", "not a regular file (a FIFO)"),
// following links; empty when it is a regular file or does not exist.
std::string not_a_regular_file(const std::filesystem::path& path);

// Every file read_file and read_file_head read on this thread while the log is alive, logged
// in every log alive (a command run inside another, as render runs convert, reads for both):
// what a command read, so that it never writes over one.
// write_file_atomic refuses, naming `input` (the file the user gave), to write over any of
// them; a command checks its main outputs itself before it writes anything.
class FilesReadLog {
public:
  explicit FilesReadLog(std::string input);
  ~FilesReadLog();
  FilesReadLog(const FilesReadLog&) = delete;
  FilesReadLog& operator=(const FilesReadLog&) = delete;
  const std::vector<std::filesystem::path>& files() const { return files_; }
  const std::string& input() const { return input_; }
  void add(const std::filesystem::path& path); // to this log and every outer one

private:
  std::string input_;
  std::vector<std::filesystem::path> files_;
  FilesReadLog* outer_;
};

// Throws gb::Error naming `input` when `output` is (same device and inode, or the same path
// when it does not exist yet) one of `read`: a command must never write over what it reads.
void refuse_output_over_input(const std::filesystem::path& output,
                              const std::vector<std::filesystem::path>& read,
                              const std::string& input);

// Writes to "<path>.tmp-<pid>" in the same folder, then renames it to `path` (an existing
// `path` is moved aside to "<path>.old-<pid>" first and deleted after). On any failure the
// temporary file is removed, the old file is put back, and gb::Error is thrown; `path` is
// never left half-written.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// One file of a set written together.
struct FileToWrite {
  std::filesystem::path path;
  std::string bytes;
};

// Writes a set of files that belong together (a QC project, a model and its companions), in
// order, each as write_file_atomic does, after creating `folders` and the files' folders.
// Everything is decided before the first byte is written: a file over one the command read
// (FilesReadLog), a folder where a file goes, or a file where a folder goes refuses the whole
// set. When a write fails midway, the files and folders this call created are removed again
// (a file it replaced stays replaced), so a failure leaves no part of a new set behind.
void write_files_atomic(const std::vector<FileToWrite>& files,
                        const std::vector<std::filesystem::path>& folders = {});

// Resolves `relative` (which may use '/' or '\\') below `base`, matching every path component
// ignoring ASCII case when the exact name does not exist. Empty when nothing matches.
// Exact matches win; among case-insensitive matches the lexicographically first one wins, so
// the answer does not depend on directory order.
std::optional<std::filesystem::path> find_file_ignore_case(const std::filesystem::path& base,
                                                           std::string_view relative);

// Path text with every '\\' turned into '/'.
std::string normalize_separators(std::string_view path);

} // namespace gb
