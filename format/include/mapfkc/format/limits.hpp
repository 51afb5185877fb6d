// Sizes beyond which readers refuse input rather than exhaust memory
// (hardening issue, "Resource bounds"). Documented in docs/formats.md.
#pragma once

#include <cstddef>

namespace mapfkc::limits {

inline constexpr int kMaxMapSide = 8192;               // cells, width or height
inline constexpr long long kMaxMapCells = 16LL << 20;  // width * height
inline constexpr std::size_t kMaxAgents = 100000;
inline constexpr std::size_t kMaxPlanStates = 50000000;   // all agents together
inline constexpr std::size_t kMaxFileBytes = 2ULL << 30;  // any input file

}  // namespace mapfkc::limits
