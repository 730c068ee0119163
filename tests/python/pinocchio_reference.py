"""The trusted reference for the robot FMUs: Pinocchio's dynamics of the same URDF with a
free-flyer root, the motors of robot-format.md, integrated by scipy at rtol 1e-12.

Per joint (FMU order: arm by arm as in [arms], from the base outwards):
    generalized force  tau = N (K i - b N dq),   L di/dt = V - R i - K N dq.
No gravity, no external force. With J > 0 each rotor is a massless axisymmetric body on the
joint's parent (axial J, transverse J/2, inertia (J/2)(E + a a^T)) spinning at N dq relative
to it: an extra Pinocchio joint with the joint's placement and axis whose rate is tied to the
joint by the gear (v_full = T v, T constant), so the dynamics are T^T M T a = tau - T^T C.
A locked joint (and its rotor) stays in the model, held at q0 (N q0) with rate and
acceleration zero: it has no column in T, so it is a constraint whose torque T^T drops.
Without rotors and locks the acceleration is pin.aba itself.

State: root frame origin p (inertial frame), root quaternion (x, y, z, w, as Pinocchio; its
derivative 1/2 q (x) (omega, 0) keeps the norm exactly, it is normalized wherever it is used),
the joint angles theta (minimal coordinates: continuous joints are Pinocchio's (cos, sin)
pairs, built from theta, so their angle is not wrapped), Pinocchio's velocity v (free-flyer:
linear velocity of the root origin and angular velocity, both in root coordinates; then
the joint rates), the motor currents, and optionally the energy integrals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp


def rpy_to_quat_xyzw(rpy):
    """ZYX angles (roll, pitch, yaw) -> unit quaternion (x, y, z, w): R = Rz Ry Rx."""
    r = pin.rpy.rpyToMatrix(*map(float, rpy))
    return pin.Quaternion(r).coeffs().copy()


def quat_to_matrix(qxyzw):
    x, y, z, w = np.asarray(qxyzw) / np.linalg.norm(qxyzw)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@dataclass
class Result:
    t: np.ndarray  # (n,) sample times
    q: np.ndarray  # (n, joints) joint angles, FMU order
    dq: np.ndarray  # (n, joints)
    current: np.ndarray  # (n, joints)
    base_cm: np.ndarray  # (n, 3) base CM in the inertial frame (FMU base.x/y/z)
    base_origin: np.ndarray  # (n, 3) root link frame origin (Pinocchio q[0:3])
    base_quat: np.ndarray  # (n, 4) base attitude (w, x, y, z) (FMU base.quaternion.*)
    base_omega: np.ndarray  # (n, 3) base angular velocity, inertial coordinates
    com: np.ndarray  # (n, 3) system CM
    p: np.ndarray  # (n, 3) total linear momentum
    L: np.ndarray  # (n, 3) angular momentum about the system CM (rotors included)
    energy: np.ndarray  # (n,) kinetic energy (rotors included)
    magnetic: np.ndarray  # (n,) sum 1/2 L i^2
    work_in: np.ndarray  # (n,) integral of sum V i
    loss_r: np.ndarray  # (n,) integral of sum R i^2
    loss_b: np.ndarray  # (n,) integral of sum b (N dq)^2
    tips: np.ndarray  # (n, tips, 3) tip frame origins, inertial frame
    tip_velocity: np.ndarray  # (n, tips, 3) their velocities, inertial frame
    p_scale: np.ndarray  # (n,) sum over bodies of m |v_cm|
    L_scale: np.ndarray  # (n,) sum over bodies of |I_c w| + m |(c - com) x v_cm|
    quat_norm_error: float  # max | |quaternion| - 1 | of the integrated state
    rhs_evaluations: int


class ReferenceModel:
    """The Pinocchio model of one robot and the right-hand side of its motor dynamics."""

    def __init__(self, urdf_path, motors, locks=None, q0=None, tip_frames=()):
        """`motors`: {joint name: {K, R, L, b, N, J}} in FMU order; `locks`: {name: bool}
        (a locked joint is held rigidly at q0); `q0`: {name: angle} or a list in FMU order;
        `tip_frames`: URDF link names whose frame origins are reported as tips."""
        self.names = list(motors)
        self.motors = [motors[n] for n in self.names]
        n = len(self.names)
        q0 = self._by_name(q0, 0.0)
        locks = self._by_name(locks, False)
        self.q0 = np.array([q0[j] for j in self.names], dtype=float)
        self.locked = np.array([bool(locks[j]) for j in self.names])

        model = pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())
        self.urdf_model = model
        if model.names[1] != "root_joint" or model.joints[1].shortname() != "JointModelFreeFlyer":
            raise ValueError("expected the free-flyer as joint 1")
        # the base body as the FMU sees it: the root link with its fixed children merged
        self.base_lever = np.array(model.inertias[1].lever)
        jids = []
        for name in self.names:
            if not model.existJointName(name):
                raise ValueError(f"joint {name} is not a moving joint of the URDF")
            jid = model.getJointId(name)
            if model.nvs[jid] != 1:
                raise ValueError(f"joint {name} is not a one-DOF joint")
            jids.append(jid)
        if model.nv != 6 + n:
            raise ValueError(f"the URDF has {model.nv - 6} moving joints, the motors name {n}")

        # rotors: one extra revolute joint per motor with J > 0, same placement and axis
        data = model.createData()
        pin.computeJointJacobians(model, data, pin.neutral(model))
        axes = []
        for jid in jids:
            jac = pin.getJointJacobian(model, data, jid, pin.LOCAL)[:, model.idx_vs[jid]]
            assert np.linalg.norm(jac[0:3]) < 1e-14 and abs(np.linalg.norm(jac[3:6]) - 1) < 1e-14
            axes.append(np.array(jac[3:6]))
        self.axes = axes  # each joint's unit axis in its own frame
        # Pinocchio's algorithms need the joints in depth-first order (contiguous subtrees), so
        # the model is rebuilt joint by joint with each rotor inserted as a leaf just before
        # the joint it drives (a sibling: same parent, same placement)
        self.rotor_of = {k: f"rotor_{self.names[k]}" for k, m in enumerate(self.motors) if m["J"] != 0.0}
        if self.rotor_of:
            motor_of = {jid: k for k, jid in enumerate(jids)}
            rebuilt = pin.Model()
            rebuilt.name = model.name
            new_id = {0: 0}
            for j in range(1, model.njoints):
                parent = new_id[model.parents[j]]
                k = motor_of.get(j)
                if k is not None and k in self.rotor_of:
                    axis, jm = axes[k], self.motors[k]["J"]
                    rid = rebuilt.addJoint(
                        parent, pin.JointModelRevoluteUnaligned(axis), model.jointPlacements[j], self.rotor_of[k]
                    )
                    inertia = 0.5 * jm * (np.eye(3) + np.outer(axis, axis))
                    rebuilt.appendBodyToJoint(rid, pin.Inertia(0.0, np.zeros(3), inertia), pin.SE3.Identity())
                new_id[j] = rebuilt.addJoint(parent, model.joints[j], model.jointPlacements[j], model.names[j])
                rebuilt.appendBodyToJoint(new_id[j], model.inertias[j], pin.SE3.Identity())
            new_fid = {0: 0}
            for fid in range(1, len(model.frames)):
                frame = pin.Frame(model.frames[fid])
                frame.parentJoint = new_id[frame.parentJoint]
                frame.parentFrame = new_fid[frame.parentFrame]
                new_fid[fid] = rebuilt.addFrame(frame, False)
            model = rebuilt
            jids = [new_id[j] for j in jids]

        model.gravity = pin.Motion.Zero()
        self.model = model
        self.data = model.createData()
        self.tip_ids = []
        for name in tip_frames:
            if not model.existFrame(name):
                raise ValueError(f"no frame {name}")
            self.tip_ids.append(model.getFrameId(name))

        # locks: the model keeps every joint; a locked joint and its rotor stay at q0 (N q0)
        # with rate and acceleration zero, a constraint in the reduced coordinates: their
        # columns are absent from T, so T^T removes the constraint torque from the equations
        self.free = np.flatnonzero(~self.locked)  # motor indices of the moving joints
        nf = len(self.free)
        self.nf = nf
        self.q_template = self._configuration_of(model, np.zeros(3), np.array([0, 0, 0, 1.0]), self.q0)
        self.iq, self.nq_j, self.iv = [], [], []
        for k in self.free:
            jid = model.getJointId(self.names[k])
            self.iq.append(model.idx_qs[jid])
            self.nq_j.append(model.nqs[jid])
            self.iv.append(model.idx_vs[jid])
        self.iv = np.array(self.iv)
        self.rotors = []  # (free index f, idx_q, idx_v, gear) of the moving rotors
        for f, k in enumerate(self.free):
            if k in self.rotor_of:
                rid = model.getJointId(self.rotor_of[k])
                self.rotors.append((f, model.idx_qs[rid], model.idx_vs[rid], self.motors[k]["N"]))
        # v_full = T v with v = (base 6, free joint rates)
        self.T = np.zeros((model.nv, 6 + nf))
        self.T[0:6, 0:6] = np.eye(6)
        for f in range(nf):
            self.T[self.iv[f], 6 + f] = 1.0
        for f, _, iv, gear in self.rotors:
            self.T[iv, 6 + f] = gear
        self.use_aba = model.nv == 6 + nf  # no rotors, no locks: v_full is v reordered
        self.K = np.array([m["K"] for m in self.motors])
        self.R = np.array([m["R"] for m in self.motors])
        self.L = np.array([m["L"] for m in self.motors])
        self.b = np.array([m["b"] for m in self.motors])
        self.N = np.array([m["N"] for m in self.motors])
        self.evaluations = 0

    def _by_name(self, values, default):
        if values is None:
            return {j: default for j in self.names}
        if isinstance(values, dict):
            return {j: values.get(j, default) for j in self.names}
        values = list(values)
        if len(values) != len(self.names):
            raise ValueError("one value per joint, in FMU order")
        return dict(zip(self.names, values))

    def _configuration_of(self, model, p, quat, theta_all):
        """Pinocchio q of `model` from joint angles of every motor (rotors at N times them)."""
        q = pin.neutral(model)
        q[0:3], q[3:7] = p, quat
        for k, name in enumerate(self.names):
            jid = model.getJointId(name)
            iq, nq = model.idx_qs[jid], model.nqs[jid]
            q[iq : iq + nq] = [theta_all[k]] if nq == 1 else [math.cos(theta_all[k]), math.sin(theta_all[k])]
            if k in self.rotor_of:
                rid = model.getJointId(self.rotor_of[k])
                q[model.idx_qs[rid]] = self.motors[k]["N"] * theta_all[k]
        return q

    # state layout: p 3 | quat 4 | theta nf | v 6+nf | i n | (energy integrals 3)
    def configuration(self, y):
        nf = self.nf
        q = self.q_template.copy()  # the locked joints and rotors at q0, N q0
        q[0:3] = y[0:3]
        quat = y[3:7]
        q[3:7] = quat / np.linalg.norm(quat)
        theta = y[7 : 7 + nf]
        for f in range(nf):
            iq = self.iq[f]
            if self.nq_j[f] == 1:
                q[iq] = theta[f]
            else:
                q[iq], q[iq + 1] = math.cos(theta[f]), math.sin(theta[f])
        for f, iq, _, gear in self.rotors:
            q[iq] = gear * theta[f]
        return q

    def split(self, y):
        nf, n = self.nf, len(self.names)
        v = y[7 + nf : 13 + 2 * nf]
        i = y[13 + 2 * nf : 13 + 2 * nf + n]
        return v, i

    def joint_rates(self, v):
        """Rates of every motor's joint (0 when locked)."""
        dq = np.zeros(len(self.names))
        dq[self.free] = v[6:]
        return dq

    def acceleration(self, q, v, tau):
        """dv/dt for the reduced velocity v (base 6, free joints) under joint forces tau:
        T^T M T a = tau - T^T b, M = crba and b = rnea(q, T v, 0) of the full model, the
        locked joints (rows of T zero) at rate 0. Without rotors and locks, pin.aba."""
        v_full = self.T @ v  # Pinocchio's joint order is not the FMU's
        if self.use_aba:
            tau_full = np.zeros(self.model.nv)
            tau_full[self.iv] = tau
            a = pin.aba(self.model, self.data, q, v_full, tau_full)
            return np.concatenate([a[0:6], a[self.iv]])
        mass = pin.crba(self.model, self.data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        bias = pin.rnea(self.model, self.data, q, v_full, np.zeros(self.model.nv))
        rhs = -self.T.T @ bias
        rhs[6:] += tau
        return np.linalg.solve(self.T.T @ mass @ self.T, rhs)

    def rhs(self, t, y, voltages, with_energy):
        self.evaluations += 1
        nf = self.nf
        q = self.configuration(y)
        v, i = self.split(y)
        dq = self.joint_rates(v)
        tau = (self.N * (self.K * i - self.b * self.N * dq))[self.free]
        dv = self.acceleration(q, v, tau)
        di = (voltages - self.R * i - self.K * self.N * dq) / self.L
        # kinematics: p' = R v_lin, quat' = 1/2 quat (x) (omega, 0), theta' = joint rates
        quat = y[3:7]
        qv, qw = quat[0:3], quat[3]
        omega = v[3:6]
        dp = quat_to_matrix(quat) @ v[0:3]
        dquat = np.concatenate([0.5 * (qw * omega + np.cross(qv, omega)), [-0.5 * qv @ omega]])
        out = [dp, dquat, v[6:], dv, di]
        if with_energy:
            rate = self.N * dq
            out.append([voltages @ i, self.R @ (i * i), self.b @ (rate * rate)])
        return np.concatenate(out)

    def initial_state(self, base_cm=None, base_rpy=None, with_energy=False):
        quat = rpy_to_quat_xyzw(base_rpy if base_rpy is not None else (0.0, 0.0, 0.0))
        rot = quat_to_matrix(quat)
        if base_cm is None:  # root frame at the origin
            origin = np.zeros(3)
        else:
            origin = np.asarray(base_cm, dtype=float) - rot @ self.base_lever
        n = len(self.names)
        parts = [origin, quat, self.q0[self.free], np.zeros(6 + self.nf), np.zeros(n)]
        if with_energy:
            parts.append(np.zeros(3))
        return np.concatenate(parts)

    def observe(self, y):
        """Sampled quantities of one state (see Result)."""
        model, data = self.model, self.data
        q = self.configuration(y)
        v, i = self.split(y)
        v_full = self.T @ v
        theta = self.q0.copy()
        theta[self.free] = y[7 : 7 + self.nf]
        dq = self.joint_rates(v)
        rot = quat_to_matrix(y[3:7])
        base_cm = y[0:3] + rot @ self.base_lever
        pin.computeCentroidalMomentum(model, data, q, v_full)
        com = np.array(data.com[0])
        hg = data.hg
        energy = pin.computeKineticEnergy(model, data, q, v_full)
        pin.forwardKinematics(model, data, q, v_full)
        p_scale = l_scale = 0.0
        for j in range(1, model.njoints):
            inertia = model.inertias[j]
            placement, twist = data.oMi[j], data.v[j]
            rj = placement.rotation
            omega = rj @ twist.angular
            c_world = placement.act(inertia.lever)
            v_cm = rj @ (twist.linear + np.cross(twist.angular, inertia.lever))
            ic = rj @ (inertia.inertia) @ rj.T
            p_scale += inertia.mass * np.linalg.norm(v_cm)
            l_scale += np.linalg.norm(ic @ omega) + inertia.mass * np.linalg.norm(np.cross(c_world - com, v_cm))
        pin.updateFramePlacements(model, data)
        tips = np.array([data.oMf[f].translation for f in self.tip_ids]).reshape(-1, 3)
        tip_velocity = np.array(
            [pin.getFrameVelocity(model, data, f, pin.LOCAL_WORLD_ALIGNED).linear for f in self.tip_ids]
        ).reshape(-1, 3)
        quat = y[3:7] / np.linalg.norm(y[3:7])
        return dict(
            tips=tips,
            tip_velocity=tip_velocity,
            q=theta,
            dq=dq,
            current=i,
            base_cm=base_cm,
            base_origin=y[0:3].copy(),
            base_quat=np.array([quat[3], quat[0], quat[1], quat[2]]),
            base_omega=rot @ v[3:6],
            com=com,
            p=np.array(hg.linear),
            L=np.array(hg.angular),
            energy=energy,
            magnetic=0.5 * self.L @ (i * i),
            p_scale=p_scale,
            L_scale=l_scale,
            quat_norm=abs(np.linalg.norm(y[3:7]) - 1.0),
        )


def voltages_at(schedule, t, n):
    """The voltages of a piecewise-constant schedule [(t_switch, voltages), ...] at time t
    (the last switch at or before t; zero before the first)."""
    v = np.zeros(n)
    for t_switch, values in schedule:
        if t_switch <= t:
            v = np.asarray(values, dtype=float)
    return v


def simulate_reference(
    urdf_path,
    motors,
    q0,
    voltage_schedule,
    t_end,
    rtol=1e-12,
    atol=1e-12,
    sample_times=None,
    *,
    locks=None,
    tip_frames=(),
    base_cm=None,
    base_rpy=None,
    method="DOP853",
    with_energy=True,
    **solver_options,
):
    """Simulate the robot of `urdf_path` from rest and return a Result at `sample_times`.

    motors: {joint name: {K, R, L, b, N, J}} in FMU order (arm by arm, base outwards);
    q0: start angles ({name: angle} or a list in FMU order); voltage_schedule: [(t_switch,
    voltages in FMU order)], piecewise constant, zero before the first switch; base_cm /
    base_rpy: the start position of the base CM and the ZYX attitude (default: the root
    frame at the identity pose); tip_frames: URDF link names whose origins are the tips. The integration restarts at every switch and every sample
    time, so discontinuities sit exactly at segment ends and samples are integrator steps
    (no interpolation).
    """
    ref = ReferenceModel(urdf_path, motors, locks=locks, q0=q0, tip_frames=tip_frames)
    n = len(ref.names)
    if sample_times is None:
        sample_times = [0.0, t_end]
    samples = np.asarray(sample_times, dtype=float)
    if samples.min() < 0 or samples.max() > t_end + 1e-15:
        raise ValueError("sample times must lie in [0, t_end]")
    switches = [float(t) for t, _ in voltage_schedule]
    breaks = np.unique(np.concatenate([[0.0, float(t_end)], samples, [t for t in switches if 0 < t < t_end]]))
    y = ref.initial_state(base_cm, base_rpy, with_energy)
    records = {}
    norm_error = 0.0

    def record(t, y):
        nonlocal norm_error
        obs = ref.observe(y)
        norm_error = max(norm_error, obs.pop("quat_norm"))
        if with_energy:
            obs["work_in"], obs["loss_r"], obs["loss_b"] = y[-3:]
        records[t] = obs

    record(0.0, y)
    first_step = None
    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        volts = voltages_at(voltage_schedule, t0, n)
        sol = solve_ivp(
            ref.rhs,
            (t0, t1),
            y,
            method=method,
            rtol=rtol,
            atol=atol,
            args=(volts, with_energy),
            first_step=None if first_step is None else min(first_step, t1 - t0),
            **solver_options,
        )
        if sol.status != 0:
            raise RuntimeError(f"solve_ivp failed on [{t0}, {t1}]: {sol.message}")
        if len(sol.t) > 2:
            first_step = sol.t[-2] - sol.t[-3]  # the last unclipped step
        y = sol.y[:, -1]
        record(float(t1), y)

    keys = records[0.0].keys()
    out = {k: np.array([records[float(t)][k] for t in samples]) for k in keys}
    if not with_energy:
        for k in ("work_in", "loss_r", "loss_b"):
            out[k] = np.full(len(samples), np.nan)
    return Result(t=samples, quat_norm_error=norm_error, rhs_evaluations=ref.evaluations, **out)


def simulate_robot(robot, voltage_schedule, t_end, sample_times, **kwargs):
    """simulate_reference for a robots.Robot (motors, q0 and locks from its TOML)."""
    return simulate_reference(
        robot.urdf_path,
        robot.motors,
        robot.q0,
        voltage_schedule,
        t_end,
        sample_times=sample_times,
        locks=robot.lock,
        tip_frames=robot.tip_frames(),
        **kwargs,
    )


def random_schedule(rng, n_joints, t_end, step=0.01, amplitude=1.0, segment=(0.2, 1.0)):
    """A piecewise-constant voltage schedule whose switches lie on the communication grid:
    [(t_switch, voltages)], first switch at 0, segments of `segment` seconds."""
    schedule, k = [], 0
    k_end = round(t_end / step)
    while k < k_end:
        schedule.append((k * step, rng.uniform(-amplitude, amplitude, size=n_joints)))
        k += int(rng.integers(round(segment[0] / step), round(segment[1] / step) + 1))
    return schedule
