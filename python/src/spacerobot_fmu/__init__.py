"""spacerobot_fmu: the Python side of spacerobot-fmu.

The library: fmu.Slave (the one FMPy wrapper, FMI 2.0 and 3.0, Co-Simulation and Model
Exchange), fmu_file (an FMU file extracted and described once), fmu_log (each instance's log
messages), cosim.CoSimulation (the FMI 2.0 co-simulation master), ssp (SSP writer and libcosim
runner), paths (where FMUs and outputs are) and plotting (figures to files). Beside it, its
applications: paper (the paper's scenario and the 3D example, `make demo`) and studies
(uncertainty and reachability on Dask, `make study`), which import the library and never the
other way round.

`pip install spacerobot-fmu` gives the library on FMPy and numpy alone; the extras add
[plot] (matplotlib: plotting, paper), [studies] (Dask, pandas, pyarrow, scipy, matplotlib) and
[libcosim] (libcosimpy: running an SSP).
"""

from .cosim import CoSimulation
from .fmu import FMUError, Slave

__all__ = ["CoSimulation", "FMUError", "Slave"]
