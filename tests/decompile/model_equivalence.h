// What "an equivalent model" means for the round trips of the corpus models (decompile ->
// compile, MDL -> glTF -> MDL): gtest expectations on two compiled models.
#pragma once

#include "formats/mdl/compiled_model.h"

namespace gb::test {

// Every GoldSrc .mdl of the corpus the round trips run on, relative to the corpus root.
extern const char* const kCorpusModels[25];

void expect_same_skeleton(const compiled::Model& a, const compiled::Model& b);
// Names, frames, fps, flags, activities, motion flags, linear movement (0.05 units), blends,
// nodes and events.
void expect_same_sequences(const compiled::Model& a, const compiled::Model& b);
// Names, flags, sizes, indices and palettes bit-identical; skin families.
void expect_same_textures(const compiled::Model& a, const compiled::Model& b);
// Names, flags, sizes, and every texel's colour (its palette entry); skin families.
void expect_same_texture_colours(const compiled::Model& a, const compiled::Model& b);
// Attachments, controllers and hitboxes, field by field (positions within 0.01 units).
void expect_same_links(const compiled::Model& a, const compiled::Model& b);

} // namespace gb::test
