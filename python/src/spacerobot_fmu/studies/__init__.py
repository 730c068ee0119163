"""Studies at scale on dask.distributed: thousands of co-simulations of a planned robot, the paper's
or any exported one (--robot MODEL: <MODEL>.fmu and the planner its robot.toml names; system.py).

    python -m spacerobot_fmu.studies uncertainty --samples 1000 --out dist/studies/uncertainty
    python -m spacerobot_fmu.studies reachability --masses 1:40:13 --inertias 0.1:4:13
    python -m spacerobot_fmu.studies uncertainty --robot Servicer --samples 200
    python -m spacerobot_fmu.studies reachability --robot Servicer --rolls-deg -20:20:5 --pitches-deg -20:20:5
    python -m spacerobot_fmu.studies uncertainty ... --scheduler tcp://HOST:8786   # an existing cluster
    python -m spacerobot_fmu.studies.bench                                          # throughput

uncertainty: Monte-Carlo over the robot's inertial parameters with the nominal plan (the
parameters found by name in the robot FMU; 3D inertia tensors kept physical: inertia.py);
reachability: for a planar robot the planner's reachable final base attitudes over base mass x
inertia (reachability.py), for a 3D robot a map of target base attitudes, roll x pitch at one
yaw (attitude_map.py). Both pass any parameter the planner FMU declares through
(--planner-param NAME=VALUE).

Engine (engine.py): a LocalCluster of worker processes, one per core, by default; --workers 0
runs serially in this process; --scheduler ADDRESS (or $SPACEROBOT_DASK_SCHEDULER) uses an
existing cluster, whose workers need this package installed (the FMU files are sent to them).
Tasks are chunks of samples (--chunk-size); each worker loads the FMUs once and reuses the
instances (worker.py; the task itself: runner.py, the kinds: kinds.py). Results go to Parquet per chunk as chunks complete; --resume skips
finished chunks; a sample the FMU refuses is a row with the FMU's message.
"""
