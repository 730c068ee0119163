// The animation page: reads the run the page embeds (the JSON that spacerobot_fmu.animate
// writes into <script id="spacerobot-animation">), computes every body's pose per frame with
// kinematics.js and draws it with three.js: the bodies' visuals, the inertial, base and planned
// base frames, the system CM and each arm's tip trail, with play/pause, a time slider and a
// playback speed. window.spacerobotAnimation lets a test (or a user's console) read what the
// page computes and pick a frame.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { STLLoader } from "three/addons/loaders/STLLoader.js";
import { OBJLoader } from "three/addons/loaders/OBJLoader.js";
import { poses, systemCm, rpyRotation } from "./kinematics.js";

const ARM_COLORS = [0xe4572e, 0x29b6f6, 0x76b041, 0xffc914, 0xb07cc6, 0x17becf];
const BASE_COLOR = 0xb0b7c3;
// the base is see-through: the links and frames behind and inside it stay visible
const BASE_OPACITY = 0.45;

function matrixOf(pos, rot) {
  const m = new THREE.Matrix4();
  m.set(rot[0], rot[1], rot[2], pos[0], rot[3], rot[4], rot[5], pos[1], rot[6], rot[7], rot[8], pos[2], 0, 0, 0, 1);
  return m;
}

function meshGeometry(visual) {
  const bytes = Uint8Array.from(atob(visual.data), (c) => c.charCodeAt(0));
  if (visual.format === "stl") {
    return new STLLoader().parse(bytes.buffer);
  }
  const object = new OBJLoader().parse(new TextDecoder().decode(bytes));
  const geometries = [];
  object.traverse((child) => child.isMesh && geometries.push(child.geometry));
  return geometries[0];
}

// One URDF-style visual (box, cylinder, sphere, mesh) or a capsule between two points, in its
// body's frame.
function visualObject(visual, color, opacity) {
  const material = new THREE.MeshStandardMaterial({ color, metalness: 0.2, roughness: 0.6, transparent: opacity < 1, opacity });
  let geometry;
  let placement = matrixOf(visual.xyz || [0, 0, 0], rpyRotation(visual.rpy || [0, 0, 0]));
  switch (visual.type) {
    case "box":
      geometry = new THREE.BoxGeometry(...visual.size);
      break;
    case "sphere":
      geometry = new THREE.SphereGeometry(visual.radius, 24, 16);
      break;
    case "cylinder":
      // URDF cylinders lie along z, three.js's along y
      geometry = new THREE.CylinderGeometry(visual.radius, visual.radius, visual.length, 24);
      geometry.rotateX(Math.PI / 2);
      break;
    case "mesh":
      geometry = meshGeometry(visual);
      geometry.scale(...visual.scale);
      break;
    case "capsule": {
      const from = new THREE.Vector3(...visual.from);
      const to = new THREE.Vector3(...visual.to);
      const length = from.distanceTo(to);
      geometry = new THREE.CapsuleGeometry(visual.radius, length, 6, 16);
      const direction = length > 0 ? to.clone().sub(from).normalize() : new THREE.Vector3(0, 1, 0);
      const turn = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction);
      placement = new THREE.Matrix4().compose(from.clone().add(to).multiplyScalar(0.5), turn, new THREE.Vector3(1, 1, 1));
      break;
    }
    default:
      throw new Error(`unknown visual type ${visual.type}`);
  }
  const mesh = new THREE.Mesh(geometry, material);
  mesh.matrixAutoUpdate = false;
  mesh.matrix.copy(placement);
  return mesh;
}

// frames are drawn over the bodies: the base's box would hide its own frame and the CM
function frameAxes(length, opacity = 1) {
  const axes = new THREE.AxesHelper(length);
  Object.assign(axes.material, { depthTest: false, transparent: true, opacity });
  axes.renderOrder = 1;
  axes.matrixAutoUpdate = false;
  return axes;
}

function bodyGroup(visuals, color, opacity, axesLength) {
  const group = new THREE.Group();
  group.matrixAutoUpdate = false;
  visuals.forEach((v) => group.add(visualObject(v, color, opacity)));
  group.add(frameAxes(axesLength));
  return group;
}

// The frames' poses, tips and system CMs, computed once for the whole run.
function computeFrames(data) {
  const { robot, frames } = data;
  const computed = frames.time.map((_, i) => {
    const angles = robot.arms.map((arm) => frames.q[arm.name][i]);
    const pose = poses(robot, frames.base_position[i], frames.base_quaternion[i], angles);
    return { pose, cm: systemCm(robot, pose) };
  });
  return computed;
}

function sceneExtent(computed) {
  const box = new THREE.Box3();
  computed.forEach(({ pose }) => {
    box.expandByPoint(new THREE.Vector3(...pose.base.pos));
    pose.arms.forEach((arm) => {
      box.expandByPoint(new THREE.Vector3(...arm.tip));
      arm.links.forEach((l) => box.expandByPoint(new THREE.Vector3(...l.pos)));
    });
  });
  return box.getBoundingSphere(new THREE.Sphere());
}

function controlsBar(data, onFrame, state) {
  const n = data.frames.time.length;
  const bar = document.getElementById("controls");
  const play = bar.querySelector("#play");
  const slider = bar.querySelector("#slider");
  const speed = bar.querySelector("#speed");
  const label = bar.querySelector("#time");
  slider.max = String(n - 1);
  const tEnd = data.frames.time[n - 1];
  const show = (i) => {
    slider.value = String(i);
    label.textContent = `t = ${data.frames.time[i].toFixed(3)} s / ${tEnd.toFixed(3)} s`;
  };
  const setPlaying = (on) => {
    state.playing = on;
    play.textContent = on ? "\u275a\u275a pause" : "\u25b6 play";
  };
  play.addEventListener("click", () => {
    if (!state.playing && state.frame === n - 1) onFrame(0);
    setPlaying(!state.playing);
  });
  slider.addEventListener("input", () => {
    setPlaying(false);
    onFrame(Number(slider.value));
  });
  speed.addEventListener("change", () => (state.speed = Number(speed.value)));
  document.addEventListener("keydown", (e) => {
    if (e.code === "Space") {
      e.preventDefault();
      play.click();
    }
  });
  return { show, setPlaying };
}

function legend(data) {
  const items = data.robot.arms.map(
    (arm, a) => `<span style="color:#${ARM_COLORS[a % ARM_COLORS.length].toString(16).padStart(6, "0")}">&#9632; ${arm.name}</span>`,
  );
  items.push("<span>axes: x red, y green, z blue; large: inertial; faint: planned base attitude</span>");
  items.push('<span style="color:#ffd400">&#9679; system CM</span>');
  document.getElementById("title").textContent = data.title;
  document.getElementById("legend").innerHTML = items.join("<br>");
}

function main() {
  const data = JSON.parse(document.getElementById("spacerobot-animation").textContent);
  const { robot, frames } = data;
  const computed = computeFrames(data);
  const extent = sceneExtent(computed);
  const size = Math.max(extent.radius, 0.1);

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  document.body.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x14182b);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444466, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  const grid = new THREE.GridHelper(4 * size, 20, 0x3a4060, 0x262b45);
  grid.rotateX(Math.PI / 2);
  grid.position.set(extent.center.x, extent.center.y, extent.center.z - size);
  scene.add(grid);
  scene.add(frameAxes(0.6 * size));

  const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, size / 100, size * 100);
  camera.up.set(0, 0, 1);
  const view = robot.planar ? new THREE.Vector3(0.5, -1.2, 2.6) : new THREE.Vector3(1.6, -2.2, 1.3);
  camera.position.copy(extent.center).add(view.normalize().multiplyScalar(2.6 * size));
  const orbit = new OrbitControls(camera, renderer.domElement);
  orbit.target.copy(extent.center);
  orbit.update();

  const axesLength = 0.15 * size;
  const baseBody = bodyGroup(robot.base.visuals, BASE_COLOR, BASE_OPACITY, 1.5 * axesLength);
  scene.add(baseBody);
  const plan = frames.plan_quaternion ? frameAxes(3 * axesLength, 0.4) : null;
  if (plan) scene.add(plan);
  const links = robot.arms.map((arm, a) =>
    arm.joints.map((joint) => {
      const group = bodyGroup(joint.visuals, ARM_COLORS[a % ARM_COLORS.length], 1, 0.6 * axesLength);
      scene.add(group);
      return group;
    }),
  );
  const cmMarker = new THREE.Mesh(new THREE.SphereGeometry(0.03 * size, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffd400, depthTest: false }));
  cmMarker.renderOrder = 2;
  scene.add(cmMarker);
  const trails = robot.arms.map((arm, a) => {
    const points = new Float32Array(computed.length * 3);
    computed.forEach(({ pose }, i) => points.set(pose.arms[a].tip, 3 * i));
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(points, 3));
    const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: ARM_COLORS[a % ARM_COLORS.length] }));
    line.frustumCulled = false;
    scene.add(line);
    return line;
  });

  const state = { frame: 0, playing: false, speed: 1, clock: frames.time[0] };
  const render = () => renderer.render(scene, camera);
  const setFrame = (i) => {
    const { pose, cm } = computed[i];
    state.frame = i;
    state.clock = frames.time[i];
    baseBody.matrix.copy(matrixOf(pose.base.pos, pose.base.rot));
    if (plan) {
      const q = frames.plan_quaternion[i];
      plan.matrix.compose(new THREE.Vector3(...pose.base.pos), new THREE.Quaternion(q[1], q[2], q[3], q[0]).normalize(), new THREE.Vector3(1, 1, 1));
    }
    pose.arms.forEach((arm, a) => arm.links.forEach((l, k) => links[a][k].matrix.copy(matrixOf(l.pos, l.rot))));
    cmMarker.position.set(...cm);
    trails.forEach((t) => t.geometry.setDrawRange(0, i + 1));
    bar.show(i);
    render();
  };
  const bar = controlsBar(data, setFrame, state);
  legend(data);

  // playback: the clock runs at `speed` times real time; the frame shown is the last one at
  // or before the clock
  let last = null;
  const tick = (now) => {
    if (state.playing && last !== null) {
      state.clock += ((now - last) / 1000) * state.speed;
      let i = state.frame;
      while (i + 1 < frames.time.length && frames.time[i + 1] <= state.clock) i++;
      if (i !== state.frame) setFrame(i);
      state.clock = Math.max(state.clock, frames.time[i]);
      if (i === frames.time.length - 1) bar.setPlaying(false);
    }
    last = now;
    requestAnimationFrame(tick);
  };
  orbit.addEventListener("change", render);
  window.addEventListener("resize", () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    render();
  });
  setFrame(0);
  bar.setPlaying(true);
  requestAnimationFrame(tick);

  window.spacerobotAnimation = {
    times: frames.time,
    frameCount: frames.time.length,
    frame: () => state.frame,
    setFrame: (i) => {
      bar.setPlaying(false);
      setFrame(i);
    },
    tips: (i) => Object.fromEntries(robot.arms.map((arm, a) => [arm.name, computed[i].pose.arms[a].tip])),
    systemCm: (i) => computed[i].cm,
    linkPoses: (i) => computed[i].pose,
  };
}

main();
