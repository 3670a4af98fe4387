// The viabot replay page (see include/viabot/io/html_replay.hpp for what it
// shows and for the embedded data's layout). Plain ES2017, no library: the
// file must work offline, from disk, forever.
(function () {
  'use strict';

  const data = JSON.parse(document.getElementById('viabot-data').textContent);

  // The plots' colours (src/io/plot.cpp, Okabe–Ito): blue viable (z0),
  // orange not viable (z1). Robots are filled with them opaque; trails are
  // drawn translucent, so a robot's body is never confused with its trail.
  const RGB = {
    viable: [0, 114, 178],
    notViable: [230, 159, 0],
    intruder: [204, 26, 31],
    hard: [77, 77, 77],
    obstacle: [140, 140, 140],
    route: [0, 158, 115],
    text: [26, 26, 26],
    background: [255, 255, 255],
    grid: [236, 238, 241],
  };
  const css = (c, a) => (a === undefined ? `rgb(${c[0]},${c[1]},${c[2]})` : `rgba(${c[0]},${c[1]},${c[2]},${a})`);
  const modeRgb = (m) => (m === 0 ? RGB.viable : RGB.notViable);

  // Robot glyph in CSS pixels, in the robot's frame (x ahead, y left): the
  // logged position lies well inside it, so its pixel is the body colour.
  const GLYPH = { tip: 14, back: 7.5, half: 8 };
  const TRAIL_ALPHA = 0.5;

  // ---------------------------------------------------------------- data
  const robots = data.robots.map((r) => ({
    name: r.name,
    t: r.t, x: r.x, y: r.y, theta: r.theta, mode: r.mode,
    behaviorIndex: r.behavior, behaviors: r.behaviors,
  }));
  const robotByName = new Map(robots.map((r) => [r.name, r]));
  const sets = data.sets.map((s) => ({
    robot: s.robot, behavior: s.behavior, role: s.role, unbounded: s.unbounded,
    clip: s.clip, t: s.t, vertices: s.vertices,
  }));
  const events = data.events.map((e) => ({ t: e[0], robot: e[1], kind: e[2], detail: e[3] }));
  const scene = Object.assign({ point_obstacles: [], polygon_obstacles: [], routes: [], intruders: [], formation_links: [] },
    data.scene || {});
  const t0 = data.time[0];
  const t1 = data.time[1];

  // Every kept sample time of every robot, sorted, without repeats.
  const times = (function () {
    const all = [];
    for (const r of robots) for (const v of r.t) all.push(v);
    all.sort((a, b) => a - b);
    const out = [];
    for (const v of all) if (out.length === 0 || out[out.length - 1] !== v) out.push(v);
    return out;
  })();

  // Index of the last element of the sorted array `a` that is ≤ t, or -1.
  function lastAtOrBefore(a, t) {
    let lo = 0, hi = a.length - 1, found = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= t) { found = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return found;
  }

  function angleLerp(a, b, f) {
    let d = (b - a) % (2 * Math.PI);
    if (d > Math.PI) d -= 2 * Math.PI;
    if (d < -Math.PI) d += 2 * Math.PI;
    return a + f * d;
  }

  // A robot's pose at time t: exact at a sample, linear in between (θ along
  // the shorter arc); the mode and behavior of the earlier sample.
  function poseAt(r, t) {
    const n = r.t.length;
    if (n === 0) return null;
    let i = lastAtOrBefore(r.t, t);
    if (i < 0) i = 0;
    const p = { index: i, x: r.x[i], y: r.y[i], theta: r.theta[i], mode: r.mode[i],
      behavior: r.behaviors[r.behaviorIndex[i]] };
    if (i + 1 < n && t > r.t[i] && r.t[i + 1] > r.t[i]) {
      const f = (t - r.t[i]) / (r.t[i + 1] - r.t[i]);
      p.x = r.x[i] + f * (r.x[i + 1] - r.x[i]);
      p.y = r.y[i] + f * (r.y[i + 1] - r.y[i]);
      p.theta = angleLerp(r.theta[i], r.theta[i + 1], f);
    }
    return p;
  }

  function intruderAt(track, t) {
    const path = track.path;
    if (path.length === 0) return null;
    let i = -1;
    let lo = 0, hi = path.length - 1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (path[mid][0] <= t) { i = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    if (i < 0) i = 0;
    if (i + 1 < path.length && t > path[i][0] && path[i + 1][0] > path[i][0]) {
      const f = (t - path[i][0]) / (path[i + 1][0] - path[i][0]);
      return [path[i][1] + f * (path[i + 1][1] - path[i][1]), path[i][2] + f * (path[i + 1][2] - path[i][2])];
    }
    return [path[i][1], path[i][2]];
  }

  // Edges of an unbounded set's polygon that lie on its drawing box are not
  // facets of the set (records.hpp) and are never stroked.
  function onClip(a, b, clip) {
    const eps = 1e-9 * Math.max(1, Math.abs(clip[2] - clip[0]), Math.abs(clip[3] - clip[1]));
    return (Math.abs(a[0] - clip[0]) < eps && Math.abs(b[0] - clip[0]) < eps) ||
      (Math.abs(a[0] - clip[2]) < eps && Math.abs(b[0] - clip[2]) < eps) ||
      (Math.abs(a[1] - clip[1]) < eps && Math.abs(b[1] - clip[1]) < eps) ||
      (Math.abs(a[1] - clip[3]) < eps && Math.abs(b[1] - clip[3]) < eps);
  }
  function realFacets(set, poly) {
    const out = [];
    for (let i = 0; i < poly.length; ++i) {
      const a = poly[i], b = poly[(i + 1) % poly.length];
      if (poly.length < 2) break;
      if (set.unbounded && onClip(a, b, set.clip)) continue;
      out.push([a, b]);
    }
    return out;
  }

  // --------------------------------------------------------------- bounds
  // The union of everything bounded that is drawn; unbounded sets do not
  // enlarge it (as in the plots).
  const bounds = (function () {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const add = (x, y, r) => {
      r = r || 0;
      x0 = Math.min(x0, x - r); x1 = Math.max(x1, x + r);
      y0 = Math.min(y0, y - r); y1 = Math.max(y1, y + r);
    };
    for (const r of robots) for (let i = 0; i < r.t.length; ++i) add(r.x[i], r.y[i]);
    for (const s of sets) if (!s.unbounded) for (const poly of s.vertices) for (const v of poly) add(v[0], v[1]);
    for (const o of scene.point_obstacles) add(o.center[0], o.center[1], o.safety_distance);
    for (const o of scene.polygon_obstacles) for (const v of o.vertices) add(v[0], v[1], o.safety_distance);
    for (const r of scene.routes) for (const w of r.waypoints) add(w[0], w[1], r.corridor_width / 2);
    for (const tr of scene.intruders) {
      for (const p of tr.path) add(p[1], p[2]);
      for (const e of tr.estimates) add(e[1], e[2], e[3]);
    }
    if (!isFinite(x0)) { x0 = -1; y0 = -1; x1 = 1; y1 = 1; }
    const size = Math.max(x1 - x0, y1 - y0, 1e-3);
    const grow = (lo, hi) => [lo - 0.06 * size, hi + 0.06 * size];
    const gx = grow(x0, x1), gy = grow(y0, y1);
    return { x0: gx[0], x1: gx[1], y0: gy[0], y1: gy[1] };
  })();

  // ----------------------------------------------------------------- view
  const canvas = document.getElementById('view');
  const ctx = canvas.getContext('2d');
  const view = { cx: 0, cy: 0, scale: 1, width: 1, height: 1, dpr: 1, userMoved: false };

  function fitView() {
    const bw = bounds.x1 - bounds.x0, bh = bounds.y1 - bounds.y0;
    view.scale = Math.min(view.width / bw, view.height / bh);
    view.cx = (bounds.x0 + bounds.x1) / 2;
    view.cy = (bounds.y0 + bounds.y1) / 2;
    view.userMoved = false;
  }
  // World [m] → CSS pixels from the canvas's top-left corner; the same scale
  // on both axes (equal aspect), y up in the world and down on the screen.
  function worldToPixel(x, y) {
    return [view.width / 2 + (x - view.cx) * view.scale, view.height / 2 - (y - view.cy) * view.scale];
  }
  function pixelToWorld(px, py) {
    return [view.cx + (px - view.width / 2) / view.scale, view.cy - (py - view.height / 2) / view.scale];
  }

  function resize() {
    const rect = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(rect.width)), h = Math.max(1, Math.round(rect.height));
    if (w === view.width && h === view.height && dpr === view.dpr) return;
    view.width = w; view.height = h; view.dpr = dpr;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    if (!view.userMoved) fitView();
    requestDraw();
  }

  // ---------------------------------------------------------------- state
  const state = {
    t: t0, playing: false, speed: 1, trail: 'all', lastFrame: null,
    layers: { grid: true, scene: true, sets: true, trails: true, starts: true, events: true, names: true, robots: true },
  };

  // --------------------------------------------------------------- drawing
  function niceStep(raw) {
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }
  function formatTick(v, step) {
    const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    const s = (Math.abs(v) < step / 2 ? 0 : v).toFixed(digits);
    return s.replace('-', '\u2212');
  }

  function drawGrid() {
    const [wx0, wy1] = pixelToWorld(0, 0);
    const [wx1, wy0] = pixelToWorld(view.width, view.height);
    const step = niceStep(Math.max(wx1 - wx0, wy1 - wy0) / 9);
    ctx.lineWidth = 1;
    ctx.strokeStyle = css(RGB.grid);
    ctx.beginPath();
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const px = Math.round(worldToPixel(x, 0)[0]) + 0.5;
      ctx.moveTo(px, 0); ctx.lineTo(px, view.height);
    }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const py = Math.round(worldToPixel(0, y)[1]) + 0.5;
      ctx.moveTo(0, py); ctx.lineTo(view.width, py);
    }
    ctx.stroke();
    ctx.fillStyle = '#9ca3af';
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'top';
    ctx.textAlign = 'center';
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const px = worldToPixel(x, 0)[0];
      if (px > 30 && px < view.width - 80) ctx.fillText(formatTick(x, step), px, 4);
    }
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const py = worldToPixel(0, y)[1];
      if (py > 20 && py < view.height - 20) ctx.fillText(formatTick(y, step), 4, py);
    }
    ctx.textAlign = 'right';
    ctx.textBaseline = 'top';
    ctx.fillText('x, y [m]', view.width - 6, 4);
  }

  function polygonPath(poly) {
    ctx.beginPath();
    poly.forEach((v, i) => {
      const p = worldToPixel(v[0], v[1]);
      if (i === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
    });
    ctx.closePath();
  }

  function drawScene() {
    // Polygon obstacles: the safety band (a stroke of width 2d with round
    // joins is the polygon grown by d), then the obstacle itself.
    for (const o of scene.polygon_obstacles) {
      if (o.vertices.length === 0) continue;
      if (o.safety_distance > 0) {
        polygonPath(o.vertices);
        ctx.lineJoin = 'round';
        ctx.lineWidth = 2 * o.safety_distance * view.scale;
        ctx.strokeStyle = css(RGB.obstacle, 0.22);
        ctx.stroke();
      }
      polygonPath(o.vertices);
      ctx.fillStyle = css(RGB.obstacle, 0.85);
      ctx.fill();
    }
    for (const o of scene.point_obstacles) {
      const p = worldToPixel(o.center[0], o.center[1]);
      if (o.safety_distance > 0) {
        ctx.beginPath();
        ctx.arc(p[0], p[1], o.safety_distance * view.scale, 0, 2 * Math.PI);
        ctx.fillStyle = css(RGB.obstacle, 0.12);
        ctx.fill();
        ctx.setLineDash([5, 4]);
        ctx.lineWidth = 1.2;
        ctx.strokeStyle = '#333';
        ctx.stroke();
        ctx.setLineDash([]);
      }
      ctx.beginPath();
      ctx.arc(p[0], p[1], 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = '#111';
      ctx.fill();
    }
    for (const r of scene.routes) {
      const w = r.waypoints;
      if (w.length === 0) continue;
      const path = () => {
        ctx.beginPath();
        w.forEach((v, i) => {
          const p = worldToPixel(v[0], v[1]);
          if (i === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
        });
        if (r.closed) ctx.closePath();
      };
      if (r.corridor_width > 0) {
        path();
        ctx.lineJoin = 'round';
        ctx.lineCap = 'butt';
        ctx.lineWidth = r.corridor_width * view.scale;
        ctx.strokeStyle = css(RGB.route, 0.10);
        ctx.stroke();
      }
      path();
      ctx.setLineDash([2, 4]);
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = css(RGB.route);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.font = '10px system-ui, sans-serif';
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      w.forEach((v, i) => {
        const p = worldToPixel(v[0], v[1]);
        ctx.fillStyle = '#fff';
        ctx.strokeStyle = css(RGB.route);
        ctx.lineWidth = 1.5;
        ctx.fillRect(p[0] - 7, p[1] - 7, 14, 14);
        ctx.strokeRect(p[0] - 7, p[1] - 7, 14, 14);
        ctx.fillStyle = css(RGB.route);
        ctx.fillText(String(i + 1), p[0], p[1] + 0.5);
      });
    }
  }

  // The set of each (robot, behavior, role) in force at t, drawn while the
  // robot runs that behavior.
  function setsInForce(t, poses) {
    const out = [];
    for (const s of sets) {
      const k = lastAtOrBefore(s.t, t);
      if (k < 0) continue;
      const r = robotByName.get(s.robot);
      const pose = poses.get(s.robot);
      if (r && pose && r.behaviors.indexOf(s.behavior) >= 0 && pose.behavior !== s.behavior) continue;
      out.push({ set: s, poly: s.vertices[k], moving: s.t.length > 1 });
    }
    return out;
  }

  function drawSets(active) {
    for (const a of active) {
      if (a.set.role !== 'soft' || a.poly.length < 3) continue;
      polygonPath(a.poly);
      ctx.fillStyle = css(RGB.viable, a.set.unbounded ? 0.05 : 0.10);
      ctx.fill();
      ctx.beginPath();
      for (const [u, v] of realFacets(a.set, a.poly)) {
        const p = worldToPixel(u[0], u[1]), q = worldToPixel(v[0], v[1]);
        ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]);
      }
      ctx.lineWidth = a.moving ? 1.2 : 1.5;
      ctx.strokeStyle = css(RGB.viable, 0.9);
      ctx.stroke();
    }
    // Hard sets: outline and hatch marks on the forbidden (outer) side. The
    // vertices are counter-clockwise, so the outer normal of a→b is (dy, −dx).
    for (const a of active) {
      if (a.set.role !== 'hard' || a.poly.length < 2) continue;
      const facets = realFacets(a.set, a.poly);
      if (facets.length === 0) continue;
      ctx.beginPath();
      const hatch = new Path2D();
      for (const [u, v] of facets) {
        const p = worldToPixel(u[0], u[1]), q = worldToPixel(v[0], v[1]);
        ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]);
        const dx = q[0] - p[0], dy = q[1] - p[1];
        const len = Math.hypot(dx, dy);
        if (len < 1) continue;
        const ux = dx / len, uy = dy / len;
        // On the screen y points down, so the world's outer normal (dy, −dx)
        // becomes (−uy, ux) in pixels.
        const nx = -uy, ny = ux;
        for (let s = 4; s < len; s += 8) {
          const bx = p[0] + ux * s, by = p[1] + uy * s;
          hatch.moveTo(bx, by);
          hatch.lineTo(bx + 6 * (nx * 0.8 - ux * 0.6), by + 6 * (ny * 0.8 - uy * 0.6));
        }
      }
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = css(RGB.hard);
      ctx.stroke();
      ctx.lineWidth = 1;
      ctx.strokeStyle = css(RGB.hard, 0.8);
      ctx.stroke(hatch);
    }
  }

  function drawLinks(poses) {
    ctx.beginPath();
    for (const l of scene.formation_links) {
      const a = poses.get(l.leader), b = poses.get(l.follower);
      if (!a || !b) continue;
      const p = worldToPixel(a.x, a.y), q = worldToPixel(b.x, b.y);
      ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]);
    }
    ctx.setLineDash([4, 3]);
    ctx.lineWidth = 1;
    ctx.strokeStyle = 'rgba(60,60,60,0.7)';
    ctx.stroke();
    ctx.setLineDash([]);
  }

  function drawIntruders(t) {
    for (const tr of scene.intruders) {
      if (tr.path.length > 0) {
        ctx.beginPath();
        tr.path.forEach((p, i) => {
          const q = worldToPixel(p[1], p[2]);
          if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]);
        });
        ctx.setLineDash([6, 4]);
        ctx.lineWidth = 1.5;
        ctx.strokeStyle = css(RGB.intruder, 0.55);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      // Estimates received up to t: crosses; the latest with its circle.
      let latest = null;
      ctx.beginPath();
      for (const e of tr.estimates) {
        if (e[0] > t) break;
        const q = worldToPixel(e[1], e[2]);
        ctx.moveTo(q[0] - 3, q[1] - 3); ctx.lineTo(q[0] + 3, q[1] + 3);
        ctx.moveTo(q[0] - 3, q[1] + 3); ctx.lineTo(q[0] + 3, q[1] - 3);
        latest = e;
      }
      ctx.lineWidth = 1;
      ctx.strokeStyle = css(RGB.intruder, 0.45);
      ctx.stroke();
      if (latest) {
        const q = worldToPixel(latest[1], latest[2]);
        ctx.beginPath();
        ctx.arc(q[0], q[1], Math.max(latest[3] * view.scale, 2), 0, 2 * Math.PI);
        ctx.fillStyle = css(RGB.intruder, 0.08);
        ctx.fill();
        ctx.lineWidth = 1.2;
        ctx.strokeStyle = css(RGB.intruder, 0.9);
        ctx.stroke();
        ctx.beginPath();
        ctx.moveTo(q[0] - 5, q[1] - 5); ctx.lineTo(q[0] + 5, q[1] + 5);
        ctx.moveTo(q[0] - 5, q[1] + 5); ctx.lineTo(q[0] + 5, q[1] - 5);
        ctx.lineWidth = 2;
        ctx.stroke();
      }
      const at = intruderAt(tr, t);
      if (at) {
        const q = worldToPixel(at[0], at[1]);
        ctx.beginPath();
        ctx.arc(q[0], q[1], 6, 0, 2 * Math.PI);
        ctx.fillStyle = css(RGB.intruder);
        ctx.fill();
        ctx.lineWidth = 2;
        ctx.strokeStyle = '#fff';
        ctx.stroke();
        if (state.layers.names) label(tr.name, q[0], q[1], css(RGB.intruder));
      }
    }
  }

  // Trails: the path up to t, one polyline per run of equal mode (a segment
  // takes the mode of its earlier sample, as the input held over it).
  function drawTrails(t, poses) {
    if (state.trail === 'off') return;
    const from = state.trail === 'all' ? -Infinity : t - Number(state.trail);
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    ctx.lineWidth = 2.2;
    ctx.globalAlpha = TRAIL_ALPHA;
    for (const r of robots) {
      const pose = poses.get(r.name);
      if (!pose) continue;
      let start = from === -Infinity ? 0 : Math.max(0, lastAtOrBefore(r.t, from));
      const end = pose.index;
      let i = start;
      while (i < end) {
        const m = r.mode[i];
        ctx.beginPath();
        let p = worldToPixel(r.x[i], r.y[i]);
        ctx.moveTo(p[0], p[1]);
        let j = i;
        while (j < end && r.mode[j] === m) {
          p = worldToPixel(r.x[j + 1], r.y[j + 1]);
          ctx.lineTo(p[0], p[1]);
          ++j;
        }
        ctx.strokeStyle = css(modeRgb(m));
        ctx.stroke();
        i = j;
      }
      // The piece from the last sample to the interpolated pose.
      if (t > r.t[end]) {
        ctx.beginPath();
        const p = worldToPixel(r.x[end], r.y[end]), q = worldToPixel(pose.x, pose.y);
        ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]);
        ctx.strokeStyle = css(modeRgb(pose.mode));
        ctx.stroke();
      }
    }
    ctx.globalAlpha = 1;
    ctx.lineCap = 'butt';
  }

  function drawStarts() {
    for (const r of robots) {
      if (r.t.length === 0) continue;
      const p = worldToPixel(r.x[0], r.y[0]);
      ctx.beginPath();
      ctx.arc(p[0], p[1], 4.5, 0, 2 * Math.PI);
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = '#1a1a1a';
      ctx.fillStyle = 'rgba(255,255,255,0.9)';
      ctx.fill();
      ctx.stroke();
    }
  }

  const EVENT_FLASH = 2.0;  // seconds an event stays marked on the canvas
  function eventColour(kind) {
    if (kind === 'enter') return RGB.viable;
    if (kind === 'leave' || kind === 'exit') return RGB.notViable;
    if (kind === 'warning') return [120, 120, 120];
    if (kind.indexOf('stuck') >= 0) return RGB.intruder;
    return [88, 28, 135];
  }
  function drawEvents(t) {
    // Events up to EVENT_FLASH seconds old: a diamond at the robot's pose at
    // the event's time, fading out.
    const hi = lastAtOrBefore(eventTimes, t);
    for (let k = hi; k >= 0; --k) {
      const e = events[k];
      const age = t - e.t;
      if (age > EVENT_FLASH) break;
      const r = robotByName.get(e.robot);
      if (!r) continue;
      const pose = poseAt(r, e.t);
      const p = worldToPixel(pose.x, pose.y);
      const a = 1 - age / EVENT_FLASH;
      const s = 7 + 5 * (1 - a);
      ctx.beginPath();
      ctx.moveTo(p[0], p[1] - s); ctx.lineTo(p[0] + s, p[1]); ctx.lineTo(p[0], p[1] + s); ctx.lineTo(p[0] - s, p[1]);
      ctx.closePath();
      ctx.lineWidth = 2;
      ctx.strokeStyle = css(eventColour(e.kind), a);
      ctx.stroke();
    }
  }
  const eventTimes = events.map((e) => e.t);

  function label(text, x, y, colour) {
    ctx.font = '600 12px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    ctx.lineJoin = 'round';
    ctx.lineWidth = 3;
    ctx.strokeStyle = 'rgba(255,255,255,0.9)';
    ctx.strokeText(text, x + 11, y - 9);
    ctx.fillStyle = colour || css(RGB.text);
    ctx.fillText(text, x + 11, y - 9);
  }

  function drawRobot(pose) {
    const p = worldToPixel(pose.x, pose.y);
    const c = Math.cos(pose.theta), s = -Math.sin(pose.theta);  // screen y is down
    const px = (a, l) => [p[0] + a * c - l * s, p[1] + a * s + l * c];
    const tip = px(GLYPH.tip, 0), left = px(-GLYPH.back, -GLYPH.half), right = px(-GLYPH.back, GLYPH.half);
    const notch = px(-GLYPH.back * 0.45, 0);
    ctx.beginPath();
    ctx.moveTo(tip[0], tip[1]);
    ctx.lineTo(left[0], left[1]);
    ctx.lineTo(notch[0], notch[1]);
    ctx.lineTo(right[0], right[1]);
    ctx.closePath();
    ctx.fillStyle = css(modeRgb(pose.mode));
    ctx.fill();
    ctx.lineJoin = 'round';
    ctx.lineWidth = 1.3;
    ctx.strokeStyle = '#1a1a1a';
    ctx.stroke();
  }

  function currentPoses(t) {
    const poses = new Map();
    for (const r of robots) {
      const p = poseAt(r, t);
      if (p) poses.set(r.name, p);
    }
    return poses;
  }

  function draw() {
    drawPending = false;
    const t = state.t;
    const poses = currentPoses(t);
    ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    ctx.fillStyle = css(RGB.background);
    ctx.fillRect(0, 0, view.width, view.height);
    if (state.layers.grid) drawGrid();
    if (state.layers.scene) drawScene();
    if (state.layers.sets) drawSets(setsInForce(t, poses));
    if (state.layers.scene) { drawLinks(poses); drawIntruders(t); }
    if (state.layers.trails) drawTrails(t, poses);
    if (state.layers.starts) drawStarts();
    if (state.layers.events) drawEvents(t);
    if (state.layers.names) for (const [name, pose] of poses) {
      const p = worldToPixel(pose.x, pose.y);
      label(name, p[0], p[1]);
    }
    if (state.layers.robots) for (const pose of poses.values()) drawRobot(pose);
    updatePanel(t, poses);
  }

  let drawPending = false;
  function requestDraw() {
    if (drawPending) return;
    drawPending = true;
    requestAnimationFrame(() => { if (drawPending) draw(); });
  }

  // ------------------------------------------------------------ side panel
  const robotRows = new Map();
  (function buildRobotTable() {
    const body = document.querySelector('#robots tbody');
    for (const r of robots) {
      const tr = document.createElement('tr');
      const cells = {};
      for (const key of ['name', 'mode', 'behavior', 'x', 'y', 'theta']) {
        const td = document.createElement('td');
        if (key === 'x' || key === 'y' || key === 'theta') td.className = 'num';
        if (key === 'behavior') td.className = 'behavior';
        tr.appendChild(td);
        cells[key] = td;
      }
      cells.name.textContent = r.name;
      cells.chip = document.createElement('span');
      cells.chip.className = 'chip';
      cells.mode.appendChild(cells.chip);
      body.appendChild(tr);
      robotRows.set(r.name, cells);
    }
  })();

  const timeText = document.getElementById('time');
  const scrub = document.getElementById('scrub');
  const eventItems = [];
  let currentEvent = -2;

  function updatePanel(t, poses) {
    timeText.textContent = t.toFixed(2);
    if (document.activeElement !== scrub || state.playing) scrub.value = String(t);
    for (const [name, pose] of poses) {
      const c = robotRows.get(name);
      if (!c) continue;
      const mode = pose.mode === 0 ? 'viable' : 'not_viable';
      c.chip.className = 'chip ' + mode;
      c.chip.textContent = pose.mode === 0 ? 'z0' : 'z1';
      c.chip.title = mode;
      c.behavior.textContent = pose.behavior;
      c.behavior.title = pose.behavior;
      c.x.textContent = pose.x.toFixed(3);
      c.y.textContent = pose.y.toFixed(3);
      c.theta.textContent = pose.theta.toFixed(2);
    }
    const k = lastAtOrBefore(eventTimes, t);
    if (k !== currentEvent) {
      eventItems.forEach((li, i) => {
        li.classList.toggle('past', i <= k);
        li.classList.toggle('current', i === k);
      });
      if (k >= 0 && eventItems[k]) {
        const list = eventItems[k].parentElement;
        const top = eventItems[k].offsetTop - list.offsetTop;
        if (top < list.scrollTop || top > list.scrollTop + list.clientHeight - 20) list.scrollTop = top - 40;
      }
      currentEvent = k;
    }
  }

  (function buildEventList() {
    const list = document.getElementById('events');
    document.getElementById('event-count').textContent = '(' + events.length + ')';
    if (events.length === 0) document.getElementById('events-section').style.display = 'none';
    events.forEach((e) => {
      const li = document.createElement('li');
      const t = document.createElement('span');
      t.className = 't';
      t.textContent = e.t.toFixed(2) + ' s';
      const kind = document.createElement('span');
      kind.className = 'kind';
      kind.textContent = e.kind;
      kind.style.color = css(eventColour(e.kind));
      li.appendChild(t);
      li.appendChild(document.createTextNode((e.robot ? e.robot + ' ' : '')));
      li.appendChild(kind);
      if (e.detail) li.appendChild(document.createTextNode(' ' + e.detail));
      li.title = e.t + ' s';
      li.addEventListener('click', () => seek(e.t));
      list.appendChild(li);
      eventItems.push(li);
    });
  })();

  // A legend of what this run shows, each with the glyph drawn on the canvas.
  (function buildLegend() {
    const ul = document.getElementById('legend');
    const NS = 'http://www.w3.org/2000/svg';  // a namespace name, never fetched
    const add = (text, shapes) => {
      const li = document.createElement('li');
      const svg = document.createElementNS(NS, 'svg');
      svg.setAttribute('width', '28');
      svg.setAttribute('height', '16');
      svg.setAttribute('viewBox', '0 0 28 16');
      for (const [tag, attrs] of shapes) {
        const el = document.createElementNS(NS, tag);
        for (const k in attrs) el.setAttribute(k, attrs[k]);
        svg.appendChild(el);
      }
      li.appendChild(svg);
      const span = document.createElement('span');
      span.textContent = text;
      li.appendChild(span);
      ul.appendChild(li);
    };
    const robotGlyph = (c) => [['path', { d: 'M22 8 L6 1.5 L9.5 8 L6 14.5 Z', fill: css(c), stroke: '#1a1a1a', 'stroke-width': 1.2, 'stroke-linejoin': 'round' }]];
    const line = (c, extra) => [['line', Object.assign({ x1: 2, y1: 8, x2: 26, y2: 8, stroke: c, 'stroke-width': 2.2, 'stroke-linecap': 'round' }, extra || {})]];
    add('robot, viable (z\u2080)', robotGlyph(RGB.viable));
    add('robot, not viable (z\u2081)', robotGlyph(RGB.notViable));
    add('trail, viable', line(css(RGB.viable, TRAIL_ALPHA)));
    add('trail, not viable', line(css(RGB.notViable, TRAIL_ALPHA)));
    add('start', [['circle', { cx: 14, cy: 8, r: 4.5, fill: '#fff', stroke: '#1a1a1a', 'stroke-width': 1.5 }]]);
    if (sets.some((s) => s.role === 'soft'))
      add('viable set (soft)', [['rect', { x: 3, y: 2, width: 22, height: 12, fill: css(RGB.viable, 0.12), stroke: css(RGB.viable), 'stroke-width': 1.3 }]]);
    if (sets.some((s) => s.role === 'hard' && s.vertices.some((p) => realFacets(s, p).length > 0))) {
      const hatch = [];
      for (let x = 4; x < 26; x += 4) hatch.push(['line', { x1: x, y1: 10, x2: x - 3, y2: 14, stroke: css(RGB.hard), 'stroke-width': 1 }]);
      add('hard set (hatched outside)', [['line', { x1: 2, y1: 10, x2: 26, y2: 10, stroke: css(RGB.hard), 'stroke-width': 1.5 }]].concat(hatch));
    }
    if (scene.point_obstacles.length > 0)
      add('obstacle, safety circle', [['circle', { cx: 14, cy: 8, r: 6.5, fill: 'none', stroke: '#333', 'stroke-dasharray': '3 2' }], ['circle', { cx: 14, cy: 8, r: 2.5, fill: '#111' }]]);
    if (scene.polygon_obstacles.length > 0)
      add('obstacle, safety band', [['rect', { x: 2, y: 1, width: 24, height: 14, rx: 4, fill: css(RGB.obstacle, 0.22) }], ['rect', { x: 7, y: 4, width: 14, height: 8, fill: css(RGB.obstacle) }]]);
    if (scene.routes.length > 0)
      add('route, waypoints', line(css(RGB.route), { 'stroke-dasharray': '2 4', 'stroke-width': 1.5 }).concat([['rect', { x: 9, y: 3, width: 10, height: 10, fill: '#fff', stroke: css(RGB.route), 'stroke-width': 1.5 }]]));
    if (scene.intruders.length > 0) {
      add('intruder, true path', line(css(RGB.intruder, 0.55), { 'stroke-dasharray': '6 4', 'stroke-width': 1.5 }).concat([['circle', { cx: 14, cy: 8, r: 5, fill: css(RGB.intruder), stroke: '#fff', 'stroke-width': 1.5 }]]));
      add('estimate, uncertainty', [['circle', { cx: 14, cy: 8, r: 6.5, fill: css(RGB.intruder, 0.08), stroke: css(RGB.intruder) }], ['path', { d: 'M11 5 L17 11 M11 11 L17 5', stroke: css(RGB.intruder), 'stroke-width': 1.5 }]]);
    }
    if (scene.formation_links.length > 0)
      add('leader\u2013follower link', line('rgba(60,60,60,0.7)', { 'stroke-dasharray': '4 3', 'stroke-width': 1 }));
    if (events.length > 0)
      add('event (last ' + EVENT_FLASH + ' s)', [['path', { d: 'M14 2 L20 8 L14 14 L8 8 Z', fill: 'none', stroke: css([88, 28, 135]), 'stroke-width': 1.5 }]]);
  })();

  (function describeSampling() {
    const s = data.sampling;
    const notes = [];
    if (s.stride > 1) notes.push(`trajectory thinned to every ${s.stride}th sample (${s.rows_kept} of ${s.rows} rows)`);
    if (s.set_stride > 1) notes.push(`moving sets thinned to every ${s.set_stride}th snapshot (${s.set_vertices_kept} of ${s.set_vertices} vertices)`);
    if (s.events_kept < s.events) notes.push(`first ${s.events_kept} of ${s.events} events`);
    document.getElementById('sampling').textContent =
      `${robots.length} robot(s), ${s.rows_kept} samples, ${t0.toFixed(2)}\u2013${t1.toFixed(2)} s` +
      (notes.length ? '. Embedded data: ' + notes.join('; ') + '.' : '.');
  })();

  // -------------------------------------------------------------- timeline
  const markers = document.getElementById('markers');
  const THUMB = 14;  // px, the slider thumb of replay.css
  function markerX(t, width) {
    const f = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
    return THUMB / 2 + f * (width - THUMB);
  }
  function drawMarkers() {
    const rect = markers.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    markers.width = Math.max(1, Math.round(rect.width * dpr));
    markers.height = Math.max(1, Math.round(rect.height * dpr));
    const m = markers.getContext('2d');
    m.setTransform(dpr, 0, 0, dpr, 0, 0);
    m.clearRect(0, 0, rect.width, rect.height);
    for (const e of events) {
      const x = Math.round(markerX(e.t, rect.width)) + 0.5;
      m.beginPath();
      m.moveTo(x, 1); m.lineTo(x, rect.height - 1);
      m.lineWidth = 2;
      m.strokeStyle = css(eventColour(e.kind));
      m.stroke();
    }
  }
  function nearestEvent(px) {
    const rect = markers.getBoundingClientRect();
    let best = -1, bestD = 6;
    events.forEach((e, i) => {
      const d = Math.abs(markerX(e.t, rect.width) - px);
      if (d <= bestD) { best = i; bestD = d; }
    });
    return best;
  }
  markers.addEventListener('click', (ev) => {
    const k = nearestEvent(ev.offsetX);
    if (k >= 0) seek(events[k].t);
  });
  markers.addEventListener('mousemove', (ev) => {
    const k = nearestEvent(ev.offsetX);
    markers.title = k >= 0 ? `${events[k].t.toFixed(3)} s  ${events[k].robot} ${events[k].kind} ${events[k].detail}` : 'events';
  });

  // -------------------------------------------------------------- controls
  const playButton = document.getElementById('play');
  // Icons as inline SVG: a symbol font may not have ▶ or ⏸.
  const PLAY_ICON = '<svg width="14" height="14" viewBox="0 0 14 14" aria-hidden="true"><path d="M3 1.5 L12.5 7 L3 12.5 Z" fill="currentColor"/></svg>';
  const PAUSE_ICON = '<svg width="14" height="14" viewBox="0 0 14 14" aria-hidden="true"><rect x="2.5" y="2" width="3.2" height="10" fill="currentColor"/><rect x="8.3" y="2" width="3.2" height="10" fill="currentColor"/></svg>';
  playButton.innerHTML = PLAY_ICON;
  const speedSelect = document.getElementById('speed');
  const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50];
  (function buildSpeeds() {
    // The default plays the whole run in about 20 s, never slower than 1×.
    const want = Math.max(1, (t1 - t0) / 20);
    let best = SPEEDS[0];
    for (const s of SPEEDS) if (Math.abs(Math.log(s / want)) < Math.abs(Math.log(best / want))) best = s;
    for (const s of SPEEDS) {
      const o = document.createElement('option');
      o.value = String(s);
      o.textContent = s + '\u00d7';
      if (s === best) o.selected = true;
      speedSelect.appendChild(o);
    }
    state.speed = best;
  })();
  speedSelect.addEventListener('change', () => { state.speed = Number(speedSelect.value); });

  function clampTime(t) { return Math.min(t1, Math.max(t0, t)); }
  function seek(t) {
    state.t = clampTime(Number(t));
    draw();
  }
  function setPlaying(on) {
    if (on && state.t >= t1) state.t = t0;
    state.playing = on;
    playButton.innerHTML = on ? PAUSE_ICON : PLAY_ICON;
    playButton.setAttribute('aria-label', on ? 'pause' : 'play');
    state.lastFrame = null;
    if (on) requestAnimationFrame(tick);
  }
  function tick(now) {
    if (!state.playing) return;
    if (state.lastFrame !== null) {
      // A long gap (a hidden tab) does not jump the replay forward.
      const dt = Math.min(0.1, (now - state.lastFrame) / 1000);
      state.t = clampTime(state.t + dt * state.speed);
    }
    state.lastFrame = now;
    draw();
    if (state.t >= t1) { setPlaying(false); return; }
    requestAnimationFrame(tick);
  }

  playButton.addEventListener('click', () => setPlaying(!state.playing));
  document.getElementById('restart').addEventListener('click', () => seek(t0));
  document.getElementById('fit').addEventListener('click', () => { fitView(); draw(); });
  document.getElementById('trail').addEventListener('change', (ev) => { state.trail = ev.target.value; draw(); });
  document.getElementById('names').addEventListener('change', (ev) => { state.layers.names = ev.target.checked; draw(); });
  scrub.min = String(t0);
  scrub.max = String(t1 > t0 ? t1 : t0 + 1);
  scrub.value = String(t0);
  scrub.addEventListener('input', () => { if (state.playing) setPlaying(false); seek(scrub.value); });
  document.getElementById('duration').textContent = t1.toFixed(2);
  document.getElementById('title').textContent = data.title;

  function step(direction) {
    if (times.length === 0) return;
    const k = lastAtOrBefore(times, state.t);
    let next;
    if (direction > 0) next = k + 1 < times.length ? times[k + 1] : times[times.length - 1];
    else next = k >= 0 && times[k] < state.t ? times[k] : times[Math.max(0, k - 1)];
    seek(next);
  }
  window.addEventListener('keydown', (ev) => {
    if (ev.target && (ev.target.tagName === 'SELECT' || ev.target.tagName === 'INPUT' && ev.target.type !== 'range')) return;
    if (ev.key === ' ') { setPlaying(!state.playing); ev.preventDefault(); }
    else if (ev.key === 'ArrowRight') { setPlaying(false); step(1); ev.preventDefault(); }
    else if (ev.key === 'ArrowLeft') { setPlaying(false); step(-1); ev.preventDefault(); }
    else if (ev.key === 'Home') { seek(t0); ev.preventDefault(); }
    else if (ev.key === 'End') { seek(t1); ev.preventDefault(); }
  });

  // Zoom about the cursor (the world point under it stays put), pan by drag.
  canvas.addEventListener('wheel', (ev) => {
    ev.preventDefault();
    const rect = canvas.getBoundingClientRect();
    const px = ev.clientX - rect.left, py = ev.clientY - rect.top;
    const before = pixelToWorld(px, py);
    const factor = Math.exp(-ev.deltaY * (ev.deltaMode === 1 ? 0.05 : 0.0015));
    view.scale = Math.min(1e9, Math.max(1e-6, view.scale * factor));
    const after = pixelToWorld(px, py);
    view.cx += before[0] - after[0];
    view.cy += before[1] - after[1];
    view.userMoved = true;
    requestDraw();
  }, { passive: false });
  let drag = null;
  canvas.addEventListener('pointerdown', (ev) => {
    drag = { x: ev.clientX, y: ev.clientY, cx: view.cx, cy: view.cy };
    canvas.setPointerCapture(ev.pointerId);
    canvas.classList.add('dragging');
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (!drag) return;
    view.cx = drag.cx - (ev.clientX - drag.x) / view.scale;
    view.cy = drag.cy + (ev.clientY - drag.y) / view.scale;
    view.userMoved = true;
    requestDraw();
  });
  const endDrag = () => { drag = null; canvas.classList.remove('dragging'); };
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', endDrag);
  canvas.addEventListener('dblclick', () => { fitView(); draw(); });

  new ResizeObserver(() => { resize(); drawMarkers(); }).observe(canvas);
  resize();
  drawMarkers();
  draw();

  // ------------------------------------------------------------ test hook
  // For tests/replay and for anyone scripting the page: positions in CSS
  // pixels from the canvas's top-left corner.
  window.viabotReplay = {
    ready: true,
    t0: t0,
    t1: t1,
    times: times,
    robots: robots.map((r) => r.name),
    colors: { viable: RGB.viable, notViable: RGB.notViable, background: RGB.background },
    glyph: Object.assign({}, GLYPH),
    seek: (t) => { seek(t); return state.t; },
    time: () => state.t,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    playing: () => state.playing,
    worldToPixel: (x, y) => worldToPixel(x, y),
    robotPixel: (name) => {
      const r = robotByName.get(name);
      const p = r && poseAt(r, state.t);
      return p ? worldToPixel(p.x, p.y) : null;
    },
    robotState: (name) => {
      const r = robotByName.get(name);
      return (r && poseAt(r, state.t)) || null;
    },
    setLayer: (name, visible) => {
      if (!(name in state.layers)) throw new Error('unknown layer ' + name + '; layers: ' + Object.keys(state.layers).join(', '));
      state.layers[name] = Boolean(visible);
      draw();
    },
    layers: () => Object.assign({}, state.layers),
    render: () => draw(),
  };
})();
