#include "cli/version.h"

#include <CLI/Version.hpp>
#include <OpenImageIO/oiioversion.h>
#include <assimp/version.h>
#include <glm/detail/setup.hpp>
#include <libimagequant.h>
#include <meshoptimizer.h>
#include <nlohmann/json_fwd.hpp>
#include <png.h>
#include <zlib.h>

namespace gb::cli {
namespace {

std::string dotted(unsigned major, unsigned minor, unsigned patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

} // namespace

// Header versions, as compiled in; Assimp has no version macro, so its library is asked. The
// versions of OpenImageIO and tinygltf come from their headers and package (CMakeLists.txt).
std::string version_text() {
  const std::pair<const char*, std::string> libraries[] = {
      {"Assimp", dotted(aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())},
      {"OpenImageIO", OIIO_VERSION_STRING},
      {"tinygltf", GOLDBRIDGE_TINYGLTF_VERSION},
      {"libpng", PNG_LIBPNG_VER_STRING},
      {"zlib", ZLIB_VERSION},
      {"libimagequant", LIQ_VERSION_STRING},
      {"GLM", dotted(GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH) + "." +
                  std::to_string(GLM_VERSION_REVISION)},
      {"nlohmann-json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                               NLOHMANN_JSON_VERSION_PATCH)},
      {"CLI11", CLI11_VERSION},
      {"meshoptimizer", dotted(MESHOPTIMIZER_VERSION / 1000, MESHOPTIMIZER_VERSION / 10 % 100,
                               MESHOPTIMIZER_VERSION % 10)},
  };
  std::string text = "goldbridge " GOLDBRIDGE_VERSION "\n";
  for (const auto& [name, version] : libraries)
    text += "  " + std::string(name) + " " + version + "\n";
  return text;
}

} // namespace gb::cli
