// Time-history plots (uPlot). Each plot holds one or more channels on one x (time) axis; a corridor
// (band lower..upper and dashed mean) is drawn under a plotted channel that has one; a vertical line
// follows the animation time; a click on a plot moves the animation there.
import uPlot from 'uplot';
import { plotToPNG, plotToSVG, download } from './export.js';

const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22'];
const CORRIDOR_FILL = 'rgba(120,120,120,0.22)';
const CORRIDOR_MEAN = '#555';

export class PlotManager {
  constructor(container, data, player) {
    this.container = container;
    this.data = data;
    this.player = player;
    this.plots = [];      // index = plot id for the test hook; closed plots stay as null
    this.active = -1;     // plot that a channel click adds to
    this.corridorsByChannel = new Map();
    for (const c of data.corridors) {
      if (!this.corridorsByChannel.has(c.channel)) this.corridorsByChannel.set(c.channel, []);
      this.corridorsByChannel.get(c.channel).push(c);
    }
    player.onFrame((_, t) => { for (const p of this.plots) if (p) p.setCursor(t); });
  }

  channel(name) {
    const i = this.data.channelIndex.get(name);
    if (i === undefined) throw new Error(`no channel named "${name}"`);
    return { index: i, ...this.data.channels[i] };
  }

  addPlot(names = []) {
    const id = this.plots.length;
    const plot = new Plot(this, id);
    this.plots.push(plot);
    this.setActive(id);
    for (const n of names) plot.add(n);
    if (!names.length) plot.rebuild();
    return id;
  }

  // Adds a channel to the active plot, or to a new one when there is none or `newPlot`.
  addChannel(name, newPlot = false) {
    if (newPlot || this.active < 0 || !this.plots[this.active]) return this.addPlot([name]);
    this.plots[this.active].add(name);
    return this.active;
  }

  setActive(id) {
    this.active = id;
    for (const p of this.plots) if (p) p.el.classList.toggle('active', p.id === id);
  }

  close(id) {
    const p = this.plots[id];
    if (!p) return;
    p.destroy();
    this.plots[id] = null;
    if (this.active === id) {
      const open = this.plots.filter(Boolean);
      this.setActive(open.length ? open[open.length - 1].id : -1);
    }
  }

  // What the plot shows: uPlot's own data arrays.
  series(id) {
    const p = this.plots[id];
    if (!p) throw new Error(`no open plot ${id}`);
    const d = p.u.data;
    const out = { time: Array.from(d[0]), series: {} };
    p.names.forEach((n, k) => { out.series[n] = Array.from(d[k + 1]); });
    return out;
  }
}

class Plot {
  constructor(mgr, id) {
    this.mgr = mgr;
    this.id = id;
    this.names = [];
    this.el = document.createElement('div');
    this.el.className = 'plot-panel';
    this.el.innerHTML = `<div class="plot-head"><span class="plot-title">Plot ${id + 1}</span>
      <span class="plot-chips"></span><span class="plot-actions">
      <button data-a="png" title="Save this plot as PNG">PNG</button>
      <button data-a="svg" title="Save this plot as SVG">SVG</button>
      <button data-a="close" title="Close this plot">✕</button></span></div>
      <div class="plot-note"></div><div class="plot-body"></div><div class="plot-corridors"></div>`;
    this.el.addEventListener('mousedown', () => mgr.setActive(id), true);
    this.el.querySelector('[data-a=png]').onclick = () => download(plotToPNG(this.u, this.exportInfo()), this.fileName('png'));
    this.el.querySelector('[data-a=svg]').onclick = () => download(plotToSVG(this.u, this.exportInfo()), this.fileName('svg'));
    this.el.querySelector('[data-a=close]').onclick = () => mgr.close(id);
    this.body = this.el.querySelector('.plot-body');
    mgr.container.appendChild(this.el);
    new ResizeObserver(() => { if (this.u) this.u.setSize(this.size()); }).observe(this.body);
  }

  add(name) {
    this.mgr.channel(name); // throws for an unknown name
    if (!this.names.includes(name)) this.names.push(name);
    this.rebuild();
  }

  remove(name) { this.names = this.names.filter((n) => n !== name); this.rebuild(); }

  fileName(ext) { return `${this.mgr.data.title}-${this.names.join('+').replace(/[^\w.+-]+/g, '_') || 'plot'}.${ext}`; }

  exportInfo() {
    return { title: `${this.mgr.data.title}: ${this.names.join(', ')}`, corridors: this.corridors(),
      series: this.names.map((n, k) => ({ label: this.label(n), color: PALETTE[k % PALETTE.length] })),
      yLabel: this.yLabel(), xLabel: 'time (s)' };
  }

  label(n) { const c = this.mgr.channel(n); return c.unit ? `${n} (${c.unit})` : n; }
  units() { return [...new Set(this.names.map((n) => this.mgr.channel(n).unit || ''))]; }
  yLabel() { return this.units().filter(Boolean).join(', '); }
  corridors() { return this.names.flatMap((n) => this.mgr.corridorsByChannel.get(n) || []); }

  size() { return { width: Math.max(this.body.clientWidth, 200), height: 240 }; }

  rebuild() {
    if (this.u) { this.u.destroy(); this.u = null; }
    const { data } = this.mgr;
    const chips = this.el.querySelector('.plot-chips');
    chips.innerHTML = '';
    this.names.forEach((n, k) => {
      const chip = document.createElement('span');
      chip.className = 'chip';
      chip.style.borderColor = PALETTE[k % PALETTE.length];
      chip.textContent = this.label(n);
      const x = document.createElement('button');
      x.textContent = '×'; x.title = 'Remove from this plot';
      x.onclick = (e) => { e.stopPropagation(); this.remove(n); };
      chip.appendChild(x);
      chips.appendChild(chip);
    });
    const notes = [];
    const units = this.units();
    if (units.length > 1) notes.push(`Units differ (${units.map((u) => u || 'no unit').join(', ')}): the channels share one y axis; a plot per unit reads better.`);
    if (data.series.decimated) notes.push(`Data decimated to ${data.series.rows} points (each bucket keeps its minimum and maximum, so peaks show).`);
    if (!this.names.length) notes.push('Empty plot: click a channel in the tree to add it here.');
    this.el.querySelector('.plot-note').textContent = notes.join(' ');
    const cors = this.corridors();
    this.el.querySelector('.plot-corridors').innerHTML = cors.map((c) =>
      `<span class="corr-key"><span class="corr-band"></span><span class="corr-mean"></span>${esc(c.channel)}: ${esc(c.label)}${c.source ? ' — ' + esc(c.source) : ''}</span>`).join('');

    const vals = this.names.map((n) => data.series.value(this.mgr.channel(n).index));
    const opts = {
      ...this.size(),
      scales: { x: { time: false }, y: { range: (u, min, max) => yRange(min, max, cors) } },
      axes: [{ label: 'time (s)' }, { label: this.yLabel(), size: 60 }],
      series: [{ label: 'time (s)' }, ...this.names.map((n, k) => ({ label: this.label(n), stroke: PALETTE[k % PALETTE.length], width: 1.5, points: { show: false } }))],
      legend: { show: true },
      hooks: {
        drawClear: [(u) => drawCorridors(u, cors)],
        setScale: [() => this.setCursor(this.mgr.player.currentTime())],
      },
    };
    this.u = new uPlot(opts, [data.series.time, ...vals], this.body);
    // Animation-time cursor: a DOM line over the plot (moving it redraws nothing; exports leave it out).
    this.cursor = document.createElement('div');
    this.cursor.className = 'anim-cursor';
    this.u.over.appendChild(this.cursor);
    let downX = 0;
    this.u.over.addEventListener('mousedown', (e) => { downX = e.clientX; });
    this.u.over.addEventListener('click', (e) => {
      if (Math.abs(e.clientX - downX) > 3) return; // a drag zooms; only a click seeks
      const t = this.u.posToVal(e.offsetX, 'x');
      this.mgr.player.pause();
      this.mgr.player.setFrame(this.mgr.player.frameAt(t));
    });
    this.setCursor(this.mgr.player.currentTime());
  }

  setCursor(t) {
    if (!this.u || !this.cursor) return;
    const x = this.u.valToPos(t, 'x');
    const inside = Number.isFinite(x) && x >= 0 && x <= this.u.over.clientWidth;
    this.cursor.style.display = inside ? 'block' : 'none';
    if (inside) this.cursor.style.left = `${x}px`;
  }

  destroy() { if (this.u) this.u.destroy(); this.el.remove(); }
}

// y range covering the data and every corridor drawn, padded like uPlot's default.
function yRange(min, max, cors) {
  for (const c of cors) for (const a of [c.lower, c.upper, c.mean]) if (a) for (let i = 0; i < a.length; i++) {
    if (a[i] < min) min = a[i];
    if (a[i] > max) max = a[i];
  }
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [0, 1];
  return uPlot.rangeNum(min, max, 0.1, true);
}

// Draws the corridors under the series, clipped to the plot area (canvas pixels).
export function drawCorridors(u, cors) {
  if (!cors.length) return;
  const ctx = u.ctx;
  const { left, top, width, height } = u.bbox;
  ctx.save();
  ctx.beginPath(); ctx.rect(left, top, width, height); ctx.clip();
  for (const c of cors) {
    const X = (i) => u.valToPos(c.time[i], 'x', true), Y = (v) => u.valToPos(v, 'y', true);
    if (c.lower && c.upper) {
      ctx.beginPath();
      for (let i = 0; i < c.time.length; i++) (i ? ctx.lineTo : ctx.moveTo).call(ctx, X(i), Y(c.upper[i]));
      for (let i = c.time.length - 1; i >= 0; i--) ctx.lineTo(X(i), Y(c.lower[i]));
      ctx.closePath();
      ctx.fillStyle = CORRIDOR_FILL;
      ctx.fill();
    }
    if (c.mean) {
      ctx.beginPath();
      for (let i = 0; i < c.time.length; i++) (i ? ctx.lineTo : ctx.moveTo).call(ctx, X(i), Y(c.mean[i]));
      ctx.setLineDash([6 * devicePixelRatio, 4 * devicePixelRatio]);
      ctx.strokeStyle = CORRIDOR_MEAN;
      ctx.lineWidth = 1.5 * devicePixelRatio;
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }
  ctx.restore();
}

export const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
