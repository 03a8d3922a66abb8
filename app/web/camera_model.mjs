// The wrist cameras' panel, from the `cameras` of a state message: what each camera shows and
// the landmarks' lines in canvas pixels. Pure functions, no DOM (app/web/test/camera_model.test.mjs).

/** MediaPipe's hand skeleton: the 21 landmarks' connections (wrist, then each finger base to tip). */
export const HAND_CONNECTIONS = Object.freeze([
  [0, 1], [1, 2], [2, 3], [3, 4],
  [0, 5], [5, 6], [6, 7], [7, 8],
  [5, 9], [9, 10], [10, 11], [11, 12],
  [9, 13], [13, 14], [14, 15], [15, 16],
  [13, 17], [0, 17], [17, 18], [18, 19], [19, 20],
]);

/** Per camera: its label, the image to show (a data URL) or why there is none, the landmarks. */
export function cameraViews(state) {
  return (state.cameras ?? []).map((c) => {
    const base = { arm: c.arm, frame: c.frame ?? 0, width: c.width ?? 0, height: c.height ?? 0 };
    if (c.source === 'scripted') return { ...base, image: null, text: 'no camera (scripted hand)', landmarks: [] };
    if (!c.jpeg) return { ...base, image: null, text: c.note ?? `waiting for the ${c.source} frames`, landmarks: [] };
    const flat = c.present && Array.isArray(c.landmarks) && c.landmarks.length === 42 ? c.landmarks : [];
    const landmarks = [];
    for (let i = 0; i < flat.length; i += 2) landmarks.push([flat[i], flat[i + 1]]);
    return {
      ...base,
      image: `data:image/jpeg;base64,${c.jpeg}`,
      text: `${c.source}, ${c.present ? 'hand found' : 'no hand'}`,
      landmarks,
    };
  });
}

/** The skeleton's segments in pixels of a canvas `width` x `height` (landmarks are fractions). */
export function landmarkSegments(landmarks, width, height) {
  if (landmarks.length !== 21) return [];
  return HAND_CONNECTIONS.map(([a, b]) => [
    [landmarks[a][0] * width, landmarks[a][1] * height],
    [landmarks[b][0] * width, landmarks[b][1] * height],
  ]);
}
