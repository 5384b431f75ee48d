// taugait view: the page. Live, it follows the server's event stream (/events: the newest
// robot state, run progress and champion); in replay, it plays the timeline of /api/replay.
// window.taugait exposes what the browser tests read.
import './style.css';
import { RobotScene } from './scene.js';
import { JointPlot, ProgressPlot, WINDOW_S, showChampion } from './plots.js';

const $ = (id) => document.getElementById(id);

function fmt(v, digits) {
  return v === null || v === undefined ? '–' : v.toFixed(digits);
}

async function fetchJson(path) {
  const r = await fetch(path);
  if (!r.ok) throw new Error(`${path}: HTTP ${r.status}`);
  return r.json();
}

async function start() {
  const config = await fetchJson('/api/config');
  const urdf = await (await fetch('/robot.urdf')).text();
  const scene = new RobotScene($('scene'));
  const robot = scene.loadUrdf(urdf);
  const names = config.joint_names;
  const jointPlot = new JointPlot($('joint-plot'), $('joint-select'), names);
  const progressPlot = new ProgressPlot($('progress-plot'), $('run-id'));
  $('mode').textContent = config.mode === 'replay' ? `replay of ${config.replay_file}` : 'live';

  const api = {
    mode: config.mode,
    linkCount: Object.keys(robot.links).length,
    jointCount: Object.keys(robot.joints).length,
    movableJointCount: Object.values(robot.joints).filter((j) => j.jointType !== 'fixed').length,
    jointNames: names,
    lastState: null,        // the joint_state (live) or row (replay) the scene shows
    statesReceived: 0,
    sceneJointAngles: () => Object.fromEntries(names.map((n) => [n, robot.joints[n] ? robot.joints[n].angle : null])),
    scenePose: () => ({ position: robot.position.toArray(), orientation: robot.quaternion.toArray() }),
    frames: () => scene.frames,
    sceneInfo: () => scene.info(),
    ready: false,
  };
  window.taugait = api;

  const show = config.mode === 'replay' ? await startReplay(config, scene, jointPlot, api)
    : startLive(scene, jointPlot, progressPlot, api);
  // At most max_fps frames a second, each only when something changed.
  const minGap = 1000 / (config.max_fps || 30);
  let lastFrame = 0;
  const loop = (now) => {
    if (now - lastFrame >= minGap) {
      show();
      if (scene.render()) lastFrame = now;
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
  api.ready = true;
}

function startLive(scene, jointPlot, progressPlot, api) {
  let newest = null;
  let shown = null;
  const rate = { seq: null, time: 0, hz: null };
  const events = new EventSource('/events');
  events.addEventListener('state', (e) => {
    newest = JSON.parse(e.data);
    api.statesReceived++;
  });
  events.addEventListener('progress', (e) => {
    api.progress = JSON.parse(e.data);
    progressPlot.show(api.progress);
  });
  events.addEventListener('champion', (e) => {
    api.champion = JSON.parse(e.data);
    showChampion($('champion'), api.champion);
  });
  events.onerror = () => { $('owner').textContent = 'server unreachable, retrying'; };

  return () => {
    if (newest === shown || !newest) return;
    shown = newest;
    const js = shown.joint_state, odom = shown.odometry, cmd = shown.command;
    if (js) {
      scene.setJoints(api.jointNames, js.position);
      api.lastState = js;
      $('owner').textContent = js.source || '(unnamed)';
      $('seq').textContent = String(js.seq);
      const now = performance.now();
      if (rate.seq === null || js.seq < rate.seq) Object.assign(rate, { seq: js.seq, time: now });
      else if (now - rate.time > 1000) {
        rate.hz = ((js.seq - rate.seq) * 1000) / (now - rate.time);
        Object.assign(rate, { seq: js.seq, time: now });
      }
      $('rate').textContent = rate.hz === null ? '–' : `${rate.hz.toFixed(0)} Hz`;
      // Seconds since the first state shown (a new trial, whose clock goes back, starts again).
      if (rate.origin === undefined || js.stamp < rate.lastStamp) rate.origin = js.stamp;
      rate.lastStamp = js.stamp;
      const t = js.stamp - rate.origin;
      const j = jointPlot.joint;
      jointPlot.push(t, cmd ? cmd.position[j] : null, js.position[j]);
      jointPlot.draw();
    } else {
      $('owner').textContent = 'none yet';
    }
    if (odom) {
      scene.setBase(odom.position, odom.orientation);
      $('torso').textContent = `x ${fmt(odom.position[0], 3)} y ${fmt(odom.position[1], 3)} z ${fmt(odom.position[2], 3)} m` +
        (odom.torso_contact ? ' (torso on the ground)' : '');
    }
  };
}

function lastRowAtOrBefore(t, time) {
  let lo = 0, hi = t.length - 1;
  if (hi < 0 || time < t[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (t[mid] <= time) lo = mid; else hi = mid - 1;
  }
  return lo;
}

async function startReplay(config, scene, jointPlot, api) {
  const data = await fetchJson('/api/replay');
  const t = data.time;
  const duration = t.length ? t[t.length - 1] : 0;
  $('run-id').textContent = '(a replay has no run progress)';
  const controls = $('replay-controls');
  controls.hidden = false;
  const seek = $('seek'), play = $('play'), speed = $('speed');
  seek.max = String(duration);
  const base = data.base_position, orientation = data.base_orientation;

  const state = { time: t.length ? t[0] : 0, playing: true, speed: 1, last: performance.now(), row: -1 };
  play.addEventListener('click', () => {
    state.playing = !state.playing;
    play.textContent = state.playing ? 'Pause' : 'Play';
  });
  speed.addEventListener('change', () => { state.speed = Number(speed.value); });
  seek.addEventListener('input', () => { api.seek(Number(seek.value)); });

  api.duration = duration;
  api.rows = t.length;
  api.seek = (time) => {
    state.time = Math.min(Math.max(time, 0), duration);
    state.row = -1;  // redraw even when the row is the same
    scene.clearTrail();  // (which also marks the scene for a redraw)
    if (base) for (let i = 0; i <= lastRowAtOrBefore(t, state.time); i += 4) scene.addTrailPoint(base[i]);
  };
  api.pause = () => { state.playing = false; play.textContent = 'Play'; };
  api.play = () => { state.playing = true; play.textContent = 'Pause'; };
  api.time = () => state.time;

  return () => {
    const now = performance.now();
    if (state.playing) {
      state.time += ((now - state.last) / 1000) * state.speed;
      if (state.time > duration) state.time = 0, scene.clearTrail();  // loop
    }
    state.last = now;
    const row = lastRowAtOrBefore(t, state.time);
    if (row === state.row) return;
    state.row = row;
    scene.setJoints(api.jointNames, data.position[row]);
    if (base) scene.setBase(base[row], orientation ? orientation[row] : [0, 0, 0, 1]);
    api.lastState = { row, time: t[row], position: data.position[row] };
    $('owner').textContent = data.sources[data.source[row]];
    seek.value = String(state.time);
    $('time').textContent = `${state.time.toFixed(2)} / ${duration.toFixed(2)} s`;
    $('seq').textContent = `row ${row}`;
    if (base) $('torso').textContent = `x ${fmt(base[row][0], 3)} y ${fmt(base[row][1], 3)} z ${fmt(base[row][2], 3)} m`;
    const j = jointPlot.joint;
    const first = lastRowAtOrBefore(t, t[row] - WINDOW_S);
    jointPlot.setWindow(t.slice(first, row + 1),
      data.command ? data.command.slice(first, row + 1).map((r) => r[j]) : [],
      data.position.slice(first, row + 1).map((r) => r[j]));
    jointPlot.draw();
  };
}

start().catch((e) => {
  document.body.insertAdjacentHTML('afterbegin', `<p class="error">taugait view: ${e.message}</p>`);
  window.taugait = { error: e.message, ready: false };
});
