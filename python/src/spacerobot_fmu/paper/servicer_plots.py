"""The 3D example's figures for `make demo` (servicer_scenario.ServicerCase): base attitude
against plan and target, joint paths against their references, motor voltages against V_max.
Imports plotting and this package's servicer_scenario and plots (the demo's DPI).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import plotting
from .plots import DPI
from .scenario import DEG
from .servicer_scenario import ANGLE_LABELS, ANGLES, ServicerCase, attitude_misses, axis_angle, rotation_angle

PLOT_FILES = ("servicer_base_attitude.png", "servicer_joint_paths.png", "servicer_motor_voltages.png")


def plot_base_attitude(case: ServicerCase, path: Path) -> Path:
    plt = plotting.pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    t = case["time"]
    colors = {"roll": "tab:blue", "pitch": "tab:orange", "theta": "tab:green"}
    for a in ANGLES:
        a1.plot(t, case[f"robot.base.{a}"] / DEG, color=colors[a], lw=2.5, alpha=0.7,
                label=f"{ANGLE_LABELS[a]} (robot)")
        a1.plot(t, case[f"planner.base.{a}_plan"] / DEG, "k--", lw=0.9, label="planned" if a == "roll" else None)
        a1.axhline(case.target[a] / DEG, color=colors[a], lw=0.8, ls=":",
                   label=f"{ANGLE_LABELS[a]} target {case.target[a] / DEG:.3f} deg")
    for a in (a1, a2):
        a.axvline(case.t_end, color="grey", lw=0.6)
    angle, axis = axis_angle(case.target_quaternion)
    a1.set_ylabel("base attitude, ZYX angles [deg]")
    a1.set_title(f"Servicer: base attitude, planned (ServicerPlanner) vs robot (servo drive)\n"
                 f"target {angle / DEG:.2f} deg about ({', '.join(f'{x:.3f}' for x in axis)}), T = {case.T:g} s")
    misses = attitude_misses(case)
    target = case.target_quaternion
    a2.semilogy(t, np.maximum(misses["robot_vs_plan"] / DEG, 1e-12), color="tab:purple", label="robot vs plan")
    a2.semilogy(t, np.maximum(rotation_angle(case.quaternions("robot"), target) / DEG, 1e-12), color="tab:red",
                lw=1, label="robot vs target")
    a2.set_ylabel("rotation angle [deg]")
    a2.set_xlabel("time [s]")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    return plotting.save(fig, path, DPI)


def plot_joint_paths(case: ServicerCase, path: Path) -> Path:
    plt = plotting.pyplot()
    n = len(case.arms)
    fig, axes = plt.subplots(n, 1, figsize=(8, 3.2 * n), sharex=True)
    t = case["time"]
    for ax, (arm, joints) in zip(np.atleast_1d(axes), case.arms.items()):
        for i in joints:
            ax.plot(t, case[f"robot.{arm}.q[{i}]"] / DEG, lw=2, label=f"{arm} {i} (robot)")
            ax.plot(t, case[f"planner.{arm}.q_ref[{i}]"] / DEG, "--", color="k", lw=0.8,
                    label="reference" if i == joints[0] else None)
        ax.axvline(case.t_end, color="grey", lw=0.6)
        ax.set_ylabel(f"{arm} joint angle [deg]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, ncol=2)
    axes = np.atleast_1d(axes)
    axes[0].set_title("Servicer: joint paths, reference (ServicerPlanner) vs robot")
    axes[-1].set_xlabel("time [s]")
    return plotting.save(fig, path, DPI)


def plot_motor_voltages(case: ServicerCase, path: Path) -> Path:
    plt = plotting.pyplot()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 9), sharex=True)
    t = case["time"]
    peak = 0.0
    for arm, joints in case.arms.items():
        for i in joints:
            v = case[f"robot.{arm}.voltage[{i}]"]
            peak = max(peak, float(np.abs(v).max()))
            for a in (a1, a2):
                a.plot(t, v, lw=1.2, label=f"{arm} {i}" if a is a2 else None)
    for s in (1, -1):
        a1.axhline(s * case.V_max, color="tab:red", lw=1.2, ls="--",
                   label=f"$\\pm$V_max = {case.V_max:g} V" if s > 0 else None)
    a1.set_ylim(-1.15 * case.V_max, 1.15 * case.V_max)
    a1.set_title(f"Servicer: motor voltages (servo drive), max |V| = {peak:.3g} V of V_max = {case.V_max:g} V")
    a1.set_ylabel("motor voltage [V]")
    a2.set_ylabel("motor voltage [V] (zoom)")
    a2.set_xlabel("time [s]")
    for a in (a1, a2):
        a.axvline(case.t_end, color="grey", lw=0.6)
        a.grid(True, alpha=0.3)
    a1.legend(fontsize=8)
    a2.legend(fontsize=7, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.15))
    return plotting.save(fig, path, DPI)


def write_servicer_plots(case: ServicerCase, plots: Path) -> list[Path]:
    plots.mkdir(parents=True, exist_ok=True)
    f = [plots / n for n in PLOT_FILES]
    return [plot_base_attitude(case, f[0]), plot_joint_paths(case, f[1]), plot_motor_voltages(case, f[2])]
