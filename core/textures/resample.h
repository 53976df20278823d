// Separable resampling of four-channel float images, the filtering behind
// resize_to_power_of_two.
//
// OpenImageIO's ImageBufAlgo::resize evaluates its filter over the full 2D window of every
// output texel: 864 ms for a 1024x1024 texture here, six times the palette. The same
// filters applied one axis at a time, with the weights of each output row and column
// computed once, take a few tens of milliseconds.
#pragma once

#include <vector>

namespace gb {

// `src` holds src_width * src_height texels of 4 floats, row-major. Each axis is filtered
// with the filters OpenImageIO's resize uses: lanczos3 of width 6 output texels when shrinking
// (what ImageBufAlgo::resize uses, and the same result away from the borders), catmull-rom of width
// 4 source texels when growing; an axis that keeps its size is copied. Taps outside the image are
// left out and the others renormalised.
std::vector<float> resample_rgba(const std::vector<float>& src, int src_width, int src_height,
                                 int dst_width, int dst_height);

} // namespace gb
