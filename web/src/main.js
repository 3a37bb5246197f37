// The coverbal viewer: plays OUTDIR/animation.glb in sync with OUTDIR/speech.wav and shows the plan of
// OUTDIR/timeline.json under the avatar. index.html?t=SECONDS opens paused at that time. Served by
// coverbal serve (window.coverbalLive), it animates a live agent instead (live.js).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Timeline } from './timeline.js';
import { live } from './live.js';

const $ = (id) => document.getElementById(id);
const message = $('message');
const hooks = { ready: false, error: null };
window.coverbal = hooks;

function fail(text) {
  hooks.error = text;
  message.textContent = text;
  message.style.display = 'block';
  console.error(`coverbal viewer: ${text}`);
}

async function fetchOk(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return r;
}

// ?camera=x,y,z,tx,ty,tz places the camera at (x, y, z) looking at (tx, ty, tz), in the body frame (metres).
function cameraFromQuery(params) {
  const v = (params.get('camera') || '').split(',').map(Number);
  return v.length === 6 && v.every(Number.isFinite) ? v : null;
}

function setupScene(canvas, params) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x2a3039);
  const camera = new THREE.PerspectiveCamera(30, 1, 0.05, 50);
  const view = cameraFromQuery(params) || [1.0, 1.55, 2.4, 0, 1.2, 0.12];
  camera.position.set(view[0], view[1], view[2]);
  const controls = new OrbitControls(camera, canvas);
  controls.target.set(view[3], view[4], view[5]);
  controls.enableDamping = false;
  controls.update();
  scene.add(new THREE.HemisphereLight(0xe4ecff, 0x3a3530, 2.0));
  const key = new THREE.DirectionalLight(0xffffff, 2.4);
  key.position.set(0.9, 2.1, 2.8);
  scene.add(key);
  const fill = new THREE.DirectionalLight(0xa9bcff, 0.6);
  fill.position.set(-2.0, 1.4, 0.8);
  scene.add(fill);
  const floor = new THREE.Mesh(
    new THREE.CircleGeometry(1.1, 48),
    new THREE.MeshStandardMaterial({ color: 0x3b424d, roughness: 0.95 }),
  );
  floor.rotation.x = -Math.PI / 2;
  scene.add(floor);
  // Fits the drawing buffer and the camera to the canvas's size on the page.
  function resize() {
    const c = renderer.domElement;
    const w = c.clientWidth, h = c.clientHeight;
    if (c.width !== Math.round(w * renderer.getPixelRatio()) || c.height !== Math.round(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
    }
  }
  return { renderer, scene, camera, controls, resize };
}

// Both wrists' speed (m/s per frame) from the animation itself, for timelines that do not carry it.
function wristSpeedFromClip(mixer, root, duration, fps) {
  const out = { fps, right: [], left: [] };
  const bones = { right: root.getObjectByName('r_wrist'), left: root.getObjectByName('l_wrist') };
  if (!bones.right || !bones.left) return null;
  const last = { right: null, left: null };
  const p = new THREE.Vector3();
  const frames = Math.floor(duration * fps) + 1;
  for (let f = 0; f < frames; ++f) {
    mixer.setTime(f / fps);
    root.updateMatrixWorld(true);
    for (const side of ['right', 'left']) {
      bones[side].getWorldPosition(p);
      out[side].push(last[side] ? p.distanceTo(last[side]) * fps : 0);
      last[side] = p.clone();
    }
  }
  out.right[0] = out.right[1] ?? 0;
  out.left[0] = out.left[1] ?? 0;
  return out;
}

async function main() {
  if (location.protocol === 'file:') return; // index.html explains
  const params = new URLSearchParams(location.search);
  const view = setupScene($('view'), params);
  const { renderer, scene, camera, controls, resize } = view;
  // coverbal serve's page: the avatar follows a live agent (live.js).
  if (window.coverbalLive) return live(view, hooks, fail, message);

  let gltf;
  try {
    const buffer = await (await fetchOk('animation.glb')).arrayBuffer();
    gltf = await new GLTFLoader().parseAsync(buffer, '');
  } catch (e) {
    fail(`Cannot load animation.glb (${e.message}).`);
    return;
  }
  let timeline = {};
  try {
    timeline = await (await fetchOk('timeline.json')).json();
  } catch (e) {
    console.warn(`coverbal viewer: no timeline (${e.message})`);
  }
  const avatar = gltf.scene;
  avatar.traverse((o) => {
    if (o.isSkinnedMesh || o.isMesh) o.frustumCulled = false; // the bind-pose bounds do not hold once arms move
  });
  scene.add(avatar);

  const clip = gltf.animations[0];
  const mixer = new THREE.AnimationMixer(avatar);
  if (clip) {
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  const duration = Math.max(timeline.duration || 0, clip ? clip.duration : 0);

  const tl = new Timeline($('timeline'), timeline, duration);
  const fps = timeline.fps || 60;
  if (timeline.wrist_speed && timeline.wrist_speed.right) tl.setWristSpeed(timeline.wrist_speed);
  else if (clip) tl.setWristSpeed(wristSpeedFromClip(mixer, avatar, duration, fps));

  const audio = new Audio();
  let audioOk = false;
  audio.preload = 'auto';
  // Play pressed before the audio was ready: the sound joins in at the current time once it can.
  let startAudio = () => {};
  audio.addEventListener('canplay', () => {
    const first = !audioOk;
    audioOk = true;
    if (first) startAudio();
  });
  audio.addEventListener('error', () => console.warn('coverbal viewer: no speech.wav; playing without sound'));
  audio.src = 'speech.wav';

  // The clock: while playing, time runs from (t0 at wall time w0) at `speed`; the audio follows it.
  const st = { t: 0, playing: false, speed: 1, t0: 0, w0: 0 };
  const requested = parseFloat(params.get('t'));
  st.t = Number.isFinite(requested) ? Math.min(Math.max(requested, 0), duration) : 0;

  const playButton = $('play'), scrub = $('scrub'), clock = $('clock'), speedSelect = $('speed');
  scrub.max = String(duration);
  scrub.step = String(Math.max(duration / 2000, 0.001));

  startAudio = () => {
    if (!st.playing) return;
    audio.playbackRate = st.speed;
    audio.currentTime = Math.min(st.t, audio.duration || st.t);
    audio.play().catch((e) => console.warn(`coverbal viewer: audio did not start (${e.message})`));
  };

  function setPlaying(on) {
    if (on && st.t >= duration - 1e-3) st.t = 0;
    st.playing = on;
    st.t0 = st.t;
    st.w0 = performance.now();
    playButton.innerHTML = on ? '&#10074;&#10074;' : '&#9654;';
    playButton.setAttribute('aria-label', on ? 'Pause' : 'Play');
    if (on && audioOk) {
      startAudio();
    } else {
      audio.pause();
    }
  }
  function seek(t) {
    st.t = Math.min(Math.max(t, 0), duration);
    st.t0 = st.t;
    st.w0 = performance.now();
    if (st.playing && audioOk) audio.currentTime = Math.min(st.t, audio.duration || st.t);
  }

  playButton.addEventListener('click', () => setPlaying(!st.playing));
  scrub.addEventListener('input', () => {
    if (st.playing) setPlaying(false);
    seek(parseFloat(scrub.value));
  });
  speedSelect.addEventListener('change', () => {
    st.speed = parseFloat(speedSelect.value);
    seek(st.t);
    audio.playbackRate = st.speed;
  });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLSelectElement) return;
    if (e.code === 'Space') {
      setPlaying(!st.playing);
      e.preventDefault();
    } else if (e.code === 'ArrowRight' || e.code === 'ArrowLeft') {
      if (st.playing) setPlaying(false);
      seek(st.t + (e.code === 'ArrowRight' ? 1 : -1) / fps);
    }
  });
  const tlCanvas = $('timeline');
  let dragging = false;
  const scrubTo = (e) => {
    const rect = tlCanvas.getBoundingClientRect();
    seek(tl.timeAt(e.clientX - rect.left));
  };
  tlCanvas.addEventListener('pointerdown', (e) => {
    dragging = true;
    if (st.playing) setPlaying(false);
    tlCanvas.setPointerCapture(e.pointerId);
    scrubTo(e);
  });
  tlCanvas.addEventListener('pointermove', (e) => dragging && scrubTo(e));
  tlCanvas.addEventListener('pointerup', () => (dragging = false));

  // Draw only when something changed: the time, the camera, the window.
  let dirty = true;
  controls.addEventListener('change', () => (dirty = true));
  window.addEventListener('resize', () => (dirty = true));
  let lastDrawn = -1;

  function render() {
    dirty = false;
    lastDrawn = st.t;
    resize();
    mixer.setTime(st.t);
    controls.update();
    renderer.render(scene, camera);
    tl.draw(st.t);
    scrub.value = String(st.t);
    clock.textContent = `${st.t.toFixed(2)} / ${duration.toFixed(2)} s`;
  }

  function frame() {
    if (st.playing) {
      st.t = st.t0 + ((performance.now() - st.w0) / 1000) * st.speed;
      if (st.t >= duration) {
        st.t = duration;
        setPlaying(false);
      } else if (audioOk && !audio.paused && !audio.ended && Math.abs(audio.currentTime - st.t) > 0.08) {
        audio.currentTime = st.t; // keep the sound with the picture
      }
    }
    if (dirty || st.t !== lastDrawn) render();
    requestAnimationFrame(frame);
  }

  // Hooks for tests and tools: the current time, seeking, and where a joint appears on the page.
  Object.assign(hooks, {
    duration,
    time: () => st.t,
    seek: (t) => {
      seek(t);
      render();
    },
    play: setPlaying,
    // Where a point given in a joint's frame (metres; default its origin) appears on the page.
    jointOnPage(name, offset = [0, 0, 0]) {
      const bone = avatar.getObjectByName(name);
      if (!bone) return null;
      avatar.updateMatrixWorld(true);
      const p = bone.localToWorld(new THREE.Vector3(...offset)).project(camera);
      const rect = renderer.domElement.getBoundingClientRect();
      return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
    },
    viewRect() {
      const r = renderer.domElement.getBoundingClientRect();
      return { x: r.left, y: r.top, width: r.width, height: r.height };
    },
  });

  message.style.display = 'none';
  render();
  hooks.ready = true;
  document.documentElement.dataset.ready = 'true';
  requestAnimationFrame(frame);
}

main().catch((e) => fail(`The viewer failed: ${e.message}`));
