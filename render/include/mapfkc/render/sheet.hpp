// The violation sheet: one picture of a report's violation episodes, a
// thumbnail per episode zoomed around the agents involved at its first
// contact time, most severe class first (format/violation_type.hpp). The
// picture a reviewer looks at in CI; the review page links its tiles.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "mapfkc/format/picture_info.hpp"
#include "mapfkc/format/plan.hpp"
#include "mapfkc/format/report.hpp"
#include "mapfkc/format/violation_type.hpp"

namespace mapfkc::render {

struct SheetOptions {
  int thumb_px = 240;             // side of a square thumbnail, px
  int columns = 4;                // thumbnails a row
  std::size_t max_episodes = 24;  // shown; the rest are counted ("and N more")
};

/// An episode is the run of violations of one type among the same agents
/// whose times are within a second of each other. Writes the sheet as a PNG
/// (`out_png` must end in .png; atomically, byte-stable) and says what is
/// where. A report without violations gives a small sheet that says so.
/// InputError for bad options or an unwritable `out_png`.
SheetInfo render_violation_sheet(const Plan& plan, const Report& report,
                                 const SheetOptions& options, const std::filesystem::path& out_png);

}  // namespace mapfkc::render
