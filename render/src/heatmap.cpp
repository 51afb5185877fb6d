#include "mapfkc/render/heatmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bar_legend.hpp"
#include "colour_map.hpp"
#include "frame_layout.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/format/motion.hpp"
#include "output_file.hpp"
#include "subpixel.hpp"
#include "text_drawing.hpp"

namespace mapfkc::render {
namespace {

// The colour bar's top when no cell counts a moment (an empty plan).
constexpr double kMinTop_s = 0.05;

/// Seconds per cell (row-major) as the union of the time intervals in which
/// some agent counts there: two agents in one cell at once count once, as
/// "some agent" says. Intervals are kept per cell and merged at the end, so
/// the work is O(intervals · log) whatever the plan's seconds.
class CellSeconds {
 public:
  explicit CellSeconds(const Grid& grid) : width_(grid.width()), height_(grid.height()) {
    const auto cells = static_cast<std::size_t>(std::max(0, width_) * std::max(0, height_));
    seconds_.assign(cells, 0.0);
    last_.assign(cells, kNone);
  }
  /// Counts cell (x, y) over [t0, t1].
  void add(int x, int y, double t0, double t1) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || !(t1 > t0)) return;
    const auto cell = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                      static_cast<std::size_t>(x);
    // The usual case: the same agent still there, or another one overlapping
    // the cell's latest interval; the union then just grows.
    if (last_[cell] != kNone) {
      Interval& last = intervals_[last_[cell]];
      if (t0 <= last.t1 && t1 >= last.t0) {
        last.t0 = std::min(last.t0, t0);
        last.t1 = std::max(last.t1, t1);
        return;
      }
    }
    last_[cell] = intervals_.size();
    intervals_.push_back({cell, t0, t1});
  }
  /// Merges the intervals of each cell into its seconds; call once, after the adds.
  void finish() {
    std::sort(intervals_.begin(), intervals_.end(), [](const Interval& a, const Interval& b) {
      return a.cell != b.cell ? a.cell < b.cell : a.t0 < b.t0;
    });
    std::size_t i = 0;
    while (i < intervals_.size()) {
      const std::size_t cell = intervals_[i].cell;
      double begin = intervals_[i].t0;
      double end = intervals_[i].t1;
      double total = 0.0;
      for (++i; i < intervals_.size() && intervals_[i].cell == cell; ++i) {
        if (intervals_[i].t0 > end) {
          total += end - begin;
          begin = intervals_[i].t0;
        }
        end = std::max(end, intervals_[i].t1);
      }
      seconds_[cell] = total + (end - begin);
    }
    intervals_.clear();
    intervals_.shrink_to_fit();
  }
  double at(int x, int y) const {
    return seconds_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                    static_cast<std::size_t>(x)];
  }
  double max() const {
    return seconds_.empty() ? 0.0 : *std::max_element(seconds_.begin(), seconds_.end());
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  struct Interval {
    std::size_t cell;
    double t0, t1;  // s
  };
  int width_ = 0;
  int height_ = 0;
  std::vector<double> seconds_;
  std::vector<std::size_t> last_;  // per cell, its latest interval, or kNone
  std::vector<Interval> intervals_;
};

/// The overlap of a disk of `radius` at (x, y) with cell (cx, cy), a square
/// of side 1 centred there; the same strict test as the replay's.
bool disk_overlaps_cell(double x, double y, double radius, int cx, int cy) {
  const double dx = std::max(0.0, std::abs(x - cx) - 0.5);
  const double dy = std::max(0.0, std::abs(y - cy) - 0.5);
  return dx * dx + dy * dy < radius * radius;
}

/// A cell index range [first, last] of one axis, cut to the map's `size`
/// cells before it becomes an int (a huge disk or a far state stay cheap).
std::pair<int, int> cell_range(double low, double high, int size) {
  const double first = std::max(0.0, std::floor(low + 0.5));
  const double last = std::min(size - 1.0, std::ceil(high - 0.5));
  if (!(first <= last)) return {0, -1};
  return {static_cast<int>(first), static_cast<int>(last)};
}

/// The cells of a `grid` a disk of `radius` at (x, y) overlaps.
template <class Visit>
void cells_under_disk(const Grid& grid, double x, double y, double radius, Visit visit) {
  const auto [x0, x1] = cell_range(x - radius, x + radius, grid.width());
  const auto [y0, y1] = cell_range(y - radius, y + radius, grid.height());
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      if (disk_overlaps_cell(x, y, radius, cx, cy)) visit(cx, cy);
    }
  }
}

/// An interval of the segment's parameter u (position p0 + u·(p1 − p0)).
struct Span {
  double lo = 1.0, hi = 0.0;  // empty when lo > hi
  bool empty() const { return lo > hi; }
  void join(double a, double b) {
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
};

/// The u of the line p0 + u·d inside the slab lo < coordinate < hi (open,
/// so that a disk gliding along a cell's edge, touching it, does not count).
Span slab(double p, double d, double lo, double hi, Span within) {
  if (d == 0.0) return p > lo && p < hi ? within : Span{};
  double a = (lo - p) / d;
  double b = (hi - p) / d;
  if (a > b) std::swap(a, b);
  return {std::max(within.lo, a), std::min(within.hi, b)};
}

/// The u in `within` at which a disk of `radius` centred on p0 + u·d overlaps
/// cell (cx, cy): the line through the cell's square grown by the radius
/// (two crossed rectangles and four corner circles, a convex set, so one
/// interval). Its ends are where the overlap starts or stops. The overlap is
/// strict, as in cells_under_disk, so pieces of zero length (a disk that
/// only touches the cell) count for nothing.
Span overlap_span(double x0, double y0, double dx, double dy, double radius, int cx, int cy,
                  Span within) {
  Span out;
  const double h = 0.5;
  for (const auto& [gx, gy] : {std::pair{h + radius, h}, std::pair{h, h + radius}}) {
    const Span s = slab(y0, dy, cy - gy, cy + gy, slab(x0, dx, cx - gx, cx + gx, within));
    if (s.lo < s.hi) out.join(s.lo, s.hi);
  }
  const double aa = dx * dx + dy * dy;
  for (const double ox : {cx - h, cx + h}) {
    for (const double oy : {cy - h, cy + h}) {
      // |p0 + u·d − o|² = r²: aa·u² + 2·bb·u + cc = 0
      const double bb = dx * (x0 - ox) + dy * (y0 - oy);
      const double cc = (x0 - ox) * (x0 - ox) + (y0 - oy) * (y0 - oy) - radius * radius;
      const double disc = bb * bb - aa * cc;
      if (aa == 0.0 || disc <= 0.0) continue;  // a tangent touches, it does not overlap
      const double root = std::sqrt(disc);
      const double a = std::max(within.lo, (-bb - root) / aa);
      const double b = std::min(within.hi, (-bb + root) / aa);
      if (a < b) out.join(a, b);
    }
  }
  return out;
}

/// A stretch of a move on which the travelled distance is monotone:
/// s(τ) = s0 + v0·τ + acc·τ²/2 over τ in [0, duration] (τ from the stretch's
/// start), the law's piece s = c1·τ + c2·τ² (format/motion.hpp) restarted there.
struct Stretch {
  double t0 = 0.0;        // s, the stretch's start
  double duration = 0.0;  // s
  double s0 = 0.0;        // distance at the start, in units of `scale`
  double v0 = 0.0;
  double acc = 0.0;
  double scale = 1.0;  // the segment's length: u = s / scale

  double u_at(double tau) const { return (s0 + v0 * tau + 0.5 * acc * tau * tau) / scale; }
  /// The τ at which u reaches `u` (between its values at the ends).
  double tau_at(double u) const {
    double gain = u * scale - s0;
    double v = v0;
    double a = acc;
    if (u_at(duration) < u_at(0.0)) {  // travelling backwards: mirror it
      gain = -gain;
      v = -v;
      a = -a;
    }
    if (gain <= 0.0) return 0.0;
    // The law's own inverse, on this stretch restarted at τ = 0.
    MotionPiece law;
    law.t_end = duration;
    law.dir_x = 1.0;
    law.c1 = v;
    law.c2 = 0.5 * a;
    return law.time_at_arc(gain);
  }
};

/// One or two stretches, without a heap allocation per move (a large plan
/// has tens of millions of moves).
struct Stretches {
  std::array<Stretch, 2> items;
  std::size_t count = 0;
  const Stretch* begin() const { return items.data(); }
  const Stretch* end() const { return items.data() + count; }
};

/// The law's piece of a move (segment_piece) as stretches
/// on which u, the travelled fraction of the segment, is monotone.
Stretches monotone_stretches(const MotionPiece& piece, double length) {
  const double duration = piece.t_end - piece.t_begin;
  const double acc = 2.0 * piece.c2;
  // The speed c1 + acc·τ changes sign at most once.
  const double turn = acc != 0.0 ? -piece.c1 / acc : -1.0;
  if (turn > 0.0 && turn < duration) {
    const Stretch first{piece.t_begin, turn, 0.0, piece.c1, acc, length};
    return {{first, {piece.t_begin + turn, duration - turn, piece.arc(turn), 0.0, acc, length}}, 2};
  }
  return {{Stretch{piece.t_begin, duration, 0.0, piece.c1, acc, length}, Stretch{}}, 1};
}

/// Adds the seconds in [from, to] of the disk of agent state pair (a, b),
/// moving in a straight line, to every cell it sweeps: per cell the span of
/// u in which the disk overlaps it, turned into times on each monotone
/// stretch. The span covers [0, 1] and, where a negative speed takes the
/// disk behind a or beyond b, the u it reaches there.
void add_move(CellSeconds& seconds, const Grid& grid, const State& a, const State& b,
              const MotionPiece& piece, double radius, double to) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length = length_of(dx, dy);
  const Stretches stretches = monotone_stretches(piece, length);
  // Only a negative speed takes u out of [0, 1]; without one, u ends at 1
  // but for rounding, which must not widen the span.
  Span reached{0.0, 1.0};
  double y_low = std::min(a.y, b.y);
  double y_high = std::max(a.y, b.y);
  if (a.v < 0.0 || b.v < 0.0) {
    const auto [s_lo, s_hi] = piece.arc_range();
    reached.join(s_lo / length, s_hi / length);
    y_low = std::min({y_low, a.y + dy * reached.lo, a.y + dy * reached.hi});
    y_high = std::max({y_high, a.y + dy * reached.lo, a.y + dy * reached.hi});
  }
  const double reach = radius + 0.5;
  const auto [y_first, y_last] = cell_range(y_low - reach, y_high + reach, grid.height());
  for (int cy = y_first; cy <= y_last; ++cy) {
    // The columns this row can touch: the segment's x over the u at which
    // its y is within reach of the row, widened by the reach.
    const Span rows = slab(a.y, dy, cy - reach, cy + reach, reached);
    if (rows.empty()) continue;
    const double xa = a.x + dx * rows.lo;
    const double xb = a.x + dx * rows.hi;
    const auto [x_first, x_last] =
        cell_range(std::min(xa, xb) - reach, std::max(xa, xb) + reach, grid.width());
    for (int cx = x_first; cx <= x_last; ++cx) {
      const Span span = overlap_span(a.x, a.y, dx, dy, radius, cx, cy, reached);
      if (span.empty()) continue;
      // Open at the ends of the reach: a stretch's u may round just past them.
      const double lo = span.lo <= reached.lo ? -HUGE_VAL : span.lo;
      const double hi = span.hi >= reached.hi ? HUGE_VAL : span.hi;
      for (const Stretch& p : stretches) {
        const double u0 = p.u_at(0.0);
        const double u1 = p.u_at(p.duration);
        const double from_u = std::max(lo, std::min(u0, u1));
        const double to_u = std::min(hi, std::max(u0, u1));
        if (from_u > to_u) continue;
        double t_a = p.t0 + p.tau_at(from_u);
        double t_b = p.t0 + p.tau_at(to_u);
        if (t_a > t_b) std::swap(t_a, t_b);
        seconds.add(cx, cy, t_a, std::min(t_b, to));
      }
    }
  }
}

CellSeconds accumulate(const Plan& plan, HeatmapQuantity what) {
  CellSeconds seconds(plan.map.grid);
  for (const PlanAgent& agent : plan.agents) {
    if (agent.states.empty()) continue;
    const double radius = plan.model_of(agent).radius_m;
    const double end = arrival_time(agent);  // parking at the goal is not congestion
    for (std::size_t k = 0; k + 1 < agent.states.size(); ++k) {
      const State& a = agent.states[k];
      const State& b = agent.states[k + 1];
      if (a.t >= end) break;
      if (!(b.t > a.t)) continue;
      const double to = std::min(b.t, end);
      const MotionPiece piece = segment_piece(a, b);
      const bool still = piece.in_place();
      if (what == HeatmapQuantity::waiting) {
        if (still && a.v == 0.0 && b.v == 0.0) {
          seconds.add(static_cast<int>(std::lround(a.x)), static_cast<int>(std::lround(a.y)), a.t,
                      to);
        }
      } else if (still) {
        cells_under_disk(plan.map.grid, a.x, a.y, radius,
                         [&](int cx, int cy) { seconds.add(cx, cy, a.t, to); });
      } else {
        add_move(seconds, plan.map.grid, a, b, piece, radius, to);
      }
    }
  }
  seconds.finish();
  return seconds;
}

/// The map coloured by seconds, one pixel per cell, then scaled to the view.
cv::Mat heat_image(const Grid& grid, const CellSeconds& seconds, double top) {
  cv::Mat cells(grid.height(), grid.width(), CV_8UC3);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const double s = seconds.at(x, y);
      const Rgb c = !grid.passable(x, y) ? palette::kBlocked
                    : s > 0.0            ? heat_colour(s / top)
                                         : palette::kFree;
      cells.at<cv::Vec3b>(y, x) = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  return cells;
}

void draw_colour_bar(cv::Mat& image, const FrameLayout& l, HeatmapQuantity what, double top) {
  image(cv::Rect(0, l.bar_top, l.width, l.bar_height)).setTo(bgr(palette::kBar));
  const TextStyle style = text_style(l.bar_height * 0.42);
  const int pad = std::max(4, l.bar_height / 2);
  const int baseline = l.bar_top + (l.bar_height + text_size("0", style).height) / 2;
  const std::string title = what == HeatmapQuantity::occupancy
                                ? "seconds a cell is swept by an agent"
                                : "seconds agents stand waiting in a cell";
  draw_text(image, title, pad, baseline, style, palette::kBarText);
  const BarLegend legend =
      bar_legend(l, style, pad, short_number(top) + " s", std::clamp(l.width / 4, 40, 360));
  if (legend.low_x < pad + text_size(title, style).width + 2 * legend.gap) return;  // title only
  draw_bar_legend(image, l, style, baseline, legend, heat_colour);
}

}  // namespace

std::vector<double> heatmap_seconds(const Plan& plan, HeatmapQuantity what) {
  const CellSeconds seconds = accumulate(plan, what);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(plan.map.grid.cell_count()));
  for (int y = 0; y < plan.map.grid.height(); ++y) {
    for (int x = 0; x < plan.map.grid.width(); ++x) out.push_back(seconds.at(x, y));
  }
  return out;
}

HeatmapInfo render_heatmap(const Plan& plan, const HeatmapOptions& options,
                           const std::filesystem::path& out_png) {
  if (!has_extension(out_png, ".png"))
    throw InputError(out_png.string(), "", "a heatmap must be a .png file");
  VideoOptions framing;
  framing.width = options.max_width;
  framing.height = options.max_height;
  framing.cell_px = options.cell_px;
  framing.fit = !options.exact_size;
  if (framing.width < 16 || framing.height < 16 || framing.width > 8192 || framing.height > 8192) {
    throw InputError("heatmap options", "size", "must be between 16 and 8192 px a side");
  }
  if (options.cell_px && (*options.cell_px < 1 || *options.cell_px > 512)) {
    throw InputError("heatmap options", "cell_px", "must be between 1 and 512 px a cell");
  }
  if (options.cell_px && options.exact_size) {
    throw InputError("heatmap options", "cell_px",
                     "an exact size and px per cell exclude each other: give one");
  }
  const Grid& grid = plan.map.grid;
  const FrameLayout layout = layout_frame(grid, framing, false);
  TemporaryOutput temporary(out_png);  // checks the folder before the work

  const CellSeconds seconds = accumulate(plan, options.what);
  const double top = std::max(seconds.max(), kMinTop_s);
  cv::Mat image(layout.height, layout.width, CV_8UC3, bgr(palette::kOutside));
  if (grid.width() > 0 && grid.height() > 0) {
    const cv::Mat cells = heat_image(grid, seconds, top);
    cv::Mat scaled;
    const bool shrinking = layout.scale < 1.0;
    cv::resize(cells, scaled, {layout.view_width, layout.view_height}, 0, 0,
               shrinking ? cv::INTER_AREA : cv::INTER_NEAREST);
    scaled.copyTo(
        image(cv::Rect(layout.view_left, layout.view_top, layout.view_width, layout.view_height)));
  }
  draw_colour_bar(image, layout, options.what, top);
  write_png(image, temporary.path(), out_png);
  temporary.commit();
  return {layout.width, layout.height, seconds.max()};
}

}  // namespace mapfkc::render
