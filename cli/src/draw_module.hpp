// The drawing commands live in a module of their own (mapfkc-draw.so, which
// links OpenCV and OSMesa); the `mapfkc` binary loads it only for a command
// that draws, so that validate, plan, --version … never load those ~250
// libraries (fast-start issue). This header is shared by both sides.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/bench/bench_runner.hpp"
#include "review_pictures.hpp"

namespace mapfkc::cli {

/// The subcommands the module registers, with the summary `mapfkc --help`
/// shows without loading it. A new drawing command is added here, in
/// register_drawing_commands (draw_module_entry.cpp) and to the module's
/// sources in cli/CMakeLists.txt.
struct DrawingCommand {
  std::string_view name;
  std::string_view summary;
};
inline constexpr DrawingCommand kDrawingCommands[] = {
    {"render", "Replay video of a plan (H.264 MP4), or one frame as a PNG with --at"},
    {"heatmap", "Congestion of a plan as a PNG: per cell, the seconds it is swept or waited in"},
    {"chart", "Velocity profiles of a plan as a PNG: each chosen agent's exact speed against time"},
    {"demo", "Plan the bundled sample, validate it, and write a video, a chart and a report"},
};

/// The module's file name, and where it is looked for: beside the binary
/// (the build tree) and then at `MAPFKC_DRAW_MODULE_DIR` relative to the
/// binary's folder (an installed tree, e.g. bin/../lib/mapfkc).
inline constexpr std::string_view kDrawModuleFile = "mapfkc-draw.so";

/// Why the module could not be used, in one line ("… cannot open shared
/// object file"); main prints it and exits 3.
class DrawModuleError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Whether `argv` runs a drawing command (its first argument names one).
bool runs_drawing_command(int argc, char** argv);

/// Loads the module and lets it register the drawing commands on `app`.
/// Throws DrawModuleError when it is missing or cannot be loaded.
void load_drawing_commands(CLI::App& app, int& exit_code);

/// Throws DrawModuleError unless the module loads: `bench --plot` checks
/// this before its runs, as it checks its output paths.
void require_drawing_module();

/// The module's review pictures (review_pictures.hpp): `check` and `draw`
/// are its functions; in a build without the module both are null and
/// `missing` says so. Throws DrawModuleError when a module that was built
/// cannot be loaded.
struct ReviewPictureDrawer {
  using Check = void(const ReviewPictureSettings&);
  using Draw = ReviewPictureStats(const Plan&, const Report&, const ReviewPictureSettings&,
                                  const std::filesystem::path&, review::ReviewPageAssets&);
  Check* check = nullptr;
  Draw* draw = nullptr;
  std::string missing;
};
ReviewPictureDrawer review_picture_drawer();

/// Registers a placeholder per drawing command so that `mapfkc --help`
/// lists them without loading the module.
void add_drawing_command_summaries(CLI::App& app);

/// The module's side: the symbols the binary looks up by name.
using RegisterDrawingCommands = void(CLI::App&, int&);
using WriteBenchPlot = void(const std::vector<bench::BenchRow>&, const bench::BenchConfig&,
                            const std::filesystem::path&);
/// An identifier of the build, compared on load so that a module from
/// another build (another version or compiler) is refused rather than run.
inline std::string draw_module_abi() { return std::string(MAPFKC_VERSION) + " " + __VERSION__; }

}  // namespace mapfkc::cli
