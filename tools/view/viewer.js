// The lesplan viewer: draws the runs of the page's data (see view_page.h) with three.js.
// URL hash parameters: t=0..1 (position along the path; the page then starts paused),
// run=K (the K-th run), tree=0|1 (hide or show the tree), play=0|1. The tree is hidden at first
// in robot scenes and in spaces of more than 3 dimensions, where its edges (projected to three
// coordinates) would hide the path; its edges are translucent, so the path shows through them.
(function () {
  'use strict';
  var COLOURS = {
    background: 0xf2f2f2, obstacle: 0x2f6fdf, obstacleEdge: 0x1f4fa0, robot: 0xff7f0e,
    trace: 0xd62ad6, tree: 0x2ca02c, treeEdge: 0x7fb8c8, path: 0xd62728, start: 0x2ca02c,
    goal: 0x9467bd, grid: 0xd0d0d0
  };
  var PLAY_SECONDS = 10;  // a whole path at speed 1x

  var data = JSON.parse(document.getElementById('lesplan-data').textContent);
  var scene = data.scene;
  var el = function (id) { return document.getElementById(id); };

  // ---- three.js set-up --------------------------------------------------------------------
  var container = el('view');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(container.clientWidth || window.innerWidth, container.clientHeight || window.innerHeight);
  container.appendChild(renderer.domElement);
  var world = new THREE.Scene();
  world.background = new THREE.Color(COLOURS.background);
  var camera = new THREE.PerspectiveCamera(45, 1, 0.001, 1000);
  world.add(new THREE.AmbientLight(0xffffff, 0.55));
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(1, -2, 3);
  world.add(sun);
  var fill = new THREE.DirectionalLight(0xffffff, 0.25);
  fill.position.set(-2, 1, -1);
  world.add(fill);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.screenSpacePanning = true;

  var twoD = scene.dimension === 2 && scene.kind !== 'robot';
  var treeShownAtFirst = scene.kind !== 'robot' && scene.dimension <= 3;
  var extent = (function () {
    var d = 0;
    for (var i = 0; i < Math.min(3, scene.lower.length); ++i) d = Math.max(d, scene.upper[i] - scene.lower[i]);
    return isFinite(d) && d > 0 ? d : 1;
  })();

  // ---- shapes -----------------------------------------------------------------------------
  function setPose(object, p) {
    object.position.set(p[0], p[1], p[2]);
    object.quaternion.set(p[3], p[4], p[5], p[6]);
  }
  function alongZ(geometry) { geometry.rotateX(Math.PI / 2); return geometry; }
  function shapeGeometry(s) {
    switch (s.type) {
      case 'box': return new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]);
      case 'sphere': return new THREE.SphereBufferGeometry(s.radius, 24, 16);
      case 'cylinder': return alongZ(new THREE.CylinderBufferGeometry(s.radius, s.radius, s.length, 28));
      case 'cone': return alongZ(new THREE.ConeBufferGeometry(s.radius, s.height, 28));
      case 'mesh': {
        var g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.Float32BufferAttribute(s.vertices, 3));
        if (s.triangles.length === 0) return g;
        g.setIndex(s.triangles);
        g = g.toNonIndexed();
        g.computeVertexNormals();
        return g;
      }
    }
    return null;
  }
  // The object of shape `s` (posed in its parent) drawn with `material`; `edges`: outline colour.
  function shapeObject(s, material, edges) {
    var object;
    if (s.type === 'capsule') {
      object = new THREE.Group();
      object.add(new THREE.Mesh(alongZ(new THREE.CylinderBufferGeometry(s.radius, s.radius, s.length, 28, 1, true)), material));
      [-1, 1].forEach(function (side) {
        var cap = new THREE.Mesh(new THREE.SphereBufferGeometry(s.radius, 24, 16), material);
        cap.position.z = side * s.length / 2;
        object.add(cap);
      });
    } else if (s.type === 'mesh' && s.triangles.length === 0) {
      object = new THREE.Points(shapeGeometry(s), new THREE.PointsMaterial({ color: material.color, size: 3, sizeAttenuation: false }));
    } else {
      var geometry = shapeGeometry(s);
      if (!geometry) { console.warn('lesplan view: unknown shape type ' + s.type); return new THREE.Group(); }
      object = new THREE.Mesh(geometry, material);
      if (edges !== undefined && (s.type === 'box' || s.type === 'mesh')) {
        object.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 20), new THREE.LineBasicMaterial({ color: edges })));
      }
    }
    setPose(object, s.pose);
    return object;
  }
  function obstacleMaterial(opacity) {
    return new THREE.MeshLambertMaterial({ color: COLOURS.obstacle, transparent: opacity < 1, opacity: opacity, depthWrite: opacity >= 1, side: THREE.DoubleSide });
  }

  // ---- the scene (shared by every run) ----------------------------------------------------
  var obstacles = new THREE.Group();
  world.add(obstacles);
  var flatHeight = 0.03 * extent;  // 2-D obstacles are prisms of this height below z = 0
  function buildObstacles() {
    var material = obstacleMaterial(scene.kind === 'robot' ? 0.55 : 0.85);
    (scene.obstacles || []).forEach(function (o) { obstacles.add(shapeObject(o.shape, material, COLOURS.obstacleEdge)); });
    (scene.point_clouds || []).forEach(function (c) {
      var n = c.radii.length;
      if (n === 0) return;
      var mesh = new THREE.InstancedMesh(new THREE.SphereBufferGeometry(1, 8, 6), obstacleMaterial(1), n);
      var m = new THREE.Matrix4();
      for (var i = 0; i < n; ++i) {
        var r = c.radii[i];
        m.makeScale(r, r, r);
        m.setPosition(c.points[3 * i], c.points[3 * i + 1], c.points[3 * i + 2]);
        mesh.setMatrixAt(i, m);
      }
      mesh.instanceMatrix.needsUpdate = true;
      obstacles.add(mesh);
    });
    (scene.boxes || []).forEach(function (b) {
      var lo = b.lower.concat(twoD ? [-flatHeight] : []), hi = b.upper.concat(twoD ? [0] : []);
      var s = { type: 'box', size: [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]],
                pose: [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2, 0, 0, 0, 1] };
      obstacles.add(shapeObject(s, material, COLOURS.obstacleEdge));
    });
    (scene.polygons || []).forEach(function (poly) {
      var shape = new THREE.Shape(poly.map(function (v) { return new THREE.Vector2(v[0], v[1]); }));
      var g = new THREE.ExtrudeBufferGeometry(shape, { depth: flatHeight, bevelEnabled: false });
      g.translate(0, 0, -flatHeight);
      obstacles.add(new THREE.Mesh(g, material));
    });
  }
  function buildCostmap(costmap) {
    var n = costmap.n, texels = new Uint8Array(4 * n * n);
    var span = costmap.max > costmap.min ? costmap.max - costmap.min : 1;
    for (var a = 0; a < n; ++a) {
      for (var b = 0; b < n; ++b) {
        var grey = 255 - Math.round(200 * (costmap.values[a * n + b] - costmap.min) / span);
        var k = 4 * (b * n + a);
        texels[k] = texels[k + 1] = texels[k + 2] = grey;
        texels[k + 3] = 255;
      }
    }
    var texture = new THREE.DataTexture(texels, n, n, THREE.RGBAFormat);
    texture.magFilter = THREE.LinearFilter;
    texture.needsUpdate = true;
    var lo = scene.lower, hi = scene.upper;
    var plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(hi[0] - lo[0], hi[1] - lo[1]),
                               new THREE.MeshBasicMaterial({ map: texture }));
    plane.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, -flatHeight - 0.001 * extent);
    return plane;
  }

  // ---- one run ----------------------------------------------------------------------------
  var current = null;  // {group, pose(t), label}
  function pointsObject(flat, colour, size) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    return new THREE.Points(g, new THREE.PointsMaterial({ color: colour, size: size, sizeAttenuation: false }));
  }
  function lineObject(flat, colour) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    return new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour }));
  }
  function frameIndex(s, frames, key) {  // the last frame whose s is <= the given s
    var lo = 0, hi = frames.length - 1;
    while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (key(frames[mid]) <= s) lo = mid; else hi = mid - 1; }
    return lo;
  }
  function robotRun(run, group, trees) {
    var robot = run.robot, frames = robot.frames;
    var material = new THREE.MeshLambertMaterial({ color: COLOURS.robot });
    var links = robot.links.map(function (link) {
      var node = new THREE.Group();
      link.shapes.forEach(function (s) { node.add(shapeObject(s, material)); });
      group.add(node);
      return node;
    });
    var traces = new THREE.Group();
    robot.ee_traces.forEach(function (trace) {
      var flat = [].concat.apply([], trace);
      traces.add(lineObject(flat, COLOURS.trace));
      traces.add(pointsObject(flat, COLOURS.trace, 4));
    });
    group.add(traces);
    robot.tree_points.forEach(function (flat) { trees.add(pointsObject(flat, COLOURS.tree, 2)); });
    var a = new THREE.Vector3(), b = new THREE.Vector3(), qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
    return {
      traces: traces,
      pose: function (t) {
        if (frames.length === 0) return '';
        var i = frameIndex(t, frames, function (f) { return f.s; });
        var j = Math.min(i + 1, frames.length - 1);
        var span = frames[j].s - frames[i].s, u = span > 0 ? (t - frames[i].s) / span : 0;
        links.forEach(function (node, k) {
          var p = frames[i].poses[k], q = frames[j].poses[k];
          a.set(p[0], p[1], p[2]); b.set(q[0], q[1], q[2]);
          node.position.lerpVectors(a, b, u);
          qa.set(p[3], p[4], p[5], p[6]); qb.set(q[3], q[4], q[5], q[6]);
          THREE.Quaternion.slerp(qa, qb, node.quaternion, u);
        });
        var last = i;
        while (last > 0 && frames[last].waypoint < 0) --last;
        return 'waypoint ' + frames[last].waypoint + ' of ' + (robot.waypoints - 1) + (u === 0 && last === i ? '' : ' (moving on)');
      }
    };
  }
  function to3(x) { return [x[0], x.length > 1 ? x[1] : 0, x.length > 2 && !twoD ? x[2] : (twoD ? 0.001 * extent : 0)]; }
  function pointRun(run, group, trees) {
    var path = run.path.map(to3);
    if (run.tree) {
      var edges = new THREE.BufferGeometry();
      edges.setAttribute('position', new THREE.Float32BufferAttribute(run.tree.edges, 3));
      // Translucent and without depth writes, so that the path drawn after it stays visible.
      trees.add(new THREE.LineSegments(edges, new THREE.LineBasicMaterial({
        color: COLOURS.treeEdge, transparent: true, opacity: 0.45, depthWrite: false })));
    }
    var traces = new THREE.Group();
    if (path.length > 0) {
      var flat = [].concat.apply([], path);
      traces.add(lineObject(flat, COLOURS.path));
      traces.add(pointsObject(flat, COLOURS.path, 5));
    }
    group.add(traces);
    var marker = function (x, colour) {
      var m = new THREE.Mesh(new THREE.SphereBufferGeometry(0.012 * extent, 16, 12), new THREE.MeshLambertMaterial({ color: colour }));
      m.position.set.apply(m.position, to3(x));
      group.add(m);
    };
    marker(run.summary.start, COLOURS.start);
    marker(run.summary.goal, COLOURS.goal);
    var radius = scene.robot_radius > 0 ? scene.robot_radius : 0.015 * extent;
    var body = new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 20, 14), new THREE.MeshLambertMaterial({ color: COLOURS.robot }));
    group.add(body);
    var s = [0];
    for (var i = 1; i < path.length; ++i) {
      s.push(s[i - 1] + Math.hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1], path[i][2] - path[i - 1][2]));
    }
    var total = s[s.length - 1];
    return {
      traces: traces,
      pose: function (t) {
        if (path.length === 0) { body.visible = false; return 'no path'; }
        var at = t * total, i = 0;
        while (i + 2 < s.length && s[i + 1] <= at) ++i;
        var j = Math.min(i + 1, path.length - 1), span = s[j] - s[i], u = span > 0 ? Math.min(1, (at - s[i]) / span) : 0;
        body.position.set(path[i][0] + u * (path[j][0] - path[i][0]), path[i][1] + u * (path[j][1] - path[i][1]),
                          path[i][2] + u * (path[j][2] - path[i][2]));
        return 'after waypoint ' + i + ' of ' + (path.length - 1);
      }
    };
  }
  function describe(run) {
    var s = run.summary, lines = [];
    lines.push(run.label + (run.note ? '\n' + run.note : ''));
    lines.push('environment ' + s.env + ', ' + s.sampler + ' + ' + s.growth + ' + ' + s.processing +
               ', collision ' + s.collision + ', seed ' + s.seed);
    if (run.robot && run.robot.solved === false) lines.push('no solution: the robot at its start state');
    lines.push('best cost ' + (s.best_cost === null ? 'none (no solution)' : (+s.best_cost).toPrecision(7)) + ', ' + s.iterations +
               ' iterations, ' + s.vertices + ' vertices, ' + (+s.planning_time).toFixed(3) + ' s');
    if (run.robot) {
      lines.push('robot ' + run.robot.robot + ' drawn as its ' + (run.robot.geometry === 'spheres' ? 'collision spheres (spheres backend)' : 'collision primitives') +
                 '; end-effector trace of ' + run.robot.end_effectors.map(function (i) { return run.robot.links[i].name; }).join(', '));
      if (run.robot.tree_points_kept < run.robot.tree_vertices) {
        lines.push('tree: ' + run.robot.tree_points_kept + ' of ' + run.robot.tree_vertices + ' vertices drawn (every k-th)');
      }
    }
    if (run.tree && run.tree.kept < run.tree.total) lines.push('tree: ' + run.tree.kept + ' of ' + run.tree.total + ' edges drawn (every k-th)');
    if (scene.kind === 'none' && scene.dimension > 3) lines.push('drawn: the first three of ' + scene.dimension + ' coordinates');
    if (run.tree && !treeShownAtFirst) lines.push('tree hidden at first above 3 dimensions (the tree box shows it)');
    if (scene.kind === 'robot' && scene.padding > 0) lines.push('obstacles drawn without the padding ' + scene.padding);
    (scene.point_clouds || []).forEach(function (c) {
      if (c.radii.length < c.total) lines.push('point cloud ' + c.name + ': ' + c.radii.length + ' of ' + c.total + ' points drawn');
    });
    return lines.join('\n');
  }
  function showRun(index) {
    if (current) world.remove(current.group);
    var run = data.runs[index];
    var group = new THREE.Group(), trees = new THREE.Group();
    group.add(trees);
    var r = run.robot ? robotRun(run, group, trees) : pointRun(run, group, trees);
    if (run.costmap) group.add(buildCostmap(run.costmap));
    world.add(group);
    current = { group: group, trees: trees, traces: r.traces, pose: r.pose };
    el('info').textContent = describe(run);
    applyToggles();
    setT(state.t);
  }

  // ---- camera -----------------------------------------------------------------------------
  function frameCamera() {
    var box = new THREE.Box3().setFromObject(world);
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
    var centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length() || 1;
    var dist = 0.48 * size / Math.tan(camera.fov * Math.PI / 360);
    if (twoD) {
      camera.up.set(0, 1, 0);
      camera.position.set(centre.x, centre.y, centre.z + dist);
    } else {
      camera.up.set(0, 0, 1);
      camera.position.copy(centre).add(new THREE.Vector3(-0.55, -1, 0.6).normalize().multiplyScalar(dist));
    }
    camera.near = size / 1000;
    camera.far = size * 100;
    controls.target.copy(centre);
    controls.update();
  }
  function resize() {
    var w = container.clientWidth || window.innerWidth, h = container.clientHeight || window.innerHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }

  // ---- controls and playback --------------------------------------------------------------
  var state = { t: 0, playing: false, speed: 1, last: null };
  function setT(t) {
    state.t = Math.max(0, Math.min(1, t));
    el('scrub').value = String(Math.round(state.t * 1000));
    el('where').textContent = current ? current.pose(state.t) : '';
  }
  function setPlaying(playing) {
    state.playing = playing;
    state.last = null;
    el('play').textContent = playing ? 'pause' : 'play';
  }
  function applyToggles() {
    if (!current) return;
    current.trees.visible = el('show-tree').checked;
    document.body.setAttribute('data-tree', current.trees.visible ? 'shown' : 'hidden');
    current.traces.visible = el('show-trace').checked;
    obstacles.visible = el('show-obstacles').checked;
  }
  function hashParams() {
    var out = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      var p = kv.split('=');
      if (p[0]) out[decodeURIComponent(p[0])] = decodeURIComponent(p[1] || '');
    });
    return out;
  }
  function applyHash() {
    var h = hashParams();
    if (h.run !== undefined) {
      var k = Math.max(0, Math.min(data.runs.length - 1, parseInt(h.run, 10) || 0));
      el('run').value = String(k);
      showRun(k);
    }
    if (h.tree !== undefined) { el('show-tree').checked = h.tree === '1'; applyToggles(); }
    if (h.t !== undefined) { setPlaying(false); setT(parseFloat(h.t) || 0); }
    if (h.play !== undefined) setPlaying(h.play === '1');
  }
  function tick(now) {
    if (state.playing) {
      if (state.last !== null) {
        var t = state.t + state.speed * (now - state.last) / 1000 / PLAY_SECONDS;
        setT(t >= 1 ? 0 : t);
      }
      state.last = now;
    }
    controls.update();
    renderer.render(world, camera);
    requestAnimationFrame(tick);
  }

  data.runs.forEach(function (run, k) {
    var option = document.createElement('option');
    option.value = String(k);
    option.textContent = run.label;
    el('run').appendChild(option);
  });
  el('run').style.display = data.runs.length > 1 ? '' : 'none';
  el('title').textContent = data.title;
  el('run').addEventListener('change', function () { showRun(parseInt(el('run').value, 10)); });
  el('play').addEventListener('click', function () { setPlaying(!state.playing); });
  el('scrub').addEventListener('input', function () { setPlaying(false); setT(el('scrub').value / 1000); });
  el('speed').addEventListener('change', function () { state.speed = parseFloat(el('speed').value); });
  ['show-tree', 'show-trace', 'show-obstacles'].forEach(function (id) { el(id).addEventListener('change', applyToggles); });
  window.addEventListener('resize', resize);
  window.addEventListener('hashchange', applyHash);

  buildObstacles();
  el('show-tree').checked = treeShownAtFirst;
  showRun(0);
  resize();
  frameCamera();
  setPlaying(location.hash.indexOf('t=') < 0);
  applyHash();
  renderer.render(world, camera);
  document.body.setAttribute('data-status', 'ready');
  requestAnimationFrame(tick);
})();
