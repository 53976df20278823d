// Palette PSNR and time of quantize_to_palette against pngquant --speed 1 --nofs on the same
// resized image, for every texture of the corpus's glTF/OBJ/FBX samples; and the 8-bit BMPs
// of the HL sources, which must come back exact (quantised at their own size: resizing
// makes new colours). See README.md for the figures and run.sh for the invocation.
//
//   palette_bench CORPUS TMP_DIR [RUNS]
#include "core/error.h"
#include "core/textures/image_compare.h"
#include "core/textures/palette.h"
#include "core/textures/resize.h"
#include "importers/bmp/bmp_reader.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/textures/test_images.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <time.h>

#include <OpenImageIO/imagebuf.h>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Texture {
  std::string label; // corpus-relative file, plus "#image" for embedded ones
  gb::Image rgba;
};

bool has_extension(const fs::path& path, std::initializer_list<const char*> extensions) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

std::vector<fs::path> files_below(const fs::path& corpus, const std::vector<std::string>& dirs,
                                  std::initializer_list<const char*> extensions) {
  std::vector<fs::path> out;
  for (const std::string& dir : dirs)
    for (const auto& entry : fs::recursive_directory_iterator(corpus / dir))
      if (entry.is_regular_file() && has_extension(entry.path(), extensions))
        out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Loose image files, and the images embedded in .glb files (decoded by our glTF reader).
std::vector<Texture> sample_textures(const fs::path& corpus) {
  std::vector<Texture> out;
  const std::vector<std::string> dirs = {"gltf", "obj", "fbx"};
  for (const fs::path& file : files_below(corpus, dirs, {".png", ".jpg", ".jpeg", ".tga"}))
    out.push_back({fs::relative(file, corpus).string(), gb::test::read_rgba(file)});
  for (const fs::path& file : files_below(corpus, dirs, {".glb"})) {
    const gb::Scene scene = gb::read_gltf(file);
    for (const gb::Image& image : scene.images)
      out.push_back({fs::relative(file, corpus).string() + "#" + image.name, image});
  }
  return out;
}

void write_png(const gb::Image& rgba, const fs::path& path) {
  OIIO::ImageSpec spec(rgba.width, rgba.height, 4, OIIO::TypeDesc::UINT8);
  // The texels are unassociated; without this OpenImageIO divides RGB by alpha on writing.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf buf(spec, const_cast<uint8_t*>(rgba.pixels.data()));
  if (!buf.write(path.string())) throw std::runtime_error(path.string() + ": " + buf.geterror());
}

struct Times {
  double wall_ms = 1e30; // best of the runs
  double cpu_ms = 1e30;  // best of the runs: this thread's CPU time plus that of children
};

double cpu_ms_now() {
  timespec thread{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &thread);
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
  return thread.tv_sec * 1e3 + thread.tv_nsec / 1e6 + ms(children.ru_utime) + ms(children.ru_stime);
}

// The machine is shared: the best of `runs` is the figure least disturbed by others.
Times best_of(int runs, const std::function<void()>& call) {
  Times best;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    const double cpu_start = cpu_ms_now();
    call();
    best.cpu_ms = std::min(best.cpu_ms, cpu_ms_now() - cpu_start);
    best.wall_ms = std::min(
        best.wall_ms, std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return best;
}

struct Measure {
  double ours_db = 0, pngquant_db = 0;
  Times ours, pngquant;
  int colors = 0;
  bool masked = false;
};

// pngquant on `rgba` written as PNG: its result decoded, and its run time.
gb::Image run_pngquant(const gb::Image& rgba, const fs::path& tmp, int runs, Times* times) {
  const fs::path in = tmp / "resized.png", out = tmp / "q.png";
  write_png(rgba, in);
  const std::string command =
      "pngquant --speed 1 --nofs 256 --force --output '" + out.string() + "' '" + in.string() + "'";
  *times = best_of(runs, [&] {
    if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  });
  return gb::test::read_rgba(out);
}

Measure measure(const gb::Image& rgba, const fs::path& tmp, int runs) {
  Measure m;
  gb::PaletteResult ours;
  m.ours = best_of(runs, [&] { ours = gb::quantize_to_palette(rgba); });
  m.colors = ours.colors;
  m.masked = ours.masked;
  m.ours_db = gb::psnr_rgb(rgba, gb::indexed_to_rgba(ours.image, ours.masked));
  m.pngquant_db = gb::psnr_rgb(rgba, run_pngquant(rgba, tmp, runs, &m.pngquant));
  return m;
}

std::string db_text(double db) {
  char text[32];
  std::snprintf(text, sizeof text, std::isinf(db) ? "exact" : "%.2f", db);
  return text;
}

// The corpus has no masked texture: the same ones with a disc (a quarter of the side across
// the centre) made transparent try the masked path, where ours gives 255 colours to opaque
// texels and pngquant is free to spend entries on the partial alpha of the disc's rim.
std::vector<Texture> with_disc_cut_out(std::vector<Texture> textures) {
  for (Texture& t : textures) {
    t.label += " (disc cut out)";
    const double radius = std::min(t.rgba.width, t.rgba.height) / 4.0;
    for (int y = 0; y < t.rgba.height; ++y)
      for (int x = 0; x < t.rgba.width; ++x)
        if (std::hypot(x + 0.5 - t.rgba.width / 2.0, y + 0.5 - t.rgba.height / 2.0) < radius)
          std::fill_n(&t.rgba.pixels[(size_t(y) * size_t(t.rgba.width) + size_t(x)) * 4], 4, 0);
  }
  return textures;
}

void sample_table(const std::vector<Texture>& textures, const fs::path& tmp, int runs) {
  std::printf("| texture | source | resized | colours | ours dB | pngquant dB | ours - pngquant | "
              "ours ms (cpu) | pngquant ms (cpu) | resize ms (cpu) |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  double worst = 1e30;
  std::string worst_label;
  for (const Texture& t : textures) {
    gb::Image resized;
    const Times resize = best_of(runs, [&] { resized = gb::resize_to_power_of_two(t.rgba); });
    const Measure m = measure(resized, tmp, runs);
    const double diff =
        std::isinf(m.ours_db) && std::isinf(m.pngquant_db) ? 0.0 : m.ours_db - m.pngquant_db;
    if (diff < worst) worst = diff, worst_label = t.label;
    std::printf("| %s | %dx%d | %dx%d | %d%s | %s | %s | %+.2f | %.0f (%.0f) | %.0f (%.0f) | %.0f "
                "(%.0f) |\n",
                t.label.c_str(), t.rgba.width, t.rgba.height, resized.width, resized.height,
                m.colors, m.masked ? " masked" : "", db_text(m.ours_db).c_str(),
                db_text(m.pngquant_db).c_str(), diff, m.ours.wall_ms, m.ours.cpu_ms,
                m.pngquant.wall_ms, m.pngquant.cpu_ms, resize.wall_ms, resize.cpu_ms);
  }
  std::printf("\nworst ours - pngquant: %+.2f dB (%s); goal >= -0.30 dB\n\n", worst,
              worst_label.c_str());
}

void bmp_summary(const fs::path& corpus, const fs::path& tmp, int runs) {
  int count = 0, ours_exact = 0, pngquant_exact = 0;
  Times ours{0, 0}, pngquant{0, 0}; // sums
  for (const fs::path& file : files_below(corpus, {"hl-sources"}, {".bmp"})) {
    const gb::Image bmp = gb::read_bmp(file);
    if (bmp.format != gb::PixelFormat::Indexed8) continue;
    const Measure m = measure(gb::indexed_to_rgba(bmp, false), tmp, runs);
    ++count;
    ours_exact += std::isinf(m.ours_db);
    pngquant_exact += std::isinf(m.pngquant_db);
    ours.wall_ms += m.ours.wall_ms, ours.cpu_ms += m.ours.cpu_ms;
    pngquant.wall_ms += m.pngquant.wall_ms, pngquant.cpu_ms += m.pngquant.cpu_ms;
    if (!std::isinf(m.ours_db))
      std::printf("NOT EXACT: %s %s dB\n", fs::relative(file, corpus).c_str(),
                  db_text(m.ours_db).c_str());
  }
  std::printf("8-bit BMPs of hl-sources (at their own size): %d; exact: ours %d, pngquant %d; "
              "total ms (cpu): ours %.0f (%.0f), pngquant %.0f (%.0f)\n",
              count, ours_exact, pngquant_exact, ours.wall_ms, ours.cpu_ms, pngquant.wall_ms,
              pngquant.cpu_ms);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: palette_bench CORPUS TMP_DIR [RUNS]\n");
    return 2;
  }
  const fs::path corpus = argv[1], tmp = argv[2];
  const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  try {
    fs::create_directories(tmp);
    const std::vector<Texture> textures = sample_textures(corpus);
    sample_table(textures, tmp, runs);
    sample_table(with_disc_cut_out(textures), tmp, runs);
    bmp_summary(corpus, tmp, runs);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "palette_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
