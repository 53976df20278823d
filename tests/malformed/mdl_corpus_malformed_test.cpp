// Corpus models with companions (mdl/assimp-hl1: man.mdl + manT.mdl + man01.mdl, and
// duplicate_sequence_groups.mdl + its 01..09 group files), damaged in the main file or in a
// companion, through `info`: each must fail naming the damaged file and a byte, status 1.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/malformed/mdl_damage.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

using FileSet = std::vector<std::pair<std::string, std::string>>; // name, bytes

FileSet read_set(const fs::path& dir, const std::vector<std::string>& names) {
  FileSet set;
  for (const std::string& name : names) set.emplace_back(name, gb::read_file(dir / name));
  return set;
}

// Every damaged version of `set[target]`, the other files intact beside it; set[0] is opened.
void expect_each_fails(const std::string& group, const FileSet& set, size_t target,
                       const std::vector<DamagedFile>& damaged_files) {
  ASSERT_FALSE(damaged_files.empty());
  for (const DamagedFile& damaged : damaged_files) {
    const CaseDirs dirs = case_dirs(group + "/" + damaged.label);
    for (size_t i = 0; i < set.size(); ++i)
      write_bytes(dirs.in / set[i].first, i == target ? damaged.bytes : set[i].second);
    const fs::path main = dirs.in / set[0].first;
    const std::string blamed = set[target].first;
    const Position position = damaged.bytes.empty() ? Position::kNone : Position::kByte;
    // `info` only: convert loads through the same reader, and mdl_malformed_test.cpp already
    // checks that a failed convert writes nothing (this halves the suite's time under ASan).
    expect_clean_failure(
        {damaged.label + " info", "info " + quoted(main.string()), blamed, position, dirs.out});
  }
}

std::vector<DamagedFile> every_damage(const std::string& mdl, bool with_bones) {
  std::vector<DamagedFile> all;
  for (auto make : {truncated_at_sections, counts_times_1000, offsets_past_end, negative_sizes}) {
    std::vector<DamagedFile> some = make(mdl);
    all.insert(all.end(), some.begin(), some.end());
  }
  if (with_bones)
    for (auto make : {non_finite_floats, bone_parent_cycles}) {
      std::vector<DamagedFile> some = make(mdl);
      all.insert(all.end(), some.begin(), some.end());
    }
  return all;
}

TEST(MalformedMdlCorpus, MainFileWithCompanions) {
  GB_REQUIRE_CORPUS(corpus);
  const FileSet man = read_set(corpus / "mdl/assimp-hl1", {"man.mdl", "manT.mdl", "man01.mdl"});
  expect_each_fails("corpus_man", man, 0, every_damage(man[0].second, true));
}

// Of a texture file only the identification, `length` and the texture sections are read.
std::vector<DamagedFile> texture_damage(const std::string& mdl) {
  std::vector<DamagedFile> kept;
  for (DamagedFile& damaged : every_damage(mdl, false))
    for (const char* read : {"trunc", "length", "texture", "skin"})
      if (damaged.label.find(read) != std::string::npos) {
        kept.push_back(std::move(damaged));
        break;
      }
  return kept;
}

TEST(MalformedMdlCorpus, TextureCompanion) {
  GB_REQUIRE_CORPUS(corpus);
  const FileSet man = read_set(corpus / "mdl/assimp-hl1", {"man.mdl", "manT.mdl", "man01.mdl"});
  expect_each_fails("corpus_manT", man, 1, texture_damage(man[1].second));
}

TEST(MalformedMdlCorpus, SequenceGroupCompanion) {
  GB_REQUIRE_CORPUS(corpus);
  const std::string stem = "duplicate_sequence_groups";
  std::vector<std::string> names{stem + ".mdl"};
  for (int g = 1; g <= 9; ++g) names.push_back(stem + "0" + std::to_string(g) + ".mdl");
  const FileSet set = read_set(corpus / "mdl/assimp-hl1" / stem, names);
  const std::string& group = set[1].second;
  expect_each_fails("corpus_group", set, 1,
                    {{"group_empty", ""},
                     {"group_ident", "IDST" + group.substr(4)},
                     {"group_short_header", group.substr(0, 40)}});
}

} // namespace
