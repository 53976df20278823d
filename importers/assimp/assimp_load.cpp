// Assimp run over our own file access: the model's bytes from memory, companions (.mtl, .bin)
// found below the model's folder ignoring case, nothing at all when reading from memory.
#include "importers/assimp/assimp_internal.h"

#include "core/error.h"
#include "core/files.h"
#include "core/outside_files.h"
#include "core/strings.h"
#include "importers/assimp/fbx_binary_check.h"

#include <optional>

#include <assimp/IOSystem.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>

namespace gb::assimp_in {
namespace {

namespace fs = std::filesystem;

// A stream over bytes it owns (the base class only points at them).
struct OwnedBytes {
  std::string bytes;
};
class OwnedStream : private OwnedBytes, public Assimp::MemoryIOStream {
public:
  explicit OwnedStream(std::string data)
      : OwnedBytes{std::move(data)}, Assimp::MemoryIOStream(
                                         reinterpret_cast<const uint8_t*>(bytes.data()),
                                         bytes.size()) {}
};

class ModelFiles : public Assimp::IOSystem {
public:
  ModelFiles(std::string name, std::string bytes, const Context& ctx)
      : name_(std::move(name)), bytes_(std::move(bytes)), folder_(ctx.folder),
        external_(ctx.external_files), ctx_(ctx) {}

  bool Exists(const char* path) const override { return path == name_ || locate(path).has_value(); }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    if (std::string(mode).find_first_of("wa+") != std::string::npos) return nullptr;
    // The model itself is served in place: Assimp opens it more than once.
    if (path == name_)
      return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(bytes_.data()),
                                        bytes_.size());
    const std::optional<fs::path> found = locate(path);
    if (!found) return nullptr;
    try {
      return new OwnedStream(utf8_from_utf16(read_file(*found)));
    } catch (const Error&) {
      return nullptr; // Assimp reports the companion as missing
    }
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

private:
  // Assimp names a companion by joining the model's folder and the reference.
  std::optional<fs::path> locate(const std::string& path) const {
    if (!external_) return std::nullopt;
    std::string relative = normalize_separators(path);
    std::string prefix = normalize_separators(folder_.string());
    if (!prefix.empty() && prefix.back() != '/') prefix += '/';
    if (relative.rfind(prefix, 0) == 0) relative.erase(0, prefix.size());
    std::optional<fs::path> found = find_file_ignore_case(folder_, relative);
    std::error_code ec;
    if (found && !fs::is_regular_file(*found, ec)) return std::nullopt;
    if (found && !ctx_.allow_outside && !lies_inside(*found, folder_)) {
      ctx_.refused_outside.insert(relative);
      return std::nullopt;
    }
    return found;
  }

  std::string name_;
  std::string bytes_;
  fs::path folder_;
  bool external_;
  const Context& ctx_;
};

void append_utf8(std::string& out, uint32_t code) {
  if (code < 0x80) {
    out += char(code);
  } else if (code < 0x800) {
    out += char(0xC0 | (code >> 6));
    out += char(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += char(0xE0 | (code >> 12));
    out += char(0x80 | ((code >> 6) & 0x3F));
    out += char(0x80 | (code & 0x3F));
  } else {
    out += char(0xF0 | (code >> 18));
    out += char(0x80 | ((code >> 12) & 0x3F));
    out += char(0x80 | ((code >> 6) & 0x3F));
    out += char(0x80 | (code & 0x3F));
  }
}

} // namespace

std::string utf8_from_utf16(std::string bytes) {
  if (bytes.size() < 2) return bytes;
  const auto b0 = uint8_t(bytes[0]), b1 = uint8_t(bytes[1]);
  const bool big = b0 == 0xFE && b1 == 0xFF, little = b0 == 0xFF && b1 == 0xFE;
  if (!big && !little) return bytes;
  auto unit = [&](size_t i) {
    const auto hi = uint8_t(bytes[big ? i : i + 1]), lo = uint8_t(bytes[big ? i + 1 : i]);
    return uint32_t(hi << 8 | lo);
  };
  std::string out;
  out.reserve(bytes.size() / 2);
  for (size_t i = 2; i + 1 < bytes.size(); i += 2) {
    uint32_t code = unit(i);
    if (code >= 0xD800 && code < 0xDC00 && i + 3 < bytes.size()) {
      const uint32_t low = unit(i + 2);
      if (low >= 0xDC00 && low < 0xE000) {
        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
        i += 2;
      }
    }
    append_utf8(out, code);
  }
  return out;
}

const aiScene* read_with_assimp(Assimp::Importer& importer, const std::string& bytes,
                                const std::string& name, const Context& ctx) {
  // One node per FBX model instead of a chain of "$AssimpFbx$" pivot helpers, so that bones
  // are the artist's nodes (the pivots are baked into the node transforms and the keys).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  importer.SetIOHandler(new ModelFiles(name, bytes, ctx));
  const unsigned steps = aiProcess_Triangulate | aiProcess_SortByPType |
                         aiProcess_GenSmoothNormals | aiProcess_ValidateDataStructure;
  return importer.ReadFile(name, steps);
}

const aiScene* load_scene(Assimp::Importer& importer, std::string bytes, const std::string& name,
                          Context& ctx) {
  bytes = utf8_from_utf16(std::move(bytes));
  // Editors of the studiomdl era start text with a UTF-8 byte order mark; Assimp's OBJ parser
  // would read it as part of the first statement.
  if (bytes.starts_with("\xEF\xBB\xBF")) bytes.erase(0, 3);
  const bool ascii_fbx = to_lower_ascii(fs::path(name).extension().string()) == ".fbx";
  const std::string problem = is_binary_fbx(bytes) ? binary_fbx_problem(bytes)
                              : ascii_fbx          ? ascii_fbx_problem(bytes)
                                                   : std::string();
  if (!problem.empty()) ctx.fail(problem);
  check_assimp_reads_it(bytes, name, ctx);
  const aiScene* scene = nullptr;
  try {
    scene = read_with_assimp(importer, bytes, name, ctx);
  } catch (const std::exception& e) {
    ctx.fail(std::string("Assimp failed: ") + e.what());
  }
  if (!scene) ctx.fail(std::string("Assimp cannot read it: ") + importer.GetErrorString());
  if (scene->mNumMeshes == 0 || !scene->mRootNode) ctx.fail("no meshes");
  for (const std::string& reference : ctx.refused_outside)
    ctx.warn(outside_reference_text(reference));
  return scene;
}

void Context::warn(const std::string& text) {
  warnings.push_back(file + ": " + text);
}

void Context::warn_once(const std::string& key, const std::string& text) {
  if (warned.insert(key).second) warn(text);
}

void Context::fail(const std::string& what) const {
  fail_in_file(file, what);
}

} // namespace gb::assimp_in
