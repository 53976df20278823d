// MDL -> glb -> MDL gives the model back (issue #17 §6), for every GoldSrc .mdl of the corpus:
// bones, sequences with their linear movement and motion flags (the glb has the travel back in
// its frames, for viewers; the extras say what to extract again), events, attachments,
// controllers, hitboxes, skin families, textures at their size with their palette's colours
// (the extras mark them as exact 8-bit textures), posed vertices within 0.05 units.
#include "cli/convert_command.h"
#include "core/file_source.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/decompile/model_equivalence.h"
#include "tests/pose/model_vs_model.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cstdio>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace gb::test {
namespace {

void convert(const fs::path& in, const fs::path& out) {
  cli::ConvertRequest request;
  request.input = in;
  request.output = out;
  std::vector<std::string> messages;
  request.messages = &messages;
  cli::run_convert(request);
}

void expect_gltf_round_trip(const fs::path& model, const fs::path& out) {
  DiskFileSource disk;
  const compiled::Model original = read_mdl(model, disk);
  const fs::path glb = out / (model.stem().string() + ".glb");
  const fs::path back = out / "back" / model.filename();
  convert(model, glb);
  convert(glb, back);
  const compiled::Model again = read_mdl(back, disk);
  expect_same_skeleton(original, again);
  expect_same_sequences(original, again);
  // A texture no body uses (null.mdl) has no glTF material to travel in.
  if (!original.body_parts.empty()) expect_same_texture_colours(original, again);
  expect_same_links(original, again);
  EXPECT_EQ(original.flags, again.flags);
  const PoseComparison pose = compare_models(original, again);
  for (const std::string& problem : pose.problems) ADD_FAILURE() << problem;
  EXPECT_LE(pose.max_error, 0.05) << "max vertex error " << pose.max_error;
  float travel = 0.0f;
  for (const compiled::Sequence& s : again.sequences)
    travel = std::max(travel, glm::length(s.linear_movement));
  std::printf("%s: %zu sequences (largest linear movement %.2f units), %zu textures, %zu "
              "vertices x %zu frames, max error %.5f units\n",
              model.string().c_str(), again.sequences.size(), double(travel), again.textures.size(),
              pose.vertices, pose.frames, pose.max_error);
}

TEST(GltfRoundTrip, EveryCorpusModelComesBackEquivalent) {
  GB_REQUIRE_CORPUS(corpus);
  for (const char* relative : kCorpusModels) {
    SCOPED_TRACE(relative);
    const fs::path model = corpus / relative;
    expect_gltf_round_trip(model, scratch_dir("gltf_round_trip_" + model.stem().string()));
  }
}

} // namespace
} // namespace gb::test
