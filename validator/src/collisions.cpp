#include "mapfkc/validator/collisions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <tuple>

#include "mapfkc/validator/obstacles.hpp"

namespace mapfkc::validator {
namespace {

/// Buckets of piece indices over a uniform grid of square cells.
class SweepGrid {
 public:
  struct Range {
    int x0, y0, x1, y1;
  };

  SweepGrid(Box area, double cell_size, std::size_t max_cells) : area_(area), cell_(cell_size) {
    for (;;) {
      columns_ = cells_along(area.x_max - area.x_min);
      rows_ = cells_along(area.y_max - area.y_min);
      if (static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_) <= max_cells) break;
      cell_ *= 2.0;
    }
    buckets_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
  }

  Range range(const Box& b) const {
    return {column(b.x_min), row(b.y_min), column(b.x_max), row(b.y_max)};
  }
  std::vector<std::uint32_t>& bucket(int x, int y) {
    return buckets_[static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) +
                    static_cast<std::size_t>(x)];
  }

 private:
  int cells_along(double extent) const {
    return clamped_int(std::floor(extent / cell_) + 1.0, 1, 1 << 20);
  }
  int column(double x) const {
    return clamped_int(std::floor((x - area_.x_min) / cell_), 0, columns_ - 1);
  }
  int row(double y) const {
    return clamped_int(std::floor((y - area_.y_min) / cell_), 0, rows_ - 1);
  }

  Box area_;
  double cell_;
  int columns_ = 1;
  int rows_ = 1;
  std::vector<std::vector<std::uint32_t>> buckets_;
};

bool boxes_overlap(const Box& a, const Box& b) {
  return a.x_min < b.x_max && b.x_min < a.x_max && a.y_min < b.y_max && b.y_min < a.y_max;
}

/// Episodes of one pair that meet at a window boundary are one episode.
std::vector<PairContact> merge_episodes(std::vector<PairContact> raw) {
  std::sort(raw.begin(), raw.end(), [](const PairContact& a, const PairContact& b) {
    return std::tie(a.agent_a, a.agent_b, a.contact.t_begin, a.contact.t_end) <
           std::tie(b.agent_a, b.agent_b, b.contact.t_begin, b.contact.t_end);
  });
  std::vector<PairContact> merged;
  for (const PairContact& next : raw) {
    if (!merged.empty()) {
      PairContact& last = merged.back();
      const double slack = 1e-9 * std::max(1.0, std::abs(last.contact.t_end));
      if (last.agent_a == next.agent_a && last.agent_b == next.agent_b &&
          next.contact.t_begin <= last.contact.t_end + slack) {
        last.contact.t_end = std::max(last.contact.t_end, next.contact.t_end);
        if (next.contact.min_distance < last.contact.min_distance) {
          last.contact.t_worst = next.contact.t_worst;
          last.contact.min_distance = next.contact.min_distance;
          last.contact.at = next.contact.at;
        }
        continue;
      }
    }
    merged.push_back(next);
  }
  return merged;
}

}  // namespace

CollisionSearch find_collisions(const std::vector<Piece>& pieces, Box area, double tolerance) {
  CollisionSearch search;
  if (pieces.empty()) return search;
  double max_radius = 0.0;
  for (const Piece& p : pieces) max_radius = std::max(max_radius, p.radius_m);
  // Cells about two agents across: a piece covers few cells and a cell holds
  // few pieces at a time.
  const double cell_size = std::max(1.0, 4.0 * max_radius);
  SweepGrid grid(area, cell_size, std::max<std::size_t>(1 << 16, 4 * pieces.size()));

  // The sweep visits pieces by start time; keeping what it reads in that
  // order keeps the pieces in progress close together in memory.
  std::vector<std::uint32_t> order(pieces.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return pieces[a].t_begin < pieces[b].t_begin;
  });
  struct Entry {
    double t_end;
    Box box;
    int agent;
    std::uint32_t seen_by;  // the last sweep position that met it (dedupes cells)
  };
  constexpr std::uint32_t kUnseen = UINT32_MAX;
  std::vector<Entry> entries(pieces.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Piece& p = pieces[order[k]];
    entries[k] = {p.t_end, p.box, p.agent, kUnseen};
  }
  std::vector<PairContact> raw;

  for (std::uint32_t k = 0; k < entries.size(); ++k) {
    const Piece& piece = pieces[order[k]];
    const Entry& entry = entries[k];
    const SweepGrid::Range r = grid.range(entry.box);
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) {
        std::vector<std::uint32_t>& bucket = grid.bucket(x, y);
        // Pieces that ended by now cannot share a window with this or any later piece.
        std::erase_if(bucket, [&](std::uint32_t j) { return entries[j].t_end <= piece.t_begin; });
        for (const std::uint32_t j : bucket) {
          Entry& other = entries[j];
          if (other.seen_by == k) continue;
          other.seen_by = k;
          if (other.agent == entry.agent) continue;
          ++search.candidate_pairs;
          if (!boxes_overlap(other.box, entry.box)) continue;
          ++search.exact_tests;
          for (const Contact& c : contacts(pieces[order[j]], piece, tolerance)) {
            raw.push_back(
                {std::min(other.agent, entry.agent), std::max(other.agent, entry.agent), c});
          }
        }
        bucket.push_back(k);
      }
    }
  }
  search.episodes = merge_episodes(std::move(raw));
  return search;
}

}  // namespace mapfkc::validator
