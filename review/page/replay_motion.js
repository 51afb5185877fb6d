// The motion of a plan's agents, as the review page's replay (replay.js)
// draws it: computed from the plan's states with the validator's own motion
// model (formats.md "Plan"; validator/src/motion.cpp, segment_piece):
// constant acceleration between states, a segment whose length does not
// match its speeds stretched to join them, turns in place by the smaller
// angle, parked after the last state, absent before the first. The
// arithmetic is the validator's, operation for operation, on the same
// doubles (the data's numbers read back exactly), so the positions are its
// bits; the browser test compares them.
//
// window.mapfkcMotion(data) takes the page's replay data (review_replay.cpp,
// replay_data_json) and returns the agents' ids, goals, radii and states as
// typed arrays, the plan's time span and pose(agent, t, out).
window.mapfkcMotion = function (data) {
  "use strict";

  // The plan: state k of agent i is states[5k .. 5k+4] = t, x, y, heading, v
  // for offsets[i] <= k < offsets[i + 1].
  var ids = data.ids;
  var n = ids.length;
  var states = new Float64Array(data.states);
  var offsets = new Float64Array(data.offsets);
  var goals = new Float64Array(data.goals);
  var radius = new Float64Array(data.radius);
  var lead = data.lead;
  var indexOfId = new Map();
  var begin = Infinity;
  var end = 0;
  for (var i = 0; i < n; ++i) {
    indexOfId.set(ids[i], i);
    if (offsets[i + 1] > offsets[i]) {
      begin = Math.min(begin, states[5 * offsets[i]]);
      end = Math.max(end, states[5 * (offsets[i + 1] - 1)]);
    }
  }
  if (!isFinite(begin)) begin = 0;
  end = Math.max(end, begin);

  // The state whose piece holds time t: the last state of agent i with
  // t_k <= t (so a segment of no duration is never the one), or -1 before
  // the first state, when the agent is not in the world.
  function stateAt(agent, t) {
    var lo = offsets[agent];
    var hi = offsets[agent + 1] - 1;
    if (hi < lo || !(states[5 * lo] <= t)) return -1;
    while (lo < hi) {
      var mid = Math.floor((lo + hi + 1) / 2);
      if (states[5 * mid] <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  // The signed smaller angle from `from` to `to`, in (-180, 180].
  function turnAngle(from, to) {
    var d = (to - from) % 360;
    if (d > 180) d -= 360;
    if (d <= -180) d += 360;
    return d;
  }

  // Agent `agent`'s pose at t into out (x, y m; heading deg; speed m/s);
  // false when it is not in the world yet. The arithmetic is the
  // validator's, operation for operation, so the positions are its bits.
  function pose(agent, t, out) {
    var k = stateAt(agent, t);
    if (k < 0) return false;
    var a = 5 * k;
    if (k + 1 >= offsets[agent + 1]) {
      out.x = states[a + 1];
      out.y = states[a + 2];
      out.heading = states[a + 3];
      out.speed = 0;
      return true;
    }
    var b = a + 5;
    var ax = states[a + 1];
    var ay = states[a + 2];
    var dx = states[b + 1] - ax;
    var dy = states[b + 2] - ay;
    var length = Math.sqrt(dx * dx + dy * dy);
    var duration = states[b] - states[a];
    var tau = t - states[a];
    if (length === 0) {
      out.x = ax;
      out.y = ay;
      var turn = turnAngle(states[a + 3], states[b + 3]);
      // turn × (τ / T), in the validator's order of operations (the same bits)
      out.heading = (((states[a + 3] + turn * (tau / duration)) % 360) + 360) % 360;
      out.speed = 0;
      return true;
    }
    var dirX = dx / length;
    var dirY = dy / length;
    var va = states[a + 4];
    var vb = states[b + 4];
    var bySpeeds = 0.5 * (va + vb) * duration;
    var c1, c2;
    if (bySpeeds > 0) {
      var scale = length / bySpeeds;
      c1 = va * scale;
      c2 = ((0.5 * (vb - va)) / duration) * scale;
    } else {
      c1 = length / duration;
      c2 = 0;
    }
    var s = (c1 + c2 * tau) * tau;
    out.x = ax + dirX * s;
    out.y = ay + dirY * s;
    out.heading = states[a + 3];
    out.speed = c1 + 2 * c2 * tau;
    return true;
  }

  return {
    ids: ids,
    n: n,
    states: states,
    offsets: offsets,
    goals: goals,
    radius: radius,
    lead: lead,
    indexOfId: indexOfId,
    begin: begin,
    end: end,
    pose: pose,
  };
};
