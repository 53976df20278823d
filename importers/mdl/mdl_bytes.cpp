#include "importers/mdl/mdl_bytes.h"

#include "core/error.h"

#include <cmath>

namespace gb::mdl_read {

Bytes::Bytes(std::string_view data, std::string file) : data_(data), file_(std::move(file)) {}

void Bytes::fail(int64_t at, const std::string& what) const {
  fail_at_byte(file_, at, what);
}

int64_t Bytes::count(int32_t value, const Field& field, int64_t item_size) const {
  if (value < 0) fail(field.at, field.name + " = " + std::to_string(value) + ": negative count");
  if (int64_t(value) * item_size > size())
    fail(field.at, field.name + " = " + std::to_string(value) + ": " + std::to_string(value) +
                       " x " + std::to_string(item_size) + " bytes cannot fit in the file (" +
                       std::to_string(size()) + " bytes)");
  return value;
}

void Bytes::check_range(int64_t offset, int64_t count, int64_t item_size,
                        const Field& field) const {
  // count <= size() first, so count * item_size cannot overflow.
  const bool inside = offset >= 0 && count >= 0 && offset <= size() && count <= size() &&
                      count * item_size <= size() - offset;
  if (!inside)
    fail(field.at, field.name + " = " + std::to_string(offset) + ": " + std::to_string(count) +
                       " x " + std::to_string(item_size) +
                       " bytes there run past the end of the file (" + std::to_string(size()) +
                       " bytes)");
}

void Bytes::check_finite(int64_t at, std::span<const float> values, const std::string& what) const {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      fail(at + int64_t(4 * i), what + "[" + std::to_string(i) + "] is " +
                                    (std::isnan(values[i]) ? "NaN" : "infinite") +
                                    ", not a finite number");
}

} // namespace gb::mdl_read
