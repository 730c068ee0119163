"""The paper's application of the library (Rathee & Pathak 2015, and the 3D example beside it):
`make demo`.

scenario (parameters, planner probe, the co-simulated cases), analysis (post-processing and the
summary table), plots (Figs. 2-9), servicer_scenario and servicer_plots (the 3D example's
ServicerPlanner -> Servicer case, which the demo runs after the paper's), scenario_ssp (the
scenario as an SSP for libcosim) and demo (`python -m spacerobot_fmu.paper.demo`). Imports the library (fmu, cosim, ssp,
paths, plotting); the library never imports this package. Needs the [plot] extra (matplotlib).
"""
