/* drivermodel run viewer. Reads the run's data from the page (script#dm-data), draws the top
 * view, the wheel and arms, the decision panel, and plays the run. No network access.
 * Page state for tests and scripts: window.drivermodelViewer.state (t, frame, playing, speed,
 * drawn: what the last draw put where, in world and canvas pixel coordinates). */
(function () {
  "use strict";
  const D = JSON.parse(document.getElementById("dm-data").textContent);
  const T = D.t, N = T.length;
  const S = { frame: 0, t: T[0], playing: false, speed: 1, drawn: {}, draws: 0 };
  const COL = { ego: "#d62728", egoEdge: "#7f0000", conflicting: "#1f6fb4", other: "#a3a3a3",
    otherEdge: "#606060", zone: "rgba(255,140,0,0.28)", zoneEdge: "#e07b00",
    critical: "#ffb000", cursor: "#d62728", go: "#2e7d32" };
  const PHASE_COLOURS = ["#4e79a7", "#f28e2b", "#59a14f", "#b07aa1", "#e15759", "#76b7b2",
    "#9c755f", "#edc948"];
  const $ = (id) => document.getElementById(id);
  const fin = (v) => v !== null && v !== undefined && Number.isFinite(v);
  const fmt = (v, d) => (fin(v) ? v.toFixed(d) : "-");
  const phaseName = (i) => (D.phase.index[i] >= 0 ? D.phase.names[D.phase.index[i]] : "");
  const phaseColour = (k) => PHASE_COLOURS[k % PHASE_COLOURS.length];

  // ---------------------------------------------------------------- canvas helpers
  function setup(canvas) {
    const r = canvas.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(r.width * dpr));
    canvas.height = Math.max(1, Math.round(r.height * dpr));
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return { ctx, w: r.width, h: r.height };
  }
  function poly(ctx, pts, tf) {
    ctx.beginPath();
    pts.forEach((p, i) => { const q = tf(p[0], p[1]); i ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1]); });
  }
  function rectCorners(cx, cy, psi, L, W) {
    const c = Math.cos(psi), s = Math.sin(psi), hl = L / 2, hw = W / 2;
    return [[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]].map(([a, b]) => [cx + a * c - b * s, cy + a * s + b * c]);
  }

  // ---------------------------------------------------------------- top view
  const top = { canvas: $("top-canvas") };
  function topBounds(withEgo) {
    // the junction: its outline and the turn's conflict zones (with the ego's whole recorded
    // path for the "whole run" fit)
    const xs = [], ys = [];
    const add = (x, y) => { if (fin(x) && fin(y)) { xs.push(x); ys.push(y); } };
    D.geometry.zones.forEach((z) => z.polygon.forEach((p) => add(p[0], p[1])));
    D.geometry.junction.forEach((p) => add(p[0], p[1]));
    if (withEgo || !xs.length) D.ego.cx.forEach((x, i) => add(x, D.ego.cy[i]));
    if (!xs.length) D.geometry.reference_path.forEach((p) => add(p[0], p[1]));
    let x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    const m = 18, minSpan = 70;
    x0 -= m; x1 += m; y0 -= m; y1 += m;
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const sx = Math.max(x1 - x0, minSpan), sy = Math.max(y1 - y0, minSpan);
    return { cx, cy, sx, sy };
  }
  const FITS = { junction: topBounds(false), run: topBounds(true) };
  let TB = FITS.junction;
  // the view: fitted to the junction (or, from the menu, to the ego's whole path, or following
  // the ego); the mouse wheel zooms about the pointer, dragging pans, a double click fits again
  const V = { cx: TB.cx, cy: TB.cy, zoom: 1 };
  function topTransform(w, h) {
    const k = Math.min(w / TB.sx, h / TB.sy) * V.zoom;
    const i = S.frame;
    if ($("fit").value === "follow" && D.ego.present[i]) { V.cx = D.ego.cx[i]; V.cy = D.ego.cy[i]; }
    return { k, tf: (x, y) => [w / 2 + (x - V.cx) * k, h / 2 - (y - V.cy) * k] };
  }
  function refit() {
    const mode = $("fit").value;
    TB = mode === "run" ? FITS.run : FITS.junction;
    V.cx = TB.cx; V.cy = TB.cy; V.zoom = 1;
  }
  (function viewControls() {
    const c = top.canvas; let drag = null;
    const size = () => c.getBoundingClientRect();
    c.addEventListener("wheel", (e) => {
      e.preventDefault();
      const r = size(), { k } = topTransform(r.width, r.height);
      const u = e.clientX - r.left, v = e.clientY - r.top;
      const x = V.cx + (u - r.width / 2) / k, y = V.cy - (v - r.height / 2) / k;
      V.zoom = Math.max(0.2, Math.min(40, V.zoom * (e.deltaY < 0 ? 1.25 : 0.8)));
      const k2 = topTransform(r.width, r.height).k;
      V.cx = x - (u - r.width / 2) / k2; V.cy = y + (v - r.height / 2) / k2; draw();
    }, { passive: false });
    c.addEventListener("mousedown", (e) => { drag = { u: e.clientX, v: e.clientY, cx: V.cx, cy: V.cy }; });
    window.addEventListener("mouseup", () => { drag = null; });
    window.addEventListener("mousemove", (e) => {
      if (!drag) return;
      const r = size(), { k } = topTransform(r.width, r.height);
      V.cx = drag.cx - (e.clientX - drag.u) / k; V.cy = drag.cy + (e.clientY - drag.v) / k; draw();
    });
    c.addEventListener("dblclick", () => { refit(); draw(); });
    $("fit").addEventListener("change", () => { refit(); draw(); });
  })();
  function drawRoadUser(ctx, tf, k, cx, cy, psi, L, W, fill, edge, lw) {
    const c = rectCorners(cx, cy, psi, L, W);
    poly(ctx, c, tf); ctx.closePath();
    ctx.fillStyle = fill; ctx.fill();
    ctx.lineWidth = lw; ctx.strokeStyle = edge; ctx.stroke();
    // the front: a bar across the front quarter (windscreen)
    const f = rectCorners(cx + 0.25 * L * Math.cos(psi), cy + 0.25 * L * Math.sin(psi), psi, 0.12 * L, 0.8 * W);
    poly(ctx, f, tf); ctx.closePath(); ctx.fillStyle = "rgba(255,255,255,0.75)"; ctx.fill();
  }
  function drawTop() {
    const { ctx, w, h } = setup(top.canvas);
    const { k, tf } = topTransform(w, h);
    const i = S.frame, g = D.geometry;
    ctx.fillStyle = "#e9eee4"; ctx.fillRect(0, 0, w, h);
    if (g.junction.length) { poly(ctx, g.junction, tf); ctx.closePath(); ctx.fillStyle = "#c9c9c6"; ctx.fill(); }
    ctx.lineCap = "butt";
    for (const [id, pts] of Object.entries(g.lanes)) {
      if (id.startsWith(":")) continue;
      poly(ctx, pts, tf); ctx.strokeStyle = "#c9c9c6"; ctx.lineWidth = (g.lane_widths[id] || 3.2) * k; ctx.stroke();
    }
    for (const [id, pts] of Object.entries(g.lanes)) {
      poly(ctx, pts, tf); ctx.setLineDash(id.startsWith(":") ? [2, 3] : [6, 6]);
      ctx.strokeStyle = id.startsWith(":") ? "rgba(90,90,90,0.35)" : "rgba(255,255,255,0.9)";
      ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
    }
    for (const z of g.zones) {
      poly(ctx, z.polygon, tf); ctx.closePath(); ctx.fillStyle = COL.zone; ctx.fill();
      ctx.strokeStyle = COL.zoneEdge; ctx.lineWidth = 1; ctx.stroke();
    }
    if (g.stop_line) {
      const s = g.stop_line, n = [-Math.sin(s.heading), Math.cos(s.heading)];
      poly(ctx, [[s.x - 1.6 * n[0], s.y - 1.6 * n[1]], [s.x + 1.6 * n[0], s.y + 1.6 * n[1]]], tf);
      ctx.strokeStyle = "#fff"; ctx.lineWidth = Math.max(2, 0.4 * k); ctx.stroke();
    }
    poly(ctx, g.reference_path, tf); ctx.setLineDash([7, 5]); ctx.strokeStyle = "#222";
    ctx.lineWidth = 1.3; ctx.stroke(); ctx.setLineDash([]);
    // the ego's trail (centre of gravity) up to now
    ctx.beginPath(); let started = false;
    for (let j = 0; j <= i; j++) {
      if (!D.ego.present[j]) continue;
      const q = tf(D.ego.x[j], D.ego.y[j]);
      started ? ctx.lineTo(q[0], q[1]) : ctx.moveTo(q[0], q[1]); started = true;
    }
    ctx.strokeStyle = "rgba(214,39,40,0.75)"; ctx.lineWidth = 2.2; ctx.stroke();
    // foes
    const crit = D.gap_foe[i];
    const foesDrawn = [];
    D.foes.forEach((f, fi) => {
      const j = i - f.f0;
      if (j < 0 || j >= f.n || !fin(f.x[j])) return;
      const conf = f.role === "conflicting";
      drawRoadUser(ctx, tf, k, f.x[j], f.y[j], f.psi[j], f.length, f.width,
        conf ? COL.conflicting : COL.other, conf ? "#0b3d6b" : COL.otherEdge, 1);
      foesDrawn.push(f.id);
      if (fi === crit) {
        const c = rectCorners(f.x[j], f.y[j], f.psi[j], f.length + 1.2, f.width + 1.2);
        poly(ctx, c, tf); ctx.closePath(); ctx.strokeStyle = COL.critical; ctx.lineWidth = 3; ctx.stroke();
        const q = tf(f.x[j], f.y[j]), tta = D.series.gap_tta ? D.series.gap_tta[i] : null;
        const off = q[0] < 0 || q[0] > w || q[1] < 0 || q[1] > h;
        label(ctx, q[0] + 10, Math.max(30, Math.min(h - 30, q[1] - 10)), (off ? "critical (off view): " : "critical: ") + f.id + ", TTA " + (fin(tta) ? tta.toFixed(1) + " s" : "-"), COL.critical);
      }
    });
    // the ego
    S.drawn.ego = null;
    if (D.ego.present[i]) {
      drawRoadUser(ctx, tf, k, D.ego.cx[i], D.ego.cy[i], D.ego.psi[i], D.ego.length, D.ego.width, COL.ego, COL.egoEdge, 1.5);
      const q = tf(D.ego.cx[i], D.ego.cy[i]);
      S.drawn.ego = { x: D.ego.cx[i], y: D.ego.cy[i], psi: D.ego.psi[i], u: q[0], v: q[1] };
      if (q[0] < 0 || q[0] > w || q[1] < 0 || q[1] > h) {
        label(ctx, Math.max(8, Math.min(w - 120, q[0])), Math.max(30, Math.min(h - 30, q[1])), "ego (off view)", COL.ego);
      }
    } else {
      label(ctx, 12, h - 40, "ego not recorded at this time (handed back to SUMO after its exit)", "#7f0000");
    }
    S.drawn.foes = foesDrawn;
    // conflict events: a ring from 0.3 s before to 2.5 s after
    // (rings where they happen, numbered; their values listed in the lower right corner)
    const shown = [], lines = [];
    for (const e of D.events) {
      const dt = S.t - e.t;
      if (dt < -0.3 || dt > 2.5) continue;
      const q = tf(e.x, e.y), col = e.severe ? "#c62828" : "#ef6c00", num = String(lines.length + 1);
      ctx.beginPath(); ctx.arc(q[0], q[1], Math.max(10, 2.5 * k), 0, 2 * Math.PI);
      ctx.strokeStyle = col; ctx.lineWidth = 3; ctx.stroke();
      ctx.font = "600 11px system-ui, sans-serif"; ctx.fillStyle = col;
      ctx.fillText(num, q[0] + Math.max(10, 2.5 * k) * 0.75, q[1] - Math.max(10, 2.5 * k) * 0.75);
      lines.push([num + "  " + e.kind + (fin(e.value) ? " " + e.value.toFixed(2) + " s" : "") + "  " + e.foe + (e.zone ? "  zone " + e.zone : "") + "  (t = " + e.t.toFixed(2) + " s)", col]);
      shown.push(e.kind);
    }
    if (lines.length > 6) lines.splice(0, lines.length - 6, ["(" + (lines.length - 6) + " earlier events)", "#555"]);
    if (lines.length) {
      ctx.font = "600 12px system-ui, sans-serif";
      const bw = Math.max(...lines.map((l) => ctx.measureText(l[0]).width)) + 12, bh = 16 * lines.length + 8;
      ctx.fillStyle = "rgba(255,255,255,0.9)"; ctx.fillRect(w - bw - 8, h - bh - 8, bw, bh);
      lines.forEach(([text, col], j) => { ctx.fillStyle = col; ctx.fillText(text, w - bw - 2, h - bh + 8 + 16 * j); });
    }
    S.drawn.events = shown;
    // scale bar and legend
    const bar = 10 * k;
    ctx.fillStyle = "#222"; ctx.fillRect(12, h - 18, bar, 3);
    ctx.font = "12px system-ui, sans-serif"; ctx.fillText("10 m", 16 + bar, h - 13);
    legend(ctx, [[COL.ego, "ego"], [COL.conflicting, "conflicting road user (entered a conflict zone or judged)"],
      [COL.other, "other road user"], [COL.critical, "critical road user now (the gap judged)", true]]);
  }
  function label(ctx, x, y, text, col) {
    ctx.font = "600 12px system-ui, sans-serif";
    const w = ctx.measureText(text).width, cw = ctx.canvas.width / (window.devicePixelRatio || 1);
    x = Math.max(4, Math.min(x, cw - w - 6));
    ctx.fillStyle = "rgba(255,255,255,0.85)"; ctx.fillRect(x - 3, y - 12, w + 6, 16);
    ctx.fillStyle = col; ctx.fillText(text, x, y);
  }
  function wrap(ctx, text, width) {
    const out = []; let line = "";
    for (const word of text.split(" ")) {
      const next = line ? line + " " + word : word;
      if (ctx.measureText(next).width > width && line) { out.push(line); line = word; } else line = next;
    }
    if (line) out.push(line);
    return out;
  }
  function legend(ctx, items) {
    ctx.font = "12px system-ui, sans-serif";
    const w = Math.max(...items.map((it) => ctx.measureText(it[1]).width)) + 34;
    ctx.fillStyle = "rgba(255,255,255,0.88)"; ctx.fillRect(8, 8, w, 8 + 17 * items.length);
    items.forEach(([c, t, ring], j) => {
      const y = 14 + 17 * j;
      if (ring) { ctx.strokeStyle = c; ctx.lineWidth = 3; ctx.strokeRect(15, y + 1, 14, 9); }
      else { ctx.fillStyle = c; ctx.fillRect(15, y, 14, 11); }
      ctx.fillStyle = "#222"; ctx.fillText(t, 36, y + 10);
    });
  }

  // ---------------------------------------------------------------- wheel and arms
  const A = D.arms, arm = { canvas: $("arm-canvas") };
  function armPoints(a, i) {
    // shoulder, elbow, grip point in the wheel plane (as drivermodel.body.paths._point)
    const q1 = a.q1[i], q2 = a.q2[i];
    if (!fin(q1) || !fin(q2)) return null;
    const [ea, eb] = A.elbow, L = A.hand_length, [a0, b0, c0, d0, tx, ty] = a.affine;
    const rot = (ang, x, y) => [Math.cos(ang) * x - Math.sin(ang) * y, Math.sin(ang) * x + Math.cos(ang) * y];
    const e = rot(q1, ea, eb), hnd = rot(q1 + q2, 0, -L);
    const local = (body, x, y) => (body === 0 ? [x, y] : body === 1 ? rot(q1, x, y) : (() => { const r = rot(q1 + q2, x, y); return [e[0] + r[0], e[1] + r[1]]; })());
    const place = (p) => [a0 * p[0] + b0 * p[1] + tx, c0 * p[0] + d0 * p[1] + ty];
    return { shoulder: place([0, 0]), elbow: place(e), hand: place([e[0] + hnd[0], e[1] + hnd[1]]),
      muscle: (pts) => pts.map((p) => place(local(p[0], p[1], p[2]))) };
  }
  function actColour(a) {
    // 0 -> pale blue-grey, 1 -> dark red (sequential)
    const t = Math.max(0, Math.min(1, fin(a) ? a : 0));
    const c0 = [200, 210, 225], c1 = [255, 170, 40], c2 = [180, 0, 20];
    const m = t < 0.5 ? c0.map((v, j) => v + (c1[j] - v) * t * 2) : c1.map((v, j) => v + (c2[j] - v) * (t - 0.5) * 2);
    return "rgb(" + m.map(Math.round).join(",") + ")";
  }
  let armBox = null;
  function computeArmBox() {
    const R = A.available ? A.wheel_radius : 0.19;
    let x0 = -R, x1 = R, y0 = -R, y1 = R;
    if (A.available) {
      for (const a of A.arms) for (let i = 0; i < N; i += 5) {
        const p = armPoints(a, i); if (!p) continue;
        for (const q of [p.shoulder, p.elbow, p.hand]) { x0 = Math.min(x0, q[0]); x1 = Math.max(x1, q[0]); y0 = Math.min(y0, q[1]); y1 = Math.max(y1, q[1]); }
      }
    }
    const m = 0.05; return { x0: x0 - m, x1: x1 + m, y0: y0 - m, y1: y1 + m };
  }
  function drawArms() {
    const { ctx, w, h } = setup(arm.canvas);
    const i = S.frame;
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, w, h);
    if (!armBox) armBox = computeArmBox();
    const barsW = A.available ? Math.min(230, w * 0.42) : 0;
    const pw = w - barsW - 10, ph = h - 28;
    const k = Math.min(pw / (armBox.x1 - armBox.x0), ph / (armBox.y1 - armBox.y0));
    const ox = 5 + pw / 2 - ((armBox.x0 + armBox.x1) / 2) * k, oy = 4 + ph / 2 + ((armBox.y0 + armBox.y1) / 2) * k;
    const tf = (x, y) => [ox + x * k, oy - y * k];
    const R = A.available ? A.wheel_radius : 0.19;
    const wa = D.series.wheel_angle ? D.series.wheel_angle[i] : null;
    const wt = D.series.wheel_target ? D.series.wheel_target[i] : null;
    const c = tf(0, 0);
    // the wheel: rim, hub, three spokes and a top-centre mark, turned by the wheel angle
    ctx.beginPath(); ctx.arc(c[0], c[1], R * k, 0, 2 * Math.PI);
    ctx.strokeStyle = "#333"; ctx.lineWidth = Math.max(4, 0.03 * k); ctx.stroke();
    const ang = fin(wa) ? wa : 0;
    for (const s of [-Math.PI / 2, Math.PI / 6 + Math.PI, -Math.PI / 6]) {
      const p = tf(0.92 * R * Math.cos(s + ang), 0.92 * R * Math.sin(s + ang));
      ctx.beginPath(); ctx.moveTo(c[0], c[1]); ctx.lineTo(p[0], p[1]); ctx.strokeStyle = "#777"; ctx.lineWidth = 4; ctx.stroke();
    }
    ctx.beginPath(); ctx.arc(c[0], c[1], 0.22 * R * k, 0, 2 * Math.PI); ctx.fillStyle = "#555"; ctx.fill();
    const topMark = tf(R * Math.cos(Math.PI / 2 + ang), R * Math.sin(Math.PI / 2 + ang));
    ctx.beginPath(); ctx.arc(topMark[0], topMark[1], 6, 0, 2 * Math.PI); ctx.fillStyle = COL.ego; ctx.fill();
    if (fin(wt)) {
      const p = tf(1.13 * R * Math.cos(Math.PI / 2 + wt), 1.13 * R * Math.sin(Math.PI / 2 + wt));
      ctx.beginPath(); ctx.arc(p[0], p[1], 5, 0, 2 * Math.PI); ctx.strokeStyle = COL.go; ctx.lineWidth = 2; ctx.stroke();
    }
    S.drawn.wheel = { angle: wa, mark: topMark };
    ctx.font = "12px system-ui, sans-serif"; ctx.fillStyle = "#222";
    ctx.fillText("wheel " + fmt(wa, 2) + " rad (" + (fin(wa) ? (wa * 180 / Math.PI).toFixed(0) : "-") + " deg)" +
      (fin(wt) ? ", target " + wt.toFixed(2) + " rad (green ring)" : "") + "; red dot: top of the wheel", 8, h - 8);
    S.drawn.hands = [];
    if (!A.available) {
      ctx.font = "12px system-ui, sans-serif"; ctx.fillStyle = "#555";
      wrap(ctx, A.reason, w - 16).forEach((line, j) => ctx.fillText(line, 8, 18 + 15 * j));
      return;
    }
    for (const a of A.arms) {
      const p = armPoints(a, i);
      if (!p) { S.drawn.hands.push(null); continue; }
      for (const m of A.muscles) {
        const act = a.activations[m.name] ? a.activations[m.name][i] : null;
        poly(ctx, p.muscle(m.points), tf); ctx.strokeStyle = actColour(act); ctx.lineWidth = 2 + 4 * (fin(act) ? act : 0); ctx.stroke();
      }
      poly(ctx, [p.shoulder, p.elbow, p.hand], tf);
      ctx.strokeStyle = "rgba(40,40,40,0.9)"; ctx.lineWidth = 6; ctx.lineCap = "round"; ctx.lineJoin = "round"; ctx.stroke();
      ctx.strokeStyle = "rgba(235,235,235,0.9)"; ctx.lineWidth = 2; ctx.stroke();
      for (const q of [p.shoulder, p.elbow]) { const u = tf(q[0], q[1]); ctx.beginPath(); ctx.arc(u[0], u[1], 4.5, 0, 2 * Math.PI); ctx.fillStyle = "#333"; ctx.fill(); }
      const u = tf(p.hand[0], p.hand[1]), gripped = a.grip[i] === "gripped";
      ctx.beginPath(); ctx.arc(u[0], u[1], 7, 0, 2 * Math.PI);
      if (gripped) { ctx.fillStyle = "#1b5e20"; ctx.fill(); } else { ctx.strokeStyle = "#e65100"; ctx.lineWidth = 3; ctx.stroke(); }
      const sh = tf(p.shoulder[0], p.shoulder[1]);
      ctx.fillStyle = "#222"; ctx.font = "600 12px system-ui, sans-serif";
      const txt = a.side + " hand: " + (a.grip[i] || "-");
      ctx.fillText(txt, Math.min(Math.max(4, sh[0] - ctx.measureText(txt).width / 2), pw - ctx.measureText(txt).width), Math.min(h - 24, sh[1] + 18));
      S.drawn.hands.push({ side: a.side, x: p.hand[0], y: p.hand[1], grip: a.grip[i] });
    }
    // activation bars per arm
    const x0 = w - barsW, names = A.muscles.map((m) => m.name);
    const rowH = Math.min(13, (h - 50) / (names.length + 1));
    ctx.font = "11px system-ui, sans-serif"; ctx.fillStyle = "#222";
    ctx.fillText("muscle activation [0-1]", x0, 14);
    const colW = (barsW - 62) / A.arms.length;
    A.arms.forEach((a, j) => { ctx.fillStyle = "#444"; ctx.fillText(a.side, x0 + 58 + j * colW, 28); });
    names.forEach((nm, r) => {
      const y = 34 + r * rowH;
      ctx.fillStyle = "#333"; ctx.fillText(nm, x0, y + rowH - 3);
      A.arms.forEach((a, j) => {
        const v = a.activations[nm] ? a.activations[nm][i] : null, bx = x0 + 58 + j * colW;
        ctx.fillStyle = "#eee"; ctx.fillRect(bx, y + 1, colW - 6, rowH - 3);
        if (fin(v)) { ctx.fillStyle = actColour(v); ctx.fillRect(bx, y + 1, (colW - 6) * Math.min(1, v), rowH - 3); }
      });
    });
    const ly = 40 + names.length * rowH;
    for (let s = 0; s <= 20; s++) { ctx.fillStyle = actColour(s / 20); ctx.fillRect(x0 + 58 + s * (barsW - 70) / 21, ly, (barsW - 70) / 21 + 1, 8); }
    ctx.fillStyle = "#333"; ctx.fillText("0", x0 + 46, ly + 8); ctx.fillText("1", x0 + barsW - 8, ly + 8);
  }

  // ---------------------------------------------------------------- decision panel
  const dec = { canvas: $("dec-canvas"), cache: null };
  const ROWS = [
    { title: "decision variable x and its bounds", unit: "", untilGo: true, lines: [["dv", "x", "#1f1f1f", []], ["bound_upper", "go bound", "#2e7d32", [5, 3]], ["bound_lower", "wait bound", "#c62828", [5, 3]]],
      missing: "no decision model in this run (no dv column)" },
    { title: "drift A(t) and its coupling part", unit: "1/s", lines: [["drift", "drift", "#1f6fb4", []], ["coupling_drift", "coupling", "#ef6c00", [4, 3]]],
      missing: "no drift in this run (no drift column)" },
    { title: "gap evidence: TTA of the critical road user", unit: "s", lines: [["gap_tta", "TTA", "#6a1b9a", []]],
      missing: "no gap evidence recorded" },
    { title: "go signal", unit: "", lines: [["go_signal", "go signal g", "#2e7d32", []], ["go", "went (flag)", "#888", [2, 2]]],
      missing: "no go signal recorded" },
  ];
  function seriesOf(col) { return D.series[col] || D.flags[col] || null; }
  function decLayout(w, h) {
    const left = 46, right = 10, topPad = 4, bottom = 18, gap = 6;
    const rh = (h - topPad - bottom - gap * (ROWS.length - 1)) / ROWS.length;
    const t0 = T[0], t1 = T[N - 1] > T[0] ? T[N - 1] : T[0] + 1;
    const xt = (t) => left + (t - t0) / (t1 - t0) * (w - left - right);
    return { left, right, topPad, bottom, gap, rh, xt, t0, t1 };
  }
  function renderDecStatic(w, h) {
    const off = document.createElement("canvas"), dpr = window.devicePixelRatio || 1;
    off.width = Math.round(w * dpr); off.height = Math.round(h * dpr);
    const ctx = off.getContext("2d"); ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const L = decLayout(w, h);
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, w, h);
    const rows = [];
    ROWS.forEach((row, r) => {
      const y0 = L.topPad + r * (L.rh + L.gap), y1 = y0 + L.rh;
      const present = row.lines.filter(([c]) => seriesOf(c));
      let lo = Infinity, hi = -Infinity;
      // the decision row is scaled to the decision (up to 1 s after the go): afterwards x keeps
      // integrating far past the bound, and is clipped at the panel's edge (its readout is exact)
      // and to at most 3 bounds either side (the bounds stay visible whatever x does)
      const until = row.untilGo && fin(D.meta.t_go) ? D.meta.t_go + 1.0 : Infinity;
      let clipped = false, reach = Infinity;
      if (row.untilGo) {
        let b = 0;
        for (const c of ["bound_upper", "bound_lower"]) for (const v of seriesOf(c) || []) if (fin(v)) b = Math.max(b, Math.abs(v));
        if (b > 0) reach = 3 * b;
      }
      for (const [c] of present) seriesOf(c).forEach((v, i) => {
        if (!fin(v)) return;
        if (T[i] > until || Math.abs(v) > reach) { clipped = true; if (T[i] > until) return; }
        lo = Math.min(lo, Math.max(v, -reach)); hi = Math.max(hi, Math.min(v, reach));
      });
      if (!(hi > lo)) { lo = fin(lo) ? lo - 1 : 0; hi = fin(hi) ? hi + 1 : 1; }
      const pad = 0.08 * (hi - lo); lo -= pad; hi += pad;
      const yv = (v) => y1 - (v - lo) / (hi - lo) * L.rh;
      rows.push({ y0, y1, yv, present });
      // phase bands
      for (let i = 0; i < N; i++) {
        const k = D.phase.index[i]; if (k < 0) continue;
        const xa = L.xt(T[i]), xb = L.xt(i + 1 < N ? T[i + 1] : T[i]);
        ctx.fillStyle = phaseColour(k) + "14"; ctx.fillRect(xa, y0, Math.max(1, xb - xa), L.rh);
      }
      ctx.strokeStyle = "#ccc"; ctx.lineWidth = 1; ctx.strokeRect(L.left, y0, w - L.left - L.right, L.rh);
      ctx.font = "11px system-ui, sans-serif"; ctx.fillStyle = "#333";
      ctx.fillText(row.title + (row.unit ? " [" + row.unit + "]" : "") + (clipped ? " (x clipped beyond 3 bounds, and 1 s after the go)" : ""), L.left + 4, y0 + 12);
      if (!present.length) { ctx.fillStyle = "#888"; ctx.fillText(row.missing, L.left + 4, y0 + 28); return; }
      ctx.fillStyle = "#555"; ctx.textAlign = "right";
      const nice = (v) => String(Number(v.toPrecision(2)));
      ctx.fillText(nice(hi), L.left - 3, y0 + 10); ctx.fillText(nice(lo), L.left - 3, y1);
      ctx.textAlign = "left";
      if (lo < 0 && hi > 0) { ctx.strokeStyle = "#ddd"; ctx.beginPath(); ctx.moveTo(L.left, yv(0)); ctx.lineTo(w - L.right, yv(0)); ctx.stroke(); }
      for (const [c, , colour, dash] of present) {
        const v = seriesOf(c); ctx.save(); ctx.beginPath(); ctx.rect(L.left, y0, w - L.left - L.right, L.rh); ctx.clip();
        ctx.beginPath(); let on = false;
        for (let i = 0; i < N; i++) {
          if (!fin(v[i])) { on = false; continue; }
          const x = L.xt(T[i]), y = yv(v[i]); on ? ctx.lineTo(x, y) : ctx.moveTo(x, y); on = true;
        }
        ctx.setLineDash(dash); ctx.strokeStyle = colour; ctx.lineWidth = 1.6; ctx.stroke(); ctx.setLineDash([]);
        ctx.restore();
      }
      if (fin(D.meta.t_go)) {
        const x = L.xt(D.meta.t_go); ctx.setLineDash([2, 3]); ctx.strokeStyle = COL.go;
        ctx.beginPath(); ctx.moveTo(x, y0); ctx.lineTo(x, y1); ctx.stroke(); ctx.setLineDash([]);
      }
    });
    // time axis
    ctx.fillStyle = "#444"; ctx.font = "11px system-ui, sans-serif";
    const span = L.t1 - L.t0, step = span > 40 ? 10 : span > 15 ? 5 : span > 6 ? 2 : 1;
    for (let t = Math.ceil(L.t0 / step) * step; t <= L.t1; t += step) ctx.fillText(t.toFixed(0), L.xt(t) - 5, h - 4);
    ctx.fillText("t [s]", 4, h - 4);
    return { off, rows, L };
  }
  function drawDec() {
    const { ctx, w, h } = setup(dec.canvas);
    if (!dec.cache || dec.cache.w !== w || dec.cache.h !== h) dec.cache = { ...renderDecStatic(w, h), w, h };
    ctx.drawImage(dec.cache.off, 0, 0, w, h);
    const { rows, L } = dec.cache, i = S.frame, x = L.xt(T[i]);
    ctx.strokeStyle = COL.cursor; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(x, L.topPad); ctx.lineTo(x, h - L.bottom); ctx.stroke();
    ctx.font = "11px system-ui, sans-serif";
    rows.forEach((r) => {
      const txt = r.present.map(([c, name]) => name + " " + fmt(seriesOf(c)[i], 2)).join("   ");
      const tw = ctx.measureText(txt).width;
      ctx.fillStyle = "rgba(255,255,255,0.85)"; ctx.fillRect(w - L.right - tw - 8, r.y0 + 15, tw + 6, 14);
      ctx.fillStyle = "#222"; ctx.fillText(txt, w - L.right - tw - 5, r.y0 + 26);
      for (const [c, , colour] of r.present) {
        const v = seriesOf(c)[i]; if (!fin(v)) continue;
        ctx.beginPath(); ctx.arc(x, Math.max(r.y0, Math.min(r.y1, r.yv(v))), 3, 0, 2 * Math.PI); ctx.fillStyle = colour; ctx.fill();
      }
    });
    S.drawn.cursor_x = x;
  }

  // ---------------------------------------------------------------- timeline strip
  function drawTimeline() {
    const { ctx, w, h } = setup($("timeline"));
    const xt = (t) => (t - T[0]) / Math.max(1e-9, T[N - 1] - T[0]) * w;
    ctx.fillStyle = "#eee"; ctx.fillRect(0, 0, w, h);
    for (let i = 0; i < N; i++) {
      const k = D.phase.index[i]; if (k < 0) continue;
      ctx.fillStyle = phaseColour(k); ctx.fillRect(xt(T[i]), 3, Math.max(1, xt(i + 1 < N ? T[i + 1] : T[i]) - xt(T[i]) + 0.5), h - 6);
    }
    for (const e of D.events) { ctx.fillStyle = e.severe ? "#c62828" : "#ef6c00"; ctx.fillRect(xt(e.t) - 1, 0, 3, h); }
    if (fin(D.meta.t_go)) { ctx.fillStyle = COL.go; ctx.fillRect(xt(D.meta.t_go) - 1, 0, 3, h); }
    ctx.fillStyle = "#000"; ctx.fillRect(xt(S.t) - 1, 0, 2, h);
  }

  // ---------------------------------------------------------------- state and controls
  function frameAt(t) {
    let lo = 0, hi = N - 1;
    if (t <= T[0]) return 0;
    if (t >= T[hi]) return hi;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (T[m] <= t) lo = m; else hi = m; }
    return lo;
  }
  function draw() {
    drawTop(); drawArms(); drawDec(); drawTimeline();
    const i = S.frame, pn = phaseName(i), pk = D.phase.index[i];
    $("clock").textContent = "t = " + T[i].toFixed(2) + " s  (" + T[0].toFixed(2) + " - " + T[N - 1].toFixed(2) + ")  frame " + (i + 1) + "/" + N;
    const ph = $("phase"); ph.textContent = pn || "(no ego sample)"; ph.style.background = pk >= 0 ? phaseColour(pk) : "#999";
    const sp = D.series.speed ? D.series.speed[i] : null;
    $("readout").textContent = "speed " + fmt(sp, 1) + " m/s" + (D.series.lateral_offset ? ", lateral offset " + fmt(D.series.lateral_offset[i], 2) + " m" : "");
    $("slider").value = String(i);
    S.draws += 1;
  }
  function seek(i, keepTime) {
    S.frame = Math.max(0, Math.min(N - 1, Math.round(i)));
    if (!keepTime) S.t = T[S.frame];
    draw();
  }
  function setPlaying(on) {
    if (on && S.frame >= N - 1) seek(0);
    S.playing = on; $("play").textContent = on ? "Pause" : "Play";
    if (on) { last = null; requestAnimationFrame(tick); }
  }
  let last = null;
  function tick(now) {
    if (!S.playing) return;
    if (last !== null) {
      S.t += (now - last) / 1000 * S.speed;
      const f = frameAt(S.t);
      if (f !== S.frame) seek(f, true);
      if (S.t >= T[N - 1]) { setPlaying(false); return; }
    }
    last = now; requestAnimationFrame(tick);
  }
  const SPEEDS = [0.25, 0.5, 1, 2, 4];
  function setSpeed(v) { S.speed = v; $("speed").value = String(v); }
  function stepSpeed(d) { const j = SPEEDS.indexOf(S.speed); setSpeed(SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, (j < 0 ? 2 : j) + d))]); }
  $("slider").max = String(N - 1);
  $("slider").addEventListener("input", (e) => seek(Number(e.target.value)));
  $("play").addEventListener("click", () => setPlaying(!S.playing));
  $("back").addEventListener("click", () => { setPlaying(false); seek(S.frame - 1); });
  $("fwd").addEventListener("click", () => { setPlaying(false); seek(S.frame + 1); });
  $("first").addEventListener("click", () => { setPlaying(false); seek(0); });
  $("last").addEventListener("click", () => { setPlaying(false); seek(N - 1); });
  $("speed").addEventListener("change", (e) => setSpeed(Number(e.target.value)));
  $("timeline").addEventListener("click", (e) => {
    const r = e.target.getBoundingClientRect();
    seek(frameAt(T[0] + (e.clientX - r.left) / r.width * (T[N - 1] - T[0])));
  });
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "SELECT") return;
    const perSecond = Math.max(1, Math.round(1 / Math.max(1e-6, (T[N - 1] - T[0]) / Math.max(1, N - 1))));
    if (e.key === " ") { setPlaying(!S.playing); }
    else if (e.key === "ArrowRight") { setPlaying(false); seek(S.frame + (e.shiftKey ? perSecond : 1)); }
    else if (e.key === "ArrowLeft") { setPlaying(false); seek(S.frame - (e.shiftKey ? perSecond : 1)); }
    else if (e.key === "Home") { setPlaying(false); seek(0); }
    else if (e.key === "End") { setPlaying(false); seek(N - 1); }
    else if (e.key === "]" || e.key === "+") { stepSpeed(1); }
    else if (e.key === "[" || e.key === "-") { stepSpeed(-1); }
    else return;
    e.preventDefault();
  });
  window.addEventListener("resize", () => { dec.cache = null; draw(); });

  // ---------------------------------------------------------------- header, events, notes
  const m = D.meta;
  const txt = (v, d, u) => (v === "inf" ? "none" : fin(v) ? v.toFixed(d) + (u || "") : "-");
  $("title").textContent = (m.scenario || "run") + ": " + (m.driver || "") + (m.preset ? " (" + m.preset + ")" : m.phenotype && m.phenotype !== m.driver ? " (" + m.phenotype + ")" : "") + ", seed " + m.seed;
  const statusShown = m.status_shown || m.status;
  const facts = [["status", statusShown, "status-" + statusShown], ["collision", m.collision_text, m.collision_text && m.collision_text !== "no" ? "status-collision" : ""], ["run", m.run_id], ["network", m.network],
    ["go at", txt(m.t_go, 2, " s")], ["wait", txt(m.wait_time, 2, " s")], ["accepted gap TTA", txt(m.accepted_gap_tta, 2, " s")],
    ["min PET", txt(m.min_pet, 2, " s")], ["min TTC", txt(m.min_ttc, 2, " s")], ["swing width", txt(m.swing_width, 2, " m")]];
  if (m.control_lost_text) facts.splice(2, 0, ["outcome", m.control_lost_text, "status-control_lost"]);
  $("facts").innerHTML = "";
  for (const [k, v, cls] of facts) {
    const s = document.createElement("span"); s.textContent = k + ": " + (v === undefined || v === null ? "-" : v);
    if (cls) s.className = cls; $("facts").appendChild(s);
  }
  const pl = $("phase-legend");
  D.phase.names.forEach((name, k) => {
    const s = document.createElement("span"); s.textContent = name; s.className = "chip"; s.style.background = phaseColour(k); pl.appendChild(s);
  });
  const tb = $("events").querySelector("tbody");
  if (!D.events.length) { const tr = document.createElement("tr"); tr.innerHTML = "<td colspan='5'>no PET, TTC, collision or control-lost event in this run</td>"; tb.appendChild(tr); }
  for (const e of D.events) {
    const tr = document.createElement("tr"); tr.className = "event" + (e.severe ? " severe" : "");
    for (const v of [e.t.toFixed(2), e.kind, fin(e.value) ? e.value.toFixed(2) + " s" : "", e.foe, e.zone]) {
      const td = document.createElement("td"); td.textContent = v; tr.appendChild(td);
    }
    tr.addEventListener("click", () => { setPlaying(false); seek(frameAt(e.t)); });
    tb.appendChild(tr);
  }
  const notes = [
    N + " frames, " + (N > 1 ? ((T[N - 1] - T[0]) / (N - 1)).toFixed(3) : "-") + " s apart (recorded every " + m.recorded_step + " s, shown at up to " + m.fps + " per second): every value shown is a recorded sample, none is interpolated.",
    "Road users: oriented footprints from foes.parquet (centre, heading, length, width); the ego's from timeseries.parquet (front bumper less half a length). Conflicting: the footprint entered one of the turn's conflict zones, or the driver judged its gap.",
    "Events: PET per crossing or merge event of paths that meet, at its conflict area when the second road user entered it (up to " + m.pet_event_max + " s), the minimum TTC per road user at its time (up to " + m.ttc_event_max + " s), collisions of the footprints (drivermodel.metrics), and the moment the run lost the car (control lost: out of its lane by more than 1 m, off the road, or the arm's QP infeasible for more than 0.1 s; drivermodel.metrics.control); red: PET below 1.5 s, a collision or control lost.",
    "Phases shown are the trace's own: " + D.phase.names.join(", ") + ".",
  ];
  if (A.available) {
    notes.push("Arms: geometry from " + A.params_source + "; " + A.arms.map((a) => a.side + " arm: " + a.q_source + "; grip: " + a.grip_source).join(". ") + ".");
  } else notes.push("Arms: " + A.reason + ".");
  for (const n of notes) { const p = document.createElement("p"); p.textContent = n; $("notes").appendChild(p); }

  window.drivermodelViewer = { data: D, state: S, seek, frameAt, play: () => setPlaying(true), pause: () => setPlaying(false), setSpeed };
  seek(0);
})();
