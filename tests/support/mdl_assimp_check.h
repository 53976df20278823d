// A compiled .mdl read by Assimp's HL1 importer (Debian's libassimp), held against what the
// project's own reader found in it: a second, independent reader of every model we write.
#pragma once

#include "formats/mdl/compiled_model.h"

#include <filesystem>

namespace gb::test {

// GoogleTest expectations: one animation per sequence blend named after its sequence at its
// fps, the same bone names, the embedded texture sizes and the triangle count.
void check_with_assimp(const std::filesystem::path& file, const compiled::Model& read);

} // namespace gb::test
