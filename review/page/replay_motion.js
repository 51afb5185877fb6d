// The motion of a plan's agents, as the review page's replay (replay.js)
// draws it: computed from the plan's states with the validator's own motion
// model (formats.md "Plan"; format/src/motion.cpp, segment_piece):
// constant acceleration between states, a segment whose length does not
// match its speeds stretched to join them, turns in place by the smaller
// angle, parked after the last state, absent before the first. The
// arithmetic is the validator's, operation for operation, on the same
// doubles (the data's numbers read back exactly), so the positions are its
// bits; the browser test compares them.
//
// window.mapfkcMotion(data) takes the page's replay data (review_replay.cpp,
// replay_data_json) and returns the agents' ids, goals and radii as typed
// arrays, the plan's time span, pose(agent, t, out) and path(agent).
//
// The states come as runs of equal pieces (review/src/replay_runs.hpp):
// state j of a run is its base plus j times its piece, the sum the writer
// checked gives the plan's own bits. Nothing is expanded: a run of a
// thousand ticks is one entry here too, so a plan of ten thousand agents
// over five thousand ticks takes the memory of its runs, not its states.
window.mapfkcMotion = function (data) {
  "use strict";

  var ids = data.ids;
  var n = ids.length;
  var goals = new Float64Array(data.goals);
  var radius = new Float64Array(data.radius);
  var lead = data.lead;
  var pieces = new Float64Array(data.pieces);
  var absolute = data.absolute;
  var tokens = data.runs;
  var tokenOffsets = data.offsets;
  var kGroup = data.group;

  // Run r of agent i (agentRun[i] <= r < agentRun[i + 1]): base[5r ..] the
  // state before its own (for a run of pieces) or its one state (written
  // whole: size 0, count 0); its own states are j = 1 .. count (j = 0 for a
  // state written whole): base plus, for each of its size[r] pieces
  // group[at[r] + i] in turn, floor((j + size - 1 - i) / size) times it;
  // first[r] the time of its first own state.
  var runs = 0;
  var grouped = 0;
  for (var q = 0; q < tokens.length; ++q) {
    if (tokens[q] >= 0) {
      var len = (tokens[q] % kGroup) + 1;
      grouped += len;
      q += len;
    }
    ++runs;
  }
  var base = new Float64Array(5 * runs);
  var size = new Uint8Array(runs);
  var at = new Int32Array(runs);
  var group = new Int32Array(grouped);
  var count = new Int32Array(runs);
  var first = new Float64Array(runs);
  var agentRun = new Int32Array(n + 1);
  var begin = Infinity;
  var end = 0;
  var r = 0;
  var filled = 0;
  var last = new Float64Array(5);
  for (var i = 0; i < n; ++i) {
    agentRun[i] = r;
    var from = r;
    for (var k = tokenOffsets[i]; k < tokenOffsets[i + 1]; ++k, ++r) {
      var token = tokens[k];
      var b = 5 * r;
      if (token < 0) {
        var w = 5 * (-1 - token);
        for (var c = 0; c < 5; ++c) base[b + c] = absolute[w + c];
        size[r] = 0;
        count[r] = 0;
        first[r] = base[b];
      } else {
        // The base is the previous run's last state, rebuilt as the writer
        // checked it.
        stateValues(r - 1, count[r - 1], base, b);
        size[r] = (token % kGroup) + 1;
        at[r] = filled;
        group[filled++] = (token - (size[r] - 1)) / kGroup;
        for (var g = 1; g < size[r]; ++g) group[filled++] = tokens[++k];
        count[r] = tokens[++k];
        first[r] = timeOf(r, 1);
      }
    }
    if (r > from) {
      begin = Math.min(begin, first[from]);
      stateValues(r - 1, count[r - 1], last, 0);
      end = Math.max(end, last[0]);
    }
  }
  agentRun[n] = r;
  var indexOfId = new Map();
  for (var a = 0; a < n; ++a) indexOfId.set(ids[a], a);
  if (!isFinite(begin)) begin = 0;
  end = Math.max(end, begin);

  // State j of run `run` into out[to .. to + 4].
  function stateValues(run, j, out, to) {
    var b5 = 5 * run;
    for (var c = 0; c < 5; ++c) out[to + c] = base[b5 + c];
    var len = size[run];
    if (len === 0 || j === 0) return;
    if (len === 1) {
      // The common case, taken once j times: the same operations as below.
      var q5 = 5 * group[at[run]];
      for (var e = 0; e < 5; ++e) out[to + e] = out[to + e] + j * pieces[q5 + e];
      return;
    }
    for (var i = 0; i < len; ++i) {
      var taken = Math.floor((j + len - 1 - i) / len);
      var p5 = 5 * group[at[run] + i];
      for (var d = 0; d < 5; ++d) out[to + d] = out[to + d] + taken * pieces[p5 + d];
    }
  }

  // The time of state j of run `run` (a run of pieces), as stateValues
  // computes it.
  function timeOf(run, j) {
    var time = base[5 * run];
    var len = size[run];
    if (len === 1) return time + j * pieces[5 * group[at[run]]];
    for (var i = 0; i < len; ++i)
      time = time + Math.floor((j + len - 1 - i) / len) * pieces[5 * group[at[run] + i]];
    return time;
  }

  // The state whose piece holds time t, as run and j into found: the last
  // state of the agent with t_k <= t (so a segment of no duration is never
  // the one); false before the first state, when the agent is not in the
  // world.
  // Each agent's run at the last time asked for: a replay playing forward
  // finds its run there or in the next, without a search.
  var found = { run: 0, j: 0 };
  var hint = new Int32Array(n);
  for (var g = 0; g < n; ++g) hint[g] = agentRun[g];
  function stateAt(agent, t) {
    var lo = agentRun[agent];
    var hi = agentRun[agent + 1] - 1;
    if (hi < lo || !(first[lo] <= t)) return false;
    var last = hint[agent];
    if (first[last] <= t && (last === hi || first[last + 1] > t)) {
      lo = last;
    } else if (last < hi && first[last + 1] <= t && (last + 1 === hi || first[last + 2] > t)) {
      lo = last + 1;
    } else {
      while (lo < hi) {
        var mid = (lo + hi + 1) >> 1;
        if (first[mid] <= t) lo = mid;
        else hi = mid - 1;
      }
    }
    hint[agent] = lo;
    found.run = lo;
    if (size[lo] === 0) {
      found.j = 0;
      return true;
    }
    var c = count[lo];
    var j = 1;
    if (c > 1) {
      // A run longer than one piece goes forward in time (dt > 0): the
      // guess, then the exact sums decide.
      var len = size[lo];
      var period = 0;
      for (var i = 0; i < len; ++i) period += pieces[5 * group[at[lo] + i]];
      var guess = (len * (t - base[5 * lo])) / period;
      j = Math.min(c, Math.max(1, Math.floor(guess)));
      while (j < c && timeOf(lo, j + 1) <= t) ++j;
      while (j > 1 && timeOf(lo, j) > t) --j;
    }
    found.j = j;
    return true;
  }

  // The state after (run, j) into next (run, j), or false at the agent's
  // last state.
  var following = { run: 0, j: 0 };
  function nextOf(agent, run, j) {
    if (size[run] > 0 && j < count[run]) {
      following.run = run;
      following.j = j + 1;
      return true;
    }
    if (run + 1 >= agentRun[agent + 1]) return false;
    following.run = run + 1;
    following.j = size[run + 1] === 0 ? 0 : 1;
    return true;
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
  var sa = new Float64Array(5);
  var sb = new Float64Array(5);
  // Each agent's piece at the last time asked for: its two states (the
  // second's time +Infinity after the last state). While t stays on that
  // piece, as it does for most agents from one frame to the next, nothing
  // is searched or rebuilt.
  var pieceFrom = new Float64Array(5 * n);
  var pieceTo = new Float64Array(5 * n);
  var pieceKnown = new Uint8Array(n);
  function pieceAt(agent, t) {
    var a5 = 5 * agent;
    if (pieceKnown[agent] && pieceFrom[a5] <= t && t < pieceTo[a5]) return true;
    pieceKnown[agent] = 0;
    if (!stateAt(agent, t)) return false;
    stateValues(found.run, found.j, pieceFrom, a5);
    if (nextOf(agent, found.run, found.j)) {
      stateValues(following.run, following.j, pieceTo, a5);
    } else {
      pieceTo[a5] = Infinity;
    }
    // A piece of no duration is never the one: the search finds the later state.
    pieceKnown[agent] = pieceTo[a5] > pieceFrom[a5] ? 1 : 0;
    return true;
  }

  function pose(agent, t, out) {
    if (!pieceAt(agent, t)) return false;
    var a5 = 5 * agent;
    for (var c = 0; c < 5; ++c) {
      sa[c] = pieceFrom[a5 + c];
      sb[c] = pieceTo[a5 + c];
    }
    if (sb[0] === Infinity) {
      out.x = sa[1];
      out.y = sa[2];
      out.heading = sa[3];
      out.speed = 0;
      return true;
    }
    var ax = sa[1];
    var ay = sa[2];
    var dx = sb[1] - ax;
    var dy = sb[2] - ay;
    var length = Math.sqrt(dx * dx + dy * dy);
    var duration = sb[0] - sa[0];
    var tau = t - sa[0];
    if (length === 0) {
      out.x = ax;
      out.y = ay;
      var turn = turnAngle(sa[3], sb[3]);
      // turn × (τ / T), in the validator's order of operations (the same bits)
      out.heading = (((sa[3] + turn * (tau / duration)) % 360) + 360) % 360;
      out.speed = 0;
      return true;
    }
    var dirX = dx / length;
    var dirY = dy / length;
    var va = sa[4];
    var vb = sb[4];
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
    out.heading = sa[3];
    out.speed = c1 + 2 * c2 * tau;
    return true;
  }

  // The agent's path as x, y pairs: its first state and the last state of
  // each run (a run's states lie on one line).
  function path(agent) {
    var from = agentRun[agent];
    var to = agentRun[agent + 1];
    var out = new Float64Array(2 * (to - from));
    var v = new Float64Array(5);
    for (var run = from; run < to; ++run) {
      stateValues(run, count[run], v, 0);
      out[2 * (run - from)] = v[1];
      out[2 * (run - from) + 1] = v[2];
    }
    return out;
  }

  return {
    ids: ids,
    n: n,
    states: data.states,
    runs: runs,
    path: path,
    goals: goals,
    radius: radius,
    lead: lead,
    indexOfId: indexOfId,
    begin: begin,
    end: end,
    pose: pose,
  };
};
