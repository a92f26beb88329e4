// Unit tests of the page's pure pieces, against hand-computed values (node --test report/test/).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from 'three';
import { inertiaEllipsoidSemiAxes, spansVolume, bodyGeometry, planeGeometry, nodeHullGeometry, massEllipsoidGeometry } from '../src/shapes.js';
import { decodeArray, decodeReport } from '../src/data.js';
import { Player } from '../src/player.js';
import { niceTicks } from '../src/export.js';
import { forceColor } from '../src/colors.js';

const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

test('inertia ellipsoid recovers the semi-axes of a uniform solid ellipsoid', () => {
  // a, b, c = 0.1, 0.08, 0.05 m, m = 4 kg: Ixx = m/5 (b^2 + c^2) = 0.00712, Iyy = m/5 (a^2 + c^2) = 0.01,
  // Izz = m/5 (a^2 + b^2) = 0.01312 kg m^2.
  const ax = inertiaEllipsoidSemiAxes(4, [0.00712, 0.01, 0.01312]);
  [0.1, 0.08, 0.05].forEach((v, i) => close(ax[i], v, 1e-12, `axis ${i}`));
  assert.equal(inertiaEllipsoidSemiAxes(4, [0.03, 0.01, 0.01]), null, 'triangle inequality violated: no ellipsoid');
  assert.equal(inertiaEllipsoidSemiAxes(0, [1, 1, 1]), null, 'zero mass: no ellipsoid');
});

test('a body with 4+ non-coplanar nodes is their convex hull; else the inertia ellipsoid', () => {
  const cube = []; for (const x of [0, 1]) for (const y of [0, 1]) for (const z of [0, 1]) cube.push({ p: [x, y, z] });
  const { geometry, kind } = bodyGeometry({ mass: 1, inertia: [1, 1, 1], nodes: cube });
  assert.equal(kind, 'hull');
  // Volume by the divergence theorem over the hull's triangles: the unit cube's is 1.
  const p = geometry.getAttribute('position');
  let vol = 0;
  const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
  for (let i = 0; i < p.count; i += 3) { a.fromBufferAttribute(p, i); b.fromBufferAttribute(p, i + 1); c.fromBufferAttribute(p, i + 2); vol += a.dot(b.cross(c)) / 6; }
  close(Math.abs(vol), 1, 1e-6, 'hull volume');
  const square = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]].map((q) => new THREE.Vector3(...q));
  assert.equal(spansVolume(square), false, 'four coplanar nodes span no volume');
  assert.equal(bodyGeometry({ mass: 4, inertia: [0.00712, 0.01, 0.01312], nodes: square.map((v) => ({ p: v.toArray() })) }).kind, 'ellipsoid');
  const ell = bodyGeometry({ mass: 4, inertia: [0.00712, 0.01, 0.01312], nodes: [] }).geometry;
  ell.computeBoundingBox();
  close(ell.boundingBox.max.x, 0.1, 1e-8, 'ellipsoid x extent (float32 geometry)');
  close(ell.boundingBox.max.z, 0.05, 1e-8, 'ellipsoid z extent (float32 geometry)');
});

test('plane face: the parallelogram p1 + s (p2 - p1) + t (p3 - p1), s, t in [0, 1]', () => {
  const { surface, outline } = planeGeometry([[0, 0, 0.5], [1, 0, 0.5], [0.5, 2, 0.5]]);
  surface.computeBoundingBox();
  const bb = surface.boundingBox;
  close(bb.min.x, 0, 1e-7, 'min x'); close(bb.max.x, 1.5, 1e-7, 'max x (p2 + p3 - p1)');
  close(bb.min.y, 0, 1e-7, 'min y'); close(bb.max.y, 2, 1e-7, 'max y');
  close(bb.min.z, 0.5, 1e-7, 'z'); close(bb.max.z, 0.5, 1e-7, 'z');
  // Area of the two triangles = |(p2 - p1) x (p3 - p1)| = 2.
  const p = surface.getAttribute('position');
  let area = 0;
  const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
  for (let i = 0; i < p.count; i += 3) {
    a.fromBufferAttribute(p, i); b.fromBufferAttribute(p, i + 1); c.fromBufferAttribute(p, i + 2);
    area += b.sub(a).cross(c.sub(a)).length() / 2;
  }
  close(area, 2, 1e-6, 'area');
  assert.equal(outline.getAttribute('position').count, 5, 'closed outline of 4 corners');
  assert.throws(() => planeGeometry([[0, 0, 0], [1, 0, 0], [2, 0, 0]]), /collinear/);
});

test('a body hull leaves out the muscle path points', () => {
  const cube = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1]];
  const far = [5, 5, 5];
  const body = { mass: 1, inertia: [1, 1, 1], nodes: [...cube, far].map((p) => ({ p })) };
  const volumeOf = (g) => {
    const p = g.getAttribute('position');
    let vol = 0;
    const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
    for (let i = 0; i < p.count; i += 3) { a.fromBufferAttribute(p, i); b.fromBufferAttribute(p, i + 1); c.fromBufferAttribute(p, i + 2); vol += a.dot(b.cross(c)) / 6; }
    return Math.abs(vol);
  };
  close(volumeOf(nodeHullGeometry(body, [far]).geometry), 1, 1e-6, 'unit cube without the muscle point');
  // With it: the cube plus the pyramid from (5,5,5) over the three faces it sees, 1 + 3 * (1/3 * 1 * 4) = 5.
  close(volumeOf(nodeHullGeometry(body, []).geometry), 5, 1e-6, 'hull with the far point');
  assert.equal(nodeHullGeometry(body, cube.slice(0, 6)), null, 'three nodes left: no hull');
  assert.equal(massEllipsoidGeometry({ mass: 0, inertia: [1, 1, 1] }).kind, 'sphere');
});

test('typed arrays decode from little-endian base64', () => {
  // 1.0 as f64 little-endian: 00 00 00 00 00 00 F0 3F; as f32: 00 00 80 3F.
  assert.deepEqual(Array.from(decodeArray({ dtype: 'f64', b64: 'AAAAAAAA8D8=' }, 'x')), [1]);
  assert.deepEqual(Array.from(decodeArray({ dtype: 'f32', b64: 'AACAPwAAAMA=' }, 'x')), [1, -2]); // -2.0f = 00 00 00 C0
  assert.throws(() => decodeArray({ dtype: 'i32', b64: '' }, 'scene.time'), /scene.time: unknown dtype "i32"/);
  assert.throws(() => decodeArray({ dtype: 'f64', b64: 'AACAPw==' }, 'series.time'), /series.time: 4 bytes is not a whole number of f64/);
});

test('the report decoder names the field whose length is wrong', () => {
  const b64 = (a) => ({ dtype: 'f32', b64: Buffer.from(new Float32Array(a).buffer).toString('base64') });
  const t = { dtype: 'f64', b64: Buffer.from(new Float64Array([0, 0.1]).buffer).toString('base64') };
  const base = { format: 'hsm-report/1', scene: { time: t, poses: { Head: b64(new Array(14).fill(0)) } }, channels: [], series: { time: t, values: [] } };
  assert.equal(decodeReport(base).scene.poses.get('Head').length, 14);
  assert.throws(() => decodeReport({ ...base, scene: { time: t, poses: { Head: b64([0, 0, 0, 1, 0, 0, 0]) } } }),
    /scene.poses\["Head"\]: 7 values, expected 7 per frame x 2 frames/);
  assert.throws(() => decodeReport({ ...base, channels: [{ name: 'a' }] }), /series.values has 0 arrays, channels lists 1/);
  assert.throws(() => decodeReport({ ...base, format: 'hsm-report/2' }), /data format is "hsm-report\/2"/);
  const r = decodeReport({ ...base, channels: [{ name: 'a' }], series: { time: t, values: [b64([1, 2, 3])] } });
  assert.throws(() => r.series.value(0), /series.values\[0\] \(a\): 3 values, series.time has 2/);
});

test('player picks the latest frame not after a time', () => {
  const p = new Player(new Float64Array([0, 0.1, 0.2, 0.3]));
  assert.deepEqual([-1, 0, 0.15, 0.2, 0.29, 0.3, 5].map((t) => p.frameAt(t)), [0, 0, 1, 2, 2, 3, 3]);
  p.setFrame(7); assert.equal(p.frame, 3, 'clamped to the last frame');
});

test('nice ticks are 1-2-5 steps covering the range', () => {
  assert.deepEqual(niceTicks(0, 0.3).map((v) => +v.toFixed(12)), [0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3]);
  assert.deepEqual(niceTicks(-3, 7, 5), [-2, 0, 2, 4, 6]);
});

test('muscle colour: 0 N grey-blue, run maximum red, linear in sRGB between', () => {
  const c = new THREE.Color();
  assert.equal(forceColor(0, 200, c).getHexString(), '7088a8');
  assert.equal(forceColor(200, 200, c).getHexString(), 'e02020');
  assert.equal(forceColor(-50, 200, c).getHexString(), '7088a8', 'compression shows as 0 N');
  // Half way: (0x70 + 0xe0)/2 = 0xa8, (0x88 + 0x20)/2 = 0x54, (0xa8 + 0x20)/2 = 0x64.
  assert.equal(forceColor(100, 200, c).getHexString(), 'a85464');
});
