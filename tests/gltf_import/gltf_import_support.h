// Helpers of the glTF import tests: counting what a scene holds, reading a file's own data
// with tinygltf (independently of the reader under test), and posing scene vertices.
#pragma once

#include "core/scene.h"
#include "importers/gltf/tiny_gltf_include.h"

#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace gb::test {

size_t triangle_count(const Scene& scene);

// Loads with tinygltf; a test failure when it cannot.
tinygltf::Model load_with_tinygltf(const std::filesystem::path& file);
// Float accessor (tightly packed or strided FLOAT data only) as floats.
std::vector<float> float_accessor(const tinygltf::Model& model, int accessor);
// UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT accessor as integers.
std::vector<uint32_t> uint_accessor(const tinygltf::Model& model, int accessor);
// World matrix of every node at rest (TRS or matrix, scale included).
std::vector<glm::mat4> gltf_world_matrices(const tinygltf::Model& model);
// Same with every animated property of animation `a` at its first key.
std::vector<glm::mat4> gltf_world_matrices_at_first_key(const tinygltf::Model& model, int a);

// Position of a scene vertex posed by the animation frame through its weights:
// sum w * W_frame(bone) * W_bind(bone)^-1 * v.
glm::vec3 pose_vertex(const Scene& scene, const Mesh& mesh, const Vertex& v,
                      const Animation& animation, int frame);

// Writes `text` to `file` and returns the path.
std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text);

} // namespace gb::test
