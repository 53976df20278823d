#include "cli/batch_plan.h"

#include "cli/batch_inputs.h"
#include "core/error.h"
#include "core/strings.h"

#include <algorithm>
#include <map>
#include <set>
#include <system_error>

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kInputKinds = {".glb", ".gltf", ".obj", ".fbx", ".qc", ".mdl", ".smd"};

// in/a/b/x.qc -> a/b/x.mdl; for QC output a folder per model, a/b/x/x.qc, because every
// project brings SMDs and BMPs whose names would collide with their neighbours'.
std::string output_of(const std::string& input, const std::string& target) {
  const std::string folder = folder_of(input);
  const std::string stem = fs::path(input).stem().string();
  const std::string prefix = folder.empty() ? std::string() : folder + "/";
  if (target == "qc") return prefix + stem + "/" + stem + ".qc";
  return prefix + stem + "." + target;
}

// Converting a file into its own kind would only rewrite it; say so instead.
std::string same_kind_reason(const std::string& ext, const std::string& target) {
  if (ext == ".qc" && target == "qc") return "already a QC project";
  if (ext == ".mdl" && target == "mdl") return "already a compiled model";
  if (ext == "." + target) return "already a ." + target + " file";
  return {};
}

} // namespace

std::vector<BatchItem> plan_batch(const fs::path& in_dir, const std::vector<TreeFile>& files,
                                  const std::string& target) {
  TreeIndex index(in_dir, files);
  std::vector<BatchItem> items;
  std::map<std::string, std::string> owner; // output -> the input that writes it
  for (const TreeFile& file : files) {
    const std::string ext = to_lower_ascii(fs::path(file.path).extension().string());
    if (!kInputKinds.count(ext)) continue;
    if (ext == ".mdl" && index.is_mdl_companion(file.path)) continue;
    if (ext == ".smd" && index.is_claimed_smd(file.path)) continue;
    BatchItem item;
    item.input = file.path;
    item.reason = same_kind_reason(ext, target);
    if (item.reason.empty()) {
      item.output = output_of(file.path, target);
      item.newest_source = index.newest_source(file.path);
      auto [it, inserted] = owner.emplace(item.output, file.path);
      if (!inserted) item.reason = "its output " + item.output + " is written by " + it->second;
    }
    if (!item.reason.empty()) {
      item.status = BatchStatus::skipped;
      item.output.clear();
    }
    items.push_back(std::move(item));
  }
  return items;
}

} // namespace gb::cli
