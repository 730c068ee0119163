"""Throughput of the uncertainty study's sample (the planner -> robot co-simulation to the end of
the motion at the studies' default step) and where its time goes, for each robot (default the
paper's SpaceRobot, 10 s, and the 3D Servicer, 20 s).

    python -m spacerobot_fmu.studies.bench [--robots SpaceRobot,Servicer] [--samples 32] [--out dist/studies/bench.json]

1. bare loop: the same co-simulation (CoSimulation.reset + run, the study's recorder) in one
   process, no engine: the cost of a sample itself;
2. the study engine on a LocalCluster of 1 and of 2 workers (cluster start-up measured apart):
   samples/s, the scaling ratio, the overhead per sample against the bare loop;
3. what a sample's time is: the FMUs' own work (the same calls with the recorded inputs, bare
   ctypes), the price of a ctypes call, the same loop through FMPy's wrapper methods, and the
   master's Python around the calls;
4. communication steps from 1 ms up: time per sample and how far the results move against 1 ms
   (the final base yaw, a 3D robot's final base attitude as the angle between the two, the
   final joints, the peak current and voltage).
"""

from __future__ import annotations

import argparse
import ctypes
import json
import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from ..paths import default_fmu_dir, default_out_dir
from . import engine, uncertainty, worker
from .study import Study


def _best(f, repeat: int = 3) -> float:
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def bare_loop(study, n: int, repeat: int = 1) -> tuple[float, object]:
    """Seconds per sample of the co-simulation alone (the study's system, reused; best of
    `repeat` rounds of n samples) and the system."""
    paths = worker.fmu_paths(study.config, study.fmu_bytes)
    config = study.config
    sim = uncertainty._system(config, paths)
    params = {"planner": config["planner"], "robot": config["robot"]}
    sim.reset(params)
    sim.run(config["stop_time"], config["step"])  # warm
    def rounds():
        for _ in range(n):
            sim.reset(params)
            sim.run(config["stop_time"], config["step"])

    return _best(rounds, repeat) / n, sim


def engine_rate(study, workers: int, n_samples: int, repeat: int = 1) -> dict:
    """Samples/s of run_study on a LocalCluster started beforehand (start-up reported apart);
    workers 0: the engine's serial path in this process (chunks, Parquet, no Dask)."""
    from dask.distributed import LocalCluster

    st = Study(study.kind, study.config, study.samples[:n_samples], study.schema, study.chunk_size,
                      study.fmu_bytes)
    if workers == 0:
        with tempfile.TemporaryDirectory() as tmp:
            engine.run_study(Study(study.kind, study.config, study.samples[-1:], study.schema, 1,
                                          study.fmu_bytes), Path(tmp) / "warm", workers=0, progress=False)
            info = engine.run_study(st, Path(tmp) / "run", workers=0, progress=False)
        return {"workers": 0, "samples": n_samples, "cluster_startup_s": 0.0, "wall_s": info.wall_time,
                "samples_per_s": n_samples / info.wall_time}
    t0 = time.perf_counter()
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=40)
    startup = time.perf_counter() - t0
    # warm-up: one single-sample chunk per worker, so that imports and the FMU load (once per
    # worker, by design) are not counted as per-sample cost
    warm = Study(study.kind, study.config, study.samples[-workers:], study.schema, 1, study.fmu_bytes)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            engine.run_study(warm, Path(tmp) / "warm", scheduler=cluster.scheduler_address, progress=False)
            startup += time.perf_counter() - t0
            # best of `repeat`: the machine is shared, the best run is the least disturbed one
            wall = min(engine.run_study(st, Path(tmp) / f"run{k}", scheduler=cluster.scheduler_address,
                                        progress=False).wall_time for k in range(repeat))
    finally:
        cluster.close()
    return {"workers": workers, "samples": n_samples, "cluster_startup_s": startup, "wall_s": wall,
            "samples_per_s": n_samples / wall}


def profile(sim, config) -> dict:
    """Split a sample's time: FMU work, ctypes calls, FMPy's wrapper, the master's Python."""
    steps = round(config["stop_time"] / config["step"])
    h = config["step"]
    planner, robot = sim.components["planner"], sim.components["robot"]
    links = [c for c in sim.connections]
    out_vrs = (ctypes.c_uint32 * len(links))(*[planner.variable(c.source[1]).valueReference for c in links])
    in_vrs = (ctypes.c_uint32 * len(links))(*[robot.variable(c.target[1]).valueReference for c in links])
    rec = [n for i, n in sim.record_refs if i == "robot"]
    rec_vrs = (ctypes.c_uint32 * len(rec))(*[robot.variable(n).valueReference for n in rec])
    buf = (ctypes.c_double * len(links))()
    rbuf = (ctypes.c_double * len(rec))()
    params = {"planner": config["planner"], "robot": config["robot"]}
    get_p, get_r = planner.raw("fmi2GetReal"), robot.raw("fmi2GetReal")
    set_r = robot.raw("fmi2SetReal")
    step_p, step_r = planner.raw("fmi2DoStep"), robot.raw("fmi2DoStep")
    cp, cr = planner.component, robot.component
    n_in, n_rec = len(links), len(rec)

    def raw_loop():  # the same FMI calls as the master makes, nothing else
        sim.reset(params)
        for k in range(steps):
            t = k * h
            get_p(cp, out_vrs, n_in, buf)
            get_r(cr, rec_vrs, n_rec, rbuf)
            set_r(cr, in_vrs, n_in, buf)
            step_p(cp, t, h, 1)
            step_r(cr, t, h, 1)

    def fmpy_loop():  # the same through FMPy's methods (lists, status checks, a frame per call)
        sim.reset(params)
        pv, iv, rv = list(out_vrs), list(in_vrs), list(rec_vrs)
        for k in range(steps):
            t = k * h
            values = planner.getReal(pv)
            robot.getReal(rv)
            robot.setReal(iv, values)
            planner.doStep(t, h)
            robot.doStep(t, h)

    def robot_steps_only():  # the robot's doStep alone, inputs held: a lower bound of FMU work
        sim.reset(params)
        for k in range(steps):
            step_r(cr, k * h, h, 1)

    def master():
        sim.reset(params)
        sim.run(config["stop_time"], h)

    def call_cost():  # a ctypes call that does (almost) nothing in the FMU
        one = (ctypes.c_uint32 * 1)(rec_vrs[0])
        v = (ctypes.c_double * 1)()
        for _ in range(steps):
            get_r(cr, one, 1, v)

    t_master, t_raw, t_fmpy = _best(master), _best(raw_loop), _best(fmpy_loop)
    t_call = _best(call_cost) / steps
    calls = 5 * steps
    return {
        "steps": steps,
        "master_s": t_master,
        "raw_calls_s": t_raw,
        "fmpy_methods_s": t_fmpy,
        "robot_dostep_inputs_held_s": _best(robot_steps_only),
        "ctypes_call_us": t_call * 1e6,
        "fmu_work_s": t_raw - calls * t_call,
        "master_python_s": t_master - t_raw,
    }


def _error_vector(m: dict) -> np.ndarray:
    return m["base.attitude_error"] * np.array([m[f"base.attitude_error_axis.{c}"] for c in "xyz"])


def step_sizes(sim, config, steps=(1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1)) -> list[dict]:
    params = {"planner": config["planner"], "robot": config["robot"]}
    joint_list = [tuple(j) for j in config["joints"]]
    rows, ref = [], None
    for h in steps:
        sim.reset(params)
        t0 = time.perf_counter()
        sim.run(config["stop_time"], h)
        dt = time.perf_counter() - t0
        m = uncertainty.metrics(sim.results(), joint_list, config["V_max"], config["attitude"])
        if ref is None:
            ref = m
        joints = [k for k in m if ".q_error" in k]
        rows.append({
            "step": h, "sample_s": dt,
            "d_base_theta_final": abs(m["base.theta_final"] - ref["base.theta_final"]),
            # the plan is the same at every step: the change of the error rotation is the robot's
            "d_base_attitude": float(np.linalg.norm(_error_vector(m) - _error_vector(ref))) if config["attitude"]
            else math.nan,
            "d_joints_final": max(abs(m[k] - ref[k]) for k in joints),
            "d_peak_current": m["peak_current"] - ref["peak_current"],
            "d_peak_voltage": m["peak_voltage"] - ref["peak_voltage"],
        })
    return rows


def bench_robot(fmu_dir: str, robot: str, samples: int, repeat: int, with_steps: bool) -> dict:
    """The bench of one robot, printed as it goes."""
    study = uncertainty.make_study(fmu_dir, robot=robot, samples=2 * samples, chunk_size=8)
    step_ms = study.config["step"] * 1e3
    print(f"== {robot}: {study.config['stop_time']:g} s sample at {step_ms:g} ms")
    bare, sim = bare_loop(study, 8, repeat)
    print(f"bare loop, one process: {bare * 1e3:.0f} ms per sample ({1 / bare:.2f} samples/s)")
    serial = engine_rate(study, 0, samples // 2)
    serial["overhead_per_sample_ms"] = (1 / serial["samples_per_s"] - bare) * 1e3
    print(f"engine, serial in this process: {serial['samples_per_s']:.2f} samples/s; overhead per sample "
          f"{serial['overhead_per_sample_ms']:+.0f} ms (Parquet per chunk, metrics)")
    runs = [engine_rate(study, 1, samples, repeat), engine_rate(study, 2, 2 * samples, repeat)]
    for r in runs:
        r["overhead_per_sample_ms"] = (r["workers"] / r["samples_per_s"] - bare) * 1e3
        r["samples_per_s_per_worker"] = r["samples_per_s"] / r["workers"]
        print(f"LocalCluster {r['workers']} worker(s): {r['samples_per_s']:.2f} samples/s over {r['samples']} samples, "
              f"{r['samples_per_s_per_worker']:.2f} per worker (cluster start-up and warm-up "
              f"{r['cluster_startup_s']:.1f} s apart); overhead per sample {r['overhead_per_sample_ms']:+.0f} ms of "
              "worker time")
    runs.insert(0, serial)
    ratio = runs[2]["samples_per_s"] / runs[1]["samples_per_s"]
    print(f"scaling 1 -> 2 workers: x{ratio:.2f}")
    prof = profile(sim, study.config)
    print(f"one sample ({prof['steps']} steps of {step_ms:g} ms): master {prof['master_s'] * 1e3:.0f} ms; the same FMI "
          f"calls bare {prof['raw_calls_s'] * 1e3:.0f} ms, through FMPy's methods {prof['fmpy_methods_s'] * 1e3:.0f} ms; "
          f"robot doStep alone {prof['robot_dostep_inputs_held_s'] * 1e3:.0f} ms; a ctypes call "
          f"{prof['ctypes_call_us']:.2f} us -> FMU work {prof['fmu_work_s'] * 1e3:.0f} ms, "
          f"master's Python {prof['master_python_s'] * 1e3:.0f} ms")
    steps = step_sizes(sim, study.config) if with_steps else []
    if steps:
        print(f"{'step':>8s}{'ms/sample':>11s}{'d yaw':>11s}{'d attitude':>11s}{'d joints':>11s}{'d peak I':>11s}"
              f"{'d peak V':>11s}")
    for r in steps:
        print(f"{r['step']:8.3f}{r['sample_s'] * 1e3:11.1f}{r['d_base_theta_final']:11.2e}{r['d_base_attitude']:11.2e}"
              f"{r['d_joints_final']:11.2e}{r['d_peak_current']:+11.2e}{r['d_peak_voltage']:+11.2e}")
    sim.close()
    return {"robot": robot, "step": study.config["step"], "bare_s_per_sample": bare, "engine": runs,
            "scaling_1_to_2": ratio, "profile": prof, "step_sizes": steps}


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--fmus", default=str(default_fmu_dir()))
    p.add_argument("--robots", default="SpaceRobot,Servicer", help="robot FMUs' model identifiers, comma-separated")
    p.add_argument("--samples", type=int, default=32, help="samples per worker for the engine runs")
    p.add_argument("--no-steps", action="store_true", help="skip the communication-step table")
    p.add_argument("--repeat", type=int, default=3, help="engine runs per worker count (the best is kept)")
    p.add_argument("--out", default=str(default_out_dir() / "studies" / "bench.json"))
    args = p.parse_args(argv)
    robots = [bench_robot(args.fmus, r, args.samples, args.repeat, not args.no_steps) for r in args.robots.split(",")]
    load = os.getloadavg()
    print(f"load average during the bench (1, 5 min): {load[0]:.2f}, {load[1]:.2f} on {os.cpu_count()} cores")
    report = {"load_average": load[:2], "robots": robots}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(report, indent=1) + "\n")
    print(f"wrote {out}")
    return report


if __name__ == "__main__":
    main()
