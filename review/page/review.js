// The review page's table: sort it, filter it by class, type and agent,
// fold repeated violations of one type and kind into one row that opens, and
// show a violation when its row (or its thumbnail on the violation sheet) is
// clicked: the page's replay (replay.js) seeks to it and rings its agents,
// and the video, when there is one, seeks there too. No libraries; the page
// works without it too.
(function () {
  "use strict";

  var table = document.getElementById("violations");
  var video = document.getElementById("replay");
  if (!table) return;
  var body = table.tBodies[0];
  var rows = Array.prototype.slice.call(body.querySelectorAll("tr[data-index]"));
  var ordered = rows.slice();
  var shown = document.getElementById("shown");
  var typeFilter = document.getElementById("type-filter");
  var agentFilter = document.getElementById("agent-filter");
  var foldBox = document.getElementById("fold");
  // Fewer rows than this of one type and kind stay rows of their own.
  var kFoldAt = 8;

  // Plan time t to the video's time: the video starts at plan time from_s and
  // plays speed plan seconds per second; lead_s plan seconds of run-up.
  function videoTime(t) {
    var from = parseFloat(video.dataset.fromS);
    var speed = parseFloat(video.dataset.speed);
    var lead = parseFloat(video.dataset.leadS);
    var target = Math.max(0, (t - lead - from) / speed);
    if (isFinite(video.duration)) target = Math.min(target, video.duration);
    return target;
  }

  function seekVideo(t) {
    if (!video) return;
    var go = function () {
      video.currentTime = videoTime(t);
    };
    if (video.readyState >= 1) go();
    else video.addEventListener("loadedmetadata", go, { once: true });
  }

  function agentsOf(row) {
    return row.dataset.agents
      .split(" ")
      .filter(function (s) {
        return s !== "";
      })
      .map(function (s) {
        return parseInt(s, 10);
      });
  }

  function select(row, scroll) {
    rows.forEach(function (r) {
      r.classList.remove("selected");
      r.removeAttribute("aria-selected");
    });
    reveal(row);
    row.classList.add("selected");
    row.setAttribute("aria-selected", "true");
    if (scroll) row.scrollIntoView({ block: "center" });
    var t = parseFloat(row.dataset.t);
    seekVideo(t);
    if (window.mapfkcReplay) window.mapfkcReplay.showViolation(t, agentsOf(row));
  }

  body.addEventListener("click", function (event) {
    var row = event.target.closest("tr");
    if (!row) return;
    if (row.classList.contains("group")) toggleGroup(row.dataset.key);
    else select(row, false);
  });
  body.addEventListener("keydown", function (event) {
    if (event.key !== "Enter" && event.key !== " ") return;
    var row = event.target.closest("tr");
    if (!row) return;
    event.preventDefault();
    if (row.classList.contains("group")) toggleGroup(row.dataset.key);
    else select(row, false);
  });

  // Thumbnails of the violation sheet name their row's index, time and
  // agents; one past the table's cap has no row and is shown in the replay.
  Array.prototype.forEach.call(document.querySelectorAll("a[data-violation]"), function (a) {
    a.addEventListener("click", function (event) {
      event.preventDefault();
      var row = document.getElementById("v" + a.dataset.violation);
      if (row) {
        select(row, true);
        return;
      }
      var t = parseFloat(a.dataset.t);
      seekVideo(t);
      if (window.mapfkcReplay) {
        window.mapfkcReplay.showViolation(t, agentsOf(a));
        document.getElementById("replay-section").scrollIntoView({ block: "start" });
      }
    });
  });

  // The timeline of violations: a click on a span seeks the replay and the
  // video to where it begins.
  var timeline = document.getElementById("timeline");
  if (timeline) {
    timeline.addEventListener("click", function (event) {
      var span = event.target.closest("[data-t]");
      if (!span) return;
      var t = parseFloat(span.dataset.t);
      seekVideo(t);
      if (window.mapfkcReplay) {
        window.mapfkcReplay.seek(t);
        document.getElementById("replay-section").scrollIntoView({ block: "start" });
      }
    });
  }

  // Filters: a checkbox per class, a type, an agent id.
  var filters = Array.prototype.slice.call(document.querySelectorAll("input.class-filter"));
  function wantedAgent() {
    var text = agentFilter ? agentFilter.value.trim() : "";
    if (text === "" || !/^-?\d+$/.test(text)) return null;
    return parseInt(text, 10);
  }
  function passes(row, on, type, agent) {
    if (!on[row.dataset.class]) return false;
    if (type && row.dataset.type !== type) return false;
    if (agent !== null && agentsOf(row).indexOf(agent) < 0) return false;
    return true;
  }

  // Folding: rows that pass the filters, grouped by type and kind (the
  // detail's words before its numbers); a group of kFoldAt or more shows as
  // one row where its first member would be, until it is opened.
  var groupRows = new Map();
  var open = new Set();
  function keyOf(row) {
    return row.dataset.type + "|" + (row.dataset.kind || "");
  }
  // "speed jumps at starts"; else "turn_rate violations: turn" (the kind
  // without its trailing "of", "from", ...).
  function groupLabel(type, kind) {
    if (kind === "speed jump" && type === "acceleration") return "speed jumps at starts";
    if (kind === "speed jump" && type === "deceleration") return "speed jumps at stops";
    var words = kind.split(" ").filter(function (w) {
      return w !== "";
    });
    while (words.length && /^(of|from|at|to|in|by|is|the|a)$/.test(words[words.length - 1])) words.pop();
    var what = words.join(" ");
    return type + " violations" + (what && what !== type ? ": " + what : "");
  }
  function groupRow(key, members) {
    var row = groupRows.get(key);
    if (!row) {
      row = document.createElement("tr");
      row.className = "group";
      row.tabIndex = 0;
      row.dataset.key = key;
      var cell = document.createElement("td");
      cell.colSpan = 8;
      row.appendChild(cell);
      groupRows.set(key, row);
    }
    var first = members[0];
    var type = first.dataset.type;
    var agents = new Set();
    var tMin = Infinity;
    var tMax = -Infinity;
    members.forEach(function (r) {
      agentsOf(r).forEach(function (a) {
        agents.add(a);
      });
      var t = parseFloat(r.dataset.t);
      tMin = Math.min(tMin, t);
      tMax = Math.max(tMax, t);
    });
    var names = Array.from(agents).sort(function (p, q) {
      return p - q;
    });
    var agentText = names.length === 1 ? "agent " + names[0] : names.length + " agents";
    var isOpen = open.has(key);
    row.cells[0].innerHTML = "";
    var mark = document.createElement("span");
    mark.className = "fold-mark";
    mark.textContent = isOpen ? "\u25BE" : "\u25B8";
    var klass = document.createElement("span");
    klass.className = "class-" + first.dataset.class;
    klass.textContent = first.dataset.class;
    row.cells[0].append(mark, " " + members.length + " " + groupLabel(type, first.dataset.kind || "") +
      " (" + type + ", ", klass, "), " + agentText + ", " + window.mapfkcFixed(tMin, 2) + "\u2013" +
      window.mapfkcFixed(tMax, 2) + " s \u2014 " + (isOpen ? "click to fold" : "click to list them"));
    row.setAttribute("aria-expanded", isOpen ? "true" : "false");
    return row;
  }
  function toggleGroup(key) {
    if (open.has(key)) open.delete(key);
    else open.add(key);
    render();
  }

  function render() {
    var on = {};
    filters.forEach(function (f) {
      on[f.dataset.class] = f.checked;
    });
    var type = typeFilter ? typeFilter.value : "";
    var agent = wantedAgent();
    var members = new Map();
    ordered.forEach(function (r) {
      r.dataset.pass = passes(r, on, type, agent) ? "1" : "0";
      if (r.dataset.pass === "0") return;
      var key = keyOf(r);
      if (!members.has(key)) members.set(key, []);
      members.get(key).push(r);
    });
    var fold = !foldBox || foldBox.checked;
    var placed = new Set();
    var count = 0;
    var fragment = document.createDocumentFragment();
    ordered.forEach(function (r) {
      var pass = r.dataset.pass === "1";
      var key = keyOf(r);
      var folded = pass && fold && members.get(key).length >= kFoldAt;
      if (folded && !placed.has(key)) {
        placed.add(key);
        var g = groupRow(key, members.get(key));
        g.hidden = false;
        fragment.appendChild(g);
      }
      r.hidden = !pass || (folded && !open.has(key));
      if (pass) count += 1;
      fragment.appendChild(r);
    });
    groupRows.forEach(function (g, key) {
      if (!placed.has(key)) {
        g.hidden = true;
        fragment.appendChild(g);
      }
    });
    body.appendChild(fragment);
    if (shown) {
      shown.textContent = "showing " + count + " of " + rows.length +
        (placed.size ? ", " + placed.size + (placed.size === 1 ? " group" : " groups") +
          " folded" : "");
    }
  }

  // Makes `row` visible: its class, type and agent let through, its group open.
  function reveal(row) {
    filters.forEach(function (f) {
      if (f.dataset.class === row.dataset.class) f.checked = true;
    });
    if (typeFilter && typeFilter.value && typeFilter.value !== row.dataset.type) typeFilter.value = "";
    var agent = wantedAgent();
    if (agentFilter && agent !== null && agentsOf(row).indexOf(agent) < 0) agentFilter.value = "";
    open.add(keyOf(row));
    render();
  }

  filters.forEach(function (f) {
    f.addEventListener("change", render);
  });
  if (typeFilter) typeFilter.addEventListener("change", render);
  if (agentFilter) agentFilter.addEventListener("input", render);
  if (foldBox) foldBox.addEventListener("change", render);

  // Sorting: each header sorts by its column's data-sort values, numbers as
  // numbers; a second click reverses; ties keep the report's order.
  var headers = Array.prototype.slice.call(table.tHead.rows[0].cells);
  function key(row, column, numeric) {
    var text = row.cells[column].dataset.sort;
    if (text === undefined) text = row.cells[column].textContent;
    return numeric ? parseFloat(text) : text;
  }
  function sortBy(column) {
    var header = headers[column];
    var numeric = header.dataset.kind === "num";
    var ascending = header.getAttribute("aria-sort") !== "ascending";
    headers.forEach(function (h) {
      h.removeAttribute("aria-sort");
    });
    header.setAttribute("aria-sort", ascending ? "ascending" : "descending");
    ordered = rows.slice().sort(function (a, b) {
      var ka = key(a, column, numeric);
      var kb = key(b, column, numeric);
      var order = ka < kb ? -1 : ka > kb ? 1 : 0;
      if (numeric && isNaN(ka) !== isNaN(kb)) order = isNaN(ka) ? 1 : -1;
      if (!ascending) order = -order;
      return order || parseInt(a.dataset.index, 10) - parseInt(b.dataset.index, 10);
    });
    render();
  }
  headers.forEach(function (h, column) {
    var button = h.querySelector("button");
    if (button)
      button.addEventListener("click", function () {
        sortBy(column);
      });
  });

  render();
})();
