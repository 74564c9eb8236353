// 3D replay of a trial in three.js: the robot drawn from its URDF's boxes (GET /robot), driven by
// the recorded torso pose and leg joint angles, with the torso path traced on the floor and sole
// contacts marked. World frame as in the simulator: x forward, y left, z up.
import * as THREE from 'three';

const BODY = new THREE.MeshLambertMaterial({ color: 0xe5e7eb });
const FOOT = new THREE.MeshLambertMaterial({ color: 0x4b5563 });
const CONTACT = new THREE.MeshBasicMaterial({ color: 0xdc2626 });

// The robot as a tree of groups; setPose() places it.
function buildRobot(model) {
  const links = new Map();
  for (const l of model.links) {
    const g = new THREE.Group();
    g.name = l.name;
    for (const b of l.boxes) {
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(...b.size_m), /ankle/.test(l.name) ? FOOT : BODY);
      mesh.position.set(...b.xyz);
      mesh.quaternion.set(b.wxyz[1], b.wxyz[2], b.wxyz[3], b.wxyz[0]);
      g.add(mesh);
    }
    links.set(l.name, g);
  }
  const joints = new Map();
  for (const j of model.joints) {
    const origin = new THREE.Group();
    origin.position.set(...j.origin.xyz);
    origin.quaternion.set(j.origin.wxyz[1], j.origin.wxyz[2], j.origin.wxyz[3], j.origin.wxyz[0]);
    const motion = new THREE.Group();
    origin.add(motion);
    motion.add(links.get(j.child));
    links.get(j.parent).add(origin);
    joints.set(j.name, { joint: j, motion, axis: new THREE.Vector3(...j.axis) });
  }
  const root = links.get(model.root);
  const held = model.held_posture_rad || {};
  for (const [name, { motion, axis }] of joints) motion.quaternion.setFromAxisAngle(axis, held[name] || 0);
  return {
    root,
    links,
    setPose(frame, names) {
      root.position.set(...frame.position_m);
      const [w, x, y, z] = frame.orientation_wxyz;
      root.quaternion.set(x, y, z, w);
      names.forEach((n, k) => {
        const j = joints.get(n);
        if (j) j.motion.quaternion.setFromAxisAngle(j.axis, frame.joint_angles_rad[k]);
      });
      root.updateMatrixWorld(true);
    },
  };
}

export class Replay {
  // container: an element; model: GET /robot; data: GET /evaluations/{id}/trajectory.
  constructor(container, model, data, { onFrame } = {}) {
    this.traj = data.trajectory;
    this.names = this.traj.joint_names;
    this.frames = this.traj.frames;
    this.onFrame = onFrame;
    this.playing = true;
    this.speed = 1;
    this.t = 0;
    this.duration = this.frames.length / this.traj.rate_hz;

    const canvas = document.createElement('canvas');
    container.appendChild(canvas);
    this.canvas = canvas;
    // No multisampling: it costs a software renderer (no GPU) a third of its frame rate.
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xcfd8e3);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x557755, 1.1));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, 3, 5);
    this.scene.add(sun);
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(40, 40), new THREE.MeshLambertMaterial({ color: 0x2f7d3a }));
    this.scene.add(floor);
    const grid = new THREE.GridHelper(40, 80, 0xffffff, 0x9ccf9f);
    grid.rotation.x = Math.PI / 2;  // the helper lies in x-z; the floor here is x-y
    grid.position.z = 0.001;
    grid.material.opacity = 0.35;
    grid.material.transparent = true;
    this.scene.add(grid);

    this.robot = buildRobot(model);
    this.scene.add(this.robot.root);
    this.soles = ['l_sole', 'r_sole'].map((n) => this.robot.links.get(n)).filter(Boolean);

    // The torso path on the floor, and the sole contacts over the whole trial.
    const path = this.frames.map((f) => new THREE.Vector3(f.position_m[0], f.position_m[1], 0.003));
    this.scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(path), new THREE.LineBasicMaterial({ color: 0xfacc15 })));
    const marks = [];
    const p = new THREE.Vector3();
    for (let i = 0; i < this.frames.length; i += 2) {
      this.robot.setPose(this.frames[i], this.names);
      for (const s of this.soles) {
        s.getWorldPosition(p);
        if (p.z < 0.006) marks.push(p.x, p.y, 0.004);
      }
    }
    const contacts = new THREE.BufferGeometry();
    contacts.setAttribute('position', new THREE.Float32BufferAttribute(marks, 3));
    this.scene.add(new THREE.Points(contacts, new THREE.PointsMaterial({ color: 0xffffff, size: 0.012 })));
    this.contactDots = this.soles.map(() => {
      const m = new THREE.Mesh(new THREE.CircleGeometry(0.035, 20), CONTACT);
      m.visible = false;
      this.scene.add(m);
      return m;
    });

    this.camera = new THREE.PerspectiveCamera(40, 16 / 9, 0.05, 100);
    this.camera.up.set(0, 0, 1);
    this.resize();
    this.observer = new ResizeObserver(() => this.resize());
    this.observer.observe(container);
    this.last = performance.now();
    this.fps = 0;
    const loop = (now) => {
      if (this.stopped) return;
      const dt = Math.max(0, Math.min((now - this.last) / 1000, 0.1));
      this.fps = 0.9 * this.fps + 0.1 * (dt > 0 ? 1 / dt : 0);
      this.last = now;
      if (this.playing) this.t = (this.t + dt * this.speed) % this.duration;
      this.draw();
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  resize() {
    const w = this.canvas.clientWidth || 800;
    const h = this.canvas.clientHeight || 420;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  frameIndex() {
    return Math.max(0, Math.min(this.frames.length - 1, Math.floor(this.t * this.traj.rate_hz)));
  }

  seek(t) {
    this.t = Math.max(0, Math.min(t, this.duration - 1e-6));
    this.draw();
  }

  draw() {
    this.drawn = (this.drawn || 0) + 1;
    const i = this.frameIndex();
    const f = this.frames[i];
    this.robot.setPose(f, this.names);
    const p = new THREE.Vector3();
    this.soles.forEach((s, k) => {
      s.getWorldPosition(p);
      this.contactDots[k].visible = p.z < 0.006;
      this.contactDots[k].position.set(p.x, p.y, 0.005);
    });
    // The camera follows the torso from the front left.
    const [x, y] = f.position_m;
    this.camera.position.set(x + 0.8, y + 1.0, 0.62);
    this.camera.lookAt(x, y, 0.22);
    this.renderer.render(this.scene, this.camera);
    if (this.onFrame) this.onFrame(i, f);
  }

  dispose() {
    this.stopped = true;
    this.observer.disconnect();
    this.renderer.dispose();
  }
}
