#include "exporters/gltf/gltf_container.h"

#include "core/files.h"
#include "exporters/gltf/gltf_json_text.h"

#include <cstdio>
#include <string>

namespace gb::gltf {
namespace {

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
  const size_t bin_size = (doc.bin.size() + 3) & ~size_t(3);
  std::string out(20, '\0'); // file header and JSON chunk header, filled in below
  append_document_json(doc, out, 3 + 8 + bin_size);
  out.resize(20 + ((out.size() - 20 + 3) & ~size_t(3)), ' ');
  const size_t json_size = out.size() - 20;
  if (bin_size != 0) {
    put_u32(out, uint32_t(bin_size));
    out.append("BIN\0", 4);
    out.append(reinterpret_cast<const char*>(doc.bin.data()), doc.bin.size());
    out.resize(out.size() + (bin_size - doc.bin.size()), '\0');
  }
  std::string header = "glTF";
  put_u32(header, 2);
  put_u32(header, uint32_t(out.size()));
  put_u32(header, uint32_t(json_size));
  header += "JSON";
  out.replace(0, header.size(), header);
  write_file_atomic(output, out);
}

void write_gltf_files(Document& doc, const std::filesystem::path& output) {
  const std::string stem = output.stem().string();
  const std::filesystem::path folder = output.parent_path();
  for (size_t i = 0; i < doc.images.size(); ++i) {
    const std::string file = stem + "_" + std::to_string(i) + "_" + doc.images[i].file_name;
    doc.root["images"][i]["uri"] = uri_encode(file);
    const std::vector<uint8_t>& png = doc.images[i].png;
    write_file_atomic(folder / file,
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  }
  const std::string bin_name = stem + ".bin";
  const std::string bin_uri = uri_encode(bin_name);
  set_buffer(doc, &bin_uri);
  if (!doc.bin.empty())
    write_file_atomic(
        folder / bin_name,
        std::string_view(reinterpret_cast<const char*>(doc.bin.data()), doc.bin.size()));
  write_file_atomic(output, indented_json(document_json(doc), 2) + "\n");
}

} // namespace gb::gltf
