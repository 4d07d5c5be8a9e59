// glpose offline motion viewer: the entry point that build.sh bundles (with three.js,
// GLTFLoader and OrbitControls) into glpose/viewer/viewer.bundle.js.
//
// The page (glpose/viewer/viewer.html, filled by glpose.viewer.write_viewer) holds
//   <script id="glpose-glb" type="application/octet-stream">  the motion .glb, base64
//   <script id="glpose-data" type="application/json">         {cameras, quality, frustum_depth}
// cameras: [{name, centre: [3], rotation: [[3] x 3] camera->world (columns: camera x right,
//   y down, z forward), K: [[3] x 3] pixels, width, height}], all in the glTF frame, metres;
// quality: one {iou, poor, doubtful} or null per animation key frame, or null.
// URL: #frame=N or ?frame=N opens paused at key frame N (0-based).
import {
  AnimationMixer,
  Box3,
  BufferGeometry,
  CanvasTexture,
  Color,
  DirectionalLight,
  Float32BufferAttribute,
  GridHelper,
  HemisphereLight,
  LineBasicMaterial,
  LineSegments,
  LoopOnce,
  PerspectiveCamera,
  Scene,
  Sprite,
  SpriteMaterial,
  Vector3,
  WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const BACKGROUND = 0x1e2228; // dark slate; tests/test_viewer.py looks for it
const FRUSTUM_COLOUR = 0x5ab4ff; // light blue: camera frusta and names
const FOV = 40; // degrees, vertical field of view of the viewing camera

function decodeBase64(text) {
  const binary = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

function frameParameter() {
  const value = new URLSearchParams(location.hash.slice(1)).get('frame')
    ?? new URLSearchParams(location.search.slice(1)).get('frame');
  const n = value === null ? NaN : Number.parseInt(value, 10);
  return Number.isFinite(n) ? n : null;
}

function label(text) {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const px = 28;
  ctx.font = `${px}px sans-serif`;
  canvas.width = Math.ceil(ctx.measureText(text).width) + 8;
  canvas.height = px + 8;
  ctx.font = `${px}px sans-serif`;
  ctx.fillStyle = '#5ab4ff';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 4, canvas.height / 2);
  const sprite = new Sprite(new SpriteMaterial({ map: new CanvasTexture(canvas), depthTest: false }));
  const h = 0.06; // metres
  sprite.scale.set((h * canvas.width) / canvas.height, h, 1);
  return sprite;
}

// Lines of a camera's frustum: centre to the four image corners at `depth` metres along the
// optical axis, the image rectangle, and a small triangle on the image's top edge.
function frustum(cam, depth) {
  const [[fx, s, cx], [, fy, cy]] = cam.K;
  const R = cam.rotation;
  const C = new Vector3(...cam.centre);
  const point = (u, v) => {
    const y = (v - cy) / fy;
    const x = (u - cx - s * y) / fx;
    const d = [x * depth, y * depth, depth];
    return new Vector3(
      C.x + R[0][0] * d[0] + R[0][1] * d[1] + R[0][2] * d[2],
      C.y + R[1][0] * d[0] + R[1][1] * d[1] + R[1][2] * d[2],
      C.z + R[2][0] * d[0] + R[2][1] * d[1] + R[2][2] * d[2],
    );
  };
  const w = cam.width - 0.5;
  const h = cam.height - 0.5;
  const corners = [point(-0.5, -0.5), point(w, -0.5), point(w, h), point(-0.5, h)];
  const up = point(cam.width / 2 - 0.5, -0.5 - 0.25 * cam.height);
  const segments = [];
  for (let i = 0; i < 4; i++) segments.push(C, corners[i], corners[i], corners[(i + 1) % 4]);
  segments.push(corners[0], up, up, corners[1]);
  const geometry = new BufferGeometry().setFromPoints(segments);
  const lines = new LineSegments(geometry, new LineBasicMaterial({ color: FRUSTUM_COLOUR }));
  const name = label(cam.name);
  name.position.copy(up);
  lines.add(name);
  return lines;
}

function frameAt(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t + 1e-6) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

function start(gltf, data) {
  const ui = {
    play: document.getElementById('play'),
    slider: document.getElementById('frame'),
    time: document.getElementById('time'),
    quality: document.getElementById('quality'),
  };
  const renderer = new WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.getElementById('view').appendChild(renderer.domElement);

  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  scene.add(new HemisphereLight(0xffffff, 0x444444, 1.6));
  const sun = new DirectionalLight(0xffffff, 2.0);
  sun.position.set(1, 3, 2);
  scene.add(sun);
  scene.add(new GridHelper(6, 12, 0x707070, 0x3a3f47));
  scene.add(gltf.scene);
  gltf.scene.traverse((o) => {
    if (o.isMesh) o.frustumCulled = false; // the bind-pose bounds do not follow the motion
  });
  for (const cam of data.cameras || []) scene.add(frustum(cam, data.frustum_depth || 0.3));

  const clip = gltf.animations[0];
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(LoopOnce, 1); // we loop ourselves; a looping action wraps the last key to 0
  action.clampWhenFinished = true;
  action.play();
  // Pose the body at clip time t. (mixer.setTime cannot go back once a LoopOnce action has
  // finished: it stays paused at its end.)
  const poseAt = (t) => {
    action.reset();
    action.time = t;
    mixer.update(0);
  };
  const times = Array.from(clip.tracks[0].times);
  const n = times.length;
  ui.slider.max = String(n - 1);

  const requested = frameParameter();
  const state = {
    playing: requested === null && n > 1,
    frame: Math.min(Math.max(requested ?? 0, 0), n - 1),
    time: 0,
  };
  state.time = times[state.frame];

  function show() {
    poseAt(state.time);
    ui.slider.value = String(state.frame);
    ui.play.textContent = state.playing ? 'Pause' : 'Play';
    ui.time.textContent = `t = ${state.time.toFixed(3)} s   frame ${state.frame + 1} / ${n}`;
    const q = data.quality ? data.quality[state.frame] : null;
    if (q) {
      const flag = q.poor ? '  poor fit' : q.doubtful ? '  may be wrong' : '';
      ui.quality.textContent = `IoU ${Number(q.iou).toFixed(3)}${flag}`;
      ui.quality.className = q.poor ? 'poor' : q.doubtful ? 'doubtful' : '';
    } else {
      ui.quality.textContent = 'quality: n/a';
      ui.quality.className = '';
    }
  }
  function goto(frame) {
    state.frame = Math.min(Math.max(frame, 0), n - 1);
    state.time = times[state.frame];
    show();
  }

  // Initial view: the joints over the motion (up to 50 key frames), seen from the capture
  // cameras' side; the same for every start frame.
  const joints = [];
  gltf.scene.traverse((o) => {
    if (o.isBone && !o.name.includes('.skin_v')) joints.push(o);
  });
  const box = new Box3();
  const p = new Vector3();
  const step = Math.max(1, Math.floor(n / 50));
  for (let i = 0; i < n; i += step) {
    poseAt(times[i]);
    gltf.scene.updateMatrixWorld(true);
    for (const j of joints) box.expandByPoint(j.getWorldPosition(p));
  }
  box.expandByScalar(0.15);
  show();
  const target = box.getCenter(new Vector3());
  const radius = box.getSize(new Vector3()).length() / 2;
  const direction = new Vector3(0.35, 0.3, 1);
  if (data.cameras && data.cameras.length) {
    const mean = new Vector3();
    for (const cam of data.cameras) mean.add(new Vector3(...cam.centre));
    mean.divideScalar(data.cameras.length).sub(target);
    if (mean.length() > 1e-6) direction.copy(mean);
  }
  direction.normalize();
  const view = new PerspectiveCamera(FOV, window.innerWidth / window.innerHeight, 0.01, 100);
  const distance = (1.05 * radius) / Math.sin((FOV * Math.PI) / 360);
  view.position.copy(target).addScaledVector(direction, distance);
  const controls = new OrbitControls(view, renderer.domElement);
  controls.target.copy(target);
  controls.update();

  ui.play.addEventListener('click', () => {
    state.playing = !state.playing;
    if (state.playing && state.frame === n - 1) goto(0);
    show();
  });
  ui.slider.addEventListener('input', () => {
    state.playing = false;
    goto(Number.parseInt(ui.slider.value, 10));
  });
  window.addEventListener('keydown', (e) => {
    if (e.target === ui.slider && e.key.startsWith('Arrow')) return; // the slider steps itself
    if (e.key === ' ') ui.play.click();
    else if (e.key === 'ArrowRight') { state.playing = false; goto(state.frame + 1); }
    else if (e.key === 'ArrowLeft') { state.playing = false; goto(state.frame - 1); }
    else return;
    e.preventDefault();
  });
  window.addEventListener('hashchange', () => {
    const f = frameParameter();
    if (f !== null) { state.playing = false; goto(f); }
  });
  window.addEventListener('resize', () => {
    view.aspect = window.innerWidth / window.innerHeight;
    view.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  let last = performance.now();
  renderer.setAnimationLoop((now) => {
    const dt = (now - last) / 1000;
    last = now;
    if (state.playing) {
      state.time += dt;
      if (state.time > times[n - 1]) state.time = times[0];
      state.frame = frameAt(times, state.time);
      show();
    }
    controls.update();
    renderer.render(scene, view);
  });
  document.body.dataset.ready = 'true';
}

function fail(message) {
  const box = document.getElementById('error');
  box.textContent = `glpose viewer: ${message}`;
  box.hidden = false;
}

try {
  const data = JSON.parse(document.getElementById('glpose-data').textContent);
  const glb = decodeBase64(document.getElementById('glpose-glb').textContent);
  new GLTFLoader().parse(glb, '', (gltf) => {
    try {
      start(gltf, data);
    } catch (e) {
      fail(e.message || String(e));
    }
  }, (e) => fail(e.message || String(e)));
} catch (e) {
  fail(e.message || String(e));
}
