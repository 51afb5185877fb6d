// The congestion heatmap of a plan: per cell, the seconds it is swept by
// some agent's disk (occupancy) or that agents stand waiting in it (a
// segment at speed zero without a move: a wait or a turn in place), as a
// colour map over the map with a labelled colour bar. Exact and event-based:
// each motion piece adds the closed-form times at which its disk enters and
// leaves each cell it sweeps, so the work is O(states x cells swept), not
// O(plan seconds). Each agent counts from its first state until it reaches
// its goal for good (the first of its final states at the goal; its last
// state when it ends elsewhere): parking at the goal is not congestion.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "mapfkc/format/picture_info.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::render {

enum class HeatmapQuantity { occupancy, waiting };

struct HeatmapOptions {
  HeatmapQuantity what = HeatmapQuantity::occupancy;
  int max_width = 1920, max_height = 1080;  // the picture fits within, px
  // True: the picture is exactly max_width x max_height, the map fitted and
  // centred in it; false: it takes the map's aspect within those bounds.
  bool exact_size = false;
  std::optional<int> cell_px;  // px per cell instead of fitting (not with exact_size)
};

/// Seconds per cell of `plan.map.grid`, row-major (index y·width + x): the
/// measure of the times at which some agent counts there (two agents at
/// once count once).
std::vector<double> heatmap_seconds(const Plan& plan, HeatmapQuantity what);

/// Writes the heatmap of `plan` as a PNG (`out_png` must end in .png;
/// atomically, byte-stable). InputError for bad options or an unwritable
/// `out_png`.
HeatmapInfo render_heatmap(const Plan& plan, const HeatmapOptions& options,
                           const std::filesystem::path& out_png);

}  // namespace mapfkc::render
