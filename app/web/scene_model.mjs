// The 3D view's model, from the `scene` of a state message (robot root frame, metres, z up):
// what to draw for each arm and where to look from. Pure functions, no DOM and no three.js
// (app/web/test/scene_model.test.mjs).

/** Each arm: its links (consecutive joint origins), target, sphere and joints for people. */
export function sceneArms(scene) {
  return (scene?.arms ?? []).map((a) => {
    const points = (a.points ?? []).filter((p) => p.length === 3 && p.every(Number.isFinite));
    const links = [];
    for (let i = 1; i < points.length; ++i) links.push([points[i - 1], points[i]]);
    return {
      arm: a.arm,
      measured: Boolean(a.measured) && points.length > 1,
      points,
      links,
      joints: a.joints ?? [],
      jointText: (a.joints ?? []).map((q) => `${(q * 180 / Math.PI).toFixed(1)}°`).join(' '),
      target: a.target?.active ? a.target.position : null,
      outsideSphere: Boolean(a.target?.outside_sphere),
      sphere: a.sphere && a.sphere.radius > 0 ? { center: a.sphere.center, radius: a.sphere.radius } : null,
    };
  });
}

/** A box around everything drawn: centre and the radius of the sphere that holds it all. */
export function sceneBounds(arms) {
  const all = [];
  for (const a of arms) {
    all.push(...a.points);
    if (a.target) all.push(a.target);
    if (a.sphere) {
      const [x, y, z] = a.sphere.center;
      const r = a.sphere.radius;
      all.push([x - r, y - r, z - r], [x + r, y + r, z + r]);
    }
  }
  if (!all.length) return { center: [0, 0, 0.3], radius: 0.6 };
  const lo = [0, 1, 2].map((i) => Math.min(...all.map((p) => p[i])));
  const hi = [0, 1, 2].map((i) => Math.max(...all.map((p) => p[i])));
  const center = lo.map((l, i) => (l + hi[i]) / 2);
  const radius = Math.max(0.1, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 2);
  return { center, radius };
}

/**
 * Where the camera stands: in front of the robot (+x), to the side and above, far enough that
 * a sphere of `radius` fits the vertical field of view `fovDeg`.
 */
export function cameraPosition({ center, radius }, fovDeg = 45) {
  const distance = radius / Math.sin((fovDeg * Math.PI) / 360);
  const dir = [0.75, 0.45, 0.5];
  const n = Math.hypot(...dir);
  return center.map((c, i) => c + (distance * dir[i]) / n);
}
