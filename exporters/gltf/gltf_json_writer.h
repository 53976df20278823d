// JSON text appended straight to a string, for the parts of a glTF file that are large or many
// (animations, accessors, game data extras): several times cheaper than building an nlohmann
// tree and dumping it. Numbers and strings come out as nlohmann prints them: a float is printed
// as the shortest text of its double value (so bounds compare exactly with the data) with ".0"
// on integral values, NaN and infinities as null; names from old models may hold bytes that are
// not UTF-8, which become U+FFFD rather than failing the export.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace gb::gltf {

void put_int(std::string& out, int64_t value);
void put_double(std::string& out, double value);
void put_string(std::string& out, std::string_view text); // quoted and escaped

// Commas between members and elements come by themselves.
class JsonWriter {
public:
  explicit JsonWriter(std::string& out) : out_(out) {}

  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  // Keys are our own ASCII identifiers: written as they are.
  void key(std::string_view name);

  void value(int v) { separate(), put_int(out_, v); }
  void value(uint32_t v) { separate(), put_int(out_, v); }
  void value(size_t v) { separate(), put_int(out_, int64_t(v)); }
  void value(float v) { separate(), put_double(out_, double(v)); }
  void value(double v) { separate(), put_double(out_, v); }
  void value(bool v) { separate(), out_ += v ? "true" : "false"; }
  void value(std::string_view v) { separate(), put_string(out_, v); }
  void value(const char* v) { value(std::string_view(v)); }
  // Text that is already JSON.
  void raw(std::string_view json) { separate(), out_ += json; }

  template <typename T> void member(std::string_view name, const T& v) {
    key(name);
    value(v);
  }

private:
  void separate() {
    if (comma_) out_ += ',';
    comma_ = true;
  }
  void open(char bracket) {
    separate();
    out_ += bracket;
    comma_ = false;
  }
  void close(char bracket) {
    out_ += bracket;
    comma_ = true;
  }

  std::string& out_;
  bool comma_ = false; // something was written at this level: the next item needs a comma
};

} // namespace gb::gltf
