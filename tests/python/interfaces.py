"""The C functions each FMI interface declares (FMI 2.0.5 fmi2FunctionTypes.h, FMI 3.0.2
fmi3FunctionTypes.h), and the FMI 3.0 FMUs in dist/fmi3/.

One shared library serves every FMU of both FMI versions (README, Design), so every binary
exports exactly FMI2_FUNCTIONS | FMI3_FUNCTIONS: the functions of the interfaces the FMUs
declare (FMI 2.0: Model Exchange and Co-Simulation; FMI 3.0: all 75, Scheduled Execution
included, as fmi3Functions.h requires) and nothing else."""

from conftest import DIST, FMI2_CS_FUNCTIONS

#: The 10 functions of FMI 2.0 Model Exchange (fmi2FunctionTypes.h, "Types for Functions for
#: FMI2 for Model Exchange").
FMI2_ME_FUNCTIONS = frozenset(
    """
    fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode
    fmi2CompletedIntegratorStep fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives
    fmi2GetEventIndicators fmi2GetContinuousStates fmi2GetNominalsOfContinuousStates
    """.split()
)
assert len(FMI2_ME_FUNCTIONS) == 10

#: Common + Model Exchange + Co-Simulation: 25 + 10 + 9.
FMI2_FUNCTIONS = FMI2_CS_FUNCTIONS | FMI2_ME_FUNCTIONS
assert len(FMI2_FUNCTIONS) == 44

#: Every function of fmi3Functions.h (3.0.2), in header order.
FMI3_FUNCTIONS = frozenset(
    """
    fmi3GetVersion fmi3SetDebugLogging
    fmi3InstantiateModelExchange fmi3InstantiateCoSimulation fmi3InstantiateScheduledExecution
    fmi3FreeInstance
    fmi3EnterInitializationMode fmi3ExitInitializationMode fmi3EnterEventMode fmi3Terminate
    fmi3Reset
    fmi3GetFloat32 fmi3GetFloat64 fmi3GetInt8 fmi3GetUInt8 fmi3GetInt16 fmi3GetUInt16
    fmi3GetInt32 fmi3GetUInt32 fmi3GetInt64 fmi3GetUInt64 fmi3GetBoolean fmi3GetString
    fmi3GetBinary fmi3GetClock
    fmi3SetFloat32 fmi3SetFloat64 fmi3SetInt8 fmi3SetUInt8 fmi3SetInt16 fmi3SetUInt16
    fmi3SetInt32 fmi3SetUInt32 fmi3SetInt64 fmi3SetUInt64 fmi3SetBoolean fmi3SetString
    fmi3SetBinary fmi3SetClock
    fmi3GetNumberOfVariableDependencies fmi3GetVariableDependencies
    fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState fmi3SerializedFMUStateSize
    fmi3SerializeFMUState fmi3DeserializeFMUState
    fmi3GetDirectionalDerivative fmi3GetAdjointDerivative
    fmi3EnterConfigurationMode fmi3ExitConfigurationMode
    fmi3GetIntervalDecimal fmi3GetIntervalFraction fmi3GetShiftDecimal fmi3GetShiftFraction
    fmi3SetIntervalDecimal fmi3SetIntervalFraction fmi3SetShiftDecimal fmi3SetShiftFraction
    fmi3EvaluateDiscreteStates fmi3UpdateDiscreteStates
    fmi3EnterContinuousTimeMode fmi3CompletedIntegratorStep fmi3SetTime fmi3SetContinuousStates
    fmi3GetContinuousStateDerivatives fmi3GetEventIndicators fmi3GetContinuousStates
    fmi3GetNominalsOfContinuousStates fmi3GetNumberOfEventIndicators
    fmi3GetNumberOfContinuousStates
    fmi3EnterStepMode fmi3GetOutputDerivatives fmi3DoStep
    fmi3ActivateModelPartition
    """.split()
)
assert len(FMI3_FUNCTIONS) == 75

#: What every binary exports.
EXPORTED = FMI2_FUNCTIONS | FMI3_FUNCTIONS

DIST3 = DIST / "fmi3"


def all_fmi3_fmus():
    return sorted(DIST3.glob("*.fmu"))
