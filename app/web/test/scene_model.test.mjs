// node --test app/web/test/: the 3D view's model against hand-written scenes.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { cameraPosition, sceneArms, sceneBounds } from '../scene_model.mjs';

const scene = {
  frame: 'robot root',
  arms: [{
    arm: 'left', measured: true, joints: [0, Math.PI / 2, -Math.PI / 4],
    points: [[0, 0.3, 0], [0, 0.3, 0.267], [0, 0.3, 0.56], [0.2, 0.3, 0.56]],
    target: { active: true, outside_sphere: true, position: [0.4, 0.3, 0.3], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
    sphere: { center: [0.5, 0.3, 0.3], radius: 0.3 },
  }, {
    arm: 'right', measured: false, joints: [], points: [],
    target: { active: false, outside_sphere: false, position: [0, 0, 0] },
    sphere: { center: [0, 0, 0], radius: 0 },
  }],
};

test('each arm: a link between consecutive joint origins, the target, the sphere, joints in degrees', () => {
  const [left, right] = sceneArms(scene);
  assert.equal(left.links.length, 3);
  assert.deepEqual(left.links[1], [[0, 0.3, 0.267], [0, 0.3, 0.56]]);
  assert.equal(left.jointText, '0.0° 90.0° -45.0°');
  assert.deepEqual(left.target, [0.4, 0.3, 0.3]);
  assert.equal(left.outsideSphere, true);
  assert.deepEqual(left.sphere, { center: [0.5, 0.3, 0.3], radius: 0.3 });
  // Not yet measured, no target, no sphere: nothing to draw, and no error.
  assert.equal(right.measured, false);
  assert.deepEqual(right.links, []);
  assert.equal(right.target, null);
  assert.equal(right.sphere, null);
  assert.deepEqual(sceneArms(undefined), []);
});

test('points that are not three finite numbers are left out', () => {
  const [a] = sceneArms({ arms: [{ arm: 'left', measured: true, points: [[0, 0, 0], [1, Number.NaN, 0], [0, 0, 1], [2]] }] });
  assert.deepEqual(a.points, [[0, 0, 0], [0, 0, 1]]);
});

test('the bounds hold the arm, the target and the whole sphere', () => {
  const b = sceneBounds(sceneArms(scene));
  // x: 0 .. 0.8 (sphere), y: 0 .. 0.6 (sphere), z: 0 .. 0.6 (sphere): centre (0.4, 0.3, 0.3).
  assert.deepEqual(b.center.map((v) => Number(v.toFixed(6))), [0.4, 0.3, 0.3]);
  assert.ok(Math.abs(b.radius - Math.hypot(0.8, 0.6, 0.6) / 2) < 1e-9);
  assert.deepEqual(sceneBounds([]), { center: [0, 0, 0.3], radius: 0.6 });
});

test('the camera stands far enough for the bounds to fit the field of view', () => {
  const p = cameraPosition({ center: [0, 0, 0], radius: 1 }, 60);
  // sin(30°) = 1/2: two radii away.
  assert.ok(Math.abs(Math.hypot(...p) - 2) < 1e-9);
  assert.ok(p[0] > 0 && p[2] > 0);
});
