// slasim serve in a real browser: the system Chromium, headless, driven by puppeteer-core.
//
// Usage: node serve_browser_test.js SLASIM SOURCE_DIR WORK_DIR [SCREENSHOT.png]
//
// Opens the page on a copy of the baseline and does what a designer would: edits upper_outer.y
// in the table (the camber gain and the camber curve must become what `slasim analyze` gives
// for the same design), drags a point in the front view (the plots follow), shows an error in
// place and undoes it, loads targets/fsae_improved.json through the file input, traces a small
// trade-off front and shows one of its points (the candidate's numbers are the point's, then
// discarded), optimizes (5/5 met, accepted), downloads the design and re-analyses it with the CLI (same numbers),
// ranks coordinates and scans one. Measures edit -> every plot redrawn in the browser and the
// server's part (its Server-Timing header), and prints them beside the goals without judging
// them (the machine may be shared). Takes a screenshot of the page.
"use strict";

const { spawn, execFileSync } = require("child_process");
const fs = require("fs");
const os = require("os");
const path = require("path");

const [SLASIM, SOURCE, WORK, SCREENSHOT] = process.argv.slice(2);
const CHROMIUM = "/usr/bin/chromium";
// The goals the latency is reported against (not judged: the machine may be shared).
const GOAL_REDRAW_MS = 30, GOAL_SERVER_MS = 2;

let passed = 0, failed = 0;
function check(name, ok, detail) {
  if (ok) passed += 1;
  else {
    failed += 1;
    console.log(`FAIL ${name}: ${detail === undefined ? "" : typeof detail === "string" ? detail : JSON.stringify(detail)}`);
  }
}

function fatal(message) {
  console.log(`FAIL ${message}`);
  console.log("0 passed, 1 failed");
  process.exit(1);
}

if (!fs.existsSync(CHROMIUM)) fatal(`${CHROMIUM} is missing: install it with scripts/install-deps.sh (Debian package chromium)`);
let puppeteer;
try {
  puppeteer = require("puppeteer-core");
} catch (e) {
  fatal("puppeteer-core is not installed in tests/browser: run npm install --no-audit --no-fund there (the browser.npm_install test does)");
}

const children = [];
process.on("exit", () => { for (const c of children) if (c.exitCode === null) c.kill("SIGKILL"); });

function startServer(args) {
  return new Promise((resolve, reject) => {
    const proc = spawn(SLASIM, ["serve", ...args, "--port", "0"], { stdio: ["ignore", "pipe", "pipe"] });
    children.push(proc);
    let out = "", err = "";
    const timer = setTimeout(() => reject(new Error("slasim serve printed no URL within 10 s: " + err)), 10000);
    proc.stderr.on("data", (d) => { err += d; });
    proc.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/^slasim serve: (http:\/\/\S+)\n/);
      if (m) { clearTimeout(timer); resolve({ proc, url: m[1] }); }
    });
    proc.on("exit", (code) => reject(new Error(`slasim serve exited (${code}): ${err}`)));
  });
}

function analyzeWithCli(designPath) {
  const out = designPath.replace(/\.json$/, ".analysis.json");
  execFileSync(SLASIM, ["analyze", designPath, "--json", out], { stdio: "pipe" });
  return JSON.parse(fs.readFileSync(out, "utf8"));
}

function median(xs) {
  const s = xs.slice().sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)] : NaN;
}

// The page's count of finished updates; waits until it passes `n`.
async function waitUpdates(page, n, timeout = 10000) {
  await page.waitForFunction((k) => Number(document.body.dataset.updates || 0) > k, { timeout }, n);
}
const updates = (page) => page.evaluate(() => Number(document.body.dataset.updates || 0));
// Waits until no update has finished for `quiet` ms (a drag's last request has come back).
async function settle(page, quiet = 300) {
  let last = await updates(page);
  for (let i = 0; i < 100; ++i) {
    await new Promise((r) => setTimeout(r, quiet));
    const now = await updates(page);
    if (now === last) return;
    last = now;
  }
}

// A plot's curve in data units, read back from the SVG: the renderer writes its axes on the
// <svg> (data-x-min ... data-height) and the path in pixels to 0.01.
async function curve(page, plotId, series) {
  return page.evaluate((id, name) => {
    const svg = document.querySelector(`#fig-${id} svg`);
    if (!svg) return null;
    const a = (k) => Number(svg.getAttribute("data-" + k));
    const [x0, x1, y0, y1, left, top, w, h] = ["x-min", "x-max", "y-min", "y-max", "left", "top", "width", "height"].map(a);
    const p = svg.querySelector(`path.series[data-series="${name}"]`);
    if (!p) return null;
    const nums = p.getAttribute("d").match(/-?[0-9.]+/g).map(Number);
    const pts = [];
    for (let i = 0; i + 1 < nums.length; i += 2)
      pts.push([x0 + (nums[i] - left) / w * (x1 - x0), y0 + (top + h - nums[i + 1]) / h * (y1 - y0)]);
    return { pts, dx: (x1 - x0) / w, dy: (y1 - y0) / h };
  }, plotId, series);
}

const summaryValue = (page, name) =>
  page.$eval(`#summary tr[data-name="${name}"] td.value`, (td) => Number(td.dataset.value));

async function setInput(page, selector, value) {
  const input = await page.$(selector);
  await input.click({ clickCount: 3 });
  await input.type(String(value));
  await page.keyboard.press("Tab");
}

// slasim serve CAR.json: the page shows the car's values (the CLI's), edits the rear axle after the
// switch (the car's values follow, the front's edit kept), and the design-file Save is off.
async function runCar(browser) {
  const car = path.join(SOURCE, "examples", "fsae_car.json");
  const cliCar = path.join(WORK, "car.analysis.json");
  execFileSync(SLASIM, ["analyze", car, "--json", cliCar], { stdio: "pipe" });
  const expected = JSON.parse(fs.readFileSync(cliCar, "utf8")).vehicle;
  const { proc: server, url } = await startServer([car]);
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  try {
    await page.goto(url, { waitUntil: "load" });
    await page.waitForFunction(() => !document.getElementById("vehicle-panel").hidden, { timeout: 10000 });
    const value = (key) => page.$eval(`#vehicle tr[data-key="${key}"] td.value`, (td) => Number(td.textContent));
    const rsd = await value("roll_stiffness_distribution");
    check("car: the page's roll stiffness distribution is the CLI's", Math.abs(rsd - expected.roll_stiffness_distribution) < 0.051,
          [rsd, expected.roll_stiffness_distribution]);
    check("car: Save is off", await page.$eval("#save", (b) => b.disabled), "enabled");
    check("car: the axle switch shows", await page.$eval("#axle-switch", (l) => !l.hidden), "hidden");
    // Stiffen the front spring's rocker point, then switch to the rear and stiffen its spring too.
    let n = await updates(page);
    const frontY = await page.$eval('input[data-point="actuation.spring.rocker"][data-axis="1"]', (i) => Number(i.value));
    await setInput(page, 'input[data-point="actuation.spring.rocker"][data-axis="1"]', frontY + 0.2);
    await waitUpdates(page, n);
    await page.waitForFunction((was) => {
      const td = document.querySelector('#vehicle tr[data-key="roll_stiffness_distribution"] td.value');
      return td && Number(td.textContent) > was + 0.05;
    }, { timeout: 10000 }, rsd);
    const afterFront = await value("roll_stiffness_distribution");
    n = await updates(page);
    await page.select("#axle", "rear");
    await waitUpdates(page, n);
    check("car: the rear axle is shown", /rear axle/.test(await page.$eval("#design-name", (e) => e.textContent)), "");
    const rearY = await page.$eval('input[data-point="actuation.spring.rocker"][data-axis="1"]', (i) => Number(i.value));
    check("car: the rear's own points are in the table", Math.abs(rearY - 17.3) < 1e-9, rearY);
    n = await updates(page);
    await setInput(page, 'input[data-point="actuation.spring.rocker"][data-axis="1"]', rearY + 0.2);
    await waitUpdates(page, n);
    await page.waitForFunction((was) => {
      const td = document.querySelector('#vehicle tr[data-key="roll_stiffness_distribution"] td.value');
      return td && Number(td.textContent) < was - 0.05;
    }, { timeout: 10000 }, afterFront);
    n = await updates(page);
    await page.select("#axle", "front");
    await waitUpdates(page, n);
    const keptY = await page.$eval('input[data-point="actuation.spring.rocker"][data-axis="1"]', (i) => Number(i.value));
    check("car: the front's edit is kept across the switch", Math.abs(keptY - (frontY + 0.2)) < 1e-9, [keptY, frontY]);
    check("car: no error in the page's console", errors.length === 0, errors);
    console.log(`the car: its values, both axles edited and the switch checked (roll stiffness front share ${rsd} -> ${afterFront} % and back down)`);
  } finally {
    await page.close();
    server.kill("SIGTERM");
  }
}

async function run() {
  fs.mkdirSync(WORK, { recursive: true });
  const designPath = path.join(WORK, "design.json");
  fs.copyFileSync(path.join(SOURCE, "examples", "fsae_baseline.json"), designPath);
  const baseline = JSON.parse(fs.readFileSync(designPath, "utf8"));
  const { proc: server, url } = await startServer([designPath]);

  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "slasim-chromium-"));
  // The latency is measured as a user's browser has it, without two costs of the harness (a trace
  // of 25 edits on this machine showed both):
  // - DevTools' network monitoring (puppeteer's default) copies every reply to the driver, which
  //   added about 6 ms to each exchange of the page's 120 kB plots reply; nothing here needs
  //   puppeteer's request events, so it is off;
  // - headless Chromium loads its omnibox popup's WebUI (chrome://omnibox-popup.top-chrome) in a
  //   renderer of its own some seconds after start, 1.7-2.5 s of CPU on a 2-core machine while the
  //   edits were timed; a user's browser has long loaded it.
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    ignoreDefaultArgs: true,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--disable-features=WebUIOmniboxAimPopup,WebUIOmniboxPopup,WebUIOmniboxFullPopup",
           `--user-data-dir=${profile}`, "--window-size=1860,1180", "about:blank"],
    defaultViewport: { width: 1860, height: 1180 },
    networkEnabled: false,
    protocolTimeout: 30000,
  });
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    // The 400s of the error step are expected (the console logs every failed fetch); any other
    // console error or exception is not.
    page.on("console", (m) => {
      if (m.type() === "error" && !/status of 400 \(Bad Request\)/.test(m.text())) errors.push(m.text());
    });
    const downloads = path.join(WORK, "downloads");
    fs.mkdirSync(downloads, { recursive: true });
    const cdp = await page.createCDPSession();
    await cdp.send("Browser.setDownloadBehavior", { behavior: "allow", downloadPath: downloads });

    // --- open
    await page.goto(url, { waitUntil: "load" });
    await page.waitForFunction(() => document.body.dataset.ready === "1", { timeout: 10000 });
    await waitUpdates(page, 0);
    const plotCount = await page.$$eval("#plots figure svg", (s) => s.length);
    check("every plot is drawn", plotCount >= 17, plotCount);
    check("every plot has the grey reference", await page.$$eval("#plots figure", (figs) =>
      figs.filter((f) => f.querySelector('path.series[data-series^="reference"]')).length) >= 12, "");
    const cli0 = analyzeWithCli(designPath);
    check("camber gain at start is analyze's", (await summaryValue(page, "camber_gain")) === cli0.summary.camber_gain,
          [await summaryValue(page, "camber_gain"), cli0.summary.camber_gain]);
    // The value tables are worded from GET /api/metadata (the registry), by each row's name: the
    // same labels and units the server's rows carry.
    const worded = await page.evaluate(async () => {
      const meta = await (await fetch("/api/metadata")).json();
      const byName = new Map(meta.metrics.map((m) => [m.name, m]).concat(meta.summary.map((v) => [v.key, v])));
      const rows = Array.from(document.querySelectorAll("#static tbody tr, #summary tbody tr"));
      const sent = state.lastGood.static.concat(state.lastGood.summary);
      const bad = rows.filter((tr, i) => {
        const e = byName.get(tr.dataset.name);
        return !e || tr.cells[0].textContent !== e.label || tr.cells[3].textContent !== e.unit.in ||
               sent[i].name !== tr.dataset.name || sent[i].label !== e.label || sent[i].unit !== e.unit.in;
      });
      return { rows: rows.length, bad: bad.map((tr) => tr.dataset.name),
               caster: document.querySelector('#static tr[data-name="caster"]').cells[0].textContent,
               gain: Array.from(document.querySelector('#summary tr[data-name="camber_gain"]').cells).map((c) => c.textContent) };
    });
    check("the value tables take their words and units from /api/metadata", worded.rows > 20 && worded.bad.length === 0, worded);
    check("the tables read as before", worded.caster === "caster" && worded.gain[0] === "camber gain" && worded.gain[3] === "deg/in",
          worded);
    check("the three views", (await page.$$("svg.corner-view")).length === 3, "");
    // The views draw the linkage the server describes (GET /api/session "drawing"), nothing else.
    const drawn = await page.evaluate(async () => {
      const segments = (await (await fetch("/api/session")).json()).drawing;
      return { segments, views: Array.from(document.querySelectorAll("svg.corner-view")).map((v) =>
        Array.from(v.querySelectorAll("line.link.current")).map((l) => [l.dataset.a, l.dataset.b, l.classList[1]])) };
    });
    check("the server's drawing: the double wishbone's eleven segments", drawn.segments.length === 11, drawn.segments);
    check("each view draws every segment once, as the server names it", drawn.views.every((links) =>
      links.length === drawn.segments.length && links.every(([a, b, kind], i) =>
        a === drawn.segments[i].a && b === drawn.segments[i].b && kind === drawn.segments[i].kind)), drawn.views[0]);
    check("Save is on (started with a file)", await page.$eval("#save", (b) => !b.disabled), "");

    // --- edit upper_outer.y in the table: the same numbers as `slasim analyze`
    const y = baseline.hardpoints.upper_outer[1] + 0.5;
    const edited = JSON.parse(JSON.stringify(baseline));
    edited.hardpoints.upper_outer[1] = y;
    const editedPath = path.join(WORK, "edited.json");
    fs.writeFileSync(editedPath, JSON.stringify(edited, null, 2));
    const cli1 = analyzeWithCli(editedPath);
    let n = await updates(page);
    await setInput(page, 'input[data-point="hardpoints.upper_outer"][data-axis="1"]', y);
    await settle(page);
    check("the edit was sent", (await updates(page)) > n, "");
    // The views show a typed edit with its plots (drawn in the same frame as the reply's).
    const tip = await page.$eval('#view-front circle[data-field="hardpoints.upper_outer"] title', (t) => t.textContent);
    check("the views show the typed edit", tip.includes(`, ${y.toFixed(3)}, `), tip);
    const gain = await summaryValue(page, "camber_gain");
    check("camber gain after the edit is analyze's", gain === cli1.summary.camber_gain, [gain, cli1.summary.camber_gain]);
    check("camber gain changed", gain !== cli0.summary.camber_gain, gain);
    const c = await curve(page, "plot-camber", "design");
    const expected = cli1.sweep.map((p) => [p.travel, p.camber]);
    let worst = 0;
    if (c && c.pts.length === expected.length) {
      for (let i = 0; i < expected.length; ++i)
        worst = Math.max(worst, Math.abs(c.pts[i][0] - expected[i][0]) / c.dx, Math.abs(c.pts[i][1] - expected[i][1]) / c.dy);
    }
    check("the camber curve is analyze's (to the SVG's 0.01 px)", c && c.pts.length === expected.length && worst < 0.011,
          c ? `${c.pts.length} points, worst ${worst.toFixed(4)} px` : "no curve");
    const ref = await curve(page, "plot-camber", "reference");
    const refWorst = ref ? Math.max(...cli0.sweep.map((p, i) => Math.abs(ref.pts[i][1] - p.camber) / ref.dy)) : Infinity;
    check("the grey curve is the start design's", refWorst < 0.011, refWorst);

    // --- a hard-point cell is checked when it is committed (Enter or leaving it), not at each
    // keystroke: "1" on the way to "14.85" would put the upper ball joint below the lower one
    const cell = 'input[data-point="hardpoints.upper_outer"][data-axis="1"]';
    const shownY = () => page.evaluate(() => state.design.hardpoints.upper_outer[1]);
    const errorText = () => page.$eval("#error", (e) => (e.hidden ? "" : e.textContent));
    await page.click(cell, { clickCount: 3 });
    n = await updates(page);
    await page.keyboard.type("1");
    await new Promise((r) => setTimeout(r, 500));
    check("a partial value is not sent", (await updates(page)) === n && (await shownY()) === y && (await errorText()) === "",
          [await updates(page) - n, await shownY(), await errorText()]);
    await page.keyboard.type("4.85");
    await page.keyboard.press("Enter");
    await waitUpdates(page, n);
    await settle(page);
    check("Enter commits the whole value, with no error", (await shownY()) === 14.85 && (await errorText()) === "",
          [await shownY(), await errorText()]);
    n = await updates(page);
    await page.click(cell, { clickCount: 3 });
    await page.keyboard.type("3");
    await page.click("#design-name");  // leaving the cell commits it
    await waitUpdates(page, n);
    await settle(page);
    const swapped = await errorText();
    check("leaving the cell commits it: joints swapped, named", swapped.startsWith("hardpoints.upper_outer:") && (await shownY()) === 3 &&
          (await page.$eval('tr[data-field="hardpoints.upper_outer"]', (r) => r.classList.contains("bad"))), swapped);
    n = await updates(page);
    await setInput(page, cell, y);
    await waitUpdates(page, n);
    await settle(page);
    check("a good value clears the error", (await shownY()) === y && (await errorText()) === "", await errorText());

    // --- latency: one edit at a time, from the edit committed to every plot painted
    const samples = await page.evaluate(async (y0) => {
      const input = document.querySelector('input[data-point="hardpoints.upper_outer"][data-axis="1"]');
      const out = [];
      for (let i = 0; i < 25; ++i) {
        const count = window.slasimTiming.samples.length;
        input.value = String(y0 + 0.01 * (i % 5));
        input.dispatchEvent(new Event("input", { bubbles: true }));
        input.dispatchEvent(new Event("change", { bubbles: true }));  // committed, as Enter or leaving the cell
        const t0 = performance.now();
        while (window.slasimTiming.samples.length === count && performance.now() - t0 < 5000) await new Promise((r) => setTimeout(r, 1));
        out.push(window.slasimTiming.last);
      }
      return out;
    }, y);
    const redraw = samples.map((s) => s.edit_to_redraw_ms), serverMs = samples.map((s) => s.server_ms);
    const part = (k) => median(samples.map((s) => s[k])).toFixed(1);
    console.log(`edit -> every plot redrawn: median ${median(redraw).toFixed(1)} ms, max ${Math.max(...redraw).toFixed(1)} ms ` +
                `(${samples.length} edits, goal ${GOAL_REDRAW_MS} ms; medians: to the next frame ${part("wait_ms")}, ` +
                `request ${part("roundtrip_ms")}, swap ${part("swap_ms")}, layout and paint ${part("paint_ms")} ms)`);
    if (samples.every((s) => s.ttfb_ms !== undefined))
      console.log(`the request's parts (Resource Timing medians): out ${part("queue_ms")}, to the first byte ${part("ttfb_ms")}, ` +
                  `the body ${part("download_ms")}, read as JSON ${part("read_ms")} ms`);
    console.log(`server's part (Server-Timing total): median ${median(serverMs).toFixed(2)} ms, ` +
                `min ${Math.min(...serverMs).toFixed(2)} ms, max ${Math.max(...serverMs).toFixed(2)} ms (goal ${GOAL_SERVER_MS} ms)`);
    // Timings are reported, not judged: the machine is shared. They must be numbers, though.
    check("every edit was timed", samples.length === 25 && samples.every((s) => s && isFinite(s.edit_to_redraw_ms) && isFinite(s.server_ms)),
          samples.slice(0, 2));

    // The plots were updated in place (only the elements that changed): each must be what its
    // SVG text parses to, element by element, attribute by attribute.
    const inPlace = await page.evaluate(() => {
      const canonical = (svg) => [svg, ...svg.querySelectorAll("*")].map((el) => el.tagName + " " +
        Array.from(el.attributes, (a) => `${a.name}=${a.value}`).sort().join(" ") + (el.tagName === "text" ? " | " + el.textContent : "")).join("\n");
      const differ = Array.from(document.querySelectorAll("#plots figure")).filter((fig) => {
        const t = document.createElement("template");
        t.innerHTML = fig.svgText;
        return canonical(t.content.firstElementChild) !== canonical(fig.firstElementChild);
      }).map((fig) => fig.id);
      return { patched: window.slasimTiming.patched, replaced: window.slasimTiming.replaced, differ };
    });
    console.log(`plots updated in place ${inPlace.patched} times, replaced whole ${inPlace.replaced} times`);
    check("the edits updated plots in place", inPlace.patched >= 25 * 10, inPlace);
    check("every plot updated in place is its SVG, element for element", inPlace.differ.length === 0, inPlace.differ);

    // --- drag a point in the front view
    await settle(page);
    const before = await curve(page, "plot-camber", "design");
    const tableBefore = await page.$eval('input[data-point="hardpoints.upper_outer"][data-axis="1"]', (i) => Number(i.value));
    const dot = await page.$('#view-front circle[data-field="hardpoints.upper_outer"]');
    const box = await dot.boundingBox();
    n = await updates(page);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 12; ++i) await page.mouse.move(box.x + box.width / 2 + i, box.y + box.height / 2 - 2 * i);
    await page.mouse.up();
    await settle(page);
    const dragged = await updates(page) - n;
    const after = await curve(page, "plot-camber", "design");
    const tableAfter = await page.$eval('input[data-point="hardpoints.upper_outer"][data-axis="1"]', (i) => Number(i.value));
    check("the drag moved the point up", tableAfter > tableBefore + 0.1, [tableBefore, tableAfter]);
    check("the plots followed the drag", JSON.stringify(before.pts) !== JSON.stringify(after.pts) && dragged >= 2, dragged);
    const draggedDesign = JSON.parse(JSON.stringify(baseline));
    draggedDesign.hardpoints.upper_outer = await page.$$eval('input[data-point="hardpoints.upper_outer"]', (is) => is.map((i) => Number(i.value)));
    const draggedPath = path.join(WORK, "dragged.json");
    fs.writeFileSync(draggedPath, JSON.stringify(draggedDesign));
    check("after the drag the gain is analyze's", (await summaryValue(page, "camber_gain")) === analyzeWithCli(draggedPath).summary.camber_gain, "");
    // Shift locks the drag to one axis of the view.
    const box2 = await (await page.$('#view-front circle[data-field="hardpoints.tie_rod_inner"]')).boundingBox();
    const tri0 = await page.$$eval('input[data-point="hardpoints.tie_rod_inner"]', (is) => is.map((i) => Number(i.value)));
    await page.keyboard.down("Shift");
    await page.mouse.move(box2.x + box2.width / 2, box2.y + box2.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 6; ++i) await page.mouse.move(box2.x + box2.width / 2 + 3 * i, box2.y + box2.height / 2 + i);
    await page.mouse.up();
    await page.keyboard.up("Shift");
    await settle(page);
    const tri1 = await page.$$eval('input[data-point="hardpoints.tie_rod_inner"]', (is) => is.map((i) => Number(i.value)));
    check("Shift: only one axis moves", tri1[0] !== tri0[0] && tri1[1] === tri0[1] && tri1[2] === tri0[2], [tri0, tri1]);

    // --- static camber: the wheel is given by angles from then on (its contact patch derived)
    const staticValue = (name) => page.$eval(`#static tr[data-name="${name}"] td.value`, (td) => Number(td.dataset.value));
    const patchRow = () => page.$$('tr[data-field="hardpoints.contact_patch"]').then((r) => r.length);
    const camber0 = await staticValue("camber");
    n = await updates(page);
    await setInput(page, 'input[data-setting="wheel.static_camber"]', -2.25);
    await waitUpdates(page, n);
    await settle(page);
    const camber1 = await staticValue("camber");
    check("static camber edited: camber at ride height is -2.25", Math.abs(camber1 + 2.25) < 1e-9 && (await patchRow()) === 0 &&
          (await page.evaluate(() => state.design.wheel.static_camber === -2.25 && Math.abs(state.design.wheel.static_toe) < 1e-9)),
          [camber0, camber1]);
    n = await updates(page);
    await page.click("#undo");
    await waitUpdates(page, n);
    await settle(page);
    check("undo gives the contact patch back", (await patchRow()) === 1 && (await staticValue("camber")) === camber0 &&
          (await page.evaluate(() => state.design.wheel === undefined)), await staticValue("camber"));

    // --- an error, in place, without losing the edit; then undo
    const figures = await page.$$eval("#plots figure", (f) => f.length);
    n = await updates(page);
    await setInput(page, 'input[data-setting="analysis.travel"]', 40);
    await waitUpdates(page, n);
    await settle(page);
    const err = await page.$eval("#error", (e) => (e.hidden ? "" : e.textContent));
    check("a binding travel is named in place", err.startsWith("analysis.travel:") && err.includes("binds"), err);
    check("the travel field is marked", await page.$eval('label[data-field="analysis.travel"]', (l) => l.classList.contains("bad")), "");
    check("the last good plots stay", (await page.$$eval("#plots figure", (f) => f.length)) === figures &&
          (await page.$eval("#plots", (p) => p.classList.contains("stale"))), "");
    check("the edit stays in its field", (await page.$eval('input[data-setting="analysis.travel"]', (i) => i.value)) === "40", "");
    await page.click("#design-name");  // leave the field: Ctrl+Z is the page's
    n = await updates(page);
    await page.keyboard.down("Control");
    await page.keyboard.press("z");
    await page.keyboard.up("Control");
    await waitUpdates(page, n);
    await settle(page);
    check("Ctrl+Z undoes it", (await page.$eval("#error", (e) => e.hidden)) &&
          (await page.$eval('input[data-setting="analysis.travel"]', (i) => i.value)) === "4", "");
    n = await updates(page);
    await page.click("#redo");
    await waitUpdates(page, n);
    check("Redo brings it back", (await page.$eval('input[data-setting="analysis.travel"]', (i) => i.value)) === "40", "");
    // Back to the baseline: undo everything.
    for (let i = 0; i < 100 && !(await page.$eval("#undo", (b) => b.disabled)); ++i) await page.click("#undo");
    await settle(page);
    check("undo all returns to the start", (await summaryValue(page, "camber_gain")) === cli0.summary.camber_gain &&
          (await page.$eval("#error", (e) => e.hidden)), "");

    // --- optimize: targets from a file input, progress, 5/5 met, accept
    await page.click("#targets-edit summary");
    const fileInput = await page.$("#targets-file");
    await fileInput.uploadFile(path.join(SOURCE, "targets", "fsae_improved.json"));
    await page.waitForFunction(() => document.querySelectorAll("#targets tbody tr").length === 5, { timeout: 10000 });
    await settle(page);
    check("targets loaded: 0/5 met at the start", (await page.$eval("#targets", (t) => t.dataset.met)) === "0/5",
          await page.$eval("#targets", (t) => t.dataset.met));
    // --- a trade-off front: anti-dive (A) against bump steer (B), 4 points, as the CLI test
    // traces it; its second point shown as the candidate, then discarded
    const tradeStart = Date.now();
    await page.select("#pareto-a", "4");  // anti_dive.static
    await page.select("#pareto-b", "2");  // toe.max_abs_change
    await setInput(page, "#pareto-points", 4);
    await page.click("#pareto-run");
    await page.waitForFunction(() => document.querySelectorAll("#pareto-plot circle.front-point").length === 4, { timeout: 20000 });
    const frontJob = await page.$eval("#pareto-plot", (b) => b.dataset.job);
    const front = await page.evaluate(async (job) => (await (await fetch("/api/optimize/" + job)).json()).result, frontJob);
    const fp = front && front.pareto;
    check("the front: 4 points, anti_dive.static against toe.max_abs_change",
          fp && fp.points.length === 4 && fp.a.label === "anti_dive.static" && fp.b.label === "toe.max_abs_change", fp && [fp.a, fp.b]);
    check("the front's points have tooltips", /^point 2 of 4\nA anti_dive\.static = /.test(
          await page.$eval('#pareto-plot circle[data-index="1"] title', (t) => t.textContent)), "");
    n = await updates(page);
    await page.click('#pareto-plot circle[data-index="1"]');
    await waitUpdates(page, n);
    await settle(page);
    const point = fp.points[1];
    check("a point is shown as the candidate", !(await page.$eval("#result", (r) => r.hidden)) &&
          (await page.$eval("#result-verdict", (p) => p.textContent)).startsWith("Point 2 of 4"), "");
    check("the clicked point is highlighted", await page.$eval('#pareto-plot circle[data-index="1"]', (c) => c.classList.contains("selected")) &&
          (await page.$$("#pareto-plot circle.selected")).length === 1, "");
    const shownTarget = (label) => page.$eval(`#targets tr[data-label="${label}"] td.value`, (td) => Number(td.dataset.value));
    const near = (x, y) => Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(y));
    const [shownA, shownB] = [await shownTarget("anti_dive.static"), await shownTarget("toe.max_abs_change")];
    check("the candidate's A and B are the point's", near(shownA, point.a) && near(shownB, point.b), [shownA, point.a, shownB, point.b]);
    const shownPoints = await page.$$eval('input[data-point^="hardpoints."]', (is) => is.map((i) => [i.dataset.point, Number(i.dataset.axis), Number(i.value)]));
    check("the candidate's hard points are the point's design", shownPoints.length > 20 &&
          shownPoints.every(([f, axis, v]) => point.design.hardpoints[f.replace("hardpoints.", "")][axis] === v), "");
    n = await updates(page);
    await page.click("#discard");
    await waitUpdates(page, n);
    await settle(page);
    check("discarded: back to the design, nothing highlighted", (await page.$eval("#result", (r) => r.hidden)) &&
          (await page.$$("#pareto-plot circle.selected")).length === 0 &&
          (await page.$eval('input[data-point="hardpoints.upper_outer"][data-axis="1"]', (i) => Number(i.value))) === baseline.hardpoints.upper_outer[1] &&
          (await page.$eval("#targets", (t) => t.dataset.met)) === "0/5", "");
    console.log(`trade-off front of 4 points traced, a point shown and discarded in ${Date.now() - tradeStart} ms`);

    await page.click("#optimize");
    await page.waitForFunction(() => /evaluations/.test(document.getElementById("progress").textContent), { timeout: 20000 });
    await page.waitForFunction(() => !document.getElementById("result").hidden, { timeout: 30000 });
    await settle(page);
    const verdict = await page.$eval("#result-verdict", (p) => p.textContent);
    check("optimize: 5/5 met", verdict.startsWith("5/5 met"), verdict);
    check("progress was shown", /^done, [0-9]+ evaluations, best merit/.test(await page.$eval("#progress", (p) => p.textContent)),
          await page.$eval("#progress", (p) => p.textContent));
    check("the result's plots are over the start", (await page.$eval("#targets", (t) => t.dataset.met)) === "5/5", "");
    if (SCREENSHOT) {
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.screenshot({ path: SCREENSHOT });
    }
    n = await updates(page);
    await page.click("#accept");
    await waitUpdates(page, n);
    await settle(page);
    check("accepted: the design meets 5/5", (await page.$eval("#targets", (t) => t.dataset.met)) === "5/5", "");

    // --- download the design and re-analyse it with the CLI: the same numbers
    await page.click("#download-design");
    let file = null;
    for (let i = 0; i < 100 && !file; ++i) {
      await new Promise((r) => setTimeout(r, 100));
      file = fs.readdirSync(downloads).find((f) => f.endsWith(".json"));
    }
    check("the design downloads", !!file, fs.readdirSync(downloads));
    const downloaded = path.join(WORK, "downloaded.json");
    if (file) {
      fs.copyFileSync(path.join(downloads, file), downloaded);
      const again = analyzeWithCli(downloaded);
      const rows = await page.$$eval("#summary tbody tr", (trs) => trs.map((tr) => [tr.dataset.name, tr.querySelector("td.value").dataset.value]));
      let same = rows.length > 10;
      for (const [name, value] of rows) {
        const cliValue = again.summary[name];
        if (!(value === "" ? cliValue === null : Number(value) === cliValue)) { same = false; console.log(`  ${name}: page ${value}, CLI ${cliValue}`); }
      }
      check("the downloaded design re-analyses to the page's numbers", same, rows.length);
    }

    // --- sensitivity and a scan of the page's design (the one just downloaded), against the
    // command line's on the same file
    await page.click("#sens-run");
    await page.waitForFunction(() => document.querySelectorAll("#sens-list li[data-coordinate]").length === 10, { timeout: 10000 });
    const ranked = await page.$$eval("#sens-list li[data-coordinate]", (lis) => lis.map((li) => [li.dataset.coordinate, li.textContent]));
    const sensOut = path.join(WORK, "sensitivity.json");
    execFileSync(SLASIM, ["sensitivity", downloaded, "--metrics", "camber.gain", "--json", sensOut], { stdio: "pipe" });
    const sens = JSON.parse(fs.readFileSync(sensOut, "utf8"));
    const row = sens.jacobian[0];
    const top = row.map((v, i) => i).sort((a, b) => Math.abs(row[b]) - Math.abs(row[a])).slice(0, 10);
    check("sensitivity ranks the CLI's ten largest derivatives, in its order, with its values",
          ranked.map((r) => r[0]).join() === top.map((i) => sens.coordinates[i]).join() &&
          ranked.every(([, text], k) => text.includes(`${row[top[k]] >= 0 ? "+" : ""}${row[top[k]].toFixed(5)}`)),
          JSON.stringify({ page: ranked.slice(0, 3), cli: top.slice(0, 3).map((i) => [sens.coordinates[i], row[i]]) }));
    await page.click("#scan-run");
    await page.waitForFunction(() => document.querySelectorAll("#scan-table tr").length === 12, { timeout: 10000 });
    const scanned = await page.$$eval("#scan-table tr", (trs) => trs.filter((tr) => tr.querySelector("td"))
      .map((tr) => [...tr.cells].map((c) => Number(c.textContent))));
    const scanCentre = JSON.parse(fs.readFileSync(downloaded, "utf8")).hardpoints.upper_outer[1];
    const scanOut = path.join(WORK, "scan.json");
    execFileSync(SLASIM, ["scan", downloaded, "--point", "upper_outer", "--axis", "y", "--from", String(scanCentre - 1), "--to", String(scanCentre + 1),
                          "--steps", "10", "--metrics", "camber.gain", "--json", scanOut], { stdio: "pipe" });
    const cliRows = JSON.parse(fs.readFileSync(scanOut, "utf8")).rows;
    check("scan: the CLI's 11 rows, each value and camber gain to the page's 4 decimals",
          scanned.length === 11 && cliRows.length === 11 && scanned.every(([v, g], k) =>
            Math.abs(v - cliRows[k].value) <= 5e-5 && Math.abs(g - cliRows[k].statistics["camber.gain"]) <= 5e-5),
          JSON.stringify({ page: scanned.slice(0, 2), cli: cliRows.slice(0, 2) }));

    // --- save writes the start file
    await page.click("#save");
    await page.waitForFunction(() => /saved to/.test(document.getElementById("status-text").textContent), { timeout: 10000 });
    const saved = JSON.parse(fs.readFileSync(designPath, "utf8"));
    check("Save wrote the optimized design back", saved.hardpoints.upper_outer[1] !== baseline.hardpoints.upper_outer[1], saved.hardpoints);

    check("no error in the page's console", errors.length === 0, errors);
    check("the server still runs", server.exitCode === null, server.exitCode);
    await runCar(browser);
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
    server.kill("SIGTERM");
  }
}

const guard = setTimeout(() => fatal("the browser test took longer than 75 s"), 75000);
run().catch((e) => { failed += 1; console.log("FAIL " + (e.stack || e)); }).finally(() => {
  clearTimeout(guard);
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
});
