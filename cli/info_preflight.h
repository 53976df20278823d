// `goldbridge info --target T FILE`: the pre-flight of a model for an engine. Each limit of the
// target (core/engine_limits.h) the model would exceed, and what goldbridge would do about it:
// for glTF/FBX/OBJ and a lone SMD, which convert fits (simplify, merge bones, split into body
// parts, resize textures) or refuses; for a QC or an .mdl, which compile only checks (refuse).
#pragma once

#include "core/engine_limits.h"
#include "core/scene.h"

#include <nlohmann/json.hpp>
#include <string>

namespace gb::cli {

// {"target", "engine", "exceeded": [{"what", "count", "limit", "action"}...]}. `fitted` says
// whether convert prepares the scene (modern input) or it is compiled as it is (QC, MDL).
nlohmann::ordered_json describe_preflight(const Scene& scene, const EngineLimits& limits,
                                          bool fitted);
std::string format_preflight(const nlohmann::ordered_json& preflight);

} // namespace gb::cli
