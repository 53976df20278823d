// libFuzzer target: the QC reader on arbitrary bytes. The file system answers every name the
// QC asks for, so that real QCs (the seeds) reach their commands and the SMD/BMP loaders:
// *.qci / *.qc includes get part 2 of the input (or the QC itself, so self-inclusion is
// reached), *.smd part 3 (or a small valid SMD), *.bmp part 4 (or a small valid BMP); parts
// are separated by "IDSPLIT!". Names containing "missing" are absent. Only gb::Error may
// come out.
#include "core/error.h"
#include "core/file_source.h"
#include "core/files.h"
#include "core/strings.h"
#include "importers/qc/qc_reader.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace {

const char* const kSmd = "version 1\nnodes\n0 \"root\" -1\n1 \"Bip01\" 0\nend\nskeleton\ntime 0\n"
                         "0 0 0 0 0 0 0\n1 0 0 1 0 0 0\ntime 1\n0 1 0 0 0 0 0\n1 0 0 1 0 0 0\n"
                         "end\ntriangles\nskin.bmp\n0 0 0 0 0 0 1 0 0\n1 0 1 0 0 0 1 1 0\n"
                         "0 0 0 1 0 0 1 0 1\nend\n";

// A 2x2 8-bit BMP with a grey palette.
std::string tiny_bmp() {
  std::string bmp = "BM";
  auto put32 = [&bmp](uint32_t v) {
    for (int i = 0; i < 4; ++i) bmp += char((v >> (8 * i)) & 0xff);
  };
  auto put16 = [&bmp](uint16_t v) { bmp += char(v & 0xff), bmp += char(v >> 8); };
  put32(14 + 40 + 1024 + 8), put32(0), put32(14 + 40 + 1024);
  put32(40), put32(2), put32(2), put16(1), put16(8), put32(0), put32(8), put32(0), put32(0);
  put32(256), put32(0);
  for (int i = 0; i < 256; ++i) bmp += std::string{char(i), char(i), char(i), 0};
  bmp += std::string("\x01\x02\0\0\x03\x04\0\0", 8);
  return bmp;
}

std::vector<std::string> split_parts(std::string input) {
  std::vector<std::string> parts;
  const std::string marker = "IDSPLIT!";
  for (size_t at = input.find(marker); at != std::string::npos; at = input.find(marker)) {
    parts.push_back(input.substr(0, at));
    input.erase(0, at + marker.size());
  }
  parts.push_back(input);
  return parts;
}

class AnswerEverything final : public gb::FileSource {
public:
  explicit AnswerEverything(std::vector<std::string> parts) : parts_(std::move(parts)) {}
  std::optional<std::filesystem::path> find(const std::filesystem::path& base,
                                            std::string_view relative) const override {
    if (gb::contains_ignore_case(relative, "missing")) return std::nullopt;
    return base / gb::normalize_separators(relative);
  }
  std::string read(const std::filesystem::path& path) const override {
    const std::string ext = gb::to_lower_ascii(path.extension().string());
    if (ext == ".smd") return part(2, kSmd);
    if (ext == ".bmp") return part(3, bmp_);
    if (path == "m/model.qc") return parts_[0];
    return part(1, parts_[0]);
  }

private:
  std::string part(size_t index, const std::string& fallback) const {
    return index < parts_.size() ? parts_[index] : fallback;
  }
  std::vector<std::string> parts_;
  std::string bmp_ = tiny_bmp();
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  AnswerEverything files(split_parts(std::string(reinterpret_cast<const char*>(data), size)));
  gb::QcReadOptions options;
  options.files = &files;
  try {
    gb::read_qc("m/model.qc", options);
  } catch (const gb::Error&) {
  }
  return 0;
}
