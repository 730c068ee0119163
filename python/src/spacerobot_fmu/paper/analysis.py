"""Post-processing of the paper scenario's cases (scenario.Case): the Fig. 2 circle, the base
disturbance, eq. (26) rebuilt from the recorded current, peaks, momentum drift and the summary
table that `make demo` prints."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np

from .scenario import (
    ARMS,
    DEG,
    JOINTS,
    MARGIN_FRACTION,
    PAPER_BASE_TARGET,
    THETA_FINAL,
    VALIDATION_TIME,
    VALIDATION_VOLTAGE,
    Case,
    PlannerProbe,
    PlanningModel,
    start_value,
    variable_names,
)


def circle_geometry(robot_fmu: Path, overrides: dict, arm: str) -> dict:
    """The tip circle of the validation case (Fig. 2; the virtual manipulator of Vafa & Dubowsky,
    derived in src/dynamics/tests/fig2.rs). With the elbows locked straight each arm is one
    rigid link: length L = a1 + a2, mass M = m1 + m2, first moment M l = m1 l1 + m2 (a1 + l2)
    about its shoulder. With zero momentum and massless rotors the system CM r_cm stays put, and
    eliminating the base position from the CM definition gives, for any motion,
        tip_A = g_A + D_A u(theta_A),   g_A = r_cm + R(theta0) w_A - k_B u(theta_B),
        D_A = L_A - M_A l_A / mT = (a1 - m1 l1 / mT) + (a2 - m2 (a1 + l2) / mT),
        w_A = s_A (1 - M_A / mT) - s_B M_B / mT,   k_B = M_B l_B / mT,
    with u(t) = (cos t, sin t), s the shoulder mounts and theta_A, theta_B the arms' absolute
    angles. D_A, the sum of the arm's two virtual (dynamic) link lengths, is the paper's radius;
    the virtual ground g_A moves with the base attitude theta0 and the other arm, so the path is
    a circle about a fixed point only approximately (circle_deviation)."""
    vs = variable_names(robot_fmu)

    def value(name):
        return overrides.get(name, start_value(vs, name))

    m_total = value("base.m") + sum(value(f"{a}.m[{i}]") for a in ARMS for i in JOINTS)

    def rigid_arm(name):
        m1, m2 = value(f"{name}.m[1]"), value(f"{name}.m[2]")
        a1, a2 = value(f"{name}.a[1]"), value(f"{name}.a[2]")
        l1, l2 = value(f"{name}.l[1]"), value(f"{name}.l[2]")
        mount = np.array([value(f"{name}.mount.x"), value(f"{name}.mount.y")])
        links = (a1 - m1 * l1 / m_total, a2 - m2 * (a1 + l2) / m_total)
        return a1 + a2, m1 + m2, m1 * l1 + m2 * (a1 + l2), mount, links

    other = next(a for a in ARMS if a != arm)
    length, mass, _, mount, links = rigid_arm(arm)
    _, mass_b, moment_b, mount_b, _ = rigid_arm(other)
    return {
        "links": links, "radius": links[0] + links[1], "length": length, "other": other,
        "w": mount * (1 - mass / m_total) - mount_b * mass_b / m_total, "k_other": moment_b / m_total,
    }


def _rotate(v: np.ndarray, th: np.ndarray) -> np.ndarray:
    """R(th) v for each th: (n, 2)."""
    c, s = np.cos(th), np.sin(th)
    return np.stack([c * v[0] - s * v[1], s * v[0] + c * v[1]], axis=1)


def _unit(th: np.ndarray) -> np.ndarray:
    return np.stack([np.cos(th), np.sin(th)], axis=1)


def circle_deviation(case: Case, geometry: dict, arm: str) -> dict:
    """The tip against the circle of radius D_A about the fixed centre c_A = g_A(0), the initial
    virtual ground (circle_geometry). tip - c_A = D_A u(theta_A) + delta with
    delta = (R(theta0) - R(theta0(0))) w_A - k_B (u(theta_B) - u(theta_B(0))) + (r_cm - r_cm(0)),
    so at each sample | |tip - c_A| - D_A | <= |delta|
        <= 2 |w_A| |sin(dtheta0 / 2)| + 2 k_B |sin(dtheta_B / 2)| + |dr_cm|,
    the bound from the base's rotation and the other arm's swing since the start. Returns the
    centre, the largest deviation and the largest bound along the run, and the arm's sweep."""
    th0 = case["robot.base.theta"]
    th_a = case[f"robot.{arm}.theta[1]"]
    th_b = case[f"robot.{geometry['other']}.theta[1]"]
    cm = np.stack([case["robot.system.cm.x"], case["robot.system.cm.y"]], axis=1)
    tip = np.stack([case[f"robot.{arm}.tip.x"], case[f"robot.{arm}.tip.y"]], axis=1)
    w, k = geometry["w"], geometry["k_other"]
    centre = cm[0] + _rotate(w, th0[:1])[0] - k * _unit(th_b[:1])[0]
    deviation = np.abs(np.linalg.norm(tip - centre, axis=1) - geometry["radius"])
    bound = (2 * np.linalg.norm(w) * np.abs(np.sin((th0 - th0[0]) / 2))
             + 2 * k * np.abs(np.sin((th_b - th_b[0]) / 2)) + np.linalg.norm(cm - cm[0], axis=1))
    return {"centre": centre, "deviation": float(deviation.max()), "bound": float(bound.max()),
            "sweep": abs(th_a[-1] - th_a[0]) / DEG}


def disturbance(case: Case) -> float:
    th = case["robot.base.theta"]
    return float(th.max() - th.min())


def motor_voltage_eq26(case: Case, robot_fmu: Path, arm: str, joint: int) -> np.ndarray:
    """The voltage the motor must have seen, from eq. (26) and the recorded current and joint
    rate: V = L di/dt + R i + K N dq, a cross-check of the robot's <arm>.voltage[i] output.
    di/dt is the second-order backward difference: the master reads the outputs at a
    communication point before it passes the new references, so the recorded voltage is the
    one at the end of the step just taken (the references' jerk jumps at the motion's ends,
    and with it di/dt)."""
    vs = variable_names(robot_fmu)
    overrides = case.parameters["robot"]

    def value(name):
        return overrides.get(name, start_value(vs, name))

    ind, res, k, n = (value(f"{arm}.motor.{p}[{joint}]") for p in ("L", "R", "K", "N"))
    i = case[f"robot.{arm}.current[{joint}]"]
    dq = case[f"robot.{arm}.dq[{joint}]"]
    return ind * backward_rate(i, case["time"]) + res * i + k * n * dq


def backward_rate(x: np.ndarray, t: np.ndarray) -> np.ndarray:
    """dx/dt from each sample and the two before it (the first two from the two after)."""
    rate = np.gradient(x, t, edge_order=2)
    h1, h2 = t[1:-1] - t[:-2], t[2:] - t[1:-1]
    x0, x1, x2 = x[:-2], x[1:-1], x[2:]
    # derivative at the last of three points of the parabola through them
    rate[2:] = (h2 / (h1 * (h1 + h2)) * x0 - (h1 + h2) / (h1 * h2) * x1
                + (h1 + 2 * h2) / (h2 * (h1 + h2)) * x2)
    return rate


def peak(case: Case, name: str) -> float:
    key = f"robot.{name}"
    if key not in case.results.dtype.names:
        return float("nan")
    return float(np.abs(case[key]).max())


def momentum_drift(case: Case) -> dict:
    return {
        n: float(np.abs(case[f"robot.{n}"] - case[f"robot.{n}"][0]).max())
        for n in ("system.p.x", "system.p.y", "system.L.z")
        if f"robot.{n}" in case.results.dtype.names
    }


def summary_text(main: Case, heavy: Case, main_paper: Case, heavy_paper: Case, validation: Case | None,
                 circles: dict, timings: dict, refusal: PlannerProbe | None = None) -> str:
    r = main.results
    lines = []
    add = lines.append
    add("Paper scenario (Rathee & Pathak 2015): PolynomialPlanner -> SpaceRobot (servo drive), fmpy, 1 ms")
    if refusal is not None:
        if refusal.accepted:
            add("The paper's printed plan (b4 = 20, base to 5 deg): accepted by the planner")
        else:
            first = next((m for m in refusal.errors if m.strip()), "(no message)").strip()
            add("The paper's printed plan (b4 = 20, base to 5 deg) is refused by the planner:")
            for line in first.splitlines():
                lines.extend(textwrap.wrap(line, 100, initial_indent="  ", subsequent_indent="      "))
    for case in (main, main_paper):
        lo, hi = case.reachable or (float("nan"), float("nan"))
        model = "exact model" if case.planning_model is PlanningModel.EXACT else "paper's model"
        add(f"Reachable final base attitudes with automatic b4 and split, {model}: [{lo / DEG:.2f}, {hi / DEG:.2f}] deg")
    where = "reached by both models, used as is" if abs(main.target - PAPER_BASE_TARGET) < 1e-12 else (
        f"nearest 5 deg keeping {MARGIN_FRACTION:.0%} of the common range from the singular ends")
    add(f"Base target: {main.target / DEG:.2f} deg ({where}); the plan below is the exact model's")
    for arm in ARMS:
        b4 = main.calculated.get(f"{arm}.b4_used")
        share = main.calculated.get(f"{arm}.share_used")
        if b4 is not None:
            add(f"  {arm}: b4 = {b4:.6f} kg m^2, share of base rotation = {share / DEG:.2f} deg")
    add("")
    add(f"{'joint':<12s}{'q target':>11s}{'q final':>11s}{'error':>11s}{'max track':>11s}"
        f"{'th target':>11s}{'th final':>11s}{'|torque|':>11s}{'|current|':>11s}{'|voltage|':>11s}{'|V| eq.26':>11s}")
    add(f"{'':<12s}{'deg':>11s}{'deg':>11s}{'deg':>11s}{'err deg':>11s}{'deg':>11s}{'deg':>11s}"
        f"{'max N m':>11s}{'max A':>11s}{'max V':>11s}{'max V':>11s}")
    for arm in ARMS:
        for i in JOINTS:
            q = r[f"robot.{arm}.q[{i}]"]
            q_ref = r[f"planner.{arm}.q_ref[{i}]"]
            th_final = THETA_FINAL[arm][i - 1]
            add(
                f"{arm}[{i}]".ljust(12)
                + f"{q_ref[-1] / DEG:11.4f}{q[-1] / DEG:11.4f}{(q[-1] - q_ref[-1]) / DEG:11.2e}"
                f"{np.abs(q - q_ref).max() / DEG:11.2e}{th_final:11.3f}{r[f'robot.{arm}.theta[{i}]'][-1] / DEG:11.3f}"
                f"{peak(main, f'{arm}.torque[{i}]'):11.4g}{peak(main, f'{arm}.current[{i}]'):11.4g}"
                f"{peak(main, f'{arm}.voltage[{i}]'):11.4g}"
                f"{np.abs(main.derived.get(f'{arm}.V_eq26[{i}]', np.nan)).max():11.4g}"
            )
    add("  |voltage|: the robot's voltage output at the communication points; |V| eq.26: L di/dt + R i + K N dq")
    add("  from the recorded current (backward differences) and rate.")
    mismatch = max(
        (float(np.abs(main.derived[f"{arm}.V_eq26[{i}]"][1:-1] - main[f"robot.{arm}.voltage[{i}]"][1:-1]).max()), arm, i)
        for arm in ARMS for i in JOINTS if f"{arm}.V_eq26[{i}]" in main.derived
    ) if main.derived else None
    if mismatch is not None:
        worst, arm, i = mismatch
        add(f"  They differ by up to {worst:.3g} V ({arm}[{i}]): the servo feeds the current's rate forward and")
        add("  extrapolates its references with their jerk and snap, so its voltage is continuous across communication points.")
    add("")
    add(f"{'case':<26s}{'model':<7s}{'reachable':>16s}{'planned':>9s}{'actual':>9s}{'miss':>11s}"
        f"{'disturb.':>10s}{'plan dist.':>11s}")
    add(f"{'(final base attitude)':<33s}{'deg':>16s}{'deg':>9s}{'deg':>9s}{'deg':>11s}{'deg':>10s}{'deg':>11s}")
    rows = ((main, "Table 2 base (Fig. 8)"), (main_paper, ""), (heavy, "10 kg, 1 kg m^2 (Fig. 9)"), (heavy_paper, ""))
    for case, label in rows:
        plan = case["planner.base.theta_plan"]
        act = case["robot.base.theta"]
        model = "exact" if case.planning_model is PlanningModel.EXACT else "paper"
        lo, hi = case.reachable
        add(
            f"{label:<26s}{model:<7s}{f'[{lo / DEG:.2f}, {hi / DEG:.2f}]':>16s}{plan[-1] / DEG:9.3f}{act[-1] / DEG:9.3f}"
            f"{(act[-1] - case.target) / DEG:11.2e}{disturbance(case) / DEG:10.3f}{(plan.max() - plan.min()) / DEG:11.3f}"
        )
    add("  exact: the full robot's zero-momentum map; paper: eq. (17), each arm alone at the base CM, no rotors")
    add("")
    drift = momentum_drift(main)
    add("Momentum drift (max |change|, Table 2 case): " + ", ".join(f"{k} {v:.2e}" for k, v in drift.items()))
    if validation is not None and circles:
        add("")
        add(f"Validation (Fig. 2): base 400 kg / 300 kg m^2, elbows locked, {VALIDATION_VOLTAGE} V on both shoulders, {VALIDATION_TIME:g} s")
        for arm, (geo, fit) in circles.items():
            links = " + ".join(f"{x:.5f}" for x in geo["links"])
            add(f"  {arm}: radius {links} = {geo['radius']:.5f} m (virtual links; a1 + a2 - "
                f"{(geo['length'] - geo['radius']) * 1e3:.2f} mm), swept {fit['sweep']:.0f} deg")
            add(f"    max deviation {fit['deviation'] * 1e3:.3f} mm from it about the initial virtual ground (drawn),")
            add(f"    bound {fit['bound'] * 1e3:.3f} mm from the base's rotation and the other arm's swing")
    if timings:
        add("")
        add("Wall time: " + ", ".join(f"{k} {v:.1f} s" for k, v in timings.items()))
    return "\n".join(lines) + "\n"
