#include "mapfkc/validator/contact.hpp"

#include <algorithm>
#include <cmath>

namespace mapfkc::validator {
namespace {

/// The arc length of a piece as a polynomial in τ = t − t0.
Polynomial arc_from(const Piece& p, double t0) {
  const double delta = t0 - p.t_begin;
  Polynomial s;
  s.c[0] = p.arc(delta);
  s.c[1] = p.c1 + 2.0 * p.c2 * delta;
  s.c[2] = p.c2;
  return s;
}

Polynomial scaled(const Polynomial& p, double k) {
  Polynomial q;
  for (std::size_t i = 0; i <= Polynomial::kMaxDegree; ++i) q.c[i] = p.c[i] * k;
  return q;
}

}  // namespace

RelativeMotion relative_motion(const Piece& a, const Piece& b, double t0) {
  RelativeMotion m;
  // Differences of the origins first, so that nearby agents far from the
  // map's origin keep their precision.
  m.dx.c[0] = b.origin.x - a.origin.x;
  m.dy.c[0] = b.origin.y - a.origin.y;
  if (!a.in_place()) {
    const Polynomial s = arc_from(a, t0);
    m.dx = m.dx - scaled(s, a.dir_x);
    m.dy = m.dy - scaled(s, a.dir_y);
  }
  if (!b.in_place()) {
    const Polynomial s = arc_from(b, t0);
    m.dx = m.dx + scaled(s, b.dir_x);
    m.dy = m.dy + scaled(s, b.dir_y);
  }
  return m;
}

FixedList<Contact, 3> contacts(const Piece& a, const Piece& b, double tolerance) {
  FixedList<Contact, 3> found;
  const double lo = std::max(a.t_begin, b.t_begin);
  const double hi = std::min(a.t_end, b.t_end);
  const bool forever = hi == kForever;
  if (!forever && !(hi > lo)) return found;
  const double reach = std::max(0.0, a.radius_m + b.radius_m - tolerance);
  const RelativeMotion m = relative_motion(a, b, lo);
  Polynomial f = m.squared_distance();
  f.c[0] -= reach * reach;

  auto contact_at = [&](double begin, double end, double tau_worst) {
    const double dx = m.dx(tau_worst);
    const double dy = m.dy(tau_worst);
    const Point pa = a.at(lo + tau_worst);
    Contact c;
    c.t_begin = lo + begin;
    c.t_end = end == kForever ? kForever : lo + end;
    c.t_worst = lo + tau_worst;
    c.min_distance = std::hypot(dx, dy);
    c.at = {pa.x + 0.5 * dx, pa.y + 0.5 * dy};
    return c;
  };

  if (forever) {
    // Both parked: the distance is constant from lo on.
    if (f(0.0) < 0.0) found.push_back(contact_at(0.0, kForever, 0.0));
    return found;
  }
  const double duration = hi - lo;
  if (certainly_nonnegative(f, 0.0, duration)) return found;
  for (const Interval& interval : negative_intervals(f, 0.0, duration)) {
    const Extremum deepest = minimum(f, interval.begin, interval.end);
    found.push_back(contact_at(interval.begin, interval.end, deepest.x));
  }
  return found;
}

}  // namespace mapfkc::validator
