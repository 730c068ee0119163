"""spacerobot_fmu: the Python side of spacerobot-fmu.

fmu.Slave (the one FMPy wrapper), cosim.CoSimulation (the co-simulation master), ssp (SSP writer
and libcosim runner), scenario / analysis / plots / demo (the paper's scenario, `make demo`),
studies (uncertainty and reachability on Dask, `make study`)."""

from .cosim import CoSimulation
from .fmu import FMUError, Slave

__all__ = ["CoSimulation", "FMUError", "Slave"]
