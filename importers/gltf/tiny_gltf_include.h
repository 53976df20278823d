// tiny_gltf.h with its warnings silenced (not our code); the implementation is Debian's
// libtinygltf shared library, so no TINYGLTF_IMPLEMENTATION here.
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop
