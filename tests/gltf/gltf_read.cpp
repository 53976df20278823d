#include "tests/gltf/gltf_read.h"

#include <cstring>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace gb::test {

bool load_gltf(const std::filesystem::path& file, tinygltf::Model& model) {
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  const bool binary = file.extension() == ".glb";
  bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file.string())
                   : loader.LoadASCIIFromFile(&model, &error, &warning, file.string());
  EXPECT_TRUE(ok) << file << ": " << error;
  EXPECT_TRUE(error.empty()) << file << ": " << error;
  return ok;
}

std::vector<float> accessor_floats(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors.at(size_t(index));
  const tinygltf::BufferView& view = model.bufferViews.at(size_t(accessor.bufferView));
  const tinygltf::Buffer& buffer = model.buffers.at(size_t(view.buffer));
  const int components = tinygltf::GetNumComponentsInType(uint32_t(accessor.type));
  const int size = tinygltf::GetComponentSizeInBytes(uint32_t(accessor.componentType));
  const size_t stride = view.byteStride ? view.byteStride : size_t(components * size);
  const uint8_t* base = buffer.data.data() + view.byteOffset + accessor.byteOffset;
  std::vector<float> values;
  for (size_t i = 0; i < accessor.count; ++i) {
    for (int c = 0; c < components; ++c) {
      const uint8_t* p = base + i * stride + size_t(c * size);
      if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        float f;
        std::memcpy(&f, p, 4);
        values.push_back(f);
      } else if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        uint16_t u;
        std::memcpy(&u, p, 2);
        values.push_back(float(u));
      } else {
        values.push_back(float(*p));
      }
    }
  }
  return values;
}

std::vector<uint32_t> accessor_indices(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors.at(size_t(index));
  const tinygltf::BufferView& view = model.bufferViews.at(size_t(accessor.bufferView));
  const uint8_t* base =
      model.buffers.at(size_t(view.buffer)).data.data() + view.byteOffset + accessor.byteOffset;
  std::vector<uint32_t> values;
  for (size_t i = 0; i < accessor.count; ++i) {
    if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      uint32_t u;
      std::memcpy(&u, base + i * 4, 4);
      values.push_back(u);
    } else {
      uint16_t u;
      std::memcpy(&u, base + i * 2, 2);
      values.push_back(u);
    }
  }
  return values;
}

namespace {

glm::mat4 local_matrix(const tinygltf::Node& node) {
  glm::mat4 m(1.0f);
  if (node.translation.size() == 3)
    m[3] = glm::vec4(float(node.translation[0]), float(node.translation[1]),
                     float(node.translation[2]), 1.0f);
  if (node.rotation.size() == 4) {
    glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                float(node.rotation[2]));
    glm::mat4 r = glm::mat4_cast(q);
    r[3] = m[3];
    m = r;
  }
  return m;
}

void visit(const tinygltf::Model& model, int node, const glm::mat4& parent,
           std::vector<glm::mat4>& world) {
  world[size_t(node)] = parent * local_matrix(model.nodes[size_t(node)]);
  for (int child : model.nodes[size_t(node)].children)
    visit(model, child, world[size_t(node)], world);
}

} // namespace

std::vector<glm::mat4> node_world_matrices(const tinygltf::Model& model) {
  std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const tinygltf::Node& node : model.nodes)
    for (int child : node.children) is_child[size_t(child)] = true;
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if (!is_child[i]) visit(model, int(i), glm::mat4(1.0f), world);
  return world;
}

std::vector<glm::mat4> inverse_binds(const tinygltf::Model& model, const tinygltf::Skin& skin) {
  std::vector<float> values = accessor_floats(model, skin.inverseBindMatrices);
  std::vector<glm::mat4> result(values.size() / 16);
  for (size_t i = 0; i < result.size(); ++i) std::memcpy(&result[i][0][0], &values[i * 16], 64);
  return result;
}

std::vector<glm::vec3> skinned_positions(const tinygltf::Model& model, const tinygltf::Node& node) {
  std::vector<glm::vec3> result;
  const tinygltf::Skin& skin = model.skins.at(size_t(node.skin));
  std::vector<glm::mat4> world = node_world_matrices(model);
  std::vector<glm::mat4> ibm = inverse_binds(model, skin);
  for (const tinygltf::Primitive& p : model.meshes.at(size_t(node.mesh)).primitives) {
    std::vector<float> positions = accessor_floats(model, p.attributes.at("POSITION"));
    std::vector<float> joints = accessor_floats(model, p.attributes.at("JOINTS_0"));
    for (size_t v = 0; v < positions.size() / 3; ++v) {
      const size_t j = size_t(joints[v * 4]);
      const glm::mat4 m = world[size_t(skin.joints[j])] * ibm[j];
      result.push_back(glm::vec3(
          m * glm::vec4(positions[v * 3], positions[v * 3 + 1], positions[v * 3 + 2], 1.0f)));
    }
  }
  return result;
}

} // namespace gb::test
