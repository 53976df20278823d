// Re-encoding the animation streams of Valve-compiled models: decode every channel of every
// blend of every sequence (main file or NN.mdl group file) and check that our encoder produces
// the same items (studiomdl-behaviour.md "Checked": the RLE stream of every channel byte for
// byte). Reads the files with mdl_layout.h directly, so it needs no MDL importer.
#include "exporters/mdl/anim_rle.h"
#include "formats/mdl/mdl_layout.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace gb::compile {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

template <typename T> T read_at(const std::vector<uint8_t>& bytes, size_t offset) {
  T value{};
  if (offset + sizeof(T) <= bytes.size()) std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

// The items the engine reads for `frames` frames from `offset`, and the values they decode to;
// false when the stream runs off the file or has an empty block.
bool read_stream(const std::vector<uint8_t>& bytes, size_t offset, int frames,
                 std::vector<uint16_t>& items, std::vector<int16_t>& values) {
  int covered = 0;
  while (covered < frames) {
    if (offset + 2 > bytes.size()) return false;
    const uint16_t header = read_at<uint16_t>(bytes, offset);
    const int valid = header & 0xFF, total = header >> 8;
    if (valid == 0 || total < valid) return false;
    if (offset + 2 * size_t(valid + 1) > bytes.size()) return false;
    items.push_back(header);
    for (int i = 0; i < valid; ++i)
      items.push_back(read_at<uint16_t>(bytes, offset + 2 + 2 * size_t(i)));
    for (int i = 0; i < total; ++i)
      values.push_back(
          int16_t(items[items.size() - size_t(valid) + size_t(std::min(i, valid - 1))]));
    offset += 2 * size_t(valid + 1);
    covered += total;
  }
  values.resize(size_t(frames));
  return true;
}

struct Counts {
  int channels = 0;
  int mismatches = 0;
};

void check_sequence(const std::vector<uint8_t>& anim_file, const mdl::SequenceDesc& desc, int bones,
                    const std::string& what, Counts& counts) {
  for (int blend = 0; blend < desc.numblends; ++blend)
    for (int bone = 0; bone < bones; ++bone) {
      const size_t entry =
          size_t(desc.animindex) + sizeof(mdl::Anim) * size_t(blend * bones + bone);
      const mdl::Anim anim = read_at<mdl::Anim>(anim_file, entry);
      for (int c = 0; c < 6; ++c) {
        ++counts.channels;
        std::vector<uint16_t> items;
        std::vector<int16_t> values(size_t(desc.numframes), 0);
        if (anim.offset[c] != 0) {
          values.clear();
          ASSERT_TRUE(read_stream(anim_file, entry + anim.offset[c], desc.numframes, items, values))
              << what;
        }
        if (encode_anim_channel(values) != items) {
          ++counts.mismatches;
          ADD_FAILURE() << what << " blend " << blend << " bone " << bone << " channel " << c;
        }
      }
    }
}

// Group files sit beside the model: <stem>NN.mdl.
fs::path group_file(const fs::path& model, int group) {
  char digits[8];
  std::snprintf(digits, sizeof digits, "%02d", group);
  return model.parent_path() / (model.stem().string() + digits + ".mdl");
}

Counts check_model(const fs::path& path) {
  Counts counts;
  const std::vector<uint8_t> bytes = read_bytes(path);
  const mdl::Header header = read_at<mdl::Header>(bytes, 0);
  if (header.id != mdl::kIdentStudio || header.numbones == 0) return counts;
  for (int s = 0; s < header.numseq; ++s) {
    const auto desc = read_at<mdl::SequenceDesc>(bytes, size_t(header.seqindex) +
                                                            sizeof(mdl::SequenceDesc) * size_t(s));
    const std::string what = path.filename().string() + " sequence " + std::to_string(s);
    if (desc.seqgroup == 0) {
      check_sequence(bytes, desc, header.numbones, what, counts);
    } else {
      const std::vector<uint8_t> group = read_bytes(group_file(path, desc.seqgroup));
      check_sequence(group, desc, header.numbones, what, counts);
    }
  }
  return counts;
}

void check_folder(const fs::path& folder, int* total_channels) {
  std::vector<fs::path> models;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.path().extension() == ".mdl") models.push_back(entry.path());
  std::sort(models.begin(), models.end());
  for (const fs::path& model : models) {
    const Counts counts = check_model(model);
    *total_channels += counts.channels;
    EXPECT_EQ(counts.mismatches, 0) << model;
  }
}

TEST(CorpusRle, ValveCompiledStreamsReencodeByteIdentically) {
  GB_REQUIRE_CORPUS(corpus);
  int channels = 0;
  check_folder(corpus / "mdl" / "assimp-hl1", &channels);
  EXPECT_GT(channels, 0);
  std::printf("assimp-hl1: %d channels re-encoded\n", channels);
}

TEST(CorpusRle, OtherCompiledModelsReencode) {
  GB_REQUIRE_CORPUS(corpus);
  int channels = 0;
  check_folder(corpus / "mdl" / "ns", &channels);
  std::printf("ns: %d channels re-encoded\n", channels);
}

} // namespace
} // namespace gb::compile
