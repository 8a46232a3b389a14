/* echoagent avatar renderer: a skeleton drawn on a Canvas 2D with an orbit camera.
 * Shared by replay.html and the live viewer. No dependencies, no network.
 *
 *   const view = new EchoAvatarView(canvas, {parents, names});
 *   view.setPose(positions, face);   // positions: Float32Array(J*3), metres, Y up
 *   view.draw();
 */
"use strict";

class EchoAvatarView {
  constructor(canvas, skeleton) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.parents = skeleton.parents;
    this.names = skeleton.names;
    this.index = {};
    this.names.forEach((n, i) => { this.index[n] = i; });
    this.yaw = 0.5;      // camera orbit angle around Y (radians)
    this.pitch = 0.15;   // camera elevation (radians)
    this.distance = 3.6; // metres from the target
    this.target = [0, 0.95, 0];
    this.follow = true;  // keep the hips in view
    this.positions = null;
    this.face = null;
    this.trail = [];
    this._installControls();
  }

  _installControls() {
    let dragging = false, lastX = 0, lastY = 0;
    const c = this.canvas;
    c.addEventListener("pointerdown", (e) => {
      dragging = true; lastX = e.clientX; lastY = e.clientY;
      if (c.setPointerCapture) c.setPointerCapture(e.pointerId);
    });
    c.addEventListener("pointerup", () => { dragging = false; });
    c.addEventListener("pointermove", (e) => {
      if (!dragging) return;
      this.yaw -= (e.clientX - lastX) * 0.01;
      this.pitch = Math.max(-1.2, Math.min(1.4, this.pitch + (e.clientY - lastY) * 0.01));
      lastX = e.clientX; lastY = e.clientY;
      this.draw();
    });
    c.addEventListener("wheel", (e) => {
      e.preventDefault();
      this.distance = Math.max(1.2, Math.min(12, this.distance * Math.exp(e.deltaY * 0.001)));
      this.draw();
    }, { passive: false });
  }

  setPose(positions, face) {
    this.positions = positions;
    this.face = face || null;
    if (this.follow && positions) {
      const h = this.index.hips || 0;
      this.target = [positions[h * 3], 0.95, positions[h * 3 + 2]];
    }
  }

  // World -> camera -> screen. Returns [x, y, depth] or null when behind the camera.
  _project(p, w, h) {
    const cy = Math.cos(this.yaw), sy = Math.sin(this.yaw);
    const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    const eye = [
      this.target[0] + this.distance * cp * sy,
      this.target[1] + this.distance * sp,
      this.target[2] + this.distance * cp * cy,
    ];
    // camera basis: forward from eye to target
    const f = [this.target[0] - eye[0], this.target[1] - eye[1], this.target[2] - eye[2]];
    const fl = Math.hypot(f[0], f[1], f[2]);
    f[0] /= fl; f[1] /= fl; f[2] /= fl;
    // right = forward x up, with up = +Y
    const rl = Math.hypot(f[0], f[2]) || 1;
    const r = [-f[2] / rl, 0, f[0] / rl];
    const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
    const d = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
    const z = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
    if (z < 0.05) return null;
    const x = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
    const y = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
    const focal = 1.4 * Math.min(w, h);
    return [w / 2 + (focal * x) / z, h / 2 - (focal * y) / z, z];
  }

  _joint(i) {
    const p = this.positions;
    return [p[i * 3], p[i * 3 + 1], p[i * 3 + 2]];
  }

  draw() {
    const c = this.canvas, ctx = this.ctx;
    const w = c.width, h = c.height;
    ctx.fillStyle = "#14171c";
    ctx.fillRect(0, 0, w, h);
    this._drawGrid(w, h);
    if (!this.positions) return;
    const segs = [];
    for (let j = 0; j < this.parents.length; j++) {
      const pj = this.parents[j];
      if (pj < 0) continue;
      const a = this._project(this._joint(pj), w, h);
      const b = this._project(this._joint(j), w, h);
      if (a && b) segs.push([a, b, this.names[j]]);
    }
    segs.sort((s, t) => (t[0][2] + t[1][2]) - (s[0][2] + s[1][2]));  // far first
    for (const [a, b, name] of segs) {
      const finger = /(Thumb|Index|Middle|Ring|Little)/.test(name);
      const left = name.startsWith("left");
      const right = name.startsWith("right");
      ctx.strokeStyle = left ? "#5fb3ff" : right ? "#ff8a5f" : "#e8e8e8";
      ctx.lineWidth = Math.max(1, (finger ? 0.012 : 0.05) * 1.4 * Math.min(w, h) / ((a[2] + b[2]) / 2));
      ctx.lineCap = "round";
      ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
    }
    this._drawHead(w, h);
  }

  _drawGrid(w, h) {
    const ctx = this.ctx;
    ctx.strokeStyle = "#2b313a";
    ctx.lineWidth = 1;
    const cx = Math.round(this.target[0]), cz = Math.round(this.target[2]);
    for (let i = -4; i <= 4; i++) {
      for (const [p, q] of [[[cx + i, 0, cz - 4], [cx + i, 0, cz + 4]], [[cx - 4, 0, cz + i], [cx + 4, 0, cz + i]]]) {
        const a = this._project(p, w, h), b = this._project(q, w, h);
        if (!a || !b) continue;
        ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
      }
    }
  }

  _drawHead(w, h) {
    const hi = this.index.head, ni = this.index.neck;
    if (hi === undefined) return;
    const head = this._joint(hi), neck = this._joint(ni);
    const dir = [head[0] - neck[0], head[1] - neck[1], head[2] - neck[2]];
    const l = Math.hypot(dir[0], dir[1], dir[2]) || 1;
    const centre = [head[0] + dir[0] / l * 0.1, head[1] + dir[1] / l * 0.1, head[2] + dir[2] / l * 0.1];
    const pc = this._project(centre, w, h);
    if (!pc) return;
    const rad = 0.11 * 1.4 * Math.min(w, h) / pc[2];
    const ctx = this.ctx;
    ctx.fillStyle = "#e8e8e8";
    ctx.beginPath(); ctx.arc(pc[0], pc[1], rad, 0, Math.PI * 2); ctx.fill();
    if (this.face) {  // mouth from jawOpen, eyes from blinks (ARKit indices passed by the page)
      const jaw = this.face.jawOpen || 0, blinkL = this.face.eyeBlinkLeft || 0, blinkR = this.face.eyeBlinkRight || 0;
      ctx.fillStyle = "#14171c";
      ctx.beginPath();
      ctx.ellipse(pc[0], pc[1] + rad * 0.45, rad * 0.35, rad * (0.05 + 0.35 * jaw), 0, 0, Math.PI * 2);
      ctx.fill();
      for (const [sx, b] of [[-0.35, blinkR], [0.35, blinkL]]) {
        ctx.beginPath();
        ctx.ellipse(pc[0] + sx * rad, pc[1] - rad * 0.15, rad * 0.12, rad * 0.12 * Math.max(0.08, 1 - b), 0, 0, Math.PI * 2);
        ctx.fill();
      }
    }
  }
}

// Decode a base64 string of little-endian float32 values.
function echoDecodeF32(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

if (typeof window !== "undefined") {
  window.EchoAvatarView = EchoAvatarView;
  window.echoDecodeF32 = echoDecodeF32;
}
