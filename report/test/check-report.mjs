// Headless check of a generated report: opens RUN_DIR/report.html from file:// in Debian's chromium
// (playwright-core drives it) and checks what a person would see against RUN_DIR/results.csv.
//   node report/test/check-report.mjs RUN_DIR [--channel NAME] [--chromium PATH]
// Exit code 0 when every check passes, 1 otherwise; RUN_DIR/report-screenshot.png is the artifact.
import { chromium } from 'playwright-core';
import { readFileSync, existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const runDir = args.find((a, i) => !a.startsWith('--') && !['--channel', '--chromium'].includes(args[i - 1]));
if (!runDir) { console.error('usage: node report/test/check-report.mjs RUN_DIR [--channel NAME] [--chromium PATH]'); process.exit(2); }
const reportPath = resolve(runDir, 'report.html');
const csvPath = resolve(runDir, 'results.csv');
const exe = opt('--chromium') || process.env.CHROMIUM || '/usr/bin/chromium';
for (const f of [reportPath, csvPath, exe]) if (!existsSync(f)) { console.error(`check-report: error: ${f} does not exist`); process.exit(1); }

let passed = 0, failed = 0;
function check(ok, what, detail = '') {
  if (ok) { passed++; console.log(`PASS ${what}`); }
  else { failed++; console.log(`FAIL ${what}${detail ? ': ' + detail : ''}`); }
  return ok;
}

// results.csv: header of channel names, then numbers (hsm writes 12 significant digits).
function readCsv(path) {
  const lines = readFileSync(path, 'utf8').split(/\r?\n/).filter((l) => l.length);
  const names = lines[0].split(',');
  const cols = names.map(() => []);
  for (let r = 1; r < lines.length; r++) {
    const f = lines[r].split(',');
    if (f.length !== names.length) throw new Error(`${path}:${r + 1}: ${f.length} fields, header has ${names.length}`);
    f.forEach((v, k) => cols[k].push(Number(v)));
  }
  return { names, col: (n) => cols[names.indexOf(n)], has: (n) => names.includes(n) };
}
// Agreement to float32 precision: the page holds float32 copies of the doubles the CSV prints to 12
// digits, so they differ by at most half a float32 ulp (2^-24 relative) plus the CSV's rounding.
const f32Close = (page, csv) => Math.abs(page - csv) <= 2 ** -24 * Math.abs(csv) * (1 + 1e-6) + 1e-12 * Math.max(1, Math.abs(csv)) + 1e-300;
// The animation's poses are rounded twice on their way to the page: to 9 significant digits in
// scene.json (enough to name every float32), then to float32. Rounding twice can land on the
// neighbouring float32, so they agree with the CSV to one float32 ulp (2^-23 relative), not half.
const f32CloseTwice = (page, csv) => Math.abs(page - csv) <= 2 ** -23 * Math.abs(csv) * (1 + 1e-6) + 1e-12 * Math.max(1, Math.abs(csv)) + 1e-300;

const csv = readCsv(csvPath);
const fileUrl = pathToFileURL(reportPath).href;
const browser = await chromium.launch({
  executablePath: exe, headless: true,
  // Software WebGL: no GPU in CI. --no-sandbox because CI runs as root. The network flags keep
  // Chromium's own background connections (updates, sync, QUIC) from being tried on a closed network.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--disable-dev-shm-usage',
         '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic', '--no-first-run'],
});
let exitCode = 1;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const consoleErrors = [], pageErrors = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => pageErrors.push(e.message));
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(fileUrl, { waitUntil: 'load' });
  const ready = await page.waitForFunction(() => window.hsmReport && (window.hsmReport.ready || window.hsmReport.errors.length), null, { timeout: 30000 })
    .then(() => page.evaluate(() => window.hsmReport.ready), () => false);
  check(ready, 'hsmReport.ready', await page.evaluate(() => (window.hsmReport ? window.hsmReport.errors.join('\n') : 'no window.hsmReport')));
  if (!ready) throw new Error('the page did not initialise; later checks need it');

  const info = await page.evaluate(() => {
    const d = window.hsmReport.data;
    return { frameCount: window.hsmReport.frameCount, bodies: d.scene.bodies.map((b) => b.name), sources: [...d.scene.poses.keys()],
      frameTimes: Array.from(d.scene.time), decimated: d.series.decimated, rows: d.series.rows, status: d.status,
      channels: d.channels.map((c) => ({ name: c.name, kind: c.kind })) };
  });
  check(info.frameCount >= 2, 'the animation has at least 2 frames', `frameCount = ${info.frameCount}`);
  const last = info.frameCount - 1;

  // Canvas pixels, read back (preserveDrawingBuffer) after the frame was rendered.
  const snap = (i, key) => page.evaluate(([i, key]) => {
    window.hsmReport.setFrame(i);
    const c = document.getElementById('hsm-canvas');
    const t = document.createElement('canvas');
    t.width = c.width; t.height = c.height;
    const ctx = t.getContext('2d');
    ctx.drawImage(c, 0, 0);
    const px = ctx.getImageData(0, 0, t.width, t.height).data;
    let s = 0, s2 = 0, n = px.length / 4, diff = 0;
    for (let k = 0; k < px.length; k += 4) { const l = 0.2126 * px[k] + 0.7152 * px[k + 1] + 0.0722 * px[k + 2]; s += l; s2 += l * l; }
    const prev = window.__hsmSnaps && window.__hsmSnaps.first;
    if (prev) for (let k = 0; k < px.length; k += 4)
      if (Math.abs(px[k] - prev[k]) > 8 || Math.abs(px[k + 1] - prev[k + 1]) > 8 || Math.abs(px[k + 2] - prev[k + 2]) > 8) diff++;
    window.__hsmSnaps = window.__hsmSnaps || {};
    window.__hsmSnaps[key] = px;
    return { w: t.width, h: t.height, variance: s2 / n - (s / n) ** 2, diffFraction: prev ? diff / n : null, frame: window.hsmReport.frameIndex(), time: window.hsmReport.time() };
  }, [i, key]);

  const s0 = await snap(0, 'first');
  check(s0.w > 0 && s0.h > 0 && s0.variance > 5, '3D canvas is not blank (luminance variance > 5)', `${s0.w}x${s0.h}, variance ${s0.variance.toFixed(2)}`);
  const pos0 = await page.evaluate((names) => names.map((n) => window.hsmReport.bodyPosition(n)), info.bodies);
  const sL = await snap(last, 'last');
  check(sL.frame === last && Math.abs(sL.time - info.frameTimes[last]) < 1e-12, `setFrame(${last}) shows the last frame`, `frameIndex ${sL.frame}, time ${sL.time}`);
  // The frame where the bodies are farthest from where they started (an oscillating run may end
  // where it began), from the pose data; the scene must show them there.
  const far = await page.evaluate(() => {
    const d = window.hsmReport.data;
    let best = 0, bestSum = -1;
    for (let f = 0; f < window.hsmReport.frameCount; ++f) {
      let sum = 0;
      for (const b of d.scene.bodies) {
        const p = d.scene.poses.get(b.name);
        sum += Math.hypot(p[7 * f] - p[0], p[7 * f + 1] - p[1], p[7 * f + 2] - p[2]);
      }
      if (sum > bestSum) { bestSum = sum; best = f; }
    }
    return best;
  });
  const sF = await snap(far, 'far');
  const posF = await page.evaluate((names) => names.map((n) => window.hsmReport.bodyPosition(n)), info.bodies);
  const moved = info.bodies.map((n, k) => [n, Math.hypot(...posF[k].map((v, j) => v - pos0[k][j]))]).filter(([, d]) => d > 1e-6);
  check(moved.length > 0, `at least one body moved between the first frame and frame ${far} (where the bodies are farthest from their start)`,
    moved.length ? moved.map(([n, d]) => `${n} ${d.toExponential(3)} m`).join(', ') : `bodies: ${info.bodies.join(', ')}`);
  check(sF.diffFraction >= 0.001, `canvas pixels differ between the first frame and frame ${far} (>= 0.1% of pixels)`, `${(100 * sF.diffFraction).toFixed(3)}% differ`);

  // The 3D scene's body origins against the recorded centre-of-mass channels, at frames whose time
  // is a results.csv row (up to 25 frames spread over the run).
  const csvT = csv.col('time');
  const rowOf = (t) => { let lo = 0, hi = csvT.length - 1; while (lo < hi) { const m = (lo + hi) >> 1; if (csvT[m] < t) lo = m + 1; else hi = m; }
    for (const r of [lo - 1, lo]) if (r >= 0 && Math.abs(csvT[r] - t) <= 1e-9 * Math.max(1, Math.abs(t))) return r; return -1; };
  // Only body and frame channels are origins: a plane's "position" is its corner p1, and a plane's
  // own frame carries the plane's name.
  const originKind = new Map(info.channels.map((c) => [c.name, c.kind]));
  const withCols = info.sources.filter((n) => ['x', 'y', 'z'].every((a) => csv.has(`${n}.position.${a}`) &&
    ['body', 'frame'].includes(originKind.get(`${n}.position.${a}`))));
  const picks = [...new Set(Array.from({ length: Math.min(25, info.frameCount) }, (_, k) => Math.round(k * last / Math.max(1, Math.min(24, last)))))];
  let compared = 0; const bad = [];
  for (const f of picks) {
    const r = rowOf(info.frameTimes[f]);
    if (r < 0 || !withCols.length) continue;
    const got = await page.evaluate(([f, names]) => { window.hsmReport.setFrame(f); return names.map((n) => window.hsmReport.bodyPosition(n)); }, [f, withCols]);
    withCols.forEach((n, k) => ['x', 'y', 'z'].forEach((a, j) => {
      compared++;
      const want = csv.col(`${n}.position.${a}`)[r];
      if (!f32CloseTwice(got[k][j], want)) bad.push(`${n}.position.${a} at t=${csvT[r]}: scene ${got[k][j]}, results.csv ${want}`);
    }));
  }
  if (withCols.length && compared)
    check(!bad.length, `3D body positions equal results.csv's position channels (${compared} values, ${withCols.join(', ')})`, bad.slice(0, 5).join('; '));
  else console.log('NOTE no animation frame time matches a results.csv row with position channels: 3D positions not compared to the CSV');

  // A plot of the chosen channel shows exactly that channel's results.csv values.
  let chan = opt('--channel'), plotted = 0;
  if (!chan) {
    const posChans = info.channels.filter((c) => c.kind === 'body' && /\.position\.[xyz]$/.test(c.name) && csv.has(c.name));
    const varying = posChans.find((c) => { const v = csv.col(c.name); return Math.max(...v) > Math.min(...v); });
    chan = (varying || posChans[0] || {}).name;
  }
  if (check(chan && csv.has(chan) && info.channels.some((c) => c.name === chan), `channel to plot is in the report and in results.csv`, `channel "${chan}"`)) {
    const s = await page.evaluate((c) => { const i = window.hsmReport.addPlot([c]); return window.hsmReport.plotSeries(i); }, chan);
    const want = csv.col(chan), got = s.series[chan] || [];
    plotted = got.length;
    if (!info.decimated) {
      check(got.length === want.length && s.time.length === csvT.length, `plot of ${chan} has results.csv's ${want.length} rows`, `plot has ${got.length} values, ${s.time.length} times`);
      const badT = s.time.findIndex((t, i) => !(Math.abs(t - csvT[i]) <= 1e-11 * Math.max(1, Math.abs(csvT[i]))));
      check(badT < 0 && s.time.length === csvT.length, `plot times equal results.csv's time column`, badT >= 0 ? `row ${badT}: plot ${s.time[badT]}, csv ${csvT[badT]}` : '');
      const badV = got.findIndex((v, i) => !f32Close(v, want[i]));
      check(badV < 0 && got.length === want.length, `plot values of ${chan} equal results.csv to float32 precision`, badV >= 0 ? `row ${badV} (t=${csvT[badV]}): plot ${got[badV]}, csv ${want[badV]}` : '');
    } else {
      // Min/max decimation keeps every bucket's extremes: the global peaks survive exactly.
      const mx = Math.max(...want), mn = Math.min(...want);
      check(got.length === info.rows, `decimated plot of ${chan} has series.rows = ${info.rows} points`, `${got.length}`);
      check(f32Close(Math.max(...got), mx) && f32Close(Math.min(...got), mn), `decimated plot of ${chan} keeps results.csv's peaks`, `plot [${Math.min(...got)}, ${Math.max(...got)}], csv [${mn}, ${mx}]`);
    }
  }

  // Playing advances the animation by wall time x speed; pausing holds it.
  const played = await page.evaluate(async () => {
    const h = window.hsmReport;
    h.setFrame(0);
    const speed = +document.getElementById('speed').value;
    h.play();
    const t0 = performance.now();
    // At least 1.2 s, and until the first frame change (a loaded machine may render slowly), at most 20 s.
    await new Promise((r) => setTimeout(r, 1200));
    while (h.frameIndex() === 0 && performance.now() - t0 < 20000) await new Promise((r) => setTimeout(r, 100));
    h.pause();
    const wall = (performance.now() - t0) / 1000;
    const f1 = h.frameIndex(), t1 = h.time();
    await new Promise((r) => setTimeout(r, 300));
    return { speed, wall, f1, t1, f2: h.frameIndex(), end: h.data.scene.time[h.frameCount - 1] };
  });
  // The shown frame is the latest at or before sim time = wall x speed (ended early only at the last frame).
  const simT = Math.min(played.wall * played.speed, played.end);
  // Only bounds that hold on a loaded machine: the page's clock ticks when it gets to render, so a
  // busy CPU lets the shown frame lag the wall clock, but never run ahead of it.
  check(played.f1 > 0 && played.t1 <= simT + 1e-9, 'play() advances the animation, never ahead of wall time x speed',
    `after ${played.wall.toFixed(2)} s at ${played.speed}x: frame ${played.f1}, t = ${played.t1} s (sim time ${simT.toFixed(4)} s)`);
  check(played.f2 === played.f1, 'pause() holds the frame', `frame ${played.f1} then ${played.f2}`);

  // The channel tree: shift+click on a channel opens it in a new plot.
  if (chan) {
    const before = await page.locator('.plot-panel').count();
    await page.evaluate((c) => { const l = document.querySelector(`.tree-leaf[data-name="${CSS.escape(c)}"]`); for (let e = l; e; e = e.parentElement) if (e.tagName === 'DETAILS') e.open = true; }, chan);
    await page.locator(`.tree-leaf[data-name="${chan.replace(/"/g, '\\"')}"] .leaf-name`).click({ modifiers: ['Shift'] });
    const after = await page.locator('.plot-panel').count();
    const chips = await page.locator('.plot-panel:last-of-type .chip').allTextContents();
    check(after === before + 1 && chips.length === 1 && chips[0].startsWith(chan), 'shift+click on a tree channel opens it in a new plot', `plots ${before} -> ${after}, chips ${JSON.stringify(chips)}`);
  }

  // Exports: the last plot's PNG and SVG buttons and the 3D frame button each download a file.
  const grab = async (selector) => {
    const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click(selector)]);
    const p = await dl.path();
    return { name: dl.suggestedFilename(), url: dl.url(), bytes: readFileSync(p) };
  };
  const pngSize = (b) => (b.length > 24 && b.readUInt32BE(0) === 0x89504e47 ? [b.readUInt32BE(16), b.readUInt32BE(20)] : null);
  const plotPng = await grab('.plot-panel:last-of-type [data-a=png]');
  const ps = pngSize(plotPng.bytes);
  check(ps && ps[0] > 100 && ps[1] > 100, 'plot PNG export downloads a PNG image', `${plotPng.name}: ${ps ? ps.join('x') : 'not a PNG'}`);
  const plotSvg = await grab('.plot-panel:last-of-type [data-a=svg]');
  const svg = plotSvg.bytes.toString('utf8');
  const poly = /<polyline points="([^"]*)" fill="none" stroke="#1f77b4"/.exec(svg);
  const nPts = poly ? poly[1].trim().split(/\s+/).length : 0;
  check(svg.startsWith('<svg') && svg.trim().endsWith('</svg>') && nPts === plotted && plotted > 0,
    `plot SVG export holds the plotted channel's ${plotted} points`, `${plotSvg.name}: ${nPts} points in the polyline`);
  const framePng = await grab('#btn-frame-png');
  const fs = pngSize(framePng.bytes);
  check(fs && fs[0] === s0.w && fs[1] === s0.h, '3D frame PNG export downloads the canvas as a PNG', `${framePng.name}: ${fs ? fs.join('x') : 'not a PNG'}, canvas ${s0.w}x${s0.h}`);
  check([plotPng, plotSvg, framePng].every((d) => /^(data|blob):/.test(d.url)), 'exports use data:/blob: URLs only', [plotPng, plotSvg, framePng].map((d) => d.url.slice(0, 30)).join(', '));

  // A partial run must say so, with the failure text.
  const banner = await page.evaluate(() => { const b = document.getElementById('partial-banner'); return b && b.offsetParent !== null ? b.textContent : null; });
  if (info.status.completed === false)
    check(banner !== null && banner.includes(info.status.failure), 'partial run: the banner shows the failure text', `banner: ${banner}`);
  else check(banner === null, 'completed run: no partial banner', `banner: ${banner}`);

  await page.evaluate(() => window.hsmReport.setFrame(Math.floor(window.hsmReport.frameCount / 2)));
  const shot = join(resolve(runDir), 'report-screenshot.png');
  await page.screenshot({ path: shot, fullPage: true });
  check(existsSync(shot), `screenshot saved to ${shot}`);

  const hookErrors = await page.evaluate(() => window.hsmReport.errors);
  check(!hookErrors.length, 'hsmReport.errors is empty', hookErrors.join('\n'));
  check(!consoleErrors.length && !pageErrors.length, 'no console errors and no page errors', [...consoleErrors, ...pageErrors].join('\n'));
  const foreign = requests.filter((u) => u !== fileUrl && !u.startsWith('data:') && !u.startsWith('blob:'));
  check(!foreign.length, 'no request other than the report file itself', foreign.slice(0, 10).join(', '));
  exitCode = failed ? 1 : 0;
} catch (e) {
  check(false, 'check ran to the end', e.message);
} finally {
  await browser.close();
}
console.log(`report-check: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : exitCode);
