#include "grid_raster.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "colour_map.hpp"
#include "subpixel.hpp"

namespace mapfkc::render {
namespace {

/// For one axis: which cells each pixel overlaps and by how much. Pixel p
/// (first_pixel + p) overlaps cells weights[begin[p] .. begin[p+1]).
struct AxisCoverage {
  int first_pixel = 0;
  std::vector<std::size_t> begin;  // pixel count + 1 entries
  std::vector<int> cell;
  std::vector<float> weight;  // overlap in pixel units, <= 1
  std::size_t pixels() const { return begin.size() - 1; }
};

/// Cells [0, cells) spanning [origin, origin + cells·scale), clipped to [0, limit).
AxisCoverage axis_coverage(double origin, double scale, int cells, int limit) {
  AxisCoverage axis;
  const double end = origin + cells * scale;
  axis.first_pixel = std::clamp(static_cast<int>(std::floor(origin)), 0, limit);
  const int last_pixel = std::clamp(static_cast<int>(std::ceil(end)), axis.first_pixel, limit);
  axis.begin.push_back(0);
  for (int p = axis.first_pixel; p < last_pixel; ++p) {
    const int c0 = std::max(0, static_cast<int>(std::floor((p - origin) / scale)));
    const int c1 = std::min(cells - 1, static_cast<int>(std::floor((p + 1 - origin) / scale)));
    for (int c = c0; c <= c1; ++c) {
      const double lo = std::max<double>(p, origin + c * scale);
      const double hi = std::min<double>(p + 1, origin + (c + 1) * scale);
      if (hi > lo) {
        axis.cell.push_back(c);
        axis.weight.push_back(static_cast<float>(hi - lo));
      }
    }
    axis.begin.push_back(axis.cell.size());
  }
  return axis;
}

cv::Vec3f cell_colour(const Grid& grid, int x, int y) {
  const Rgb c = !grid.passable(x, y) ? palette::kBlocked
                : x == 0             ? palette::kStation
                                     : palette::kFree;
  return {float(c.b), float(c.g), float(c.r)};
}

void draw_cell_borders(const Grid& grid, const FrameLayout& layout, cv::Mat& image) {
  const cv::Scalar colour = bgr(palette::kGridLine);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (!grid.passable(x, y)) continue;
      const double right = layout.px(x + 0.5);
      const double bottom = layout.py(y + 0.5);
      if (grid.passable(x + 1, y)) {
        cv::line(image, fixed_point(right, layout.py(y - 0.5)), fixed_point(right, bottom), colour,
                 1, cv::LINE_AA, kShift);
      }
      if (grid.passable(x, y + 1)) {
        cv::line(image, fixed_point(layout.px(x - 0.5), bottom), fixed_point(right, bottom), colour,
                 1, cv::LINE_AA, kShift);
      }
    }
  }
}

}  // namespace

void draw_grid(const Grid& grid, const FrameLayout& layout, cv::Mat& image) {
  if (grid.width() <= 0 || grid.height() <= 0) return;
  const AxisCoverage xs = axis_coverage(layout.map_left, layout.scale, grid.width(), layout.width);
  const AxisCoverage ys =
      axis_coverage(layout.map_top, layout.scale, grid.height(), layout.bar_top);
  // Accumulate cell rows into the covered pixel rows: sum over cells of
  // (x overlap) · (y overlap) · colour; what is left of a pixel keeps `image`.
  cv::Mat sum(static_cast<int>(ys.pixels()), static_cast<int>(xs.pixels()), CV_32FC3,
              cv::Scalar::all(0));
  std::vector<std::vector<std::pair<std::size_t, float>>> rows_of_cell(grid.height());
  for (std::size_t p = 0; p < ys.pixels(); ++p) {
    for (std::size_t k = ys.begin[p]; k < ys.begin[p + 1]; ++k) {
      rows_of_cell[ys.cell[k]].push_back({p, ys.weight[k]});
    }
  }
  std::vector<cv::Vec3f> row(xs.pixels());
  for (int y = 0; y < grid.height(); ++y) {
    if (rows_of_cell[y].empty()) continue;
    for (std::size_t p = 0; p < xs.pixels(); ++p) {
      cv::Vec3f acc(0, 0, 0);
      for (std::size_t k = xs.begin[p]; k < xs.begin[p + 1]; ++k) {
        acc += xs.weight[k] * cell_colour(grid, xs.cell[k], y);
      }
      row[p] = acc;
    }
    for (const auto& [pixel_row, w] : rows_of_cell[y]) {
      auto* out = sum.ptr<cv::Vec3f>(static_cast<int>(pixel_row));
      for (std::size_t p = 0; p < xs.pixels(); ++p) out[p] += w * row[p];
    }
  }
  std::vector<float> x_cover(xs.pixels(), 0.0f);
  for (std::size_t p = 0; p < xs.pixels(); ++p) {
    for (std::size_t k = xs.begin[p]; k < xs.begin[p + 1]; ++k) x_cover[p] += xs.weight[k];
  }
  for (std::size_t q = 0; q < ys.pixels(); ++q) {
    float y_cover = 0.0f;
    for (std::size_t k = ys.begin[q]; k < ys.begin[q + 1]; ++k) y_cover += ys.weight[k];
    const auto* in = sum.ptr<cv::Vec3f>(static_cast<int>(q));
    auto* out = image.ptr<cv::Vec3b>(ys.first_pixel + static_cast<int>(q)) + xs.first_pixel;
    for (std::size_t p = 0; p < xs.pixels(); ++p) {
      const float rest = std::max(0.0f, 1.0f - x_cover[p] * y_cover);
      for (int ch = 0; ch < 3; ++ch) {
        out[p][ch] = cv::saturate_cast<std::uint8_t>(in[p][ch] + rest * out[p][ch]);
      }
    }
  }
  if (layout.scale >= 10.0) draw_cell_borders(grid, layout, image);
}

void draw_goals(const Plan& plan, const FrameLayout& layout, cv::Mat& image) {
  const double half = std::max(1.5, 0.2 * layout.scale);
  const int thickness = std::max(1, static_cast<int>(std::lround(layout.scale * 0.06)));
  const cv::Scalar colour = bgr(palette::kGoal);
  for (const PlanAgent& agent : plan.agents) {
    const double x = layout.px(agent.goal.x);
    const double y = layout.py(agent.goal.y);
    cv::line(image, fixed_point(x - half, y - half), fixed_point(x + half, y + half), colour,
             thickness, cv::LINE_AA, kShift);
    cv::line(image, fixed_point(x - half, y + half), fixed_point(x + half, y - half), colour,
             thickness, cv::LINE_AA, kShift);
  }
}

}  // namespace mapfkc::render
