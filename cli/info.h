// `goldbridge info`: what a file holds, as text or JSON.
#pragma once

#include "core/scene.h"

#include <string>

#include <nlohmann/json.hpp>

namespace gb::cli {

// The facts `info` reports, as a JSON document (the text form is printed from it).
nlohmann::ordered_json describe_scene(const Scene& scene, const std::string& file);
std::string format_description(const nlohmann::ordered_json& description);

} // namespace gb::cli
