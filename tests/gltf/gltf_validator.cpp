#include "tests/gltf/gltf_validator.h"

#include "tests/support/test_support.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace gb::test {

ValidatorRun run_gltf_validator(const std::vector<std::filesystem::path>& files) {
  ValidatorRun run;
  const std::filesystem::path scripts = source_dir() / "scripts";
  if (std::system("node --version > /dev/null 2>&1") != 0) {
    run.why_not = "node is not installed";
    return run;
  }
  if (!std::filesystem::exists(scripts / "node_modules" / "gltf-validator")) {
    run.why_not = "gltf-validator is not installed: run `npm ci` in " + scripts.string();
    return run;
  }
  run.available = true;
  const std::filesystem::path log = scratch_dir("gltf_validator") / "report.txt";
  std::string command = "node '" + (scripts / "validate-gltf.mjs").string() + "'";
  for (const auto& file : files) command += " '" + file.string() + "'";
  command += " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.output = text.str();
  return run;
}

} // namespace gb::test
