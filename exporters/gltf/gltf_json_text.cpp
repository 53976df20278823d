#include "exporters/gltf/gltf_json_text.h"

#include "exporters/gltf/gltf_json_writer.h"

#include <charconv>
#include <cstring>

namespace gb::gltf {
namespace {

std::string dump(const Json& json) {
  return json.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void put_floats(std::string& out, const char* key, const std::vector<float>& values) {
  out += key;
  out += '[';
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    put_double(out, double(values[i]));
  }
  out += ']';
}

// One record of a list is put together in a small buffer and appended at once: appending
// every piece to the string cost more than the digits themselves. A record holds a few fixed
// keys, our own short type and path names and at most five integers, far below the capacity.
class Record {
public:
  Record& text(std::string_view piece) {
    std::memcpy(end_, piece.data(), piece.size());
    end_ += piece.size();
    return *this;
  }
  Record& number(int64_t value) {
    end_ = std::to_chars(end_, buffer_ + sizeof buffer_, value).ptr;
    return *this;
  }
  void append_to(std::string& out) {
    out.append(buffer_, size_t(end_ - buffer_));
    end_ = buffer_;
  }

private:
  char buffer_[256];
  char* end_ = buffer_;
};

void put_accessor(std::string& out, const Accessor& a) {
  Record r;
  r.text("{\"bufferView\":").number(a.view);
  if (a.offset) r.text(",\"byteOffset\":").number(int64_t(a.offset));
  r.text(",\"componentType\":").number(a.component_type);
  r.text(",\"count\":").number(int64_t(a.count));
  r.text(",\"type\":\"").text(a.type).text("\"");
  r.append_to(out);
  if (!a.min.empty()) {
    put_floats(out, ",\"min\":", a.min);
    put_floats(out, ",\"max\":", a.max);
  }
  out += '}';
}

void put_view(std::string& out, const BufferView& v) {
  Record r;
  r.text("{\"buffer\":0,\"byteOffset\":").number(int64_t(v.offset));
  r.text(",\"byteLength\":").number(int64_t(v.length));
  if (v.target) r.text(",\"target\":").number(v.target);
  r.text("}").append_to(out);
}

void put_animation(std::string& out, const AnimationEntry& a) {
  out += "{\"name\":";
  put_string(out, a.name);
  Record r;
  r.text(",\"channels\":[");
  for (size_t i = 0; i < a.channels.size(); ++i) {
    r.text(i ? ",{\"sampler\":" : "{\"sampler\":").number(int64_t(i));
    r.text(",\"target\":{\"node\":").number(a.channels[i].node);
    r.text(",\"path\":\"").text(a.channels[i].path).text("\"}}").append_to(out);
  }
  r.text("],\"samplers\":[");
  for (size_t i = 0; i < a.channels.size(); ++i) {
    r.text(i ? ",{\"input\":" : "{\"input\":").number(a.channels[i].input);
    r.text(",\"interpolation\":\"LINEAR\",\"output\":").number(a.channels[i].output);
    r.text("}").append_to(out);
  }
  r.text("]").append_to(out);
  if (!a.extras.empty()) {
    out += ",\"extras\":";
    out += a.extras;
  }
  out += '}';
}

template <typename Separate, typename T, typename Put>
void put_list(std::string& out, Separate& separate, const char* key, const std::vector<T>& items,
              Put put) {
  if (items.empty()) return;
  separate();
  out += key;
  out += '[';
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += ',';
    put(out, items[i]);
  }
  out += ']';
}

void newline(std::string& out, int depth, int indent) {
  out += '\n';
  out.append(size_t(depth * indent), ' ');
}

} // namespace

void append_document_json(const Document& doc, std::string& out, size_t room_after) {
  const std::string root = dump(doc.root);
  out.reserve(out.size() + root.size() + doc.accessors.size() * 96 + doc.views.size() * 64 +
              doc.animations.size() * 64 * 112 + room_after);
  out.append(root, 0, root.size() - 1); // not the closing brace: the lists follow
  const bool empty_root = root.size() == 2;
  auto separate = [&, first = empty_root]() mutable {
    if (!first) out += ',';
    first = false;
  };
  for (const TextMember& member : doc.text_members) {
    separate();
    put_string(out, member.key);
    out += ':';
    out += member.json;
  }
  put_list(out, separate, "\"accessors\":", doc.accessors, put_accessor);
  put_list(out, separate, "\"bufferViews\":", doc.views, put_view);
  put_list(out, separate, "\"animations\":", doc.animations, put_animation);
  out += '}';
}

std::string document_json(const Document& doc) {
  std::string out;
  append_document_json(doc, out, 0);
  return out;
}

std::string indented_json(std::string_view compact, int indent) {
  std::string out;
  out.reserve(compact.size() * 2);
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < compact.size(); ++i) {
    const char c = compact[i];
    out += c;
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      const char next = i + 1 < compact.size() ? compact[i + 1] : '\0';
      if (next == '}' || next == ']') { // empty: "{}" and "[]" stay on one line
        out += next;
        ++i;
      } else {
        newline(out, ++depth, indent);
      }
    } else if (c == ',') {
      newline(out, depth, indent);
    } else if (c == ':') {
      out += ' ';
    } else if (c == '}' || c == ']') {
      out.pop_back();
      newline(out, --depth, indent);
      out += c;
    }
  }
  return out;
}

} // namespace gb::gltf
