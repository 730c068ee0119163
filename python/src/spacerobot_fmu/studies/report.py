"""Statistics and plots of the studies' tables (pandas DataFrames of results.parquet)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from .. import plotting

DEG = math.pi / 180.0
CONFIDENCE = 0.95


def describe(values, confidence: float = CONFIDENCE) -> dict:
    """Mean and standard deviation with their confidence intervals (Student t for the mean,
    chi-square for the standard deviation: normal samples), percentiles, extremes."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    n = len(x)
    out = {"n": n, "mean": math.nan, "std": math.nan, "mean_ci": [math.nan, math.nan],
           "std_ci": [math.nan, math.nan], "p2.5": math.nan, "median": math.nan, "p97.5": math.nan,
           "min": math.nan, "max": math.nan, "confidence": confidence}
    if n == 0:
        return out
    mean = float(x.mean())
    out.update({"mean": mean, "p2.5": float(np.percentile(x, 2.5)), "median": float(np.median(x)),
                "p97.5": float(np.percentile(x, 97.5)), "min": float(x.min()), "max": float(x.max())})
    if n >= 2:
        std = float(x.std(ddof=1))
        a = 1.0 - confidence
        half = float(stats.t.ppf(1 - a / 2, n - 1)) * std / math.sqrt(n)
        out.update({"std": std, "mean_ci": [mean - half, mean + half],
                    "std_ci": [std * math.sqrt((n - 1) / stats.chi2.ppf(1 - a / 2, n - 1)),
                               std * math.sqrt((n - 1) / stats.chi2.ppf(a / 2, n - 1))]})
    return out


def sensitivity(df: pd.DataFrame, factors: dict[str, str], nominal: dict, spread: float,
                metric: str = "base.theta_error") -> pd.DataFrame:
    """Which parameter moves `metric` most: the metric's change per one standard deviation of
    each factor's relative deviation (a linear fit over all factors when there are enough
    samples, else one factor at a time), and the correlation. factors: label -> column."""
    ok = df[df["error"].isna()]
    y = ok[metric].to_numpy(float)
    labels = list(factors)
    x = np.column_stack([ok[factors[k]].to_numpy(float) / nominal[factors[k]] - 1.0 for k in labels]) \
        if labels else np.zeros((len(ok), 0))
    n, k = x.shape
    varying = x.std(axis=0) > 0 if n else np.zeros(k, bool)
    coef = np.full(k, np.nan)
    method = "none (no spread)"
    if n > 2 * k + 2 and varying.all():
        design = np.column_stack([np.ones(n), x])
        coef = np.linalg.lstsq(design, y, rcond=None)[0][1:]
        method = "linear fit over all parameters"
    elif n >= 3 and varying.any():
        for j in np.flatnonzero(varying):
            coef[j] = np.cov(x[:, j], y)[0, 1] / x[:, j].var(ddof=1)
        method = "one parameter at a time"
    corr = np.array([np.corrcoef(x[:, j], y)[0, 1] if varying[j] and y.std() > 0 else np.nan for j in range(k)])
    out = pd.DataFrame({"parameter": labels, "per_sigma": coef * spread, "correlation": corr})
    out["method"] = method
    return out.reindex(out["per_sigma"].abs().sort_values(ascending=False).index).reset_index(drop=True)


def write_table(df: pd.DataFrame, summary: str, out: Path) -> list[Path]:
    """Every study's two plain outputs: the rows as results.csv and the summary as summary.txt."""
    df.to_csv(out / "results.csv", index=False)
    (out / "summary.txt").write_text(summary)
    return [out / "results.csv", out / "summary.txt"]


def write_json(path: Path, data) -> Path:
    path.write_text(json.dumps(data, indent=1, default=float) + "\n")
    return path


# ---- plots -------------------------------------------------------------------------------------


DPI = 110


def plot_histograms(df: pd.DataFrame, joint_errors: list[str], v_max: float, title: str, path: Path,
                    attitude: bool = False) -> Path:
    """Final base attitude error (attitude: the angle of a 3D robot's), joint errors, peak
    current and voltage."""
    plt = plotting.pyplot()
    ok = df[df["error"].isna()]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    a = axes[0, 0]
    if attitude:
        a.hist(ok["base.attitude_error"] / DEG, bins="auto", color="tab:blue", alpha=0.8)
        a.set_xlabel("angle between the final base attitude and the plan's [deg]")
    else:
        a.hist(ok["base.theta_error"] / DEG, bins="auto", color="tab:blue", alpha=0.8)
        a.axvline(0, color="k", lw=0.8)
        a.set_xlabel("final base attitude - plan [deg]")
    a.set_title("final base attitude error")
    a = axes[0, 1]
    # each joint ends near its own (nominal) error: one box per joint, not overlaid histograms
    a.boxplot([ok[n].to_numpy(float) / DEG * 1e3 for n in joint_errors], vert=False,
              tick_labels=[n.replace(".q_error", " ") for n in joint_errors])
    a.xaxis.set_major_locator(plt.MaxNLocator(6))
    a.set_xlabel("final joint error q - q_ref [millidegree]")
    a.set_title("final joint errors")
    a = axes[1, 0]
    a.hist(ok["peak_current"], bins="auto", color="tab:orange", alpha=0.8)
    a.set_xlabel("peak |current| over all motors [A]")
    a.set_title("peak motor current")
    a = axes[1, 1]
    a.hist(ok["peak_voltage"], bins="auto", color="tab:red", alpha=0.8)
    if math.isfinite(v_max) and ok["peak_voltage"].max() > 0.5 * v_max:
        a.axvline(v_max, color="k", ls="--", label=f"V_max = {v_max:g} V")
        a.legend(fontsize=8)
    a.set_xlabel("peak |voltage| over all motors [V]")
    a.set_title("peak motor voltage")
    for a in axes.flat:
        if a is not axes[0, 1]:
            a.set_ylabel("samples")
        a.grid(True, alpha=0.3)
    fig.suptitle(title)
    return plotting.save(fig, path, DPI)


def _describe_parameter(name: str) -> str:
    """'balance.I[1]' -> 'balance.I[1] link inertia' (I and l look alike in most fonts)."""
    import re

    kinds = [(r"\.motor\.J\[", "rotor inertia"), (r"\.I\[", "link inertia"), (r"\.l\[", "link CM offset"),
             (r"\.m\[", "link mass"), (r"\.cm\[", "link CM offset"), (r"^base\.m$", "base mass"), (r"^base\.I", "base inertia")]
    for pattern, kind in kinds:
        if re.search(pattern, name):
            return f"{name}  {kind}"
    return name


def plot_sensitivity(table: pd.DataFrame, title: str, path: Path) -> Path:
    plt = plotting.pyplot()
    t = table.dropna(subset=["per_sigma"]).iloc[::-1]
    fig, ax = plt.subplots(figsize=(8, 0.3 * max(len(t), 4) + 1.5))
    colors = ["tab:red" if v > 0 else "tab:blue" for v in t["per_sigma"]]
    ax.barh([_describe_parameter(p) for p in t["parameter"]], t["per_sigma"] / DEG, color=colors)
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("change of the final base attitude per 1 sigma of the parameter [deg]")
    method = table["method"].iloc[0] if len(table) else ""
    ax.set_title(f"{title}\n({method})", fontsize=10)
    ax.grid(True, axis="x", alpha=0.3)
    return plotting.save(fig, path, DPI)


def plot_reachability(df: pd.DataFrame, target: float, paper: tuple[float, float] | None, path: Path,
                      title: str) -> Path:
    """Left: the largest reachable final base attitude (log colours) with the line where it
    equals the target; right: where the target is reachable."""
    plt = plotting.pyplot()
    from matplotlib.colors import ListedColormap, LogNorm
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    masses = np.sort(df["base.m"].unique())
    inertias = np.sort(df["base.I"].unique())

    def grid(column):
        return df.pivot(index="base.I", columns="base.m", values=column).reindex(index=inertias, columns=masses)

    hi = grid("theta_final_max").to_numpy(float) / DEG
    ok = grid("target_reachable").to_numpy(float)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    ax = axes[0]
    positive = hi[np.isfinite(hi) & (hi > 0)]
    norm = LogNorm(positive.min(), positive.max()) if positive.size and positive.min() < positive.max() else None
    mesh = ax.pcolormesh(masses, inertias, hi, shading="nearest", cmap="viridis", norm=norm)
    fig.colorbar(mesh, ax=ax, label="largest reachable final base attitude [deg]")
    handles = []
    if len(masses) > 1 and len(inertias) > 1:
        ax.contour(masses, inertias, hi, levels=[target / DEG], colors="w", linewidths=2)
        handles.append(Line2D([], [], color="w", lw=2, label=f"largest = {target / DEG:g} deg"))
    ax.set_title("largest reachable final base attitude")
    axes[1].pcolormesh(masses, inertias, ok, shading="nearest", cmap=ListedColormap(["#d9d9d9", "#4daf4a"]),
                       vmin=0, vmax=1)
    axes[1].set_title(f"is {target / DEG:g} deg reachable?")
    legend2 = [Patch(color="#4daf4a", label="reachable"), Patch(color="#d9d9d9", label="out of reach")]
    for ax, extra in ((axes[0], handles), (axes[1], legend2)):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("base mass [kg]")
        marks = list(extra)
        if paper is not None:
            ax.plot(*paper, "r*", ms=13)
            marks.append(Line2D([], [], color="r", marker="*", ls="", ms=10, label="paper's robot (Table 2)"))
        ax.legend(handles=marks, fontsize=8, loc="upper right", framealpha=0.8)
    axes[0].set_ylabel("base inertia I.xx = I.yy = I.zz [kg m$^2$]")
    fig.suptitle(title)
    return plotting.save(fig, path, DPI)


def plot_attitude_map(df: pd.DataFrame, default_target, duration: float, v_max: float, path: Path) -> Path:
    """Heat maps over target roll x pitch (deg), one per quantity: what the planner said, its
    residual, iterations and T_min, the peak voltage and the co-simulated final attitude miss;
    the planner's default target marked where it lies in the map's yaw plane."""
    plt = plotting.pyplot()
    from matplotlib.colors import ListedColormap, LogNorm
    from matplotlib.patches import Patch

    rolls = np.sort(df["base.roll_final"].unique())
    pitches = np.sort(df["base.pitch_final"].unique())

    def grid(values):
        frame = df.assign(value=values)
        return frame.pivot(index="base.pitch_final", columns="base.roll_final", values="value") \
            .reindex(index=pitches, columns=rolls).to_numpy(float)

    reasons = ["reached", "T < T_min", "not reachable", "joint limits", "refused"]
    colors = ["#4daf4a", "#ff7f00", "#d9d9d9", "#984ea3", "#e41a1c"]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5), sharex=True, sharey=True)
    x, y = rolls / DEG, pitches / DEG
    ax = axes[0, 0]
    ax.pcolormesh(x, y, grid([reasons.index(r) for r in df["reason"]]), shading="nearest",
                  cmap=ListedColormap(colors), vmin=-0.5, vmax=len(reasons) - 0.5)
    present = set(df["reason"])
    ax.legend(handles=[Patch(color=c, label=r) for r, c in zip(reasons, colors) if r in present], fontsize=8,
              loc="upper right", framealpha=0.8)
    ax.set_title("does the planner reach the target?")

    def heat(ax, values, title, label, log=False, line=None):
        z = grid(values)
        positive = z[np.isfinite(z) & (z > 0)]
        norm = LogNorm(positive.min(), positive.max()) if log and positive.size and positive.min() < positive.max() \
            else None
        mesh = ax.pcolormesh(x, y, np.where(z > 0, z, np.nan) if log else z, shading="nearest", cmap="viridis",
                             norm=norm)
        fig.colorbar(mesh, ax=ax, label=label)
        if line is not None and len(x) > 1 and len(y) > 1 and np.isfinite(z).sum() > 3 \
                and np.nanmin(z) < line < np.nanmax(z):
            ax.contour(x, y, z, levels=[line], colors="w", linewidths=2)
        ax.set_title(title)

    heat(axes[0, 1], df["residual"], "planner's residual", "final attitude error of the plan [rad]", log=True)
    heat(axes[0, 2], df["iterations"], "Gauss-Newton iterations", "iterations")
    heat(axes[1, 0], df["T_min"], f"T_min (white: T = {duration:g} s)", "T_min [s]", line=duration)
    heat(axes[1, 1], df["peak_voltage"], f"peak motor voltage (V_max {v_max:g} V)", "peak |voltage| [V]")
    heat(axes[1, 2], df["final_attitude_miss"], "robot's final attitude vs target (co-simulated)",
         "miss [rad]", log=True)
    roll, pitch, yaw = default_target
    on_plane = abs(yaw - float(df["base.theta_final"].iloc[0])) < 1e-12
    for ax in axes.flat:
        if on_plane:
            ax.plot(roll / DEG, pitch / DEG, "r*", ms=13)
        ax.set_xlabel("target roll [deg]")
    for ax in axes[:, 0]:
        ax.set_ylabel("target pitch [deg]")
    fig.suptitle(f"Reachable base attitudes at yaw {float(df['base.theta_final'].iloc[0]) / DEG:.2f} deg"
                 + ("  (red star: the planner's default target)" if on_plane else ""))
    return plotting.save(fig, path, DPI)
