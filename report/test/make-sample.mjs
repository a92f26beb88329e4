// Writes a synthetic run directory that follows the report data contract (report/README.md) exactly:
// RUN_DIR/results.csv and RUN_DIR/report.html (the template with the data JSON filled in, escaped the
// way hsm's C++ side escapes it). Motion in closed form, so the check can compare what the page shows.
//   node report/test/make-sample.mjs RUN_DIR [--template FILE] [--partial] [--decimate POINTS]
// --decimate: the page's series keep at most POINTS rows, min/max per bucket (results.csv keeps all rows).
import { mkdirSync, writeFileSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { buildTemplate, PLACEHOLDER } from '../build.mjs';

const args = process.argv.slice(2);
const runDir = args.find((a, i) => !a.startsWith('--') && !['--template', '--decimate'].includes(args[i - 1]));
if (!runDir) { console.error('usage: node report/test/make-sample.mjs RUN_DIR [--template FILE] [--partial]'); process.exit(2); }
const tIdx = args.indexOf('--template');
const template = tIdx >= 0 ? readFileSync(args[tIdx + 1], 'utf8') : await buildTemplate();
const partial = args.includes('--partial');
const dIdx = args.indexOf('--decimate');
const maxPoints = dIdx >= 0 ? Number(args[dIdx + 1]) : 0;
if (dIdx >= 0 && !(maxPoints >= 2)) { console.error('make-sample: error: --decimate needs a number of points >= 2'); process.exit(2); }

const g = 9.80665, dt = 0.001, rows = partial ? 181 : 301, every = 3;
const T = (rows - 1) * dt;
// Closed-form motion (model frame: x forward, y right, z down; gravity +z).
const upper = (t) => { const th = 3 * t; return { p: [0.5 * t, 0, -0.3 + 0.5 * g * t * t], q: [Math.cos(th / 2), 0, Math.sin(th / 2), 0] }; };
const lower = (t) => ({ p: [0, 0, 0.5 * g * t * t], q: [1, 0, 0, 0] });
const sled = (t) => ({ p: [0.5 * 20 * t * t, 0, 0.15], q: [1, 0, 0, 0] });
const sources = { Upper: upper, Lower: lower, Sled: sled };
const rot = ([w, x, y, z], [px, py, pz]) => { // q p q*, unit quaternion
  const tx = 2 * (y * pz - z * py), ty = 2 * (z * px - x * pz), tz = 2 * (x * py - y * px);
  return [px + w * tx + (y * tz - z * ty), py + w * ty + (z * tx - x * tz), pz + w * tz + (x * ty - y * tx)];
};
const world = (P, t) => {
  if (P.body === 'ground') return P.p;
  const X = sources[P.body](t);
  const r = rot(X.q, P.p);
  return [r[0] + X.p[0], r[1] + X.p[1], r[2] + X.p[2]];
};
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

const box = []; for (const x of [-0.08, 0.08]) for (const y of [-0.06, 0.06]) for (const z of [-0.1, 0.1]) box.push([x, y, z]);
const elements = [
  { name: 'Link', kind: 'spring', role: 'ligament', points: [{ body: 'Lower', p: [0, 0, -0.05] }, { body: 'Upper', p: [0, 0, 0.1] }] },
  { name: 'Tether', kind: 'spring', role: 'restraint', points: [{ body: 'ground', p: [0.2, 0, -0.5] }, { body: 'Upper', p: [0.08, 0, -0.1] }] },
  { name: 'SCM L', kind: 'muscle', points: [{ body: 'Lower', p: [0.03, -0.02, 0] }, { body: 'Upper', p: [0.05, -0.05, 0.05] }, { body: 'Upper', p: [0.06, -0.05, -0.05] }] },
  { name: 'D1', kind: 'disc', points: [{ body: 'Lower', p: [0.02, 0, -0.05] }, { body: 'Upper', p: [0.02, 0, 0.1] }] },
  { name: 'F1', kind: 'facet', points: [
    { body: 'Lower', p: [-0.03, 0.03, -0.04] }, { body: 'Lower', p: [-0.05, 0.03, -0.04] }, { body: 'Lower', p: [-0.04, 0.05, -0.04] },
    { body: 'Upper', p: [-0.03, 0.03, 0.09] }, { body: 'Upper', p: [-0.05, 0.03, 0.09] }, { body: 'Upper', p: [-0.04, 0.05, 0.09] }] },
  { name: 'upper_neck', kind: 'load_cell', points: [{ body: 'Upper', p: [0, 0, 0.1] }] },
];
const force = {
  Link: (t) => 5000 * (dist(...elements[0].points.map((P) => world(P, t))) - 0.15),
  Tether: (t) => Math.max(0, 800 * (dist(...elements[1].points.map((P) => world(P, t))) - 0.25)),
  'SCM L': (t) => 200 * Math.sin(Math.PI * t / 0.3) ** 2,
  D1: (t) => -300 * Math.sin(Math.PI * t / 0.3),
};

// Channels: the results.csv columns, in order, with the contract's kinds.
const channels = [
  ['time', 's', 'simulation time', 'time', '', (t) => t],
  ['Upper.position.x', 'm', 'Upper centre of mass position, ground frame, x', 'body', 'Upper', (t) => upper(t).p[0]],
  ['Upper.position.y', 'm', 'Upper centre of mass position, ground frame, y', 'body', 'Upper', (t) => upper(t).p[1]],
  ['Upper.position.z', 'm', 'Upper centre of mass position, ground frame, z', 'body', 'Upper', (t) => upper(t).p[2]],
  ['Upper.velocity.z', 'm/s', 'Upper centre of mass velocity, ground frame, z', 'body', 'Upper', (t) => g * t],
  ['Lower.position.x', 'm', 'Lower centre of mass position, ground frame, x', 'body', 'Lower', (t) => lower(t).p[0]],
  ['Lower.position.y', 'm', 'Lower centre of mass position, ground frame, y', 'body', 'Lower', (t) => lower(t).p[1]],
  ['Lower.position.z', 'm', 'Lower centre of mass position, ground frame, z', 'body', 'Lower', (t) => lower(t).p[2]],
  ['Lower.acceleration.z', 'm/s^2', 'Lower centre of mass acceleration, ground frame, z', 'body', 'Lower', () => g],
  ['Sled.position.x', 'm', 'Sled origin position, ground frame, x', 'frame', 'Sled', (t) => sled(t).p[0]],
  ['Link.force', 'N', 'Link tension (positive pulls the ends together)', 'spring', 'Link', force.Link],
  ['Link.length', 'm', 'Link distance between its ends', 'spring', 'Link', (t) => dist(...elements[0].points.map((P) => world(P, t)))],
  ['SCM L.force', 'N', 'SCM L tension', 'muscle', 'SCM L', force['SCM L']],
  ['D1.force.z', 'N', 'D1 axial force', 'disc', 'D1', force.D1],
  ['upper_neck.Fz', 'N', 'upper neck axial force', 'load_cell', 'upper_neck', (t) => -400 * Math.sin(Math.PI * t / 0.3)],
];

const f64 = (a) => ({ dtype: 'f64', b64: Buffer.from(new Float64Array(a).buffer).toString('base64') });
const f32 = (a) => ({ dtype: 'f32', b64: Buffer.from(new Float32Array(a).buffer).toString('base64') });
const rowTimes = Array.from({ length: rows }, (_, i) => i * dt);
const frameTimes = rowTimes.filter((_, i) => i % every === 0); // the same doubles as the rows they sample
const table = channels.map((c) => rowTimes.map((t) => c[5](t)));

const round12 = (v) => +v.toPrecision(12); // hsm writes 12 significant digits
mkdirSync(runDir, { recursive: true });
writeFileSync(join(runDir, 'results.csv'), [channels.map((c) => c[0]).join(','),
  ...rowTimes.map((_, r) => channels.map((_, k) => String(round12(table[k][r]))).join(','))].join('\n') + '\n');

// Min/max decimation: rows in buckets; each bucket gives two rows, at its first and last times, holding
// per channel its minimum and maximum in the order they occur (so every peak survives).
function decimate(times, cols, maxPts) {
  const n = times.length, k = Math.ceil(n / Math.floor(maxPts / 2));
  const t = [], out = cols.map(() => []);
  for (let b = 0; b < n; b += k) {
    const e = Math.min(n, b + k) - 1;
    t.push(times[b]); if (e > b) t.push(times[e]);
    cols.forEach((c, j) => {
      let lo = b, hi = b;
      for (let i = b; i <= e; i++) { if (c[i] < c[lo]) lo = i; if (c[i] > c[hi]) hi = i; }
      if (e > b) out[j].push(c[Math.min(lo, hi)], c[Math.max(lo, hi)]); else out[j].push(c[b]);
    });
  }
  return { t, out };
}
const dec = maxPoints ? decimate(rowTimes, table, maxPoints) : { t: rowTimes, out: table };

const poses = {};
for (const [name, X] of Object.entries(sources)) poses[name] = f32(frameTimes.flatMap((t) => { const x = X(t); return [...x.p, ...x.q]; }));
const forces = {};
for (const [name, F] of Object.entries(force)) forces[name] = f32(frameTimes.map(F));
const corrT = Array.from({ length: 31 }, (_, i) => i * 0.01);
const corrMean = corrT.map((t) => upper(t).p[2]);

const endTime = rowTimes[rows - 1];
const data = {
  format: 'hsm-report/1', title: 'synthetic_fall', generated: new Date(0).toISOString().replace('.000', ''), hsm_version: 'sample',
  status: partial ? { completed: false, end_time: endTime, failure: 'integrator failed at t = 0.18 s: step size below minimum (synthetic)' }
                  : { completed: true, end_time: endTime, failure: '' },
  scene: {
    bodies: [
      { name: 'Upper', mass: 4.5, inertia: [0.02, 0.025, 0.015], nodes: box.map((p, i) => ({ name: `c${i}`, p })) },
      { name: 'Lower', mass: 2.0, inertia: [0.01, 0.01, 0.005], nodes: [{ name: 'top', p: [0, 0, -0.05] }, { name: 'bottom', p: [0, 0, 0.05] }] },
    ],
    frames: [{ name: 'Sled', nodes: [{ name: 'seat_ref', p: [0, 0, 0] }] }],
    ground_nodes: [{ name: 'anchor', p: [0.2, 0, -0.5] }],
    elements,
    planes: [
      { name: 'Floor', frame: 'ground', points: [[0, 0, 0.5], [1, 0, 0.5], [0, 1, 0.5]] },
      { name: 'Seat pan', frame: 'Sled', points: [[0, 0, 0], [1, 0, 0], [0, 1, 0]] },
    ],
    time: f64(frameTimes), poses, forces,
  },
  channels: channels.map(([name, unit, description, kind, element]) => ({ name, unit, description, kind, element })),
  series: { time: f64(dec.t), values: dec.out.map(f32), rows: dec.t.length, decimated: !!maxPoints },
  corridors: [{ channel: 'Upper.position.z', label: 'synthetic corridor, mean ± 0.02 m', source: 'make-sample.mjs (closed form)',
    time: f64(corrT), mean: f32(corrMean), lower: f32(corrMean.map((v) => v - 0.02)), upper: f32(corrMean.map((v) => v + 0.02)) }],
  criteria: {
    source: 'results.csv', map: 'default', partial, start_time: 0, end_time: endTime, samples: rows,
    criteria: {
      HIC15: { value: 91.2, unit: '', time: 0.096, t1: 0.09, t2: 0.105, inputs: ['Upper.acceleration.x'], filter: 'CFC 1000' },
      NIC: { status: 'not computed: missing channel T1.acceleration.x', inputs: ['T1.acceleration.x', 'Head.acceleration.x'], filter: 'CFC 60' },
    },
    loads: { upper_neck: { Fz: { value: -400, time: 0.15 } } },
    limits: { checked: true, crossed: 1, limits: [{ element: 'Link', quantity: 'force', limit: 1000, peak: 1250, time: 0.2 }] },
  },
  texts: [
    { title: 'Scenario: synthetic.xml', text: '<scenario name="synthetic_fall">\n  <simulation end="0.3"/>\n</scenario>\n' },
    { title: 'log.txt', text: 'Status: synthetic run; this text holds </script> to test the escaping\n' },
  ],
};
// As the C++ side: "<" escaped so no text in the JSON can close the <script> element.
const json = JSON.stringify(data).replace(/</g, '\\u003c');
writeFileSync(join(runDir, 'report.html'), template.replace(PLACEHOLDER, () => json));
console.log(`sample run: ${join(runDir, 'results.csv')} (${rows} rows), ${join(runDir, 'report.html')} (${frameTimes.length} frames, ${dec.t.length} plotted rows)`);
