// Hostile inputs made by mutating real files in memory: each must throw gb::Error whose
// message names a byte position - never crash, never read outside the file (run under
// AddressSanitizer: see the report). Field positions are those of mdl-v10.md §2-§12.
#include "core/error.h"
#include "core/files.h"
#include "formats/mdl/mdl_layout.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <climits>
#include <cstring>
#include <random>

namespace {

namespace fs = std::filesystem;
using namespace gb;

struct Files {
  std::string main, textures;
  std::vector<std::string> groups;
};

Files load(const fs::path& corpus, const std::string& stem, bool textures, int groups) {
  const fs::path dir = corpus / "mdl/assimp-hl1";
  Files f;
  f.main = read_file(dir / (stem + ".mdl"));
  if (textures) f.textures = read_file(dir / (stem + "T.mdl"));
  for (int g = 1; g <= groups; ++g)
    f.groups.push_back(read_file(dir / (stem + "0" + std::to_string(g) + ".mdl")));
  return f;
}

compiled::Model parse(const Files& f) {
  std::vector<std::string_view> groups(f.groups.begin(), f.groups.end());
  return parse_mdl(f.main, f.textures, groups, "model.mdl");
}

int32_t get32(const std::string& bytes, int64_t at) {
  int32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}
void put32(std::string& bytes, int64_t at, int32_t v) {
  std::memcpy(bytes.data() + at, &v, 4);
}

// Parsing must throw gb::Error naming a byte; returns the message for further checks.
std::string expect_byte_error(const Files& f, const std::string& what) {
  try {
    parse(f);
    ADD_FAILURE() << what << ": parsed without error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos) << what << ": " << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": not a gb::Error: " << e.what();
  }
  return {};
}

// Header count fields and the offset field that goes with each (0 = none).
struct CountField {
  const char* name;
  int count_at, index_at;
};
constexpr CountField kHeaderCounts[] = {
    {"numbones", 140, 144},       {"numbonecontrollers", 148, 152}, {"numhitboxes", 156, 160},
    {"numseq", 164, 168},         {"numseqgroups", 172, 176},       {"numtextures", 180, 184},
    {"numskinref", 192, 200},     {"numskinfamilies", 196, 200},    {"numbodyparts", 204, 208},
    {"numattachments", 212, 216}, {"numtransitions", 236, 240},
};

// Positions of nested count/offset pairs inside man.mdl / chrome_sphere.mdl, found by
// walking the file with the layout of mdl-v10.md.
std::vector<CountField> nested_fields(const std::string& b) {
  std::vector<CountField> out;
  const int32_t seq = get32(b, 168);
  out.push_back({"seq numevents", seq + 48, seq + 52});
  out.push_back({"seq numframes", seq + 56, 0});
  out.push_back({"seq numpivots", seq + 60, seq + 64});
  out.push_back({"seq numblends", seq + 120, seq + 124});
  const int32_t last_seq = seq + 176 * (get32(b, 164) - 1);
  out.push_back({"last seq numevents", last_seq + 48, last_seq + 52});
  out.push_back({"last seq numblends", last_seq + 120, last_seq + 124});
  const int32_t part = get32(b, 208);
  out.push_back({"bodypart nummodels", part + 64, part + 72});
  const int32_t model = get32(b, part + 72);
  out.push_back({"model nummesh", model + 72, model + 76});
  out.push_back({"model numverts", model + 80, model + 88});
  out.push_back({"model numverts (info)", model + 80, model + 84});
  out.push_back({"model numnorms", model + 92, model + 100});
  out.push_back({"model numnorms (info)", model + 92, model + 96});
  const int32_t mesh = get32(b, model + 76);
  out.push_back({"mesh triindex", 0, mesh + 4});
  out.push_back({"mesh skinref", mesh + 8, 0});
  return out;
}

class MdlHostile : public ::testing::Test {
protected:
  void SetUp() override {
    GB_REQUIRE_CORPUS(corpus);
    man = load(corpus, "man", true, 1);
    sphere = load(corpus, "chrome_sphere", false, 0);
    ASSERT_NO_THROW(parse(man));
    ASSERT_NO_THROW(parse(sphere));
  }
  Files man, sphere;
};

TEST_F(MdlHostile, TruncatedAtEvery97thByte) {
  for (const Files* base : {&man, &sphere})
    for (size_t n = 0; n < base->main.size(); n += 97) {
      Files f = *base;
      f.main.resize(n);
      expect_byte_error(f, "truncated at " + std::to_string(n));
      if (n >= 76) { // also with `length` agreeing, so the structure checks are what fails
        put32(f.main, 72, int32_t(n));
        expect_byte_error(f, "truncated at " + std::to_string(n) + " with length patched");
      }
    }
  for (size_t n = 97; n < man.textures.size(); n += 97) { // 0 bytes = no texture file
    Files f = man;
    f.textures.resize(n);
    if (n >= 76) put32(f.textures, 72, int32_t(n));
    expect_byte_error(f, "texture file truncated at " + std::to_string(n));
  }
}

TEST_F(MdlHostile, CountsTimesAThousand) {
  for (const Files* base : {&man, &sphere}) {
    std::vector<CountField> fields(std::begin(kHeaderCounts), std::end(kHeaderCounts));
    for (const CountField& c : nested_fields(base->main)) fields.push_back(c);
    for (const CountField& c : fields) {
      // numframes x1000 (2000) is still a legal count; the walk then reads on into the
      // following data, as the engine would. Its own limit is tested below.
      if (c.count_at == 0 || std::string(c.name) == "seq numframes") continue;
      // Texture counts of man.mdl live in manT.mdl (the main file's are 0 and unused).
      const bool in_t =
          base == &man && (c.count_at == 180 || c.count_at == 192 || c.count_at == 196);
      Files f = *base;
      std::string& bytes = in_t ? f.textures : f.main;
      const int32_t old = get32(bytes, c.count_at);
      put32(bytes, c.count_at, old == 0 ? 1000 : old * 1000);
      expect_byte_error(f, std::string(c.name) + " x1000");
    }
  }
  Files f = sphere;
  put32(f.main, get32(f.main, 168) + 56, 1000000);
  EXPECT_NE(expect_byte_error(f, "numframes 1000000").find("numframes"), std::string::npos);
}

TEST_F(MdlHostile, NegativeCounts) {
  for (const Files* base : {&man, &sphere}) {
    std::vector<CountField> fields(std::begin(kHeaderCounts), std::end(kHeaderCounts));
    for (const CountField& c : nested_fields(base->main)) fields.push_back(c);
    for (const CountField& c : fields) {
      if (c.count_at == 0) continue;
      const bool in_t =
          base == &man && (c.count_at == 180 || c.count_at == 192 || c.count_at == 196);
      Files f = *base;
      put32(in_t ? f.textures : f.main, c.count_at, -1);
      expect_byte_error(f, std::string(c.name) + " = -1");
    }
  }
}

TEST_F(MdlHostile, OffsetsPastTheEnd) {
  for (const Files* base : {&man, &sphere}) {
    std::vector<CountField> fields(std::begin(kHeaderCounts), std::end(kHeaderCounts));
    for (const CountField& c : nested_fields(base->main)) fields.push_back(c);
    for (const CountField& c : fields) {
      if (c.index_at == 0 || (c.count_at != 0 && get32(base->main, c.count_at) == 0)) continue;
      for (int32_t offset :
           {int32_t(base->main.size()), int32_t(base->main.size()) - 1, INT_MAX, -8}) {
        Files f = *base;
        put32(f.main, c.index_at, offset);
        expect_byte_error(f, std::string(c.name) + " offset " + std::to_string(offset));
      }
    }
  }
  // The first texture's pixel offset and the first animation stream offset.
  Files f = sphere;
  put32(f.main, get32(f.main, 184) + 76, int32_t(f.main.size()) - 100);
  expect_byte_error(f, "texture pixels past the end");
  f = sphere;
  const int32_t anim = get32(f.main, get32(f.main, 168) + 124);
  const uint16_t far = 0xFFF0;
  std::memcpy(f.main.data() + anim + 6, &far, 2); // channel 3 of bone 0
  expect_byte_error(f, "animation stream past the end");
}

TEST_F(MdlHostile, BoneParentCycles) {
  for (auto [bone, parent] : {std::pair{0, 7}, {3, 3}, {4, 5}, {2, -2}}) {
    Files f = man;
    put32(f.main, 244 + 112 * bone + 32, parent);
    const std::string message = expect_byte_error(f, "parent of bone " + std::to_string(bone));
    EXPECT_NE(message.find("parent"), std::string::npos) << message;
    EXPECT_NE(message.find("byte " + std::to_string(244 + 112 * bone + 32)), std::string::npos)
        << message;
  }
}

TEST_F(MdlHostile, LengthMismatch) {
  // chrome_sphere ends with its palette, so one byte less already cuts data off.
  for (int32_t length :
       {int32_t(sphere.main.size()) + 1, int32_t(sphere.main.size()) - 1, 243, -1, INT_MAX, 0}) {
    Files f = sphere;
    put32(f.main, 72, length);
    expect_byte_error(f, "length " + std::to_string(length));
  }
  Files f = man;
  put32(f.groups[0], 72, 77); // 76-byte group file claiming 77
  expect_byte_error(f, "group file length");
  f = man;
  f.main[0] = 'X';
  const std::string message = expect_byte_error(f, "ident");
  EXPECT_NE(message.find("not a GoldSrc"), std::string::npos);
  f = man;
  std::memcpy(f.main.data(), "IDPO", 4);
  EXPECT_NE(expect_byte_error(f, "Quake ident").find("'IDPO' version 10 (a Quake model)"),
            std::string::npos);
  f = man;
  put32(f.main, 4, 44);
  EXPECT_NE(expect_byte_error(f, "Source version").find("version 44"), std::string::npos);
}

TEST_F(MdlHostile, TruncatedSequenceGroupFile) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = corpus / "mdl/assimp-hl1/duplicate_sequence_groups";
  Files base;
  base.main = read_file(dir / "duplicate_sequence_groups.mdl");
  for (int g = 1; g <= 9; ++g)
    base.groups.push_back(
        read_file(dir / ("duplicate_sequence_groups0" + std::to_string(g) + ".mdl")));
  ASSERT_NO_THROW(parse(base));
  for (size_t n = 76; n < base.groups[0].size(); ++n) { // 92 bytes: header + one bone's anim
    Files f = base;
    f.groups[0].resize(n);
    put32(f.groups[0], 72, int32_t(n));
    expect_byte_error(f, "group file truncated at " + std::to_string(n));
  }
  Files f = base;
  f.groups[0][0] = 'X';
  expect_byte_error(f, "group file ident");
}

// Random single-field damage: parsing either succeeds or throws gb::Error, nothing else.
TEST_F(MdlHostile, RandomDamageNeverCrashes) {
  std::mt19937 random(12345);
  const int32_t specials[] = {0, -1, 1, 1000, INT_MAX, INT_MIN, 0x7FFF, 244};
  int errors = 0;
  for (int round = 0; round < 3000; ++round) {
    Files f = (round % 2) ? man : sphere;
    std::string& bytes = (round % 7 == 0 && !f.textures.empty()) ? f.textures : f.main;
    const size_t at = random() % (bytes.size() - 4) & ~size_t(3);
    if (round % 3 == 0)
      bytes[random() % bytes.size()] = char(random());
    else
      put32(bytes, int64_t(at), specials[random() % std::size(specials)]);
    try {
      parse(f);
    } catch (const Error&) {
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "round " << round << ": not a gb::Error: " << e.what();
    }
  }
  EXPECT_GT(errors, 100); // the damage was real
}

} // namespace
