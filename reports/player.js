// The 3D player of the report (reports/synthesis_player.py copies it beside index.html as
// player/player.js) and of `locoid view`'s page (reports/render_view.py inlines it): BVH figures
// side by side on a ground grid, on one clock in seconds whatever each file's frame rate. The
// first figure is the synthesized walk (orange), the others captures (blues). three.js, its
// BVHLoader and OrbitControls come from Debian's libjs-three, copied beside it or inlined, so the
// page needs no network. Each walk's data (its figures' BVH texts and placements) comes from
// LocoidPlayer.walkLoaded(NN, data): in the report from its own script player/walk-NN.js, loaded
// when the walk is chosen (a <script> element, because a page opened from file:// may not fetch
// files); in the view page from an inline script. Problems are shown in the status line.
(function () {
  "use strict";

  // Per figure: the synthesized walk first, then the captures in turn; left limbs darker.
  var WALK_LOOK = {colour: 0xd9661a, left: 0x8c3b06};
  var CAPTURE_LOOKS = [{colour: 0x3b78b8, left: 0x1d466f}, {colour: 0x2a9d8f, left: 0x15574f},
                       {colour: 0x7b5cc4, left: 0x45307a}];
  var SPACING_M = 1.5;  // between neighbouring figures, sideways
  var BONE_RADIUS_M = 0.022;
  var CAMERA_OFFSET = new THREE.Vector3(2.5, 1.4, 5.0);  // from two figures, metres
  var FOG_M = [12, 40];

  function look(index, count) {
    var colours = index === 0 ? WALK_LOOK : CAPTURE_LOOKS[(index - 1) % CAPTURE_LOOKS.length];
    return {colour: colours.colour, left: colours.left,
            lateral_m: ((count - 1) / 2 - index) * SPACING_M};  // the walk nearest the camera
  }

  // Farther back for more figures side by side, so that all of them stay in view.
  function distance(count) { return Math.max(1, ((count - 1) * SPACING_M + 1.5) / 4.5); }

  var state = {
    walks: {}, figures: [], t: 0, playing: true, speed: 1, duration: 0,
    framesDrawn: 0, ready: false, last: null
  };
  window.LocoidPlayer = state;

  function element(id) { return document.getElementById(id); }

  function status(text) { element("player-status").textContent = text; }

  function webglAvailable() {
    try {
      var probe = document.createElement("canvas");
      return !!(window.WebGLRenderingContext &&
                (probe.getContext("webgl") || probe.getContext("experimental-webgl")));
    } catch (e) {
      return false;
    }
  }

  // BVHLoader adds a joint's OFFSET to its position channels; locoid (and Bandai's files, whose
  // every joint has them) reads the channels as the translation itself: the OFFSET (the bone's
  // rest position, where the loader starts it) is taken out of the position track again of each
  // joint with position channels (`positioned`; the others' tracks hold the OFFSET alone).
  function asLocoidReadsIt(result, positioned) {
    var offsets = {};
    result.skeleton.bones.forEach(function (bone) { offsets[bone.name] = bone.position.clone(); });
    var mine = {};
    positioned.forEach(function (name) { mine[name] = true; });
    result.clip.tracks.forEach(function (track) {
      var name = /^\.bones\[(.*)\]\.position$/.exec(track.name);
      if (!name || !mine[name[1]]) return;
      var offset = offsets[name[1]];
      for (var i = 0; i < track.values.length; i += 3) {
        track.values[i] -= offset.x;
        track.values[i + 1] -= offset.y;
        track.values[i + 2] -= offset.z;
      }
    });
  }

  // One figure: the BVH's bones under a group placed by `placement` (synthesis_player.py): its
  // start moved to the origin (`shift`, in the file's units), scaled to metres, its heading
  // turned onto +x, and moved sideways; the bones are cylinders drawn between the joints, but
  // none to a `detached` joint (one that travels below a root that stays at the origin).
  function Figure(scene, text, placement, look) {
    var result = new THREE.BVHLoader().parse(text);
    asLocoidReadsIt(result, placement.positioned || []);
    var inner = new THREE.Group();
    inner.position.fromArray(placement.shift);
    inner.add(result.skeleton.bones[0]);
    var outer = new THREE.Group();
    outer.add(inner);
    outer.scale.setScalar(placement.scale);
    outer.rotation.y = placement.heading_rad;
    outer.position.z = look.lateral_m;
    scene.add(outer);
    this.group = outer;
    inner.skeleton = result.skeleton;  // the clip's tracks name .bones[NAME]
    this.mixer = new THREE.AnimationMixer(inner);
    this.action = this.mixer.clipAction(result.clip);
    this.action.play();
    this.duration = result.clip.duration;
    this.bones = [];
    var geometry = new THREE.CylinderBufferGeometry(BONE_RADIUS_M, BONE_RADIUS_M, 1, 8);
    var left = {};
    placement.left_joints.forEach(function (name) { left[name] = true; });
    var detached = {};
    (placement.detached || []).forEach(function (name) { detached[name] = true; });
    var self = this;
    this.root = result.skeleton.bones[0];
    result.skeleton.bones.forEach(function (bone) {
      if (detached[bone.name]) self.root = bone;  // the figure's travelling joint
      if (!(bone.parent && bone.parent.isBone) || detached[bone.name]) return;
      var side = left[bone.parent.name];  // a bone is drawn from its parent joint
      var material = new THREE.MeshLambertMaterial({color: side ? look.left : look.colour});
      var mesh = new THREE.Mesh(geometry, material);
      scene.add(mesh);
      self.bones.push({bone: bone, mesh: mesh});
    });
  }

  var UP = new THREE.Vector3(0, 1, 0);
  var a = new THREE.Vector3(), b = new THREE.Vector3(), d = new THREE.Vector3();

  // The pose at t seconds; a shorter file than the longest holds its last frame.
  Figure.prototype.pose = function (t) {
    this.action.time = Math.min(t, this.duration);
    this.mixer.update(0);
    this.group.updateMatrixWorld(true);
    this.bones.forEach(function (entry) {
      entry.bone.parent.getWorldPosition(a);
      entry.bone.getWorldPosition(b);
      d.subVectors(b, a);
      var length = d.length();
      entry.mesh.visible = length > 1e-6;
      if (!entry.mesh.visible) return;
      entry.mesh.position.addVectors(a, b).multiplyScalar(0.5);
      entry.mesh.quaternion.setFromUnitVectors(UP, d.divideScalar(length));
      entry.mesh.scale.set(1, length, 1);
    });
  };

  Figure.prototype.dispose = function (scene) {
    scene.remove(this.group);
    this.bones.forEach(function (entry) {
      scene.remove(entry.mesh);
      entry.mesh.material.dispose();
    });
  };

  // The ground: a 200 m square textured with 1 m squares. (GridHelper's long lines vanish near
  // the camera in SwiftShader, which clips lines that pass behind the eye badly; triangles are
  // clipped right.)
  function ground() {
    var tile = document.createElement("canvas");
    tile.width = tile.height = 64;
    var context = tile.getContext("2d");
    context.fillStyle = "#e9e9e9";
    context.fillRect(0, 0, 64, 64);
    context.strokeStyle = "#9a9a9a";
    context.lineWidth = 2;
    context.strokeRect(0, 0, 64, 64);
    var texture = new THREE.CanvasTexture(tile);
    texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
    texture.repeat.set(200, 200);
    var plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(200, 200),
                               new THREE.MeshBasicMaterial({map: texture}));
    plane.rotation.x = -Math.PI / 2;
    return plane;
  }

  function setup() {
    var canvas = element("player-canvas");
    var renderer = new THREE.WebGLRenderer({canvas: canvas, antialias: true,
                                            preserveDrawingBuffer: true});
    renderer.setPixelRatio(1);
    renderer.setSize(canvas.clientWidth || 960, canvas.clientHeight || 480, false);
    var scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf4f4f4);
    scene.fog = new THREE.Fog(0xf4f4f4, FOG_M[0], FOG_M[1]);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x777777, 0.9));
    var sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(3, 6, 4);
    scene.add(sun);
    scene.add(ground());
    var camera = new THREE.PerspectiveCamera(40, canvas.width / canvas.height, 0.05, 200);
    camera.position.copy(CAMERA_OFFSET);
    var controls = new THREE.OrbitControls(camera, canvas);
    controls.target.set(0, 0.9, 0);
    controls.update();
    return {renderer: renderer, scene: scene, camera: camera, controls: controls};
  }

  function follow(view) {
    // Keep the figures in view: move the orbit's target (and the camera with it) to the roots.
    var centre = new THREE.Vector3(), p = new THREE.Vector3();
    state.figures.forEach(function (figure) {
      figure.root.getWorldPosition(p);
      centre.add(p);
    });
    centre.divideScalar(state.figures.length);
    centre.y = 0.9;
    var shift = centre.sub(view.controls.target);
    view.controls.target.add(shift);
    view.camera.position.add(shift);
    view.controls.update();
  }

  function show(view, number) {
    var data = state.walks[number];
    state.figures.forEach(function (figure) { figure.dispose(view.scene); });
    var count = data.figures.length;
    state.figures = data.figures.map(function (figure, index) {
      return new Figure(view.scene, figure.text, figure, look(index, count));
    });
    state.duration = Math.max.apply(null, state.figures.map(function (f) { return f.duration; }));
    state.t = 0;
    state.shown = number;
    var far = distance(count);
    view.scene.fog.near = FOG_M[0] * far;
    view.scene.fog.far = FOG_M[1] * far;
    view.controls.target.set(0, 0.9, 0);
    view.camera.position.copy(CAMERA_OFFSET).multiplyScalar(far);
    element("player-time").max = state.duration;
    status(data.description);
    draw(view, 0);  // at once: requestAnimationFrame may be slow to come (a hidden tab)
  }

  function load(view, option) {
    var number = option.value;
    if (state.walks[number]) {
      show(view, number);
      return;
    }
    status("loading " + option.textContent + " ...");
    var script = document.createElement("script");
    script.src = option.getAttribute("data-src");
    script.onerror = function () { status("the walk's data " + script.src + " is missing"); };
    state.pending = function () { show(view, number); };
    document.head.appendChild(script);
  }

  state.walkLoaded = function (number, data) {
    state.walks[number] = data;
    if (state.pending) {
      var pending = state.pending;
      state.pending = null;
      pending();
    }
  };

  // Advances the clock by dt seconds of wall time (times the playback speed, when playing),
  // poses both figures and draws one frame.
  function draw(view, dt) {
    if (state.playing) {
      state.t += dt * state.speed;
      if (state.duration > 0) state.t %= state.duration;
    }
    state.figures.forEach(function (figure) { figure.pose(state.t); });
    if (state.figures.length) {
      follow(view);
      element("player-time").value = state.t;
      element("player-clock").textContent = state.t.toFixed(2) + " / " +
          state.duration.toFixed(2) + " s";
    }
    view.renderer.render(view.scene, view.camera);
    if (state.figures.length) {
      state.framesDrawn += 1;
      state.ready = true;
    }
  }

  function frame(view, now) {
    draw(view, state.last === null ? 0 : Math.min(0.1, (now - state.last) / 1000));
    state.last = now;
    requestAnimationFrame(function (t) { frame(view, t); });
  }

  function start() {
    if (!webglAvailable()) {
      status("WebGL is not available in this browser: the 3D player cannot draw.");
      return;
    }
    var view = setup();
    state.step = function (dt) { draw(view, dt); };  // for tests: a frame without waiting
    var choice = element("player-walk");
    choice.addEventListener("change", function () {
      load(view, choice.options[choice.selectedIndex]);
    });
    element("player-play").addEventListener("click", function () {
      state.playing = !state.playing;
      element("player-play").textContent = state.playing ? "Pause" : "Play";
    });
    element("player-speed").addEventListener("change", function () {
      state.speed = parseFloat(element("player-speed").value);
    });
    element("player-time").addEventListener("input", function () {
      state.t = parseFloat(element("player-time").value);
    });
    load(view, choice.options[choice.selectedIndex]);
    // A test (tests/reports/check_player.py) sets LocoidPlayerManualFrames before the page loads and draws
    // the frames itself with step(): the continuous loop would keep a software renderer busy.
    if (!window.LocoidPlayerManualFrames) requestAnimationFrame(function (t) { frame(view, t); });
  }

  window.addEventListener("load", start);
})();
