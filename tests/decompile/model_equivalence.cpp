#include "tests/decompile/model_equivalence.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace gb::test {

const char* const kCorpusModels[25] = {
    "mdl/assimp-hl1/blend_additive.mdl",
    "mdl/assimp-hl1/chrome_sphere.mdl",
    "mdl/assimp-hl1/duplicate_bodyparts.mdl",
    "mdl/assimp-hl1/duplicate_sequence_groups/duplicate_sequence_groups.mdl",
    "mdl/assimp-hl1/duplicate_sequences.mdl",
    "mdl/assimp-hl1/man.mdl",
    "mdl/assimp-hl1/sequence_transitions.mdl",
    "mdl/ns/b_sentry.mdl",
    "mdl/ns/bilebomb.mdl",
    "mdl/ns/co_niveus/plant_pod2.mdl",
    "mdl/ns/hive.mdl",
    "mdl/ns/ns_tanith/1wall3.mdl",
    "mdl/ns/null.mdl",
    "mdl/ns/player/soldier/soldier.mdl",
    "mdl/ns/v_hmg.mdl",
    "mdl/ns/w_catalyst.mdl",
    "mdl/ns/w_kn.mdl",
    "reference-mdl/cube.mdl",
    "reference-mdl/headcrab.mdl",
    "reference-mdl/osprey.mdl",
    "reference-mdl/player_gordon.mdl",
    "reference-mdl/scientist_cower_ld.mdl",
    "reference-mdl/strooper.mdl",
    "reference-mdl/v_shotgun_guard_ld.mdl",
    "reference-mdl/w_pcv.mdl",
};

void expect_same_skeleton(const compiled::Model& a, const compiled::Model& b) {
  ASSERT_EQ(a.bones.size(), b.bones.size());
  for (size_t i = 0; i < a.bones.size(); ++i) {
    EXPECT_EQ(a.bones[i].name, b.bones[i].name) << i;
    EXPECT_EQ(a.bones[i].parent, b.bones[i].parent) << a.bones[i].name;
  }
}

void expect_same_sequences(const compiled::Model& a, const compiled::Model& b) {
  ASSERT_EQ(a.sequences.size(), b.sequences.size());
  for (size_t i = 0; i < a.sequences.size(); ++i) {
    const auto& x = a.sequences[i];
    const auto& y = b.sequences[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.frame_count, y.frame_count);
    EXPECT_EQ(x.fps, y.fps);
    EXPECT_EQ(x.flags, y.flags);
    EXPECT_EQ(x.activity, y.activity);
    EXPECT_EQ(x.activity_weight, y.activity_weight);
    EXPECT_EQ(x.motion_type, y.motion_type);
    EXPECT_EQ(x.blends.size(), y.blends.size());
    EXPECT_EQ(x.entry_node, y.entry_node);
    EXPECT_EQ(x.exit_node, y.exit_node);
    EXPECT_EQ(x.node_flags, y.node_flags);
    EXPECT_LT(glm::distance(x.linear_movement, y.linear_movement), 0.05f);
    ASSERT_EQ(x.events.size(), y.events.size());
    for (size_t e = 0; e < x.events.size(); ++e) {
      EXPECT_EQ(x.events[e].frame, y.events[e].frame);
      EXPECT_EQ(x.events[e].event, y.events[e].event);
      EXPECT_EQ(x.events[e].options, y.events[e].options);
    }
  }
}

void expect_same_textures(const compiled::Model& a, const compiled::Model& b) {
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t i = 0; i < a.textures.size(); ++i) {
    SCOPED_TRACE(a.textures[i].name);
    EXPECT_EQ(a.textures[i].name, b.textures[i].name);
    EXPECT_EQ(a.textures[i].flags, b.textures[i].flags);
    EXPECT_EQ(a.textures[i].width, b.textures[i].width);
    EXPECT_EQ(a.textures[i].height, b.textures[i].height);
    EXPECT_TRUE(a.textures[i].pixels == b.textures[i].pixels) << "pixels differ";
    EXPECT_TRUE(a.textures[i].palette == b.textures[i].palette) << "palette differs";
  }
  EXPECT_EQ(a.skin_families, b.skin_families);
}

void expect_same_texture_colours(const compiled::Model& a, const compiled::Model& b) {
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t i = 0; i < a.textures.size(); ++i) {
    const compiled::Texture& x = a.textures[i];
    const compiled::Texture& y = b.textures[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.flags, y.flags);
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    ASSERT_EQ(x.pixels.size(), y.pixels.size());
    size_t differ = 0;
    for (size_t p = 0; p < x.pixels.size(); ++p)
      for (int c = 0; c < 3; ++c)
        differ += x.palette[size_t(x.pixels[p]) * 3 + size_t(c)] !=
                          y.palette[size_t(y.pixels[p]) * 3 + size_t(c)]
                      ? 1
                      : 0;
    EXPECT_EQ(differ, 0u) << "texel colours differ";
  }
  EXPECT_EQ(a.skin_families, b.skin_families);
}

void expect_same_links(const compiled::Model& a, const compiled::Model& b) {
  ASSERT_EQ(a.attachments.size(), b.attachments.size());
  for (size_t i = 0; i < a.attachments.size(); ++i) {
    EXPECT_EQ(a.attachments[i].name, b.attachments[i].name);
    EXPECT_EQ(a.attachments[i].bone, b.attachments[i].bone);
    EXPECT_LT(glm::distance(a.attachments[i].origin, b.attachments[i].origin), 0.01f);
  }
  ASSERT_EQ(a.controllers.size(), b.controllers.size());
  for (size_t i = 0; i < a.controllers.size(); ++i) {
    EXPECT_EQ(a.controllers[i].bone, b.controllers[i].bone);
    EXPECT_EQ(a.controllers[i].type, b.controllers[i].type);
    EXPECT_EQ(a.controllers[i].index, b.controllers[i].index);
    EXPECT_NEAR(a.controllers[i].start, b.controllers[i].start, 1e-4f);
    EXPECT_NEAR(a.controllers[i].end, b.controllers[i].end, 1e-4f);
  }
  ASSERT_EQ(a.hitboxes.size(), b.hitboxes.size());
  for (size_t i = 0; i < a.hitboxes.size(); ++i) {
    EXPECT_EQ(a.hitboxes[i].bone, b.hitboxes[i].bone);
    EXPECT_EQ(a.hitboxes[i].group, b.hitboxes[i].group);
    EXPECT_LT(glm::distance(a.hitboxes[i].min, b.hitboxes[i].min), 0.01f);
    EXPECT_LT(glm::distance(a.hitboxes[i].max, b.hitboxes[i].max), 0.01f);
  }
}

} // namespace gb::test
