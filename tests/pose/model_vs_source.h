// Holds a compiled model (decoded from .mdl files) against the pose its sources give.
#pragma once

#include "core/scene.h"
#include "formats/mdl/compiled_model.h"

#include <string>
#include <vector>

namespace gb::test {

struct PoseComparison {
  double max_error = 0.0;            // largest vertex distance over every compared frame, in units
  size_t vertices = 0;               // compiled vertices compared per frame, all submodels
  size_t frames = 0;                 // (sequence, blend, frame) triples compared
  std::vector<std::string> problems; // structural mismatches (counts, unmatched vertices)
};

// For every sequence and blend, frames 0, middle and last: every compiled vertex posed
// through its bone vs the source corner it came from (matched in bone-local space by bone
// name and nearest position), both in the engine frame.
PoseComparison compare_model_to_source(const compiled::Model& model, const Scene& scene);

} // namespace gb::test
