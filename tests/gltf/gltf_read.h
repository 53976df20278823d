// Reading exported files back with tinygltf, and the pieces of them tests compare.
#pragma once

#include "tests/gltf/tiny_gltf_include.h"

#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gb::test {

// Loads .glb or .gltf; records a test failure (and returns false) with tinygltf's messages.
bool load_gltf(const std::filesystem::path& file, tinygltf::Model& model);

// Accessor elements as floats (FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT components, no
// normalisation), components per element given by the accessor type.
std::vector<float> accessor_floats(const tinygltf::Model& model, int accessor);
// Index accessor values.
std::vector<uint32_t> accessor_indices(const tinygltf::Model& model, int accessor);

// Model-space matrix of every node (parents found through children lists).
std::vector<glm::mat4> node_world_matrices(const tinygltf::Model& model);
// One skin's inverse bind matrices.
std::vector<glm::mat4> inverse_binds(const tinygltf::Model& model, const tinygltf::Skin& skin);

// Every vertex of every skinned mesh node, skinned with the nodes' current (rest) transforms:
// world(joint) * IBM(joint) * position, per node name.
std::vector<glm::vec3> skinned_positions(const tinygltf::Model& model, const tinygltf::Node& node);

} // namespace gb::test
