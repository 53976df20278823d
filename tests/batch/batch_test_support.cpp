#include "tests/batch/batch_test_support.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace gb::test::batch {

namespace fs = std::filesystem;

RunResult run_batch(const fs::path& in, const fs::path& out, const std::string& options) {
  return run_cli("batch " + quoted(in) + " " + quoted(out) + " " + options);
}

RunResult run_interrupted(const fs::path& in, const fs::path& out, const std::string& options) {
  // SIGINT once the first file is done (its progress line is out), not after a fixed delay: on
  // a loaded machine the command may not have set up its handler by then, and the default
  // action's status (128 + 2) reads the same 130. The wait is bounded (60 s).
  const std::string log = quoted(out.parent_path() / "interrupted.log");
  const std::string command =
      quoted(cli_path()) + " batch " + quoted(in) + " " + quoted(out) + " " + options;
  return gb::test::run_shell("{ " + command + " > " + log + " 2>&1 & pid=$!; i=0; " +
                             "while [ ! -s " + log + " ] && [ $i -lt 1200 ]; do sleep 0.05; " +
                             "i=$((i + 1)); done; kill -INT $pid; wait $pid; status=$?; cat " +
                             log + "; exit $status; }");
}

namespace {

void link(const fs::path& target, const fs::path& link_path) {
  fs::create_directories(link_path.parent_path());
  if (fs::is_directory(target))
    fs::create_directory_symlink(target, link_path);
  else
    fs::create_symlink(target, link_path);
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

} // namespace

void make_mixed_input(const fs::path& in, const fs::path& corpus, bool broken) {
  const fs::path hl = corpus / "hl-sources";
  const fs::path mdl = corpus / "mdl";
  link(hl / "cube", in / "cube");
  link(hl / "assimp_man", in / "man");
  link(hl / "assimp_duplicate_sequence_groups", in / "dsg");
  fs::create_directories(in / "crate");
  fs::copy(source_dir() / "fixtures/crate", in / "crate", fs::copy_options::recursive);
  for (const char* name : {"man.mdl", "manT.mdl", "man01.mdl", "chrome_sphere.mdl"})
    link(mdl / "assimp-hl1" / name, in / "models" / name);
  for (const char* name : {"w_kn.mdl", "w_knT.mdl"}) link(mdl / "ns" / name, in / "models" / name);
  link(mdl / "assimp-hl1/duplicate_sequence_groups", in / "models/duplicate_sequence_groups");
  link(corpus / "gltf/BoxAnimated/glTF-Binary/BoxAnimated.glb", in / "gltf/BoxAnimated.glb");
  link(corpus / "gltf/SimpleSkin/SimpleSkin.gltf", in / "gltf/SimpleSkin.gltf");
  link(corpus / "obj/box/box.obj", in / "obj/box.obj");
  if (!broken) return;
  write_text(in / "broken/truncated.mdl",
             read_bytes(mdl / "assimp-hl1/chrome_sphere.mdl").substr(0, 300));
  write_text(in / "broken/garbage.qc", "\x01\x02 garbage {\n$body body missing_mesh\n");
  write_text(in / "loose/bad.smd",
             "version 1\nnodes\n0 \"root\" -1\nend\nskeleton\ntime 0\n0 1 2\nend\n");
}

void make_replicated_input(const fs::path& in, const fs::path& corpus, int copies) {
  const fs::path ns = corpus / "mdl/ns";
  for (int i = 0; i < copies; ++i) {
    char folder[32];
    std::snprintf(folder, sizeof folder, "copy_%02d", i);
    for (const char* name : {"soldier/soldier.mdl", "v_hmg.mdl", "hive.mdl", "hivet.mdl"}) {
      fs::path target =
          std::string(name).find('/') != std::string::npos ? ns / "player" / name : ns / name;
      link(target, in / folder / fs::path(name).filename());
    }
  }
}

nlohmann::json read_json(const fs::path& path) {
  std::string text = read_bytes(path);
  if (text.empty()) return nlohmann::json::object();
  return nlohmann::json::parse(text);
}

nlohmann::json without_seconds(nlohmann::json report) {
  report.erase("seconds");
  report.erase("output_dir");
  for (auto& file : report["files"]) file.erase("seconds");
  return report;
}

std::map<std::string, std::string> file_bytes(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).generic_string()] = read_bytes(entry.path());
  return files;
}

std::map<std::string, fs::file_time_type> mtimes(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> times;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      times[fs::relative(entry.path(), dir).generic_string()] = entry.last_write_time();
  return times;
}

std::vector<std::string> temp_files(const fs::path& dir) {
  std::vector<std::string> found;
  if (!fs::exists(dir)) return found;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      found.push_back(entry.path().string());
  return found;
}

void touch_later(const fs::path& file) {
  fs::last_write_time(file, fs::file_time_type::clock::now());
}

bool is_complete_glb(const fs::path& file) {
  const std::string bytes = read_bytes(file);
  if (bytes.size() < 12 || bytes.compare(0, 4, "glTF") != 0) return false;
  uint32_t length = 0;
  for (int i = 3; i >= 0; --i) length = (length << 8) | uint8_t(bytes[size_t(8 + i)]);
  return length == bytes.size();
}

} // namespace gb::test::batch
