// The SMD blocks, one reader each (internal to goldbridge_import_smd). Each reader is called
// after its keyword line and consumes the lines up to and including the block's `end`.
#pragma once

#include "importers/smd/smd_lexer.h"
#include "importers/smd/smd_reader.h"

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb::smd {

// What every block reader needs: the lines, the file name for messages, the scene so far.
struct ParseContext {
  LineCursor& lines;
  const std::string& file;
  Scene& scene;
  const SmdReadOptions& options;
  size_t triangles_read = 0; // kept or not (SmdReadOptions::count_only)
};

// One `time` line and the pose lines after it: entries [first_entry, next block's first_entry).
struct TimeBlock {
  int time = 0;
  int line = 0;
  size_t first_entry = 0;
};

struct PoseEntry {
  int bone = 0;
  BonePose pose;
};

// The `skeleton` block as written, in file order.
struct Skeleton {
  int line = 0; // of the `skeleton` keyword
  std::vector<TimeBlock> blocks;
  std::vector<PoseEntry> entries;
};

// Reads the next line or fails with "expected <what> before the end of the file".
Line next_line_or_fail(ParseContext& context, const char* what);

// `nodes`: fills scene.bones (parents must precede children).
void read_nodes(ParseContext& context);
// `skeleton`: collects the time blocks (bones must already be known).
void read_skeleton(ParseContext& context, Skeleton& skeleton);
// `triangles`: appends to `triangles`, creating materials in order of first use.
void read_triangles(ParseContext& context, std::vector<Triangle>& triangles);

// Bones' rest poses (the last values seen win) and, when there are time blocks, one animation
// covering the lowest to highest time; missing bones or frames are zero, with warnings.
void apply_skeleton(const Skeleton& skeleton, const std::string& file, const std::string& name,
                    Scene& scene);

} // namespace gb::smd
