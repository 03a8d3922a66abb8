// Draws each wrist camera's newest frame with its 21 landmarks on a canvas; a scripted hand
// gets its sentence instead. The frames arrive as JPEG in the state messages (at most 5 a second).
import { cameraViews, landmarkSegments } from './camera_model.mjs';

export class Cameras {
  constructor(container) {
    this.container = container;
    this.views = new Map();
  }

  view(arm) {
    if (this.views.has(arm)) return this.views.get(arm);
    const figure = document.createElement('figure');
    figure.className = 'camera';
    figure.id = `camera-${arm}`;
    const canvas = document.createElement('canvas');
    canvas.width = 320;
    canvas.height = 240;
    const caption = document.createElement('figcaption');
    figure.append(canvas, caption);
    this.container.append(figure);
    const v = { figure, canvas, caption, frame: -1, image: new Image() };
    this.views.set(arm, v);
    return v;
  }

  update(state) {
    for (const c of cameraViews(state)) {
      const v = this.view(c.arm);
      v.caption.textContent = `${c.arm}: ${c.text}`;
      v.canvas.hidden = !c.image;
      if (!c.image || c.frame === v.frame) continue;
      v.frame = c.frame;
      const image = new Image();
      image.onload = () => this.draw(v, image, c);
      image.src = c.image;
    }
  }

  draw(v, image, c) {
    const ctx = v.canvas.getContext('2d');
    // The camera's aspect at the canvas' width.
    if (c.width > 0 && c.height > 0) v.canvas.height = Math.round((v.canvas.width * c.height) / c.width);
    const { width, height } = v.canvas;
    ctx.drawImage(image, 0, 0, width, height);
    ctx.strokeStyle = '#9be37a';
    ctx.lineWidth = 2;
    for (const [a, b] of landmarkSegments(c.landmarks, width, height)) {
      ctx.beginPath();
      ctx.moveTo(...a);
      ctx.lineTo(...b);
      ctx.stroke();
    }
    ctx.fillStyle = '#ff5050';
    for (const [x, y] of c.landmarks) {
      ctx.beginPath();
      ctx.arc(x * width, y * height, 3, 0, 2 * Math.PI);
      ctx.fill();
    }
    v.canvas.dataset.frame = String(c.frame);
    v.canvas.dataset.landmarks = String(c.landmarks.length);
    // The palm's centre (between the wrist and the middle finger's base, off every drawn line),
    // where the page's test reads the camera's colours.
    if (c.landmarks.length === 21) {
      const [w, m] = [c.landmarks[0], c.landmarks[9]];
      v.canvas.dataset.palm = `${Math.round(((w[0] + m[0]) / 2) * width)},${Math.round(((w[1] + m[1]) / 2) * height)}`;
    }
  }
}
