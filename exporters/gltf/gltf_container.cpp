#include "exporters/gltf/gltf_container.h"

#include "core/files.h"

#include <cstdio>
#include <string>

namespace gb::gltf {
namespace {

// JSON text; names from old models may hold bytes that are not UTF-8, which are replaced
// rather than failing the export.
std::string dump(const Json& json, int indent) {
  return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

void put_u32(std::string& out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(char((value >> (8 * i)) & 0xff));
}

// Percent-encodes everything but unreserved URI characters (RFC 3986).
std::string uri_encode(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                 c == '-' || c == '_' || c == '.' || c == '~';
    if (plain) {
      out.push_back(char(c));
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

void set_buffer(Document& doc, const std::string* uri) {
  if (doc.bin.empty()) return;
  Json buffer = Json::object();
  buffer["byteLength"] = doc.bin.size();
  if (uri) buffer["uri"] = *uri;
  doc.root["buffers"] = Json::array({std::move(buffer)});
}

} // namespace

void write_glb(Document& doc, const std::filesystem::path& output) {
  for (size_t i = 0; i < doc.images.size(); ++i) {
    Json& image = doc.root["images"][i];
    image["bufferView"] = add_buffer_view(doc, doc.images[i].png, 0);
    image["mimeType"] = "image/png";
  }
  set_buffer(doc, nullptr);
  std::string json = dump(doc.root, -1);
  json.resize((json.size() + 3) & ~size_t(3), ' ');
  std::string bin(doc.bin.begin(), doc.bin.end());
  bin.resize((bin.size() + 3) & ~size_t(3), '\0');
  std::string out = "glTF";
  put_u32(out, 2);
  put_u32(out, uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put_u32(out, uint32_t(json.size()));
  out += "JSON";
  out += json;
  if (!bin.empty()) {
    put_u32(out, uint32_t(bin.size()));
    out += std::string("BIN\0", 4);
    out += bin;
  }
  write_file_atomic(output, out);
}

void write_gltf_files(Document& doc, const std::filesystem::path& output) {
  const std::string stem = output.stem().string();
  const std::filesystem::path folder = output.parent_path();
  for (size_t i = 0; i < doc.images.size(); ++i) {
    const std::string file = stem + "_" + std::to_string(i) + "_" + doc.images[i].file_name;
    doc.root["images"][i]["uri"] = uri_encode(file);
    write_file_atomic(folder / file,
                      std::string(doc.images[i].png.begin(), doc.images[i].png.end()));
  }
  const std::string bin_name = stem + ".bin";
  const std::string bin_uri = uri_encode(bin_name);
  set_buffer(doc, &bin_uri);
  if (!doc.bin.empty())
    write_file_atomic(folder / bin_name, std::string(doc.bin.begin(), doc.bin.end()));
  write_file_atomic(output, dump(doc.root, 2) + "\n");
}

} // namespace gb::gltf
