// The static part of a replay frame, drawn once per video: the grid with
// each pixel coloured by the exact area of every cell it covers (so cell
// edges are anti-aliased at any scale, even cells smaller than a pixel),
// cell borders when cells are large, and the agents' goals.
#pragma once

#include <opencv2/core.hpp>

#include "frame_layout.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::render {

/// Draws the map of `grid` into `image` (CV_8UC3, BGR, layout's size) where
/// the layout puts it; pixels partly outside the map blend with what
/// `image` holds there.
void draw_grid(const Grid& grid, const FrameLayout& layout, cv::Mat& image);

/// A cross on each agent's goal.
void draw_goals(const Plan& plan, const FrameLayout& layout, cv::Mat& image);

}  // namespace mapfkc::render
