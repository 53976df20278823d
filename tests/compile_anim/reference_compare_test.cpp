// The Unified SDK sources (hl-sources) against reference-mdl/, compiled by studiomdl++ (a port
// of Valve's compiler, MANIFEST.md): sequence frame counts, events, linear movement and
// quantisation scales must agree; animation streams are counted (studiomdl++ rounds some
// inputs differently, so identical streams are reported, not required).
#include "core/file_source.h"
#include "core/strings.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/anim_decode.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/qc/qc_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace gb {
namespace {

namespace fs = std::filesystem;

fs::path find_qc(const fs::path& folder, const std::string& stem) {
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.path().stem() == stem && equals_ignore_case(entry.path().extension().string(), ".qc"))
      return entry.path();
  return {};
}

struct StreamCounts {
  int same = 0, total = 0;
  int largest_step_difference = 0; // between decoded values of differing streams
};

std::vector<int16_t> decoded(const std::vector<uint16_t>& items, int frames) {
  if (items.empty()) return std::vector<int16_t>(size_t(frames), 0);
  return mdl::decode_channel(items, frames).values;
}

int step_difference(const std::vector<uint16_t>& a, const std::vector<uint16_t>& b, int frames) {
  const std::vector<int16_t> x = decoded(a, frames), y = decoded(b, frames);
  int largest = 0;
  for (size_t f = 0; f < x.size() && f < y.size(); ++f)
    largest = std::max(largest, std::abs(int(x[f]) - int(y[f])));
  return largest;
}

void compare_sequence(const compiled::Sequence& g, const compiled::Sequence& w,
                      StreamCounts& counts) {
  EXPECT_EQ(g.name, w.name);
  EXPECT_EQ(g.frame_count, w.frame_count) << w.name;
  EXPECT_EQ(g.flags, w.flags) << w.name;
  EXPECT_EQ(g.motion_type, w.motion_type) << w.name;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(g.linear_movement[i], w.linear_movement[i], 0.02f) << w.name;
  ASSERT_EQ(g.events.size(), w.events.size()) << w.name;
  for (size_t e = 0; e < w.events.size(); ++e) EXPECT_EQ(g.events[e].frame, w.events[e].frame);
  ASSERT_EQ(g.blends.size(), w.blends.size()) << w.name;
  for (size_t b = 0; b < w.blends.size(); ++b)
    for (size_t bone = 0; bone < w.blends[b].size() && bone < g.blends[b].size(); ++bone)
      for (size_t c = 0; c < 6; ++c) {
        ++counts.total;
        const auto &mine = g.blends[b][bone].channels[c], &theirs = w.blends[b][bone].channels[c];
        if (mine == theirs) {
          ++counts.same;
          continue;
        }
        counts.largest_step_difference =
            std::max(counts.largest_step_difference, step_difference(mine, theirs, w.frame_count));
      }
}

void compare_with_reference(const fs::path& corpus, const std::string& name) {
  SCOPED_TRACE(name);
  const fs::path qc = find_qc(corpus / "hl-sources" / name, name);
  ASSERT_FALSE(qc.empty());
  const Scene scene = read_qc(qc);
  CompileOptions options;
  options.source_name = qc.string();
  const compiled::Model got = compile_model(scene, options);
  DiskFileSource disk;
  const compiled::Model want = read_mdl(corpus / "reference-mdl" / (name + ".mdl"), disk);
  ASSERT_EQ(got.bones.size(), want.bones.size());
  for (size_t b = 0; b < want.bones.size(); ++b) {
    EXPECT_EQ(got.bones[b].name, want.bones[b].name);
    EXPECT_EQ(got.bones[b].parent, want.bones[b].parent) << want.bones[b].name;
    for (size_t c = 0; c < 6; ++c)
      EXPECT_NEAR(got.bones[b].scale[c], want.bones[b].scale[c], want.bones[b].scale[c] * 1e-3f)
          << want.bones[b].name << " scale " << c;
  }
  ASSERT_EQ(got.sequences.size(), want.sequences.size());
  StreamCounts counts;
  for (size_t s = 0; s < want.sequences.size(); ++s)
    compare_sequence(got.sequences[s], want.sequences[s], counts);
  std::printf("%s: %d of %d animation streams identical to studiomdl++'s, the others differ by "
              "at most %d steps\n",
              name.c_str(), counts.same, counts.total, counts.largest_step_difference);
  EXPECT_LE(counts.largest_step_difference, 1); // last-bit float differences only
  EXPECT_EQ(got.controllers.size(), want.controllers.size());
  EXPECT_EQ(got.attachments.size(), want.attachments.size());
  EXPECT_EQ(got.hitboxes.size(), want.hitboxes.size());
}

class ReferenceCompare : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceCompare, AgreesWithStudiomdlPlusPlus) {
  GB_REQUIRE_CORPUS(corpus);
  compare_with_reference(corpus, GetParam());
}

INSTANTIATE_TEST_SUITE_P(UnifiedSdk, ReferenceCompare,
                         ::testing::Values("cube", "headcrab", "osprey", "player_gordon",
                                           "scientist_cower_ld", "strooper", "v_shotgun_guard_ld",
                                           "w_pcv"));

} // namespace
} // namespace gb
