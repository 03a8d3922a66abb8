// Draws the console's plots over the last minute on canvases: one for the latency channels,
// one for the loops' rates and overruns. The history and scaling are in plot_model.mjs.
import {
  axisMax, formatMicros, History, LATENCY_LABELS, logAxis, toLogPixels, toPixels, WINDOW_S,
} from './plot_model.mjs';

const COLOURS = ['#5ec8ff', '#ffb347', '#9be37a', '#ff7ab6', '#c7a6ff', '#ffe066', '#7af0d8', '#ff8c7a'];

function sized(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth * ratio;
  const height = canvas.clientHeight * ratio;
  if (canvas.width !== width || canvas.height !== height) {
    canvas.width = width;
    canvas.height = height;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  return { ctx, width: canvas.clientWidth, height: canvas.clientHeight };
}

// Grid lines at the given fractions of the height from the top, each with its label.
function frame(ctx, width, height, ticks) {
  ctx.clearRect(0, 0, width, height);
  ctx.strokeStyle = '#3a4250';
  ctx.fillStyle = '#9ab';
  ctx.lineWidth = 1;
  ctx.font = '11px system-ui, sans-serif';
  for (const [f, label] of ticks) {
    const y = Math.round(height * f) + 0.5;
    ctx.beginPath();
    ctx.moveTo(0, y);
    ctx.lineTo(width, y);
    ctx.stroke();
    if (label) ctx.fillText(label, 4, Math.min(Math.max(y - 2, 11), height - 2));
  }
  ctx.textAlign = 'right';
  ctx.fillText(`${WINDOW_S} s → now`, width - 4, 12);
  ctx.textAlign = 'left';
}

function line(ctx, px, colour) {
  if (!px.length) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(px[0].x, px[0].y);
  for (const p of px.slice(1)) ctx.lineTo(p.x, p.y);
  ctx.stroke();
}

function legend(element, entries) {
  element.replaceChildren(...entries.map(([name, colour, value]) => {
    const span = document.createElement('span');
    span.style.color = colour;
    span.textContent = `${name} ${value}`;
    return span;
  }));
}

export class Plots {
  constructor(latencyCanvas, latencyLegend, loopCanvas, loopLegend) {
    this.history = new History();
    this.latency = { canvas: latencyCanvas, legend: latencyLegend };
    this.loops = { canvas: loopCanvas, legend: loopLegend };
  }

  update(state) {
    this.history.push(state);
    const now = this.history.latest;
    this.drawLatency(now);
    this.drawLoops(now, state);
  }

  drawLatency(now) {
    const names = Object.keys(LATENCY_LABELS).filter((n) => this.history.points(n).length);
    const { ctx, width, height } = sized(this.latency.canvas);
    const { lo, hi } = logAxis(names.map((n) => this.history.points(n)));
    const decades = Math.round(Math.log10(hi / lo));
    const ticks = [];
    for (let d = 0; d <= decades; ++d) ticks.push([1 - d / decades, formatMicros(lo * 10 ** d)]);
    frame(ctx, width, height, ticks);
    const entries = [];
    names.forEach((n, i) => {
      const points = this.history.points(n);
      line(ctx, toLogPixels(points, { now, lo, hi, width, height }), COLOURS[i % COLOURS.length]);
      entries.push([LATENCY_LABELS[n], COLOURS[i % COLOURS.length], formatMicros(points.at(-1).v)]);
    });
    legend(this.latency.legend, entries);
    this.latency.canvas.dataset.series = String(names.length);
  }

  drawLoops(now, state) {
    const rates = ['control_hz', 'vision_left_hz', 'vision_right_hz'].filter((n) => this.history.points(n).length);
    const { ctx, width, height } = sized(this.loops.canvas);
    const max = axisMax(rates.map((n) => this.history.points(n)), 0.02);
    frame(ctx, width, height, [0, 0.25, 0.5, 0.75, 1].map((f) => [f, f === 0 ? `${max} Hz` : '']));
    const entries = [];
    rates.forEach((n, i) => {
      const points = this.history.points(n);
      line(ctx, toPixels(points, { now, max, width, height }), COLOURS[i]);
      const loop = state.loops?.[n.replace('_hz', '')] ?? {};
      entries.push([n.replace('_hz', ''), COLOURS[i],
        `${points.at(-1).v.toFixed(1)} Hz, p99 error ${formatMicros(loop.period_error_p99_us)}, ` +
        `${loop.overruns ?? 0} overruns`]);
    });
    legend(this.loops.legend, entries);
    this.loops.canvas.dataset.series = String(rates.length);
  }
}
