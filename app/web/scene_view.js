// The 3D view: every enabled robot arm as links between its joint origins (forward kinematics
// on the server from the measured joints), its mapped target and its safety sphere, with
// three.js from app/web/vendor/ (copied there by make from npm, never fetched from elsewhere).
import { cameraPosition, sceneArms, sceneBounds } from './scene_model.mjs';

const ARM_COLOURS = { left: 0x5ec8ff, right: 0xffb347 };
const MAX_POINTS = 9;  // base, up to seven joints, the tip

export async function createSceneView(container, note) {
  let THREE;
  try {
    THREE = await import('./vendor/three.module.js');
  } catch {
    note.textContent = '3D view unavailable: three.js is not installed next to the page (scripts/setup, make)';
    return null;
  }
  let renderer;
  try {
    // Kept after drawing so that the page's test can read the pixels back.
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    note.textContent = `3D view unavailable: no WebGL in this browser (${e.message})`;
    return null;
  }
  return new SceneView(THREE, renderer, container);
}

class SceneView {
  constructor(THREE, renderer, container) {
    this.THREE = THREE;
    this.renderer = renderer;
    this.container = container;
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0x15171a);
    container.append(renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.7));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(2, 1, 3);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(2, 20, 0x4a5260, 0x2a2f38);
    grid.rotation.x = Math.PI / 2;  // the robot's floor is z = 0
    this.scene.add(grid);
    this.scene.add(new THREE.AxesHelper(0.15));
    this.arms = new Map();
    this.jointGeometry = new THREE.SphereGeometry(0.018, 16, 12);
    this.targetGeometry = new THREE.SphereGeometry(0.025, 16, 12);
    this.sphereGeometry = new THREE.SphereGeometry(1, 24, 16);
  }

  // One set of objects per arm, made once and moved on every state: new materials each time
  // would make WebGL compile their shaders again, which SwiftShader takes tenths of a second for.
  armObjects(name) {
    const THREE = this.THREE;
    if (this.arms.has(name)) return this.arms.get(name);
    const colour = ARM_COLOURS[name] ?? 0xffffff;
    const positions = new THREE.BufferAttribute(new Float32Array(3 * MAX_POINTS), 3);
    positions.setUsage(THREE.DynamicDrawUsage);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', positions);
    const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour }));
    line.frustumCulled = false;
    const jointMaterial = new THREE.MeshStandardMaterial({ color: colour });
    const joints = [];
    for (let i = 0; i < MAX_POINTS; ++i) joints.push(new THREE.Mesh(this.jointGeometry, jointMaterial));
    const inside = new THREE.MeshStandardMaterial({ color: 0x9be37a, emissive: 0x202020 });
    const outside = new THREE.MeshStandardMaterial({ color: 0xff5050, emissive: 0x202020 });
    const target = new THREE.Mesh(this.targetGeometry, inside);
    const sphere = new THREE.Mesh(this.sphereGeometry, new THREE.MeshBasicMaterial({
      color: colour, wireframe: true, transparent: true, opacity: 0.25 }));
    const objects = { line, positions, joints, target, sphere, inside, outside };
    this.scene.add(line, target, sphere, ...joints);
    this.arms.set(name, objects);
    return objects;
  }

  update(state) {
    const arms = sceneArms(state.scene);
    const shown = new Set();
    for (const a of arms) {
      const o = this.armObjects(a.arm);
      shown.add(a.arm);
      const points = a.measured ? a.points.slice(0, MAX_POINTS) : [];
      points.forEach((p, i) => o.positions.setXYZ(i, ...p));
      o.positions.needsUpdate = true;
      o.line.geometry.setDrawRange(0, points.length);
      o.line.visible = points.length > 1;
      o.joints.forEach((j, i) => {
        j.visible = i < points.length;
        if (j.visible) j.position.set(...points[i]);
      });
      o.target.visible = Boolean(a.target);
      if (a.target) {
        o.target.position.set(...a.target);
        o.target.material = a.outsideSphere ? o.outside : o.inside;
      }
      o.sphere.visible = Boolean(a.sphere);
      if (a.sphere) {
        o.sphere.position.set(...a.sphere.center);
        o.sphere.scale.setScalar(a.sphere.radius);
      }
    }
    for (const [name, o] of this.arms) {
      if (shown.has(name)) continue;
      for (const obj of [o.line, o.target, o.sphere, ...o.joints]) obj.visible = false;
    }
    const bounds = sceneBounds(arms);
    if (!this.bounds || Math.abs(bounds.radius - this.bounds.radius) > 0.2 * this.bounds.radius) {
      this.bounds = bounds;  // the view moves only when what it shows grows or shrinks a lot
      this.camera.position.set(...cameraPosition(bounds, this.camera.fov));
      this.camera.lookAt(...bounds.center);
    }
    const width = this.container.clientWidth;
    const height = this.container.clientHeight;
    if (width !== this.width || height !== this.height) {
      this.width = width;
      this.height = height;
      this.renderer.setSize(width, height, false);
      this.camera.aspect = width / Math.max(height, 1);
      this.camera.updateProjectionMatrix();
    }
    this.renderer.render(this.scene, this.camera);
    return arms;
  }
}
