// Static body shapes in the BODY frame (origin = centre of mass, body axes).
// A body is drawn twice: faintly, as the ellipsoid of uniform density with its mass and principal
// inertia (the "slice" of head or neck the body stands for, spec 4.2.1: the only size the model gives),
// and, where at least 4 non-coplanar nodes remain once the muscle path points are left out, as the
// convex hull of those nodes (the bone's landmarks; muscle attachments reach far outside the bone).
import * as THREE from 'three';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';

// True when the points span a volume: some tetrahedron of them has a volume that is not negligible
// relative to the points' extent (ConvexHull needs that; coplanar points give a degenerate hull).
export function spansVolume(points) {
  if (points.length < 4) return false;
  const box = new THREE.Box3().setFromPoints(points);
  const ext = box.getSize(new THREE.Vector3()).length();
  if (!(ext > 0)) return false;
  // Farthest pair, then the point farthest from that line, then farthest from that plane.
  const a = points[0];
  let b = a, best = -1;
  for (const p of points) { const d = p.distanceToSquared(a); if (d > best) { best = d; b = p; } }
  const ab = new THREE.Vector3().subVectors(b, a);
  let c = a; best = -1;
  const t = new THREE.Vector3();
  for (const p of points) { const d = t.subVectors(p, a).cross(ab).lengthSq(); if (d > best) { best = d; c = p; } }
  const n = new THREE.Vector3().subVectors(c, a).cross(ab);
  if (!(n.lengthSq() > 0)) return false;
  n.normalize();
  let h = 0;
  for (const p of points) h = Math.max(h, Math.abs(t.subVectors(p, a).dot(n)));
  return h > 1e-6 * ext;
}

// Semi-axes of the uniform solid ellipsoid with mass m and principal moments I = [Ixx, Iyy, Izz]:
// Ixx = m/5 (b^2 + c^2) etc., so a^2 = 5/(2m) (Iyy + Izz - Ixx), b^2 = 5/(2m) (Ixx + Izz - Iyy),
// c^2 = 5/(2m) (Ixx + Iyy - Izz). Returns null when mass or inertia cannot give a real ellipsoid.
export function inertiaEllipsoidSemiAxes(mass, inertia) {
  if (!(mass > 0) || !Array.isArray(inertia) || inertia.length < 3) return null;
  const [ixx, iyy, izz] = inertia;
  const k = 5 / (2 * mass);
  const sq = [k * (iyy + izz - ixx), k * (ixx + izz - iyy), k * (ixx + iyy - izz)];
  if (!sq.every((v) => v > 0 && Number.isFinite(v))) return null;
  return sq.map(Math.sqrt);
}

// Hull of a body's nodes, leaving out those within 1e-6 m of a point in `exclude` (muscle path points
// on this body): {geometry, kind: 'hull'} or null when fewer than 4 non-coplanar nodes remain.
export function nodeHullGeometry(body, exclude = []) {
  const ex = exclude.map((q) => new THREE.Vector3(q[0], q[1], q[2]));
  const pts = (body.nodes || []).map((n) => new THREE.Vector3(n.p[0], n.p[1], n.p[2]))
    .filter((v) => !ex.some((q) => q.distanceTo(v) < 1e-6));
  return spansVolume(pts) ? { geometry: new ConvexGeometry(pts), kind: 'hull' } : null;
}

// The mass ellipsoid: {geometry, kind: 'ellipsoid'}, or a 1 cm marker sphere ({kind: 'sphere'}) when
// mass and inertia give no real ellipsoid, so the body is still seen.
export function massEllipsoidGeometry(body) {
  const axes = inertiaEllipsoidSemiAxes(body.mass, body.inertia);
  const g = new THREE.SphereGeometry(1, 24, 16);
  if (axes) { g.scale(axes[0], axes[1], axes[2]); return { geometry: g, kind: 'ellipsoid' }; }
  g.scale(0.01, 0.01, 0.01);
  return { geometry: g, kind: 'sphere' };
}

// The main shape of a body: the hull of its (non-muscle) nodes, else its mass ellipsoid.
export function bodyGeometry(body, exclude = []) {
  return nodeHullGeometry(body, exclude) || massEllipsoidGeometry(body);
}

// The plane's own bounded face, the parallelogram p1 + s (p2 - p1) + t (p3 - p1), s, t in [0, 1]
// (what hsm's contact planes span), in the coordinates of the plane's frame.
export function planeGeometry(points) {
  const [p1, p2, p3] = points.map((p) => new THREE.Vector3(p[0], p[1], p[2]));
  const u = new THREE.Vector3().subVectors(p2, p1), v = new THREE.Vector3().subVectors(p3, p1);
  const n = new THREE.Vector3().crossVectors(u, v);
  if (!(u.lengthSq() > 0) || !(n.lengthSq() > 0)) throw new Error('plane points are collinear');
  const p4 = new THREE.Vector3().copy(p2).add(v);
  const c = [p1, p2, p4, p3];
  const pos = new Float32Array([...c[0].toArray(), ...c[1].toArray(), ...c[2].toArray(),
                                ...c[0].toArray(), ...c[2].toArray(), ...c[3].toArray()]);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.computeVertexNormals();
  const outline = new THREE.BufferGeometry().setFromPoints([c[0], c[1], c[2], c[3], c[0]]);
  return { surface: g, outline };
}
