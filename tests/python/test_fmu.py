"""spacerobot_fmu.fmu.Slave, the one FMPy wrapper: values by name and type, each instance's own
log messages, the FMU's message in the exception, reuse through fmi2Reset, and a logger that
survives FMPy's process-wide logger proxy being taken by someone else."""

import math
import subprocess
import sys
import textwrap

import pytest
from fmpy.fmi1 import FMICallException

from conftest import DIST
from spacerobot_fmu import FMUError, Slave

PLANNER = DIST / "PolynomialPlanner.fmu"
DEG = math.pi / 180


def test_values_by_name_with_their_types():
    with Slave(PLANNER) as p:
        p.setupExperiment(startTime=0.0)
        p.set("mission.b4_auto", False)  # Boolean
        p.set("T", 8)  # an int given to a Real
        p.enterInitializationMode()
        assert p.get("mission.b4_auto") is False and p.get("T") == 8.0
        with pytest.raises(KeyError, match="no variable 'nope'"):
            p.set("nope", 1.0)


def test_each_instance_keeps_its_own_messages_and_errors_name_them():
    with Slave(PLANNER, "good", logging_on=True) as good, Slave(PLANNER, "bad") as bad:
        good.initialize()
        bad.setupExperiment(startTime=0.0)
        bad.set("base.theta_final", 20 * DEG)
        bad.enterInitializationMode()
        with pytest.raises(FMUError) as info:
            bad.exitInitializationMode()
        assert isinstance(info.value, FMICallException) and info.value.status == 3
        assert info.value.instance == "bad" and "out of reach" in info.value.message
        assert "out of reach" in str(info.value)
        assert any("reachable" in m.text for m in good.messages)
        assert not good.error_messages()
        assert all(status >= 3 for status, _, _ in bad.messages)  # loggingOn false: errors only
        # the refused instance is reused after fmi2Reset
        bad.clear_messages()
        bad.reset()
        bad.initialize({"base.theta_final": 4 * DEG})
        assert bad.get("base.theta_final") == 4 * DEG and not bad.messages


def test_messages_survive_another_logger_taking_fmpys_proxy_and_dying():
    # in a child: if the proxy still called the collected logger, the process would crash
    code = textwrap.dedent(f"""
        import gc
        from fmpy import simulate_fmu
        from spacerobot_fmu import FMUError, Slave

        def refused(s):
            s.setupExperiment(startTime=0.0)
            s.set("base.theta_final", 0.5)
            s.enterInitializationMode()
            try:
                s.exitInitializationMode()
            except FMUError as e:
                return "out of reach" in e.message
            return False

        before = Slave({str(PLANNER)!r}, "before")
        seen = []
        simulate_fmu({str(DIST / "Oscillator.fmu")!r}, stop_time=0.1, debug_logging=True,
                     logger=lambda *args: seen.append(args))
        gc.collect()
        after = Slave({str(PLANNER)!r}, "after")
        print("CAUGHT", refused(before), refused(after), len(seen) > 0)
    """)
    child = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert child.returncode == 0, child.stderr
    assert "CAUGHT True True True" in child.stdout, child.stdout
