// The file system side of `goldbridge batch`: walking IN_DIR, and what OUT_DIR must not be.
#pragma once

#include "cli/batch_plan.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gb::cli {

// Every regular file below `root`, relative and sorted, with the lines saying which folder
// links were not followed. Links are followed, but never back into a folder already walked
// (device and inode: `ln -s . loop`, two links to one folder) nor into IN_DIR, whose folders
// are walked anyway; `exclude` (OUT_DIR when it lies inside IN_DIR) is not entered.
struct TreeListing {
  std::vector<TreeFile> files;
  std::vector<std::string> notes;
};
TreeListing list_tree(const std::filesystem::path& root, const std::filesystem::path& exclude);

// Why OUT_DIR cannot be used with IN_DIR (equal, or containing it), empty when it can.
std::string folder_relation_problem(const std::filesystem::path& in_dir,
                                    const std::filesystem::path& out_dir);

// Why `relative` (an output below OUT_DIR) cannot be written: a folder on its way is a link.
std::string link_on_output_path(const std::filesystem::path& out_dir,
                                const std::filesystem::path& relative);

// Removes the "X.tmp-PID" files (and puts back the "X.old-PID" ones) below OUT_DIR whose
// process is gone or is no goldbridge (the pid was reused); those of a running goldbridge
// (another batch writing there) are left. One line per file removed.
std::vector<std::string> remove_stale_temporaries(const std::filesystem::path& out_dir);

} // namespace gb::cli
