#include "draw_module.hpp"

#include <dlfcn.h>

#include <system_error>

#include "bench_plot.hpp"

#ifndef MAPFKC_DRAW_MODULE_DIR
#define MAPFKC_DRAW_MODULE_DIR "../lib/mapfkc"
#endif

namespace mapfkc::cli {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> module_candidates() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = ec ? fs::path(".") : exe.parent_path();
  return {dir / kDrawModuleFile,
          (dir / MAPFKC_DRAW_MODULE_DIR / kDrawModuleFile).lexically_normal()};
}

/// The module's handle; it stays loaded for the life of the process (the
/// commands' callbacks are its code).
void* open_module() {
#ifdef MAPFKC_NO_DRAW_MODULE
  throw DrawModuleError(
      "the drawing commands are not built in this mapfkc (configured with -DMAPFKC_RENDER=OFF; "
      "rebuild with -DMAPFKC_RENDER=ON, which needs OpenCV and OSMesa)");
#endif
  const std::vector<fs::path> candidates = module_candidates();
  for (const fs::path& path : candidates) {
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      throw DrawModuleError("cannot load the drawing module: " +
                            std::string(why != nullptr ? why : path.string()));
    }
    return handle;
  }
  throw DrawModuleError("the drawing module " + std::string(kDrawModuleFile) +
                        " is not installed (looked in " + candidates[0].parent_path().string() +
                        " and " + candidates[1].parent_path().string() + ")");
}

template <typename Function>
Function* symbol(void* handle, const char* name) {
  void* found = dlsym(handle, name);
  if (found == nullptr)
    throw DrawModuleError("the drawing module has no " + std::string(name) + ": another build?");
  return reinterpret_cast<Function*>(found);
}

void* open_checked_module() {
  void* handle = open_module();
  using Abi = const char*();
  const std::string abi = symbol<Abi>(handle, "mapfkc_draw_abi")();
  if (abi != draw_module_abi())
    throw DrawModuleError("the drawing module is from another build (" + abi + ")");
  return handle;
}

}  // namespace

bool runs_drawing_command(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view first = argv[1];
  for (const DrawingCommand& c : kDrawingCommands)
    if (c.name == first) return true;
  return false;
}

void load_drawing_commands(CLI::App& app, int& exit_code) {
  void* handle = open_checked_module();
  symbol<RegisterDrawingCommands>(handle, "mapfkc_draw_register")(app, exit_code);
}

void require_drawing_module() { open_checked_module(); }

void add_drawing_command_summaries(CLI::App& app) {
#ifdef MAPFKC_NO_DRAW_MODULE
  const std::string note = " (not built: -DMAPFKC_RENDER=OFF)";
#else
  const std::string note;
#endif
  for (const DrawingCommand& c : kDrawingCommands)
    app.add_subcommand(std::string(c.name), std::string(c.summary) + note)->allow_extras();
}

ReviewPictureDrawer review_picture_drawer() {
  ReviewPictureDrawer drawer;
#ifdef MAPFKC_NO_DRAW_MODULE
  drawer.missing = "this mapfkc is built without the drawing module (-DMAPFKC_RENDER=OFF)";
#else
  void* handle = open_checked_module();
  drawer.check = symbol<ReviewPictureDrawer::Check>(handle, "mapfkc_draw_check_review_pictures");
  drawer.draw = symbol<ReviewPictureDrawer::Draw>(handle, "mapfkc_draw_review_pictures");
#endif
  return drawer;
}

// `bench --plot` draws too: the binary's write_bench_plot forwards to the
// module's, loaded at that moment.
void write_bench_plot(const std::vector<bench::BenchRow>& rows, const bench::BenchConfig& config,
                      const fs::path& out_png) {
  void* handle = open_checked_module();
  symbol<WriteBenchPlot>(handle, "mapfkc_draw_bench_plot")(rows, config, out_png);
}

}  // namespace mapfkc::cli
