#include "core/textures/resample.h"

#include <algorithm>
#include <cmath>

namespace gb {
namespace {

// The source texels one output texel of an axis reads, and their weights (summing to 1).
struct Taps {
  int first = 0;
  std::vector<float> weights;
};

// The two filters, written out rather than taken from OpenImageIO's Filter1D: linking
// libOpenImageIO_Util costs every goldbridge run about 10 M instructions at start-up (its
// string table is built and cleared when the library loads), more than a whole small
// conversion. They are the textbook kernels OIIO implements too (the tests hold the result
// against ImageBufAlgo::resize).
constexpr double kPi = 3.14159265358979323846;

// Lanczos with a = 3: sinc(x) * sinc(x / 3) for |x| < 3.
double lanczos3(double x) {
  x = std::abs(x);
  if (x >= 3.0) return 0.0;
  if (x < 1e-6) return 1.0;
  const double px = kPi * x;
  return 3.0 * std::sin(px) * std::sin(px / 3.0) / (px * px);
}

// Catmull-Rom (the cubic with B = 0, C = 1/2), |x| < 2.
double catmull_rom(double x) {
  x = std::abs(x);
  if (x >= 2.0) return 0.0;
  if (x < 1.0) return (1.5 * x - 2.5) * x * x + 1.0;
  return ((-0.5 * x + 2.5) * x - 4.0) * x + 2.0;
}

std::vector<Taps> axis_taps(int src_size, int dst_size) {
  std::vector<Taps> taps(static_cast<size_t>(dst_size));
  if (dst_size == src_size) { // an axis that keeps its size keeps its texels
    for (int d = 0; d < dst_size; ++d) taps[size_t(d)] = {d, {1.0f}};
    return taps;
  }
  // Shrinking: lanczos3 sized in output texels (as ImageBufAlgo::resize sizes it), which
  // removes what the smaller image cannot hold. Growing: catmull-rom in source texels,
  // which passes through the source texels and keeps ramps straight (resize's
  // blackman-harris, sized in output texels, rounds towards the nearest source texel).
  const bool shrinking = dst_size < src_size;
  double (*const filter)(double) = shrinking ? lanczos3 : catmull_rom;
  const double half_width = shrinking ? 3.0 : 2.0;
  const double scale = shrinking ? double(dst_size) / double(src_size) : 1.0;
  const double radius = half_width / scale; // in source texels
  for (int d = 0; d < dst_size; ++d) {
    // In source coordinates, where texel i spans [i, i + 1).
    const double centre = (d + 0.5) * double(src_size) / double(dst_size);
    const int first = std::max(0, int(std::floor(centre - radius)));
    const int last = std::min(src_size - 1, int(std::ceil(centre + radius)));
    Taps& t = taps[size_t(d)];
    t.first = first;
    double total = 0.0;
    for (int i = first; i <= last; ++i) {
      const float w = float(filter((i + 0.5 - centre) * scale));
      t.weights.push_back(w);
      total += w;
    }
    if (!(total > 0.0)) { // cannot happen with these filters; a texel must come from somewhere
      t.first = std::clamp(int(centre), 0, src_size - 1);
      t.weights = {1.0f};
      continue;
    }
    for (float& w : t.weights) w = float(w / total);
  }
  return taps;
}

// Each row of `in` filtered along x into taps.size() texels.
void filter_rows(const std::vector<float>& in, int in_width, int height,
                 const std::vector<Taps>& taps, std::vector<float>& out) {
  const size_t out_width = taps.size();
  out.assign(out_width * size_t(height) * 4, 0.0f);
  for (int y = 0; y < height; ++y)
    for (size_t x = 0; x < out_width; ++x) {
      const float* row = &in[(size_t(y) * size_t(in_width) + size_t(taps[x].first)) * 4];
      float* o = &out[(size_t(y) * out_width + x) * 4];
      for (size_t k = 0; k < taps[x].weights.size(); ++k)
        for (size_t c = 0; c < 4; ++c) o[c] += taps[x].weights[k] * row[k * 4 + c];
    }
}

// Each column of `in` filtered along y into taps.size() texels.
void filter_columns(const std::vector<float>& in, int width, const std::vector<Taps>& taps,
                    std::vector<float>& out) {
  const size_t row_floats = size_t(width) * 4;
  out.assign(taps.size() * row_floats, 0.0f);
  for (size_t y = 0; y < taps.size(); ++y) {
    float* o = &out[y * row_floats];
    for (size_t k = 0; k < taps[y].weights.size(); ++k) {
      const float w = taps[y].weights[k];
      const float* row = &in[(size_t(taps[y].first) + k) * row_floats];
      for (size_t i = 0; i < row_floats; ++i) o[i] += w * row[i];
    }
  }
}

} // namespace

std::vector<float> resample_rgba(const std::vector<float>& src, int src_width, int src_height,
                                 int dst_width, int dst_height) {
  std::vector<float> across, out;
  filter_rows(src, src_width, src_height, axis_taps(src_width, dst_width), across);
  filter_columns(across, dst_width, axis_taps(src_height, dst_height), out);
  return out;
}

} // namespace gb
