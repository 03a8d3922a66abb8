// The console page: renders each state message from /ws and sends the buttons' controls.
import { controlRequest, socketUrl, view } from './console_model.mjs';
import { Cameras } from './cameras.js';
import { Plots } from './plots.js';
import { sceneArms } from './scene_model.mjs';
import { createSceneView } from './scene_view.js';

const token = new URLSearchParams(window.location.search).get('token') ?? '';
const $ = (id) => document.getElementById(id);
const plots = new Plots($('latency-plot'), $('latency-legend'), $('loop-plot'), $('loop-legend'));
const cameras = new Cameras($('cameras'));
let sceneView = null;
createSceneView($('scene-view'), $('scene-note')).then((v) => { sceneView = v; });

function rows(tbody, items, cells) {
  tbody.replaceChildren(
    ...items.map((item) => {
      const tr = document.createElement('tr');
      if (item.now === 'active') tr.className = 'active';
      for (const c of cells) {
        const td = document.createElement('td');
        td.textContent = item[c];
        tr.append(td);
      }
      return tr;
    }),
  );
}

function render(state) {
  const v = view(state);
  $('platform').textContent = v.platform;
  $('tracking').textContent = v.tracking;
  $('mode').textContent = v.mode;
  $('uptime').textContent = v.uptime;
  $('estop-state').textContent = v.estop;
  $('estop-state').className = v.estopped ? 'badge bad' : 'badge';
  $('rec-state').textContent = v.recState;
  $('rec-episode').textContent = v.recEpisode;
  $('rec-outcome').textContent = v.recOutcome;
  $('rec-duration').textContent = v.recDuration;
  $('rec-recorded').textContent = v.recRecorded;
  $('rec-frames').textContent = v.recFrames;
  $('rec-task').textContent = v.recTask;
  $('status-line').textContent = v.statusLine;
  rows($('robots').tBodies[0], v.robots, ['arm', 'sent', 'state']);
  rows($('faults').tBodies[0], v.faults, ['name', 'now', 'count', 'where', 'message']);
  plots.update(state);
  cameras.update(state);
  const arms = sceneArms(state.scene);
  rows($('scene-joints').tBodies[0], arms.map((a) => ({ arm: a.arm, joints: a.jointText || 'not measured yet' })),
    ['arm', 'joints']);
  if (sceneView) {
    sceneView.update(state);
    document.body.dataset.sceneFrames = String(Number(document.body.dataset.sceneFrames ?? 0) + 1);
  }
  document.body.dataset.updates = String(Number(document.body.dataset.updates ?? 0) + 1);
}

async function send(action, argument) {
  const { url, options } = controlRequest(action, argument, token);
  const t0 = performance.now();
  const res = await fetch(url, options);
  const reply = await res.json();
  // Click to the backend's answer: the e-stop is latched before the server replies.
  document.body.dataset.lastControlMs = (performance.now() - t0).toFixed(1);
  $('last-reply').textContent = `${action}: ${reply.message}`;
  return reply;
}

function connect() {
  const ws = new WebSocket(socketUrl(window.location, token));
  ws.onopen = () => {
    $('link').textContent = 'live';
    $('link').className = 'badge';
  };
  ws.onmessage = (e) => render(JSON.parse(e.data));
  ws.onclose = () => {
    $('link').textContent = 'reconnecting';
    $('link').className = 'badge bad';
    setTimeout(connect, 1000);
  };
}

for (const b of document.querySelectorAll('button[data-action]')) {
  b.addEventListener('click', () => send(b.dataset.action, ''));
}
$('task-form').addEventListener('submit', (e) => {
  e.preventDefault();
  send('set_task', $('task').value);
});
connect();
