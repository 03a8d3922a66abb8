// The console in a real browser: Debian's chromium, headless, driven by puppeteer-core, loads
// the page of `ace run --web` on the simulated rig, checks that what it shows matches the run's
// own state, starts and stops an episode from the page and finds it on disk, clicks the e-stop
// and sees the robot stop (click -> backend latency), and saves screenshots to build/.
//
//   node test/browser/console_browser.mjs [ACE_BINARY] [SCREENSHOT_DIR]
//
// Prints "browser test: ok ..." and exits 0, or says what failed and exits 1; exit 77 when
// chromium or puppeteer-core is missing (scripts/setup installs both).
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const ace = process.argv[2] ?? 'build/bin/ace';
const shots = process.argv[3] ?? 'build';
const CHROMIUM = '/usr/bin/chromium';

// How long the page may take to show what the run already reports. The page is fast on an idle
// machine (tens of milliseconds); the bound is for a busy one, where Chromium draws WebGL on the
// CPU beside the run and CI compiles the next variant: a 10 s bound failed there once.
const kPageWaitMs = 30000;

function fail(message) {
  console.error(`browser test: ${message}`);
  process.exitCode = 1;
  throw new Error(message);
}

// A step that never settles (a page too busy to answer the driver) must fail the test, not end
// it quietly when nothing is left to wait for.
let finished = false;
let step = 'start';
// What the main run printed, for a failure's message: a hang shows whether the run still ran.
let runOutput = '';
function runTail() {
  const lines = runOutput.trim().split('\n').slice(-12);
  return lines.length && lines[0] ? `\n  the run's last output:\n    ${lines.join('\n    ')}` : '';
}
const watchdog = setTimeout(() => {
  console.error(`browser test: not done after 300 s, hung at: ${step}${runTail()}`);
  process.exit(1);
}, 300000);

// Bounds one call to the page or the server, so that a call that never returns fails the step
// with its own name instead of running into the watchdog (a CI run once hung at "the first
// checks of the page" with nothing to say which call).
async function bounded(what, promise, ms = kPageWaitMs) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what}: no answer in ${ms / 1000} s`)), ms);
  });
  try {
    return await Promise.race([promise, timeout]);
  } finally {
    clearTimeout(timer);
  }
}
process.on('exit', (code) => {
  if (!finished && code === 0) {
    console.error('browser test: ended before it finished (a step never completed)');
    process.exitCode = 1;
  }
});

// Ends a run and waits for it, unless it already ended (its exit event then came and went).
async function stopRun(run) {
  if (run.exitCode !== null || run.signalCode !== null) return;
  const exited = new Promise((r) => run.once('exit', r));
  run.kill('SIGTERM');
  await exited;
}

// `ace run ... --web 127.0.0.1:0`: the child and the console's address once it printed it;
// everything it prints also goes to `onOutput`. Without an address in 15 s the child is stopped.
async function startRun(args, onOutput = () => {}) {
  const run = spawn(ace, ['run', '--web', '127.0.0.1:0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const take = (d) => { output += d; onOutput(d); };
  run.stdout.on('data', take);
  run.stderr.on('data', take);
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      run.kill('SIGTERM');
      reject(new Error(`no console URL:\n${output}`));
    }, 15000);
    run.stdout.on('data', () => {
      const m = output.match(/console on (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
  });
  return { run, url };
}

// A run on the reference hand video: the right camera's frame drawn with its 21 landmarks.
async function cameraCheck(browser) {
  const video = 'test/data/reference/media/human_hand_video.mp4';
  if (!existsSync(video) || !existsSync('build/models/hand_landmark_full.tflite')) {
    return 'camera view not checked (no reference video or hand models)';
  }
  // Generous bounds: on a loaded machine the first tracked frames and Chromium's first draws
  // can take many seconds; the run is stopped as soon as the check is done.
  const { run, url } = await startRun(['--video', video, '--no-keys', '--quiet', '--no-gesture', '--duration', '90']);
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1100, height: 820 });
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => {
      const c = document.querySelector('#camera-right canvas');
      return c && c.dataset.landmarks === '21' && Number(c.dataset.frame) >= 2;
    }, { timeout: 60000 }).catch(() => fail('the right camera never showed a frame with 21 landmarks in 60 s'));
    const { lit, red, blue } = await bounded(`the page's #camera-right canvas`, page.$eval('#camera-right canvas', (c) => {
      const ctx = c.getContext('2d');
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 60) ++n;
      const [x, y] = c.dataset.palm.split(',').map(Number);
      const palm = ctx.getImageData(x - 2, y - 2, 5, 5).data;
      let r = 0, b = 0;
      for (let i = 0; i < palm.length; i += 4) { r += palm[i]; b += palm[i + 2]; }
      return { lit: n / (c.width * c.height), red: r, blue: b };
    }));
    if (lit < 0.2) fail(`the camera canvas is mostly dark (${(100 * lit).toFixed(0)}% lit)`);
    // Skin at the palm the landmarks locate: more red than blue, which a JPEG with its channels
    // swapped would turn round.
    if (!(red > 1.15 * blue)) fail(`the camera's colours look swapped at the palm (red ${red}, blue ${blue})`);
    const caption = await bounded(`the page's #camera-right figcaption`, page.$eval('#camera-right figcaption', (e) => e.textContent));
    if (caption !== 'right: video, hand found') fail(`camera caption: ${caption}`);
    const panel = await page.$('#cameras-panel');
    await panel.screenshot({ path: join(shots, 'console-camera.png') });
    await page.close();
    return 'camera view with 21 landmarks';
  } finally {
    await stopRun(run);
  }
}

async function main() {
  let puppeteer;
  try {
    puppeteer = (await import('puppeteer-core')).default;
  } catch {
    console.log('browser test: SKIPPED, puppeteer-core is not installed (scripts/setup)');
    process.exit(77);
  }
  if (!existsSync(CHROMIUM)) {
    console.log('browser test: SKIPPED, no /usr/bin/chromium (scripts/setup)');
    process.exit(77);
  }
  const dir = mkdtempSync(join(tmpdir(), 'ace-console-'));
  let run;
  let browser;
  try {
    let url;
    ({ run, url } = await startRun(['--record', join(dir, 'eps'), '--record-wait', '--no-keys',
      '--quiet', '--no-gesture', '--duration', '180'], (d) => { runOutput += d; }));
    browser = await puppeteer.launch({
      executablePath: CHROMIUM,
      userDataDir: join(dir, 'profile'),
      // WebGL for the 3D view from SwiftShader, the CPU renderer (no GPU here).
      args: ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
        '--disable-quic', '--no-first-run', '--disable-background-networking',
        '--disable-component-update', '--disable-sync'],
    });
    const page = await browser.newPage();
    await page.setViewport({ width: 1100, height: 820 });
    const external = [];
    page.on('request', (r) => { if (!r.url().startsWith(url.replace(/\/$/, ''))) external.push(r.url()); });
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(url, { waitUntil: 'load' });
    // The first WebGL frames compile their shaders on the CPU (SwiftShader): seconds on a busy machine.
    await page.waitForFunction(() => Number(document.body.dataset.updates ?? 0) >= 3, { timeout: kPageWaitMs });
    const text = (id) => bounded(`the page's #${id}`, page.$eval(`#${id}`, (e) => e.textContent));
    const api = () => bounded('GET /api/state', fetch(`${url}api/state`).then((r) => r.json()));

    step = 'the first checks of the page';
    // What the page shows is what the run reports.
    let state = await api();
    if ((await text('platform')) !== state.platform) fail('platform differs');
    if ((await text('mode')) !== state.mode) fail('mode differs');
    if ((await text('rec-state')) !== state.recording.state) fail('recording state differs');
    const shownArms = await bounded(`the page's #robots tbody tr td:first-child`, page.$$eval('#robots tbody tr td:first-child', (t) => t.map((e) => e.textContent)));
    if (shownArms.join() !== state.robots.map((r) => r.arm).join()) fail(`arms differ: ${shownArms}`);
    const shownSent = Number(await bounded(`the page's #robots tbody tr td:nth-child(2)`, page.$eval('#robots tbody tr td:nth-child(2)', (e) => e.textContent)));
    state = await api();
    if (!(shownSent > 0 && shownSent <= state.robots[0].commands_sent)) fail('commands sent differ');
    const shownFaults = await bounded(`the page's #faults tbody tr td:first-child`, page.$$eval('#faults tbody tr td:first-child', (t) => t.map((e) => e.textContent)));
    for (const f of shownFaults) if (!state.faults.some((g) => g.name === f)) fail(`fault ${f} not in the run`);
    step = 'the plots';
    // The plots: a line per latency channel the run reports and the control loop's rate, drawn.
    await page.waitForFunction(() => Number(document.getElementById('latency-plot').dataset.series) >= 2 &&
      Number(document.getElementById('loop-plot').dataset.series) >= 1, { timeout: kPageWaitMs });
    const legendText = await text('latency-legend');
    if (!legendText.includes('encoder → command')) fail(`no encoder → command plot: ${legendText}`);
    state = await api();
    const channels = state.latency.map((l) => l.name);
    for (const c of ['encoder_to_command', 'exo_read', 'ik']) if (!channels.includes(c)) fail(`no ${c} in the state`);
    const plotted = await bounded(`the page's #latency-plot`, page.$eval('#latency-plot', (e) => Number(e.dataset.series)));
    if (plotted !== channels.length) fail(`${plotted} latency lines for ${channels.length} channels`);
    for (const id of ['latency-plot', 'loop-plot']) {
      const lit = await bounded(`the page's #${id}`, page.$eval(`#${id}`, (c) => {
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0) ++n;
        return n;
      }));
      if (lit < 500) fail(`the ${id} canvas is blank (${lit} pixels drawn)`);
    }
    // The rate shown is of a message between the two polls; a loaded machine moves it by tens
    // of per cent from one 100 ms period to the next, so a few tries may be needed to catch two
    // neighbouring periods alike.
    let rateShown = '';
    let rates = [];
    for (let attempt = 0; attempt < 10; ++attempt) {
      const before = (await api()).loops.control.rate_hz;
      rateShown = await text('loop-legend');
      const after = (await api()).loops.control.rate_hz;
      const hz = Number(rateShown.match(/control ([0-9.]+) Hz/)?.[1]);
      rates = [before, after];
      if (hz >= 0.8 * Math.min(before, after) && hz <= 1.2 * Math.max(before, after)) break;
      rates = null;
      await new Promise((r) => setTimeout(r, 150));
    }
    if (!rates) fail(`control rate shown ${rateShown}, never within 20% of the run's in ten tries`);
    step = 'the 3D view';
    // The 3D view: drawn by WebGL (pixels other than the background, some in the left arm's
    // colour), one entry per robot arm the run reports.
    await page.waitForFunction(() => Number(document.body.dataset.sceneFrames ?? 0) >= 3, { timeout: kPageWaitMs })
      .catch(() => text('scene-note').then((n) => fail(`no 3D view: ${n}`)));
    const drawn = await bounded(`the page's #scene-view canvas`, page.$eval('#scene-view canvas', (c) => {
      const copy = document.createElement('canvas');
      copy.width = c.width;
      copy.height = c.height;
      const ctx = copy.getContext('2d');
      ctx.drawImage(c, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      let lit = 0, leftArm = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - 0x15) + Math.abs(d[i + 1] - 0x17) + Math.abs(d[i + 2] - 0x1a) > 30) ++lit;
        if (d[i + 2] > 200 && d[i + 1] > 150 && d[i] < 140) ++leftArm;
      }
      return { lit, leftArm, size: c.width * c.height };
    }));
    if (drawn.lit < 2000 || drawn.leftArm < 50) fail(`the 3D view looks blank: ${JSON.stringify(drawn)}`);
    state = await api();
    const sceneArms = await bounded(`the page's #scene-joints tbody tr td:first-child`, page.$$eval('#scene-joints tbody tr td:first-child', (t) => t.map((e) => e.textContent)));
    if (sceneArms.join() !== state.scene.arms.map((a) => a.arm).join()) fail(`3D arms differ: ${sceneArms}`);
    for (const a of state.scene.arms) {
      if (!a.measured || a.points.length !== a.joints.length + 2) fail(`arm ${a.arm}: ${a.points.length} points for ${a.joints.length} joints`);
      if (!(a.sphere.radius > 0)) fail(`arm ${a.arm} has no safety sphere`);
    }
    // The simulated rig's hands are scripted: each camera says so.
    const captions = await bounded(`the page's #cameras figcaption`, page.$$eval('#cameras figcaption', (t) => t.map((e) => e.textContent)));
    if (captions.length !== state.cameras.length || !captions.every((c) => c.endsWith('no camera (scripted hand)'))) {
      fail(`camera captions: ${captions.join(' | ')}`);
    }
    await page.screenshot({ path: join(shots, 'console-running.png'), fullPage: true });

    step = 'the episode from the buttons';
    // An episode from the page's buttons, on disk afterwards.
    await page.type('#task', 'stack cups');
    await page.click('#task-form button');
    await page.click('button[data-action="start_episode"]');
    await page.waitForFunction(() => document.getElementById('rec-state').textContent === 'recording', { timeout: kPageWaitMs });
    await new Promise((r) => setTimeout(r, 700));
    await page.click('button[data-action="mark_success"]');
    await page.click('button[data-action="stop_episode"]');
    await page.waitForFunction(() => document.getElementById('rec-recorded').textContent === '1', { timeout: kPageWaitMs });
    const episode = await text('rec-episode');
    if (!existsSync(join(dir, 'eps', episode))) fail(`${episode} is not on disk`);
    if ((await text('rec-outcome')) !== 'success') fail('outcome not shown');

    step = 'the e-stop';
    // The e-stop: click -> both robot arms latched, as the run reports it.
    const t0 = Date.now();
    await page.click('#estop');
    let stoppedMs = -1;
    while (Date.now() - t0 < 5000) {
      const s = await api();
      if (s.robots.every((r) => r.stopped && r.estop_latched)) { stoppedMs = Date.now() - t0; break; }
    }
    if (stoppedMs < 0) fail('the robot did not stop after the e-stop click');
    await page.waitForFunction(() => document.body.dataset.lastControlMs !== undefined, { timeout: kPageWaitMs });
    const clickMs = await page.evaluate(() => document.body.dataset.lastControlMs);
    await page.waitForFunction(() => document.getElementById('estop-state').textContent === 'STOPPED', { timeout: kPageWaitMs });
    const sent = (await api()).robots[0].commands_sent;
    await new Promise((r) => setTimeout(r, 300));
    if ((await api()).robots[0].commands_sent !== sent) fail('commands still sent after the e-stop');
    // Stopped, the arms hold still: the page's joints are the run's own.
    await new Promise((r) => setTimeout(r, 400));
    const runJoints = (await api()).scene.arms.map((a) => a.joints.map((q) => q * 180 / Math.PI));
    const pageJoints = (await bounded(`the page's #scene-joints tbody tr td:nth-child(2)`, page.$$eval('#scene-joints tbody tr td:nth-child(2)', (t) => t.map((e) => e.textContent))))
      .map((s) => s.split(' ').map((v) => Number.parseFloat(v)));
    for (let a = 0; a < runJoints.length; ++a) {
      if (pageJoints[a]?.length !== runJoints[a].length ||
          runJoints[a].some((q, i) => Math.abs(q - pageJoints[a][i]) > 0.051)) {
        fail(`arm ${a} joints: page ${pageJoints[a]}, run ${runJoints[a].map((q) => q.toFixed(2))}`);
      }
    }
    // The e-stop fault, counted once, names both arms it stopped.
    await page.waitForFunction(() => [...document.querySelectorAll('#faults tbody tr')]
      .some((r) => r.cells[0].textContent === 'estop'), { timeout: kPageWaitMs });
    const estopRow = await bounded(`the page's #faults tbody tr`, page.$$eval('#faults tbody tr', (rows) => rows
      .map((r) => [...r.cells].map((c) => c.textContent)).find((c) => c[0] === 'estop')));
    if (estopRow[2] !== '1' || !estopRow[3].includes('robot left: stopped') ||
        !estopRow[3].includes('robot right: stopped')) {
      fail(`the e-stop fault row: ${estopRow.join(' | ')}`);
    }
    await page.screenshot({ path: join(shots, 'console-estopped.png'), fullPage: true });
    if (external.length) fail(`the page fetched from elsewhere: ${external.join(' ')}`);
    if (errors.length) fail(`page errors: ${errors.join('; ')}`);
    step = 'the camera view';
    // The page and the run it watched are done: left running, the page's CPU-drawn 3D view and
    // the run held the camera run's first tracked frames back by minutes on two cores.
    await page.close();
    await stopRun(run);
    const camera = await cameraCheck(browser);
    console.log(`browser test: ok, episode ${episode} on disk, e-stop click -> latched in the ` +
      `backend (the server's reply) ${clickMs} ms, robot stopped as seen by a state poll within ` +
      `${stoppedMs} ms, ${camera}, screenshots in ${shots}/`);
    finished = true;
  } finally {
    if (browser) await browser.close();
    if (run) await stopRun(run);
    rmSync(dir, { recursive: true, force: true });
  }
}

main().finally(() => clearTimeout(watchdog)).catch((e) => {
  if (!process.exitCode) console.error(`browser test: ${e.message} (at: ${step})${runTail()}`);
  process.exitCode = 1;
});
