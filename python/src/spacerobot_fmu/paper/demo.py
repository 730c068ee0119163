"""`make demo`: the paper's scenario end to end (the planner's refusal of the printed plan, the
paper case and the heavy base of Fig. 9, each planned with the exact model and with the paper's,
the validation case of Fig. 2), with plots, CSV, the summary table and the same system as an SSP
for libcosim; the paper robot in servo drive linearized at rest and mid-motion, its poles
against the servo's design (linearization.py); then the 3D example (servicer_scenario.py): ServicerPlanner plans the Servicer's
joint paths onto a 3D base attitude target and Servicer follows them in servo drive.

    python -m spacerobot_fmu.paper.demo [--out DIR] [--fmus DIR]

writes DIR/plots/*.png (the poles: servo_poles.png), DIR/plots/*.csv (the Servicer's: servicer_*.png, servicer_case.csv),
DIR/animations/paper_scenario.html and servicer.html (3D, offline), DIR/summary.txt and
DIR/PaperScenario.ssp (DIR defaults to dist/) and prints the summary table.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path

from .. import ssp
from ..animate import write_animation
from ..paths import default_fmu_dir, default_out_dir, require
from . import linearization, servicer_plots, servicer_scenario
from .analysis import circle_deviation, circle_geometry, motor_voltage_eq26, summary_text
from .plots import CSV_FILES, write_csv, write_plots
from .scenario import (
    ARMS,
    HEAVY_BASE,
    JOINTS,
    STEP,
    T_MOTION,
    Case,
    PlannerProbe,
    PlanningModel,
    fmu_paths,
    paper_printed_example,
    run_planned_case,
    run_validation_case,
)


@dataclass
class Scenario:
    """The cases: the paper robot and the heavy base planned with the exact model (`main`,
    `heavy`) and with the paper's (`main_paper`, `heavy_paper`), and the validation case."""

    main: Case
    heavy: Case
    main_paper: Case
    heavy_paper: Case
    validation: Case
    circles: dict
    summary: str
    files: list[Path]
    timings: dict
    refusal: PlannerProbe
    servicer: servicer_scenario.ServicerCase | None = None
    poles: linearization.ServoPoles | None = None


def main(out_dir: str | Path | None = None, fmu_dir: str | Path | None = None, progress: bool = True,
         echo: bool = True) -> Scenario:
    out_dir = Path(out_dir) if out_dir is not None else default_out_dir()
    fmu_dir = Path(fmu_dir) if fmu_dir is not None else default_fmu_dir()
    plots = out_dir / "plots"
    plots.mkdir(parents=True, exist_ok=True)
    require(fmu_paths(fmu_dir).values())
    require(servicer_scenario.fmu_paths(fmu_dir).values())
    t_all = time.perf_counter()
    refusal = paper_printed_example(fmu_paths(fmu_dir)["planner"])
    main_case = run_planned_case("paper case (Figs. 3-8)", fmu_dir, progress=progress)
    heavy = run_planned_case("heavy base (Fig. 9)", fmu_dir, robot_overrides=HEAVY_BASE, progress=progress)
    # the same targets planned with the paper's simplified model
    main_paper = run_planned_case("paper case, paper's model", fmu_dir, base_target=main_case.target,
                                  planning_model=PlanningModel.PAPER, progress=progress)
    heavy_paper = run_planned_case("heavy base, paper's model", fmu_dir, robot_overrides=HEAVY_BASE,
                                   base_target=heavy.target, planning_model=PlanningModel.PAPER, progress=progress)
    validation = run_validation_case(fmu_dir, progress=progress)
    robot_fmu = fmu_paths(fmu_dir)["robot"]
    for arm in ARMS:
        for i in JOINTS:
            main_case.derived[f"{arm}.V_eq26[{i}]"] = motor_voltage_eq26(main_case, robot_fmu, arm, i)
    circles = {}
    for arm in ARMS:
        geo = circle_geometry(robot_fmu, validation.parameters["robot"], arm)
        circles[arm] = (geo, circle_deviation(validation, geo, arm))
    files = [
        write_csv(case.results, plots / name)
        for case, name in zip((main_case, heavy, main_paper, heavy_paper, validation), CSV_FILES)
    ]
    files += write_plots(main_case, heavy, main_paper, heavy_paper, validation, circles, plots)
    files.append(ssp.write_ssp(out_dir / "PaperScenario.ssp", fmu_paths(fmu_dir), parameters=main_case.parameters,
                               step_size=STEP, stop_time=T_MOTION, name="PaperScenario"))
    poles = linearization.servo_poles(fmu_dir, main_case.parameters)
    files.append(linearization.plot_poles(poles, plots / linearization.PLOT_FILE))
    # the 3D example: ServicerPlanner -> Servicer
    servicer = servicer_scenario.run_servicer_case(fmu_dir, progress=progress)
    files.append(write_csv(servicer.results, plots / servicer_scenario.CSV_FILE))
    files += servicer_plots.write_servicer_plots(servicer, plots)
    animations = out_dir / "animations"
    files.append(write_animation(main_case.results, animations / "paper_scenario.html", robot=robot_fmu,
                                 title="The paper's robot (Rathee & Pathak 2015): the paper case"))
    files.append(write_animation(servicer.results, animations / "servicer.html",
                                 robot=servicer_scenario.fmu_paths(fmu_dir)["robot"],
                                 title="Servicer: ServicerPlanner's plan to a 3D base attitude"))
    timings = {
        "10 s co-simulation (paper case)": main_case.wall_time,
        "whole demo (build excluded)": time.perf_counter() - t_all,
    }
    text = summary_text(main_case, heavy, main_paper, heavy_paper, validation, circles, timings, refusal)
    text += "\n" + linearization.summary_text(poles)
    text += "\n" + servicer_scenario.servicer_summary_text(servicer)
    (out_dir / "summary.txt").write_text(text)
    files.append(out_dir / "summary.txt")
    if echo:
        print()
        print(text, end="")
        print(f"Wrote {len(files)} files to {out_dir} (plots and CSV in {plots})")
    return Scenario(main_case, heavy, main_paper, heavy_paper, validation, circles, text, files, timings, refusal,
                    servicer, poles)


def cli(argv=None) -> Scenario:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=str(default_out_dir()), help="output directory (plots/ and summary.txt)")
    parser.add_argument("--fmus", default=str(default_fmu_dir()), help="directory holding the FMUs")
    args = parser.parse_args(argv)
    return main(args.out, args.fmus)


if __name__ == "__main__":
    cli()
