// The slasim serve page: the design is edited here, every number and plot comes from the server
// (docs/serve-api.md). One request is in flight at a time; edits made meanwhile are coalesced
// into the next one, sent when the reply is in, so a drag never queues up stale work.
"use strict";

const $ = (id) => document.getElementById(id);

const state = {
  session: null,
  design: null,        // the current design, in the design file's form
  reference: null,     // the design loaded at start: the grey curves
  fields: [],          // the design's hard points by design-file field
  targets: null,       // the targets object shown and optimized against, or null
  targetsRejected: false,  // the server refused them: left out until edited
  past: [],            // undo stack of design JSON texts
  future: [],          // redo stack
  result: null,        // {design, start, job, point?}: an optimization result (or a front's point) shown over its start
  front: null,         // {result, start, job}: the last trade-off front traced
  lastGood: null,      // the last successful /api/plots reply
  vehicle: null,       // serve CAR.json: {active: "front" | "rear", front, rear, start}: both axles, one edited at a time
  meta: null,          // GET /api/metadata: the words and units of every metric and summary value, by name
  plotsId: null,       // the /api/plots reply whose plots are shown: the next reply sends what changed since
};

// ---- talking to the server -------------------------------------------------------------

async function api(path, body, method) {
  const init = { method: method || (body === undefined ? "GET" : "POST"), headers: {} };
  if (body !== undefined) {
    init.body = typeof body === "string" ? body : JSON.stringify(body);
    init.headers["Content-Type"] = "application/json";
  }
  const res = await fetch(path, init);
  const type = res.headers.get("Content-Type") || "";
  const payload = type.startsWith("application/json") ? await res.json() : await res.text();
  return { ok: res.ok, status: res.status, payload, headers: res.headers };
}

// Server-Timing "total;dur=1.23" -> 1.23 (ms).
function serverTotal(headers) {
  const h = headers.get("Server-Timing") || "";
  const m = h.match(/total;dur=([0-9.]+)/);
  return m ? Number(m[1]) : NaN;
}

// The browser's timing of the last /api/plots exchange (Resource Timing): when the request
// went out, the first byte of the reply came in and its last byte did.
function resourceTiming() {
  const entries = performance.getEntriesByType("resource").filter((e) => e.name.endsWith("/api/plots"));
  if (performance.getEntriesByType("resource").length > 100) performance.clearResourceTimings();
  return entries.length ? entries[entries.length - 1] : null;
}

// ---- the update loop ---------------------------------------------------------------------

const loop = { inFlight: false, dirty: false, frame: false, editAt: 0, refresh: null };
const timing = { samples: [], last: null, patched: 0, replaced: 0 };  // plots updated in place, plots replaced
window.slasimTiming = timing;  // read by the browser test
let updateCount = 0;

// An edit is sent at once, once the code that made it has run (a microtask: the edits of one
// event are one request); waiting for the next frame would add half a frame on average.
function scheduleUpdate() {
  if (!loop.dirty) loop.editAt = performance.now();
  loop.dirty = true;
  if (!loop.inFlight && !loop.frame) {
    loop.frame = true;
    queueMicrotask(sendUpdate);
  }
}

// A typed edit's views and table are drawn with the plots its update brings, in the same frame,
// rather than at once: a frame of its own, while the update is in flight, took the main thread
// and the two cores (layout, paint and raster, 10-30 ms in a trace) just when the reply came
// in, and the plots waited for it. The field typed in already shows the value. A drag draws its
// views at once: the point follows the pointer. Drawn at the latest 100 ms after the edit.
function refreshWithPlots() {
  if (!loop.refresh) loop.refresh = setTimeout(refreshPending, 100);
}

function refreshPending() {
  if (!loop.refresh) return;
  clearTimeout(loop.refresh);
  loop.refresh = null;
  refresh();
}

async function sendUpdate() {
  loop.frame = false;
  if (!loop.dirty || loop.inFlight) return;
  loop.dirty = false;
  loop.inFlight = true;
  const editAt = loop.editAt;
  const shown = state.result ? state.result.design : state.design;
  const reference = state.result ? state.result.start : state.reference;
  const body = { design: shown, reference };
  if (state.targets && !state.targetsRejected) body.targets = state.targets;
  if (state.plotsId) body.since = state.plotsId;  // the plots come as what changed since the ones shown
  const sentAt = performance.now();
  try {
    const r = await api("/api/plots", body);
    const receivedAt = performance.now();
    const net = resourceTiming();
    refreshPending();
    if (r.ok) {
      showPlots(r.payload);
      clearError();
      if (state.session.vehicle) updateVehicle();
      const swappedAt = performance.now();
      // Every plot is in the document now; the next frame lays it out and paints it, and a task
      // queued from that frame's callback runs once the paint is done.
      requestAnimationFrame(() => setTimeout(() => {
        const paintedAt = performance.now();
        const sample = {
          edit_to_redraw_ms: paintedAt - editAt,
          wait_ms: sentAt - editAt,
          roundtrip_ms: receivedAt - sentAt,
          server_ms: serverTotal(r.headers),
          swap_ms: swappedAt - receivedAt,
          paint_ms: paintedAt - swappedAt,
        };
        if (net) Object.assign(sample, {
          queue_ms: net.requestStart - sentAt,
          ttfb_ms: net.responseStart - net.requestStart,
          download_ms: net.responseEnd - net.responseStart,
          read_ms: receivedAt - net.responseEnd,
        });
        timing.last = sample;
        timing.samples.push(sample);
        if (timing.samples.length > 200) timing.samples.shift();
        $("timing").textContent = `edit → redrawn ${sample.edit_to_redraw_ms.toFixed(0)} ms (server ${sample.server_ms.toFixed(2)} ms)`;
        updateCount += 1;
        document.body.dataset.updates = String(updateCount);
      }, 0));
    } else {
      showError(r.payload);
      document.body.dataset.updates = String(++updateCount);
    }
  } catch (e) {
    refreshPending();
    showError({ error: "the server does not answer (" + e.message + ")", field: "" });
  } finally {
    loop.inFlight = false;
    if (loop.dirty && !loop.frame) {
      loop.frame = true;
      queueMicrotask(sendUpdate);
    }
  }
}

// ---- errors, in place -----------------------------------------------------------------------

function clearMarks() {
  document.querySelectorAll(".bad").forEach((el) => el.classList.remove("bad"));
  document.querySelectorAll("[data-error]").forEach((el) => el.removeAttribute("data-error"));
}

function clearError() {
  $("error").hidden = true;
  $("plots").classList.remove("stale");
  clearMarks();
  state.marked = null;
}

// {"error", "field"}: named at the top, and the row or field it names marked where it is.
function showError(e) {
  clearMarks();
  let field = e.field || "";
  if (field.startsWith("targets")) {
    // The targets are left out of the next requests until they are edited again.
    state.targetsRejected = true;
    $("targets-error").textContent = (field === "targets" ? "" : field.replace(/^targets\./, "") + ": ") + e.error;
    $("targets-edit").open = true;
    scheduleUpdate();
    return;
  }
  if (field === "pareto" || field.startsWith("pareto.")) {
    $("pareto-error").textContent = `${field}: ${e.error}`;
    return;
  }
  field = field.replace(/^(design|reference)\./, "");
  $("error").hidden = false;
  $("error").textContent = (field ? field + ": " : "") + e.error;
  $("plots").classList.add("stale");  // the last good plots stay, dimmed
  state.marked = null;
  for (const el of document.querySelectorAll("[data-field]")) {
    const f = el.dataset.field;
    if (field === f || field.startsWith(f + "[") || field.startsWith(f + ".")) {
      el.classList.add("bad");
      el.setAttribute("data-error", e.error);
      el.title = e.error;
      if (f.includes("hardpoints") || f.startsWith("actuation")) state.marked = f;
    }
  }
  if (state.marked) drawViews();
}

// ---- the design as a table ------------------------------------------------------------------

// At least `digits` decimals (3 by default), and more for a value below 0.1 so that it keeps
// three significant digits (-0.0276 deg/mm, not -0.028), as the console and the reports write
// numbers; round-off below 1e-9 is zero, and zero is never "-0.000".
function fmt(v, digits) {
  if (v === null || v === undefined || !isFinite(v)) return "n/a";
  const min = digits === undefined ? 3 : digits;
  let d = min;
  let x = v;
  if (Math.abs(x) < 1e-9) x = 0;
  else d = Math.min(Math.max(min, 2 - Math.floor(Math.log10(Math.abs(x)))), Math.max(min, 8));
  if (Math.abs(x) < 0.5 * Math.pow(10, -d)) x = 0;
  return x.toFixed(d);
}

function axisHeads(design) {
  const slasim = (design.frame || "slasim") !== "iso8855";
  const u = design.units || "in";
  return slasim ? [`x, left [${u}]`, `y, up [${u}]`, `z, forward [${u}]`] : [`x, forward [${u}]`, `y, left [${u}]`, `z, up [${u}]`];
}

// The hard points the shown design gives, by field (a wheel given by angles has no contact patch).
function presentFields() {
  const shown = state.result ? state.result.design : state.design;
  return state.fields.filter((f) => Array.isArray(designPath.get(shown, f)));
}

// A table's head row of `headings`.
function tableHead(table, headings) {
  const row = table.createTHead().insertRow();
  for (const text of headings) {
    const th = document.createElement("th");
    th.textContent = text;
    row.appendChild(th);
  }
}

function buildHardpointTable() {
  const t = $("hardpoints");
  t.innerHTML = "";
  const fields = presentFields();
  t.dataset.fields = fields.join();
  tableHead(t, ["hard point"].concat(axisHeads(state.design)));
  const body = t.createTBody();
  for (const field of fields) {
    const row = body.insertRow();
    row.dataset.field = field;
    const name = row.insertCell();
    name.className = "name";
    name.textContent = field.replace(/^(hardpoints|actuation)\./, "");  // the names the API and targets use
    for (let axis = 0; axis < 3; ++axis) {
      const input = document.createElement("input");
      input.type = "number";
      input.step = "any";
      input.dataset.point = field;
      input.dataset.axis = String(axis);
      input.setAttribute("aria-label", `${name.textContent}.${"xyz"[axis]}`);
      editable(input, (text) => {
        const v = Number(text);
        const old = designPath.get(state.design, field);
        if (text.trim() === "" || !isFinite(v) || !Array.isArray(old)) return false;
        const p = old.slice();
        p[axis] = v;
        designPath.set(state.design, field, p);
        return true;
      });
      row.insertCell().appendChild(input);
    }
  }
  $("frame-note").textContent = `frame ${state.design.frame || "slasim"}, ${state.design.units || "in"}`;
}

// An input's text set only when it differs: setting it at all makes the browser lay the field out
// again, and an edit refills every field of the page.
function setValue(input, text) {
  if (input.value !== text) input.value = text;
}

// The shown design's points (an optimization's result while it is shown), each coordinate that
// differs from the grey reference marked.
function fillHardpointTable() {
  const shown = state.result ? state.result.design : state.design;
  const reference = state.result ? state.result.start : state.reference;
  for (const input of $("hardpoints").querySelectorAll("input")) {
    const axis = Number(input.dataset.axis);
    const p = designPath.get(shown, input.dataset.point), r = designPath.get(reference, input.dataset.point);
    input.classList.toggle("moved", !!(p && r && p[axis] !== r[axis]));
    if (document.activeElement === input) continue;  // do not fight the user's typing
    setValue(input, p ? String(p[axis]) : "");
  }
}

// An input that edits the design when its value is committed (Enter, or leaving the field; the
// arrows of a number field commit each step), not at every keystroke: typing 15.2 is not sent
// as 1, which would put the upper ball joint below the lower one. Each commit is one undo step.
// `apply(text)` changes state.design, false if the text is not a value (the field is marked).
function editable(input, apply) {
  let committed = null;  // the text last applied (or shown when the field was entered)
  input.addEventListener("focus", () => { committed = input.value; });
  input.addEventListener("input", () => input.classList.remove("invalid"));
  const commit = () => {
    if (state.result || input.value === committed) return;
    committed = input.value;
    const before = JSON.stringify(state.design);
    if (!apply(input.value)) {
      input.classList.add("invalid");
      return;
    }
    input.classList.remove("invalid");
    if (before !== JSON.stringify(state.design)) pushHistory(before);
    refreshWithPlots();
    scheduleUpdate();
  };
  input.addEventListener("change", commit);
  input.addEventListener("keydown", (ev) => { if (ev.key === "Enter") commit(); });
}

// ---- vehicle and analysis settings --------------------------------------------------------

const CHOICES = {
  "vehicle.axle": ["front", "rear"],
  "vehicle.brakes": ["outboard", "inboard", "none"],
  "vehicle.drive": ["none", "inboard", "outboard"],
};

function buildSettings() {
  const box = $("settings");
  box.innerHTML = "";
  for (const block of ["vehicle", "analysis", "steering"]) {
    const values = state.design[block];
    if (!values || typeof values !== "object") continue;
    const group = document.createElement("fieldset");
    const legend = document.createElement("legend");
    legend.textContent = block;
    group.appendChild(legend);
    for (const [key, value] of Object.entries(values)) {
      const field = `${block}.${key}`;
      const label = document.createElement("label");
      label.dataset.field = field;
      label.appendChild(document.createTextNode(key.replace(/_/g, " ") + " "));
      let input;
      if (CHOICES[field]) {
        input = document.createElement("select");
        for (const c of CHOICES[field]) input.appendChild(new Option(c, c));
      } else {
        input = document.createElement("input");
        input.type = typeof value === "number" ? "number" : "text";
        input.step = "any";
      }
      input.dataset.setting = field;
      const numeric = typeof value === "number";
      const apply = (text) => {
        let v = text;
        if (numeric) {
          v = Number(text);
          if (text.trim() === "" || !isFinite(v)) return false;
        }
        designPath.set(state.design, field, v);
        return true;
      };
      if (input.tagName === "SELECT") {
        input.addEventListener("change", () => {
          const before = JSON.stringify(state.design);
          apply(input.value);
          pushHistory(before);
          scheduleUpdate();
        });
      } else {
        editable(input, apply);
      }
      label.appendChild(input);
      group.appendChild(label);
    }
    box.appendChild(group);
  }
  buildWheelAndSprings();
}

// The wheel's static camber and toe, the spring's rate and preload and the anti-roll bar's rate:
// each a number of the design file (docs/design-file.md), checked by the server as a file's is.
const UNITS = {
  in: { angle: "deg", rate: "lbf/in", force: "lbf", bar: "lbf·in/deg" },
  mm: { angle: "deg", rate: "N/mm", force: "N", bar: "N·mm/deg" },
};

function numberSetting(group, field, text, unit, apply) {
  const label = document.createElement("label");
  label.dataset.field = field;
  label.appendChild(document.createTextNode(`${text} [${unit}] `));
  const input = document.createElement("input");
  input.type = "number";
  input.step = "any";
  input.dataset.setting = field;
  editable(input, apply);
  label.appendChild(input);
  group.appendChild(label);
  return input;
}

function fieldset(box, title) {
  const group = document.createElement("fieldset");
  const legend = document.createElement("legend");
  legend.textContent = title;
  group.appendChild(legend);
  box.appendChild(group);
  return group;
}

// A design whose wheel is given by its contact patch or a spindle point takes the angles from
// its first edit of camber or toe on: the point is dropped (the server derives the contact
// patch from the angles) and the other angle keeps its analysed value. Undo brings it back.
function setWheelAngle(key, text) {
  const v = Number(text);
  if (text.trim() === "" || !isFinite(v)) return false;
  const d = state.design;
  if (!d.wheel) {
    const rows = state.lastGood ? state.lastGood.static : [];
    const now = (name) => { const r = rows.find((x) => x.name === name); return r && r.value !== null ? r.value : 0; };
    d.wheel = { static_camber: now("camber"), static_toe: now("toe") };
    delete d.hardpoints.contact_patch;
    delete d.hardpoints.spindle;
  }
  d.wheel[key] = v;
  return true;
}

// An optional number of the actuation block: empty removes it (the server then says what it
// was needed for, as for a file without it).
function setOptional(field, text) {
  if (text.trim() === "") {
    const tokens = designPath.tokens(field);
    const parent = designPath.get(state.design, tokens.slice(0, -1).join("."));
    if (parent) delete parent[tokens[tokens.length - 1]];
    return true;
  }
  const v = Number(text);
  if (!isFinite(v)) return false;
  designPath.set(state.design, field, v);
  return true;
}

function buildWheelAndSprings() {
  const box = $("settings");
  const u = UNITS[state.design.units || "in"] || UNITS.in;
  const wheel = fieldset(box, "wheel");
  wheel.title = "static camber and toe (ISO signs); a wheel given by a contact patch or spindle point is given by these angles once edited";
  numberSetting(wheel, "wheel.static_camber", "static camber", u.angle, (t) => setWheelAngle("static_camber", t));
  numberSetting(wheel, "wheel.static_toe", "static toe", u.angle, (t) => setWheelAngle("static_toe", t));
  const a = state.design.actuation;
  if (!a || !a.spring) return;
  const springs = fieldset(box, "spring and bar");
  numberSetting(springs, "actuation.spring.rate", "spring rate", u.rate, (t) => setOptional("actuation.spring.rate", t));
  numberSetting(springs, "actuation.spring.preload", "spring preload", u.force, (t) => setOptional("actuation.spring.preload", t));
  if (a.anti_roll_bar)
    numberSetting(springs, "actuation.anti_roll_bar.rate", "bar rate", u.bar, (t) => setOptional("actuation.anti_roll_bar.rate", t));
}

// The wheel's angles: the design's own, or (contact patch, spindle) the analysed static values.
function fillWheel() {
  const shown = state.result ? state.result.design : state.design;
  const rows = state.lastGood ? state.lastGood.static : [];
  for (const [key, name] of [["static_camber", "camber"], ["static_toe", "toe"]]) {
    const input = document.querySelector(`[data-setting="wheel.${key}"]`);
    if (!input || document.activeElement === input) continue;
    const r = rows.find((x) => x.name === name);
    setValue(input, shown.wheel ? String(shown.wheel[key] === undefined ? 0 : shown.wheel[key]) : r ? fmt(r.value, 4) : "");
    input.classList.toggle("derived", !shown.wheel);
  }
}

function fillSettings() {
  for (const input of $("settings").querySelectorAll("[data-setting]")) {
    if (document.activeElement === input) continue;
    if (input.dataset.setting.startsWith("wheel.")) continue;
    const v = designPath.get(state.design, input.dataset.setting);
    setValue(input, v === undefined ? "" : String(v));
  }
  fillWheel();
}

// ---- undo and redo ------------------------------------------------------------------------

function pushHistory(before) {
  state.past.push(before);
  if (state.past.length > 500) state.past.shift();
  state.future = [];
  updateButtons();
}

function restore(text) {
  state.design = JSON.parse(text);
  refresh();
  scheduleUpdate();
}

function undo() {
  if (!state.past.length || state.result) return;
  state.future.push(JSON.stringify(state.design));
  restore(state.past.pop());
}

function redo() {
  if (!state.future.length || state.result) return;
  state.past.push(JSON.stringify(state.design));
  restore(state.future.pop());
}

function updateButtons() {
  $("undo").disabled = !state.past.length || !!state.result;
  $("redo").disabled = !state.future.length || !!state.result;
  $("save").disabled = !state.session.can_save;
}

// ---- the views -------------------------------------------------------------------------

let views = null;

function drawViews() {
  const shown = state.result ? state.result.design : state.design;
  const reference = state.result ? state.result.start : state.reference;
  views.render(shown, reference, state.fields, state.marked);
}

// ---- what the server sent back ---------------------------------------------------------

function showPlots(reply) {
  state.lastGood = reply;
  if (reply.drawing && JSON.stringify(reply.drawing) !== JSON.stringify(views.segments)) {
    views.segments = reply.drawing;  // the shown design's linkage, as the server draws it
    drawViews();
  }
  fillWheel();
  const box = $("plots");
  const wanted = new Set();
  for (const p of reply.plots) {
    const id = "fig-" + p.id;
    wanted.add(id);
    let fig = document.getElementById(id);
    if (!fig) {
      fig = document.createElement("figure");
      fig.id = id;
      // The SVG text the plot shows (the browser test compares the plot with it).
      Object.defineProperty(fig, "svgText", { get() { return (this.svgLines || []).join("\n"); } });
      box.appendChild(fig);
    }
    // Our own renderer's SVG (no scripts), from our own server; a plot the edit did not change
    // (the anti-dive curve when the rack moves, say) is not touched, and one that changed only
    // in some of its elements has only those elements updated. The server sends a plot as the
    // lines that changed since the reply the page shows (p.lines), or whole (p.svg).
    if (p.lines && !fig.svgLines) {  // changes to a plot the page does not have: ask for the whole plots again
      state.plotsId = null;
      scheduleUpdate();
      return;
    }
    const changes = p.lines || changedLines(fig.svgLines, p.svg);
    if (changes && !changes.length) continue;
    if (changes && patchSvg(fig, changes)) {
      timing.patched += 1;
    } else {
      const text = p.svg !== undefined ? p.svg : withLines(fig.svgLines, p.lines).join("\n");
      fig.innerHTML = text;
      fig.svgLines = text.split("\n");
      fig.lineElements = lineElements(fig.firstElementChild, fig.svgLines);
      timing.replaced += 1;
    }
  }
  state.plotsId = reply.plots_id;
  for (const fig of Array.from(box.children)) if (!wanted.has(fig.id)) fig.remove();
  valueTable($("static"), reply.static, "at ride height", state.meta.metrics, reply.units);
  valueTable($("summary"), reply.summary, "summary", state.meta.summary, reply.units);
  targetTable($("targets"), reply.targets);
  loadsTable(reply.loads, reply.units);
}

// The member forces of the chosen load case at ride height (the design's loads block), beside the
// start's; hidden for a design without load cases.
function loadsTable(cases, units) {
  const panel = $("loads-panel");
  if (!Array.isArray(cases) || !cases.length) {
    panel.hidden = true;
    return;
  }
  panel.hidden = false;
  const select = $("loads-case");
  const names = cases.map((c) => c.name).join("\n");
  if (select.dataset.names !== names) {
    const keep = select.value;
    select.innerHTML = "";
    for (const c of cases) {
      const o = document.createElement("option");
      o.value = c.name;
      o.textContent = c.name;
      select.appendChild(o);
    }
    if (cases.some((c) => c.name === keep)) select.value = keep;
    select.dataset.names = names;
    select.onchange = () => state.lastGood && loadsTable(state.lastGood.loads, state.lastGood.units);
  }
  const chosen = cases.find((c) => c.name === select.value) || cases[0];
  const table = $("loads");
  table.innerHTML = "";
  tableHead(table, ["member", "force", "start", "unit"]);
  const body = table.createTBody();
  const unit = units === "mm" ? "N" : "lbf";
  for (const m of chosen.members) {
    const row = body.insertRow();
    row.dataset.name = m.name;
    const changed = m.force !== null && m.reference !== null && fmt(m.force, 1) !== fmt(m.reference, 1);
    [m.label, fmt(m.force, 1), fmt(m.reference, 1), unit].forEach((text, i) => {
      const c = row.insertCell();
      c.textContent = text;
      if (i === 0 || i === 3) c.className = "name";
      if (i === 1) {
        c.className = "value" + (changed ? " changed" : "");
        c.dataset.value = m.force === null ? "" : String(m.force);
      }
    });
  }
}

// ---- a plot updated in place ----------------------------------------------------------------
// The renderer writes one element per line (a legend entry or a clip path: a few), so a plot
// redrawn after an edit is the last one with some lines changed: the moved curve, the ticks and
// grid of a rescaled axis. Those elements get their new attributes and text; everything else,
// and what the browser knows of it (style, layout, shaped text), stays.

const START_TAG = /<([a-zA-Z][\w:-]*)((?:\s+[\w:-]+="[^"]*")*)\s*(\/?)>([^<]*)/g;
const ATTRIBUTE = /([\w:-]+)="([^"]*)"/g;
const ENTITIES = { amp: "&", lt: "<", gt: ">", quot: '"', apos: "'" };
const decoded = (t) => t.replace(/&(amp|lt|gt|quot|apos|#(\d+)|#x([0-9a-fA-F]+));/g,
  (m, name, dec, hex) => ENTITIES[name] || String.fromCodePoint(dec ? Number(dec) : parseInt(hex, 16)));

// The elements each line of `lines` starts, in document order, from the SVG parsed from them.
function lineElements(svg, lines) {
  if (!svg) return null;
  const all = [svg, ...svg.querySelectorAll("*")];
  let next = 0;
  const out = lines.map((line) => {
    const n = (line.match(/<[a-zA-Z]/g) || []).length;
    const els = all.slice(next, next + n);
    next += n;
    return els;
  });
  return next === all.length ? out : null;
}

// The lines of `text` that differ from `old`'s, as [index, line] pairs; null when the two have
// not as many lines.
function changedLines(old, text) {
  const lines = text.split("\n");
  if (!old || old.length !== lines.length) return null;
  const changes = [];
  lines.forEach((line, i) => line !== old[i] && changes.push([i, line]));
  return changes;
}

// `lines` with the [index, line] changes made.
function withLines(lines, changes) {
  const out = lines.slice();
  for (const [i, line] of changes) out[i] = line;
  return out;
}

// Updates fig's SVG by the [index, line] changes of its lines, element by element; false
// (nothing changed) when a changed line has other elements than the one it replaces, and the SVG
// must be replaced whole.
function patchSvg(fig, lineChanges) {
  const old = fig.svgLines, els = fig.lineElements;
  if (!old || !els) return false;
  const changes = [];
  for (const [i, line] of lineChanges) {
    if (!(i < old.length)) return false;
    const tags = Array.from(line.matchAll(START_TAG));
    if (tags.length !== els[i].length || !tags.every((t, k) => t[1] === els[i][k].tagName)) return false;
    if ((line.match(/<[a-zA-Z]/g) || []).length !== tags.length) return false;
    changes.push([i, line, tags]);
  }
  for (const [i, line, tags] of changes) {
    tags.forEach((t, k) => {
      const el = els[i][k];
      const attrs = new Map(Array.from(t[2].matchAll(ATTRIBUTE), (a) => [a[1], decoded(a[2])]));
      for (const a of Array.from(el.attributes)) if (!attrs.has(a.name)) el.removeAttribute(a.name);
      for (const [name, value] of attrs) if (el.getAttribute(name) !== value) el.setAttribute(name, value);
      if (el.tagName === "text") setText(el, decoded(t[4]));
    });
    old[i] = line;
  }
  return true;
}

// The registry's entry of a row (a metric or a summary value, by its name): its label, its unit
// in the design's unit and the decimals it is shown to, from GET /api/metadata.
function described(r, entries, units) {
  const e = entries.get(r.name);
  return e ? { label: e.label, unit: e.unit[units], decimals: e.decimals } : { label: r.name, unit: "", decimals: 3 };
}

function valueTable(table, rows, head, entries, units) {
  // The same rows as last time (every edit but one that adds a block): only the numbers change.
  const key = units + ":" + rows.map((r) => r.name).join(",");
  if (table.dataset.rows === key) {
    table.querySelectorAll("tbody tr").forEach((row, i) => fillValueRow(row, rows[i], described(rows[i], entries, units)));
    return;
  }
  table.dataset.rows = key;
  table.innerHTML = "";
  tableHead(table, [head, "value", "start", "unit"]);
  const body = table.createTBody();
  for (const r of rows) {
    const row = body.insertRow();
    row.dataset.name = r.name;
    for (let i = 0; i < 4; ++i) row.insertCell().className = i === 0 || i === 3 ? "name" : "";
    const d = described(r, entries, units);
    row.cells[0].textContent = d.label;
    row.cells[3].textContent = d.unit;
    fillValueRow(row, r, d);
  }
}

function fillValueRow(row, r, d) {
  const digits = d.decimals;
  const changed = r.value !== null && r.reference !== null && fmt(r.value, digits) !== fmt(r.reference, digits);
  const value = row.cells[1];
  setText(value, fmt(r.value, digits));
  const cls = "value" + (changed ? " changed" : "");
  if (value.className !== cls) value.className = cls;
  value.dataset.value = r.value === null ? "" : String(r.value);
  setText(row.cells[2], fmt(r.reference, digits));
}

// A cell's text set only when it differs: a new text node is laid out again, and most of an
// update's numbers are the same as before (the start's column always).
function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

function targetTable(table, rows) {
  // The same rows, or the same "no targets" line, as last time: nothing is built again.
  const key = rows.length ? JSON.stringify(rows) : state.targets ? "none" : "no file";
  if (table.dataset.shown === key) return;
  table.dataset.shown = key;
  table.innerHTML = "";
  if (!rows.length) {
    const c = table.insertRow().insertCell();
    c.textContent = state.targets ? "no targets" : "no targets file: load or edit one below";
    c.className = "name";
    return;
  }
  tableHead(table, ["target", "desired", "value", "start", "unit", "met"]);
  const body = table.createTBody();
  let met = 0;
  for (const r of rows) {
    const row = body.insertRow();
    row.className = r.met ? "met" : "unmet";
    met += r.met ? 1 : 0;
    const digits = r.unit === "%" ? 2 : 4;
    row.dataset.label = r.label;
    [r.label, r.desired, fmt(r.value, digits), fmt(r.reference, digits), r.unit,
     r.met ? "yes" : `no (short by ${fmt(r.shortfall, 4)})`].forEach((text, i) => {
      const c = row.insertCell();
      c.textContent = text;
      if (i === 0 || i === 4) c.className = "name";
      if (i === 2) { c.className = "value"; c.dataset.value = r.value === null ? "" : String(r.value); }
      if (i === 5) c.className = r.met ? "yes" : "no";
    });
  }
  table.dataset.met = `${met}/${rows.length}`;
  const cap = table.createCaption();
  cap.textContent = `${met}/${rows.length} met`;
  cap.className = met === rows.length ? "yes" : "no";
}

// ---- targets ---------------------------------------------------------------------------

function setTargetsText(text) {
  $("targets-text").value = text;
  parseTargets();
}

function parseTargets() {
  const text = $("targets-text").value.trim();
  state.targetsRejected = false;
  $("targets-error").textContent = "";
  if (!text) {
    state.targets = null;
  } else {
    try {
      const t = JSON.parse(text);
      if (t === null || typeof t !== "object" || Array.isArray(t)) throw new Error("a targets file is a JSON object");
      state.targets = t;
    } catch (e) {
      $("targets-error").textContent = "not valid JSON: " + e.message;
      state.targets = null;
    }
  }
  fillParetoTargets();
  updateJobButtons();
  scheduleUpdate();
}

// The label a target has in the API's replies (metric.statistic; other motions lead with theirs).
function targetLabel(t) {
  if (!t || typeof t !== "object") return "?";
  const motion = t.motion && t.motion !== "heave" ? t.motion + "." : "";
  return `${motion}${t.metric}.${t.statistic}`;
}

// The trade-off's A and B: every target of the loaded targets, by index (the API takes either).
function fillParetoTargets() {
  const list = state.targets && Array.isArray(state.targets.targets) ? state.targets.targets : [];
  for (const [id, fallback] of [["pareto-a", 0], ["pareto-b", 1]]) {
    const select = $(id);
    const keep = select.value;
    select.innerHTML = "";
    list.forEach((t, i) => select.appendChild(new Option(`${i}: ${targetLabel(t)}`, String(i))));
    if (keep !== "" && Number(keep) < list.length) select.value = keep;
    else if (fallback < list.length) select.value = String(fallback);
  }
}

// ---- optimize and trade-off fronts -------------------------------------------------------

let poll = null;

function updateJobButtons() {
  const busy = poll !== null;
  const n = state.targets && Array.isArray(state.targets.targets) ? state.targets.targets.length : 0;
  $("optimize").disabled = busy || !state.targets;
  $("pareto-run").disabled = busy || n < 2;
}

// Starts a job (POST /api/optimize with `body`), shows its progress until it ends, with Cancel,
// and hands a finished job's result to onDone(result, start, job). The page stays responsive:
// the job is polled, not waited on.
async function runJob(body, onDone) {
  if (!state.targets || state.result || poll !== null) return;
  $("optimize").disabled = true;
  $("pareto-run").disabled = true;
  $("pareto-error").textContent = "";
  $("progress").textContent = "starting…";
  const start = JSON.parse(JSON.stringify(state.design));
  const r = await api("/api/optimize", Object.assign({ design: start, targets: state.targets }, body));
  if (!r.ok) {
    updateJobButtons();
    $("progress").textContent = "";
    showError(r.payload);  // bad targets are named beside them, a bad trade-off beside it, anything else at the top
    return;
  }
  const job = r.payload.job;
  $("cancel").disabled = false;
  $("cancel").onclick = () => api("/api/optimize/" + job, undefined, "DELETE");
  poll = setInterval(async () => {
    const s = await api("/api/optimize/" + job);
    if (!s.ok || poll === null) return;
    const p = s.payload.progress;
    const merit = p.best_merit === null ? "n/a" : Number(p.best_merit).toExponential(3);
    const running = s.payload.state === "running";
    $("progress").textContent = `${running ? "running: " + p.stage : s.payload.state}, ${p.evaluations} evaluations, ` +
                                `best merit ${merit}, ${fmt(p.seconds, 2)} s`;
    if (running) return;
    clearInterval(poll);
    poll = null;
    $("cancel").disabled = true;
    updateJobButtons();
    if (s.payload.state === "failed") {
      showError({ error: "optimize failed: " + (s.payload.error || "unknown"), field: "" });
      return;
    }
    if (s.payload.state === "cancelled") {
      // What was found before the stop: an optimization's best design, a front's points reached.
      $("progress").textContent = `cancelled after ${p.evaluations} evaluations`;
      if (!s.payload.result) return;
    }
    onDone(s.payload.result, start, job);
  }, 120);
}

function startOptimize() {
  return runJob({}, (result, start, job) => showResult(result, start, job));
}

function startPareto() {
  const a = Number($("pareto-a").value), b = Number($("pareto-b").value);
  const points = Number($("pareto-points").value);
  return runJob({ pareto: { a, b, points } }, (result, start, job) => {
    state.front = { result, start, job };
    drawFront();
  });
}

// The front, its selected point (the one shown as the candidate) highlighted.
function drawFront() {
  const f = state.front;
  const box = $("pareto-plot");
  if (!f) { box.hidden = true; $("pareto-note").hidden = true; return; }
  const selected = state.result && state.result.front === f ? state.result.point : null;
  drawParetoFront(box, f.result, selected, (i) => showPoint(i));
  box.hidden = false;
  box.dataset.job = f.job;
  box.dataset.selected = selected === null ? "" : String(selected);
  const points = f.result.pareto.points;
  const met = points.filter((p) => p.met).length;
  $("pareto-note").hidden = false;
  $("pareto-note").textContent = `${points.length} points (${met} meet every other target and constraint) in ` +
    `${fmt(f.result.seconds, 2)} s; A's reachable range ${fmt(f.result.pareto.a_min, 4)} to ${fmt(f.result.pareto.a_max, 4)} ` +
    `${f.result.pareto.a.unit}. Click a point to show its design over the design the front was traced from.`;
}

// A point of the front as the candidate, as a finished optimize's result is shown.
function showPoint(i) {
  const f = state.front;
  if (!f || poll !== null) return;
  const front = f.result, p = front.pareto.points[i];
  const A = front.pareto.a, B = front.pareto.b;
  const rows = front.targets.map((t, j) => ({
    label: t.label + (j === A.index ? " (A)" : j === B.index ? " (B)" : ""),
    desired: t.desired, start: t.start, result: p.targets[j].result, unit: t.unit, met: p.targets[j].met,
  }));
  const verdict = `Point ${i + 1} of ${front.pareto.points.length} of the trade-off: A ${A.label} = ${fmt(p.a, 4)} ${A.unit}, ` +
    `B ${B.label} = ${fmt(p.b, 4)} ${B.unit}; ` +
    (p.met ? "every other target and constraint met" : "another target or constraint is not met") +
    ". The plots show this point's design over the design the front was traced from (grey).";
  showCandidate({ design: p.design, start: f.start, job: f.job, front: f, point: i }, verdict, p.met, rows);
}

function showResult(result, start, job) {
  const met = result.targets.filter((t) => t.met).length;
  const verdict =
    `${met}/${result.targets.length} met` + (result.all_met ? "" : " (the best compromise found)") +
    `; movement ${fmt(result.movement.length)} ${result.units}; ${result.evaluations} evaluations in ${fmt(result.seconds, 2)} s` +
    ". The plots show the result over its start (grey).";
  const rows = result.targets.map((r) => ({
    label: `${r.metric}.${r.statistic}`, desired: r.desired, start: r.start, result: r.result, unit: r.unit, met: r.met,
  }));
  showCandidate({ design: result.design, start, job, summary: result }, verdict, result.all_met, rows);
}

// Shows a candidate design over its start in every view, plot and table, with Accept and Discard.
function showCandidate(candidate, verdict, ok, rows) {
  state.result = candidate;
  $("result").hidden = false;
  $("result-verdict").textContent = verdict;
  $("result-verdict").className = "verdict " + (ok ? "yes" : "no");
  const t = $("result-targets");
  t.innerHTML = "";
  tableHead(t, ["target", "desired", "start", "result", "unit", "met"]);
  for (const r of rows) {
    const row = t.insertRow();
    row.className = r.met ? "met" : "unmet";
    [r.label, r.desired, fmt(r.start, 4), fmt(r.result, 4), r.unit, r.met ? "yes" : "no"].forEach((text, i) => {
      const c = row.insertCell();
      c.textContent = text;
      if (i === 0 || i === 4) c.className = "name";
      if (i === 3) c.dataset.value = r.result === null ? "" : String(r.result);
      if (i === 5) c.className = r.met ? "yes" : "no";
    });
  }
  $("reference-name").textContent = candidate.front ? "the design the front was traced from" : "the start of the optimization";
  document.body.classList.add("showing-result");
  updateButtons();
  views.refit();
  fillHardpointTable();
  drawViews();
  drawFront();
  scheduleUpdate();
}

function endResult(accept) {
  if (!state.result) return;
  if (accept) {
    pushHistory(JSON.stringify(state.design));
    state.design = JSON.parse(JSON.stringify(state.result.design));
  }
  state.result = null;
  $("result").hidden = true;
  $("reference-name").textContent = "the design loaded at start";
  document.body.classList.remove("showing-result");
  refresh();
  drawFront();
  scheduleUpdate();
}

// ---- sensitivity and scans -------------------------------------------------------------

async function runSensitivity() {
  const stat = $("sens-stat").value.trim();
  const list = $("sens-list");
  list.innerHTML = "";
  const r = await api("/api/sensitivity", { design: state.design, metrics: [stat] });
  if (!r.ok) {
    const li = document.createElement("li");
    li.className = "field-error";
    li.textContent = (r.payload.field ? r.payload.field + ": " : "") + r.payload.error;
    list.appendChild(li);
    return;
  }
  const s = r.payload;
  const row = s.jacobian[0];
  const unit = s.units.jacobian[s.statistics[0]];
  const order = row.map((v, i) => i).sort((a, b) => Math.abs(row[b]) - Math.abs(row[a]));
  const top = order.slice(0, 10);
  const largest = Math.abs(row[top[0]]) || 1;
  for (const i of top) {
    const li = document.createElement("li");
    li.dataset.coordinate = s.coordinates[i];
    const bar = document.createElement("span");
    bar.className = "bar " + (row[i] < 0 ? "neg" : "pos");
    bar.style.width = (60 * Math.abs(row[i]) / largest).toFixed(1) + "px";
    li.appendChild(bar);
    li.appendChild(document.createTextNode(` ${s.coordinates[i]}  ${row[i] >= 0 ? "+" : ""}${row[i].toFixed(5)} ${unit}`));
    li.addEventListener("click", () => {
      const [point, axis] = splitCoordinate(s.coordinates[i]);
      $("scan-point").value = point;
      $("scan-axis").value = axis;
    });
    list.appendChild(li);
  }
  const cap = document.createElement("li");
  cap.className = "note";
  cap.textContent = `${s.statistics[0]} = ${fmt(s.values[0], 4)} ${s.units.statistics[s.statistics[0]]}; click a row to scan it`;
  list.prepend(cap);
}

function splitCoordinate(c) {
  const dot = c.lastIndexOf(".");
  return [c.slice(0, dot), c.slice(dot + 1)];
}

async function runScan() {
  const point = $("scan-point").value, axis = $("scan-axis").value;
  const field = (state.session.points.find((p) => p.name === point) || {}).field;
  const p = designPath.get(state.design, field);
  const span = Number($("scan-span").value) || 1;
  const centre = p ? p["xyz".indexOf(axis)] : 0;
  const body = {
    design: state.design, point, axis, from: centre - span, to: centre + span,
    steps: Number($("scan-steps").value) || 10, metrics: [$("sens-stat").value.trim()],
  };
  const r = await api("/api/scan", body);
  const t = $("scan-table");
  t.innerHTML = "";
  if (!r.ok) {
    const c = t.insertRow().insertCell();
    c.className = "field-error";
    c.textContent = (r.payload.field ? r.payload.field + ": " : "") + r.payload.error;
    return;
  }
  const s = r.payload;
  tableHead(t, [`${s.coordinate} [${s.unit}]`, `${s.statistics[0]} [${s.statistic_units[0]}]`]);
  for (const row of s.rows) {
    const tr = t.insertRow();
    tr.insertCell().textContent = fmt(row.value, 4);
    tr.insertCell().textContent = row.feasible ? fmt(row.statistics[0], 4) : row.why;
    if (Math.abs(row.value - centre) < 1e-9) tr.className = "current";
  }
}

// ---- files -----------------------------------------------------------------------------

async function download(path) {
  const res = await fetch(path, { method: "POST", body: JSON.stringify(state.design), headers: { "Content-Type": "application/json" } });
  if (!res.ok) {
    showError(await res.json());
    return;
  }
  const disposition = res.headers.get("Content-Disposition") || "";
  const m = disposition.match(/filename="([^"]+)"/);
  const blob = await res.blob();
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = m ? m[1] : "design";
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

async function save() {
  if (!state.session.can_save) return;
  const r = await api("/api/save", state.design);
  if (r.ok) $("status-text").textContent = `saved to ${r.payload.saved}`;
  else showError(r.payload);
}

// ---- the whole car (slasim serve CAR.json) --------------------------------------------------

// Both axles as the page holds them: the one being edited is state.design.
function vehicleAxles() {
  const v = state.vehicle;
  return { front: v.active === "front" ? state.design : v.front, rear: v.active === "rear" ? state.design : v.rear };
}

// The car's values for the current axles, beside the start's, in the left column.
async function updateVehicle() {
  const r = await api("/api/vehicle", vehicleAxles());
  if (!r.ok) {
    showError(r.payload);  // the axle's own errors come with the plots' reply; this one is the car's (a wheelbase edited away from it)
    return;
  }
  if (!state.vehicle.start) state.vehicle.start = r.payload.values;
  const start = new Map(state.vehicle.start.map((v) => [v.key, v.value]));
  const table = $("vehicle");
  table.innerHTML = "";
  tableHead(table, ["value", "now", "start", "unit"]);
  const body = table.createTBody();
  for (const v of r.payload.values) {
    const row = body.insertRow();
    row.dataset.key = v.key;
    const was = start.get(v.key);
    const changed = v.value !== null && was !== undefined && was !== null && fmt(v.value, v.decimals) !== fmt(was, v.decimals);
    [v.label, fmt(v.value, v.decimals), was === undefined ? "" : fmt(was, v.decimals), v.unit].forEach((text, i) => {
      const c = row.insertCell();
      c.textContent = text;
      if (i === 0 || i === 3) c.className = "name";
      if (i === 1) c.className = "value" + (changed ? " changed" : "");
    });
  }
  $("vehicle-panel").hidden = false;
}

// Edit the other axle: the one left keeps its edits; undo starts afresh for the axle taken up.
function switchAxle(to) {
  const v = state.vehicle;
  if (to === v.active) return;
  v[v.active] = state.design;
  v.active = to;
  state.design = JSON.parse(JSON.stringify(v[to]));
  state.reference = JSON.parse(JSON.stringify(state.session.vehicle[to]));
  state.past = [];
  state.future = [];
  views.segments = state.session.vehicle[to + "_drawing"];
  $("design-name").textContent = `${state.session.vehicle.name}: ${to} axle (${state.session.vehicle[to + "_file"]})`;
  refresh();
  scheduleUpdate();
}

// ---- start -------------------------------------------------------------------------------

function refresh() {
  if (presentFields().join() !== $("hardpoints").dataset.fields) buildHardpointTable();
  fillHardpointTable();
  fillSettings();
  updateButtons();
  drawViews();
}

async function start() {
  const [r, m] = await Promise.all([api("/api/session"), api("/api/metadata")]);
  if (!r.ok || !m.ok) {
    showError((r.ok ? m : r).payload);
    return;
  }
  state.meta = {
    metrics: new Map(m.payload.metrics.map((e) => [e.name, e])),
    summary: new Map(m.payload.summary.map((e) => [e.key, e])),
  };
  const s = r.payload;
  state.session = s;
  state.design = JSON.parse(JSON.stringify(s.design));
  state.reference = JSON.parse(JSON.stringify(s.design));
  state.fields = s.points.map((p) => p.field);
  $("design-name").textContent = s.design.name;
  document.title = `slasim: ${s.design.name}`;
  $("design-meta").textContent = (s.file ? `file ${s.file}` : s.vehicle ? `a car: front ${s.vehicle.front_file}, rear ${s.vehicle.rear_file}` :
    "the built-in seed baseline (no file: Save is off)") +
    ` · ${s.version} · the design in its own frame and units`;
  $("status-text").textContent = s.can_save ? `editing ${s.file}` : s.vehicle ? `editing the car ${s.vehicle.name} (Save is off: download each axle's design)` : "editing the built-in baseline";
  for (const stat of s.statistics) $("stat-list").appendChild(new Option(stat, stat));
  for (const p of s.points) $("scan-point").appendChild(new Option(p.name, p.name));
  $("scan-point").value = "upper_outer";
  $("scan-span").value = s.design.units === "mm" ? "25" : "1";

  views = new CornerViews($("views"), {
    onDragStart: () => { views.before = JSON.stringify(state.design); },
    onDrag: (field, p) => {
      if (state.result) return;
      designPath.set(state.design, field, p);
      drawViews();
      fillHardpointTable();
      scheduleUpdate();
    },
    onDragEnd: (moved) => {
      if (moved && views.before !== JSON.stringify(state.design)) pushHistory(views.before);
    },
  });
  views.segments = s.drawing;
  for (const radio of document.querySelectorAll("input[name=lock]")) radio.addEventListener("change", () => { views.lock = radio.value; });

  buildHardpointTable();
  buildSettings();
  if (s.targets) setTargetsText(JSON.stringify(s.targets, null, 2));
  else updateJobButtons();
  refresh();

  if (s.vehicle) {
    state.vehicle = { active: "front", front: state.design, rear: JSON.parse(JSON.stringify(s.vehicle.rear)) };
    $("design-name").textContent = `${s.vehicle.name}: front axle (${s.vehicle.front_file})`;
    $("axle-switch").hidden = false;
    $("axle").onchange = () => switchAxle($("axle").value);
  }
  $("undo").onclick = undo;
  $("redo").onclick = redo;
  $("save").onclick = save;
  $("download-design").onclick = () => download("/api/design-file");
  $("download-report").onclick = () => download("/api/report");
  $("download-csv").onclick = () => download("/api/csv");
  $("optimize").onclick = startOptimize;
  $("pareto-run").onclick = startPareto;
  $("accept").onclick = () => endResult(true);
  $("discard").onclick = () => endResult(false);
  $("sens-run").onclick = runSensitivity;
  $("scan-run").onclick = runScan;
  $("targets-text").addEventListener("input", parseTargets);
  $("targets-file").addEventListener("change", async (ev) => {
    const file = ev.target.files[0];
    if (file) setTargetsText(await file.text());  // read in the browser: no path reaches the server
  });
  document.addEventListener("keydown", (ev) => {
    if (!(ev.ctrlKey || ev.metaKey)) return;
    const inText = ev.target.tagName === "TEXTAREA";
    if (inText) return;  // the textarea keeps its own undo
    const k = ev.key.toLowerCase();
    if (k === "z" && !ev.shiftKey) { ev.preventDefault(); undo(); }
    else if (k === "y" || (k === "z" && ev.shiftKey)) { ev.preventDefault(); redo(); }
  });
  document.body.dataset.ready = "1";
  scheduleUpdate();
}

start();
