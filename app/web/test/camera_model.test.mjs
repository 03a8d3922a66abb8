// node --test app/web/test/: the camera panel's model against hand-written messages.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { cameraViews, HAND_CONNECTIONS, landmarkSegments } from '../camera_model.mjs';

const landmarks = [];
for (let i = 0; i < 21; ++i) landmarks.push(i / 20, 1 - i / 40);

test('a scripted hand says so; a camera without frames yet says it waits', () => {
  const [left, right] = cameraViews({ cameras: [{ arm: 'left', source: 'scripted' }, { arm: 'right', source: 'video' }] });
  assert.equal(left.text, 'no camera (scripted hand)');
  assert.equal(left.image, null);
  assert.equal(right.text, 'waiting for the video frames');
  assert.deepEqual(cameraViews({}), []);
});

test('a frame: its JPEG as a data URL and its 21 landmarks as points', () => {
  const [v] = cameraViews({ cameras: [{ arm: 'right', source: 'camera', frame: 7, width: 160, height: 120,
    present: true, landmarks, jpeg: '/9j/4AAQ' }] });
  assert.equal(v.image, 'data:image/jpeg;base64,/9j/4AAQ');
  assert.equal(v.text, 'camera, hand found');
  assert.equal(v.landmarks.length, 21);
  assert.deepEqual(v.landmarks[20], [1, 0.5]);
  const [none] = cameraViews({ cameras: [{ arm: 'right', source: 'video', present: false, landmarks: [], jpeg: 'x' }] });
  assert.equal(none.text, 'video, no hand');
  assert.deepEqual(none.landmarks, []);
});

test('the skeleton has MediaPipe\'s 21 connections, each finger from its base to its tip', () => {
  assert.equal(HAND_CONNECTIONS.length, 21);
  const segments = landmarkSegments(cameraViews({ cameras: [{ arm: 'right', source: 'video', present: true, landmarks, jpeg: 'x' }] })[0].landmarks, 200, 100);
  // Landmark 4 (thumb tip): x 4/20 of 200 = 40, y (1 - 4/40) of 100 = 90.
  assert.deepEqual(segments[3], [[30, 92.5], [40, 90]]);
  assert.deepEqual(landmarkSegments([], 200, 100), []);
});
