#include "core/files.h"

#include "core/error.h"
#include "core/strings.h"

#include "core/temp_files.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace gb {

namespace fs = std::filesystem;

namespace {

std::atomic<uint64_t> g_max_input_size{0}; // 0: by kind

struct KindCheckEntry {
  std::string extension;
  size_t head_bytes = 0;
  KindCheck check = nullptr;
};
std::vector<KindCheckEntry> g_kind_checks; // filled at start-up, read-only after

const KindCheckEntry* kind_check_of(const fs::path& path) {
  const std::string extension = to_lower_ascii(path.extension().string());
  for (const KindCheckEntry& entry : g_kind_checks)
    if (entry.extension == extension) return &entry;
  return nullptr;
}
thread_local FilesReadLog* t_read_log = nullptr;

// What a file that is not regular is, for the message.
std::string kind_problem(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder";
  if (S_ISFIFO(mode)) return "not a regular file (a FIFO)";
  if (S_ISCHR(mode)) return "not a regular file (a character device)";
  if (S_ISBLK(mode)) return "not a regular file (a block device)";
  if (S_ISSOCK(mode)) return "not a regular file (a socket)";
  return "not a regular file";
}

// An open regular file; the kind is checked on the opened descriptor (O_NONBLOCK: opening
// a FIFO must not wait for a writer).
class OpenFile {
public:
  explicit OpenFile(const fs::path& path) : name_(path.string()) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0)
      fail_in_file(name_, errno == ENOENT ? std::string("no such file")
                                          : "cannot open file for reading: " +
                                                std::string(std::strerror(errno)));
    struct stat info {};
    if (::fstat(fd_, &info) != 0) fail_in_file(name_, "cannot tell the file's size");
    if (!S_ISREG(info.st_mode)) fail_in_file(name_, kind_problem(info.st_mode));
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
    size_ = uint64_t(info.st_size);
    if (t_read_log) t_read_log->add(path);
  }
  ~OpenFile() { ::close(fd_); }
  OpenFile(const OpenFile&) = delete;
  OpenFile& operator=(const OpenFile&) = delete;

  uint64_t size() const { return size_; }
  // Up to `count` bytes from the start (fewer at the end of the file).
  std::string read(size_t count) const {
    std::string bytes(count, '\0');
    size_t done = 0;
    while (done < count) {
      const ssize_t got = ::pread(fd_, bytes.data() + done, count - done, off_t(done));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) fail_in_file(name_, "read error: " + std::string(std::strerror(errno)));
      if (got == 0) break;
      done += size_t(got);
    }
    bytes.resize(done);
    return bytes;
  }

private:
  std::string name_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

} // namespace

void set_max_input_size(uint64_t bytes) {
  g_max_input_size = bytes;
}
uint64_t max_input_size() {
  return g_max_input_size;
}
uint64_t max_input_size(const fs::path& path) {
  const uint64_t bytes = g_max_input_size;
  return bytes ? bytes : default_input_size_limit(to_lower_ascii(path.extension().string()));
}

void set_kind_check(std::string_view extension, size_t head_bytes, KindCheck check) {
  for (KindCheckEntry& entry : g_kind_checks)
    if (entry.extension == extension) {
      entry = {std::string(extension), head_bytes, check};
      return;
    }
  g_kind_checks.push_back({std::string(extension), head_bytes, check});
}

FilesReadLog::FilesReadLog(std::string input) : input_(std::move(input)), outer_(t_read_log) {
  t_read_log = this;
}
FilesReadLog::~FilesReadLog() {
  t_read_log = outer_;
}
void FilesReadLog::add(const fs::path& path) {
  for (FilesReadLog* log = this; log; log = log->outer_) log->files_.push_back(path);
}

std::string read_file(const fs::path& path) {
  // One sized read: the whole-file reads of a compile (hundreds of SMDs) are a measurable part
  // of its time, and stream iterators copy a byte at a time.
  // Its kind from its first bytes, then its size, then the rest: a 2 GB file of zeros named
  // .glb is told it is no glTF at once, not after seconds and gigabytes.
  const OpenFile file(path);
  if (const KindCheckEntry* kind = kind_check_of(path))
    kind->check(file.read(size_t(std::min<uint64_t>(kind->head_bytes, file.size()))), file.size(),
                path.string());
  const uint64_t limit = max_input_size(path);
  const std::string extension = to_lower_ascii(path.extension().string());
  if (file.size() > limit)
    fail_in_file(path.string(),
                 "the file is " + std::to_string(file.size()) +
                     " bytes, more than the input size limit of " + std::to_string(limit) +
                     " bytes" +
                     (g_max_input_size || extension.empty() ? std::string()
                                                            : " for a " + extension + " file") +
                     " (--max-input-size raises it)");
  return file.read(size_t(file.size()));
}

std::string read_file_head(const fs::path& path, size_t count) {
  const OpenFile file(path);
  return file.read(size_t(std::min<uint64_t>(count, file.size())));
}

std::string not_a_regular_file(const fs::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || S_ISREG(info.st_mode)) return {};
  return kind_problem(info.st_mode);
}

void refuse_output_over_input(const fs::path& output, const std::vector<fs::path>& read,
                              const std::string& input) {
  std::error_code ec;
  const bool exists = fs::exists(output, ec);
  const fs::path where = fs::weakly_canonical(output, ec);
  for (const fs::path& file : read) {
    std::error_code file_ec;
    const bool same = exists ? fs::equivalent(output, file, file_ec)
                             : fs::weakly_canonical(file, file_ec) == where;
    if (same)
      fail_in_file(input, "the output " + output.string() + " is " +
                              (file == fs::path(input)
                                   ? std::string("the input itself")
                                   : "a file this command reads (" + file.string() + ")") +
                              "; refusing to write over it");
  }
}

// The bytes into a new file at `temp`; never through a link planted at that name.
static void write_new_file(const fs::path& temp, std::string_view bytes, const std::string& name) {
  std::error_code ignored;
  fs::remove(temp, ignored); // a stale one of a process that had our pid
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0)
    fail_in_file(name, "cannot open file for writing: " + std::string(std::strerror(errno)));
  size_t done = 0;
  int reason = 0; // why the write stopped, for the message (No space left on device, ...)
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      reason = wrote < 0 ? errno : ENOSPC;
      break;
    }
    done += size_t(wrote);
  }
  if (::close(fd) != 0 && reason == 0) reason = errno;
  if (done < bytes.size() || reason != 0) {
    fs::remove(temp, ignored);
    fail_in_file(name, "write error: " + std::string(std::strerror(reason)));
  }
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  if (t_read_log) refuse_output_over_input(path, t_read_log->files(), t_read_log->input());
  fs::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid());
  fs::path aside = path;
  aside += ".old-" + std::to_string(::getpid());
  // Until the end, a signal that ends the process removes the temporary file and puts the
  // old output back (core/temp_files.h).
  const InFlightWrite in_flight(temp, aside, path);
  write_new_file(temp, bytes, path.string());
  // An existing output is first moved aside, then deleted: renaming over it makes ext4
  // (auto_da_alloc) write the new file's data out during the rename, 4-11 ms for a 4 MB .glb,
  // more than a tenth of a whole conversion. The path holds the old complete file, then
  // briefly nothing, then the new complete file; never a part of either.
  std::error_code ec;
  bool moved_aside = false;
  if (fs::is_regular_file(path, ec)) {
    fs::rename(path, aside, ec);
    moved_aside = !ec;
  }
  fs::rename(temp, path, ec);
  std::error_code ignored;
  if (ec) {
    fs::remove(temp, ignored);
    if (moved_aside) fs::rename(aside, path, ignored);
    fail_in_file(path.string(), "cannot rename temporary file: " + ec.message());
  }
  if (moved_aside) fs::remove(aside, ignored);
}

namespace {

// The folders to create for `folder` to exist, outermost first; throws when a file stands
// where one of them goes.
void add_missing_folders(const fs::path& folder, std::vector<fs::path>& missing) {
  std::vector<fs::path> chain;
  for (fs::path at = folder; !at.empty(); at = at.parent_path()) {
    std::error_code ec;
    const fs::file_status status = fs::status(at, ec);
    if (fs::is_directory(status)) break;
    if (fs::exists(status)) fail_in_file(at.string(), "is not a folder; cannot write into it");
    chain.push_back(at);
    if (at == at.parent_path()) break;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    if (std::find(missing.begin(), missing.end(), *it) == missing.end()) missing.push_back(*it);
}

} // namespace

void write_files_atomic(const std::vector<FileToWrite>& files,
                        const std::vector<fs::path>& folders) {
  std::vector<fs::path> missing; // folders this call creates, outermost first
  for (const fs::path& folder : folders) add_missing_folders(folder, missing);
  for (const FileToWrite& file : files) {
    if (t_read_log) refuse_output_over_input(file.path, t_read_log->files(), t_read_log->input());
    std::error_code ec;
    if (fs::is_directory(file.path, ec))
      fail_in_file(file.path.string(), "is a folder; cannot write the file there");
    add_missing_folders(file.path.parent_path(), missing);
  }
  std::vector<fs::path> created; // files that did not exist before
  try {
    for (const fs::path& folder : missing) {
      std::error_code ec;
      fs::create_directory(folder, ec);
      if (ec) fail_in_file(folder.string(), "cannot create the folder: " + ec.message());
    }
    for (const FileToWrite& file : files) {
      std::error_code ec;
      const bool existed = fs::exists(fs::symlink_status(file.path, ec));
      write_file_atomic(file.path, file.bytes);
      if (!existed) created.push_back(file.path);
    }
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& file : created) fs::remove(file, ignored);
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) fs::remove(*it, ignored);
    throw;
  }
}

std::string normalize_separators(std::string_view path) {
  std::string out(path);
  std::replace(out.begin(), out.end(), '\\', '/');
  return out;
}

// One path component below `dir`: the exact name if it exists, else the lexicographically
// first entry equal to it ignoring case.
static std::optional<fs::path> match_component(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (name == "." || name == "..") return dir / name;
  fs::path exact = dir / name;
  if (fs::exists(exact, ec)) return exact;
  std::vector<std::string> matches;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string entry = it->path().filename().string();
    if (equals_ignore_case(entry, name)) matches.push_back(entry);
  }
  if (matches.empty()) return std::nullopt;
  std::sort(matches.begin(), matches.end());
  return dir / matches.front();
}

std::optional<fs::path> find_file_ignore_case(const fs::path& base, std::string_view relative) {
  std::string text = normalize_separators(relative);
  fs::path current = base;
  if (!text.empty() && text.front() == '/') current = "/";
  size_t start = 0;
  while (start <= text.size()) {
    size_t slash = text.find('/', start);
    if (slash == std::string::npos) slash = text.size();
    std::string part = text.substr(start, slash - start);
    start = slash + 1;
    if (part.empty()) {
      if (slash == text.size()) break;
      continue;
    }
    auto next = match_component(current, part);
    if (!next) return std::nullopt;
    current = *next;
    if (slash == text.size()) break;
  }
  std::error_code ec;
  if (!fs::exists(current, ec)) return std::nullopt;
  return current.lexically_normal();
}

} // namespace gb
