// The 3D view: builds the three.js scene once from data.scene, then per animation frame only writes
// transforms and the element lines' vertex buffers (no allocation in setFrame).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { nodeHullGeometry, massEllipsoidGeometry, planeGeometry } from './shapes.js';
import { forceColor, FORCE_COLOR_ZERO, FORCE_COLOR_MAX } from './colors.js';

// Element types the user can show or hide (the toggles).
export const LAYERS = ['bodies', 'origins', 'nodes', 'springs', 'muscles', 'discs', 'facets',
                       'load_cells', 'planes', 'frames'];
export const LAYER_LABELS = { bodies: 'Bodies', origins: 'Origins', nodes: 'Nodes', springs: 'Springs',
  muscles: 'Muscles', discs: 'Discs', facets: 'Facets', load_cells: 'Load cells', planes: 'Planes', frames: 'Frames' };

const ROLE_COLORS = { ligament: 0xd8b040, restraint: 0x40b070 };

export class SceneView {
  constructor(container, scene) {
    this.container = container;
    this.data = scene;
    this.frameCount = scene.time.length;
    this.frame = 0;

    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xf4f6f9, 1);
    this.canvas = this.renderer.domElement;
    this.canvas.id = 'hsm-canvas';
    container.appendChild(this.canvas);

    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.001, 100);
    // Model frame: x forward, y right, z DOWN (SAE J211), so "up" on screen is -z.
    this.camera.up.set(0, 0, -1);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.7));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, 0.6, -2); // from above (-z) and in front
    this.scene.add(sun);
    this.scene.add(new THREE.AxesHelper(0.05)); // model (ground) frame at its origin

    this.layers = Object.fromEntries(LAYERS.map((k) => [k, new THREE.Group()]));
    for (const g of Object.values(this.layers)) this.scene.add(g);

    this._buildSources();
    this._buildStatic();
    this._buildLines();
    this._fitView();

    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.target.copy(this.center);
    this.controls.addEventListener('change', () => this.render());
    this.setView('side');

    this._resize();
    new ResizeObserver(() => { this._resize(); this.render(); }).observe(container);
    this.setFrame(0);
  }

  // One Group per body and per frame; its transform is X_G (pose) at the current frame.
  _buildSources() {
    const { bodies, frames, poses } = this.data;
    this.sources = new Map(); // name -> {group, pose: Float32Array|null}
    const add = (name, required) => {
      const pose = poses.get(name) || null;
      if (!pose && required) throw new Error(`scene.poses has no entry for body "${name}"`);
      const group = new THREE.Group();
      group.name = name;
      this.scene.add(group);
      this.sources.set(name, { group, pose, layerChildren: [] });
    };
    for (const b of bodies) add(b.name, true);
    for (const f of frames) add(f.name, false); // a frame without a pose stays where the model frame is
    this.sourceList = [...this.sources.values()];
  }

  // Children of a source's group that must follow a layer toggle are parented to a per-source
  // sub-group for that layer, so a toggle is one .visible flip per sub-group.
  _sub(sourceName, layer) {
    const src = this.sources.get(sourceName);
    const key = 'layer_' + layer;
    if (!src[key]) {
      src[key] = new THREE.Group();
      src.group.add(src[key]);
      src.layerChildren.push([layer, src[key]]);
    }
    return src[key];
  }

  _buildStatic() {
    const { bodies, frames, planes, elements, groundNodes } = this.data;
    const originGeom = new THREE.SphereGeometry(0.004, 12, 8);
    const originMat = new THREE.MeshBasicMaterial({ color: 0x202020 });
    const nodeMat = new THREE.PointsMaterial({ color: 0x303a48, size: 4, sizeAttenuation: false });
    this.bodyShapes = {};
    const musclePoints = new Map(); // body -> its muscle path points, left out of its hull
    for (const e of elements) if (e.kind === 'muscle')
      for (const q of e.points) (musclePoints.get(q.body) || musclePoints.set(q.body, []).get(q.body)).push(q.p);
    bodies.forEach((b, i) => {
      const hull = nodeHullGeometry(b, musclePoints.get(b.name) || []);
      const mass = massEllipsoidGeometry(b);
      this.bodyShapes[b.name] = hull ? 'hull' : mass.kind;
      const hue = (i * 0.137) % 1;
      const colour = new THREE.Color().setHSL(hue, 0.45, 0.6);
      const mat = (opacity) => new THREE.MeshLambertMaterial({ color: colour, transparent: true, opacity, depthWrite: false,
        side: THREE.DoubleSide });
      // With a hull the ellipsoid is only a faint envelope of the mass; without, it is the body.
      this._sub(b.name, 'bodies').add(new THREE.Mesh(mass.geometry, mat(hull ? 0.12 : 0.45)));
      if (hull) this._sub(b.name, 'bodies').add(new THREE.Mesh(hull.geometry, mat(0.6)));
      this._sub(b.name, 'origins').add(new THREE.Mesh(originGeom, originMat));
      if (b.nodes && b.nodes.length) this._sub(b.name, 'nodes').add(pointsOf(b.nodes.map((n) => n.p), nodeMat));
    });
    for (const f of frames) {
      this._sub(f.name, 'frames').add(new THREE.AxesHelper(0.04));
      if (f.nodes && f.nodes.length) this._sub(f.name, 'nodes').add(pointsOf(f.nodes.map((n) => n.p), nodeMat));
    }
    if (groundNodes.length) this.layers.nodes.add(pointsOf(groundNodes.map((n) => n.p), nodeMat));

    const planeMat = new THREE.MeshLambertMaterial({ color: 0x8090a0, transparent: true, opacity: 0.25,
      side: THREE.DoubleSide, depthWrite: false });
    const planeLine = new THREE.LineBasicMaterial({ color: 0x506070 });
    for (const p of planes) {
      let geo;
      try { geo = planeGeometry(p.points); } catch (e) { throw new Error(`plane "${p.name}": ${e.message}`); }
      const parent = p.frame === 'ground' || !p.frame ? this.layers.planes : this._sub(this._sourceName(p.frame, `plane "${p.name}"`), 'planes');
      parent.add(new THREE.Mesh(geo.surface, planeMat), new THREE.Line(geo.outline, planeLine));
    }
    // Load cells: a small axes marker at the cell's point, in the axes of the body it is fixed in.
    for (const e of elements.filter((e) => e.kind === 'load_cell')) {
      const P = e.points[0];
      const ax = new THREE.AxesHelper(0.025);
      ax.position.set(P.p[0], P.p[1], P.p[2]);
      (P.body === 'ground' ? this.layers.load_cells : this._sub(this._sourceName(P.body, `load cell "${e.name}"`), 'load_cells')).add(ax);
    }
  }

  _sourceName(name, who) {
    if (!this.sources.has(name)) throw new Error(`${who}: no body or frame named "${name}" in the scene`);
    return name;
  }

  // Resolves an element point {body, p} to {src, p}; src null = ground.
  _point(P, who) {
    if (!P || !Array.isArray(P.p) || P.p.length !== 3) throw new Error(`${who}: point without "p": [x,y,z]`);
    const src = P.body === 'ground' ? null : this.sources.get(this._sourceName(P.body, who));
    return { src, x: P.p[0], y: P.p[1], z: P.p[2] };
  }

  // Line-type elements share one vertex buffer per type; the point list `refs` maps each vertex to
  // its attachment, so setFrame writes world positions straight into the buffer.
  _buildLines() {
    const els = this.data.elements;
    const segsOf = (pts) => { const out = []; for (let i = 0; i + 1 < pts.length; i++) out.push(pts[i], pts[i + 1]); return out; };
    this.lineSets = [];

    const springs = els.filter((e) => e.kind === 'spring');
    const springRefs = [], springColors = [];
    for (const e of springs) {
      if (e.points.length !== 2) throw new Error(`spring "${e.name}": ${e.points.length} points, expected 2`);
      const c = new THREE.Color(ROLE_COLORS[e.role] ?? 0xb0a060);
      for (const P of e.points) { springRefs.push(this._point(P, `spring "${e.name}"`)); springColors.push(c.r, c.g, c.b); }
    }
    this._addLineSet('springs', springRefs, new Float32Array(springColors));

    // Muscles: polylines (origin, via points, insertion); vertex colours follow the force each frame.
    const muscles = els.filter((e) => e.kind === 'muscle');
    const muscleRefs = [];
    this.muscleRanges = []; // [firstVertex, vertexCount, forceArray|null]
    for (const e of muscles) {
      if (e.points.length < 2) throw new Error(`muscle "${e.name}": ${e.points.length} points, expected at least 2`);
      const first = muscleRefs.length;
      for (const P of segsOf(e.points)) muscleRefs.push(this._point(P, `muscle "${e.name}"`));
      this.muscleRanges.push([first, muscleRefs.length - first, this.data.forces.get(e.name) || null]);
    }
    this.muscleSet = this._addLineSet('muscles', muscleRefs, new Float32Array(muscleRefs.length * 3));
    let maxForce = 0;
    for (const [, , f] of this.muscleRanges) if (f) for (let i = 0; i < f.length; i++) if (f[i] > maxForce) maxForce = f[i];
    this.maxMuscleForce = maxForce;

    // Facets: triangles IJK (lower) and LMN (upper), their edges and the edges I-L, J-M, K-N.
    const facets = els.filter((e) => e.kind === 'facet');
    const facetEdgeRefs = [], facetTriRefs = [];
    for (const e of facets) {
      if (e.points.length !== 6) throw new Error(`facet "${e.name}": ${e.points.length} points, expected 6 (I J K L M N)`);
      const r = e.points.map((P) => this._point(P, `facet "${e.name}"`));
      const [I, J, K, L, M, N] = r;
      facetEdgeRefs.push(I, J, J, K, K, I, L, M, M, N, N, L, I, L, J, M, K, N);
      facetTriRefs.push(I, J, K, L, M, N);
    }
    const fc = new THREE.Color(0x9050c0);
    this._addLineSet('facets', facetEdgeRefs, new Float32Array(facetEdgeRefs.length * 3).map((_, i) => [fc.r, fc.g, fc.b][i % 3]));
    if (facetTriRefs.length) {
      const g = new THREE.BufferGeometry();
      const pos = new THREE.BufferAttribute(new Float32Array(facetTriRefs.length * 3), 3);
      pos.setUsage(THREE.DynamicDrawUsage);
      g.setAttribute('position', pos);
      const mesh = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: 0x9050c0, transparent: true,
        opacity: 0.3, side: THREE.DoubleSide, depthWrite: false }));
      mesh.frustumCulled = false;
      this.layers.facets.add(mesh);
      this.lineSets.push({ refs: facetTriRefs, attr: pos });
    }

    // Discs: a thick segment between the two points, drawn as instanced cylinders (WebGL lines are 1 px).
    const discs = els.filter((e) => e.kind === 'disc');
    this.discRefs = [];
    for (const e of discs) {
      if (e.points.length !== 2) throw new Error(`disc "${e.name}": ${e.points.length} points, expected 2`);
      this.discRefs.push(this._point(e.points[0], `disc "${e.name}"`), this._point(e.points[1], `disc "${e.name}"`));
    }
    if (discs.length) {
      const cyl = new THREE.CylinderGeometry(1, 1, 1, 10, 1); // unit cylinder along +y
      this.discMesh = new THREE.InstancedMesh(cyl, new THREE.MeshLambertMaterial({ color: 0x3070c0 }), discs.length);
      this.discMesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      this.discMesh.frustumCulled = false;
      this.layers.discs.add(this.discMesh);
    }
    // Scratch objects reused every frame.
    this._a = new THREE.Vector3(); this._b = new THREE.Vector3(); this._d = new THREE.Vector3();
    this._q = new THREE.Quaternion(); this._s = new THREE.Vector3(); this._m = new THREE.Matrix4();
    this._yAxis = new THREE.Vector3(0, 1, 0); this._color = new THREE.Color();
  }

  _addLineSet(layer, refs, colors) {
    if (!refs.length) return null;
    const g = new THREE.BufferGeometry();
    const pos = new THREE.BufferAttribute(new Float32Array(refs.length * 3), 3);
    pos.setUsage(THREE.DynamicDrawUsage);
    g.setAttribute('position', pos);
    const col = new THREE.BufferAttribute(colors, 3);
    g.setAttribute('color', col);
    const lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true }));
    lines.frustumCulled = false; // the buffer moves every frame; its bounding sphere would go stale
    this.layers[layer].add(lines);
    const set = { refs, attr: pos, colors: col };
    this.lineSets.push(set);
    return set;
  }

  // World position of an attachment at the current frame, written into `out`.
  _world(r, out) {
    out.set(r.x, r.y, r.z);
    if (r.src) out.applyQuaternion(r.src.group.quaternion).add(r.src.group.position);
    return out;
  }

  // The camera frames either the whole run's extent or, when the model travels far compared with
  // its own size (a sled run: ~1 m of travel for a 0.3 m neck), the model itself, following the
  // centroid of its bodies (`follow`, on by default then).
  _fitView() {
    const box = new THREE.Box3();
    const v = new THREE.Vector3();
    for (const s of this.sourceList) {
      if (!s.pose) { box.expandByPoint(v.set(0, 0, 0)); continue; }
      for (let f = 0; f < this.frameCount; f++) box.expandByPoint(v.set(s.pose[7 * f], s.pose[7 * f + 1], s.pose[7 * f + 2]));
    }
    for (const n of this.data.groundNodes) box.expandByPoint(v.fromArray(n.p));
    for (const p of this.data.planes) if (p.frame === 'ground') box.expandByPoint(v.fromArray(p.points[0]));
    if (box.isEmpty()) box.expandByPoint(v.set(0, 0, 0));
    this.runCenter = box.getCenter(new THREE.Vector3());
    this.runRadius = Math.max(box.getSize(new THREE.Vector3()).length() / 2 * 1.1 + 0.05, 0.1); // + body size

    // Centroid of the bodies per frame, and the model's size about it (over every frame).
    const bodies = this.data.bodies.map((b) => this.sources.get(b.name)).filter((s) => s.pose);
    this.centroids = new Float64Array(3 * this.frameCount);
    let reach = 0;
    for (let f = 0; f < this.frameCount; f++) {
      const c = [0, 0, 0];
      for (const s of bodies) for (let k = 0; k < 3; k++) c[k] += s.pose[7 * f + k] / bodies.length;
      this.centroids.set(c, 3 * f);
      for (const s of bodies) reach = Math.max(reach, Math.hypot(s.pose[7 * f] - c[0], s.pose[7 * f + 1] - c[1], s.pose[7 * f + 2] - c[2]));
    }
    this.modelRadius = Math.max(reach + 0.13, 0.1); // + the bodies' own size (a head is ~0.1 m in radius)
    let travel = 0;
    for (let f = 1; f < this.frameCount && bodies.length; f++)
      travel = Math.max(travel, Math.hypot(this.centroids[3 * f] - this.centroids[0], this.centroids[3 * f + 1] - this.centroids[1],
        this.centroids[3 * f + 2] - this.centroids[2]));
    this.follow = bodies.length > 0 && travel > this.modelRadius;
    this._applyFit();
  }

  _applyFit() {
    this.radius = this.follow ? this.modelRadius : this.runRadius;
    this.center = this.follow ? this._centroid(this.frame, new THREE.Vector3()) : this.runCenter.clone();
  }

  _centroid(i, out) { return out.set(this.centroids[3 * i], this.centroids[3 * i + 1], this.centroids[3 * i + 2]); }

  /// Whether the camera moves with the model's centroid (keeping its direction and distance).
  setFollow(on) {
    this.follow = !!on;
    this._applyFit();
    this.setView(this.viewName || 'side');
  }

  setView(name) {
    const D = this.radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)); // sphere fits vertically
    const c = this.center;
    const off = {
      side: [0, D, 0],            // on the right (+y), looking along -y: x forward points right on screen
      front: [D, 0, 0],           // in front (+x), looking back along -x
      top: [-D * 1e-3, 0, -D],    // above (-z); the tiny -x offset keeps x forward pointing up on screen
      free: [0.55 * D, 0.65 * D, -0.5 * D],
    }[name];
    if (!off) throw new Error(`unknown view "${name}"`);
    this.viewName = name;
    if (this.follow) this._centroid(this.frame, c);
    this.camera.position.set(c.x + off[0], c.y + off[1], c.z + off[2]);
    this.controls.target.copy(c);
    this.controls.update();
    this.render();
  }

  setLayerVisible(layer, visible) {
    this.layers[layer].visible = visible;
    for (const s of this.sourceList) for (const [l, g] of s.layerChildren) if (l === layer) g.visible = visible;
    this.render();
  }

  setFrame(i) {
    const n = this.frameCount;
    if (!n) { this.render(); return; }
    i = Math.max(0, Math.min(n - 1, Math.round(i)));
    if (this.follow && this.controls) {
      // Shift camera and target by the centroid's motion: the user's orbit stays as it was.
      const d = this._centroid(i, this._d).sub(this._centroid(this.frame, this._a));
      this.camera.position.add(d);
      this.controls.target.add(d);
      this.center.add(d);
      this.controls.update();
    }
    this.frame = i;
    const k = 7 * i;
    for (const s of this.sourceList) {
      if (!s.pose) continue;
      const p = s.pose;
      s.group.position.set(p[k], p[k + 1], p[k + 2]);
      s.group.quaternion.set(p[k + 4], p[k + 5], p[k + 6], p[k + 3]).normalize(); // data: qw,qx,qy,qz
    }
    const w = this._a;
    for (const set of this.lineSets) {
      const arr = set.attr.array;
      for (let j = 0; j < set.refs.length; j++) {
        this._world(set.refs[j], w);
        arr[3 * j] = w.x; arr[3 * j + 1] = w.y; arr[3 * j + 2] = w.z;
      }
      set.attr.needsUpdate = true;
    }
    if (this.muscleSet) {
      const col = this.muscleSet.colors.array;
      for (const [first, count, f] of this.muscleRanges) {
        if (f) forceColor(f[i], this.maxMuscleForce, this._color); else this._color.setHex(FORCE_COLOR_ZERO);
        for (let j = first; j < first + count; j++) { col[3 * j] = this._color.r; col[3 * j + 1] = this._color.g; col[3 * j + 2] = this._color.b; }
      }
      this.muscleSet.colors.needsUpdate = true;
    }
    if (this.discMesh) {
      for (let j = 0; j < this.discRefs.length / 2; j++) {
        const a = this._world(this.discRefs[2 * j], this._a), b = this._world(this.discRefs[2 * j + 1], this._b);
        const d = this._d.subVectors(b, a);
        const len = d.length();
        if (len > 0) this._q.setFromUnitVectors(this._yAxis, d.multiplyScalar(1 / len)); else this._q.identity();
        this._s.set(0.005, Math.max(len, 1e-4), 0.005);
        this._m.compose(a.add(b).multiplyScalar(0.5), this._q, this._s);
        this.discMesh.setMatrixAt(j, this._m);
      }
      this.discMesh.instanceMatrix.needsUpdate = true;
    }
    this.render();
  }

  bodyPosition(name) {
    const s = this.sources.get(name);
    if (!s) throw new Error(`no body or frame named "${name}"`);
    return s.group.position.toArray();
  }

  _resize() {
    const w = Math.max(this.container.clientWidth, 10), h = Math.max(this.container.clientHeight, 10);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  render() { this.renderer.render(this.scene, this.camera); }

  toPNG() { this.render(); return this.canvas.toDataURL('image/png'); }
}

function pointsOf(ps, mat) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(ps.flat()), 3));
  return new THREE.Points(g, mat);
}

export { FORCE_COLOR_ZERO, FORCE_COLOR_MAX };
