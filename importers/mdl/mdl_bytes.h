// Bounded access to the bytes of one .mdl file: every read names the field that gave the
// offset or count, and its byte position, when it would leave the file. All arithmetic is
// 64-bit, so no offset or count from the file can overflow or wrap.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gb::mdl_read {

// A value read from the file: what it is called and the byte position it was stored at.
struct Field {
  std::string name;
  int64_t at = -1;
};

class Bytes {
public:
  Bytes(std::string_view data, std::string file);

  int64_t size() const { return int64_t(data_.size()); }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(int64_t at, const std::string& what) const;

  // A count read from `field`: refused when negative, or when `count` items of `item_size`
  // bytes could not fit in the file at all.
  int64_t count(int32_t value, const Field& field, int64_t item_size) const;

  // Fails unless `count` items of `item_size` bytes at `offset` (given by `field`) lie inside.
  void check_range(int64_t offset, int64_t count, int64_t item_size, const Field& field) const;

  template <class T> T read(int64_t offset, const Field& field) const {
    check_range(offset, 1, int64_t(sizeof(T)), field);
    T value;
    std::memcpy(&value, data_.data() + offset, sizeof(T));
    return value;
  }

  template <class T>
  std::vector<T> read_array(int64_t offset, int64_t count, const Field& field) const {
    check_range(offset, count, int64_t(sizeof(T)), field);
    std::vector<T> values(static_cast<size_t>(count));
    if (count > 0) std::memcpy(values.data(), data_.data() + offset, size_t(count) * sizeof(T));
    return values;
  }

  // Fails naming the first value of `values` (stored from `at` on, 4 bytes each) that is NaN
  // or infinite: no float from a file may reach the transforms as one.
  void check_finite(int64_t at, std::span<const float> values, const std::string& what) const;

  // The file from `offset` to its end; empty when `offset` is outside.
  std::string_view bytes_from(int64_t offset) const {
    return offset < 0 || offset > size() ? std::string_view() : data_.substr(size_t(offset));
  }

private:
  std::string_view data_;
  std::string file_;
};

// A NUL-padded name field: the text up to the first NUL, or the whole field without one.
template <size_t N> std::string fixed_name(const char (&field)[N]) {
  size_t length = 0;
  while (length < N && field[length] != '\0') ++length;
  return std::string(field, length);
}

} // namespace gb::mdl_read
