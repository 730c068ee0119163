"""The paper's scenario co-simulated with the fmpy master (spacerobot_fmu.paper.scenario), its
SSP run by libcosim (spacerobot_fmu.ssp), and the demo's output files (spacerobot_fmu.paper.demo). One demo run is shared by
the session (scenario fixture)."""

import math
import os
from pathlib import Path

import numpy as np
import pytest

from spacerobot_fmu import cosim, ssp
from spacerobot_fmu.paper import analysis, demo, plots
from spacerobot_fmu.paper import scenario as ps

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("COSIM_FMU_DIR", ROOT / "dist"))
DEG = math.pi / 180


@pytest.fixture(scope="session", autouse=True)
def fmus_built():
    missing = [str(p) for p in ps.fmu_paths(FMU_DIR).values() if not p.exists()]
    if missing:
        pytest.fail(f"{', '.join(missing)} missing: run `make fmus` first")


@pytest.fixture(scope="session")
def demo_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("demo")


@pytest.fixture(scope="session")
def scenario(demo_dir):
    return demo.main(out_dir=demo_dir, fmu_dir=FMU_DIR, progress=False, echo=False)


def matrix(results):
    return results.view(np.float64).reshape(len(results), -1)


def tracking_error(case) -> float:
    """The servo's largest joint tracking error over the motion (rad)."""
    return max(np.abs(case[f"robot.{arm}.q[{i}]"] - case[f"planner.{arm}.q_ref[{i}]"]).max()
               for arm in ps.ARMS for i in ps.JOINTS)


@pytest.mark.parametrize("name", ["main", "heavy", "main_paper", "heavy_paper"])
def test_robot_reaches_every_target_tracks_the_plan_and_conserves_momentum(scenario, name):
    case = getattr(scenario, name)
    theta0_plan = case["planner.base.theta_plan"][-1]
    for arm in ps.ARMS:
        th1, th2 = (v * DEG for v in ps.THETA_FINAL[arm])
        # the planner's final relative references are the paper's absolute targets
        wanted = {1: th1 - theta0_plan, 2: th2 - th1}
        for i in ps.JOINTS:
            q, q_ref = case[f"robot.{arm}.q[{i}]"], case[f"planner.{arm}.q_ref[{i}]"]
            assert q_ref[-1] == pytest.approx(wanted[i], abs=1e-12)
            # observed: at most 1.3e-11 rad at the end, 1.3e-10 rad during the motion
            assert abs(q[-1] - q_ref[-1]) < 5e-11, f"{arm}.q[{i}] misses its target"
            assert np.abs(q - q_ref).max() < 5e-10, f"{arm}.q[{i}] tracking error"
            # the motion really happened
            assert abs(q[-1] - q[0]) > 10 * DEG or i == 2
    for n in ("system.p.x", "system.p.y", "system.L.z"):
        assert np.abs(case[f"robot.{n}"]).max() < 1e-14, n


@pytest.mark.parametrize("name", ["main", "heavy"])
def test_the_exact_plan_puts_the_real_base_on_the_target_and_follows_it(scenario, name):
    """Planning model 2: the robot's base ends on the target (the issue asks 1e-3 deg; observed
    6e-11 deg) and base.theta_plan follows the robot's base.theta during the whole motion
    within the servo's tracking error (observed 1.6e-12 rad against a tracking error of
    1.3e-10 rad)."""
    case = getattr(scenario, name)
    assert case.planning_model == ps.PlanningModel.EXACT
    lo, hi = case.reachable
    assert lo < case.target < hi
    actual, plan = case["robot.base.theta"], case["planner.base.theta_plan"]
    assert abs(actual[-1] - case.target) < 1e-9 * DEG
    assert abs(plan[-1] - case.target) < 1e-12
    assert np.abs(actual - plan).max() <= tracking_error(case)
    assert np.abs(actual).max() > 1 * DEG  # the base does turn


@pytest.mark.parametrize("name", ["main_paper", "heavy_paper"])
def test_the_papers_model_misses_the_target_and_the_summary_reports_it(scenario, name):
    """Planning model 1 on the same target: the plan ends on it, the real base does not (the
    paper's model leaves out the mounts, the arms' coupling and the rotors)."""
    case = getattr(scenario, name)
    exact = getattr(scenario, name.removesuffix("_paper"))
    assert case.planning_model == ps.PlanningModel.PAPER and case.target == exact.target
    plan_end, actual_end = case["planner.base.theta_plan"][-1], case["robot.base.theta"][-1]
    assert plan_end == pytest.approx(case.target, abs=1e-12)
    miss = actual_end - case.target
    assert abs(miss) > 0.05 * DEG
    assert f"{miss / DEG:11.2e}" in scenario.summary
    # the plan's base attitude is not the robot's: the paper's model is a different robot
    assert np.abs(case["robot.base.theta"] - case["planner.base.theta_plan"]).max() > 100 * tracking_error(case)


def test_the_planning_model_becomes_exact_without_offsets_balance_arm_and_rotors():
    """Shoulders at the base CM, a negligible balance arm and massless rotors make the robot the
    paper's planning model (model 1). What is left of the difference between the robot's base
    and the plan (observed 2.5e-11 rad) is the 1e-9 kg balance arm's and the servo's tracking
    error (6e-11 rad), against 1.4e-2 rad with the real robot."""
    overrides = {"mission.mount.x": 0.0, "balance.mount.x": 0.0}
    for i in ps.JOINTS:
        overrides |= {f"balance.m[{i}]": 1e-9, f"balance.I[{i}]": 1e-9}
        for arm in ps.ARMS:
            overrides[f"{arm}.motor.J[{i}]"] = 0.0
    case = ps.run_planned_case("reduced", FMU_DIR, robot_overrides=overrides, progress=False,
                               planning_model=ps.PlanningModel.PAPER)
    # the negligible balance arm reached both FMUs
    assert case.parameters["planner"]["balance.m[1]"] == 1e-9
    assert case.parameters["robot"]["balance.m[1]"] == 1e-9
    diff = case["robot.base.theta"] - case["planner.base.theta_plan"]
    assert np.abs(case["robot.base.theta"]).max() > 1e-2  # the base does turn
    assert np.abs(diff).max() < 1e-10
    # the servo really follows the plan closely here
    for i in ps.JOINTS:
        assert np.abs(case[f"robot.mission.q[{i}]"] - case[f"planner.mission.q_ref[{i}]"]).max() < 3e-10


def test_heavy_base_reduces_the_total_base_disturbance(scenario):
    assert analysis.disturbance(scenario.heavy) < analysis.disturbance(scenario.main)
    assert scenario.heavy.parameters["planner"]["base.m"] == 10.0
    assert scenario.heavy.parameters["robot"]["base.I.zz"] == 1.0


def test_validation_tips_move_on_the_analytic_circles(scenario):
    """Fig. 2 (derivation: src/dynamics/tests/fig2.rs, analysis.circle_geometry), recomputed here
    from the FMU's parameters and the recorded run. Each elbow locked straight makes an arm one
    rigid link (length L = a1 + a2, mass M, first moment M l about the shoulder); then
    tip_A = g_A + D_A u(theta_A) with D_A = L_A - M_A l_A / mT and the virtual ground
    g_A = r_cm + R(theta0) w_A - k_B u(theta_B). The radius is D_A, not L_A; about the fixed
    centre g_A(0) the tip deviates from that circle by at most |g_A - g_A(0)|, bounded by the
    base's rotation and the other arm's swing."""
    case = scenario.validation
    variables = ps.variable_names(ps.fmu_paths(FMU_DIR)["robot"])

    def value(name):
        return case.parameters["robot"].get(name, ps.start_value(variables, name))

    m_total = value("base.m") + sum(value(f"{a}.m[{i}]") for a in ps.ARMS for i in ps.JOINTS)
    rigid = {}
    for arm in ps.ARMS:
        (m1, m2), (a1, a2), (l1, l2) = ([value(f"{arm}.{p}[{i}]") for i in ps.JOINTS] for p in "mal")
        rigid[arm] = dict(length=a1 + a2, mass=m1 + m2, moment=m1 * l1 + m2 * (a1 + l2),
                          mount=np.array([value(f"{arm}.mount.x"), value(f"{arm}.mount.y")]))

    def rotated(v, th):
        return np.stack([np.cos(th) * v[0] - np.sin(th) * v[1], np.sin(th) * v[0] + np.cos(th) * v[1]], axis=1)

    def unit(th):
        return np.stack([np.cos(th), np.sin(th)], axis=1)

    th0 = case["robot.base.theta"]
    cm = np.stack([case["robot.system.cm.x"], case["robot.system.cm.y"]], axis=1)
    for arm, other in zip(ps.ARMS, reversed(ps.ARMS)):
        geometry, fit = scenario.circles[arm]
        a, b = rigid[arm], rigid[other]
        radius = a["length"] - a["moment"] / m_total
        assert geometry["radius"] == pytest.approx(radius, abs=1e-15)
        assert a["length"] - geometry["radius"] == pytest.approx(a["moment"] / m_total, abs=1e-15)

        w = a["mount"] * (1 - a["mass"] / m_total) - b["mount"] * b["mass"] / m_total
        k = b["moment"] / m_total
        th_a, th_b = case[f"robot.{arm}.theta[1]"], case[f"robot.{other}.theta[1]"]
        tip = np.stack([case[f"robot.{arm}.tip.x"], case[f"robot.{arm}.tip.y"]], axis=1)
        ground = cm + rotated(w, th0) - k * unit(th_b)
        # kinematic consistency of the terms above (exact by forward kinematics for any motion:
        # a check of this test's algebra and of the FMU's parameters, not of the dynamics)
        assert np.abs(np.linalg.norm(tip - ground, axis=1) - radius).max() < 1e-12
        centre = ground[0]
        assert fit["centre"] == pytest.approx(centre, abs=1e-15)

        distance = np.linalg.norm(tip - centre, axis=1)
        deviation = np.abs(distance - radius)
        bound = (2 * np.linalg.norm(w) * np.abs(np.sin((th0 - th0[0]) / 2))
                 + 2 * k * np.abs(np.sin((th_b - th_b[0]) / 2)) + np.linalg.norm(cm - cm[0], axis=1))
        assert np.all(deviation <= bound + 1e-12), f"{arm}: off the circle beyond the bound"
        # not vacuous: the centre stays fixed while the virtual ground moves, so the deviation is
        # of the bound's size (the bound is what it is made of; observed 0.89 of it), far above rounding
        assert deviation.max() > 0.2 * bound.max(), f"{arm}: deviation {deviation.max()} m, bound {bound.max()} m"
        # the bound resolves the radius: a1 + a2 about the same centre leaves it
        assert np.any(np.abs(distance - a["length"]) > bound), f"{arm}: a1 + a2 fits as well as D"
        assert fit["deviation"] == pytest.approx(deviation.max(), rel=1e-12)
        assert fit["bound"] == pytest.approx(bound.max(), rel=1e-12)
        sweep = abs(th_a[-1] - th_a[0]) / DEG
        assert fit["sweep"] == pytest.approx(sweep, rel=1e-12)
        assert sweep > 90, f"{arm} swept only {sweep:.0f} deg"


def test_libcosim_runs_the_ssp_and_equals_the_fmpy_master(scenario, tmp_path):
    paths = ps.fmu_paths(FMU_DIR)
    path = ssp.write_ssp(
        tmp_path / "PaperScenario.ssp", paths, parameters=scenario.main.parameters,
        step_size=ps.STEP, stop_time=ps.T_MOTION, name="PaperScenario",
    )
    names = list(scenario.main.results.dtype.names[1:])
    theirs = ssp.run_ssp_subprocess(path, ps.T_MOTION, names, ps.STEP)
    ours = scenario.main.results[1:]
    assert theirs.dtype.names == ours.dtype.names
    assert len(theirs) == len(ours) == round(ps.T_MOTION / ps.STEP)
    assert np.abs(matrix(theirs) - matrix(ours)).max() < 1e-9


def _save_restore_replay(scenario):
    """(first run 3 -> 4 s, replay after restoring the 3 s snapshot, column names)."""
    paths = ps.fmu_paths(FMU_DIR)
    names = list(scenario.main.results.dtype.names[1:])
    with cosim.CoSimulation(paths, parameters=scenario.main.parameters, record=names, stop_time=ps.T_MOTION) as sim:
        sim.run(3.0, ps.STEP)
        state = sim.save_state()
        sim.run(4.0, ps.STEP)
        first = matrix(sim.results()).copy()
        sim.restore_state(state)
        sim.run(4.0, ps.STEP)
        second = matrix(sim.results()).copy()
    return first, second, ["time"] + names


@pytest.fixture(scope="session")
def replay(scenario):
    return _save_restore_replay(scenario)


def _columns(names, voltage: bool):
    return [k for k, n in enumerate(names) if (".voltage[" in n) == voltage]


def test_whole_system_save_restore_replays_bit_identically(scenario, replay):
    first, second, names = replay
    assert np.array_equal(first, second)
    # and the same as the uninterrupted run
    assert np.array_equal(second, matrix(scenario.main.results)[: len(second)])


def test_demo_writes_every_plot_csv_and_the_summary(scenario, demo_dir):
    for name in plots.PLOT_FILES:
        data = (demo_dir / "plots" / name).read_bytes()
        assert data.startswith(b"\x89PNG") and len(data) > 10_000, name
    for name in plots.CSV_FILES:
        with (demo_dir / "plots" / name).open() as f:
            header = f.readline().strip().split(",")
            assert header[0] == "time" and "robot.base.theta" in header
            assert len(f.readline().split(",")) == len(header)
    assert (demo_dir / "PaperScenario.ssp").stat().st_size > 1000
    summary = (demo_dir / "summary.txt").read_text()
    assert summary == scenario.summary
    for text in ("mission[1]", "balance[2]", "Fig. 8", "Fig. 9", "system.L.z", "radius"):
        assert text in summary


def test_libcosim_gets_the_robot_start_state_it_would_skip(scenario, tmp_path):
    """The robot's start state is outputs with initial="exact", which libcosim's SSP loader
    skips; ssp.run_ssp applies them. A start that differs from the defaults shows it."""
    params = {inst: dict(p) for inst, p in scenario.main.parameters.items()}
    params["robot"]["mission.q[2]"] = 35 * DEG
    params["planner"]["mission.theta_start[2]"] = 35 * DEG
    paths = ps.fmu_paths(FMU_DIR)
    path = ssp.write_ssp(tmp_path / "Start.ssp", paths, parameters=params, step_size=ps.STEP, stop_time=0.2)
    names = ["robot.mission.q[2]", "robot.base.theta", "planner.mission.q_ref[2]"]
    theirs = ssp.run_ssp_subprocess(path, 0.2, names, ps.STEP)
    with cosim.CoSimulation(paths, parameters=params, record=names, stop_time=0.2) as sim:
        sim.run(0.2, ps.STEP)
        ours = sim.results()[1:]
    assert theirs["robot.mission.q[2]"][0] == pytest.approx(35 * DEG, abs=1e-3)
    assert np.abs(matrix(theirs) - matrix(ours)).max() < 1e-9


def test_robot_voltage_output_is_the_voltage_of_eq_26(scenario):
    """The voltage output agrees with eq. (26) rebuilt from the recorded current and joint rate,
    V = L di/dt + R i + K N dq, to 1e-5 V at 1 ms steps (observed 6.1e-6 V, 1.3e-6 V with
    servo.ref_tol = 0, as a kept step follows references up to 4 ms old): the servo feeds the
    current's rate forward and extrapolates its references with their jerk and snap, so there is
    no voltage jump at the communication points. Left out if recorded: the two samples after the
    motion's end, whose difference stencil spans the instant where the quintic's jerk, and with
    it di/dt, jumps (the start is differenced forward, from samples after it)."""
    for case in (scenario.main, scenario.heavy):
        t = case["time"]
        t_end = case.parameters["planner"]["T"]
        spans_a_jump = (t > t_end) & (t < t_end + 2.5 * ps.STEP)
        for arm in ps.ARMS:
            for i in ps.JOINTS:
                rebuilt = analysis.motor_voltage_eq26(case, FMU_DIR / "SpaceRobot.fmu", arm, i)
                reported = case[f"robot.{arm}.voltage[{i}]"]
                gap = np.abs(rebuilt - reported)[~spans_a_jump]
                assert gap.max() < 1e-5, f"{case.name} {arm}[{i}]: {gap.max():.3g} V"
                assert np.abs(reported).max() > 0.1  # the motor really works
