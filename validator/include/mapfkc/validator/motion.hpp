// An agent's motion re-derived from its plan states as pieces of the plan's
// motion law (format/motion.hpp: move, wait/turn, parked after the last
// state), each with what the sweep needs: the agent, its radius, the state
// that begins it and its bounding box. The collision and obstacle checks
// work on these pieces only.
#pragma once

#include <utility>
#include <vector>

#include "mapfkc/format/grid.hpp"
#include "mapfkc/format/model.hpp"
#include "mapfkc/format/motion.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::validator {

struct Box {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
};

/// A piece of the law (MotionPiece) as one agent's, for the sweep.
struct Piece : MotionPiece {
  double radius_m = 0.0;
  int agent = 0;  // index into Plan::agents
  int state = 0;  // index of the state that begins the piece
  Box box;        // the disk's bounding box over the whole piece
};

/// The pose at `t` (>= piece.t_begin) on `piece`, one of the pieces of an
/// agent whose states are `states`: mapfkc::pose_on with the headings of the
/// piece's first state and of the next (the parked piece keeps the last
/// state's).
Pose pose_on(const Piece& piece, const std::vector<State>& states, double t);

/// The limits one agent is judged against: its model, overridden by options.
struct AgentLimits {
  Model model;
  double tolerance = 1e-6;
};

/// One agent's pieces in order of start time, computed from its states as
/// they are needed, so that a sweep over a long plan holds only the pieces
/// in progress. Segments of no duration (speed jumps, instant turns) and
/// segments with time going backwards give no piece; the last piece is the
/// parked one. A segment whose length does not match its speeds is
/// stretched to join its two states, so that the path stays continuous for
/// the geometric checks.
class AgentPieces {
 public:
  AgentPieces(const PlanAgent& agent, int agent_index, double radius_m);

  bool done() const { return done_; }
  const Piece& current() const { return current_; }
  void advance();

 private:
  /// The next piece by state order; false after the parked one.
  bool next_from_states(Piece& out);

  const std::vector<State>* states_;
  int agent_;
  double radius_;
  std::size_t segment_ = 0;  // the next segment to look at
  bool parked_given_ = false;
  // Only where time goes backwards: the pieces made up front, sorted by start.
  std::vector<Piece> sorted_;
  std::size_t sorted_next_ = 0;
  bool use_sorted_ = false;
  bool done_ = false;
  Piece current_;
};

/// Every agent's pieces, in plan order (for tests and tools; the validator
/// itself walks AgentPieces).
std::vector<Piece> build_pieces(const Plan& plan, const std::vector<AgentLimits>& limits);

}  // namespace mapfkc::validator
