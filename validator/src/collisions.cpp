#include "mapfkc/validator/collisions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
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

CollisionSearch find_collisions(std::vector<AgentPieces> agents, Box area, double max_radius_m,
                                double tolerance) {
  CollisionSearch search;
  // Cells about two agents across: a piece covers few cells and a cell holds
  // few pieces at a time.
  const double cell_size = std::max(1.0, 4.0 * max_radius_m);
  std::size_t piece_bound = 0;
  for (const AgentPieces& a : agents) piece_bound += a.done() ? 0 : 1;
  SweepGrid grid(area, cell_size, std::max<std::size_t>(1 << 16, 16 * piece_bound));

  // The pieces in progress live in a pool; a slot is free again once no cell
  // refers to it.
  struct Active {
    Piece piece;
    std::uint64_t seen_by;  // the sweep step that last met it (dedupes cells)
    int cells;              // how many cells still list it
  };
  std::vector<Active> pool;
  std::vector<std::uint32_t> free_slots;
  auto release = [&](std::uint32_t slot) {
    if (--pool[slot].cells == 0) free_slots.push_back(slot);
  };

  // Merge the agents' streams by start time (ties by agent, so the order is fixed).
  using Next = std::pair<double, std::uint32_t>;
  std::priority_queue<Next, std::vector<Next>, std::greater<>> queue;
  for (std::uint32_t i = 0; i < agents.size(); ++i) {
    if (!agents[i].done()) queue.emplace(agents[i].current().t_begin, i);
  }
  std::vector<PairContact> raw;
  for (std::uint64_t step = 0; !queue.empty(); ++step) {
    const std::uint32_t agent = queue.top().second;
    queue.pop();
    const Piece piece = agents[agent].current();
    agents[agent].advance();
    if (!agents[agent].done()) queue.emplace(agents[agent].current().t_begin, agent);

    std::uint32_t slot = 0;
    if (free_slots.empty()) {
      slot = static_cast<std::uint32_t>(pool.size());
      pool.push_back({piece, UINT64_MAX, 0});
    } else {
      slot = free_slots.back();
      free_slots.pop_back();
      pool[slot] = {piece, UINT64_MAX, 0};
    }
    const SweepGrid::Range r = grid.range(piece.box);
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) {
        std::vector<std::uint32_t>& bucket = grid.bucket(x, y);
        // Pieces that ended by now cannot share a window with this or any later piece.
        std::erase_if(bucket, [&](std::uint32_t j) {
          if (pool[j].piece.t_end > piece.t_begin) return false;
          release(j);
          return true;
        });
        for (const std::uint32_t j : bucket) {
          Active& other = pool[j];
          if (other.seen_by == step) continue;
          other.seen_by = step;
          if (other.piece.agent == piece.agent) continue;
          ++search.candidate_pairs;
          if (!boxes_overlap(other.piece.box, piece.box)) continue;
          ++search.exact_tests;
          for (const Contact& c : contacts(other.piece, piece, tolerance)) {
            raw.push_back({std::min(other.piece.agent, piece.agent),
                           std::max(other.piece.agent, piece.agent), c});
          }
        }
        bucket.push_back(slot);
        ++pool[slot].cells;
      }
    }
  }
  search.episodes = merge_episodes(std::move(raw));
  return search;
}

}  // namespace mapfkc::validator
