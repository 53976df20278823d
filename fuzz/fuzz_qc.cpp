// libFuzzer target: the QC reader on arbitrary bytes, with a small in-memory file system (one
// reference SMD, one animation SMD, one BMP and an include) so that commands reach the loaders.
#include "core/error.h"
#include "core/file_source.h"
#include "importers/qc/qc_reader.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace {

const char* const kReference = "version 1\nnodes\n0 \"root\" -1\nend\nskeleton\ntime 0\n"
                               "0 0 0 0 0 0 0\nend\ntriangles\nskin.bmp\n"
                               "0 0 0 0 0 0 1 0 0\n0 1 0 0 0 0 1 1 0\n0 0 1 0 0 0 1 0 1\nend\n";
const char* const kAnimation = "version 1\nnodes\n0 \"root\" -1\nend\nskeleton\ntime 0\n"
                               "0 0 0 0 0 0 0\ntime 1\n0 1 0 0 0 0 0\nend\n";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gb::MemoryFileSource files;
  files.add("m/model.qc", std::string(reinterpret_cast<const char*>(data), size));
  files.add("m/ref.smd", kReference);
  files.add("m/walk.smd", kAnimation);
  files.add("m/inc.qci", "$sequence idle walk loop\n");
  files.add("m/self.qci", "$include self.qci\n");
  gb::QcReadOptions options;
  options.files = &files;
  options.load_textures = false;
  try {
    gb::read_qc("m/model.qc", options);
  } catch (const gb::Error&) {
  }
  return 0;
}
