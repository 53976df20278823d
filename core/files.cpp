#include "core/files.h"

#include "core/error.h"
#include "core/strings.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace gb {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  // One sized read: the whole-file reads of a compile (hundreds of SMDs) are a measurable part
  // of its time, and stream iterators copy a byte at a time.
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail_in_file(path.string(), "cannot open file for reading");
  const std::streamoff size = in.tellg();
  if (size < 0) fail_in_file(path.string(), "cannot tell the file's size");
  std::string bytes(size_t(size), '\0');
  in.seekg(0);
  if (size > 0 && !in.read(bytes.data(), size)) fail_in_file(path.string(), "read error");
  return bytes;
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  fs::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      fail_in_file(path.string(),
                   std::string("cannot open file for writing: ") + std::strerror(errno));
    errno = 0;
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) {
      const int reason = errno;
      out.close();
      std::error_code ignored;
      fs::remove(temp, ignored);
      fail_in_file(path.string(), std::string("write error: ") +
                                      (reason ? std::strerror(reason) : "the stream failed"));
    }
  }
  // An existing output is first moved aside, then deleted: renaming over it makes ext4
  // (auto_da_alloc) write the new file's data out during the rename, 4-11 ms for a 4 MB .glb,
  // more than a tenth of a whole conversion. The path holds the old complete file, then
  // briefly nothing, then the new complete file; never a part of either.
  std::error_code ec;
  fs::path aside = path;
  aside += ".old-" + std::to_string(::getpid());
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
