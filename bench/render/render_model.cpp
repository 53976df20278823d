// The renderer alone: reads an .mdl once, then poses, frames, rasterizes and encodes it RUNS
// times at WxH, and prints the median and the fastest time of one picture (the model read
// and the process start-up left out). Writes the last picture to OUT.png.
//
//   render_model MODEL.mdl OUT.png [RUNS=20] [SIZE=512]
#include "core/file_source.h"
#include "core/files.h"
#include "exporters/render/render.h"
#include "formats/mdl/triangle_commands.h"
#include "importers/mdl/mdl_reader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: render_model MODEL.mdl OUT.png [RUNS] [SIZE]\n");
    return 2;
  }
  try {
    const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 20;
    const int size = argc > 4 ? std::max(16, std::atoi(argv[4])) : 512;
    gb::DiskFileSource disk;
    const gb::compiled::Model model = gb::read_mdl(argv[1], disk);
    size_t triangles = 0;
    for (const auto& part : model.body_parts)
      if (!part.models.empty())
        for (const auto& mesh : part.models[0].meshes) triangles += gb::mdl::triangle_count(mesh);
    std::vector<double> ms;
    std::vector<uint8_t> png;
    const gb::render::PoseChoice pose;
    for (int r = 0; r < runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const gb::render::Camera camera = gb::render::frame_camera(
          model, pose, gb::render::named_view("three-quarter"), size, size);
      png = gb::render::encode_png(
          gb::render::render_model(model, pose, camera, gb::render::Style{}));
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
    gb::write_file_atomic(argv[2],
                          std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    std::sort(ms.begin(), ms.end());
    std::printf("%s: %zu triangles, %dx%d, %d runs: median %.2f ms, fastest %.2f ms per picture\n",
                argv[1], triangles, size, size, runs, ms[ms.size() / 2], ms.front());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_model: %s\n", e.what());
    return 1;
  }
}
