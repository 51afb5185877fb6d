// The review page's replay: every agent drawn on a canvas at any
// time, where replay_motion.js puts it; play, scrub, zoom, pan, hover and
// follow. No libraries, nothing fetched: the data is the page's
// <script id="replay-data">.
(function () {
  "use strict";

  var dataNode = document.getElementById("replay-data");
  var canvas = document.getElementById("canvas");
  if (!dataNode || !canvas) return;
  var data = JSON.parse(dataNode.textContent);
  var stage = document.getElementById("stage");
  var tip = document.getElementById("tip");
  var playButton = document.getElementById("play");
  var slider = document.getElementById("time");
  var clock = document.getElementById("clock");
  var rateSelect = document.getElementById("rate");
  var following = document.getElementById("following");
  var ctx = canvas.getContext("2d");
  var fixed = window.mapfkcFixed;

  var motion = window.mapfkcMotion(data);
  var ids = motion.ids;
  var n = motion.n;
  var pathOf = motion.path;
  var goals = motion.goals;
  var radius = motion.radius;
  var lead = motion.lead;
  var indexOfId = motion.indexOfId;
  var begin = motion.begin;
  var end = motion.end;
  var pose = motion.pose;
  var tasks = data.tasks ? window.mapfkcTasks(data.tasks, indexOfId, data.width) : null;
  var minimap = document.getElementById("minimap");
  var findAgent = document.getElementById("find-agent");
  var findTask = document.getElementById("find-task");

  // Violations by agent id, from the table's rows (in time order), and as
  // episodes to ring while they last: a contact from its start to its end,
  // an instant violation for kInstantS plan seconds after it.
  var kInstantS = 0.5;
  var violationsOf = new Map();
  var episodes = [];
  Array.prototype.forEach.call(document.querySelectorAll("#violations tbody tr[data-agents]"),
    function (row) {
      var t = parseFloat(row.dataset.t);
      var tEnd = row.dataset.tEnd !== undefined ? parseFloat(row.dataset.tEnd) : t + kInstantS;
      var agents = [];
      episodes.push({ from: t, to: Math.max(tEnd, t), klass: row.dataset.class, agents: agents });
      row.dataset.agents.split(" ").forEach(function (text) {
        if (text === "") return;
        var id = parseInt(text, 10);
        if (indexOfId.has(id)) agents.push(indexOfId.get(id));
        if (!violationsOf.has(id)) violationsOf.set(id, []);
        violationsOf.get(id).push({ t: t, type: row.dataset.type, row: row.id });
      });
    });
  violationsOf.forEach(function (list) {
    list.sort(function (p, q) {
      return p.t - q.t;
    });
  });
  // An executed plan's deadlock cycles: their cells, ringed from the time a
  // cycle closes until its repair begins (the rows' data-t, data-t-end).
  var cycles = [];
  Array.prototype.forEach.call(document.querySelectorAll("#deadlocks tbody tr[data-cells]"),
    function (row) {
      var numbers = row.dataset.cells.split(" ").filter(function (text) {
        return text !== "";
      }).map(Number);
      cycles.push({ from: parseFloat(row.dataset.t), to: parseFloat(row.dataset.tEnd), cells: numbers });
    });
  var capped = document.getElementById("cap-note") !== null;
  function nextViolation(id, t) {
    var list = violationsOf.get(id);
    if (!list) return null;
    for (var k = 0; k < list.length; ++k) if (list[k].t >= t - 1e-9) return list[k];
    return null;
  }

  // The map, drawn once, one pixel per cell, into an offscreen canvas that
  // each frame scales (without smoothing). 2^24 cells is the format's own
  // limit (format/limits.hpp, kMaxMapCells), within any browser's canvas.
  var mapCanvas = null;
  if (data.width > 0 && data.height > 0 && data.width * data.height <= 1 << 24) {
    mapCanvas = document.createElement("canvas");
    mapCanvas.width = data.width;
    mapCanvas.height = data.height;
    var mctx = mapCanvas.getContext("2d");
    var image = mctx.createImageData(data.width, data.height);
    var pixels = new Uint32Array(image.data.buffer);
    var free = 0xfff7f5f2; // ABGR in little-endian memory: #f2f5f7
    var blocked = 0xff4a4038; // #38404a
    var runs = data.map;
    for (var y = 0, r = 0; y < data.height; ++y) {
      var count = runs[r++];
      var x = y * data.width;
      for (var j = 0; j < count; ++j) {
        var len = runs[r++];
        pixels.fill(j % 2 === 0 ? free : blocked, x, x + len);
        x += len;
      }
    }
    mctx.putImageData(image, 0, 0);
  }

  // The minimap: the whole map scaled into at most kMinimapPx CSS pixels a
  // side, drawn once (smoothed) into its own background; each frame adds
  // the agents as dots and the view's rectangle.
  var kMinimapPx = 180;
  var miniScale = 1;
  var miniBack = null;
  var miniCtx = null;
  function shapeMinimap() {
    if (!minimap) return;
    var longest = Math.max(1, data.width, data.height);
    var cssScale = Math.min(kMinimapPx / longest, 8);
    var dprNow = window.devicePixelRatio || 1;
    miniScale = cssScale * dprNow;
    minimap.width = Math.max(1, Math.round(data.width * miniScale));
    minimap.height = Math.max(1, Math.round(data.height * miniScale));
    minimap.style.width = minimap.width / dprNow + "px";
    minimap.style.height = minimap.height / dprNow + "px";
    miniCtx = minimap.getContext("2d");
    miniBack = document.createElement("canvas");
    miniBack.width = minimap.width;
    miniBack.height = minimap.height;
    var bctx = miniBack.getContext("2d");
    bctx.fillStyle = "#f2f5f7";
    bctx.fillRect(0, 0, miniBack.width, miniBack.height);
    if (mapCanvas) {
      bctx.imageSmoothingEnabled = true;
      bctx.imageSmoothingQuality = "high";
      bctx.drawImage(mapCanvas, 0, 0, miniBack.width, miniBack.height);
    }
  }
  shapeMinimap();

  // The view: screen px = (world m + 0.5) * scale + offset, in canvas pixels.
  var view = { scale: 1, ox: 0, oy: 0 };
  var dpr = window.devicePixelRatio || 1;
  var t = begin;
  var playing = false;
  var rate = 1;
  var followed = -1;
  var hovered = -1;
  var selected = new Set();
  var xs = new Float64Array(n);
  var ys = new Float64Array(n);
  var heads = new Float64Array(n);
  var speeds = new Float64Array(n);
  var present = new Uint8Array(n);
  var framesDrawn = 0;
  var pending = false;
  var lastNow = null;
  var scratch = { x: 0, y: 0, heading: 0, speed: 0 };
  var activeNow = new Set();
  var currentTask = null;
  var drawnErrands = [];
  var followTask = null;
  // The rings of the violation classes: the CSS variables the page writes
  // from format/class_colours.hpp, the video's colours.
  var rootStyle = getComputedStyle(document.documentElement);
  var kClassColour = {};
  var kClasses = data.classes || [];
  kClasses.forEach(function (klass) {
    kClassColour[klass] = rootStyle.getPropertyValue("--" + klass + "-ring").trim();
  });

  slider.min = String(begin);
  slider.max = String(end);
  slider.step = "any";

  // Whether the view is the whole map, as "fit" makes it: a resize then
  // fits again; once zoomed, panned or following, a resize keeps the
  // view's centre and scale.
  var fitted = true;
  function fit() {
    fitted = true;
    var w = canvas.width;
    var h = canvas.height;
    var s = Math.min(w / Math.max(1, data.width), h / Math.max(1, data.height));
    view.scale = s > 0 ? s : 1;
    view.ox = (w - data.width * view.scale) / 2;
    view.oy = (h - data.height * view.scale) / 2;
  }
  function sx(x) {
    return (x + 0.5) * view.scale + view.ox;
  }
  function sy(y) {
    return (y + 0.5) * view.scale + view.oy;
  }
  function worldOf(px, py) {
    return { x: (px - view.ox) / view.scale - 0.5, y: (py - view.oy) / view.scale - 0.5 };
  }
  function centreOn(x, y) {
    view.ox = canvas.width / 2 - (x + 0.5) * view.scale;
    view.oy = canvas.height / 2 - (y + 0.5) * view.scale;
  }

  // The stage takes the map's proportions, between 300 px and 62 % of the
  // window's height.
  function shapeStage() {
    var wanted = (stage.clientWidth * Math.max(1, data.height)) / Math.max(1, data.width) + 8;
    var height = Math.max(300, Math.min(0.62 * window.innerHeight, 560, wanted));
    stage.style.height = Math.round(height) + "px";
  }

  function resize() {
    shapeStage();

    var w = Math.max(1, Math.round(stage.clientWidth * dpr));
    var h = Math.max(1, Math.round(stage.clientHeight * dpr));
    if (w === canvas.width && h === canvas.height) return;
    var centre = worldOf(canvas.width / 2, canvas.height / 2);
    canvas.width = w;
    canvas.height = h;
    if (fitted) fit();
    else centreOn(centre.x, centre.y);
    schedule();
  }

  function computePoses() {
    for (var a = 0; a < n; ++a) {
      present[a] = pose(a, t, scratch) ? 1 : 0;
      xs[a] = scratch.x;
      ys[a] = scratch.y;
      heads[a] = scratch.heading;
      speeds[a] = scratch.speed;
    }
  }

  // The followed agent's path, its points computed once per agent.
  var pathCache = { agent: -1, points: null };
  function drawPath(agent) {
    if (pathCache.agent !== agent) pathCache = { agent: agent, points: pathOf(agent) };
    var points = pathCache.points;
    if (points.length < 2) return;
    ctx.beginPath();
    ctx.moveTo(sx(points[0]), sy(points[1]));
    for (var k = 2; k < points.length; k += 2) ctx.lineTo(sx(points[k]), sy(points[k + 1]));
    ctx.strokeStyle = "rgba(224, 120, 0, 0.85)";
    ctx.lineWidth = Math.max(1.5 * dpr, 0.12 * view.scale);
    ctx.stroke();
  }

  function drawGoal(agent, colour, size) {
    var gx = sx(goals[2 * agent]);
    var gy = sy(goals[2 * agent + 1]);
    ctx.beginPath();
    ctx.moveTo(gx - size, gy - size);
    ctx.lineTo(gx + size, gy + size);
    ctx.moveTo(gx - size, gy + size);
    ctx.lineTo(gx + size, gy - size);
    ctx.strokeStyle = colour;
    ctx.lineWidth = Math.max(1.5 * dpr, size / 3);
    ctx.stroke();
  }

  function draw() {
    computePoses();
    currentTask = null;
    drawnErrands = [];
    if (followed >= 0 && present[followed]) centreOn(xs[followed], ys[followed]);
    var w = canvas.width;
    var h = canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#d9dee3";
    ctx.fillRect(0, 0, w, h);
    if (mapCanvas) {
      // Only the cells in view: a sixteenth of a large map costs a
      // sixteenth of it.
      ctx.imageSmoothingEnabled = false;
      var c0 = Math.max(0, Math.floor(-view.ox / view.scale));
      var r0 = Math.max(0, Math.floor(-view.oy / view.scale));
      var c1 = Math.min(data.width, Math.ceil((w - view.ox) / view.scale));
      var r1 = Math.min(data.height, Math.ceil((h - view.oy) / view.scale));
      if (c1 > c0 && r1 > r0) {
        ctx.drawImage(mapCanvas, c0, r0, c1 - c0, r1 - r0, view.ox + c0 * view.scale,
          view.oy + r0 * view.scale, (c1 - c0) * view.scale, (r1 - r0) * view.scale);
      }
    }
    var s = view.scale;
    // Goals as small crosses once cells are large enough to tell them apart.
    if (s >= 6 * dpr) {
      ctx.beginPath();
      var g = 0.18 * s;
      for (var a = 0; a < n; ++a) {
        var gx = sx(goals[2 * a]);
        var gy = sy(goals[2 * a + 1]);
        if (gx < -g || gy < -g || gx > w + g || gy > h + g) continue;
        ctx.moveTo(gx - g, gy - g);
        ctx.lineTo(gx + g, gy + g);
        ctx.moveTo(gx - g, gy + g);
        ctx.lineTo(gx + g, gy - g);
      }
      ctx.strokeStyle = "rgba(60, 90, 140, 0.45)";
      ctx.lineWidth = Math.max(1, 0.05 * s);
      ctx.stroke();
    }
    for (var ci = 0; ci < cycles.length; ++ci) {
      var cycle = cycles[ci];
      if (cycle.from > t || cycle.to < t) continue;
      ctx.beginPath();
      for (var cj = 0; cj + 1 < cycle.cells.length; cj += 2)
        ctx.rect(sx(cycle.cells[cj]) - 0.5 * s, sy(cycle.cells[cj + 1]) - 0.5 * s, s, s);
      ctx.strokeStyle = "#c0392b";
      ctx.lineWidth = Math.max(2 * dpr, 0.08 * s);
      ctx.stroke();
    }
    if (followed >= 0) {
      drawPath(followed);
      drawGoal(followed, "#e07800", Math.max(4 * dpr, 0.3 * s));
    }
    // All discs in one path, then the marked ones over them.
    var minR = 1.2 * dpr;
    ctx.beginPath();
    for (var b = 0; b < n; ++b) {
      if (!present[b]) continue;
      var r = Math.max(minR, radius[b] * s);
      var px = sx(xs[b]);
      var py = sy(ys[b]);
      if (px < -r || py < -r || px > w + r || py > h + r) continue;
      ctx.moveTo(px + r, py);
      ctx.arc(px, py, r, 0, 2 * Math.PI);
    }
    ctx.fillStyle = "#3b6fc4";
    ctx.fill();
    // Headings as a tick from the centre, where discs are big enough.
    if (s * 0.3 >= 3 * dpr) {
      ctx.beginPath();
      for (var c = 0; c < n; ++c) {
        if (!present[c]) continue;
        var rr = radius[c] * s;
        var hx = sx(xs[c]);
        var hy = sy(ys[c]);
        if (hx < -rr || hy < -rr || hx > w + rr || hy > h + rr) continue;
        var angle = (heads[c] * Math.PI) / 180;
        var cos = Math.cos(angle);
        var sin = Math.sin(angle);
        // From half the radius out, so that the id in the middle stays clear.
        ctx.moveTo(hx + cos * 0.55 * rr, hy + sin * 0.55 * rr);
        ctx.lineTo(hx + cos * rr, hy + sin * rr);
      }
      ctx.strokeStyle = "#ffffff";
      ctx.lineWidth = Math.max(1, 0.06 * s);
      ctx.stroke();
    }
    function ring(agent, colour, width) {
      if (agent < 0 || !present[agent]) return;
      var rad = Math.max(minR, radius[agent] * s) + width;
      ctx.beginPath();
      ctx.arc(sx(xs[agent]), sy(ys[agent]), rad, 0, 2 * Math.PI);
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.stroke();
    }
    // Violations in progress, in their class's colour; the clicked row's
    // agents in the table's selection colour.
    activeNow = new Set();
    for (var e = 0; e < episodes.length; ++e) {
      var episode = episodes[e];
      if (episode.from > t || episode.to < t) continue;
      for (var m = 0; m < episode.agents.length; ++m) {
        ring(episode.agents[m], kClassColour[episode.klass] || kClassColour[kClasses[0]], 2.5 * dpr);
        activeNow.add(episode.agents[m]);
      }
    }
    selected.forEach(function (agent) {
      ring(agent, "#e0b800", 3.5 * dpr);
    });
    ring(followed, "#e07800", 3 * dpr);
    ring(hovered, "#111111", 2 * dpr);
    // Ids inside discs that can hold them.
    if (radius.length && s * 0.5 >= 9 * dpr) {
      ctx.fillStyle = "#ffffff";
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.font = Math.round(Math.min(0.5 * s, 16 * dpr)) + "px system-ui, sans-serif";
      for (var d = 0; d < n; ++d) {
        if (!present[d]) continue;
        var lx = sx(xs[d]);
        var ly = sy(ys[d]);
        if (lx < 0 || ly < 0 || lx > w || ly > h) continue;
        ctx.fillText(String(ids[d]), lx, ly);
      }
    }
    if (followed >= 0 && tasks) drawErrands(followed);
    drawMinimap();
    slider.value = String(t);
    clock.textContent = fixed(t, 2) + " s of " + fixed(end, 2) + " s";
    playButton.innerHTML = playing ? "&#10074;&#10074;" : "&#9654;";
    playButton.setAttribute("aria-label", playing ? "pause" : "play");
    if (hovered >= 0) showTip(hovered);
    if (followTask) followTask.textContent = currentTask !== null ? " task " + currentTask + " " : "";
    framesDrawn += 1;
  }

  // The followed agent's current task: its errands as numbered squares
  // (grey once reached) joined in their order, from the agent to the next
  // one not yet reached.
  function drawErrands(agent) {
    var tick = Math.floor(t / tasks.tick + 1e-9);
    var task = tasks.heldAt(agent, tick);
    if (task < 0) return;
    var list = tasks.errands(task);
    var s = view.scale;
    var half = Math.max(3 * dpr, 0.42 * s);
    ctx.beginPath();
    ctx.moveTo(sx(xs[agent]), sy(ys[agent]));
    for (var k = 0; k < list.length; ++k) {
      if (list[k].reached >= 0 && list[k].reached <= tick) continue;
      ctx.lineTo(sx(list[k].x), sy(list[k].y));
    }
    ctx.setLineDash([6 * dpr, 4 * dpr]);
    ctx.strokeStyle = "rgba(0, 140, 110, 0.9)";
    ctx.lineWidth = Math.max(1.5 * dpr, 0.08 * s);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.font = Math.round(Math.max(10 * dpr, Math.min(0.55 * s, 18 * dpr))) + "px system-ui, sans-serif";
    for (var e = 0; e < list.length; ++e) {
      var done = list[e].reached >= 0 && list[e].reached <= tick;
      var ex = sx(list[e].x);
      var ey = sy(list[e].y);
      ctx.fillStyle = done ? "rgba(120, 128, 136, 0.85)" : "rgba(0, 140, 110, 0.92)";
      ctx.fillRect(ex - half, ey - half, 2 * half, 2 * half);
      ctx.fillStyle = "#ffffff";
      ctx.fillText(String(e + 1), ex, ey);
    }
    currentTask = tasks.ids[task];
    drawnErrands = list;
  }

  // The minimap's agents are drawn again at most every kMinimapAgentsMs
  // (and when the time jumps): the view's rectangle follows every frame.
  var kMinimapAgentsMs = 150;
  var miniDots = null;
  var miniDotsAt = { now: -Infinity, t: NaN };
  function drawMinimap() {
    if (!miniCtx) return;
    // Shown only while part of the map is out of view.
    var whole = view.ox >= -0.5 && view.oy >= -0.5 &&
      view.ox + data.width * view.scale <= canvas.width + 0.5 &&
      view.oy + data.height * view.scale <= canvas.height + 0.5;
    minimap.hidden = whole;
    if (whole) return;
    var now = performance.now();
    if (!miniDots) {
      miniDots = document.createElement("canvas");
      miniDots.width = minimap.width;
      miniDots.height = minimap.height;
    }
    if (now - miniDotsAt.now >= kMinimapAgentsMs || !(Math.abs(t - miniDotsAt.t) < 5)) {
      miniDotsAt = { now: now, t: t };
      var dctx = miniDots.getContext("2d");
      dctx.drawImage(miniBack, 0, 0);
      var m = miniScale;
      var dot = Math.max(1, Math.round(m));
      dctx.fillStyle = "#3b6fc4";
      dctx.beginPath();
      for (var a = 0; a < n; ++a) {
        if (!present[a]) continue;
        dctx.rect(Math.floor((xs[a] + 0.5) * m), Math.floor((ys[a] + 0.5) * m), dot, dot);
      }
      dctx.fill();
    }
    miniCtx.setTransform(1, 0, 0, 1, 0, 0);
    miniCtx.drawImage(miniDots, 0, 0);
    // The view's rectangle, in map cells.
    var x0 = (-view.ox / view.scale) * m;
    var y0 = (-view.oy / view.scale) * m;
    var vw = (canvas.width / view.scale) * m;
    var vh = (canvas.height / view.scale) * m;
    miniCtx.strokeStyle = "#e07800";
    miniCtx.lineWidth = Math.max(1.5, dpr * 1.5);
    miniCtx.strokeRect(x0, y0, vw, vh);
  }

  function schedule() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(tick);
  }
  function tick(now) {
    pending = false;
    if (playing) {
      if (lastNow !== null) t = Math.min(end, t + ((now - lastNow) / 1000) * rate);
      lastNow = now;
      if (t >= end) playing = false;
    }
    draw();
    if (playing) schedule();
  }

  function seek(time) {
    t = Math.min(end, Math.max(begin, time));
    schedule();
  }
  function play() {
    if (t >= end) t = begin;
    playing = true;
    lastNow = null;
    schedule();
  }
  function pause() {
    playing = false;
    schedule();
  }

  function follow(agent) {
    followed = agent;
    following.textContent = "";
    followTask = null;
    if (agent >= 0) {
      following.append("following agent " + ids[agent] + " ");
      if (tasks) {
        followTask = document.createElement("span");
        followTask.className = "task";
        following.append(followTask);
      }
      var stop = document.createElement("button");
      stop.type = "button";
      stop.textContent = "stop";
      stop.addEventListener("click", function () {
        follow(-1);
      });
      following.append(stop);
      // Its rows in the table, through the agent filter.
      var own = violationsOf.get(ids[agent]);
      var filter = document.getElementById("agent-filter");
      if (own && filter) {
        var rows = document.createElement("button");
        rows.type = "button";
        rows.textContent = own.length + (own.length === 1 ? " violation" : " violations");
        rows.addEventListener("click", function () {
          filter.value = String(ids[agent]);
          filter.dispatchEvent(new Event("input"));
          document.getElementById("violations-section").scrollIntoView({ block: "start" });
        });
        following.append(" ", rows);
      }
      if (view.scale < 8 * dpr) view.scale = 8 * dpr;
      fitted = false;
    }
    schedule();
  }

  function tipText(agent) {
    var id = ids[agent];
    var lines = [
      "agent " + id,
      "speed " + fixed(speeds[agent], 2) + " m/s, heading " + fixed(heads[agent], 0) + "\u00b0",
      "at (" + fixed(xs[agent], 2) + ", " + fixed(ys[agent], 2) + "), goal (" +
        goals[2 * agent] + ", " + goals[2 * agent + 1] + ")",
    ];
    var next = nextViolation(id, t);
    // With the table capped, the rows are not all there is.
    var none = capped ? "no listed violation ahead" : "no violation ahead";
    lines.push(next ? "next violation: " + next.type + " at " + fixed(next.t, 2) + " s" : none);
    return lines.join("\n");
  }
  function showTip(agent) {
    if (!present[agent]) {
      tip.hidden = true;
      return;
    }
    tip.textContent = tipText(agent);
    tip.hidden = false;
    var x = sx(xs[agent]) / dpr;
    var y = sy(ys[agent]) / dpr;
    tip.style.left = Math.min(stage.clientWidth - tip.offsetWidth - 4, x + 14) + "px";
    tip.style.top = Math.max(0, y - tip.offsetHeight - 10) + "px";
  }

  // The agent under canvas pixel (px, py): the nearest whose disc (at least
  // a few pixels wide) holds the point, or -1.
  function agentAt(px, py) {
    var best = -1;
    var bestD = Infinity;
    var grace = 4 * dpr;
    for (var a = 0; a < n; ++a) {
      if (!present[a]) continue;
      var dx = sx(xs[a]) - px;
      var dy = sy(ys[a]) - py;
      var d = Math.sqrt(dx * dx + dy * dy);
      var r = Math.max(radius[a] * view.scale, grace);
      if (d <= r && d < bestD) {
        best = a;
        bestD = d;
      }
    }
    return best;
  }

  function canvasPoint(event) {
    var box = canvas.getBoundingClientRect();
    return { x: (event.clientX - box.left) * dpr, y: (event.clientY - box.top) * dpr };
  }

  // Pointer events: a mouse, a pen or a finger drags to pan and taps to
  // follow; the pointer is captured so that a drag may leave the canvas.
  var drag = null;
  canvas.addEventListener("pointerdown", function (event) {
    if (event.button !== 0) return;
    var at = canvasPoint(event);
    drag = { id: event.pointerId, x: at.x, y: at.y, ox: view.ox, oy: view.oy, moved: false };
    canvas.setPointerCapture(event.pointerId);
  });
  canvas.addEventListener("pointermove", function (event) {
    var at = canvasPoint(event);
    if (drag && drag.id === event.pointerId) {
      if (Math.abs(at.x - drag.x) + Math.abs(at.y - drag.y) > 3 * dpr) drag.moved = true;
      if (drag.moved) {
        if (followed >= 0) follow(-1);
        fitted = false;
        view.ox = drag.ox + at.x - drag.x;
        view.oy = drag.oy + at.y - drag.y;
        schedule();
        return;
      }
    }
    var agent = agentAt(at.x, at.y);
    if (agent !== hovered) {
      hovered = agent;
      if (agent < 0) tip.hidden = true;
      schedule();
    }
  });
  function endDrag(event, click) {
    if (!drag || drag.id !== event.pointerId) return;
    var moved = drag.moved;
    drag = null;
    if (!click || moved) return;
    var at = canvasPoint(event);
    var agent = agentAt(at.x, at.y);
    if (agent >= 0) follow(agent === followed ? -1 : agent);
  }
  canvas.addEventListener("pointerup", function (event) {
    endDrag(event, true);
  });
  canvas.addEventListener("pointercancel", function (event) {
    endDrag(event, false);
  });
  canvas.addEventListener("pointerleave", function () {
    if (drag) return;
    hovered = -1;
    tip.hidden = true;
    schedule();
  });
  canvas.addEventListener(
    "wheel",
    function (event) {
      event.preventDefault();
      var at = canvasPoint(event);
      var factor = Math.exp(-event.deltaY * (event.deltaMode === 1 ? 0.05 : 0.0015));
      var world = worldOf(at.x, at.y);
      view.scale = Math.min(400 * dpr, Math.max(0.01, view.scale * factor));
      fitted = false;
      if (followed < 0) {
        view.ox = at.x - (world.x + 0.5) * view.scale;
        view.oy = at.y - (world.y + 0.5) * view.scale;
      }
      schedule();
    },
    { passive: false },
  );

  playButton.addEventListener("click", function () {
    if (playing) pause();
    else play();
  });
  slider.addEventListener("input", function () {
    seek(parseFloat(slider.value));
  });
  rateSelect.addEventListener("change", function () {
    rate = parseFloat(rateSelect.value) || 1;
  });
  document.getElementById("fit").addEventListener("click", function () {
    follow(-1);
    fit();
    schedule();
  });

  // A violation row: the replay at t - lead, paused, its agents ringed and,
  // when they are not well inside the view, brought to its middle (zoomed in
  // to at least 16 m across).
  function showViolation(time, agentIds) {
    pause();
    follow(-1);
    selected = new Set();
    agentIds.forEach(function (id) {
      if (indexOfId.has(id)) selected.add(indexOfId.get(id));
    });
    var sumX = 0;
    var sumY = 0;
    var count = 0;
    selected.forEach(function (agent) {
      if (pose(agent, time, scratch)) {
        sumX += scratch.x;
        sumY += scratch.y;
        count += 1;
      }
    });
    var wanted = Math.min(canvas.width, canvas.height) / 16;
    var inside = view.scale >= wanted;
    selected.forEach(function (agent) {
      if (!pose(agent, time, scratch)) return;
      var px = sx(scratch.x);
      var py = sy(scratch.y);
      var mx = 0.1 * canvas.width;
      var my = 0.1 * canvas.height;
      if (px < mx || py < my || px > canvas.width - mx || py > canvas.height - my) inside = false;
    });
    if (count > 0 && !inside) {
      if (view.scale < wanted) view.scale = wanted;
      centreOn(sumX / count, sumY / count);
      fitted = false;
    }
    seek(time - lead);
  }

  // Keys, unless typing in a control: space plays and pauses, the arrows
  // step a second (ten with shift), Escape stops following.
  document.addEventListener("keydown", function (event) {
    var target = event.target;
    if (target && /^(INPUT|SELECT|TEXTAREA|BUTTON)$/.test(target.tagName)) return;
    if (target && target.closest && target.closest("#violations")) return;
    if (event.key === " ") {
      if (playing) pause();
      else play();
    } else if (event.key === "ArrowRight" || event.key === "ArrowLeft") {
      seek(t + (event.key === "ArrowRight" ? 1 : -1) * (event.shiftKey ? 10 : 1));
    } else if (event.key === "Escape" && followed >= 0) {
      follow(-1);
    } else {
      return;
    }
    event.preventDefault();
  });

  // The minimap: a click or a drag centres the view there.
  if (minimap) {
    var miniDrag = false;
    var centreFromMinimap = function (event) {
      var box = minimap.getBoundingClientRect();
      var mx = ((event.clientX - box.left) / box.width) * data.width - 0.5;
      var my = ((event.clientY - box.top) / box.height) * data.height - 0.5;
      if (followed >= 0) follow(-1);
      fitted = false;
      centreOn(mx, my);
      schedule();
    };
    minimap.addEventListener("pointerdown", function (event) {
      event.stopPropagation();
      miniDrag = true;
      minimap.setPointerCapture(event.pointerId);
      centreFromMinimap(event);
    });
    minimap.addEventListener("pointermove", function (event) {
      if (miniDrag) centreFromMinimap(event);
    });
    minimap.addEventListener("pointerup", function () {
      miniDrag = false;
    });
  }

  // Search: an agent by id is followed (and zoomed to); a task by id is
  // shown in the tasks panel and its agent followed from when it takes it.
  var showTask = function () {
    return false;
  };
  function findBy(input, act) {
    if (!input) return;
    input.addEventListener("keydown", function (event) {
      if (event.key !== "Enter") return;
      var text = input.value.trim();
      var ok = /^-?\d+$/.test(text) && act(parseInt(text, 10));
      input.setAttribute("aria-invalid", ok ? "false" : "true");
      event.preventDefault();
    });
  }
  findBy(findAgent, function (id) {
    if (!indexOfId.has(id)) return false;
    follow(indexOfId.get(id));
    return true;
  });
  findBy(findTask, function (id) {
    return showTask(id);
  });

  if (typeof ResizeObserver === "function") new ResizeObserver(resize).observe(stage);
  window.addEventListener("resize", resize);
  resize();
  schedule();

  // For the review page's table script and for the browser test.
  window.mapfkcReplay = {
    begin: begin,
    end: end,
    lead: lead,
    agents: n,
    positions: function (time) {
      var out = new Float64Array(2 * n);
      for (var a = 0; a < n; ++a) {
        var ok = pose(a, time, scratch);
        out[2 * a] = ok ? scratch.x : NaN;
        out[2 * a + 1] = ok ? scratch.y : NaN;
      }
      return out;
    },
    seek: seek,
    play: play,
    pause: pause,
    playing: function () {
      return playing;
    },
    time: function () {
      return t;
    },
    setRate: function (value) {
      rate = value;
      rateSelect.value = String(value);
    },
    follow: function (id) {
      follow(indexOfId.has(id) ? indexOfId.get(id) : -1);
    },
    followed: function () {
      return followed >= 0 ? ids[followed] : null;
    },
    selected: function () {
      return Array.from(selected, function (a) {
        return ids[a];
      }).sort(function (p, q) {
        return p - q;
      });
    },
    showViolation: showViolation,
    // Where agent `id` is drawn, in client (CSS) pixels, or null.
    clientPoint: function (id) {
      var a = indexOfId.get(id);
      if (a === undefined || !present[a]) return null;
      var box = canvas.getBoundingClientRect();
      return { x: box.left + sx(xs[a]) / dpr, y: box.top + sy(ys[a]) / dpr };
    },
    // Agents ringed for a violation in progress at the time drawn last.
    active: function () {
      return Array.from(activeNow, function (a) {
        return ids[a];
      }).sort(function (p, q) {
        return p - q;
      });
    },
    hovered: function () {
      return hovered >= 0 ? ids[hovered] : null;
    },
    // Deadlock cycles of an executed plan ringed at the time drawn last.
    cyclesRinged: function () {
      return cycles.filter(function (cycle) {
        return cycle.from <= t && t <= cycle.to;
      }).length;
    },
    framesDrawn: function () {
      return framesDrawn;
    },
    // The task whose errands were drawn last (the followed agent's), or null.
    currentTask: function () {
      return currentTask;
    },
    // Those errands: {x, y, reached (tick or -1)} in their order.
    errands: function () {
      return drawnErrands;
    },
    showTask: function (id) {
      return showTask(id);
    },
    // The view's rectangle in map cells: x, y, width, height.
    viewCells: function () {
      return {
        x: -view.ox / view.scale,
        y: -view.oy / view.scale,
        width: canvas.width / view.scale,
        height: canvas.height / view.scale,
      };
    },
    // A view of `cells` map cells across the canvas's shorter side,
    // centred on (x, y).
    zoomTo: function (x, y, cells) {
      follow(-1);
      fitted = false;
      view.scale = Math.min(canvas.width, canvas.height) / Math.max(1e-9, cells);
      centreOn(x, y);
      schedule();
    },
  };
  if (tasks) showTask = window.mapfkcTaskPanel(tasks, window.mapfkcReplay);

  // The executed plan's rows (repaired agents, deadlock cycles) seek the
  // replay as violation rows do.
  Array.prototype.forEach.call(document.querySelectorAll("table.seeks"), function (table) {
    table.tBodies[0].addEventListener("click", function (event) {
      var row = event.target.closest("tr[data-t]");
      if (!row) return;
      Array.prototype.forEach.call(table.querySelectorAll("tr.selected"), function (other) {
        other.classList.remove("selected");
      });
      row.classList.add("selected");
      var agents = (row.dataset.agents || "").split(" ").filter(function (text) {
        return text !== "";
      }).map(Number);
      showViolation(parseFloat(row.dataset.t), agents);
    });
  });
})();
