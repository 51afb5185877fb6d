// The renderer's colours: the speed colour map (0 → v_max, a perceptually
// even blue–green–yellow ramp after matplotlib's viridis), the scene palette
// and the chart's line colours.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mapfkc/format/class_colours.hpp"
#include "mapfkc/format/violation_type.hpp"

namespace mapfkc::render {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// The colour of speed fraction `f` = v / v_max, clamped to [0, 1].
Rgb speed_colour(double f);

/// The colour of a heat fraction in [0, 1] (clamped), dark to bright after
/// matplotlib's inferno, for the heatmap.
Rgb heat_colour(double f);

/// Rings and notes of a violation class (the ring colour of kClassColours).
Rgb class_colour(ViolationClass klass);

/// `c` mixed towards `towards` by `w` in [0, 1].
Rgb blend(Rgb c, Rgb towards, double w);

/// Distinct line colours for chart series, repeating after a dozen.
Rgb series_colour(std::size_t index);

/// Relative luminance in [0, 1], for choosing black or white text on a colour.
double luminance(Rgb c);

namespace palette {
inline constexpr Rgb kOutside{52, 56, 64};      // frame around the map
inline constexpr Rgb kFree{246, 246, 242};      // passable cell
inline constexpr Rgb kBlocked{112, 118, 128};   // blocked cell
inline constexpr Rgb kStation{206, 226, 247};   // passable cell of the station column x = 0
inline constexpr Rgb kGridLine{222, 222, 216};  // cell borders, when cells are large
inline constexpr Rgb kGoal{120, 120, 120};      // goal marks
inline constexpr Rgb kGoalText{70, 70, 76};     // the agent ids beside them
inline constexpr Rgb kTrail{60, 90, 140};       // trails behind agents
inline constexpr Rgb kViolation{kClassColours[0].ring.r, kClassColours[0].ring.g,
                                kClassColours[0].ring.b};  // contact: the chart's marks
inline constexpr Rgb kPanel{28, 30, 36};                   // the notes panel
inline constexpr Rgb kBar{36, 39, 46};                     // status bar
inline constexpr Rgb kBarText{236, 236, 236};
inline constexpr Rgb kChartText{30, 30, 30};
inline constexpr Rgb kChartGrid{226, 226, 226};
inline constexpr Rgb kChartLimit{90, 90, 90};
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
}  // namespace palette

}  // namespace mapfkc::render
