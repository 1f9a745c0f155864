// The corner in front, side and top views, drawn from the hard points alone (no kinematics
// here: the server does all of that, and says which points its linkage joins), with points
// that can be dragged in a view's plane.
"use strict";

// Where a design-file path points: "hardpoints.upper_outer" or "actuation.rocker.axis[0]".
function pathTokens(path) {
  const tokens = [];
  for (const part of path.split(".")) {
    const m = part.match(/^([^\[]+)((?:\[\d+\])*)$/);
    if (!m) return null;
    tokens.push(m[1]);
    for (const idx of m[2].matchAll(/\[(\d+)\]/g)) tokens.push(Number(idx[1]));
  }
  return tokens;
}

function getPath(obj, path) {
  let v = obj;
  for (const t of pathTokens(path) || []) {
    if (v === null || typeof v !== "object" || !(t in v)) return undefined;
    v = v[t];
  }
  return v;
}

function setPath(obj, path, value) {
  const tokens = pathTokens(path);
  let v = obj;
  for (let i = 0; i < tokens.length - 1; ++i) v = v[tokens[i]];
  v[tokens[tokens.length - 1]] = value;
}

// The vehicle's directions as indices of a design file's [x, y, z] (docs/conventions.md): slasim is X left,
// Y up, Z forward; ISO 8855 is X forward, Y left, Z up.
function frameAxes(frame) {
  return frame === "iso8855" ? { lateral: 1, vertical: 2, forward: 0 } : { lateral: 0, vertical: 1, forward: 2 };
}

const AXIS_NAMES = ["x", "y", "z"];

// The three views: which file axis runs across (h) and up (v) the picture, and which way.
// Front: seen from ahead, the vehicle's left on the right; side: seen from the left, forward to
// the left; top: from above, forward up.
function viewSpecs(frame) {
  const a = frameAxes(frame);
  return [
    { id: "front", title: "front view", h: a.lateral, hs: 1, v: a.vertical, vs: 1, hWord: "left", vWord: "up" },
    { id: "side", title: "side view (from the left)", h: a.forward, hs: -1, v: a.vertical, vs: 1, hWord: "forward", vWord: "up" },
    { id: "top", title: "top view", h: a.lateral, hs: 1, v: a.forward, vs: 1, hWord: "left", vWord: "forward" },
  ];
}

const SVG_NS = "http://www.w3.org/2000/svg";

function svgEl(name, attrs, parent) {
  const el = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs || {})) el.setAttribute(k, v);
  if (parent) parent.appendChild(el);
  return el;
}

// Draws into `svg` the elements `put` is called for, in order, reusing the element already in each
// place when it has the same tag and setting only the attributes and text that differ: a redraw
// after an edit changes a few coordinates, and building the view's hundred elements anew made the
// frame that shows the edit the page's largest cost while its update was in flight.
class SvgWriter {
  constructor(svg) {
    this.svg = svg;
    this.at = 0;
  }

  // The element drawn next, with exactly `attrs` and, if given, `text`; created true when new.
  put(name, attrs, text) {
    let el = this.svg.children[this.at];
    let created = false;
    if (!el || el.tagName !== name) {
      el = document.createElementNS(SVG_NS, name);
      this.svg.insertBefore(el, this.svg.children[this.at] || null);
      created = true;
    }
    for (const a of Array.from(el.attributes)) if (!(a.name in attrs)) el.removeAttribute(a.name);
    for (const [k, v] of Object.entries(attrs)) {
      const value = String(v);
      if (el.getAttribute(k) !== value) el.setAttribute(k, value);
    }
    if (text !== undefined && el.textContent !== text) el.textContent = text;
    this.at += 1;
    return { el, created };
  }

  // Removes what the last drawing had beyond this one's elements.
  finish() {
    while (this.svg.children.length > this.at) this.svg.lastElementChild.remove();
  }
}

// One view: an SVG of the current design's points and links over the reference's in grey.
class CornerView {
  constructor(container, spec, owner) {
    this.spec = spec;
    this.owner = owner;
    this.width = 340;
    this.height = 260;
    this.svg = svgEl("svg", {
      class: "corner-view", id: "view-" + spec.id, viewBox: `0 0 ${this.width} ${this.height}`,
      width: this.width, height: this.height, role: "img", "aria-label": spec.title,
    });
    container.appendChild(this.svg);
    this.bounds = null;
  }

  // The data-to-pixel mapping, one unit as long across as up (set from the reference design so
  // that the picture holds still while a point is dragged).
  fit(points) {
    let hmin = Infinity, hmax = -Infinity, vmin = Infinity, vmax = -Infinity;
    for (const p of points) {
      const h = this.spec.hs * p[this.spec.h], v = this.spec.vs * p[this.spec.v];
      hmin = Math.min(hmin, h); hmax = Math.max(hmax, h); vmin = Math.min(vmin, v); vmax = Math.max(vmax, v);
    }
    const pad = 0.18 * Math.max(hmax - hmin, vmax - vmin, 1e-9);
    hmin -= pad; hmax += pad; vmin -= pad; vmax += pad;
    const left = 34, top = 24, w = this.width - left - 10, h = this.height - top - 28;
    const scale = Math.min(w / (hmax - hmin), h / (vmax - vmin));
    const hc = 0.5 * (hmin + hmax), vc = 0.5 * (vmin + vmax);
    this.map = { scale, cx: left + w / 2, cy: top + h / 2, hc, vc };
  }

  px(p) {
    const m = this.map;
    return [m.cx + (this.spec.hs * p[this.spec.h] - m.hc) * m.scale, m.cy - (this.spec.vs * p[this.spec.v] - m.vc) * m.scale];
  }

  // Moves a point by a drag of (dx, dy) pixels: only the view's two axes change (or one, locked).
  moved(start, dx, dy, lock) {
    const p = start.slice();
    const s = this.map.scale;
    if (lock !== "v") p[this.spec.h] = start[this.spec.h] + this.spec.hs * dx / s;
    if (lock !== "h") p[this.spec.v] = start[this.spec.v] - this.spec.vs * dy / s;
    return p;
  }

  draw(points, reference, units, marked, segments) {
    const out = new SvgWriter(this.svg);
    out.put("rect", { x: 0, y: 0, width: this.width, height: this.height, fill: "#ffffff" });
    out.put("text", { x: 8, y: 16, class: "view-title" }, this.spec.title);
    const hName = AXIS_NAMES[this.spec.h], vName = AXIS_NAMES[this.spec.v];
    out.put("text", { x: this.width - 8, y: this.height - 8, class: "view-axes", "text-anchor": "end" },
            `${this.spec.hs < 0 ? "−" : ""}${hName} (${this.spec.hs < 0 ? "back" : this.spec.hWord}) → · ` +
            `${vName} (${this.spec.vWord}) ↑ [${units}]`);
    // The ground in the views that show height.
    if (this.spec.id !== "top") {
      const ground = this.px([0, 0, 0]);  // the ground is height 0 in both frames
      out.put("line", { x1: 0, y1: ground[1], x2: this.width, y2: ground[1], class: "ground" });
    }
    // The corner's segments as the server describes its linkage (GET /api/session "drawing"):
    // each joins two points by their design-file fields; one whose point the design does not
    // give (a derived contact patch) is left out.
    const drawLinks = (pts, cls) => {
      for (const { a, b, kind } of segments) {
        if (!pts[a] || !pts[b]) continue;
        const pa = this.px(pts[a]), pb = this.px(pts[b]);
        out.put("line", { x1: pa[0], y1: pa[1], x2: pb[0], y2: pb[1], class: `link ${kind} ${cls}`, "data-a": a, "data-b": b });
      }
    };
    drawLinks(reference, "reference");
    drawLinks(points, "current");
    for (const [field, p] of Object.entries(points)) {
      const [x, y] = this.px(p);
      const { el: c, created } = out.put("circle", {
        cx: x, cy: y, r: 5, class: "point" + (marked && marked === field ? " bad" : ""),
        "data-field": field, tabindex: -1,
      });
      // The point a press drags is the one the circle shows when pressed (a circle is reused).
      if (created) c.addEventListener("pointerdown", (ev) => this.owner.beginDrag(this, c.dataset.field, ev));
      const tip = c.firstElementChild || svgEl("title", {}, c);
      const words = `${field.replace(/^(hardpoints|actuation)\./, "")}: [${p.map((v) => v.toFixed(3)).join(", ")}] ${units}`;
      if (tip.textContent !== words) tip.textContent = words;
    }
    out.finish();
  }
}

// The three views of one design, and the drags on them.
class CornerViews {
  // callbacks: onDragStart(), onDrag(field, point), onDragEnd(changed)
  constructor(container, callbacks) {
    this.container = container;
    this.callbacks = callbacks;
    this.views = [];
    this.lock = "free";  // free | h | v: the toggle; Shift locks to the larger motion
    this.drag = null;
    this.segments = [];  // [{a, b, kind}]: what joins which points (set from the server)
    window.addEventListener("pointermove", (ev) => this.moveDrag(ev));
    window.addEventListener("pointerup", (ev) => this.endDrag(ev));
    window.addEventListener("pointercancel", (ev) => this.endDrag(ev));
  }

  setFrame(frame) {
    if (this.frame === frame) return;
    this.frame = frame;
    this.container.querySelectorAll("svg.corner-view").forEach((el) => el.remove());
    this.views = viewSpecs(frame).map((spec) => new CornerView(this.container, spec, this));
  }

  // Points by field: {"hardpoints.upper_outer": [x, y, z], ...}.
  static pointsOf(design, fields) {
    const out = {};
    for (const f of fields) {
      const p = getPath(design, f);
      if (Array.isArray(p) && p.length === 3 && p.every((v) => typeof v === "number" && isFinite(v))) out[f] = p;
    }
    return out;
  }

  render(design, reference, fields, marked) {
    this.setFrame(design.frame || "slasim");
    const points = CornerViews.pointsOf(design, fields);
    const ref = CornerViews.pointsOf(reference, fields);
    this.lastArgs = [design, reference, fields, marked];
    for (const v of this.views) {
      if (!v.map) v.fit(Object.values(ref).concat(Object.values(points)));
      v.draw(points, ref, design.units || "in", marked, this.segments);
    }
  }

  // Refit every view to the points (after an undo or an accepted optimization moved them far).
  refit() {
    for (const v of this.views) v.map = null;
  }

  beginDrag(view, field, ev) {
    ev.preventDefault();
    const design = this.lastArgs[0];
    const start = getPath(design, field).slice();
    this.drag = { view, field, start, x0: ev.clientX, y0: ev.clientY, moved: false, id: ev.pointerId };
    view.svg.classList.add("dragging");
    this.callbacks.onDragStart(field);
  }

  moveDrag(ev) {
    const d = this.drag;
    if (!d || ev.pointerId !== d.id) return;
    const dx = ev.clientX - d.x0, dy = ev.clientY - d.y0;
    // The view may be drawn scaled (CSS): convert screen pixels to the SVG's own.
    const rect = d.view.svg.getBoundingClientRect();
    const k = d.view.width / rect.width;
    let lock = this.lock === "free" ? null : this.lock;
    if (ev.shiftKey) lock = Math.abs(dx) >= Math.abs(dy) ? "h" : "v";
    const p = d.view.moved(d.start, dx * k, dy * k, lock);
    d.moved = true;
    this.callbacks.onDrag(d.field, p.map((v) => Math.round(v * 1e4) / 1e4));
  }

  endDrag(ev) {
    const d = this.drag;
    if (!d || ev.pointerId !== d.id) return;
    this.drag = null;
    d.view.svg.classList.remove("dragging");
    this.callbacks.onDragEnd(d.moved);
  }
}

// ---- a trade-off front ---------------------------------------------------------------------

// Round tick values across [lo, hi]: 1, 2 or 5 times a power of ten, about `count` of them.
function niceTicks(lo, hi, count) {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const raw = span / Math.max(1, count);
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((k) => k * mag).find((s) => s >= raw) || 10 * mag;
  const ticks = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) ticks.push(Math.abs(v) < 1e-12 * span ? 0 : v);
  return ticks;
}

function tickText(v, ticks) {
  const step = ticks.length > 1 ? Math.abs(ticks[1] - ticks[0]) : Math.abs(v) || 1;
  const digits = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
  return v.toFixed(digits);
}

// The front of an /api/optimize job with "pareto" (docs/serve-api.md): B's statistic against
// A's, one circle per point (filled: every other target and constraint met; hollow red: not),
// each with a tooltip of its values and what it misses. `selected` is the index of the point
// shown (or null); onPick(index) is called when a point is clicked (or Enter on it).
function drawParetoFront(container, front, selected, onPick) {
  while (container.firstChild) container.removeChild(container.firstChild);
  const W = 460, H = 280, left = 64, right = 14, top = 14, bottom = 42;
  const svg = svgEl("svg", {
    class: "pareto-front", viewBox: `0 0 ${W} ${H}`, width: W, height: H, role: "img",
    "aria-label": `trade-off front: ${front.pareto.b.label} against ${front.pareto.a.label}`,
  }, container);
  svgEl("rect", { x: 0, y: 0, width: W, height: H, fill: "#ffffff" }, svg);
  const points = front.pareto.points;
  const shown = points.map((p, i) => ({ p, i })).filter(({ p }) => typeof p.a === "number" && typeof p.b === "number");
  const range = (values) => {
    let lo = Math.min(...values), hi = Math.max(...values);
    if (!(hi > lo)) { const d = Math.abs(lo) * 0.05 || 1; lo -= d; hi += d; }
    const pad = 0.06 * (hi - lo);
    return [lo - pad, hi + pad];
  };
  const [x0, x1] = shown.length ? range(shown.map(({ p }) => p.a)) : [0, 1];
  const [y0, y1] = shown.length ? range(shown.map(({ p }) => p.b)) : [0, 1];
  const w = W - left - right, h = H - top - bottom;
  const px = (a) => left + (a - x0) / (x1 - x0) * w, py = (b) => top + h - (b - y0) / (y1 - y0) * h;
  Object.entries({ "x-min": x0, "x-max": x1, "y-min": y0, "y-max": y1, left, top, width: w, height: h })
    .forEach(([k, v]) => svg.setAttribute("data-" + k, String(v)));
  // Grid, ticks and axis titles.
  const xt = niceTicks(x0, x1, 6), yt = niceTicks(y0, y1, 5);
  for (const v of xt) {
    svgEl("line", { x1: px(v), y1: top, x2: px(v), y2: top + h, class: "grid" }, svg);
    svgEl("text", { x: px(v), y: top + h + 13, class: "tick", "text-anchor": "middle" }, svg).textContent = tickText(v, xt);
  }
  for (const v of yt) {
    svgEl("line", { x1: left, y1: py(v), x2: left + w, y2: py(v), class: "grid" }, svg);
    svgEl("text", { x: left - 4, y: py(v) + 3, class: "tick", "text-anchor": "end" }, svg).textContent = tickText(v, yt);
  }
  svgEl("rect", { x: left, y: top, width: w, height: h, class: "frame" }, svg);
  const A = front.pareto.a, B = front.pareto.b;
  svgEl("text", { x: left + w / 2, y: H - 8, class: "axis-title", "text-anchor": "middle" }, svg).textContent =
    `A: ${A.label} [${A.unit}] (held)`;
  svgEl("text", { x: 12, y: top + h / 2, class: "axis-title", "text-anchor": "middle", transform: `rotate(-90 12 ${top + h / 2})` }, svg)
    .textContent = `B: ${B.label} [${B.unit}] (optimised)`;
  if (shown.length > 1)
    svgEl("polyline", { points: shown.map(({ p }) => `${px(p.a).toFixed(2)},${py(p.b).toFixed(2)}`).join(" "), class: "front-line" }, svg);
  const value = (v, unit) => (v === null || v === undefined ? "n/a" : `${Number(v).toPrecision(6)} ${unit}`);
  for (const { p, i } of shown) {
    const c = svgEl("circle", {
      cx: px(p.a), cy: py(p.b), r: i === selected ? 7 : 5, tabindex: 0, "data-index": i,
      class: "front-point " + (p.met ? "met" : "unmet") + (i === selected ? " selected" : ""),
    }, svg);
    // Which of the other targets and constraints the point misses, by name.
    const misses = [];
    (p.targets || []).forEach((t, j) => { if (!t.met && j !== A.index && j !== B.index) misses.push(front.targets[j].label); });
    (p.constraints || []).forEach((k, j) => { if (!k.met) misses.push(front.constraints[j].label); });
    svgEl("title", {}, c).textContent =
      `point ${i + 1} of ${points.length}\nA ${A.label} = ${value(p.a, A.unit)}\nB ${B.label} = ${value(p.b, B.unit)}\n` +
      (p.met ? "every other target and constraint met" : "not met: " + (misses.join(", ") || "another target or constraint"));
    c.addEventListener("click", () => onPick(i));
    c.addEventListener("keydown", (ev) => { if (ev.key === "Enter" || ev.key === " ") { ev.preventDefault(); onPick(i); } });
  }
  return svg;
}

window.CornerViews = CornerViews;
window.drawParetoFront = drawParetoFront;
window.designPath = { get: getPath, set: setPath, tokens: pathTokens };
