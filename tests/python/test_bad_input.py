"""Bad input is refused in FMI 2.0 Model Exchange and in FMI 3.0 (both interfaces) as FMI 2.0
Co-Simulation refuses it, with the same message (up to the function's name, the value
reference, which FMI 3.0 numbers across types, and the spelling of the state's name): NaN
inputs and parameters, impossible parameters, illegal call sequences, a wrong GUID /
instantiation token. Model Exchange adds its own refusals: non-finite states, a quaternion
whose norm is not 1 (never renormalized silently), a state vector of the wrong length, time
going back before the last completed step, locks that differ from the description."""

import ctypes
import re
from ctypes import POINTER, c_double

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import conftest
import fmi_versions as fv

COMBINATIONS = [(2, "CS"), (2, "ME"), (3, "CS"), (3, "ME")]
IDS = [f"FMI{v}-{i}" for v, i in COMBINATIONS]


def messages(instance):
    log = conftest.LOG if instance.version == 2 else fv.FMI3_LOG
    return [m for s, _, m in log if s >= 3]


def clear():
    conftest.LOG.clear()
    fv.FMI3_LOG.clear()


def normalized(message: str) -> str:
    """The message without the function's name, with value references and state names in one
    spelling."""
    message = re.sub(r"^fmi[23]\w+: ", "", message)
    message = re.sub(r"\(vr \d+\)", "(vr #)", message)
    message = re.sub(r"vr \d+:", "vr #:", message)
    for fmi2, fmi3 in (("instantiated", "Instantiated"), ("initializationMode", "Initialization Mode"),
                       ("continuousTimeMode", "Continuous-Time Mode"), ("eventMode", "Event Mode")):
        message = message.replace(f"state is {fmi3})", f"state is {fmi2})")
    return message


def refusal(version, interface, action) -> str:
    """The normalized error message of `action(instance)`, which must raise fmi*Error."""
    instance = fv.Instance("SpaceRobot", version, interface)
    try:
        clear()
        with pytest.raises(FMICallException) as e:
            action(instance)
        assert e.value.status == 3
        errors = messages(instance)
        assert errors, "refused without a message"
        return normalized(errors[-1])
    finally:
        instance.free()


def set_nan_input(instance):
    instance.initialize(fv.VOLTAGE_DRIVE)
    instance.set("mission.V[1]", float("nan"))


def set_nan_parameter(instance):
    instance.set("base.m", float("nan"))


def negative_voltage_limit(instance):
    instance.set("V_max", -5.0)


def negative_mass(instance):
    instance.initialize({"base.m": -5.0})


def impossible_inertia(instance):
    instance.initialize({"base.I.zz": 300.0})


def exit_before_enter(instance):
    instance.fmu.exitInitializationMode()


def terminate_in_initialization(instance):
    instance.enter_initialization()
    instance.fmu.terminate()


def set_output(instance):
    instance.initialize(fv.VOLTAGE_DRIVE)
    instance.set("system.energy", 1.0)


CASES = {
    "NaN input": (set_nan_input, "value nan for \"mission.V[1]\" (vr #) is not finite"),
    "NaN parameter": (set_nan_parameter, "value nan for \"base.m\" (vr #) is not finite"),
    "below min": (negative_voltage_limit, "value -5 for \"V_max\" (vr #) is below its min 0"),
    "negative mass": (negative_mass, "base.m"),
    "impossible inertia": (impossible_inertia, "triangle inequality"),
    "exit before enter": (exit_before_enter, "illegal call sequence (state is instantiated)"),
    "terminate in initialization": (terminate_in_initialization,
                                    "illegal call sequence (state is initializationMode)"),
    "set an output": (set_output, "variable \"system.energy\" (vr #) cannot be set"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_the_same_refusal_with_the_same_message_in_every_version_and_interface(case):
    action, words = CASES[case]
    found = {key: refusal(*key, action) for key in COMBINATIONS}
    reference = found[(2, "CS")]
    assert words.replace("nan", "NaN").lower() in reference.lower(), reference
    for key, message in found.items():
        if case == "set an output":
            # the state is named in each version's spelling; the rule is the same
            assert message.startswith(reference.split(" in state ")[0]), (key, message)
        else:
            assert message == reference, (key, message)


@pytest.mark.parametrize("version", [2, 3])
def test_a_wrong_guid_or_instantiation_token_is_refused(version):
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Model
    from fmpy.fmi3 import FMU3Model

    directory = fv.unzipped("SpaceRobot", version)
    md = read_model_description(directory)
    cls = FMU2Model if version == 2 else FMU3Model
    fmu = cls(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=directory,
              modelIdentifier=md.modelExchange.modelIdentifier, instanceName="wrong")
    clear()
    with pytest.raises(Exception, match="Failed to instantiate"):
        if version == 2:
            fmu.instantiate(callbacks=conftest.CAPTURING_CALLBACKS)
        else:
            fmu.instantiate(logMessage=fv._fmi3_log)
    log = conftest.LOG if version == 2 else fv.FMI3_LOG
    text = log[-1][2]
    what = "GUID" if version == 2 else "instantiationToken"
    assert f"{what} mismatch: got {{00000000-0000-0000-0000-000000000000}}" in text
    assert md.guid in text, "the message says what this binary serves"


def me_robot(version, parameters=None):
    robot = fv.Instance("SpaceRobot", version, "ME")
    robot.initialize({**fv.VOLTAGE_DRIVE, **(parameters or {})})
    return robot


def states(robot):
    x = np.zeros(robot.md.numberOfContinuousStates)
    robot.fmu.getContinuousStates(x.ctypes.data_as(POINTER(c_double)), len(x))
    return x


STATE_CASES = {
    "NaN state": (lambda x, names: x.__setitem__(names.index("mission.dq[1]"), float("nan")),
                  "(state \"mission.dq[1]\") is not finite"),
    "infinite state": (lambda x, names: x.__setitem__(names.index("base.x"), float("inf")),
                       "(state \"base.x\") is not finite"),
    "zero quaternion": (lambda x, names: x.__setitem__(slice(3, 7), 0.0), "has norm 0, more than 0.01 from 1"),
    "scaled quaternion": (lambda x, names: x.__setitem__(slice(3, 7), 1.1 * x[3:7]), "has norm 1.1"),
}


@pytest.mark.parametrize("case", sorted(STATE_CASES))
@pytest.mark.parametrize("version", [2, 3])
def test_set_continuous_states_refuses_non_finite_values_and_non_unit_quaternions(version, case):
    edit, words = STATE_CASES[case]
    robot = me_robot(version)
    # the state vector's order: the variables whose derivatives <ModelStructure> lists
    names = [d.variable.derivative.name for d in robot.md.derivatives]
    x = states(robot)
    before = x.copy()
    edit(x, names)
    clear()
    with pytest.raises(FMICallException):
        robot.fmu.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), len(x))
    assert words in messages(robot)[-1], messages(robot)
    assert "renormalized" in messages(robot)[-1] or "finite" in messages(robot)[-1]
    robot.free()
    # a quaternion off by less than the tolerance is the solver's business, and accepted
    robot = me_robot(version)
    x = states(robot)
    x[3:7] *= 1.0 + 1e-3
    robot.fmu.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), len(x))
    assert np.array_equal(states(robot), x)
    assert not np.array_equal(before, x)
    robot.free()


@pytest.mark.parametrize("version", [2, 3])
def test_wrong_lengths_time_going_back_and_changed_locks_are_refused(version):
    robot = me_robot(version)
    x = states(robot)
    clear()
    with pytest.raises(FMICallException):
        robot.fmu.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), len(x) - 1)
    assert f"= {len(x) - 1}, but this model has {len(x)} continuous states" in messages(robot)[-1]
    robot.free()

    robot = me_robot(version)
    robot.fmu.setTime(0.5)
    robot.fmu.completedIntegratorStep()
    if version == 3:
        robot.fmu.setTime(0.7)
        robot.fmu.completedIntegratorStep()  # FMI 3.0: not before the step before the last one
    clear()
    with pytest.raises(FMICallException):
        robot.fmu.setTime(0.25)
    assert "time 0.25 is before 0.5, the last completed integrator step or event" in messages(robot)[-1]
    robot.free()

    robot = fv.Instance("SpaceRobot", version, "ME")
    clear()
    with pytest.raises(FMICallException):
        robot.initialize({**fv.VOLTAGE_DRIVE, "balance.lock[2]": True})
    text = messages(robot)[-1]
    assert "balance.lock[2] = true, but the robot description has false" in text, text
    assert "use Co-Simulation" in text
    robot.free()
    # Co-Simulation locks the joint
    cs = fv.Instance("SpaceRobot", version, "CS")
    cs.initialize({**fv.VOLTAGE_DRIVE, "balance.lock[2]": True, "balance.V[2]": 1.0})
    for k in range(10):
        cs.step(k * 1e-3, 1e-3)
    assert cs.get("balance.q[2]") == -30.0 * fv.DEG
    cs.free()
