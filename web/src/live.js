// The viewer's live mode (coverbal serve's page, docs/serve.md): the avatar of /avatar.glb animated from
// an agent's /stream — every frame's joint rotations, root translation and face weights — its speech played
// through WebAudio at the agent's clock, and a box to send BML or MURML to the agent's /bml with the
// feedback logged as it arrives.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const kLatency = 0.12; // seconds the picture and the sound are behind the agent, to hide the network's jitter

const kExample = `<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="s1"><text>Hello, I am performing <sync id="now"/> live for you.</text></speech>
  <gesture id="g1" lexeme="BEAT" mode="RIGHT_HAND" stroke="s1:now"/>
  <head id="h1" lexeme="NOD" start="s1:end"/>
</bml>`;

function panel() {
  for (const id of ['controls', 'timeline']) document.getElementById(id).style.display = 'none';
  const box = document.createElement('div');
  box.id = 'live';
  box.style.cssText = 'display:flex;gap:10px;padding:8px 12px;background:#1b1e24;height:210px';
  box.innerHTML = `
    <div style="flex:1 1 50%;display:flex;flex-direction:column;gap:6px">
      <textarea id="block" spellcheck="false" style="flex:1;background:#15181d;color:#d8dde6;border:1px solid #4a5261;font:12px monospace"></textarea>
      <div><button id="send" style="height:28px;padding:0 14px">Send</button> <span id="agent">connecting…</span></div>
    </div>
    <div id="feedback" style="flex:1 1 50%;overflow:auto;font:11px monospace;white-space:pre;background:#15181d;border:1px solid #4a5261;padding:4px"></div>`;
  document.body.appendChild(box);
  document.getElementById('block').value = kExample;
  return box;
}

export async function live({ renderer, scene, camera, controls, resize }, hooks, fail, message) {
  panel();
  const log = document.getElementById('feedback');
  const state = { agent: 0, frames: 0, feedback: [], audioChunks: 0, offset: null };
  hooks.live = state;

  let gltf;
  try {
    const r = await fetch('avatar.glb');
    if (!r.ok) throw new Error(`HTTP ${r.status}`);
    gltf = await new GLTFLoader().parseAsync(await r.arrayBuffer(), '');
  } catch (e) {
    fail(`Cannot load avatar.glb (${e.message}).`);
    return;
  }
  const avatar = gltf.scene;
  avatar.traverse((o) => {
    if (o.isMesh) o.frustumCulled = false;
  });
  scene.add(avatar);
  const morphs = [];
  avatar.traverse((o) => {
    if (o.morphTargetDictionary) morphs.push(o);
  });

  // Frames wait in `pending` until the audio clock reaches them (kLatency behind the agent), so that the
  // lips meet the sound; until the audio runs (a click starts it), the latest frame is shown at once.
  let joints = [], faces = [], rootRest = null, pending = [];
  const audio = new (window.AudioContext || window.webkitAudioContext)();
  const sources = [];
  const host = location.host;
  const bml = new WebSocket(`ws://${host}/bml`);
  const agentLabel = document.getElementById('agent');
  bml.onclose = (e) => (agentLabel.textContent = `disconnected (${e.code}${e.reason ? ` ${e.reason}` : ''})`);
  bml.onmessage = (e) => {
    const hello = e.data.match(/^<coverbal:agent [^>]*id="(\d+)"[^>]*stream="([^"]+)"/);
    if (hello) {
      state.agent = Number(hello[1]);
      agentLabel.textContent = `agent ${state.agent}`;
      follow(hello[2]);
      return;
    }
    state.feedback.push(e.data);
    const line = document.createElement('div');
    line.textContent = e.data.length > 160 ? `${e.data.slice(0, 160)}…` : e.data;
    if (e.data.startsWith('<warningFeedback')) line.style.color = '#f3c6a0';
    log.appendChild(line);
    log.scrollTop = log.scrollHeight;
  };
  document.getElementById('send').onclick = () => {
    audio.resume();
    bml.send(document.getElementById('block').value);
  };

  // The agent's clock to the audio clock: fixed by the first frame once the audio runs, kLatency behind.
  const toAudio = (t) => t + state.offset;
  const agentNow = () => audio.currentTime - state.offset;

  function follow(path) {
    const stream = new WebSocket(`ws://${host}${path}`);
    stream.binaryType = 'arraybuffer';
    stream.onmessage = (e) => {
      if (typeof e.data === 'string') {
        const h = JSON.parse(e.data);
        joints = h.joints.map((n) => avatar.getObjectByName(n) || null);
        faces = h.face.map((n) => morphs.map((m) => [m, m.morphTargetDictionary[n]]).filter(([, i]) => i !== undefined));
        rootRest = joints[0] ? joints[0].position.clone() : null;
        return;
      }
      const v = new DataView(e.data);
      const type = v.getUint8(0), time = v.getFloat64(4, true);
      if (type === 1) {
        if (state.offset === null && audio.state === 'running') state.offset = audio.currentTime - time + kLatency;
        pending.push({ time, data: e.data });
        if (state.offset === null || pending.length > 600) pending = pending.slice(-1);
        state.frames++;
        state.time = time;
      } else if (type === 2 && state.offset !== null) {
        const rate = v.getUint32(12, true), n = v.getUint32(16, true);
        const buffer = audio.createBuffer(1, n, rate);
        const pcm = new Int16Array(e.data.slice(20, 20 + 2 * n));
        const channel = buffer.getChannelData(0);
        for (let k = 0; k < n; k++) channel[k] = pcm[k] / 32768;
        const source = audio.createBufferSource();
        source.buffer = buffer;
        source.connect(audio.destination);
        source.start(Math.max(audio.currentTime, toAudio(time)));
        source.onended = () => sources.splice(sources.indexOf(source), 1);
        sources.push(source);
        state.audioChunks++;
      } else if (type === 3 && state.offset !== null) {
        for (const s of sources) s.stop(Math.max(audio.currentTime, toAudio(time)));
      }
    };
  }

  // The latest frame on the avatar (frames come at the agent's rate; drawing follows the display's).
  function apply(buffer) {
    const v = new DataView(buffer);
    const nj = v.getUint32(12, true), nf = v.getUint32(16, true);
    let at = 20;
    for (let j = 0; j < nj; j++, at += 16) {
      const bone = joints[j];
      if (bone) bone.quaternion.set(v.getFloat32(at + 4, true), v.getFloat32(at + 8, true), v.getFloat32(at + 12, true), v.getFloat32(at, true));
    }
    if (rootRest && joints[0]) {
      joints[0].position.set(rootRest.x + v.getFloat32(at, true), rootRest.y + v.getFloat32(at + 4, true), rootRest.z + v.getFloat32(at + 8, true));
    }
    at += 12;
    for (let f = 0; f < nf; f++, at += 4) {
      const w = v.getFloat32(at, true);
      for (const [mesh, i] of faces[f] || []) mesh.morphTargetInfluences[i] = w;
    }
  }

  function frame() {
    // The last frame that is due (all of them while the audio does not run).
    let due = -1;
    const now = state.offset === null ? Infinity : agentNow();
    while (due + 1 < pending.length && pending[due + 1].time <= now) due++;
    if (due >= 0) {
      apply(pending[due].data);
      pending = pending.slice(due + 1);
    }
    resize();
    controls.update();
    renderer.render(scene, camera);
    requestAnimationFrame(frame);
  }
  message.style.display = 'none';
  hooks.ready = true;
  document.documentElement.dataset.ready = 'true';
  requestAnimationFrame(frame);
}
