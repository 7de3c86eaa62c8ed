// groundcell render SCENE_DIR [--out DIR]: the frames of a synthetic scene, from its truth.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "groundcell/error.hpp"
#include "render.hpp"

namespace fs = std::filesystem;

namespace groundcell::cli {

int Render(const RenderOptions& o) {
  render::LoadedScene in;
  try {
    in = render::LoadSceneDir(o.scene_dir);
    if (!in.scene.has_truth && !in.scene.frames.empty()) {
      throw Error(in.scene.file + ": a recording without truth (objects); there is nothing to render");
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell render: %s\n", e.what());
    return 2;
  }
  const std::string out = o.out_dir.empty() ? (fs::path(o.scene_dir) / "render").string() : o.out_dir;
  try {
    const auto start = std::chrono::steady_clock::now();
    const FramesManifest m = render::WriteRenderedScene(in.scene, in.cell, in.assets, out);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("rendered %zu frame%s of %s (%dx%d, camera %s) in %.0f ms: %s\n", m.frames.size(),
                m.frames.size() == 1 ? "" : "s", m.recording.c_str(), m.width, m.height, m.camera.c_str(), ms,
                m.file.c_str());
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell render: %s\n", e.what());
    return 2;
  }
}

}  // namespace groundcell::cli
