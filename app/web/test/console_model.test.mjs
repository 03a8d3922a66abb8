// node --test app/web/test/: the page's model against hand-written state messages.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { CONTROLS, controlRequest, formatSeconds, socketUrl, view } from '../console_model.mjs';

const state = {
  platform: 'xarm7_ability',
  uptime_s: 75.2,
  status_line: '  1.0 s | control 250.0 Hz',
  mode: 'mirror',
  tracking: true,
  estopped: false,
  recording: {
    state: 'recording', episode: '/data/eps/episode_3.hdf5', outcome: 'success', recorded: 3,
    pending: 0, frames_written: 1200, frames_dropped: 2, task: 'stack cups', message: '', seconds: 12.5,
  },
  robots: [{ arm: 'left', commands_sent: 4100, stopped: false, estop_latched: false },
    { arm: 'right', commands_sent: 4099, stopped: true, estop_latched: true }],
  faults: [{ name: 'hand_lost', active: true, count: 3, where: '', message: 'no hand in view' },
    { name: 'exo_stale', active: false, message: 'exoskeleton data is stale' }],
};

test('view shows every field of a state message', () => {
  const v = view(state);
  assert.equal(v.recDuration, '12.5 s');
  assert.equal(view({ recording: { state: 'idle', seconds: 0 } }).recDuration, '-');
  assert.equal(v.platform, 'xarm7_ability');
  assert.equal(v.tracking, 'tracking');
  assert.equal(v.mode, 'mirror');
  assert.equal(v.uptime, '1 min 15 s');
  assert.equal(v.estop, 'armed');
  assert.equal(v.recState, 'recording');
  assert.equal(v.recEpisode, 'episode_3.hdf5');
  assert.equal(v.recRecorded, '3');
  assert.equal(v.recFrames, '1200 written, 2 dropped');
  assert.equal(v.recTask, 'stack cups');
  assert.deepEqual(v.robots, [{ arm: 'left', sent: '4100', state: 'running' },
    { arm: 'right', sent: '4099', state: 'e-stop' }]);
  assert.deepEqual(v.faults.map((f) => `${f.name}:${f.now}`), ['hand_lost:active', 'exo_stale:seen']);
  assert.equal(v.faults[0].count, '3');
  assert.equal(v.faults[0].where, '(the run as a whole)');
});

test('view of an empty message does not throw and says what is unknown', () => {
  const v = view({});
  assert.equal(v.recState, 'off');
  assert.equal(v.recEpisode, 'none');
  assert.deepEqual(v.faults, []);
});

test('seconds are formatted for people', () => {
  assert.equal(formatSeconds(3.04), '3.0 s');
  assert.equal(formatSeconds(725), '12 min 05 s');
  assert.equal(formatSeconds(Number.NaN), '?');
});

test('a control is a POST with the console header, and the token when there is one', () => {
  const r = controlRequest('estop', '', 'abc123');
  assert.equal(r.url, 'api/control/estop');
  assert.equal(r.options.method, 'POST');
  assert.equal(r.options.headers['X-Ace-Console'], '1');
  assert.equal(r.options.headers['X-Ace-Token'], 'abc123');
  assert.equal(controlRequest('set_task', 'pour', '').options.body, 'pour');
  assert.equal(controlRequest('stop_episode').options.headers['X-Ace-Token'], undefined);
  assert.throws(() => controlRequest('format_disk', ''), /unknown control/);
});

test('every key of ace run is a control', () => {
  for (const c of ['estop', 'start_tracking', 'start_episode', 'stop_episode', 'discard_episode',
    'mark_success', 'mark_failure', 'mode_normal', 'mode_mirror', 'mode_bimanual', 'set_task']) {
    assert.ok(CONTROLS.includes(c), c);
  }
});

test('the socket is next to the page, token encoded', () => {
  assert.equal(socketUrl({ protocol: 'http:', host: '127.0.0.1:8080' }, ''), 'ws://127.0.0.1:8080/ws');
  assert.equal(socketUrl({ protocol: 'https:', host: 'rig:1' }, 'a b'), 'wss://rig:1/ws?token=a%20b');
});
