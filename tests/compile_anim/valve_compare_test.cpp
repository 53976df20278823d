// Compiles the assimp HL1 test sources (hl-sources/assimp_*) and compares what the bone-table,
// sequence and link steps produce with the Valve-compiled models of mdl/assimp-hl1: bones,
// quantisation scales, every animation stream item for item, sequence descriptors and boxes,
// transitions, groups, controllers, attachments, hitboxes.
#include "core/file_source.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/anim_decode.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/qc/qc_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace gb {
namespace {

namespace fs = std::filesystem;

// How closely a compile must agree. The assimp sources give Valve's exact bytes; the Unified SDK
// sources (larger, with scaled and rotated inputs) differ by float rounding: an animation value
// one step off here and there, and sequence boxes, which pose geometry Valve keeps in floats
// we round, up to 0.02 units.
struct Strictness {
  bool exact_streams = true;
  float box = 0.015f;
};

// What a tolerant comparison let through, reported per model.
struct Leeway {
  int streams = 0, identical_streams = 0, largest_step = 0;
  float largest_box = 0.0f;
};

void expect_near3(const glm::vec3& got, const glm::vec3& want, float tolerance,
                  const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << what << " [" << i << "]";
}

void compare_bones(const compiled::Model& got, const compiled::Model& want) {
  ASSERT_EQ(got.bones.size(), want.bones.size());
  for (size_t b = 0; b < want.bones.size(); ++b) {
    const compiled::Bone &g = got.bones[b], &w = want.bones[b];
    EXPECT_EQ(g.name, w.name);
    EXPECT_EQ(g.parent, w.parent) << w.name;
    EXPECT_EQ(g.controller, w.controller) << w.name;
    for (size_t c = 0; c < 6; ++c) {
      EXPECT_NEAR(g.value[c], w.value[c], 1e-4f) << w.name << " value " << c;
      EXPECT_NEAR(g.scale[c], w.scale[c], std::abs(w.scale[c]) * 1e-5f) << w.name << " scale " << c;
    }
  }
}

std::vector<int16_t> decoded(const std::vector<uint16_t>& items, int frames) {
  if (items.empty()) return std::vector<int16_t>(size_t(frames), 0);
  return mdl::decode_channel(items, frames).values;
}

// Streams compared by their decoded values: at most one step apart.
void compare_streams_loosely(const compiled::Sequence& got, const compiled::Sequence& want,
                             Leeway& leeway) {
  for (size_t b = 0; b < want.blends.size() && b < got.blends.size(); ++b)
    for (size_t bone = 0; bone < want.blends[b].size() && bone < got.blends[b].size(); ++bone)
      for (size_t c = 0; c < 6; ++c) {
        const auto &mine = got.blends[b][bone].channels[c],
                   &theirs = want.blends[b][bone].channels[c];
        ++leeway.streams;
        if (mine == theirs) {
          ++leeway.identical_streams;
          continue;
        }
        const auto x = decoded(mine, want.frame_count), y = decoded(theirs, want.frame_count);
        ASSERT_EQ(x.size(), y.size()) << want.name;
        for (size_t f = 0; f < x.size(); ++f)
          leeway.largest_step = std::max(leeway.largest_step, std::abs(int(x[f]) - int(y[f])));
      }
}

int compare_streams(const compiled::Sequence& got, const compiled::Sequence& want) {
  int mismatches = 0;
  for (size_t b = 0; b < want.blends.size() && b < got.blends.size(); ++b)
    for (size_t bone = 0; bone < want.blends[b].size() && bone < got.blends[b].size(); ++bone)
      for (size_t c = 0; c < 6; ++c)
        if (got.blends[b][bone].channels[c] != want.blends[b][bone].channels[c]) {
          ++mismatches;
          std::string items;
          for (const auto* stream :
               {&got.blends[b][bone].channels[c], &want.blends[b][bone].channels[c]}) {
            items += "\n ";
            for (uint16_t item : *stream) items += " " + std::to_string(int16_t(item));
          }
          ADD_FAILURE() << want.name << " blend " << b << " bone " << bone << " channel " << c
                        << " (ours, Valve's):" << items;
        }
  return mismatches;
}

// Valve's `blend` option always sets axis 0, so a second `blend` overwrites the first; the QC
// reader keeps both (axis 0 and 1). Then our axis 1 is what Valve left in axis 0.
void compare_blend_axes(const compiled::Sequence& g, const compiled::Sequence& w) {
  if (g.blend_type[1] != 0) {
    EXPECT_EQ(g.blend_type[1], w.blend_type[0]) << w.name;
    EXPECT_EQ(g.blend_start[1], w.blend_start[0]) << w.name;
    EXPECT_EQ(g.blend_end[1], w.blend_end[0]) << w.name;
    return;
  }
  EXPECT_EQ(g.blend_type, w.blend_type) << w.name;
  EXPECT_EQ(g.blend_start, w.blend_start) << w.name;
  EXPECT_EQ(g.blend_end, w.blend_end) << w.name;
}

void compare_sequences(const compiled::Model& got, const compiled::Model& want,
                       const Strictness& strictness, Leeway& leeway) {
  ASSERT_EQ(got.sequences.size(), want.sequences.size());
  for (size_t s = 0; s < want.sequences.size(); ++s) {
    const compiled::Sequence &g = got.sequences[s], &w = want.sequences[s];
    EXPECT_EQ(g.name, w.name);
    EXPECT_EQ(g.fps, w.fps) << w.name;
    EXPECT_EQ(g.flags, w.flags) << w.name;
    EXPECT_EQ(g.activity, w.activity) << w.name;
    EXPECT_EQ(g.activity_weight, w.activity_weight) << w.name;
    EXPECT_EQ(g.frame_count, w.frame_count) << w.name;
    EXPECT_EQ(g.motion_type, w.motion_type) << w.name;
    expect_near3(g.linear_movement, w.linear_movement, 1e-3f, w.name + " linear movement");
    // The box poses compile_geometry's bone-local vertices, which Valve truncates to 0.01
    // units; allow that step here (the posing itself is exact).
    expect_near3(g.bbmin, w.bbmin, strictness.box, w.name + " bbmin");
    expect_near3(g.bbmax, w.bbmax, strictness.box, w.name + " bbmax");
    for (int i = 0; i < 3; ++i)
      leeway.largest_box = std::max({leeway.largest_box, std::abs(g.bbmin[i] - w.bbmin[i]),
                                     std::abs(g.bbmax[i] - w.bbmax[i])});
    compare_blend_axes(g, w);
    EXPECT_EQ(g.group, w.group) << w.name;
    EXPECT_EQ(g.entry_node, w.entry_node) << w.name;
    EXPECT_EQ(g.exit_node, w.exit_node) << w.name;
    EXPECT_EQ(g.node_flags, w.node_flags) << w.name;
    ASSERT_EQ(g.events.size(), w.events.size()) << w.name;
    for (size_t e = 0; e < w.events.size(); ++e) {
      EXPECT_EQ(g.events[e].frame, w.events[e].frame) << w.name;
      EXPECT_EQ(g.events[e].event, w.events[e].event) << w.name;
    }
    ASSERT_EQ(g.blends.size(), w.blends.size()) << w.name;
    if (strictness.exact_streams)
      EXPECT_EQ(compare_streams(g, w), 0) << w.name;
    else
      compare_streams_loosely(g, w, leeway);
  }
}

void compare_links(const compiled::Model& got, const compiled::Model& want) {
  ASSERT_EQ(got.controllers.size(), want.controllers.size());
  for (size_t i = 0; i < want.controllers.size(); ++i) {
    EXPECT_EQ(got.controllers[i].bone, want.controllers[i].bone);
    EXPECT_EQ(got.controllers[i].type, want.controllers[i].type);
    EXPECT_EQ(got.controllers[i].start, want.controllers[i].start);
    EXPECT_EQ(got.controllers[i].end, want.controllers[i].end);
    EXPECT_EQ(got.controllers[i].index, want.controllers[i].index);
  }
  ASSERT_EQ(got.attachments.size(), want.attachments.size());
  for (size_t i = 0; i < want.attachments.size(); ++i) {
    EXPECT_EQ(got.attachments[i].bone, want.attachments[i].bone);
    expect_near3(got.attachments[i].origin, want.attachments[i].origin, 1e-6f, "attachment");
  }
  ASSERT_EQ(got.hitboxes.size(), want.hitboxes.size());
  for (size_t i = 0; i < want.hitboxes.size(); ++i) {
    EXPECT_EQ(got.hitboxes[i].bone, want.hitboxes[i].bone) << "hitbox " << i;
    EXPECT_EQ(got.hitboxes[i].group, want.hitboxes[i].group) << "hitbox " << i;
    // Automatic boxes grow by compile_geometry's vertices (Valve truncates them to 0.01).
    expect_near3(got.hitboxes[i].min, want.hitboxes[i].min, 0.015f, "hitbox min");
    expect_near3(got.hitboxes[i].max, want.hitboxes[i].max, 0.015f, "hitbox max");
  }
}

void compare_groups(const compiled::Model& got, const compiled::Model& want) {
  ASSERT_EQ(got.sequence_groups.size(), want.sequence_groups.size());
  for (size_t i = 0; i < want.sequence_groups.size(); ++i) {
    EXPECT_EQ(got.sequence_groups[i].label, want.sequence_groups[i].label) << i;
    EXPECT_EQ(got.sequence_groups[i].name, want.sequence_groups[i].name) << i;
  }
  EXPECT_EQ(got.transition_nodes, want.transition_nodes);
  EXPECT_EQ(got.transitions, want.transitions);
}

void compare_compiles(const fs::path& qc, const fs::path& mdl, const std::string& name,
                      const Strictness& strictness = {}) {
  Scene scene = read_qc(qc);
  // Valve copies an over-long $modelname unchecked into the header; we refuse it. The group
  // names only use the base name, so the folder can go.
  if (scene.game.model_name.size() > 63) scene.game.model_name = name + ".mdl";
  CompileOptions options;
  options.source_name = qc.string();
  const compiled::Model got = compile_model(scene, options);
  DiskFileSource disk;
  const compiled::Model want = read_mdl(mdl, disk);
  compare_bones(got, want);
  Leeway leeway;
  compare_sequences(got, want, strictness, leeway);
  compare_links(got, want);
  compare_groups(got, want);
  if (strictness.exact_streams) return;
  EXPECT_LE(leeway.largest_step, 1) << "last-bit float differences only";
  std::printf("%s vs Valve: %d of %d animation streams identical, the others at most %d step "
              "apart; sequence boxes at most %.4f units apart\n",
              name.c_str(), leeway.identical_streams, leeway.streams, leeway.largest_step,
              double(leeway.largest_box));
}

void compare_with_valve(const fs::path& corpus, const std::string& name) {
  SCOPED_TRACE(name);
  const fs::path qc = corpus / "hl-sources" / ("assimp_" + name) / "models" / name / (name + ".qc");
  fs::path mdl = corpus / "mdl" / "assimp-hl1" / (name + ".mdl");
  if (!fs::exists(mdl)) mdl = corpus / "mdl" / "assimp-hl1" / name / (name + ".mdl");
  compare_compiles(qc, mdl, name);
}

fs::path find_qc(const fs::path& folder, const std::string& stem) {
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.path().stem() == stem && entry.path().extension() == ".qc") return entry.path();
  return {};
}

class ValveCompare : public ::testing::TestWithParam<std::string> {};

TEST_P(ValveCompare, MatchesValveCompiledModel) {
  GB_REQUIRE_CORPUS(corpus);
  compare_with_valve(corpus, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Assimp, ValveCompare,
                         ::testing::Values("man", "chrome_sphere", "blend_additive",
                                           "sequence_transitions", "duplicate_bodyparts",
                                           "duplicate_sequences", "duplicate_sequence_groups"));

// Every shared source against reference-valve/, compiled by Valve's own studiomdl (MANIFEST.md).
class ReferenceValveCompare : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceValveCompare, MatchesValveStudiomdl) {
  GB_REQUIRE_CORPUS(corpus);
  const std::string name = GetParam();
  SCOPED_TRACE(name);
  const fs::path folder = corpus / "hl-sources" / name;
  const std::string stem = name.rfind("assimp_", 0) == 0 ? name.substr(7) : name;
  const fs::path qc = find_qc(folder, stem);
  ASSERT_FALSE(qc.empty()) << folder;
  // The assimp sources must give Valve's exact streams; the others may round differently.
  Strictness strictness;
  if (stem == name) strictness = Strictness{false, 0.02f};
  compare_compiles(qc, corpus / "reference-valve" / (stem + ".mdl"), stem, strictness);
}

INSTANTIATE_TEST_SUITE_P(AllSources, ReferenceValveCompare,
                         ::testing::Values("cube", "headcrab", "osprey", "player_gordon",
                                           "scientist_cower_ld", "strooper", "v_shotgun_guard_ld",
                                           "w_pcv", "assimp_man", "assimp_chrome_sphere",
                                           "assimp_blend_additive", "assimp_sequence_transitions",
                                           "assimp_duplicate_bodyparts",
                                           "assimp_duplicate_sequences",
                                           "assimp_duplicate_sequence_groups"));

} // namespace
} // namespace gb
