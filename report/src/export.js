// Pictures for papers: a plot as PNG (uPlot's canvas on white with a title and key) or SVG (a small
// serializer of the plotted data at the plot's current zoom), the 3D frame as PNG. Downloads use
// data:/blob: URLs only, so nothing leaves the page.

export function download(data, fileName) {
  const a = document.createElement('a');
  let url = data;
  if (data instanceof Blob) url = URL.createObjectURL(data);
  a.href = url;
  a.download = fileName;
  document.body.appendChild(a);
  a.click();
  a.remove();
  if (data instanceof Blob) setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// PNG data URL of the plot: title above, uPlot's canvas (axes, series, corridors), a key below.
export function plotToPNG(u, info) {
  const src = u.ctx.canvas;
  const dpr = src.width / Math.max(src.clientWidth || u.width, 1);
  const pad = 10 * dpr, line = 18 * dpr;
  const keys = [...info.series.map((s) => ({ ...s, kind: 'line' })), ...info.corridors.map((c) => ({ label: `${c.channel}: ${c.label}`, kind: 'corridor' }))];
  const out = document.createElement('canvas');
  out.width = src.width + 2 * pad;
  out.height = src.height + 2 * pad + line * (1 + keys.length);
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.fillStyle = '#000';
  ctx.font = `${13 * dpr}px sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.fillText(info.title, pad, pad + line / 2);
  ctx.drawImage(src, pad, pad + line);
  keys.forEach((k, i) => {
    const y = pad + line + src.height + line * (i + 0.5);
    if (k.kind === 'line') { ctx.strokeStyle = k.color; ctx.lineWidth = 2 * dpr; ctx.beginPath(); ctx.moveTo(pad, y); ctx.lineTo(pad + 24 * dpr, y); ctx.stroke(); }
    else { ctx.fillStyle = 'rgba(120,120,120,0.3)'; ctx.fillRect(pad, y - 5 * dpr, 24 * dpr, 10 * dpr); }
    ctx.fillStyle = '#000';
    ctx.fillText(k.label, pad + 30 * dpr, y);
  });
  return out.toDataURL('image/png');
}

// "Nice" tick values (1, 2, 5 x 10^n steps) covering [min, max].
export function niceTicks(min, max, target = 6) {
  if (!(max > min)) return [min];
  const raw = (max - min) / target;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw);
  const ticks = [];
  for (let v = Math.ceil(min / step) * step; v <= max + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

const xmlEsc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
const fmt = (v) => +v.toPrecision(6) + '';

// SVG Blob of the plot at its current x and y ranges.
export function plotToSVG(u, info) {
  const W = 800, H = 420, L = 80, R = 20, T = 36, B = 50;
  const keyH = 18 * (info.series.length + info.corridors.length);
  const xs = u.scales.x, ys = u.scales.y;
  const X = (v) => L + ((v - xs.min) / (xs.max - xs.min)) * (W - L - R);
  const Y = (v) => T + (1 - (v - ys.min) / (ys.max - ys.min)) * (H - T - B);
  const o = [];
  o.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H + keyH}" viewBox="0 0 ${W} ${H + keyH}" font-family="sans-serif" font-size="12">`);
  o.push(`<rect width="100%" height="100%" fill="#fff"/>`);
  o.push(`<text x="${L}" y="20" font-size="14">${xmlEsc(info.title)}</text>`);
  o.push(`<defs><clipPath id="area"><rect x="${L}" y="${T}" width="${W - L - R}" height="${H - T - B}"/></clipPath></defs>`);
  for (const t of niceTicks(xs.min, xs.max)) o.push(`<line x1="${X(t)}" x2="${X(t)}" y1="${T}" y2="${H - B}" stroke="#ddd"/><text x="${X(t)}" y="${H - B + 16}" text-anchor="middle">${fmt(t)}</text>`);
  for (const t of niceTicks(ys.min, ys.max)) o.push(`<line x1="${L}" x2="${W - R}" y1="${Y(t)}" y2="${Y(t)}" stroke="#ddd"/><text x="${L - 6}" y="${Y(t) + 4}" text-anchor="end">${fmt(t)}</text>`);
  o.push(`<rect x="${L}" y="${T}" width="${W - L - R}" height="${H - T - B}" fill="none" stroke="#000"/>`);
  o.push(`<text x="${(L + W - R) / 2}" y="${H - 12}" text-anchor="middle">${xmlEsc(info.xLabel)}</text>`);
  o.push(`<text transform="translate(18 ${(T + H - B) / 2}) rotate(-90)" text-anchor="middle">${xmlEsc(info.yLabel)}</text>`);
  o.push(`<g clip-path="url(#area)">`);
  for (const c of info.corridors) {
    const n = c.time.length;
    if (c.lower && c.upper) {
      const pts = [];
      for (let i = 0; i < n; i++) pts.push(`${X(c.time[i]).toFixed(2)},${Y(c.upper[i]).toFixed(2)}`);
      for (let i = n - 1; i >= 0; i--) pts.push(`${X(c.time[i]).toFixed(2)},${Y(c.lower[i]).toFixed(2)}`);
      o.push(`<polygon points="${pts.join(' ')}" fill="rgb(120,120,120)" fill-opacity="0.22"/>`);
    }
    if (c.mean) {
      const pts = [];
      for (let i = 0; i < n; i++) pts.push(`${X(c.time[i]).toFixed(2)},${Y(c.mean[i]).toFixed(2)}`);
      o.push(`<polyline points="${pts.join(' ')}" fill="none" stroke="#555" stroke-width="1.5" stroke-dasharray="6 4"/>`);
    }
  }
  const t = u.data[0];
  info.series.forEach((s, k) => {
    const y = u.data[k + 1];
    const pts = [];
    for (let i = 0; i < t.length; i++) {
      // Points just outside the range keep the line running to the plot edge; the clip trims it.
      if ((i + 1 < t.length && t[i + 1] < xs.min) || (i > 0 && t[i - 1] > xs.max)) continue;
      if (y[i] == null || !Number.isFinite(y[i])) continue;
      pts.push(`${X(t[i]).toFixed(2)},${Y(y[i]).toFixed(2)}`);
    }
    o.push(`<polyline points="${pts.join(' ')}" fill="none" stroke="${s.color}" stroke-width="1.5"/>`);
  });
  o.push(`</g>`);
  let ky = H + 4;
  for (const s of info.series) { o.push(`<line x1="${L}" x2="${L + 24}" y1="${ky + 5}" y2="${ky + 5}" stroke="${s.color}" stroke-width="2"/><text x="${L + 30}" y="${ky + 9}">${xmlEsc(s.label)}</text>`); ky += 18; }
  for (const c of info.corridors) { o.push(`<rect x="${L}" y="${ky}" width="24" height="10" fill="rgb(120,120,120)" fill-opacity="0.3"/><text x="${L + 30}" y="${ky + 9}">${xmlEsc(c.channel + ': ' + c.label)}</text>`); ky += 18; }
  o.push(`</svg>`);
  return new Blob([o.join('\n')], { type: 'image/svg+xml' });
}
