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

/// The sweep: pieces enter in order of start time; each meets the pieces
/// still in progress in the cells it covers, then joins those cells.
class Sweep {
 public:
  Sweep(std::vector<AgentPieces> agents, SweepGrid grid, double tolerance)
      : agents_(std::move(agents)), grid_(std::move(grid)), tolerance_(tolerance) {
    for (std::uint32_t i = 0; i < agents_.size(); ++i) {
      if (!agents_[i].done()) queue_.emplace(agents_[i].current().t_begin, i);
    }
  }

  CollisionSearch run() {
    for (; !queue_.empty(); ++step_) {
      const Piece piece = next_piece();
      const std::uint32_t slot = take_slot(piece);
      const SweepGrid::Range r = grid_.range(piece.box);
      for (int y = r.y0; y <= r.y1; ++y) {
        for (int x = r.x0; x <= r.x1; ++x) visit(grid_.bucket(x, y), piece, slot);
      }
    }
    search_.episodes = merge_episodes(std::move(raw_));
    return std::move(search_);
  }

 private:
  /// A piece in progress; its slot is free again once no cell lists it.
  struct Active {
    Piece piece;
    std::uint64_t seen_by;  // the sweep step that last met it (dedupes cells)
    int cells;              // how many cells list it
  };

  /// The earliest next piece of all agents (ties by agent, so the order is fixed).
  Piece next_piece() {
    const std::uint32_t agent = queue_.top().second;
    queue_.pop();
    const Piece piece = agents_[agent].current();
    agents_[agent].advance();
    if (!agents_[agent].done()) queue_.emplace(agents_[agent].current().t_begin, agent);
    return piece;
  }

  std::uint32_t take_slot(const Piece& piece) {
    if (free_slots_.empty()) {
      pool_.push_back({piece, UINT64_MAX, 0});
      return static_cast<std::uint32_t>(pool_.size() - 1);
    }
    const std::uint32_t slot = free_slots_.back();
    free_slots_.pop_back();
    pool_[slot] = {piece, UINT64_MAX, 0};
    return slot;
  }

  void visit(std::vector<std::uint32_t>& bucket, const Piece& piece, std::uint32_t slot) {
    // Pieces that ended by now cannot share a window with this or any later piece.
    std::erase_if(bucket, [&](std::uint32_t j) {
      if (pool_[j].piece.t_end > piece.t_begin) return false;
      if (--pool_[j].cells == 0) free_slots_.push_back(j);
      return true;
    });
    for (const std::uint32_t j : bucket) {
      Active& other = pool_[j];
      if (other.seen_by == step_) continue;
      other.seen_by = step_;
      if (other.piece.agent != piece.agent) meet(other.piece, piece);
    }
    bucket.push_back(slot);
    ++pool_[slot].cells;
  }

  void meet(const Piece& a, const Piece& b) {
    ++search_.candidate_pairs;
    if (!boxes_overlap(a.box, b.box)) return;
    ++search_.exact_tests;
    for (const Contact& c : contacts(a, b, tolerance_)) {
      raw_.push_back({std::min(a.agent, b.agent), std::max(a.agent, b.agent), c});
    }
  }

  std::vector<AgentPieces> agents_;
  SweepGrid grid_;
  double tolerance_;
  using Next = std::pair<double, std::uint32_t>;  // start time, agent
  std::priority_queue<Next, std::vector<Next>, std::greater<>> queue_;
  std::vector<Active> pool_;
  std::vector<std::uint32_t> free_slots_;
  std::uint64_t step_ = 0;
  std::vector<PairContact> raw_;
  CollisionSearch search_;
};

}  // namespace

CollisionSearch find_collisions(std::vector<AgentPieces> agents, Box area, double max_radius_m,
                                double tolerance) {
  // Cells about two agents across: a piece covers few cells and a cell holds
  // few pieces at a time. The grid stays small however large the map.
  const double cell_size = std::max(1.0, 4.0 * max_radius_m);
  const std::size_t max_cells = std::max<std::size_t>(1 << 16, 16 * agents.size());
  return Sweep(std::move(agents), SweepGrid(area, cell_size, max_cells), tolerance).run();
}

}  // namespace mapfkc::validator
