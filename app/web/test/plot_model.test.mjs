// node --test app/web/test/: the plots' history and scaling against hand-worked figures.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  axisMax, formatMicros, History, logAxis, niceCeiling, samplesOf, toLogPixels, toPixels,
} from '../plot_model.mjs';

const message = (t, e2e, hz) => ({
  uptime_s: t,
  loops: { control: { rate_hz: hz, period_error_p99_us: 40, max_cycle_us: 90, overruns: 2, missed: 0 } },
  latency: [{ name: 'encoder_to_command', newest_us: e2e / 2, peak_us: e2e },
    { name: 'ik', newest_us: 30, peak_us: 0 }],
});

test('a state message gives each channel its peak (the newest when no peak) and the loops', () => {
  assert.deepEqual(samplesOf(message(1, 800, 250)), {
    encoder_to_command: 800, ik: 30, control_hz: 250, control_overruns: 2, control_p99_us: 40,
  });
  assert.deepEqual(samplesOf({}), {});
});

test('the history keeps the last minute and drops what is older', () => {
  const h = new History(60);
  for (let t = 0; t <= 100; t += 10) h.push(message(t, t, 250));
  // 100 - 60 = 40: the samples at 40, 50, ..., 100 remain.
  assert.deepEqual(h.points('encoder_to_command').map((p) => p.t), [40, 50, 60, 70, 80, 90, 100]);
  assert.equal(h.points('control_hz').length, 7);
  assert.deepEqual(h.points('nothing'), []);
});

test('a restarted run (uptime going back) starts the history over', () => {
  const h = new History(60);
  h.push(message(50, 1, 250));
  h.push(message(2, 1, 250));
  assert.deepEqual(h.points('ik').map((p) => p.t), [2]);
  h.push({ status_line: 'no uptime' });
  assert.equal(h.points('ik').length, 1);
});

test('axes end on 1, 2 or 5 times a power of ten', () => {
  assert.equal(niceCeiling(0.7), 1);
  assert.equal(niceCeiling(1), 1);
  assert.equal(niceCeiling(1.01), 2);
  assert.equal(niceCeiling(3), 5);
  assert.equal(niceCeiling(730), 1000);
  assert.equal(niceCeiling(1800), 2000);
  assert.equal(niceCeiling(0.03), 0.05);
  assert.equal(niceCeiling(0), 1);
  assert.equal(niceCeiling(Number.NaN), 1);
  assert.equal(axisMax([[{ t: 0, v: 120 }], [{ t: 1, v: 410 }]]), 500);
  assert.equal(axisMax([]), 1);
  assert.equal(axisMax([[{ t: 0, v: 1000.4 }]]), 2000);
  assert.equal(axisMax([[{ t: 0, v: 1000.4 }]], 0.02), 1000);
  assert.equal(axisMax([[{ t: 0, v: 1030 }]], 0.02), 2000);
});

test('microseconds are shown in the unit that fits', () => {
  assert.equal(formatMicros(250), '250 µs');
  assert.equal(formatMicros(12500), '12.5 ms');
  assert.equal(formatMicros(1.2e6), '1.20 s');
  assert.equal(formatMicros(Number.NaN), '?');
});

test('points map onto the canvas: now at the right edge, zero at the bottom, clipped at the top', () => {
  const px = toPixels([{ t: 40, v: 0 }, { t: 70, v: 50 }, { t: 100, v: 300 }],
    { now: 100, windowS: 60, max: 100, width: 600, height: 200 });
  assert.deepEqual(px, [{ x: 0, y: 200 }, { x: 300, y: 100 }, { x: 600, y: 0 }]);
});

test('latencies spanning decades get a logarithmic axis on whole decades', () => {
  assert.deepEqual(logAxis([[{ t: 0, v: 0.65 }, { t: 1, v: 26 }], [{ t: 0, v: 2730 }]]), { lo: 0.1, hi: 10000 });
  assert.deepEqual(logAxis([[{ t: 0, v: 100 }]]), { lo: 100, hi: 1000 });
  assert.deepEqual(logAxis([]), { lo: 1, hi: 10 });
  // 1 µs .. 1000 µs over 300 px: 10 µs one third up, 100 µs two thirds, 0 at the bottom.
  const px = toLogPixels([{ t: 100, v: 10 }, { t: 100, v: 100 }, { t: 100, v: 0 }, { t: 100, v: 1e6 }],
    { now: 100, lo: 1, hi: 1000, width: 60, height: 300 });
  assert.deepEqual(px.map((p) => Math.round(p.y)), [200, 100, 300, 0]);
});
