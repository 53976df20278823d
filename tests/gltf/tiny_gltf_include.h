// tiny_gltf.h through one door, with its warnings silenced (it is not our code). The
// implementation comes from Debian's libtinygltf shared library, so no TINYGLTF_IMPLEMENTATION.
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop
