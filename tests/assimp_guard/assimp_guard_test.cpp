// importers/assimp/assimp_guard.h: each Assimp import runs first in goldbridge started again
// on its hidden command. Shown here: that command's answers, what the guard program is given
// and how its end is reported, many guarded imports from a caller whose other threads hold
// locks and churn the heap (what batch -j does), and batch -j 2 giving -j 1's outputs.
#include "core/error.h"
#include "core/files.h"
#include "importers/assimp/assimp_guard.h"
#include "importers/assimp/assimp_reader.h"
#include "tests/support/test_support.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

const std::string kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

std::span<const uint8_t> bytes_of(const std::string& text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

std::string noise(unsigned seed) {
  std::mt19937 random(seed);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = char(random());
  return bytes;
}

// The message of the gb::Error parse_assimp throws, or "" when it read the file.
std::string parse_error(const std::string& bytes, const std::string& name) {
  try {
    gb::parse_assimp(bytes_of(bytes), name);
  } catch (const gb::Error& e) {
    return e.what();
  }
  return "";
}

// The guard program for one test; goldbridge itself again afterwards.
struct GuardProgram {
  explicit GuardProgram(const std::string& program) { gb::set_assimp_guard_program(program); }
  ~GuardProgram() { gb::set_assimp_guard_program(cli_path().string()); }
};

fs::path write_script(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path script = dir / name;
  gb::write_file_atomic(script, "#!/bin/sh\n" + body + "\n");
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

TEST(AssimpGuard, HiddenCommandReadsRefusesAndIsNotListed) {
  ASSERT_FALSE(cli_path().empty()) << "GOLDBRIDGE_CLI is not set (run through ctest)";
  const fs::path dir = scratch_dir("assimp_guard_command");
  gb::write_file_atomic(dir / "quad.obj", kQuad);
  gb::write_file_atomic(dir / "noise.fbx", noise(7));
  const std::string cli = quoted(cli_path().string());
  // Standard output alone: the group's own 2>/dev/null wins over run_shell's 2>&1.
  const RunResult read = run_shell("{ " + cli + " __assimp-check quad.obj < " +
                                   quoted((dir / "quad.obj").string()) + " 2>/dev/null; }");
  EXPECT_EQ(read.exit_code, 0) << read.output;
  EXPECT_EQ(read.output, ""); // success says nothing
  const RunResult refused = run_shell("{ " + cli + " __assimp-check noise.fbx < " +
                                      quoted((dir / "noise.fbx").string()) + " 2>/dev/null; }");
  EXPECT_EQ(refused.exit_code, 3) << refused.output;
  EXPECT_FALSE(refused.output.empty()); // Assimp's own message
  EXPECT_EQ(run_shell(cli + " __assimp-check < /dev/null").exit_code, 2);
  const RunResult help = run_cli("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.output.find("assimp-check"), std::string::npos) << help.output;
}

bool ignores_interrupt(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("SigIgn:", 0) == 0) return std::stoull(line.substr(7), nullptr, 16) & 2u;
  return false;
}

// Ctrl-C signals the whole process group: the child must not die of it while batch finishes
// its in-flight files. Started here with SIGINT at its default action, the hidden command is
// sent SIGINT once it has set itself up, then given its model: it reads it all the same.
TEST(AssimpGuard, HiddenCommandOutlivesAnInterrupt) {
  ASSERT_FALSE(cli_path().empty()) << "GOLDBRIDGE_CLI is not set (run through ctest)";
  int input[2];
  ASSERT_EQ(pipe(input), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, input[1]);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t interrupt;
  sigemptyset(&interrupt);
  sigaddset(&interrupt, SIGINT);
  posix_spawnattr_setsigdefault(&attributes, &interrupt);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  std::string cli = cli_path().string();
  std::vector<char*> argv{cli.data(), const_cast<char*>("__assimp-check"),
                          const_cast<char*>("quad.obj"), nullptr};
  pid_t child = -1;
  ASSERT_EQ(posix_spawn(&child, cli.c_str(), &actions, &attributes, argv.data(), environ), 0);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  close(input[0]);
  for (int tries = 0; tries < 6000 && !ignores_interrupt(child); ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(ignores_interrupt(child));
  kill(child, SIGINT);
  EXPECT_EQ(write(input[1], kQuad.data(), kQuad.size()), ssize_t(kQuad.size()));
  close(input[1]);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

TEST(AssimpGuard, GuardProgramGetsTheModelAndItsEndIsReported) {
  const fs::path dir = scratch_dir("assimp_guard_wiring");
  {
    // It is given the hidden command, the name, the folder of a file read from disk, and
    // the bytes on standard input.
    const fs::path seen = dir / "seen";
    const GuardProgram guard(write_script(dir, "record.sh",
                                          "printf '%s\\n' \"$@\" > " +
                                              quoted(seen.string() + ".args") + "; cat > " +
                                              quoted(seen.string() + ".bytes")));
    const fs::path model = dir / "quad.obj";
    gb::write_file_atomic(model, kQuad);
    const gb::Scene scene = gb::read_assimp(model);
    EXPECT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(gb::read_file(seen.string() + ".args"),
              "__assimp-check\n" + model.string() + "\n" + dir.string() + "\n");
    EXPECT_EQ(gb::read_file(seen.string() + ".bytes"), kQuad);
    // From memory: no folder, so no companions are looked up.
    gb::parse_assimp(bytes_of(kQuad), "memory.obj");
    EXPECT_EQ(gb::read_file(seen.string() + ".args"), "__assimp-check\nmemory.obj\n");
  }
  {
    const GuardProgram guard(write_script(dir, "crash.sh", "kill -SEGV $$"));
    const std::string error = parse_error(kQuad, "quad.obj");
    EXPECT_EQ(error, "quad.obj: Assimp cannot read it: the import was stopped by signal 11 (" +
                         std::string(strsignal(SIGSEGV)) + ") (a damaged or hostile file)");
  }
  {
    const GuardProgram guard(write_script(dir, "refuse.sh", "printf 'no thanks'; exit 3"));
    EXPECT_EQ(parse_error(kQuad, "quad.obj"), "quad.obj: Assimp cannot read it: no thanks");
  }
  {
    const GuardProgram guard(write_script(dir, "odd.sh", "exit 9"));
    EXPECT_NE(parse_error(kQuad, "quad.obj").find("stopped by exit code 9"), std::string::npos);
  }
  {
    // No guard: the import runs in this process alone.
    const GuardProgram guard("");
    EXPECT_EQ(parse_error(kQuad, "quad.obj"), "");
    EXPECT_NE(parse_error(noise(7), "noise.fbx"), "");
  }
}

// Other threads of the caller hold locks a bare fork()ed child would inherit held (stdio's
// lock of stderr, the heap's arenas under constant malloc/free, a mutex of our own) while
// two threads run guarded imports. Every import must come back with its right answer.
TEST(AssimpGuard, ThreadedCallerRunsManyGuardedImports) {
  ASSERT_FALSE(cli_path().empty()) << "GOLDBRIDGE_CLI is not set (run through ctest)";
  const GuardProgram guard(cli_path().string());
  std::atomic<bool> stop{false};
  std::mutex ours;
  std::vector<std::thread> busy;
  for (int i = 0; i < 2; ++i)
    busy.emplace_back([&] {
      std::vector<std::string> churn;
      while (!stop) {
        churn.emplace_back(size_t(1000 + churn.size() * 37 % 5000), 'x');
        if (churn.size() > 200) churn.clear();
        if (churn.size() % 50 == 0) std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    });
  busy.emplace_back([&] {
    while (!stop) {
      const std::lock_guard hold(ours);
      flockfile(stderr);
      std::this_thread::sleep_for(std::chrono::milliseconds(3));
      funlockfile(stderr);
    }
  });
  constexpr int kImports = 16;
  std::vector<std::string> outcomes(2 * kImports);
  auto importer = [&](int first) {
    for (int i = first; i < first + kImports; ++i)
      outcomes[size_t(i)] =
          i % 2 ? parse_error(noise(unsigned(i)), "noise.fbx") : parse_error(kQuad, "quad.obj");
  };
  std::thread other(importer, kImports);
  importer(0);
  other.join();
  stop = true;
  for (std::thread& thread : busy) thread.join();
  for (size_t i = 0; i < outcomes.size(); ++i) {
    SCOPED_TRACE(i);
    if (i % 2 == 0) {
      EXPECT_EQ(outcomes[i], "");
    } else {
      EXPECT_EQ(outcomes[i].rfind("noise.fbx: Assimp cannot read it: ", 0), 0u) << outcomes[i];
      EXPECT_EQ(outcomes[i].find("stopped by"), std::string::npos) << outcomes[i];
    }
  }
}

std::map<std::string, std::string> tree_bytes(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).string()] = gb::read_file(entry.path());
  return files;
}

// OBJ (with .mtl and textures) and FBX from the corpus and the Blender fixtures, each import
// guarded, two at a time: the same files, byte for byte, as one at a time.
TEST(AssimpGuard, BatchWithTwoJobsWritesWhatOneJobWrites) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = scratch_dir("assimp_guard_batch");
  const fs::path in = dir / "in";
  fs::create_directories(in);
  for (const char* fbx : {"huesitos.fbx", "box.fbx", "blender_279_sausage_7400_binary.fbx",
                          "maya_transformed_skin_7700_ascii.fbx"})
    fs::copy_file(corpus / "fbx" / fbx, in / fbx);
  for (const char* obj : {"cube_usemtl", "box", "testmixed"})
    fs::copy(corpus / "obj" / obj, in / obj, fs::copy_options::recursive);
  fs::create_directories(in / "blender");
  for (const char* fixture :
       {"character.fbx", "prop.obj", "prop.mtl", "prop_wood.png", "character_skin.png"})
    fs::copy_file(source_dir() / "fixtures/blender" / fixture, in / "blender" / fixture);
  std::map<std::string, std::string> outputs[2];
  for (int jobs : {1, 2}) {
    const fs::path out = dir / ("out_j" + std::to_string(jobs));
    const RunResult run = run_cli("batch " + quoted(in.string()) + " " + quoted(out.string()) +
                                  " --to mdl -q -j " + std::to_string(jobs));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    outputs[jobs - 1] = tree_bytes(out);
  }
  size_t models = 0;
  for (const auto& [name, bytes] : outputs[0]) models += name.ends_with(".mdl") ? 1 : 0;
  EXPECT_GE(models, 9u); // one model per input at least
  ASSERT_EQ(outputs[0].size(), outputs[1].size());
  for (const auto& [name, bytes] : outputs[0]) {
    ASSERT_TRUE(outputs[1].count(name)) << name;
    EXPECT_TRUE(outputs[1].at(name) == bytes) << name << " differs between -j 1 and -j 2";
  }
}

} // namespace
