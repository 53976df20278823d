// `goldbridge info`: what a file holds, as text or JSON.
#pragma once

#include "core/scene.h"

#include <string>

#include <nlohmann/json.hpp>

namespace gb::cli {

// The facts `info` reports, as a JSON document (the text form is printed from it).
nlohmann::ordered_json describe_scene(const Scene& scene, const std::string& file);
// Loads `file` and describes it. An SMD's triangles are counted, not kept: info of a file with
// millions of them needs little more memory than the file itself. With a `target` ("goldsrc",
// "xash") the description gets its "preflight" (info_preflight.h), and the SMD is kept whole.
nlohmann::ordered_json describe_file(const std::string& file, const std::string& target = {});
std::string format_description(const nlohmann::ordered_json& description);

} // namespace gb::cli
