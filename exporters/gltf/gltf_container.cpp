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

size_t aligned(size_t size) {
  return (size + 3) & ~size_t(3);
}

void set_buffer(Document& doc, size_t length, const std::string* uri) {
  if (length == 0) return;
  Json buffer = Json::object();
  buffer["byteLength"] = length;
  if (uri) buffer["uri"] = *uri;
  doc.root["buffers"] = Json::array({std::move(buffer)});
}

// Buffer views for the PNGs after the buffer's own bytes (4-byte aligned, as add_buffer_view
// places them): the PNGs then go from their encoder straight into the file instead of being
// copied into the buffer first. Returns the buffer's whole length.
size_t place_images(Document& doc) {
  size_t end = doc.bin.size();
  for (size_t i = 0; i < doc.images.size(); ++i) {
    end = aligned(end);
    doc.views.push_back(BufferView{end, doc.images[i].png.size(), 0});
    Json& image = doc.root["images"][i];
    image["bufferView"] = doc.views.size() - 1;
    image["mimeType"] = "image/png";
    end += doc.images[i].png.size();
  }
  return end;
}

void append_bytes(std::string& out, std::span<const uint8_t> bytes) {
  out.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

} // namespace

void write_glb(Document& doc, const std::filesystem::path& output) {
  const size_t buffer_length = place_images(doc);
  set_buffer(doc, buffer_length, nullptr);
  const size_t bin_size = aligned(buffer_length);
  std::string out(20, '\0'); // file header and JSON chunk header, filled in below
  append_document_json(doc, out, 3 + 8 + bin_size);
  out.resize(20 + aligned(out.size() - 20), ' ');
  const size_t json_size = out.size() - 20;
  if (bin_size != 0) {
    put_u32(out, uint32_t(bin_size));
    out.append("BIN\0", 4);
    const size_t start = out.size();
    append_bytes(out, doc.bin);
    for (const ImageFile& image : doc.images) {
      out.resize(start + aligned(out.size() - start), '\0');
      append_bytes(out, image.png);
    }
    out.resize(start + bin_size, '\0');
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
  set_buffer(doc, doc.bin.size(), &bin_uri);
  if (!doc.bin.empty())
    write_file_atomic(
        folder / bin_name,
        std::string_view(reinterpret_cast<const char*>(doc.bin.data()), doc.bin.size()));
  write_file_atomic(output, indented_json(document_json(doc), 2) + "\n");
}

} // namespace gb::gltf
