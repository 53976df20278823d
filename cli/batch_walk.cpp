// The walk of IN_DIR (links followed, loops cut) and the tidying of OUT_DIR before a batch:
// its folders as they are, never through a link, and the temporaries of runs that died.
#include "cli/batch_walk.h"

#include "core/error.h"
#include "core/outside_files.h"
#include "core/temp_files.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <optional>
#include <set>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <utility>

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

using FolderId = std::pair<dev_t, ino_t>;

std::optional<FolderId> folder_id(const fs::path& folder) {
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) return std::nullopt;
  return FolderId{info.st_dev, info.st_ino};
}

bool inside(const fs::path& path, const fs::path& folder) {
  auto [end, unused] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
  (void)unused;
  return !folder.empty() && end == folder.end();
}

struct Walk {
  fs::path root;
  fs::path skip; // OUT_DIR (resolved) when it lies inside IN_DIR
  std::set<FolderId> walked;
  TreeListing listing;

  std::string relative(const fs::path& path) const {
    return path.lexically_relative(root).generic_string();
  }

  // A link to a folder is followed once: never back into a folder of the walk (a loop such as
  // `ln -s . loop`, or two links to one folder), never into IN_DIR itself, walked anyway.
  bool follow_link(const fs::path& link) {
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(link, ec);
    const std::optional<FolderId> id = folder_id(link);
    std::string why;
    if (ec || !id)
      why = "its target cannot be resolved";
    else if (walked.count(*id))
      why = "it leads back into " + target.string() + ", already walked";
    else if (lies_inside(target, root))
      why = "it leads into " + target.string() + ", inside IN_DIR, which is walked anyway";
    if (why.empty()) return true;
    listing.notes.push_back("skipped folder link " + relative(link) + ": " + why);
    return false;
  }

  void add_file(const fs::path& path) {
    std::error_code ec;
    if (!skip.empty() && inside(fs::weakly_canonical(path, ec), skip)) return;
    TreeFile file;
    // Lexically: resolving the links the walk follows would lead outside.
    file.path = relative(path);
    file.mtime = fs::last_write_time(path, ec);
    listing.files.push_back(std::move(file));
  }

  void walk(const fs::path& folder) {
    if (const std::optional<FolderId> id = folder_id(folder)) walked.insert(*id);
    std::vector<fs::path> entries;
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
      entries.push_back(it->path());
    if (ec == std::errc::permission_denied) return; // as before: unreadable folders are skipped
    // A walk that stopped early would silently drop inputs.
    if (ec) fail_in_file(folder.string(), "cannot walk the folder: " + ec.message());
    std::sort(entries.begin(), entries.end()); // which of two links is followed: the first
    for (const fs::path& entry : entries) {
      std::error_code entry_ec;
      const fs::file_status own = fs::symlink_status(entry, entry_ec);
      const fs::file_status target = fs::status(entry, entry_ec);
      if (fs::is_directory(target)) {
        if (!skip.empty() && fs::weakly_canonical(entry, entry_ec) == skip) continue;
        if (fs::is_symlink(own) && !follow_link(entry)) continue;
        if (!fs::is_symlink(own) && folder_id(entry) && walked.count(*folder_id(entry))) continue;
        walk(entry);
      } else if (fs::is_regular_file(target)) {
        add_file(entry);
      }
    }
  }
};

// A process of that pid runs goldbridge: its temporaries are in flight, not stale.
bool goldbridge_is_running(long pid) {
  if (pid == long(::getpid())) return false; // ours from a previous process: none in flight yet
  if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) return false;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name.rfind("goldbridge", 0) == 0;
}

} // namespace

TreeListing list_tree(const fs::path& root, const fs::path& exclude) {
  Walk walk;
  walk.root = root;
  std::error_code ec;
  walk.skip = exclude.empty() ? fs::path() : fs::weakly_canonical(exclude, ec);
  walk.walk(root);
  std::sort(walk.listing.files.begin(), walk.listing.files.end(),
            [](const TreeFile& a, const TreeFile& b) { return a.path < b.path; });
  return std::move(walk.listing);
}

std::string folder_relation_problem(const fs::path& in_dir, const fs::path& out_dir) {
  std::error_code ec;
  const fs::path in = fs::weakly_canonical(fs::absolute(in_dir), ec);
  const fs::path out = fs::weakly_canonical(fs::absolute(out_dir), ec);
  const std::string why = ": outputs beside their inputs would be read back as inputs by the "
                          "next run and could replace sources; give a separate OUT_DIR (a "
                          "folder inside IN_DIR is fine, it is not walked)";
  if (in == out) return "OUT_DIR is IN_DIR" + why;
  if (inside(in, out)) return "IN_DIR lies inside OUT_DIR" + why;
  return {};
}

std::string link_on_output_path(const fs::path& out_dir, const fs::path& relative) {
  fs::path folder = out_dir;
  for (const fs::path& part : relative.parent_path()) {
    folder /= part;
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(folder, ec)))
      return "the output folder " + folder.string() +
             " is a link; batch never writes through a link inside OUT_DIR (remove it)";
  }
  return {};
}

std::vector<std::string> remove_stale_temporaries(const fs::path& out_dir) {
  std::vector<std::string> notes;
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(out_dir, ec)) && !fs::is_directory(out_dir, ec))
    return notes;
  // Links are not followed: OUT_DIR's own files only.
  for (fs::recursive_directory_iterator it(out_dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code entry_ec;
    if (!it->is_regular_file(entry_ec) || it->is_symlink(entry_ec)) continue;
    const std::string name = it->path().filename().string();
    const long pid = temp_file_pid(name);
    if (pid == 0 || goldbridge_is_running(pid)) continue;
    const size_t old_at = name.rfind(".old-"), temp_at = name.rfind(".tmp-");
    const bool aside =
        old_at != std::string::npos && (temp_at == std::string::npos || old_at > temp_at);
    const fs::path target = it->path().parent_path() / name.substr(0, aside ? old_at : temp_at);
    // A previous output moved aside by a run that died before the new one was in place.
    if (aside && !fs::exists(fs::symlink_status(target, entry_ec)))
      fs::rename(it->path(), target, entry_ec);
    else
      fs::remove(it->path(), entry_ec);
    if (!entry_ec)
      notes.push_back("removed " + it->path().string() + ": a temporary file of process " +
                      std::to_string(pid) + ", which is gone");
  }
  return notes;
}

} // namespace gb::cli
