// Entry point: reads the embedded run data, builds the header, 3D view, player controls, channel tree,
// plots, criteria and texts, and exposes window.hsmReport for tests and scripting.
import { readEmbeddedData } from './data.js';
import { SceneView, LAYERS, LAYER_LABELS } from './scene.js';
import { Player, SPEEDS } from './player.js';
import { PlotManager } from './plots.js';
import { buildTree } from './tree.js';
import { renderCriteria } from './criteria.js';
import { renderHeader, renderTexts } from './texts.js';
import { download } from './export.js';
import { FORCE_COLOR_ZERO, FORCE_COLOR_MAX, cssHex } from './colors.js';

const hook = { ready: false, errors: [], frameCount: 0 };
window.hsmReport = hook;
const record = (e) => {
  const msg = e && e.stack ? e.stack : String(e);
  hook.errors.push(msg);
  const box = document.getElementById('errors');
  if (box) { box.hidden = false; box.textContent += msg + '\n'; }
};
window.addEventListener('error', (ev) => record(ev.error || ev.message));
window.addEventListener('unhandledrejection', (ev) => record(ev.reason));

function $(id) { return document.getElementById(id); }

function buildControls(player, view, n) {
  const c = $('controls');
  c.innerHTML = `
    <button id="btn-back" title="Step back one frame (←)">◀|</button>
    <button id="btn-play" title="Play / pause (space)">Play</button>
    <button id="btn-fwd" title="Step forward one frame (→)">|▶</button>
    <input id="scrub" type="range" min="0" max="${Math.max(n - 1, 0)}" step="1" value="0" aria-label="Animation frame">
    <span id="time-readout" class="readout"></span>
    <label>speed <select id="speed">${SPEEDS.map((s) => `<option value="${s}"${s === player.speed ? ' selected' : ''}>${s}×</option>`).join('')}</select></label>
    <span class="views">view ${['side', 'front', 'top', 'free'].map((v) => `<button data-view="${v}">${v}</button>`).join('')}</span>
    <label title="Keep the camera on the model's centroid as it travels"><input id="follow" type="checkbox"${view.follow ? ' checked' : ''}> follow</label>
    <button id="btn-frame-png" title="Save the current 3D frame as PNG">Frame PNG</button>`;
  const play = $('btn-play');
  play.onclick = () => (player.playing ? player.pause() : player.play());
  player.onState((on) => { play.textContent = on ? 'Pause' : 'Play'; });
  $('btn-back').onclick = () => player.step(-1);
  $('btn-fwd').onclick = () => player.step(1);
  const scrub = $('scrub');
  scrub.oninput = () => { player.pause(); player.setFrame(+scrub.value); };
  $('speed').onchange = (e) => { player.speed = +e.target.value; if (player.playing) { player.pause(); player.play(); } };
  for (const b of c.querySelectorAll('[data-view]')) b.onclick = () => view.setView(b.dataset.view);
  $('follow').onchange = (e) => view.setFollow(e.target.checked);
  $('btn-frame-png').onclick = () => download(view.toPNG(), `frame-${String(player.frame).padStart(4, '0')}.png`);
  const readout = $('time-readout');
  player.onFrame((i, t) => {
    scrub.value = String(i);
    readout.textContent = `t = ${t.toFixed(4)} s · frame ${i + 1}/${n}`;
  });
  document.addEventListener('keydown', (e) => {
    if (e.target.closest('input, select, textarea')) return;
    if (e.key === ' ') { e.preventDefault(); play.click(); }
    else if (e.key === 'ArrowLeft') player.step(-1);
    else if (e.key === 'ArrowRight') player.step(1);
  });
}

function buildLayerToggles(view, data) {
  const have = {
    bodies: data.scene.bodies.length, origins: data.scene.bodies.length,
    nodes: data.scene.bodies.some((b) => b.nodes && b.nodes.length) || data.scene.groundNodes.length,
    springs: 0, muscles: 0, discs: 0, facets: 0, load_cells: 0,
    planes: data.scene.planes.length, frames: data.scene.frames.length,
  };
  for (const e of data.scene.elements) if (e.kind + 's' in have) have[e.kind + 's']++; else if (e.kind === 'load_cell') have.load_cells++;
  const box = $('layers');
  // Hundreds of node markers hide the shapes of a full model: they start hidden there.
  const nodeCount = data.scene.bodies.reduce((n, b) => n + (b.nodes ? b.nodes.length : 0), 0);
  const startHidden = new Set(nodeCount > 150 ? ['nodes'] : []);
  box.innerHTML = LAYERS.filter((l) => have[l]).map((l) =>
    `<label><input type="checkbox" data-layer="${l}"${startHidden.has(l) ? '' : ' checked'}> ${LAYER_LABELS[l]}</label>`).join('');
  for (const cb of box.querySelectorAll('input')) {
    cb.onchange = () => view.setLayerVisible(cb.dataset.layer, cb.checked);
    if (!cb.checked) view.setLayerVisible(cb.dataset.layer, false);
  }
  if (have.muscles) {
    const lg = $('force-legend');
    lg.hidden = false;
    lg.innerHTML = `<div>Muscle force</div><div class="bar" style="background:linear-gradient(to right, ${cssHex(FORCE_COLOR_ZERO)}, ${cssHex(FORCE_COLOR_MAX)})"></div>
      <div class="ends"><span>0 N</span><span>${+view.maxMuscleForce.toPrecision(4)} N</span></div>`;
  }
}

// Milliseconds spent in each start-up phase (hsmReport.timings), to see where a large report's time goes.
const timings = {};
let _t = performance.now();
const lap = (name) => { const now = performance.now(); timings[name] = Math.round(now - _t); _t = now; };

function init() {
  lap('before init');
  const data = readEmbeddedData();
  lap('decode');
  document.title = `${data.title} — hsm report`;
  renderHeader($('hdr'), data);
  renderCriteria($('criteria'), data.criteria);
  renderTexts($('texts'), data.texts);

  lap('texts and criteria');
  const player = new Player(data.scene.time);
  const view = new SceneView($('view3d'), data.scene);
  lap('3D scene');
  player.onFrame((i) => view.setFrame(i));
  buildControls(player, view, player.frameCount);
  buildLayerToggles(view, data);

  const plots = new PlotManager($('plot-list'), data, player);
  buildTree($('tree'), data.channels, (name, newPlot) => plots.addChannel(name, newPlot));
  $('new-plot').onclick = () => plots.addPlot([]);
  // Open plots at once: one per corridor the scenario names (what the run is compared with),
  // else the first body position channel.
  const withCorridor = data.corridors.map((c) => c.channel).filter((n) => data.channels.some((c) => c.name === n));
  const first = data.channels.find((c) => c.kind === 'body' && /\.position\.[xyz]$/.test(c.name)) || data.channels.find((c) => c.kind !== 'time' && c.name !== 'time');
  lap('channel tree');
  if (withCorridor.length) for (const n of withCorridor) plots.addPlot([n]);
  else if (first) plots.addPlot([first.name]);
  player.setFrame(0);
  lap('first plot and frame');

  Object.assign(hook, {
    frameCount: player.frameCount,
    frameIndex: () => player.frame,
    setFrame: (i) => player.setFrame(i),
    play: () => player.play(),
    pause: () => player.pause(),
    time: () => player.currentTime(),
    bodyPosition: (name) => view.bodyPosition(name),
    addPlot: (names) => plots.addPlot(names),
    plotSeries: (i) => plots.series(i),
    data,
    timings,
    ready: true,
  });
}

try { init(); } catch (e) { record(e); }
