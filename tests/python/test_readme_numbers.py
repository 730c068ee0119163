"""The README's planner and demo figures against what the FMUs compute, so that the README cannot
drift from the code.

FIGURES (below) is the one table of expected-vs-computed: each entry is a sentence of the README
(a regular expression anchored on its wording, with {N} where a number is), the section it is
in, and for each number the computed value it must equal at the precision the README prints it.
A README edit that changes a number fails the test of that number, naming it and its line; an
edit that rewords a sentence fails with "sentence not found" (update the entry).

What is computed (once per session, about 3 s):
- the paper's printed example (b4 = 20 on both arms, base to 5 deg): the planner's refusal at
  fmi2ExitInitializationMode names max|c|, the feasible b4 intervals, the paper's rule and the
  reachable final base attitudes;
- the accepted plan (automatic b4 and split) in each planning model: the planner's summary log at
  fmi2ExitInitializationMode and its calculated parameters;
- the demo's co-simulations (PolynomialPlanner -> SpaceRobot in servo drive, 1 ms, Jacobi, as
  spacerobot_fmu.cosim and spacerobot_fmu.paper.scenario do it): the Table 2 case and the heavy-base
  case (Fig. 9) with each planning model, 10 s each, and the Fig. 2 validation case (SpaceRobot
  alone, voltage drive).
Only the FMPy slave wrapper (spacerobot_fmu.Slave) and ctypes are used, not the package's master
or scenario: the scenario's constants are repeated here from spacerobot_fmu.paper.scenario (the
README's "What make demo shows" describes them).

Figures left out: wall times and benchmarks (machine-dependent), the paper's own claims (60 deg,
10 deg), and "the difference falls below 1e-10 rad" (asserted by test_scenario.py with its own run).
Noise-level figures (momentum drift, the exact plan's miss) are compared as upper bounds:
the computed value must not exceed ten times the printed one.
"""

import ctypes
import math
import re
from dataclasses import dataclass

import numpy as np
import pytest

import conftest
from conftest import DIST, ROOT

README = ROOT / "README.md"
DEG = math.pi / 180.0
ARMS, JOINTS = ("mission", "balance"), (1, 2)

# ---- the scenario (spacerobot_fmu.paper.scenario) ----------------------------------------------
T_MOTION, STEP_NS = 10.0, 1_000_000
PAPER_BASE_TARGET = 5.0 * DEG
PAPER_PRINTED_B4 = 20.0
MARGIN_FRACTION = 0.1  # the demo's target: the reachable value nearest 5 deg, 10 % of the range inside
THETA_START = {"mission": (0.0, 30.0), "balance": (180.0, 150.0)}
THETA_FINAL = {"mission": (30.0, 60.0), "balance": (140.0, 100.0)}
HEAVY_BASE = {"base.m": 10.0, "base.I.xx": 1.0, "base.I.yy": 1.0, "base.I.zz": 1.0}
VALIDATION_BASE = {"base.m": 400.0, "base.I.xx": 300.0, "base.I.yy": 300.0, "base.I.zz": 300.0}
VALIDATION_VOLTAGE, VALIDATION_TIME, VALIDATION_STEP_NS = 0.15, 15.0, 5_000_000
PAPER_MODEL, EXACT_MODEL = 1, 2  # docs/design.md section 4, `planning_model`


def planner_parameters(target: float, model: int = EXACT_MODEL) -> dict:
    p = {"T": T_MOTION, "t_start": 0.0, "base.theta_start": 0.0, "base.theta_final": target, "split_auto": True,
         "planning_model": model}
    for arm in ARMS:
        p[f"{arm}.b4_auto"] = True
        for i in JOINTS:
            p[f"{arm}.theta_start[{i}]"] = THETA_START[arm][i - 1] * DEG
            p[f"{arm}.theta_final[{i}]"] = THETA_FINAL[arm][i - 1] * DEG
    return p


def robot_parameters() -> dict:
    p = {"drive": 2, "base.theta": 0.0}
    for arm in ARMS:
        p[f"{arm}.q[1]"] = THETA_START[arm][0] * DEG
        p[f"{arm}.q[2]"] = (THETA_START[arm][1] - THETA_START[arm][0]) * DEG
    return p


# ---- the README's figures ---------------------------------------------------------------------


@dataclass(frozen=True)
class Number:
    keys: tuple  # computed values that must all print as the README's number
    fmt: str | None = None  # format of the README's number; None: as many decimals as printed
    label: str = ""


def N(*keys, fmt=None, label=""):
    return Number(tuple(keys), fmt, label)


NOISE = "noise"  # a rounding-level figure: computed <= 10 x printed

WRONG = "### Where the paper is wrong"
DEMO = "## What `make demo` shows"
SUMMARY = "summary block"  # the ``` block after "The summary it printed:"
DESIGN = "## Design"


def joint_row(arm, i):
    k = f"main.{arm}[{i}]"
    return (
        SUMMARY, rf"^{arm}\[{i}\] {{N}} {{N}} {{N}} {{N}} {{N}} {{N}} {{N}} {{N}} {{N}} {{N}}$",
        [N(f"{k}.{key}", fmt=fmt, label=key) for key, fmt in (
            ("q_target", ".4f"), ("q_final", ".4f"), ("error", ".2e"), ("max_track", ".2e"), ("th_target", ".3f"),
            ("th_final", ".3f"), ("torque", ".4g"), ("current", ".4g"), ("voltage", ".4g"), ("voltage_eq26", ".4g"))],
    )


def case_row(case, label_regex, model, miss_fmt):
    """A row of the summary's case table; a paper-model row is the line after its case's exact row."""
    prefix = f"{label_regex} " if model == "exact" else rf"{label_regex} exact[^\n]*\n "
    return (
        SUMMARY, rf"^{prefix}{model} \[{{N}}, {{N}}\] {{N}} {{N}} {{N}} {{N}} {{N}}$",
        [N(f"{case}.reachable_lo", fmt=".2f", label="lo"), N(f"{case}.reachable_hi", fmt=".2f", label="hi")]
        + [N(f"{case}.{key}", fmt=fmt, label=key)
           for key, fmt in (("final_plan", ".3f"), ("final_actual", ".3f"), ("miss", miss_fmt),
                            ("disturbance", ".3f"), ("plan_disturbance", ".3f"))],
    )


# (section, sentence, [one Number per {N}]). In a sentence a space matches any whitespace (the
# README wraps lines); angles are in degrees as the README prints them.
FIGURES = [
    (WRONG, r"b4 = {N} with the base to {N}° violates constraint \(23\) by a factor {N} \(mission\) and {N} \(balance\)",
     [N("input.printed_b4"), N("input.paper_target"),
      N("printed.mission.max_c", label="mission"), N("printed.balance.max_c", label="balance")]),
    (WRONG, r"feasible b4 for mission \[{N}, {N}\], for balance \[{N}, {N}\]",
     [N("printed.mission.b4_lo", "plan.mission.b4_any_share_lo", label="mission lo"),
      N("printed.mission.b4_hi", "plan.mission.b4_any_share_hi", label="mission hi"),
      N("printed.balance.b4_lo", "plan.balance.b4_any_share_lo", label="balance lo"),
      N("printed.balance.b4_hi", "plan.balance.b4_any_share_hi", label="balance hi")]),
    (WRONG, r"the paper's rule picks b4 = {N} and {N};",
     [N("printed.mission.paper_rule", "plan.mission.b4_used", label="mission"),
      N("printed.balance.paper_rule", "plan.balance.b4_used", label="balance")]),
    (WRONG, r"reachable final base attitudes \[{N}°, {N}°\]\. The {N}° target itself is reachable with those\.",
     [N("printed.reachable_lo", "plan.reachable_lo", "plan.log.reachable_lo", label="lo"),
      N("printed.reachable_hi", "plan.reachable_hi", "plan.log.reachable_hi", label="hi"),
      N("main.target", label="target")]),
    (WRONG, r"wrong elbow sign for the balance arm\W* \(its θ2 - θ1 is {N}°\)", [N("plan.balance.elbow_start")]),
    (WRONG, r"has radius equal to the sum of the arm's virtual link lengths, a1 \+ a2 - \(m1 l1 \+ m2 \(a1 \+ l2\)\)/m_T "
            r"= {N} m \({N} mm shorter than a1 \+ a2\)",
     [N("validation.mission.radius", "validation.balance.radius", label="radius"),
      N("validation.mission.shortening_mm", "validation.balance.shortening_mm", label="shortening")]),
    (WRONG, r"About the initial virtual ground the tip deviates up to {N} mm from that circle over a {N}° sweep, "
            r"against a bound of {N} mm",
     [N("validation.mission.fixed_mm", "validation.balance.fixed_mm", label="deviation"),
      N("validation.mission.sweep", "validation.balance.sweep", label="sweep"),
      N("validation.mission.bound_mm", "validation.balance.bound_mm", label="bound")]),
    (WRONG, r"the circle of radius a1 \+ a2 about the initial shoulder \({N} mm over the same sweep\)",
     [N("validation.mission.shoulder_mm", "validation.balance.shoulder_mm")]),
    (WRONG, r"the paper's model plans a {N}° disturbance \({N}° actual\) and the exact plan {N}°, {N}° with the "
            r"10 kg base\.",
     [N("main_paper.plan_disturbance", label="paper planned"), N("main_paper.disturbance", label="paper actual"),
      N("main.plan_disturbance", "main.disturbance", label="exact"), N("heavy.disturbance", label="heavy")]),
    (WRONG, r"With that base 5° is out of reach \(exact model \[{N}°, {N}°\], paper's \[{N}°, {N}°\]; the demo uses {N}°\)",
     [N("heavy.reachable_lo", label="exact lo"), N("heavy.reachable_hi", label="exact hi"),
      N("heavy_paper.reachable_lo", label="paper lo"), N("heavy_paper.reachable_hi", label="paper hi"),
      N("heavy.target", "heavy.final_plan", label="heavy target")]),
    (WRONG, r"the base then ends at {N}° for a {N}° plan \({N}°, {N} % of the motion\), {N}° for {N}° with the heavy base",
     [N("main_paper.final_actual", label="actual"), N("main_paper.final_plan", label="planned"),
      N("main_paper.miss", label="miss"), N("main_paper.miss_percent", label="percent"),
      N("heavy_paper.final_actual", label="heavy actual"), N("heavy_paper.final_plan", label="heavy planned")]),
    (WRONG, r"misjudges what is reachable: \[{N}°, {N}°\] where the real robot reaches \[{N}°, {N}°\]",
     [N("plan.reachable_lo", label="paper lo"), N("plan.reachable_hi", label="paper hi"),
      N("exact.reachable_lo", "main.reachable_lo", label="exact lo"),
      N("exact.reachable_hi", "main.reachable_hi", label="exact hi")]),
    (WRONG, r"The real base then ends {N}° from 5° \({N}° from {N}° with the heavy base\)",
     [N("main.abs_miss", fmt=NOISE, label="miss"), N("heavy.abs_miss", fmt=NOISE, label="heavy miss"),
      N("heavy.target", label="heavy target")]),
    (DEMO, r"the real base ends on its 5° target \(a miss of {N}°", [N("main.abs_miss", fmt=NOISE)]),
    (DEMO, r"under its plan the real base ends at {N}° where the plan says {N}°",
     [N("main_paper.final_actual", label="actual"), N("main_paper.final_plan", label="planned")]),
    (SUMMARY, r"^Reachable final base attitudes with automatic b4 and split, exact model: \[{N}, {N}\] deg$",
     [N("exact.reachable_lo", label="lo"), N("exact.reachable_hi", label="hi")]),
    (SUMMARY, r"^Reachable final base attitudes with automatic b4 and split, paper's model: \[{N}, {N}\] deg$",
     [N("plan.reachable_lo", label="lo"), N("plan.reachable_hi", label="hi")]),
    (SUMMARY, r"^Base target: {N} deg", [N("main.target")]),
    *((SUMMARY, rf"^  {arm}: b4 = {{N}} kg m\^2, share of base rotation = {{N}} deg$",
       [N(f"exact.{arm}.b4_used", label="b4"), N(f"exact.{arm}.share_used", label="share")]) for arm in ARMS),
    (SUMMARY, r"^  They differ by up to {N} V", [N("main.eq26_gap", fmt=".2g")]),
    *(joint_row(arm, i) for arm in ARMS for i in JOINTS),
    case_row("main", r"Table 2 base \(Fig\. 8\)", "exact", NOISE),
    case_row("main_paper", r"Table 2 base \(Fig\. 8\)", "paper", ".2e"),
    case_row("heavy", r"10 kg, 1 kg m\^2 \(Fig\. 9\)", "exact", NOISE),
    case_row("heavy_paper", r"10 kg, 1 kg m\^2 \(Fig\. 9\)", "paper", ".2e"),
    (SUMMARY, r"^Momentum drift \(max \|change\|, Table 2 case\): system\.p\.x {N}, system\.p\.y {N}, system\.L\.z {N}$",
     [N("main.drift.system.p.x", fmt=NOISE, label="p.x"), N("main.drift.system.p.y", fmt=NOISE, label="p.y"),
      N("main.drift.system.L.z", fmt=NOISE, label="L.z")]),
    *((SUMMARY, rf"^  {arm}: radius {{N}} \+ {{N}} = {{N}} m \(virtual links; a1 \+ a2 - {{N}} mm\), swept {{N}} deg\n"
                rf" max deviation {{N}} mm from it about the initial virtual ground \(drawn\),\n"
                rf" bound {{N}} mm from the base's rotation and the other arm's swing$",
       [N(f"validation.{arm}.link1", fmt=".5f", label="link 1"), N(f"validation.{arm}.link2", fmt=".5f", label="link 2"),
        N(f"validation.{arm}.radius", f"validation.{arm}.links_sum", fmt=".5f", label="radius"),
        N(f"validation.{arm}.shortening_mm", fmt=".2f", label="shortening"),
        N(f"validation.{arm}.sweep", label="sweep"),
        N(f"validation.{arm}.fixed_mm", fmt=".3f", label="deviation"),
        N(f"validation.{arm}.bound_mm", fmt=".3f", label="bound")]) for arm in ARMS),
    (DESIGN, r"continues bit-identically \(SpaceRobot {N} bytes, PolynomialPlanner {N} bytes\)",
     [N("state_size.robot", label="SpaceRobot"), N("state_size.planner", label="PolynomialPlanner")]),
]

NUMBER = r"([-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?)"


def readme_sections(text: str) -> dict:
    """Section name -> (text, line number of its first line)."""
    lines = text.splitlines(keepends=True)

    def section(heading):
        start = next((k for k, line in enumerate(lines) if line.startswith(heading)), None)
        if start is None:
            return None
        level = heading.split()[0]
        end = next((k for k in range(start + 1, len(lines))
                    if lines[k].startswith("#") and len(lines[k].split()[0]) <= len(level)), len(lines))
        return "".join(lines[start:end]), start + 1

    out = {name: section(name) for name in (WRONG, DEMO, DESIGN)}
    demo = out[DEMO]
    if demo is not None:
        m = re.search(r"The summary it printed:\s*\n```\n(.*?)\n```", demo[0], re.S)
        out[SUMMARY] = None if m is None else (m.group(1), demo[1] + demo[0][: m.start(1)].count("\n"))
    return out


def figure_params():
    text = README.read_text(encoding="utf-8")
    sections = readme_sections(text)
    params = []
    for where, sentence, numbers in FIGURES:
        pattern = NUMBER.join(part.replace(" ", r"\s+") for part in sentence.split("{N}"))
        found = sections.get(where)
        m = None if found is None else re.search(pattern, found[0], re.M)
        short = re.sub(r"\\(.)", r"\1", sentence.split("{N}")[0]).strip(" ^") or sentence
        if m is None:
            params.append(pytest.param(None, where, sentence, None, None, id=f"{short[:40]} (not found)"))
            continue
        assert m.re.groups == len(numbers), (sentence, m.re.groups, len(numbers))
        for g, number in enumerate(numbers, start=1):
            line = found[1] + found[0][: m.start(g)].count("\n")
            label = f"{short[:40]}{' ' + number.label if number.label else ''}"
            params.append(pytest.param(number, where, sentence, m.group(g), line, id=label))
    return params


def formatted(value: float, printed: str, fmt: str | None) -> str:
    if fmt is None:
        if "e" in printed:
            fmt = f".{len(printed.split('e')[0].split('.')[1]) if '.' in printed else 0}e"
        else:
            fmt = f".{len(printed.split('.')[1]) if '.' in printed else 0}f"
    return format(value + 0.0, fmt)  # + 0.0: -0.0 prints as 0


# ---- the FMUs through FMPy --------------------------------------------------------------------


class Model:
    """One instance (spacerobot_fmu.Slave, its messages in conftest.LOG) with name-based access."""

    def __init__(self, unzipdir, name, log=False):
        from spacerobot_fmu import Slave

        self.slave = Slave(unzipdir, name, logging_on=log, messages=conftest.LOG)
        self.md = self.slave.model_description
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output"]
        self.out_vrs = (ctypes.c_uint * len(self.outputs))(*[self.vars[n].valueReference for n in self.outputs])
        self.out_values = np.zeros(len(self.outputs))
        self.out_ptr = self.out_values.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    def set(self, values: dict):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.slave.setReal([v.valueReference], [float(value)])
            elif v.type == "Integer":
                self.slave.setInteger([v.valueReference], [int(value)])
            else:
                self.slave.setBoolean([v.valueReference], [bool(value)])

    def get(self, name) -> float:
        return self.slave.getReal([self.vars[name].valueReference])[0]

    def read_outputs(self) -> np.ndarray:
        self.slave.fmi2GetReal(self.slave.component, self.out_vrs, len(self.outputs), self.out_ptr)
        return self.out_values

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


def initialize_planner(unzipdir, parameters, name="planner"):
    """(model or None if refused, messages logged during fmi2ExitInitializationMode, error messages)."""
    from fmpy.fmi1 import FMICallException

    model = Model(unzipdir, name, log=True)
    model.slave.setupExperiment(startTime=0.0, stopTime=T_MOTION)
    model.set(parameters)
    model.slave.enterInitializationMode()
    conftest.LOG.clear()
    try:
        model.slave.exitInitializationMode()
    except FMICallException:
        errors = [m for s, _, m in conftest.LOG if s >= 3]
        model.slave.freeInstance()
        return None, [m for _, _, m in conftest.LOG], errors
    return model, [m for _, _, m in conftest.LOG], []


F = NUMBER  # the planner's messages (src/planner), as the demo reads them
REFUSAL_ARM = re.compile(
    rf"(mission|balance): b4 = {F}: constraint \(23\).*?max\|c\| = {F} along the path\); "
    rf"feasible b4 for \1: \[{F}, {F}\] \(paper's rule: {F}\)")
REFUSAL_REACHABLE = re.compile(rf"reachable: base\.theta_final in \[{F} rad[^,]*, {F} rad")
SUMMARY_ARM = re.compile(
    rf"(mission|balance): Δ0\.\.Δ3 = [^;]*; b4 = {F} \(\w+; paper rule {F}\), b4 feasible at this share "
    rf"\[{F}, {F}\], b4 feasible for some share \[{F}, {F}\]")
SUMMARY_REACHABLE = re.compile(rf"reachable base\.theta_final: \[{F} rad \([^)]*\), {F} rad")


def demo_target(ranges: dict) -> float:
    """5 deg if every planning model reaches it, else the value nearest it inside their common
    range by MARGIN_FRACTION of that range."""
    lo, hi = max(r[0] for r in ranges.values()), min(r[1] for r in ranges.values())
    if lo <= PAPER_BASE_TARGET <= hi:
        return PAPER_BASE_TARGET
    margin = MARGIN_FRACTION * (hi - lo)
    return min(max(PAPER_BASE_TARGET, lo + margin), hi - margin)


def cosimulate(unzipped, planner_params, robot_params, computed, case) -> dict:
    """The demo's planned case (cosim.py semantics): parameters in instantiated, inputs from the
    planner's outputs in initialization mode, then at each 1 ms point: read every output, set the
    robot's inputs from the planner's outputs of the same names, step both."""
    planner = Model(unzipped["PolynomialPlanner"], f"planner-{case}")
    robot = Model(unzipped["SpaceRobot"], f"robot-{case}")
    for m, p in ((planner, planner_params), (robot, robot_params)):
        m.slave.setupExperiment(startTime=0.0, stopTime=T_MOTION)
        m.set(p)
    coupled = [n for n in planner.outputs if robot.vars.get(n) is not None and robot.vars[n].causality == "input"]
    assert len(coupled) == 20, coupled
    src = np.array([planner.outputs.index(n) for n in coupled])
    dst = (ctypes.c_uint * len(coupled))(*[robot.vars[n].valueReference for n in coupled])
    buffer = (ctypes.c_double * len(coupled))()

    def exchange():
        p_out, r_out = planner.read_outputs(), robot.read_outputs()
        buffer[:] = p_out[src].tolist()
        robot.slave.fmi2SetReal(robot.slave.component, dst, len(coupled), buffer)
        return np.concatenate([p_out, r_out])

    for m in (planner, robot):
        m.slave.enterInitializationMode()
    exchange()
    for m in (planner, robot):
        m.slave.exitInitializationMode()
    n = round(T_MOTION * 1e9 / STEP_NS)
    rows = np.empty((n + 1, 1 + len(planner.outputs) + len(robot.outputs)))
    t = 0.0
    for k in range(n):
        rows[k, 0], rows[k, 1:] = t, exchange()
        t_next = (k + 1) * STEP_NS / 1e9
        for m in (planner, robot):
            m.slave.fmi2DoStep(m.slave.component, t, t_next - t, 1)
        t = t_next
    rows[n, 0] = t
    rows[n, 1:] = np.concatenate([planner.read_outputs(), robot.read_outputs()])
    names = ["time"] + [f"planner.{x}" for x in planner.outputs] + [f"robot.{x}" for x in robot.outputs]
    r = {name: rows[:, j] for j, name in enumerate(names)}
    parameters = {name: robot.get(name) for name, v in robot.vars.items() if v.causality == "parameter" and v.type == "Real"}

    plan, act = r["planner.base.theta_plan"], r["robot.base.theta"]
    target = planner_params["base.theta_final"]
    computed |= {
        f"{case}.final_plan": plan[-1] / DEG, f"{case}.final_actual": act[-1] / DEG,
        f"{case}.miss": (act[-1] - target) / DEG, f"{case}.abs_miss": abs(act[-1] - target) / DEG,
        f"{case}.miss_percent": 100 * abs(act[-1] - target) / abs(target),
        f"{case}.disturbance": (act.max() - act.min()) / DEG, f"{case}.plan_disturbance": (plan.max() - plan.min()) / DEG,
    }
    for name in ("system.p.x", "system.p.y", "system.L.z"):
        computed[f"{case}.drift.{name}"] = float(np.abs(r[f"robot.{name}"] - r[f"robot.{name}"][0]).max())
    for arm in ARMS:
        for i in JOINTS:
            q, q_ref = r[f"robot.{arm}.q[{i}]"], r[f"planner.{arm}.q_ref[{i}]"]
            key = f"{case}.{arm}[{i}]"
            L, R, K, Nr = (parameters[f"{arm}.motor.{p}[{i}]"] for p in ("L", "R", "K", "N"))
            current = r[f"robot.{arm}.current[{i}]"]
            eq26 = L * backward_rate(current, r["time"]) + R * current + K * Nr * r[f"robot.{arm}.dq[{i}]"]
            gap = float(np.abs(eq26 - r[f"robot.{arm}.voltage[{i}]"])[1:-1].max())
            computed[f"{case}.eq26_gap"] = max(computed.get(f"{case}.eq26_gap", 0.0), gap)
            computed |= {
                f"{key}.q_target": q_ref[-1] / DEG, f"{key}.q_final": q[-1] / DEG, f"{key}.error": (q[-1] - q_ref[-1]) / DEG,
                f"{key}.max_track": np.abs(q - q_ref).max() / DEG,
                f"{key}.th_target": planner.get(f"{arm}.theta_final[{i}]") / DEG,
                f"{key}.th_final": r[f"robot.{arm}.theta[{i}]"][-1] / DEG,
                f"{key}.torque": np.abs(r[f"robot.{arm}.torque[{i}]"]).max(),
                f"{key}.current": np.abs(current).max(),
                f"{key}.voltage": np.abs(r[f"robot.{arm}.voltage[{i}]"]).max(),
                f"{key}.voltage_eq26": np.abs(eq26).max(),
            }
    sizes = {}
    for m, name in ((planner, "planner"), (robot, "robot")):
        state = m.slave.getFMUstate()
        sizes[name] = len(m.slave.serializeFMUstate(state))
        m.slave.freeFMUstate(state)
        m.close()
    return sizes


def backward_rate(x, t):
    """dx/dt at each sample from it and the two before (the recorded voltage is the one at the
    end of the step just taken); the first two samples by numpy's second-order edge formula."""
    rate = np.gradient(x, t, edge_order=2)
    h = t[1] - t[0]  # the demo's uniform grid
    rate[2:] = (3 * x[2:] - 4 * x[1:-1] + x[:-2]) / (2 * h)
    return rate


def validate_fig2(unzipped, computed):
    """The Fig. 2 case of the demo: elbows locked straight, equal voltage steps on both shoulders,
    heavy base; the tip against the circle of radius D = a1 + a2 - M l/m_T (the sum of the
    virtual link lengths) about the initial virtual ground, and the bound on its deviation from
    the base's rotation and the other arm's swing (src/dynamics/tests/fig2.rs derives both)."""
    robot = Model(unzipped["SpaceRobot"], "validation")
    robot.slave.setupExperiment(startTime=0.0)
    params = {"drive": 1, "base.theta": 0.0} | VALIDATION_BASE
    for arm, q1 in (("mission", 0.0), ("balance", math.pi)):
        params |= {f"{arm}.q[1]": q1, f"{arm}.q[2]": 0.0, f"{arm}.lock[2]": True}
    robot.set(params)
    robot.slave.enterInitializationMode()
    robot.set({f"{arm}.V[{i}]": VALIDATION_VOLTAGE if i == 1 else 0.0 for arm in ARMS for i in JOINTS})
    robot.slave.exitInitializationMode()
    n = round(VALIDATION_TIME * 1e9 / VALIDATION_STEP_NS)
    rows = np.empty((n + 1, len(robot.outputs)))
    rows[0] = robot.read_outputs()
    t = 0.0
    for k in range(n):
        t_next = (k + 1) * VALIDATION_STEP_NS / 1e9
        robot.slave.fmi2DoStep(robot.slave.component, t, t_next - t, 1)
        t = t_next
        rows[k + 1] = robot.read_outputs()
    r = {name: rows[:, j] for j, name in enumerate(robot.outputs)}
    value = robot.get
    m_total = value("base.m") + sum(value(f"{a}.m[{i}]") for a in ARMS for i in JOINTS)
    rigid = {}  # each arm, elbow locked straight, as one link: a1 + a2, mass, first moment, mount
    for arm in ARMS:
        m1, m2, a1, a2, l1, l2 = (value(f"{arm}.{p}[{i}]") for p in ("m", "a", "l") for i in JOINTS)
        rigid[arm] = (a1 + a2, m1 + m2, m1 * l1 + m2 * (a1 + l2),
                      np.array([value(f"{arm}.mount.x"), value(f"{arm}.mount.y")]),
                      (a1 - m1 * l1 / m_total, a2 - m2 * (a1 + l2) / m_total))
    th0 = r["base.theta"]
    cm = np.stack([r["system.cm.x"], r["system.cm.y"]], axis=1)
    for arm, other in zip(ARMS, reversed(ARMS)):
        length, mass, moment, mount, links = rigid[arm]
        _, mass_b, moment_b, mount_b, _ = rigid[other]
        # tip = g + D u(theta_arm), g = r_cm + R(theta0) w - k u(theta_other): the virtual
        # manipulator; the radius D, and the tip about the fixed initial virtual ground g(0)
        radius = length - moment / m_total
        w = mount * (1 - mass / m_total) - mount_b * mass_b / m_total
        k = moment_b / m_total
        th_a, th_b = r[f"{arm}.theta[1]"], r[f"{other}.theta[1]"]
        centre = (cm[0] + np.array([math.cos(th0[0]) * w[0] - math.sin(th0[0]) * w[1],
                                    math.sin(th0[0]) * w[0] + math.cos(th0[0]) * w[1]])
                  - k * np.array([math.cos(th_b[0]), math.sin(th_b[0])]))
        tip = np.stack([r[f"{arm}.tip.x"], r[f"{arm}.tip.y"]], axis=1)
        bound = (2 * np.linalg.norm(w) * np.abs(np.sin((th0 - th0[0]) / 2))
                 + 2 * k * np.abs(np.sin((th_b - th_b[0]) / 2)) + np.linalg.norm(cm - cm[0], axis=1))
        # the README's remark: by the point symmetry also the circle of radius a1 + a2 about the
        # initial shoulder, within the base-rotation term
        shoulder = np.array([r["base.x"][0] + math.cos(th0[0]) * mount[0] - math.sin(th0[0]) * mount[1],
                             r["base.y"][0] + math.sin(th0[0]) * mount[0] + math.cos(th0[0]) * mount[1]])
        computed |= {
            f"validation.{arm}.link1": links[0], f"validation.{arm}.link2": links[1],
            f"validation.{arm}.radius": radius, f"validation.{arm}.links_sum": links[0] + links[1],
            f"validation.{arm}.shortening_mm": 1e3 * (length - radius),
            f"validation.{arm}.fixed_mm": 1e3 * np.abs(np.linalg.norm(tip - centre, axis=1) - radius).max(),
            f"validation.{arm}.bound_mm": 1e3 * bound.max(),
            f"validation.{arm}.shoulder_mm": 1e3 * np.abs(np.linalg.norm(tip - shoulder, axis=1) - length).max(),
            f"validation.{arm}.sweep": abs(th_a[-1] - th_a[0]) / DEG,
        }
    robot.close()


@pytest.fixture(scope="session")
def readme_computed(tmp_path_factory):
    from fmpy import extract

    unzipped = {}
    for name in ("PolynomialPlanner", "SpaceRobot"):
        path = DIST / f"{name}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} is missing: run `make fmus` first")
        unzipped[name] = extract(str(path), unzipdir=str(tmp_path_factory.mktemp(f"readme-{name}")))
    planner_fmu = unzipped["PolynomialPlanner"]
    c = {"input.printed_b4": PAPER_PRINTED_B4, "input.paper_target": PAPER_BASE_TARGET / DEG}

    # the paper's printed example: refused, and the refusal says what would work
    printed = planner_parameters(PAPER_BASE_TARGET)
    for arm in ARMS:
        printed |= {f"{arm}.b4_auto": False, f"{arm}.b4": PAPER_PRINTED_B4}
    model, _, errors = initialize_planner(planner_fmu, printed, "printed")
    assert model is None, "the paper's printed plan was accepted"
    text = "\n".join(errors)
    arms = {m.group(1): m for m in REFUSAL_ARM.finditer(text)}
    assert set(arms) == set(ARMS), text
    for arm, m in arms.items():
        assert float(m.group(2)) == PAPER_PRINTED_B4
        c |= {f"printed.{arm}.max_c": float(m.group(3)), f"printed.{arm}.b4_lo": float(m.group(4)),
              f"printed.{arm}.b4_hi": float(m.group(5)), f"printed.{arm}.paper_rule": float(m.group(6))}
    m = REFUSAL_REACHABLE.search(text)
    assert m, text
    c |= {"printed.reachable_lo": float(m.group(1)) / DEG, "printed.reachable_hi": float(m.group(2)) / DEG}

    # the accepted plan in each model: summary log and calculated parameters; the demo's target
    # is 5 deg when both models reach it
    ranges = {}
    for key, model_no in (("plan", PAPER_MODEL), ("exact", EXACT_MODEL)):
        model, messages, _ = initialize_planner(planner_fmu, planner_parameters(PAPER_BASE_TARGET, model_no), key)
        assert model is not None, f"the paper's configuration with automatic b4 was refused in model {model_no}"
        text = "\n".join(messages)
        arms = {m.group(1): m for m in SUMMARY_ARM.finditer(text)}
        assert set(arms) == set(ARMS), text
        for arm, m in arms.items():
            c |= {f"{key}.{arm}.b4_any_share_lo": float(m.group(6)), f"{key}.{arm}.b4_any_share_hi": float(m.group(7)),
                  f"{key}.{arm}.b4_used": model.get(f"{arm}.b4_used"),
                  f"{key}.{arm}.share_used": model.get(f"{arm}.share_used") / DEG}
        m = SUMMARY_REACHABLE.search(text)
        assert m, text
        lo, hi = model.get("base.theta_final_min"), model.get("base.theta_final_max")
        ranges[model_no] = (lo, hi)
        c |= {f"{key}.log.reachable_lo": float(m.group(1)) / DEG, f"{key}.log.reachable_hi": float(m.group(2)) / DEG,
              f"{key}.reachable_lo": lo / DEG, f"{key}.reachable_hi": hi / DEG,
              f"{key}.balance.elbow_start":
                  (model.get("balance.theta_start[2]") - model.get("balance.theta_start[1]")) / DEG}
        model.close()
    target = demo_target(ranges)
    c["main.target"] = target / DEG

    # the heavy base: 5 deg is out of reach of both models; the demo reads the ranges from the refusals
    heavy_ranges = {}
    for model_no in (PAPER_MODEL, EXACT_MODEL):
        params = planner_parameters(PAPER_BASE_TARGET, model_no) | HEAVY_BASE
        model, _, errors = initialize_planner(planner_fmu, params, f"heavy-{model_no}")
        assert model is None, f"5 deg was reachable with the heavy base in model {model_no}"
        m = REFUSAL_REACHABLE.search("\n".join(errors))
        assert m, errors
        heavy_ranges[model_no] = (float(m.group(1)), float(m.group(2)))
    heavy_target = demo_target(heavy_ranges)
    c["heavy.target"] = heavy_target / DEG

    runs = (("main", target, {}, EXACT_MODEL, ranges), ("main_paper", target, {}, PAPER_MODEL, ranges),
            ("heavy", heavy_target, HEAVY_BASE, EXACT_MODEL, heavy_ranges),
            ("heavy_paper", heavy_target, HEAVY_BASE, PAPER_MODEL, heavy_ranges))
    for case, case_target, base, model_no, case_ranges in runs:
        lo, hi = case_ranges[model_no]
        c |= {f"{case}.reachable_lo": lo / DEG, f"{case}.reachable_hi": hi / DEG}
        sizes = cosimulate(unzipped, planner_parameters(case_target, model_no) | base, robot_parameters() | base, c, case)
        if case == "main":
            c |= {"state_size.robot": sizes["robot"], "state_size.planner": sizes["planner"]}
    validate_fig2(unzipped, c)
    return c


@pytest.mark.parametrize("number,where,sentence,printed,line", figure_params())
def test_readme_figure(readme_computed, number, where, sentence, printed, line):
    if number is None:
        pytest.fail(f"README.md, section {where!r}: sentence not found (README reworded? update FIGURES in "
                    f"{__file__}):\n  {sentence}")
    for key in number.keys:
        value = readme_computed[key]
        if number.fmt == NOISE:
            assert abs(value) <= 10 * abs(float(printed)), (
                f"README.md:{line} ({where}): {number.label or key} is printed as {printed}, "
                f"a rounding-level figure, but {key} is {value:.3g} (> 10 x)")
            continue
        got = formatted(value, printed, number.fmt)
        assert got == printed, (
            f"README.md:{line} ({where}): the README says {printed}, the FMUs give {key} = {value!r}, "
            f"which prints as {got} at the README's precision; sentence: {sentence}")
