// naobox's browser replay: draws a recorded fight (the JSON that naobox run
// embeds in replay.html) with three.js. The shapes, colours, lighting and
// cameras are the frames' own (render/renderer.cc), so that a paused replay
// and a frame of the same instant look alike; tests/replay_test.mjs checks it.
//
// URL options (after '#' or '?'): t=SECONDS starts there; bare=1 hides the
// controls and labels (the test's screenshots). window.naoboxReplay is the
// page's API: seek(t), play(), pause(), setCamera(view), useRunCamera(),
// strikes, times, ready.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { decodeFloats, sampleAt, strikeTime, formatNumber } from './data.js';
import { buildUi } from './ui.js';

const data = JSON.parse(document.getElementById('naobox-replay-data').textContent);
const params = new URLSearchParams((location.hash || location.search).replace(/^[#?]/, ''));
const bare = params.get('bare') === '1';

const times = data.times_s;
const poses = decodeFloats(data.poses);
const cameras = decodeFloats(data.cameras);
const linkCount = data.links.length;
const duration = times[times.length - 1];
const look = data.look;

// --- The scene -------------------------------------------------------------

// The view fills the window, with or without the controls.
const baseStyle = document.createElement('style');
baseStyle.textContent = 'html, body { margin: 0; height: 100%; overflow: hidden; background: #292b33; } canvas { display: block; }';
document.head.appendChild(baseStyle);

const renderer = new THREE.WebGLRenderer({ antialias: !bare, preserveDrawingBuffer: true });
renderer.setPixelRatio(bare ? 1 : window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color().setRGB(...look.clear_srgb, THREE.SRGBColorSpace);

const toLight = new THREE.Vector3(...look.to_light).normalize();
// The frames' per-vertex lighting, in linear RGB, written out as sRGB.
const vertexShader = `
uniform vec3 u_color;
uniform vec3 u_to_light;
uniform float u_ambient, u_ambient_sky, u_diffuse;
uniform int u_emissive;
varying vec3 v_color;
void main() {
  vec3 n = normalize(mat3(modelMatrix) * normal);
  float diffuse = max(dot(n, u_to_light), 0.0);
  float k = u_emissive == 1 ? 0.8 + 0.35 * diffuse : u_ambient + u_ambient_sky * n.z + u_diffuse * diffuse;
  v_color = pow(clamp(u_color * k, 0.0, 1.0), vec3(1.0 / 2.2));
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const fragmentShader = `
varying vec3 v_color;
void main() { gl_FragColor = vec4(v_color, 1.0); }`;

function material(rgb, emissive = false) {
  return new THREE.ShaderMaterial({
    uniforms: {
      u_color: { value: new THREE.Vector3(...rgb) },
      u_to_light: { value: toLight },
      u_ambient: { value: look.ambient },
      u_ambient_sky: { value: look.ambient_sky },
      u_diffuse: { value: look.diffuse },
      u_emissive: { value: emissive ? 1 : 0 },
    },
    vertexShader,
    fragmentShader,
  });
}

function geometry(shape) {
  switch (shape.type) {
    case 'box':
      return new THREE.BoxGeometry(...shape.size_m);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius_m, 24, 16);
    case 'cylinder':
      // three's cylinder runs along y; naobox's along the local z.
      return new THREE.CylinderGeometry(shape.radius_m, shape.radius_m, shape.length_m, 24).rotateX(Math.PI / 2);
    default:
      throw new Error(`naobox replay: unknown shape type '${shape.type}'`);
  }
}

function place(object, pose) {
  object.position.set(pose[0], pose[1], pose[2]);
  object.quaternion.set(pose[3], pose[4], pose[5], pose[6]);
}

// The static shapes: the ring and the floor round it.
for (const shape of data.ring_shapes) {
  const mesh = new THREE.Mesh(geometry(shape), material(shape.color));
  place(mesh, shape.pose);
  scene.add(mesh);
}

// One group per link, moved by the samples.
const linkGroups = data.links.map((link) => {
  const group = new THREE.Group();
  group.name = `${link.robot}/${link.link}`;
  for (const shape of link.shapes) {
    const mesh = new THREE.Mesh(geometry(shape), material(shape.color));
    place(mesh, shape.pose);
    group.add(mesh);
  }
  scene.add(group);
  return group;
});

// Hit markers: the frames' rule (data.markers) for which hits show, and for how long.
const hits = data.report.hits.filter((h) => h.impact_impulse_kg_m_s >= data.markers.min_impulse_n_s);
const markerMaterial = material([1.0, 0.9, 0.1], true);
const markers = hits.map((hit) => {
  const mesh = new THREE.Mesh(new THREE.SphereGeometry(data.markers.radius_m, 16, 12), markerMaterial);
  mesh.position.set(...hit.contact_point_m);
  mesh.visible = false;
  scene.add(mesh);
  return mesh;
});

// --- Cameras ---------------------------------------------------------------

const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.05, 30);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;
let runCamera = true;  // follow the run's recorded camera until the user moves it
controls.addEventListener('start', () => {
  runCamera = false;
  ui?.setCameraMode('orbit');
});

function applyView(view) {
  camera.position.set(...view.eye);
  camera.up.set(...view.up);
  camera.fov = THREE.MathUtils.radToDeg(view.fov_y_rad);
  camera.near = view.near_m ?? 0.05;
  camera.far = view.far_m ?? 30;
  camera.lookAt(new THREE.Vector3(...view.target));
  camera.updateProjectionMatrix();
  controls.target.set(...view.target);
}

function recordedView(k) {
  const c = cameras.subarray(10 * k, 10 * k + 10);
  return { eye: [c[0], c[1], c[2]], target: [c[3], c[4], c[5]], up: [c[6], c[7], c[8]], fov_y_rad: c[9] };
}

// --- Time --------------------------------------------------------------------

let time = 0;
let playing = false;
let speed = 1;
const labels = [];

function show(t) {
  time = Math.min(Math.max(t, 0), duration);
  const { k, next, alpha } = sampleAt(times, time);
  const a = new THREE.Vector3(), b = new THREE.Vector3();
  const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  for (let l = 0; l < linkCount; ++l) {
    const i = 7 * (k * linkCount + l), j = 7 * (next * linkCount + l);
    a.set(poses[i], poses[i + 1], poses[i + 2]);
    b.set(poses[j], poses[j + 1], poses[j + 2]);
    qa.set(poses[i + 3], poses[i + 4], poses[i + 5], poses[i + 6]);
    qb.set(poses[j + 3], poses[j + 4], poses[j + 5], poses[j + 6]);
    linkGroups[l].position.lerpVectors(a, b, alpha);
    linkGroups[l].quaternion.slerpQuaternions(qa, qb, alpha);
  }
  for (let h = 0; h < hits.length; ++h) {
    // As in the frames: from when the blow's figure is final.
    const hit = hits[h];
    const final = Math.min(hit.duration_s, hit.impact_duration_s + data.markers.push_baseline_s);
    const age = time - hit.t_start_s;
    markers[h].visible = age >= final - 1e-9 && age <= data.markers.persistence_s;
  }
  if (runCamera) applyView(recordedView(alpha < 0.5 ? k : next));
  ui?.update(time, playing);
}

function render() {
  renderer.render(scene, camera);
  if (!ui) return;
  labels.length = 0;
  for (let h = 0; h < hits.length; ++h) {
    if (!markers[h].visible) continue;
    const p = markers[h].position.clone().project(camera);
    labels.push({
      x: (p.x * 0.5 + 0.5) * window.innerWidth,
      y: (-p.y * 0.5 + 0.5) * window.innerHeight,
      text: `${formatNumber(hits[h].impact_impulse_kg_m_s, 3)} N s`,
    });
  }
  ui.drawLabels(labels);
}

let last = null;
function frame(now) {
  if (playing) {
    const dt = last === null ? 0 : (now - last) / 1000;
    show(time + dt * speed);
    if (time >= duration) playing = false;
  }
  last = now;
  controls.update();
  render();
  requestAnimationFrame(frame);
}

window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  render();
});

const strikes = data.report.strikes.map((s, index) => ({ index, ...s }));
const api = {
  ready: false,
  duration,
  times,
  strikes,
  seek(t) {
    show(t);
    render();
    return time;
  },
  play() {
    if (time >= duration) show(0);
    playing = true;
    last = null;
  },
  pause() {
    playing = false;
    ui?.update(time, playing);
  },
  setSpeed(s) {
    speed = s;
  },
  // view: {eye, target, up, fov_y_rad} in the world frame (x red to blue, y left, z up).
  setCamera(view) {
    runCamera = false;
    applyView(view);
    render();
  },
  useRunCamera() {
    runCamera = true;
    show(time);
    render();
  },
  seekStrike(index) {
    const t = strikeTime(strikes[index]);
    this.pause();
    return this.seek(t);
  },
};

const ui = bare ? null : buildUi(data, api);
window.naoboxReplay = api;
show(Number(params.get('t') ?? 0) || 0);
render();
api.ready = true;
requestAnimationFrame(frame);
