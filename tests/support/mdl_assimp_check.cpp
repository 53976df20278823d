#include "tests/support/mdl_assimp_check.h"

#include <algorithm>
#include <assimp/cimport.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace gb::test {
namespace {

// Bone names below Assimp's "<MDL_bones>" node (its HL1 importer lists them there).
void collect_assimp_bones(const aiNode* node, std::vector<std::string>& out) {
  for (unsigned i = 0; i < node->mNumChildren; ++i) {
    out.emplace_back(node->mChildren[i]->mName.C_Str());
    collect_assimp_bones(node->mChildren[i], out);
  }
}

} // namespace

void check_with_assimp(const std::filesystem::path& file, const compiled::Model& read) {
  const aiScene* ai = aiImportFile(file.string().c_str(), 0);
  ASSERT_NE(ai, nullptr) << aiGetErrorString();
  // Sequences: one animation per blend, named after its sequence, at its fps.
  std::vector<const compiled::Sequence*> per_blend;
  for (const compiled::Sequence& seq : read.sequences)
    for (size_t b = 0; b < seq.blends.size(); ++b) per_blend.push_back(&seq);
  ASSERT_EQ(ai->mNumAnimations, per_blend.size());
  for (unsigned i = 0; i < ai->mNumAnimations; ++i) {
    EXPECT_EQ(ai->mAnimations[i]->mNumChannels, read.bones.size());
    // Assimp makes duplicate names unique with a suffix ("idle_4"), so compare the start.
    EXPECT_EQ(std::string(ai->mAnimations[i]->mName.C_Str()).rfind(per_blend[i]->name, 0), 0u)
        << ai->mAnimations[i]->mName.C_Str() << " vs " << per_blend[i]->name;
    EXPECT_DOUBLE_EQ(ai->mAnimations[i]->mTicksPerSecond, double(per_blend[i]->fps));
  }
  // Bones: names (parents are checked through the project's reader above).
  const aiNode* bones = ai->mRootNode->FindNode("<MDL_bones>");
  if (!read.bones.empty()) {
    ASSERT_NE(bones, nullptr);
    std::vector<std::string> seen;
    collect_assimp_bones(bones, seen);
    std::vector<std::string> expected;
    for (const compiled::Bone& bone : read.bones) expected.push_back(bone.name);
    std::sort(seen.begin(), seen.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(seen, expected);
  }
  // Textures: embedded, with their sizes; triangles: every face of every submodel.
  ASSERT_EQ(ai->mNumTextures, read.textures.size());
  for (unsigned i = 0; i < ai->mNumTextures; ++i) {
    EXPECT_EQ(int(ai->mTextures[i]->mWidth), read.textures[i].width) << read.textures[i].name;
    EXPECT_EQ(int(ai->mTextures[i]->mHeight), read.textures[i].height) << read.textures[i].name;
  }
  size_t faces = 0, triangles = 0;
  for (unsigned i = 0; i < ai->mNumMeshes; ++i) faces += ai->mMeshes[i]->mNumFaces;
  for (const compiled::BodyPart& part : read.body_parts)
    for (const compiled::SubModel& sub : part.models)
      for (const compiled::Mesh& mesh : sub.meshes) triangles += size_t(mesh.triangle_count);
  EXPECT_EQ(faces, triangles);
  aiReleaseImport(ai);
}

} // namespace gb::test
