// The console's plots over the last minute: a history of the figures in each state message
// (loop rates, overruns, latency channels) and the scaling that maps it onto a canvas. Pure
// functions and one small class, no DOM (app/web/test/plot_model.test.mjs).

/** Seconds of history each plot keeps. */
export const WINDOW_S = 60;

/** The latency channels, in the order the plots list them, with a label for people. */
export const LATENCY_LABELS = Object.freeze({
  encoder_to_command: 'encoder → command',
  camera_to_hand_command: 'camera → hand command',
  exo_read: 'exo read',
  exo_fk: 'exo FK',
  mapping: 'mapping',
  ik: 'IK',
  command: 'command',
  hand_left: 'hand left',
  hand_right: 'hand right',
});

/** The series one state message adds, by name: each latency channel's peak, the loops. */
export function samplesOf(state) {
  const out = {};
  for (const l of state.latency ?? []) {
    if (Number.isFinite(l.peak_us) && l.peak_us > 0) out[l.name] = l.peak_us;
    else if (Number.isFinite(l.newest_us)) out[l.name] = l.newest_us;
  }
  for (const [name, loop] of Object.entries(state.loops ?? {})) {
    if (Number.isFinite(loop.rate_hz)) out[`${name}_hz`] = loop.rate_hz;
    if (Number.isFinite(loop.overruns)) out[`${name}_overruns`] = loop.overruns;
    if (Number.isFinite(loop.period_error_p99_us)) out[`${name}_p99_us`] = loop.period_error_p99_us;
  }
  return out;
}

/** The last WINDOW_S seconds of every series, keyed by the server's uptime. */
export class History {
  constructor(windowS = WINDOW_S) {
    this.windowS = windowS;
    this.series = new Map();
    this.latest = -Infinity;
  }

  /** Adds one state message's figures at its uptime; a restarted run (uptime back) starts over. */
  push(state) {
    const t = state.uptime_s;
    if (!Number.isFinite(t)) return;
    if (t < this.latest) this.series.clear();
    this.latest = t;
    for (const [name, v] of Object.entries(samplesOf(state))) {
      if (!this.series.has(name)) this.series.set(name, []);
      this.series.get(name).push({ t, v });
    }
    for (const points of this.series.values()) {
      let drop = 0;
      while (drop < points.length && points[drop].t < t - this.windowS) ++drop;
      if (drop) points.splice(0, drop);
    }
  }

  points(name) {
    return this.series.get(name) ?? [];
  }

  names() {
    return [...this.series.keys()];
  }
}

/** The smallest 1, 2 or 5 times a power of ten at or above `v` (an axis' top); 1 for nothing. */
export function niceCeiling(v) {
  if (!Number.isFinite(v) || v <= 0) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 5, 10]) if (m * p >= v * (1 - 1e-12)) return m * p;
  return 10 * p;
}

/**
 * The axis' top for several series: the nice ceiling of their largest value. With `slack`, a
 * value up to that fraction above a nice number keeps it (a 1000 Hz loop measured at 1000.4 Hz
 * stays on a 1000 Hz axis, drawn at the top).
 */
export function axisMax(seriesList, slack = 0) {
  let max = 0;
  for (const points of seriesList) for (const p of points) if (p.v > max) max = p.v;
  return niceCeiling(max / (1 + slack));
}

/** "250 µs", "12.5 ms", "1.20 s" for a value in microseconds. */
export function formatMicros(us) {
  if (!Number.isFinite(us)) return '?';
  if (us < 1000) return `${Number(us.toPrecision(3))} µs`;
  if (us < 1e6) return `${Number((us / 1000).toPrecision(3))} ms`;
  return `${(us / 1e6).toFixed(2)} s`;
}

/**
 * Canvas coordinates of a series: the right edge is `now`, the left edge now - windowS, the
 * bottom 0 and the top `max`; values above the top are drawn at the top.
 */
export function toPixels(points, { now, windowS = WINDOW_S, max, width, height }) {
  return points.map((p) => ({
    x: width * (1 - (now - p.t) / windowS),
    y: height * (1 - Math.min(Math.max(p.v / max, 0), 1)),
  }));
}

/**
 * A logarithmic axis for latencies that span decades (a stage of a microsecond next to a
 * camera path of milliseconds): from the power of ten at or below the smallest positive value
 * to the one at or above the largest, at least one decade.
 */
export function logAxis(seriesList) {
  let lo = Infinity;
  let hi = 0;
  for (const points of seriesList) {
    for (const p of points) {
      if (p.v > 0 && p.v < lo) lo = p.v;
      if (p.v > hi) hi = p.v;
    }
  }
  if (!(hi > 0)) return { lo: 1, hi: 10 };
  const low = Math.floor(Math.log10(lo) + 1e-9);
  const high = Math.max(Math.ceil(Math.log10(hi) - 1e-9), low + 1);
  return { lo: 10 ** low, hi: 10 ** high };
}

/** As toPixels on a logarithmic axis from lo (bottom) to hi (top); zero lands at the bottom. */
export function toLogPixels(points, { now, windowS = WINDOW_S, lo, hi, width, height }) {
  const span = Math.log10(hi / lo);
  return points.map((p) => {
    const f = p.v > 0 ? Math.log10(p.v / lo) / span : 0;
    return { x: width * (1 - (now - p.t) / windowS), y: height * (1 - Math.min(Math.max(f, 0), 1)) };
  });
}
