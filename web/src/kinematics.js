// The robot's forward kinematics in double precision, the same chain as the FMU's
// (src/dynamics/algorithms.rs `kinematics`): a joint's frame is its parent's frame moved by the
// joint origin (xyz, then URDF rpy), then turned by q about the joint axis. The base frame sits
// at the base CM. Plain arrays, no three.js: three.js only draws what this computes.
// Rotations are row-major 3x3 arrays of 9 numbers.

export function multiply(a, b) {
  const out = new Array(9);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    }
  }
  return out;
}

export function apply(r, v) {
  return [
    r[0] * v[0] + r[1] * v[1] + r[2] * v[2],
    r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
    r[6] * v[0] + r[7] * v[1] + r[8] * v[2],
  ];
}

export function add(a, b) {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
export function rpyRotation([roll, pitch, yaw]) {
  const [sr, cr, sp, cp, sy, cy] = [
    Math.sin(roll), Math.cos(roll), Math.sin(pitch), Math.cos(pitch), Math.sin(yaw), Math.cos(yaw),
  ];
  return [
    cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
    sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
    -sp, cp * sr, cp * cr,
  ];
}

// Rotation by angle q about the unit axis a (Rodrigues).
export function axisRotation(a, q) {
  const [x, y, z] = a;
  const c = Math.cos(q), s = Math.sin(q), t = 1 - c;
  return [
    c + t * x * x, t * x * y - s * z, t * x * z + s * y,
    t * x * y + s * z, c + t * y * y, t * y * z - s * x,
    t * x * z - s * y, t * y * z + s * x, c + t * z * z,
  ];
}

// Rotation of the unit quaternion (w, x, y, z).
export function quaternionRotation([w, x, y, z]) {
  const n = Math.hypot(w, x, y, z);
  [w, x, y, z] = [w / n, x / n, y / n, z / n];
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
  ];
}

// Every body's pose for one frame: the base (position, quaternion) and each arm's joint angles
// -> {base: {pos, rot}, arms: [{links: [{pos, rot}], tip}]}.
export function poses(robot, basePosition, baseQuaternion, armAngles) {
  const base = { pos: basePosition, rot: quaternionRotation(baseQuaternion) };
  const arms = robot.arms.map((arm, a) => {
    let parent = base;
    const links = arm.joints.map((joint, k) => {
      const pos = add(parent.pos, apply(parent.rot, joint.xyz));
      const frame = multiply(parent.rot, rpyRotation(joint.rpy));
      parent = { pos, rot: multiply(frame, axisRotation(joint.axis, armAngles[a][k])) };
      return parent;
    });
    return { links, tip: add(parent.pos, apply(parent.rot, arm.tip)) };
  });
  return { base, arms };
}

// The system CM: the base's mass at the base frame origin, each link's at its CM.
export function systemCm(robot, pose) {
  let mass = robot.base.mass;
  let sum = pose.base.pos.map((c) => c * robot.base.mass);
  robot.arms.forEach((arm, a) => {
    arm.joints.forEach((joint, k) => {
      const link = pose.arms[a].links[k];
      const cm = add(link.pos, apply(link.rot, joint.cm));
      sum = add(sum, cm.map((c) => c * joint.mass));
      mass += joint.mass;
    });
  });
  return sum.map((c) => c / mass);
}
