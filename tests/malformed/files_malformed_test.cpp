// Files that are no files, and files too big to read whole (issue #12): a FIFO, a character
// device (a link to /dev/zero) or a folder where a file is expected blocked forever or printed
// std::bad_alloc without a name; a 2 GB sparse .mdl or .smd was read whole (seconds, gigabytes)
// before its kind was checked. Each must now be refused at once, naming the file, with status
// 1 and nothing written. Every run has a time limit, so a hang fails.
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sys/stat.h>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

constexpr const char* kTimeLimit = "timeout -k 5 20 ";

RunResult run_limited(const std::string& arguments, const std::string& before = "") {
  return run_shell(before + kTimeLimit + quoted(cli_path().string()) + " " + arguments);
}

bool is_empty_folder(const fs::path& dir) {
  return !fs::exists(dir) || fs::directory_iterator(dir) == fs::directory_iterator();
}

// Status 1, the message names `file` and says `words`, nothing written into `out`.
void expect_refused(const std::string& label, const std::string& arguments, const std::string& file,
                    const std::string& words, const fs::path& out, const std::string& before = "") {
  SCOPED_TRACE(label);
  const RunResult run = run_limited(arguments, before);
  EXPECT_NE(run.exit_code, 124) << "hung";
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find(fs::path(file).filename().string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(words), std::string::npos) << "no '" << words << "': " << run.output;
  EXPECT_TRUE(is_empty_folder(out)) << "something was written into " << out;
}

void make_fifo(const fs::path& path) {
  fs::create_directories(path.parent_path());
  ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0) << path;
}

const char* const kInputKinds[] = {".glb", ".gltf", ".obj", ".fbx", ".mdl", ".smd", ".qc", ".bmp"};

std::string output_for(const std::string& ext) {
  return ext == ".mdl" ? "x.glb" : "x.mdl";
}

void expect_info_and_convert_refused(const std::string& label, const fs::path& input,
                                     const std::string& words, const fs::path& out) {
  const std::string ext = input.extension().string();
  expect_refused(label + " info", "info " + quoted(input.string()), input.string(), words, out);
  expect_refused(label + " convert",
                 "convert " + quoted(input.string()) + " " +
                     quoted((out / output_for(ext)).string()),
                 input.string(), words, out);
}

TEST(MalformedFiles, FifoInputIsRefusedUnopened) {
  for (const std::string ext : kInputKinds) {
    const CaseDirs dirs = case_dirs("files/fifo_" + ext.substr(1));
    make_fifo(dirs.in / ("pipe" + ext));
    expect_info_and_convert_refused("fifo " + ext, dirs.in / ("pipe" + ext),
                                    "not a regular file (a FIFO)", dirs.out);
  }
}

TEST(MalformedFiles, CharacterDeviceInputIsRefused) {
  for (const std::string ext : kInputKinds) {
    const CaseDirs dirs = case_dirs("files/device_" + ext.substr(1));
    fs::create_symlink("/dev/zero", dirs.in / ("zero" + ext));
    expect_info_and_convert_refused("device " + ext, dirs.in / ("zero" + ext),
                                    "not a regular file (a character device)", dirs.out);
  }
}

TEST(MalformedFiles, FolderInputIsRefused) {
  for (const std::string ext : kInputKinds) {
    const CaseDirs dirs = case_dirs("files/folder_" + ext.substr(1));
    fs::create_directories(dirs.in / ("d" + ext));
    expect_info_and_convert_refused("folder " + ext, dirs.in / ("d" + ext), "is a folder",
                                    dirs.out);
  }
}

// The crate's QC with one of the files it pulls in replaced by `make` (a FIFO, a device...).
void expect_crate_part_refused(const std::string& label, const std::string& part,
                               const std::function<void(const fs::path&)>& make,
                               const std::string& words, const std::string& qc_tail = "") {
  const CaseDirs dirs = case_dirs("files/qc_" + label);
  fs::copy(source_dir() / "fixtures/crate", dirs.in, fs::copy_options::recursive);
  if (!qc_tail.empty()) {
    std::ofstream(dirs.in / "crate.qc", std::ios::app) << qc_tail;
  }
  fs::remove(dirs.in / part);
  make(dirs.in / part);
  const std::string qc = quoted((dirs.in / "crate.qc").string());
  expect_refused(label + " compile",
                 "compile " + qc + " -o " + quoted((dirs.out / "c.mdl").string()), part, words,
                 dirs.out);
  expect_refused(label + " info", "info " + qc, part, words, dirs.out);
}

TEST(MalformedFiles, QcPartsThatAreNoFilesAreRefused) {
  expect_crate_part_refused("smd_fifo", "crate_ref.smd", make_fifo, "not a regular file (a FIFO)");
  expect_crate_part_refused(
      "smd_device", "crate_idle.smd", [](const fs::path& p) { fs::create_symlink("/dev/zero", p); },
      "not a regular file (a character device)");
  expect_crate_part_refused(
      "bmp_folder", "crate.bmp", [](const fs::path& p) { fs::create_directories(p); },
      "is a folder");
  expect_crate_part_refused("include_fifo", "extra.qci", make_fifo, "not a regular file (a FIFO)",
                            "\n$include \"extra.qci\"\n");
}

// The Blender character as .gltf with its .bin and PNG beside it, `part` replaced by `make`.
fs::path character_with(const CaseDirs& dirs, const std::string& part,
                        const std::function<void(const fs::path&)>& make) {
  for (const char* name :
       {"character_separate.gltf", "character_separate.bin", "character_skin.png"})
    fs::copy_file(source_dir() / "fixtures/blender" / name, dirs.in / name);
  fs::remove(dirs.in / part);
  make(dirs.in / part);
  return dirs.in / "character_separate.gltf";
}

TEST(MalformedFiles, GltfImageThatIsAFifoOnlyCostsTheTexture) {
  const CaseDirs dirs = case_dirs("files/gltf_image_fifo");
  const fs::path gltf = character_with(dirs, "character_skin.png", make_fifo);
  const RunResult run =
      run_limited("convert " + quoted(gltf.string()) + " " + quoted((dirs.out / "c.mdl").string()));
  EXPECT_NE(run.exit_code, 124) << "hung";
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("not a regular file (a FIFO)"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::is_regular_file(dirs.out / "c.mdl"));
}

TEST(MalformedFiles, GltfBufferThatIsNoFileIsRefused) {
  const CaseDirs dirs = case_dirs("files/gltf_buffer_fifo");
  const fs::path gltf = character_with(dirs, "character_separate.bin", make_fifo);
  expect_info_and_convert_refused("buffer fifo", gltf, "not a regular file (a FIFO)", dirs.out);
  const CaseDirs folder = case_dirs("files/gltf_buffer_folder");
  const fs::path other = character_with(folder, "character_separate.bin",
                                        [](const fs::path& p) { fs::create_directories(p); });
  expect_info_and_convert_refused("buffer folder", other, "is a folder", folder.out);
}

// A file of `size` bytes that costs no disk: `start`, then a hole.
void write_sparse(const fs::path& path, const std::string& start, uintmax_t size) {
  write_bytes(path, start);
  fs::resize_file(path, size);
}

constexpr uintmax_t k2GB = uintmax_t(2) << 30;

// `line` repeated past the first 4 KiB a kind check reads: text as far as it looks.
std::string text_head(const std::string& first, const std::string& line) {
  std::string text = first;
  while (text.size() <= 4096) text += line;
  return text;
}

TEST(MalformedFiles, HugeSmdIsRefusedBySizeBeforeItIsRead) {
  const CaseDirs dirs = case_dirs("files/huge_smd");
  const fs::path smd = dirs.in / "huge.smd";
  write_sparse(smd, text_head("version 1\nnodes\n", "// padding\n"), k2GB);
  expect_info_and_convert_refused("2 GB smd", smd, "more than the input size limit", dirs.out);
  // Its version line, then zeros: no text, told from the first bytes.
  const fs::path binary = dirs.in / "binary.smd";
  write_sparse(binary, "version 1\nnodes\n", k2GB);
  expect_info_and_convert_refused("2 GB smd of zeros after its first line", binary,
                                  "binary.smd: byte 16: binary data", dirs.out);
  // Zeros: no SMD at all, told from the first line before the size.
  const fs::path zeros = dirs.in / "zeros.smd";
  write_sparse(zeros, "", k2GB);
  expect_info_and_convert_refused("2 GB of zeros", zeros, "zeros.smd:1:1: expected 'version 1'",
                                  dirs.out);
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

TEST(MalformedFiles, HugeMdlOfZerosIsToldItIsNoModelFromItsFirstBytes) {
  const CaseDirs dirs = case_dirs("files/huge_mdl");
  const fs::path mdl = dirs.in / "zeros.mdl";
  write_sparse(mdl, "", k2GB);
  // With 1.5 GB of address space a whole-file read cannot even start: only a reader that
  // looks at the first bytes first gets to say what is wrong (the sanitizer's shadow memory
  // needs more, so there the limit is left out and the time limit alone stands).
  const std::string limit = kAddressSanitizer ? "" : "ulimit -v 1500000; ";
  expect_refused("2 GB mdl", "info " + quoted(mdl.string()), mdl.string(), "zeros.mdl: byte 0",
                 dirs.out, limit);
  expect_refused("2 GB mdl convert",
                 "convert " + quoted(mdl.string()) + " " + quoted((dirs.out / "z.glb").string()),
                 mdl.string(), "not a GoldSrc studio model", dirs.out, limit);
}

TEST(MalformedFiles, MaxInputSizeRefusesLargerFiles) {
  const CaseDirs dirs = case_dirs("files/max_input_size");
  fs::copy(source_dir() / "fixtures/crate", dirs.in, fs::copy_options::recursive);
  const std::string qc = quoted((dirs.in / "crate.qc").string());
  expect_refused("compile",
                 "compile " + qc + " --max-input-size 100 -o " +
                     quoted((dirs.out / "c.mdl").string()),
                 "crate.qc", "more than the input size limit of 100 bytes", dirs.out);
  // An SMD the QC pulls in is held to the same limit.
  const uintmax_t qc_size = fs::file_size(dirs.in / "crate.qc");
  expect_refused("compile smd",
                 "compile " + qc + " --max-input-size " + std::to_string(qc_size) + " -o " +
                     quoted((dirs.out / "c.mdl").string()),
                 ".smd", "more than the input size limit", dirs.out);
  const RunResult help = run_limited("convert --help");
  EXPECT_NE(help.output.find("--max-input-size"), std::string::npos) << help.output;
}

// A 2 GB file of zeros of every kind is told it is no file of its kind from its first bytes,
// naming the byte, not read and not refused by its size (the limit alone said nothing of
// what was wrong, and a file under it was read whole: 40 s and 3 GB for a 1 GB .fbx).
TEST(MalformedFiles, EveryKindIsToldFromItsFirstBytesBeforeItsSize) {
  const std::pair<const char*, const char*> kinds[] = {
      {".glb", "zeros.glb: byte 0: not a binary glTF"},
      {".gltf", "zeros.gltf: byte 0: not glTF JSON"},
      {".bmp", "zeros.bmp: byte 0: not a BMP file"},
      {".fbx", "zeros.fbx: byte 0: binary data, not text"},
      {".obj", "zeros.obj: byte 0: binary data, not text"},
      {".qc", "zeros.qc: byte 0: binary data, not text"},
      {".smd", "zeros.smd:1:1: expected 'version 1'"},
      {".mdl", "zeros.mdl: byte 0: ident"}};
  const std::string limit = kAddressSanitizer ? "" : "ulimit -v 1500000; ";
  for (const auto& [ext, words] : kinds) {
    const CaseDirs dirs = case_dirs(std::string("files/zeros_") + (ext + 1));
    const fs::path input = dirs.in / (std::string("zeros") + ext);
    write_sparse(input, "", k2GB);
    expect_refused(std::string(ext) + " info", "info " + quoted(input.string()), input.string(),
                   words, dirs.out, limit);
    expect_refused(std::string(ext) + " convert",
                   "convert " + quoted(input.string()) + " " +
                       quoted((dirs.out / output_for(ext)).string()),
                   input.string(), words, dirs.out, limit);
  }
}

// What a file of each kind starts with when only its size is wrong: a header that fits a
// file of that size, or text past the first 4 KiB.
std::string valid_start(const std::string& ext, uintmax_t size) {
  std::string head;
  if (ext == ".glb") {
    head = "glTF";
    put32(head, 2);
    put32(head, uint32_t(size));
  } else if (ext == ".bmp") {
    head = std::string("BM\0\0\0\0\0\0\0\0", 10);
    put32(head, 54 + 1024);
    put32(head, 40);
    for (uint32_t value : {8u, 8u}) put32(head, value);
    head += std::string("\x01\x00\x08\x00", 4);
  } else if (ext == ".fbx") {
    head = std::string("Kaydara FBX Binary  \0\x1a\0", 23);
    put32(head, 7400);
    put32(head, 27 + 13); // the first record ends inside the file
  } else if (ext == ".mdl") {
    head = std::string("IDST\x0a\0\0\0", 8) + std::string(64, '\0');
    put32(head, uint32_t(size)); // length, at byte 72
  } else if (ext == ".gltf") {
    head = text_head("{", " ");
  } else if (ext == ".obj") {
    head = text_head("", "v 0 0 0\n");
  } else if (ext == ".qc") {
    head = text_head("", "// padding\n");
  }
  return head;
}

// Past the first bytes, each kind has its own size limit (core/input_limits.h): a 300 MB BMP
// with the header of an 8 x 8 texture was read whole (it is no Half-Life texture), as was
// every file up to 1 GiB.
TEST(MalformedFiles, EachKindHasItsOwnSizeLimit) {
  const std::pair<const char*, const char*> kinds[] = {
      {".glb", "1073741824 bytes for a .glb file"}, {".gltf", "1073741824 bytes for a .gltf file"},
      {".bmp", "269484032 bytes for a .bmp file"},  {".fbx", "1073741824 bytes for a .fbx file"},
      {".obj", "1073741824 bytes for a .obj file"}, {".qc", "67108864 bytes for a .qc file"},
      {".mdl", "268435456 bytes for a .mdl file"}};
  for (const auto& [ext, words] : kinds) {
    const CaseDirs dirs = case_dirs(std::string("files/limit_") + (ext + 1));
    const fs::path input = dirs.in / (std::string("big") + ext);
    write_sparse(input, valid_start(ext, k2GB), k2GB);
    expect_info_and_convert_refused(ext, input, words, dirs.out);
  }
  const CaseDirs dirs = case_dirs("files/limit_bmp_300mb");
  const uintmax_t size = uintmax_t(300) << 20;
  const fs::path bmp = dirs.in / "big.bmp";
  write_sparse(bmp, valid_start(".bmp", size), size);
  expect_refused("300 MB bmp", "info " + quoted(bmp.string()), bmp.string(),
                 "more than the input size limit of 269484032 bytes for a .bmp file", dirs.out);
  const RunResult help = run_limited("info --help");
  EXPECT_NE(help.output.find(".bmp .png .jpg .jpeg .tga 257 MiB"), std::string::npos)
      << help.output;
}

// The files a model pulls in get the same check before they are read whole: an SMD, a BMP
// and an $include of a QC, an image of a glTF.
TEST(MalformedFiles, FilesAModelPullsInAreToldFromTheirFirstBytes) {
  const auto zeros = [](const fs::path& p) { write_sparse(p, "", k2GB); };
  expect_crate_part_refused("smd_zeros", "crate_ref.smd", zeros,
                            "crate_ref.smd:1:1: expected 'version 1'");
  expect_crate_part_refused("bmp_zeros", "crate.bmp", zeros, "crate.bmp: byte 0: not a BMP file");
  expect_crate_part_refused("include_zeros", "extra.qci", zeros, "extra.qci: byte 0: binary data",
                            "\n$include \"extra.qci\"\n");
  const CaseDirs dirs = case_dirs("files/gltf_image_zeros");
  const fs::path gltf = character_with(dirs, "character_skin.png", zeros);
  const RunResult run =
      run_limited("convert " + quoted(gltf.string()) + " " + quoted((dirs.out / "c.mdl").string()));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("character_skin.png : not a PNG or JPEG image"), std::string::npos)
      << run.output;
}

} // namespace
