// Playback clock: maps wall-clock time to simulation time at the chosen speed and picks the frame
// whose time is the latest not after it. Listeners (3D view, plot cursors, readout) get frame changes.
export const SPEEDS = [0.01, 0.05, 0.1, 0.25, 0.5, 1, 2];

export class Player {
  constructor(time) {
    this.time = time; // Float64Array of frame times, s
    this.frame = 0;
    this.playing = false;
    this.speed = 0.1; // impacts last ~0.1-0.3 s: a tenth of real time is watchable
    this.listeners = [];
    this._tick = this._tick.bind(this);
  }

  get frameCount() { return this.time.length; }
  currentTime() { return this.frameCount ? this.time[this.frame] : 0; }
  onFrame(fn) { this.listeners.push(fn); }

  setFrame(i) {
    if (!this.frameCount) return;
    i = Math.max(0, Math.min(this.frameCount - 1, Math.round(i)));
    this.frame = i;
    for (const fn of this.listeners) fn(i, this.time[i]);
  }

  // Frame with the largest time <= t (binary search; times increase).
  frameAt(t) {
    const T = this.time;
    let lo = 0, hi = T.length - 1;
    if (hi < 0) return 0;
    if (t <= T[0]) return 0;
    if (t >= T[hi]) return hi;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (T[m] <= t) lo = m; else hi = m; }
    return lo;
  }

  play() {
    if (this.playing || this.frameCount < 2) return;
    if (this.frame >= this.frameCount - 1) this.setFrame(0); // play from the start after the end
    this.playing = true;
    this._simT = this.time[this.frame];
    this._wall = null;
    requestAnimationFrame(this._tick);
    this._notifyState();
  }

  pause() { this.playing = false; this._notifyState(); }
  step(d) { this.pause(); this.setFrame(this.frame + d); }

  onState(fn) { this._stateFn = fn; }
  _notifyState() { if (this._stateFn) this._stateFn(this.playing); }

  _tick(now) {
    if (!this.playing) return;
    if (this._wall !== null) this._simT += ((now - this._wall) / 1000) * this.speed;
    this._wall = now;
    const last = this.frameCount - 1;
    if (this._simT >= this.time[last]) { this.setFrame(last); this.pause(); return; }
    const f = this.frameAt(this._simT);
    if (f !== this.frame) this.setFrame(f);
    requestAnimationFrame(this._tick);
  }
}
