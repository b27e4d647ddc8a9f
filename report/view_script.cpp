#include "report/view_script.hpp"

namespace girdle::report {

const char* viewScript() {
  return R"JS((function () {
'use strict';
var root = document.getElementById('view3d');
var data = JSON.parse(document.getElementById('girdle-view-data').textContent);
var canvas = root.querySelector('canvas');
var slider = root.querySelector('.view-slider');
var playButton = root.querySelector('.view-play');
var label = root.querySelector('.view-frame');
var colourChoice = root.querySelector('.view-colour');
var nFrames = data.time.length;
var BG = [0.97, 0.97, 0.965];
var MM = 0.1;  // data lengths are integers in 0.1 mm; the scene is in mm
var ROT = 1e-4;

// Paths: mode 0 = coordinates, mode 1 = differences from the previous frame (view_geometry.hpp).
data.paths.forEach(function (frame, k) {
  frame.forEach(function (line, j) {
    var abs = line.slice(1);
    if (line[0] === 1) { var prev = data.paths[k - 1][j]; for (var i = 0; i < abs.length; ++i) abs[i] += prev[i]; }
    frame[j] = abs;
  });
});

var gl = canvas.getContext('webgl', {antialias: true, preserveDrawingBuffer: true});
if (!gl) {
  root.querySelector('.view-note').textContent = 'This browser has no WebGL: the 3-D view cannot be drawn.';
  root.dataset.status = 'no-webgl';
  return;
}

// ---- shaders: thick lines as quads, round points at the joins ----
var LINE_VS = 'attribute vec3 p; attribute vec3 q; attribute float side; attribute vec3 col; attribute float w;' +
  'uniform mat4 mvp; uniform vec2 view; varying vec3 vcol;' +
  'void main(){ vec4 cp = mvp*vec4(p,1.0); vec4 cq = mvp*vec4(q,1.0);' +
  ' vec2 sp = cp.xy/cp.w*view*0.5; vec2 sq = cq.xy/cq.w*view*0.5; vec2 d = sq-sp; float L = length(d);' +
  ' d = L > 1e-6 ? d/L : vec2(1.0,0.0); vec2 nrm = vec2(-d.y,d.x);' +
  ' cp.xy += nrm*side*w*0.5/(view*0.5)*cp.w; gl_Position = cp; vcol = col; }';
var POINT_VS = 'attribute vec3 p; attribute vec3 col; attribute float w; uniform mat4 mvp; varying vec3 vcol;' +
  'void main(){ gl_Position = mvp*vec4(p,1.0); gl_PointSize = w; vcol = col; }';
var LINE_FS = 'precision mediump float; varying vec3 vcol; void main(){ gl_FragColor = vec4(vcol,1.0); }';
var POINT_FS = 'precision mediump float; varying vec3 vcol;' +
  'void main(){ vec2 c = gl_PointCoord-vec2(0.5); if (dot(c,c) > 0.25) discard; gl_FragColor = vec4(vcol,1.0); }';

function compile(type, src) {
  var s = gl.createShader(type);
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}
function program(vs, fs, attribs) {
  var pr = gl.createProgram();
  gl.attachShader(pr, compile(gl.VERTEX_SHADER, vs));
  gl.attachShader(pr, compile(gl.FRAGMENT_SHADER, fs));
  gl.linkProgram(pr);
  if (!gl.getProgramParameter(pr, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(pr));
  var loc = {};
  attribs.forEach(function (a) { loc[a] = gl.getAttribLocation(pr, a); });
  return {pr: pr, loc: loc, mvp: gl.getUniformLocation(pr, 'mvp'), view: gl.getUniformLocation(pr, 'view')};
}
var lineProg = program(LINE_VS, LINE_FS, ['p', 'q', 'side', 'col', 'w']);
var pointProg = program(POINT_VS, POINT_FS, ['p', 'col', 'w']);
var lineBuf = gl.createBuffer(), pointBuf = gl.createBuffer();

// ---- small vector helpers (arrays of 3) ----
function add(a, b) { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function mul(a, s) { return [a[0] * s, a[1] * s, a[2] * s]; }
function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function norm(a) { return Math.sqrt(dot(a, a)); }
function unit(a) { var n = norm(a); return n > 0 ? mul(a, 1 / n) : [0, 0, 0]; }
function hex(h) { return [parseInt(h.substr(1, 2), 16) / 255, parseInt(h.substr(3, 2), 16) / 255, parseInt(h.substr(5, 2), 16) / 255]; }

// Body pose of frame k: r (mm) and R (row-major), so that p_G = r + R p_B.
function pose(k, b) {
  var a = data.pose[k], o = 12 * b;
  return {r: [a[o] * MM, a[o + 1] * MM, a[o + 2] * MM], R: a.slice(o + 3, o + 12).map(function (x) { return x * ROT; })};
}
function toGround(ps, pB) {
  var R = ps.R;
  return [ps.r[0] + R[0] * pB[0] + R[1] * pB[1] + R[2] * pB[2],
          ps.r[1] + R[3] * pB[0] + R[4] * pB[1] + R[5] * pB[2],
          ps.r[2] + R[6] * pB[0] + R[7] * pB[1] + R[8] * pB[2]];
}
function rotate(ps, v) { return sub(toGround(ps, v), ps.r); }
function triples(flat, scale) {
  var out = [];
  for (var i = 0; i + 2 < flat.length; i += 3) out.push([flat[i] * scale, flat[i + 1] * scale, flat[i + 2] * scale]);
  return out;
}

// Ellipsoid wireframe in its body frame (mm): 7 parallels and 12 meridians.
var ellipsoidLines = (data.ellipsoids || []).map(function (e) {
  var c = triples(e.centre, MM)[0], ax = triples(e.axes, ROT), s = triples(e.semi_axes, MM)[0];
  function at(u, v) {
    var x = s[0] * Math.cos(v) * Math.cos(u), y = s[1] * Math.cos(v) * Math.sin(u), z = s[2] * Math.sin(v);
    return add(c, add(mul(ax[0], x), add(mul(ax[1], y), mul(ax[2], z))));
  }
  var loops = [], i, j, line;
  for (i = 1; i < 8; ++i) {
    line = [];
    for (j = 0; j <= 48; ++j) line.push(at(2 * Math.PI * j / 48, -Math.PI / 2 + Math.PI * i / 8));
    loops.push(line);
  }
  for (i = 0; i < 12; ++i) {
    line = [];
    for (j = 0; j <= 24; ++j) line.push(at(2 * Math.PI * i / 12, -Math.PI / 2 + Math.PI * j / 24));
    loops.push(line);
  }
  return {body: e.body, loops: loops};
});

// ---- colours ----
var RAMP = [[0.0, hex('#d8b4ae')], [0.35, hex('#e9b44c')], [0.7, hex('#e0592a')], [1.0, hex('#9e0f0f')]];
function ramp(x) {
  x = Math.max(0, Math.min(1, x));
  for (var i = 1; i < RAMP.length; ++i) {
    if (x <= RAMP[i][0]) {
      var a = RAMP[i - 1], b = RAMP[i], t = (x - a[0]) / (b[0] - a[0]);
      return [a[1][0] + t * (b[1][0] - a[1][0]), a[1][1] + t * (b[1][1] - a[1][1]), a[1][2] + t * (b[1][2] - a[1][2])];
    }
  }
  return RAMP[RAMP.length - 1][1];
}
var NEUTRAL = hex('#b5574b'), BONE = hex('#7d705a'), JOINT = hex('#4a4232'), RIB = hex('#b9c4d0');
var POLY = hex('#1f8a3b'), ARROW = hex('#3b1f7a'), OUTSIDE = hex('#d40000');
var maxForce = 0;
(data.force || []).forEach(function (row) { row.forEach(function (f) { maxForce = Math.max(maxForce, f); }); });
var maxGh = 0;
(data.gh || []).forEach(function (f) { maxGh = Math.max(maxGh, norm(f)); });
// Colours span 0 to the largest value of the motion (activations of a submaximal task would
// otherwise all look alike); the legend says where the top is.
var maxActivation = 0;
(data.activation || []).forEach(function (row) { row.forEach(function (a) { maxActivation = Math.max(maxActivation, a / 1000); }); });
var rampTop = root.querySelector('.view-ramp-max');
function colourBy() { return colourChoice ? colourChoice.value : (data.activation ? 'activation' : 'none'); }
function muscleColour(k, j) {
  var by = colourBy();
  if (by === 'activation' && data.activation && maxActivation > 0) return ramp(data.activation[k][j] / 1000 / maxActivation);
  if (by === 'force' && data.force && maxForce > 0) return ramp(data.force[k][j] / maxForce);
  return NEUTRAL;
}

// ---- the scene of one frame: lists of lines and points ----
// Overlays (stability polygon, GH arrow) are drawn last without the depth test: the force line
// runs through the humeral head and along the shaft, which would hide it.
var lines = [], points = [], overlayLines = [], overlayPoints = [];
function line(a, b, col, w) { lines.push([a, b, col, w]); }
function polyline(pts, col, w, closed, dots) {
  for (var i = 0; i + 1 < pts.length; ++i) line(pts[i], pts[i + 1], col, w);
  if (closed && pts.length > 2) line(pts[pts.length - 1], pts[0], col, w);
  pts.forEach(function (p) { points.push([p, col, dots || w]); });
}
function insidePolygon(x, y, ratios) {
  // The stability polygon: vertex d at 45° d, radius ratios[d]; convex, origin inside. A solve
  // keeps the ratio on or inside it; 1 % of slack keeps a point on an edge inside after the
  // data's rounding (0.1 mm, 1e-4).
  x /= 1.01;
  y /= 1.01;
  for (var d = 0; d < 8; ++d) {
    var t0 = Math.PI / 4 * d, t1 = Math.PI / 4 * (d + 1);
    var ax = ratios[d] * Math.cos(t0), ay = ratios[d] * Math.sin(t0);
    var bx = ratios[(d + 1) % 8] * Math.cos(t1), by = ratios[(d + 1) % 8] * Math.sin(t1);
    if ((bx - ax) * (y - ay) - (by - ay) * (x - ax) < 0) return false;
  }
  return true;
}
function buildScene(k) {
  lines = [];
  points = [];
  overlayLines = [];
  overlayPoints = [];
  ellipsoidLines.forEach(function (e) {
    var ps = pose(k, e.body);
    e.loops.forEach(function (l) { polyline(l.map(function (p) { return toGround(ps, p); }), RIB, 1.2, false, 1.2); });
  });
  data.bones.forEach(function (b) {
    var ps = pose(k, b.body);
    polyline(triples(b.points, MM).map(function (p) { return toGround(ps, p); }), BONE, 7, b.closed, 11);
  });
  data.paths[k].forEach(function (flat, j) { polyline(triples(flat, MM), muscleColour(k, j), 3, false, 3); });
  var g = data.glenoid;
  if (g) {
    var mainLines = lines, mainPoints = points;
    lines = overlayLines;
    points = overlayPoints;
    var ps = pose(k, g.body);
    var c = toGround(ps, triples(g.centre, MM)[0]), head = toGround(ps, triples(g.head, MM)[0]);
    var n = rotate(ps, triples(g.normal, ROT)[0]), e0 = rotate(ps, triples(g.e0, ROT)[0]);
    var e90 = rotate(ps, triples(g.e90, ROT)[0]);
    var r = g.radius > 0 ? g.radius * MM : 20;  // without a head sphere: a 20 mm scale
    var poly = g.ratios.map(function (ratio, d) {
      var t = Math.PI / 4 * d;
      return add(c, mul(add(mul(e0, Math.cos(t)), mul(e90, Math.sin(t))), r * ratio));
    });
    polyline(poly, POLY, 3, true, 3);
    points.push([c, POLY, 5]);
    lines = mainLines;
    points = mainPoints;
  }
  if (data.gh && maxGh > 0) {
    var mainLines = lines, mainPoints = points;
    lines = overlayLines;
    points = overlayPoints;
    var F = data.gh[k], Fn = norm(F);
    if (!g && data.gh_at && Fn > 0) {
      // No glenoid polygon (a solve without it): the arrow ends at the joint centre.
      var at = triples(data.gh_at[k], MM)[0], uu = unit(F), tl = sub(at, mul(uu, 90 * Fn / maxGh));
      var sd = unit(cross(uu, Math.abs(uu[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0]));
      line(tl, at, ARROW, 5);
      line(at, add(sub(at, mul(uu, 10)), mul(sd, 5)), ARROW, 5);
      line(at, sub(sub(at, mul(uu, 10)), mul(sd, 5)), ARROW, 5);
    }
    if (g) {
      if (Fn > 0) {
        var u = unit(F), along = dot(u, n);
        // Where the line of the force through the head centre meets the glenoid plane; the
        // arrow ends there (the head centre when the force hardly compresses the glenoid).
        var tip = along < -0.05 ? add(head, mul(u, -r / along)) : head;
        var len = 90 * Fn / maxGh, tail = sub(tip, mul(u, len));
        var side = unit(cross(u, Math.abs(dot(u, e0)) < 0.9 ? e0 : e90));
        line(tail, tip, ARROW, 5);
        line(tip, add(sub(tip, mul(u, 10)), mul(side, 5)), ARROW, 4.5);
        line(tip, sub(sub(tip, mul(u, 10)), mul(side, 5)), ARROW, 4.5);
        var x = sub(tip, c), inside = along < -0.05 && insidePolygon(dot(x, e0) / r, dot(x, e90) / r, g.ratios);
        points.push([tip, inside ? POLY : OUTSIDE, 10]);
        root.dataset.ghInside = inside ? '1' : '0';
      }
    }
    lines = mainLines;
    points = mainPoints;
  }
}

// ---- camera: orbit about the centre of everything drawn over the motion ----
var lo = [1e9, 1e9, 1e9], hi = [-1e9, -1e9, -1e9];
function grow(p) { for (var i = 0; i < 3; ++i) { lo[i] = Math.min(lo[i], p[i]); hi[i] = Math.max(hi[i], p[i]); } }
for (var k0 = 0; k0 < nFrames; k0 += Math.max(1, Math.floor(nFrames / 20))) {
  data.paths[k0].forEach(function (flat) { triples(flat, MM).forEach(grow); });
  data.bones.forEach(function (b) { var ps = pose(k0, b.body); triples(b.points, MM).forEach(function (p) { grow(toGround(ps, p)); }); });
}
var target = mul(add(lo, hi), 0.5), radius = 0.5 * norm(sub(hi, lo));
var FOV = 30 * Math.PI / 180;
// Seen from the front and a little from the right and above (global X anterior, Y up, Z right).
// The distance that fits the motion's vertical extent and its horizontal one (any azimuth) in
// the canvas, with 10 % to spare.
function fitDistance() {
  var t = Math.tan(FOV / 2), aspect = canvas.clientWidth > 0 ? canvas.clientWidth / Math.max(1, canvas.clientHeight) : 1.7;
  var halfY = 0.5 * (hi[1] - lo[1]), halfXZ = 0.5 * Math.hypot(hi[0] - lo[0], hi[2] - lo[2]);
  return 1.1 * Math.max(halfY / t, halfXZ / (t * aspect)) + 0.3 * halfXZ;  // + the depth in front of the centre
}
var cam = {az: 0.6, el: 0.3, dist: fitDistance()};

function perspective(aspect, near, far) {
  var f = 1 / Math.tan(FOV / 2), nf = 1 / (near - far);
  return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) * nf, -1, 0, 0, 2 * far * near * nf, 0];
}
function lookAt(eye, at, up) {
  var z = unit(sub(eye, at)), x = unit(cross(up, z)), y = cross(z, x);
  return [x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0, -dot(x, eye), -dot(y, eye), -dot(z, eye), 1];
}
function mat4mul(a, b) {  // column-major a*b
  var o = new Array(16);
  for (var c = 0; c < 4; ++c)
    for (var r = 0; r < 4; ++r) {
      var s = 0;
      for (var i = 0; i < 4; ++i) s += a[i * 4 + r] * b[c * 4 + i];
      o[c * 4 + r] = s;
    }
  return o;
}

// ---- drawing ----
var frame = 0;
function resize() {
  var dpr = window.devicePixelRatio || 1, w = Math.round(canvas.clientWidth * dpr), h = Math.round(canvas.clientHeight * dpr);
  if (w > 0 && h > 0 && (canvas.width !== w || canvas.height !== h)) { canvas.width = w; canvas.height = h; }
}
function bind(prog, name, size, stride, offset) {
  var l = prog.loc[name];
  gl.enableVertexAttribArray(l);
  gl.vertexAttribPointer(l, size, gl.FLOAT, false, stride * 4, offset * 4);
}
function draw() {
  resize();
  buildScene(frame);
  var W = canvas.width, H = canvas.height;
  gl.viewport(0, 0, W, H);
  gl.clearColor(BG[0], BG[1], BG[2], 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST);
  var dir = [Math.cos(cam.el) * Math.cos(cam.az), Math.sin(cam.el), Math.cos(cam.el) * Math.sin(cam.az)];
  var eye = add(target, mul(dir, cam.dist));
  var mvp = mat4mul(perspective(W / H, cam.dist / 20, cam.dist * 4), lookAt(eye, target, [0, 1, 0]));
  lastMvp = mvp;
  drawLists(lines, points, mvp, W, H);
  gl.disable(gl.DEPTH_TEST);
  drawLists(overlayLines, overlayPoints, mvp, W, H);
}
function drawLists(lines, points, mvp, W, H) {
  // 6 vertices per line: p, q, side, colour, width (11 floats).
  var v = new Float32Array(lines.length * 66), o = 0;
  function vert(p, q, s, c, w) {
    v[o++] = p[0]; v[o++] = p[1]; v[o++] = p[2]; v[o++] = q[0]; v[o++] = q[1]; v[o++] = q[2];
    v[o++] = s; v[o++] = c[0]; v[o++] = c[1]; v[o++] = c[2]; v[o++] = w;
  }
  lines.forEach(function (l) {
    var a = l[0], b = l[1], c = l[2], w = l[3];
    vert(a, b, 1, c, w); vert(a, b, -1, c, w); vert(b, a, -1, c, w);
    vert(a, b, -1, c, w); vert(b, a, 1, c, w); vert(b, a, -1, c, w);
  });
  gl.useProgram(lineProg.pr);
  gl.uniformMatrix4fv(lineProg.mvp, false, new Float32Array(mvp));
  gl.uniform2f(lineProg.view, W, H);
  gl.bindBuffer(gl.ARRAY_BUFFER, lineBuf);
  gl.bufferData(gl.ARRAY_BUFFER, v, gl.DYNAMIC_DRAW);
  var lineAttribs = ['p', 'q', 'side', 'col', 'w'];
  bind(lineProg, 'p', 3, 11, 0); bind(lineProg, 'q', 3, 11, 3); bind(lineProg, 'side', 1, 11, 6);
  bind(lineProg, 'col', 3, 11, 7); bind(lineProg, 'w', 1, 11, 10);
  if (lines.length) gl.drawArrays(gl.TRIANGLES, 0, lines.length * 6);
  lineAttribs.forEach(function (a) { gl.disableVertexAttribArray(lineProg.loc[a]); });
  var pv = new Float32Array(points.length * 7);
  o = 0;
  points.forEach(function (p) {
    pv[o++] = p[0][0]; pv[o++] = p[0][1]; pv[o++] = p[0][2]; pv[o++] = p[1][0]; pv[o++] = p[1][1]; pv[o++] = p[1][2]; pv[o++] = p[2];
  });
  gl.useProgram(pointProg.pr);
  gl.uniformMatrix4fv(pointProg.mvp, false, new Float32Array(mvp));
  gl.bindBuffer(gl.ARRAY_BUFFER, pointBuf);
  gl.bufferData(gl.ARRAY_BUFFER, pv, gl.DYNAMIC_DRAW);
  bind(pointProg, 'p', 3, 7, 0); bind(pointProg, 'col', 3, 7, 3); bind(pointProg, 'w', 1, 7, 6);
  if (points.length) gl.drawArrays(gl.POINTS, 0, points.length);
  ['p', 'col', 'w'].forEach(function (a) { gl.disableVertexAttribArray(pointProg.loc[a]); });
}

function legend() {
  if (!rampTop) return;
  var by = colourBy();
  rampTop.textContent = by === 'activation' ? 'activation 0 → ' + maxActivation.toFixed(2) + ' (the largest of the motion)'
    : by === 'force' ? 'force 0 → ' + Math.round(maxForce) + ' N (the largest of the motion)' : 'one colour';
}
legend();
function setFrame(k) {
  frame = Math.max(0, Math.min(nFrames - 1, k | 0));
  slider.value = frame;
  root.dataset.frame = frame;
  var text = 'frame ' + (frame + 1) + ' of ' + nFrames + ', t = ' + data.time[frame].toFixed(2) + ' s';
  if (data.elevation_deg) text += ', humeral elevation ' + data.elevation_deg[frame].toFixed(1) + '°';
  label.textContent = text;
  draw();
}

// ---- controls ----
slider.max = nFrames - 1;
slider.addEventListener('input', function () { stop(); setFrame(+slider.value); });
if (colourChoice) colourChoice.addEventListener('change', function () { legend(); draw(); });
var playing = false, lastStamp = 0, clock = 0;
function stop() { playing = false; playButton.textContent = 'Play'; }
function tick(stamp) {
  if (!playing) return;
  var dt = lastStamp ? (stamp - lastStamp) / 1000 : 0;
  lastStamp = stamp;
  clock += dt;  // motion time runs at real speed, looping
  var t0 = data.time[0], span = data.time[nFrames - 1] - t0;
  if (span <= 0) { stop(); return; }
  var t = t0 + (clock % span), k = frame;
  while (k + 1 < nFrames && data.time[k + 1] <= t) ++k;
  while (k > 0 && data.time[k] > t) --k;
  if (k !== frame) setFrame(k);
  requestAnimationFrame(tick);
}
playButton.addEventListener('click', function () {
  if (playing) { stop(); return; }
  playing = true;
  playButton.textContent = 'Pause';
  if (frame >= nFrames - 1) setFrame(0);
  clock = data.time[frame] - data.time[0];
  lastStamp = 0;
  requestAnimationFrame(tick);
});
// Hover: the muscle segment nearest the pointer (within 6 px on the screen) is named with its
// values at the frame shown.
var lastMvp = null, hover = root.querySelector('.view-hover');
function screen(p) {
  var m = lastMvp, x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
  var w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
  return [(x / w + 1) / 2 * canvas.width, (1 - y / w) / 2 * canvas.height];
}
function segmentDistance(q, a, b) {
  var dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  var t = l2 > 0 ? Math.max(0, Math.min(1, ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2)) : 0;
  return Math.hypot(q[0] - a[0] - t * dx, q[1] - a[1] - t * dy);
}
function showHover(e) {
  if (!hover || !lastMvp) return;
  var r = canvas.getBoundingClientRect(), dpr = canvas.width / Math.max(1, r.width);
  var q = [(e.clientX - r.left) * dpr, (e.clientY - r.top) * dpr], best = -1, bestD = 6 * dpr;
  data.paths[frame].forEach(function (flat, j) {
    var pts = triples(flat, MM).map(screen);
    for (var i = 0; i + 1 < pts.length; ++i) {
      var d = segmentDistance(q, pts[i], pts[i + 1]);
      if (d < bestD) { bestD = d; best = j; }
    }
  });
  if (best < 0) { hover.textContent = ''; return; }
  var text = data.segments[best] + ' (' + data.muscles[best].replace(/_/g, ' ') + ')';
  if (data.activation) text += ', activation ' + (data.activation[frame][best] / 1000).toFixed(3);
  if (data.force) text += ', force ' + data.force[frame][best] + ' N';
  hover.textContent = text;
}
var drag = null;
canvas.addEventListener('pointerdown', function (e) { drag = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
canvas.addEventListener('pointerup', function () { drag = null; });
canvas.addEventListener('pointermove', function (e) {
  if (!drag) { showHover(e); return; }
  cam.az += (e.clientX - drag[0]) * 0.01;
  cam.el = Math.max(-1.5, Math.min(1.5, cam.el + (e.clientY - drag[1]) * 0.01));
  drag = [e.clientX, e.clientY];
  draw();
});
canvas.addEventListener('wheel', function (e) {
  e.preventDefault();
  cam.dist = Math.max(radius * 0.3, Math.min(radius * 20, cam.dist * Math.exp(e.deltaY * 0.001)));
  draw();
}, {passive: false});
window.addEventListener('resize', draw);

// #view=AZ,EL,ZOOM (radians, radians, factor) sets the camera, e.g. for a close screenshot.
var hashView = /view=(-?[\d.]+),(-?[\d.]+),([\d.]+)/.exec(location.hash);
if (hashView) { cam.az = +hashView[1]; cam.el = +hashView[2]; cam.dist /= Math.max(0.05, +hashView[3]); }
var hashFrame = /frame=(\d+)/.exec(location.hash);
if (/focus=gh/.test(location.hash) && data.glenoid) {  // centre the camera on the glenoid of that frame
  target = toGround(pose(hashFrame ? Math.min(nFrames - 1, +hashFrame[1]) : 0, data.glenoid.body), triples(data.glenoid.centre, MM)[0]);
}
setFrame(hashFrame ? +hashFrame[1] : 0);

// ---- self-test (#selftest): pixels drawn, and pixels changed by the slider ----
if (/selftest/.test(location.hash)) {
  var W = canvas.width, H = canvas.height;
  var read = function () { var px = new Uint8Array(W * H * 4); gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, px); return px; };
  setFrame(0);
  var first = read(), bg = BG.map(function (x) { return Math.round(x * 255); }), rendered = 0, changed = 0;
  for (var i = 0; i < first.length; i += 4)
    if (Math.abs(first[i] - bg[0]) + Math.abs(first[i + 1] - bg[1]) + Math.abs(first[i + 2] - bg[2]) > 24) ++rendered;
  slider.value = Math.floor((nFrames - 1) / 2);
  slider.dispatchEvent(new Event('input'));
  var second = read();
  for (i = 0; i < first.length; i += 4)
    if (first[i] !== second[i] || first[i + 1] !== second[i + 1] || first[i + 2] !== second[i + 2]) ++changed;
  // Play, with the animation clock driven by hand (headless browsers may not run
  // requestAnimationFrame): one second of motion time must advance the frame.
  var slid = frame;
  playButton.click();
  tick(1000);
  tick(2000);
  var played = frame - slid;
  stop();
  // Hover: the pointer on the middle of segment 0's path names a segment.
  var p0 = triples(data.paths[frame][0], MM), mid = screen(mul(add(p0[0], p0[p0.length - 1]), 0.5));
  var box = canvas.getBoundingClientRect(), scale = box.width / Math.max(1, canvas.width);
  canvas.dispatchEvent(new PointerEvent('pointermove', {clientX: box.left + mid[0] * scale, clientY: box.top + mid[1] * scale}));
  var named = hover ? hover.textContent.split(' ')[0] : '';
  var result = JSON.stringify({rendered: rendered, changed: changed, frame: slid, played: played, hover: named, pixels: W * H});
  root.dataset.selftest = result;
  console.log('girdle-view-selftest ' + result);
}
})();
)JS";
}

}  // namespace girdle::report
