// What the console shows, computed from one state message of the server (GET /api/state, or a
// /ws message): pure functions, no DOM, so that node's test runner checks them
// (app/web/test/console_model.test.mjs).

/** Text for each field the page shows, from the server's state object. */
export function view(state) {
  const rec = state.recording ?? {};
  const episode = rec.episode ? rec.episode.split('/').pop() : 'none';
  return {
    platform: state.platform ?? '?',
    tracking: state.tracking ? 'tracking' : 'waiting for start',
    mode: state.mode ?? '?',
    uptime: formatSeconds(state.uptime_s ?? 0),
    estop: state.estopped ? 'STOPPED' : 'armed',
    estopped: Boolean(state.estopped),
    recState: rec.state ?? 'off',
    recEpisode: episode,
    recOutcome: rec.outcome ?? 'unknown',
    recDuration: rec.state === 'recording' ? formatSeconds(rec.seconds ?? 0) : '-',
    recRecorded: String(rec.recorded ?? 0),
    recFrames: `${rec.frames_written ?? 0} written, ${rec.frames_dropped ?? 0} dropped`,
    recTask: rec.task || '(as started)',
    statusLine: state.status_line ?? '',
    robots: (state.robots ?? []).map((r) => ({
      arm: r.arm,
      sent: String(r.commands_sent),
      state: r.estop_latched ? 'e-stop' : r.stopped ? 'stopped' : 'running',
    })),
    faults: (state.faults ?? []).map((f) => ({
      name: f.name,
      now: f.active ? 'active' : 'seen',
      count: String(f.count ?? 0),
      where: f.where || '(the run as a whole)',
      message: f.message,
    })),
  };
}

/** "83.4 s", "12 min 05 s". */
export function formatSeconds(s) {
  if (!Number.isFinite(s) || s < 0) return '?';
  if (s < 60) return `${s.toFixed(1)} s`;
  const m = Math.floor(s / 60);
  const rest = Math.floor(s - 60 * m);
  return `${m} min ${String(rest).padStart(2, '0')} s`;
}

/** The controls the page may send: the keys of `ace run`. */
export const CONTROLS = Object.freeze([
  'estop', 'start_tracking', 'start_episode', 'stop_episode', 'discard_episode',
  'mark_success', 'mark_failure', 'mode_normal', 'mode_mirror', 'mode_bimanual', 'set_task',
]);

/** The request for a control: URL and fetch options; the token travels as a header. */
export function controlRequest(action, argument, token) {
  if (!CONTROLS.includes(action)) throw new Error(`unknown control ${action}`);
  const headers = { 'X-Ace-Console': '1', 'Content-Type': 'text/plain' };
  if (token) headers['X-Ace-Token'] = token;
  return { url: `api/control/${action}`, options: { method: 'POST', headers, body: argument ?? '' } };
}

/** The WebSocket address next to the page, with the token when there is one. */
export function socketUrl(location, token) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  const query = token ? `?token=${encodeURIComponent(token)}` : '';
  return `${scheme}//${location.host}/ws${query}`;
}
