// The report's 3D player (reports/synthesis_player.py copies it beside index.html as
// player/player.js): a synthesized walk beside a captured one, as BVH, on a ground grid.
// three.js, its BVHLoader and OrbitControls come from Debian's libjs-three, copied beside it, so
// the page needs no network. Each walk's BVH text is in its own script player/walk-NN.js that
// calls LocoidPlayer.walkLoaded(NN, data) when it is loaded (a <script> element, because a page
// opened from file:// may not fetch files). Problems are shown in the page's status line.
(function () {
  "use strict";

  var FIGURES = {
    synthesized: {colour: 0xd9661a, left: 0x8c3b06, lateral_m: -0.75},
    captured: {colour: 0x3b78b8, left: 0x1d466f, lateral_m: 0.75}
  };
  var BONE_RADIUS_M = 0.022;
  var CAMERA_OFFSET = new THREE.Vector3(2.5, 1.4, 5.0);  // from the pair, metres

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

  // One figure: the BVH's bones under a group placed by `placement` (synthesis_player.py): its
  // start moved to the origin (`shift`, in the file's units; it also takes out the root's OFFSET,
  // which BVHLoader adds to the root's position channels while locoid reads them as the
  // position itself), scaled to metres, its heading turned onto +x, and moved sideways; the
  // bones are cylinders drawn between the joints.
  function Figure(scene, text, placement, look) {
    var result = new THREE.BVHLoader().parse(text);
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
    this.root = result.skeleton.bones[0];
    inner.skeleton = result.skeleton;  // the clip's tracks name .bones[NAME]
    this.mixer = new THREE.AnimationMixer(inner);
    this.action = this.mixer.clipAction(result.clip);
    this.action.play();
    this.duration = result.clip.duration;
    this.bones = [];
    var geometry = new THREE.CylinderBufferGeometry(BONE_RADIUS_M, BONE_RADIUS_M, 1, 8);
    var left = {};
    placement.left_joints.forEach(function (name) { left[name] = true; });
    var self = this;
    result.skeleton.bones.forEach(function (bone) {
      if (!(bone.parent && bone.parent.isBone)) return;
      var side = left[bone.parent.name];  // a bone is drawn from its parent joint
      var material = new THREE.MeshLambertMaterial({color: side ? look.left : look.colour});
      var mesh = new THREE.Mesh(geometry, material);
      scene.add(mesh);
      self.bones.push({bone: bone, mesh: mesh});
    });
  }

  var UP = new THREE.Vector3(0, 1, 0);
  var a = new THREE.Vector3(), b = new THREE.Vector3(), d = new THREE.Vector3();

  Figure.prototype.pose = function (t) {
    this.action.time = this.duration > 0 ? t % this.duration : 0;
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
    scene.fog = new THREE.Fog(0xf4f4f4, 12, 40);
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
    // Keep the pair in view: move the orbit's target (and the camera with it) to the roots.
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
    state.figures = [new Figure(view.scene, data.synthesized.text, data.synthesized,
                                FIGURES.synthesized)];
    if (data.captured) {
      state.figures.push(new Figure(view.scene, data.captured.text, data.captured,
                                    FIGURES.captured));
    }
    state.duration = Math.max.apply(null, state.figures.map(function (f) { return f.duration; }));
    state.t = 0;
    state.shown = number;
    view.controls.target.set(0, 0.9, 0);
    view.camera.position.copy(CAMERA_OFFSET);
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
