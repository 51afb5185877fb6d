// The exact agent–agent test on one common time window: with both agents on
// single pieces, the squared centre distance is a polynomial of degree ≤ 4 in
// t, and the contact episodes are where it is below (r_i + r_j − ε)², found
// by root isolation (polynomial.hpp), never by sampling.
#pragma once

#include "mapfkc/validator/motion.hpp"
#include "mapfkc/validator/polynomial.hpp"

namespace mapfkc::validator {

/// Where two agents are closer than the sum of their radii minus the tolerance.
struct Contact {
  double t_begin = 0.0;
  double t_end = 0.0;         // kForever when both stay parked in contact
  double t_worst = 0.0;       // first time of the deepest overlap
  double min_distance = 0.0;  // centre distance at t_worst, m
  Point at;                   // the midpoint of the two centres at t_worst
};

/// The relative position b − a as polynomials in τ = t − t0 (degree ≤ 2).
struct RelativeMotion {
  Polynomial dx, dy;
  Polynomial squared_distance() const { return dx * dx + dy * dy; }
};
RelativeMotion relative_motion(const Piece& a, const Piece& b, double t0);

/// Every contact episode of a and b within their common window (touching,
/// at exactly r_a + r_b, is not a contact). An empty window (the pieces only
/// meet at an instant) gives none, unless both pieces last forever.
FixedList<Contact, 3> contacts(const Piece& a, const Piece& b, double tolerance);

}  // namespace mapfkc::validator
