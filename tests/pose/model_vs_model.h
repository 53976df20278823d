// Holds one compiled model against another (e.g. a decompile -> compile round trip) by pose.
#pragma once

#include "formats/mdl/compiled_model.h"
#include "tests/pose/model_vs_source.h"

namespace gb::test {

// For every sequence and blend, frames 0, middle and last: every vertex of `actual` posed
// through its bone vs the vertex of `expected` on the bone of the same name nearest to it in
// bone-local space. Sequences, body parts and models are paired by index.
PoseComparison compare_models(const compiled::Model& expected, const compiled::Model& actual);

} // namespace gb::test
