// Textures (descriptors, pixels, palettes) and the skin table (mdl-v10.md §11), read from the
// file that holds them: the main file, or nameT.mdl.
#include "importers/mdl/mdl_parts.h"

#include <algorithm>

namespace gb::mdl_read {

namespace {

compiled::Texture read_texture(const Bytes& file, int64_t at) {
  const auto t = file.read<mdl::Texture>(at, GB_HEADER_FIELD(textureindex));
  compiled::Texture texture;
  texture.name = fixed_name(t.name);
  texture.flags = t.flags;
  const std::string label = "texture '" + texture.name + "'";
  if (t.width < 1 || t.height < 1)
    file.fail(at + int64_t(offsetof(mdl::Texture, width)),
              label + ": size " + std::to_string(t.width) + " x " + std::to_string(t.height) +
                  " is not positive");
  texture.width = t.width;
  texture.height = t.height;
  const int64_t pixels = int64_t(t.width) * int64_t(t.height);
  const Field index_field{label + " index", at + int64_t(offsetof(mdl::Texture, index))};
  file.check_range(t.index, pixels + 768, 1, index_field);
  texture.pixels = file.read_array<uint8_t>(t.index, pixels, index_field);
  const auto palette = file.read_array<uint8_t>(t.index + pixels, 768, index_field);
  std::copy(palette.begin(), palette.end(), texture.palette.begin());
  return texture;
}

void read_skin_table(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int64_t refs = file.count(h.numskinref, GB_HEADER_FIELD(numskinref), 2);
  const int64_t families = file.count(h.numskinfamilies, GB_HEADER_FIELD(numskinfamilies), 2);
  if (refs * families * 2 > file.size())
    file.fail(GB_HEADER_FIELD(numskinfamilies).at, "skin table of " + std::to_string(families) +
                                                       " x " + std::to_string(refs) +
                                                       " entries cannot fit in the file");
  const auto table =
      file.read_array<int16_t>(h.skinindex, refs * families, GB_HEADER_FIELD(skinindex));
  model.skin_ref_count = int(refs);
  for (int64_t f = 0; f < families; ++f) {
    std::vector<int16_t> row(table.begin() + f * refs, table.begin() + (f + 1) * refs);
    for (int64_t r = 0; r < refs; ++r)
      if (row[size_t(r)] < 0 || size_t(row[size_t(r)]) >= model.textures.size())
        file.fail(h.skinindex + 2 * (f * refs + r),
                  "skin family " + std::to_string(f) + " slot " + std::to_string(r) + ": texture " +
                      std::to_string(row[size_t(r)]) + " does not exist (" +
                      std::to_string(model.textures.size()) + " textures)");
    model.skin_families.push_back(std::move(row));
  }
}

} // namespace

void read_textures(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int64_t n = file.count(h.numtextures, GB_HEADER_FIELD(numtextures), sizeof(mdl::Texture));
  file.check_range(h.textureindex, n, sizeof(mdl::Texture), GB_HEADER_FIELD(textureindex));
  for (int64_t i = 0; i < n; ++i)
    model.textures.push_back(
        read_texture(file, h.textureindex + i * int64_t(sizeof(mdl::Texture))));
  read_skin_table(file, h, model);
}

} // namespace gb::mdl_read
