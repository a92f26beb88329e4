// Decoding of the report's data JSON (format "hsm-report/1", see report/README.md).
// Typed arrays arrive as {dtype, b64}; they are decoded ONCE here into Float32Array/Float64Array so the
// rest of the app indexes plain typed arrays and never touches base64 again.

export const FORMAT = 'hsm-report/1';

const IS_LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

function base64ToBytes(b64) {
  // Native decoder where the browser has it (several times faster on large runs), atob otherwise.
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(b64);
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

// Decodes one {dtype, b64} object. `where` names the field for the error message.
export function decodeArray(obj, where) {
  if (!obj || typeof obj !== 'object' || typeof obj.b64 !== 'string')
    throw new Error(`${where}: expected {"dtype": "f32"|"f64", "b64": "..."}`);
  const size = obj.dtype === 'f64' ? 8 : obj.dtype === 'f32' ? 4 : 0;
  if (!size) throw new Error(`${where}: unknown dtype "${obj.dtype}" (expected "f32" or "f64")`);
  const bytes = base64ToBytes(obj.b64);
  if (bytes.length % size) throw new Error(`${where}: ${bytes.length} bytes is not a whole number of ${obj.dtype} values`);
  const n = bytes.length / size;
  // A fresh Uint8Array's buffer starts at offset 0, so it is aligned for either view.
  if (IS_LITTLE_ENDIAN) return size === 8 ? new Float64Array(bytes.buffer) : new Float32Array(bytes.buffer);
  // Big-endian host (rare): read through a DataView, which takes the byte order explicitly.
  const view = new DataView(bytes.buffer);
  const out = size === 8 ? new Float64Array(n) : new Float32Array(n);
  for (let i = 0; i < n; i++) out[i] = size === 8 ? view.getFloat64(8 * i, true) : view.getFloat32(4 * i, true);
  return out;
}

// Reads the page's embedded JSON and returns the decoded report model.
export function readEmbeddedData(doc = document) {
  const el = doc.getElementById('hsm-data');
  if (!el) throw new Error('the page has no <script id="hsm-data"> block');
  const text = el.textContent.trim();
  // (A pattern, not the placeholder itself: the template must contain the placeholder exactly once.)
  if (/^__HSM_REPORT_DATA_[A-Z]+__$/.test(text))
    throw new Error('this is the report template: no run data were filled in (hsm report writes them)');
  return decodeReport(JSON.parse(text));
}

export function decodeReport(raw) {
  if (raw.format !== FORMAT) throw new Error(`data format is "${raw.format}", this page reads "${FORMAT}"`);
  const scene = raw.scene || {};
  const time = scene.time ? decodeArray(scene.time, 'scene.time') : new Float64Array(0);
  const nFrames = time.length;

  const poses = new Map();
  for (const [name, arr] of Object.entries(scene.poses || {})) {
    const a = decodeArray(arr, `scene.poses["${name}"]`);
    if (a.length !== 7 * nFrames)
      throw new Error(`scene.poses["${name}"]: ${a.length} values, expected 7 per frame x ${nFrames} frames`);
    poses.set(name, a);
  }
  const forces = new Map();
  for (const [name, arr] of Object.entries(scene.forces || {})) {
    const a = decodeArray(arr, `scene.forces["${name}"]`);
    if (a.length !== nFrames)
      throw new Error(`scene.forces["${name}"]: ${a.length} values, expected one per frame (${nFrames})`);
    forces.set(name, a);
  }

  const channels = raw.channels || [];
  const s = raw.series || {};
  const seriesTime = s.time ? decodeArray(s.time, 'series.time') : new Float64Array(0);
  const rawValues = s.values || [];
  if (rawValues.length !== channels.length)
    throw new Error(`series.values has ${rawValues.length} arrays, channels lists ${channels.length}`);
  // A channel's values are decoded when first plotted, then kept: a run has thousands of channels and
  // a reader plots a few, so start-up does not pay for the rest.
  const decoded = new Array(rawValues.length);
  const value = (i) => {
    if (decoded[i]) return decoded[i];
    const where = `series.values[${i}] (${channels[i] ? channels[i].name : '?'})`;
    const a = decodeArray(rawValues[i], where);
    if (a.length !== seriesTime.length) throw new Error(`${where}: ${a.length} values, series.time has ${seriesTime.length}`);
    rawValues[i] = null; // the base64 text is no longer needed
    return (decoded[i] = a);
  };

  const corridors = (raw.corridors || []).map((c, i) => {
    const where = `corridors[${i}] (${c.channel})`;
    const out = {
      channel: c.channel, label: c.label || 'corridor', source: c.source || '',
      time: decodeArray(c.time, where + '.time'),
      mean: c.mean ? decodeArray(c.mean, where + '.mean') : null,
      lower: c.lower ? decodeArray(c.lower, where + '.lower') : null,
      upper: c.upper ? decodeArray(c.upper, where + '.upper') : null,
    };
    for (const k of ['mean', 'lower', 'upper'])
      if (out[k] && out[k].length !== out.time.length)
        throw new Error(`${where}.${k}: ${out[k].length} values, its time has ${out.time.length}`);
    return out;
  });

  return {
    title: raw.title || 'hsm run', generated: raw.generated || '', version: raw.hsm_version || '',
    status: raw.status || { completed: true, end_time: NaN, failure: '' },
    scene: {
      bodies: scene.bodies || [], frames: scene.frames || [], groundNodes: scene.ground_nodes || [],
      elements: scene.elements || [], planes: scene.planes || [], time, poses, forces,
    },
    channels, channelIndex: new Map(channels.map((c, i) => [c.name, i])),
    series: { time: seriesTime, value, rows: s.rows ?? seriesTime.length, decimated: !!s.decimated },
    corridors, criteria: raw.criteria || null, texts: raw.texts || [],
  };
}
