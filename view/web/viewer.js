// gaitforge-view's page: draws the scene messages of its WebSocket with three.js (field frame:
// x along the field, y across, z up; metres). Its state is kept in window.gaitforgeState and
// written into #state and the title, so that tests and scripts can read what it shows.
'use strict';

(function () {
  const TEAM_COLOUR = { left: 0x2f6bff, right: 0xff3b2f };
  const LIMB_COLOUR = 0xd8d8d8;
  const FIELD_COLOUR = 0x2e8b3a;
  const RECONNECT_MS = 1000;
  const FOLLOW_DISTANCE_M = 2.5;  // the camera's distance from a robot it starts following

  const state = {
    webgl: false, socket: false, live: null, connected: false, message: 'connecting',
    frame: -1, line: null, lines: 0, playing: false, speed: 1, time: 0, playMode: null,
    scoreLeft: 0, scoreRight: 0, teamLeft: '', teamRight: '',
    field: null, ball: null, robots: [], rendered: 0, follow: null, width: 0, height: 0,
    overlay: null, fitness: null, run: null,
  };
  // ?follow=left+7 follows that robot from the start (a link to one robot, and the browser test).
  state.follow = new URLSearchParams(location.search).get('follow') || null;
  window.gaitforgeState = state;

  // --- three.js set-up ---
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    state.webgl = true;
  } catch (e) {
    state.message = 'WebGL is not available: ' + e.message;
    document.getElementById('banner').hidden = false;
    document.getElementById('banner').textContent = state.message;
    document.getElementById('state').textContent = JSON.stringify(state);
    document.title = 'gaitforge-view: no WebGL';
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.body.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1b2a1b);
  const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.05, 400);
  camera.up.set(0, 0, 1);
  camera.position.set(0, -24, 18);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0, 0);
  controls.maxPolarAngle = Math.PI * 0.49;
  controls.update();

  scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(-10, -12, 25);
  scene.add(sun);

  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  // --- field: turf, lines, goals, from the frame's FieldLength etc. ---
  let fieldGroup = null;
  let fieldKey = '';
  function lineBox(group, x, y, w, h) {
    const mesh = new THREE.Mesh(new THREE.PlaneBufferGeometry(w, h), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    mesh.position.set(x, y, 0.002);
    group.add(mesh);
  }
  function buildField(f) {
    const L = f.FieldLength || 30, W = f.FieldWidth || 20;
    const gw = f.GoalWidth || 2.1, gd = f.GoalDepth || 0.6, gh = f.GoalHeight || 0.8;
    const key = [L, W, gw, gd, gh].join(',');
    if (key === fieldKey) return;
    fieldKey = key;
    if (fieldGroup) scene.remove(fieldGroup);
    fieldGroup = new THREE.Group();
    const turf = new THREE.Mesh(new THREE.PlaneBufferGeometry(L + 2, W + 2),
      new THREE.MeshLambertMaterial({ color: FIELD_COLOUR }));
    fieldGroup.add(turf);
    const lw = 0.05;
    lineBox(fieldGroup, 0, W / 2, L, lw);
    lineBox(fieldGroup, 0, -W / 2, L, lw);
    lineBox(fieldGroup, L / 2, 0, lw, W);
    lineBox(fieldGroup, -L / 2, 0, lw, W);
    lineBox(fieldGroup, 0, 0, lw, W);
    const circle = new THREE.Mesh(new THREE.RingBufferGeometry(2 - lw / 2, 2 + lw / 2, 64),
      new THREE.MeshBasicMaterial({ color: 0xffffff }));
    circle.position.z = 0.002;
    fieldGroup.add(circle);
    // Penalty areas of the 0.7.3 field: 1.8 m deep, 3.9 m wide.
    for (const side of [-1, 1]) {
      const x = side * (L / 2 - 1.8);
      lineBox(fieldGroup, x, 0, lw, 3.9);
      lineBox(fieldGroup, side * (L / 2 - 0.9), 3.9 / 2, 1.8, lw);
      lineBox(fieldGroup, side * (L / 2 - 0.9), -3.9 / 2, 1.8, lw);
      const goal = new THREE.Group();
      const post = new THREE.MeshLambertMaterial({ color: side < 0 ? 0xffe040 : 0x40a0ff });
      const r = 0.05;
      for (const y of [-gw / 2, gw / 2]) {
        const p = new THREE.Mesh(new THREE.BoxBufferGeometry(r, r, gh), post);
        p.position.set(side * L / 2, y, gh / 2);
        goal.add(p);
      }
      const bar = new THREE.Mesh(new THREE.BoxBufferGeometry(r, gw, r), post);
      bar.position.set(side * L / 2, 0, gh);
      goal.add(bar);
      const net = new THREE.Mesh(new THREE.BoxBufferGeometry(gd, gw, gh),
        new THREE.MeshLambertMaterial({ color: 0xffffff, transparent: true, opacity: 0.18 }));
      net.position.set(side * (L / 2 + gd / 2), 0, gh / 2);
      goal.add(net);
      fieldGroup.add(goal);
    }
    scene.add(fieldGroup);
    state.field = { length: L, width: W, goalWidth: gw };
  }
  buildField({});

  // --- ball ---
  const ball = new THREE.Mesh(new THREE.SphereBufferGeometry(1, 20, 14), new THREE.MeshLambertMaterial({ color: 0xffffff }));
  ball.scale.setScalar(0.042);
  ball.visible = false;
  scene.add(ball);

  // --- robots: one mesh per body the page knows (hello.bodies), posed in the field frame ---
  let bodyShapes = [];
  const robots = new Map();  // "left 3" -> { parts: [Mesh], label: Sprite, torso: Vector3 }
  const limbMaterial = new THREE.MeshLambertMaterial({ color: LIMB_COLOUR });
  const teamMaterial = { left: new THREE.MeshLambertMaterial({ color: TEAM_COLOUR.left }),
    right: new THREE.MeshLambertMaterial({ color: TEAM_COLOUR.right }) };
  const unknownShape = { name: '?', shape: 'box', size: [0.05, 0.05, 0.05] };

  function partGeometry(shape) {
    if (shape.shape === 'sphere') return new THREE.SphereBufferGeometry(shape.size[0], 16, 12);
    return new THREE.BoxBufferGeometry(shape.size[0], shape.size[1], shape.size[2]);
  }
  function numberSprite(text, colour) {
    const canvas = document.createElement('canvas');
    canvas.width = 64; canvas.height = 64;
    const g = canvas.getContext('2d');
    g.fillStyle = '#' + colour.toString(16).padStart(6, '0');
    g.beginPath(); g.arc(32, 32, 30, 0, 2 * Math.PI); g.fill();
    g.fillStyle = '#ffffff'; g.font = 'bold 38px sans-serif'; g.textAlign = 'center'; g.textBaseline = 'middle';
    g.fillText(text, 32, 34);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
    sprite.scale.set(0.3, 0.3, 1);
    return sprite;
  }
  function robotFor(side, unum) {
    const key = side + ' ' + unum;
    let robot = robots.get(key);
    if (!robot) {
      robot = { key: key, side: side, unum: unum, parts: [], label: numberSprite(String(unum), TEAM_COLOUR[side]),
        torso: new THREE.Vector3() };
      scene.add(robot.label);
      robots.set(key, robot);
      const option = document.createElement('option');
      option.value = key;
      option.textContent = (side === 'left' ? 'L' : 'R') + unum;
      option.selected = key === state.follow;
      document.getElementById('follow').appendChild(option);
    }
    return robot;
  }
  function removeRobot(robot) {
    for (const part of robot.parts) scene.remove(part);
    scene.remove(robot.label);
    robots.delete(robot.key);
    for (const option of document.getElementById('follow').options) {
      if (option.value === robot.key) option.remove();
    }
  }
  function updateRobots(list) {
    const seen = new Set();
    for (const r of list) {
      const robot = robotFor(r.side, r.unum);
      seen.add(robot.key);
      for (let i = 0; i < r.parts.length; ++i) {
        const p = r.parts[i];
        let mesh = robot.parts[i];
        if (!mesh || mesh.userData.body !== p[0]) {
          if (mesh) scene.remove(mesh);
          const shape = bodyShapes[p[0]] || unknownShape;
          const torso = shape.name === 'naobody';
          mesh = new THREE.Mesh(partGeometry(shape), torso ? teamMaterial[r.side] : limbMaterial);
          mesh.userData.body = p[0];
          mesh.userData.torso = torso;
          robot.parts[i] = mesh;
          scene.add(mesh);
        }
        mesh.position.set(p[1], p[2], p[3]);
        mesh.quaternion.set(p[4], p[5], p[6], p[7]);
        if (mesh.userData.torso) robot.torso.set(p[1], p[2], p[3]);
      }
      for (let i = r.parts.length; i < robot.parts.length; ++i) scene.remove(robot.parts[i]);
      robot.parts.length = r.parts.length;
      robot.label.position.set(robot.torso.x, robot.torso.y, robot.torso.z + 0.45);
    }
    for (const robot of Array.from(robots.values())) {
      if (!seen.has(robot.key)) removeRobot(robot);
    }
  }

  // --- trial overlays: the trace's centre-of-mass path, foot placements, ZMP and CoP, drawn
  // on the ground up to the scene's game time (the trace's gt_time_s) ---
  const OVERLAY_Z = 0.006;  // just above the field lines
  const OVERLAY_COLOUR = { com: 0xffd000, zmp: 0xff00ff, cop: 0x00e5ff, left: 0x4090ff, right: 0xff6050 };
  let overlay = null;  // { time, paths: {com, zmp, cop}, markers, footprints, placements }
  let overlayGroup = null;
  let markerOrder = 0;  // markers drawn in the order made: CoM, ZMP, CoP on top
  // The [x, y] of sample i of a flat array with `stride` numbers per sample; a sample the trace
  // does not know (null) takes the last known one.
  function groundPoints(flat, stride) {
    const points = new Float32Array(flat.length / stride * 3);
    let x = 0, y = 0;
    for (let i = 0; i * stride < flat.length; ++i) {
      if (flat[i * stride] !== null && flat[i * stride + 1] !== null) { x = flat[i * stride]; y = flat[i * stride + 1]; }
      points.set([x, y, OVERLAY_Z], i * 3);
    }
    return points;
  }
  function overlayPath(points, colour) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
    const whole = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.3 }));
    const walked = new THREE.Line(geometry.clone(), new THREE.LineBasicMaterial({ color: colour }));
    // The markers show through the robot standing on them.
    const marker = new THREE.Mesh(new THREE.CircleBufferGeometry(0.035, 24),
      new THREE.MeshBasicMaterial({ color: colour, depthTest: false }));
    marker.position.z = OVERLAY_Z + 0.001;
    marker.renderOrder = ++markerOrder;
    overlayGroup.add(whole, walked, marker);
    return { points: points, walked: walked, marker: marker };
  }
  function buildOverlay(t) {
    if (overlayGroup) scene.remove(overlayGroup);
    overlay = null;
    overlayGroup = new THREE.Group();
    scene.add(overlayGroup);
    if (!t || t.time.length === 0) return;
    const foot = bodyShapes.find(b => b.name === 'lfoot') || { size: [0.16, 0.08, 0.02] };
    const footprints = t.placements.map(p => {
      const mesh = new THREE.Mesh(new THREE.PlaneBufferGeometry(foot.size[0], foot.size[1]),
        new THREE.MeshBasicMaterial({ color: p[0] ? OVERLAY_COLOUR.left : OVERLAY_COLOUR.right, transparent: true }));
      mesh.position.set(p[3], p[4], OVERLAY_Z - 0.001);
      mesh.rotation.z = p[5] * Math.PI / 180;
      overlayGroup.add(mesh);
      return mesh;
    });
    const paths = { com: overlayPath(groundPoints(t.com, 3), OVERLAY_COLOUR.com) };
    if (t.zmp) paths.zmp = overlayPath(groundPoints(t.zmp, 2), OVERLAY_COLOUR.zmp);
    if (t.cop) paths.cop = overlayPath(groundPoints(t.cop, 2), OVERLAY_COLOUR.cop);
    overlay = { trace: t, paths: paths, footprints: footprints, index: -1 };
  }
  // The last trace row at or before game time `time` (-1 before the first).
  function traceIndex(times, time) {
    let low = 0, high = times.length;
    while (low < high) {
      const mid = (low + high) >> 1;
      if (times[mid] <= time + 1e-6) low = mid + 1; else high = mid;
    }
    return low - 1;
  }
  function updateOverlay(time) {
    if (!overlay) return;
    const t = overlay.trace;
    const index = traceIndex(t.time, time);
    overlay.index = index;
    overlayGroup.visible = true;
    for (const path of Object.values(overlay.paths)) {
      path.walked.geometry.setDrawRange(0, index + 1);
      path.marker.visible = index >= 0;
      if (index >= 0) path.marker.position.set(path.points[index * 3], path.points[index * 3 + 1], OVERLAY_Z + 0.001);
    }
    t.placements.forEach((p, i) => {
      const mesh = overlay.footprints[i];
      mesh.visible = index >= 0 && p[1] <= t.time[index];
      mesh.material.opacity = index >= 0 && p[2] >= t.time[index] ? 0.9 : 0.45;  // the feet down now
    });
    const margin = t.supportMargin && index >= 0 ? t.supportMargin[index] : null;
    $('trace-now').textContent = index < 0 ? 'trace: before its first row' :
      'trace row ' + (index + 1) + ' / ' + t.time.length + ', t ' + t.time[index].toFixed(2) + ' s' +
      (margin === null ? '' : ', support margin ' + (margin * 100).toFixed(1) + ' cm');
  }
  function showFitness(f) {
    const table = $('fitness');
    table.textContent = '';
    if (!f) return;
    for (const [name, value, boolean] of f.terms) {
      const row = table.insertRow();
      row.insertCell().textContent = name;
      row.insertCell().textContent = boolean ? (value ? 'true' : 'false') : String(Math.round(value * 1e4) / 1e4);
    }
  }
  function showRun(run) {
    const select = $('generation');
    select.textContent = '';
    if (!run) return;
    for (const [generation, best, kept] of run.generations) {
      const option = document.createElement('option');
      option.value = String(generation);
      option.textContent = 'generation ' + generation + (best === null ? '' : ', best ' + best.toFixed(3)) + (kept ? '' : ' (no log)');
      option.disabled = !kept;
      option.selected = generation === run.open;
      select.appendChild(option);
    }
  }

  // --- HUD and log player ---
  const $ = id => document.getElementById(id);
  function clock(t) {
    const m = Math.floor(t / 60);
    const s = t - 60 * m;
    return m + ':' + (s < 10 ? '0' : '') + s.toFixed(1);
  }
  function showStatus() {
    const el = $('status');
    el.textContent = state.socket ? state.message : 'viewer not reachable; reconnecting';
    el.className = state.socket && state.connected ? 'good' : 'bad';
    const banner = $('banner');
    const down = !state.socket || (state.live && !state.connected);
    banner.hidden = !down;
    if (down) banner.textContent = state.socket ? 'server not connected: ' + state.message : 'viewer not reachable; reconnecting';
  }
  let seeking = false;
  $('play').onclick = () => send(state.playing ? 'pause' : 'play');
  $('back').onclick = () => send('step -1');
  $('forward').onclick = () => send('step 1');
  $('speed').onchange = e => send('speed ' + e.target.value);
  $('seek').oninput = () => { seeking = true; };
  $('seek').onchange = e => { seeking = false; send('seek ' + e.target.value); };
  $('follow').onchange = e => { state.follow = e.target.value || null; };
  $('generation').onchange = e => send('open ' + e.target.value);
  window.addEventListener('keydown', e => {
    if (e.code === 'Space' && state.live === false) { send(state.playing ? 'pause' : 'play'); e.preventDefault(); }
  });

  // --- messages ---
  function onHello(m) {
    bodyShapes = m.bodies;
    state.live = m.source === 'live';
    $('player').hidden = state.live;
  }
  function onOverlay(m) {
    buildOverlay(m.trace);
    showFitness(m.fitness);
    showRun(m.run);
    state.overlay = m.trace ? { file: m.trace.file, rows: m.trace.time.length, placements: m.trace.placements.length,
      zmp: !!m.trace.zmp, cop: !!m.trace.cop, index: -1 } : null;
    state.fitness = m.fitness ? Object.fromEntries(m.fitness.terms.map(([name, value]) => [name, value])) : null;
    state.run = m.run ? { open: m.run.open, generations: m.run.generations.length } : null;
    $('trace-now').textContent = '';
    $('overlay-panel').hidden = !m.trace && !m.fitness && !m.run;
    $('run').hidden = !m.run;
    if (lastScene) updateOverlay(lastScene.time);
  }
  function onStatus(m) {
    state.live = m.live;
    state.connected = m.connected;
    state.message = m.message || (m.connected ? 'connected' : 'not connected');
    if (!m.live) {
      state.lines = m.lines;
      state.playing = m.playing;
      state.speed = m.speed;
      $('play').textContent = m.playing ? 'pause' : 'play';
      $('seek').max = Math.max(0, m.lines - 1);
      $('speed').value = String(m.speed);
    }
    showStatus();
  }
  let lastScene = null;
  function onScene(m) {
    lastScene = m;
    updateOverlay(m.time);
    state.frame = m.frame;
    state.line = m.line === undefined ? null : m.line;
    state.time = m.time;
    state.playMode = m.playMode;
    state.scoreLeft = m.scoreLeft === null ? state.scoreLeft : m.scoreLeft;
    state.scoreRight = m.scoreRight === null ? state.scoreRight : m.scoreRight;
    state.teamLeft = m.teamLeft;
    state.teamRight = m.teamRight;
    buildField(m.field);
    if (m.ball) {
      ball.visible = true;
      ball.position.set(m.ball[0], m.ball[1], m.ball[2]);
      ball.scale.setScalar(m.field.BallRadius || 0.042);
    } else {
      ball.visible = false;
    }
    updateRobots(m.robots);
    $('team-left').textContent = m.teamLeft || 'Left';
    $('team-right').textContent = m.teamRight || 'Right';
    $('score-left').textContent = state.scoreLeft;
    $('score-right').textContent = state.scoreRight;
    $('clock').textContent = clock(m.time);
    $('play-mode').textContent = m.playMode || '-';
    if (state.line !== null) {
      if (!seeking) $('seek').value = state.line;
      $('position').textContent = 'line ' + (state.line + 1) + ' / ' + state.lines + '  t ' + m.time.toFixed(2) + ' s';
    }
  }

  let socket = null;
  function send(text) {
    if (socket && socket.readyState === WebSocket.OPEN) socket.send(text);
  }
  function connect() {
    socket = new WebSocket((location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws');
    socket.onopen = () => { state.socket = true; showStatus(); };
    socket.onmessage = e => {
      const m = JSON.parse(e.data);
      if (m.type === 'hello') onHello(m);
      else if (m.type === 'overlay') onOverlay(m);
      else if (m.type === 'status') onStatus(m);
      else if (m.type === 'scene') onScene(m);
    };
    socket.onclose = () => {
      state.socket = false;
      showStatus();
      setTimeout(connect, RECONNECT_MS);
    };
  }
  connect();

  // --- drawing; the state on screen is published after every frame drawn ---
  const projected = new THREE.Vector3();
  function screenOf(v) {
    projected.copy(v).project(camera);
    if (projected.z > 1) return null;
    return [Math.round((projected.x + 1) / 2 * window.innerWidth), Math.round((1 - projected.y) / 2 * window.innerHeight)];
  }
  let lastTorso = null;
  function publishState() {
    state.width = window.innerWidth;
    state.height = window.innerHeight;
    state.robots = Array.from(robots.values()).map(r => ({ side: r.side, unum: r.unum,
      position: [r.torso.x, r.torso.y, r.torso.z], screen: screenOf(r.torso) }));
    if (overlay && state.overlay) {
      const at = overlay.index;
      state.overlay.index = at;
      state.overlay.time = at >= 0 ? overlay.trace.time[at] : null;
      for (const [name, path] of Object.entries(overlay.paths)) {
        state.overlay[name + 'Screen'] = at >= 0 ? screenOf(path.marker.position) : null;
      }
      state.overlay.footprintsShown = overlay.footprints.filter(f => f.visible).length;
    }
    state.ball = ball.visible ? { position: [ball.position.x, ball.position.y, ball.position.z], screen: screenOf(ball.position) } : null;
    const text = JSON.stringify(state);
    document.getElementById('state').textContent = text;
    document.title = 'gaitforge-view: ' + (state.connected ? 'connected' : 'not connected') + ', ' +
      state.robots.length + ' robots, frame ' + state.frame;
  }
  function animate() {
    requestAnimationFrame(animate);
    const followed = state.follow && robots.get(state.follow);
    if (followed) {
      // Close in on a robot newly followed, from the same direction; then keep the camera's
      // offset from its target while the target follows the robot.
      if (lastTorso) {
        camera.position.add(new THREE.Vector3().subVectors(followed.torso, lastTorso));
      } else {
        const direction = new THREE.Vector3().subVectors(camera.position, controls.target).normalize();
        camera.position.copy(followed.torso).addScaledVector(direction, FOLLOW_DISTANCE_M);
      }
      controls.target.copy(followed.torso);
      lastTorso = followed.torso.clone();
    } else {
      lastTorso = null;
    }
    controls.update();
    renderer.render(scene, camera);
    ++state.rendered;
    publishState();
  }
  animate();
})();
