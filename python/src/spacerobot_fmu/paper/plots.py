"""The paper's figures (Figs. 2-9 and the motor currents and voltages) from the scenario's cases,
and their CSV files."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import plotting
from .scenario import ARMS, DEG, JOINTS, VALIDATION_TIME, VALIDATION_VOLTAGE, Case, PlanningModel

DPI = 120  # the demo's figures (the Servicer's too)


def plot_tip_circles(case: Case, circles: dict, path: Path) -> Path:
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(8, 6.5))
    colors = {"mission": "tab:blue", "balance": "tab:red"}
    phi = np.linspace(0, 2 * np.pi, 721)
    for arm in ARMS:
        geo, fit = circles[arm]
        c = fit["centre"]
        x, y = case[f"robot.{arm}.tip.x"], case[f"robot.{arm}.tip.y"]
        ax.plot(x, y, color=colors[arm], lw=3.5, alpha=0.6, label=f"{arm} tip (simulated)")
        ax.plot(x[0], y[0], "o", color=colors[arm], ms=6, label=f"{arm} tip start")
        ax.plot(c[0] + geo["radius"] * np.cos(phi), c[1] + geo["radius"] * np.sin(phi), "--", color="k", lw=0.9,
                label=f"{arm}: r = sum of virtual links = {geo['radius']:.5f} m (tip within {fit['deviation'] * 1e3:.2f} mm)")
        ax.plot(*c, "x", color=colors[arm], ms=9, mew=2, label=f"{arm} initial virtual ground")
    ax.set_aspect("equal")
    ax.set_xlabel("X_tip [m]")
    ax.set_ylabel("Y_tip [m]")
    ax.set_title("Fig. 2: tip paths, elbows locked, base 400 kg / 300 kg m$^2$,\n"
                 f"{VALIDATION_VOLTAGE:g} V step on both shoulder motors for {VALIDATION_TIME:g} s")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)
    return plotting.save(fig, path, DPI)


def _joint_plot(case: Case, actual: str, planned: str, scale: float, ylabel: str, title: str, path: Path) -> Path:
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    t = case["time"]
    for arm in ARMS:
        for i in JOINTS:
            line, = ax.plot(t, case[f"robot.{arm}.{actual}[{i}]"] / scale, lw=2, label=f"{arm} {i} (robot)")
            ax.plot(t, case[f"planner.{arm}.{planned}[{i}]"] / scale, "--", color="k", lw=0.8,
                    label="planned" if (arm, i) == ("mission", 1) else None)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return plotting.save(fig, path, DPI)


def plot_tip_velocity(case: Case, arm: str, fig_no: int, path: Path) -> Path:
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    t = case["time"]
    vx, vy = case[f"robot.{arm}.tip.vx"], case[f"robot.{arm}.tip.vy"]
    ax.plot(t, vx, label="v_x")
    ax.plot(t, vy, label="v_y")
    ax.plot(t, np.hypot(vx, vy), "k--", label="|v|")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tip velocity [m/s]")
    ax.set_title(f"Fig. {fig_no}: end-effector velocity of the {arm} arm")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return plotting.save(fig, path, DPI)


def plot_torques(case: Case, path: Path) -> Path:
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    t = case["time"]
    for arm in ARMS:
        for i in JOINTS:
            ax.plot(t, case[f"robot.{arm}.torque[{i}]"], label=f"{arm} joint {i}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("joint torque [N m]")
    ax.set_title("Fig. 7: joint torques of both arms")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return plotting.save(fig, path, DPI)


def plot_motor(case: Case, path: Path) -> Path:
    plt = plotting.pyplot()
    names = case.results.dtype.names
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 9), sharex=True)
    t = case["time"]
    for arm in ARMS:
        for i in JOINTS:
            a1.plot(t, case[f"robot.{arm}.current[{i}]"], label=f"{arm} joint {i}")
            if f"robot.{arm}.voltage[{i}]" in names:
                line, = a2.plot(t, case[f"robot.{arm}.voltage[{i}]"], label=f"{arm} joint {i}: output voltage[{i}]")
            if f"{arm}.V_eq26[{i}]" in case.derived:
                a2.plot(t, case.derived[f"{arm}.V_eq26[{i}]"], "--", color=line.get_color(), lw=1,
                        label=f"{arm} joint {i}: L di/dt + R i + K N dq")
    a1.set_ylabel("armature current [A]")
    a2.set_ylabel("motor voltage [V]")
    a2.set_xlabel("time [s]")
    a1.set_title("Motor currents and voltages (servo drive, Table 1 motors)")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
    a1.legend(fontsize=8)
    a2.legend(fontsize=7, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.15))
    return plotting.save(fig, path, DPI)


def plot_base(exact: Case, paper: Case, fig_no: int, title: str, path: Path) -> Path:
    """The base attitude: the real robot under the paper's plan, the exact plan, the real robot
    under the exact plan (and the rates below)."""
    plt = plotting.pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    t = exact["time"]
    plan = exact["planner.base.theta_plan"]
    a1.plot(t, paper["robot.base.theta"] / DEG, color="tab:orange", lw=2,
            label=f"robot, paper's plan (planning_model {PlanningModel.PAPER:d})")
    a1.plot(t, plan / DEG, "k--", label=f"exact plan (planning_model {PlanningModel.EXACT:d})")
    a1.plot(t, exact["robot.base.theta"] / DEG, color="tab:blue", lw=1.2, label="robot, exact plan")
    a1.axhline(exact.target / DEG, color="tab:green", lw=0.8, ls=":", label=f"target {exact.target / DEG:.2f} deg")
    a1.set_ylabel("base attitude [deg]")
    a1.set_title(f"Fig. {fig_no}: base disturbance and base rate, {title}")
    a2.plot(t, paper["robot.base.omega"] / DEG, color="tab:orange", lw=2, label="robot, paper's plan")
    a2.plot(t, np.gradient(plan, t) / DEG, "k--", label="exact plan (d/dt)")
    a2.plot(t, exact["robot.base.omega"] / DEG, color="tab:blue", lw=1.2, label="robot, exact plan")
    a2.set_ylabel("base rate [deg/s]")
    a2.set_xlabel("time [s]")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    return plotting.save(fig, path, DPI)


PLOT_FILES = (
    "fig2_tip_circles.png",
    "fig3_joint_paths.png",
    "fig4_joint_rates.png",
    "fig5_mission_tip_velocity.png",
    "fig6_balance_tip_velocity.png",
    "fig7_torques.png",
    "fig8_base_attitude.png",
    "fig9_base_attitude_heavy_base.png",
    "motor_currents_voltages.png",
)
CSV_FILES = ("paper_case.csv", "heavy_base_case.csv", "paper_case_planning_model_1.csv",
             "heavy_base_case_planning_model_1.csv", "validation_case.csv")


def write_plots(main: Case, heavy: Case, main_paper: Case, heavy_paper: Case, validation: Case,
                circles: dict, plots: Path) -> list[Path]:
    plots.mkdir(parents=True, exist_ok=True)
    f = dict(zip([n.split(".")[0] for n in PLOT_FILES], [plots / n for n in PLOT_FILES]))
    return [
        plot_tip_circles(validation, circles, f["fig2_tip_circles"]),
        _joint_plot(main, "theta", "theta_ref", DEG, "absolute link angle [deg]",
                    "Fig. 3: paths of the four joints (absolute link angles)", f["fig3_joint_paths"]),
        _joint_plot(main, "dq", "dq_ref", DEG, "joint rate [deg/s]",
                    "Fig. 4: joint rates of both arms (relative)", f["fig4_joint_rates"]),
        plot_tip_velocity(main, "mission", 5, f["fig5_mission_tip_velocity"]),
        plot_tip_velocity(main, "balance", 6, f["fig6_balance_tip_velocity"]),
        plot_torques(main, f["fig7_torques"]),
        plot_base(main, main_paper, 8, "Table 2 base (4 kg, 0.4 kg m$^2$)", f["fig8_base_attitude"]),
        plot_base(heavy, heavy_paper, 9, "base 10 kg, 1 kg m$^2$", f["fig9_base_attitude_heavy_base"]),
        plot_motor(main, f["motor_currents_voltages"]),
    ]


def write_csv(results: np.ndarray, path: Path) -> Path:
    names = results.dtype.names
    data = results.view(np.float64).reshape(len(results), -1)
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.17g")
    return path
