//! The calling sequence: every function in every state of both interfaces against the
//! standard's tables, the lifecycle, errors and recovery.

use super::*;

/// The FMI 2.0 Co-Simulation calling-sequence table (section 4.2.4), typed from the standard:
/// "x" or a condition number = allowed, "." = not allowed. Columns: instantiated,
/// initializationMode, stepComplete, stepInProgress, stepFailed, stepCanceled, terminated,
/// error, fatal. (fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate and fmi2FreeInstance
/// take no instance state to check.)
const CS_TABLE: &[(&str, &str)] = &[
    ("fmi2SetDebugLogging", "x x x x x x x x ."),
    ("fmi2SetupExperiment", "x . . . . . . . ."),
    ("fmi2EnterInitializationMode", "x . . . . . . . ."),
    ("fmi2ExitInitializationMode", ". x . . . . . . ."),
    ("fmi2Terminate", ". . x . x . . . ."),
    ("fmi2Reset", "x x x . x x x x ."),
    ("fmi2GetReal", ". 2 x . 8 7 x 7 ."),
    ("fmi2GetInteger", ". 2 x . 8 7 x 7 ."),
    ("fmi2GetBoolean", ". 2 x . 8 7 x 7 ."),
    ("fmi2GetString", ". 2 x . 8 7 x 7 ."),
    ("fmi2SetReal", "1 3 6 . . . . . ."),
    ("fmi2SetInteger", "1 3 6 . . . . . ."),
    ("fmi2SetBoolean", "1 3 6 . . . . . ."),
    ("fmi2SetString", "1 3 6 . . . . . ."),
    ("fmi2GetFMUstate", "x x x . 8 7 x 7 ."),
    ("fmi2SetFMUstate", "x x x . x x x x ."),
    ("fmi2FreeFMUstate", "x x x . x x x x ."),
    ("fmi2SerializedFMUstateSize", "x x x . x x x x ."),
    ("fmi2SerializeFMUstate", "x x x . x x x x ."),
    ("fmi2DeSerializeFMUstate", "x x x . x x x x ."),
    ("fmi2GetDirectionalDerivative", ". x x . 8 7 x 7 ."),
    ("fmi2SetRealInputDerivatives", "x x x . . . . . ."),
    ("fmi2GetRealOutputDerivatives", ". . x . 8 x x 7 ."),
    ("fmi2DoStep", ". . x . . . . . ."),
    ("fmi2CancelStep", ". . . x . . . . ."),
    ("fmi2GetStatus", ". . x x x . x . ."),
    ("fmi2GetRealStatus", ". . x x x . x . ."),
    ("fmi2GetIntegerStatus", ". . x x x . x . ."),
    ("fmi2GetBooleanStatus", ". . x x x . x . ."),
    ("fmi2GetStringStatus", ". . x x x . x . ."),
];
const CS_MODES: [Mode; 9] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::StepInProgress,
    Mode::StepFailed,
    Mode::StepCanceled,
    Mode::Terminated,
    Mode::Error,
    Mode::Fatal,
];

/// The FMI 2.0 Model Exchange calling-sequence table (section 3.2.3), typed from the
/// standard. Columns: instantiated, Initialization Mode, Event Mode, Continuous-Time Mode,
/// terminated, error, fatal.
const ME_TABLE: &[(&str, &str)] = &[
    ("fmi2SetDebugLogging", "x x x x x x ."),
    ("fmi2SetupExperiment", "x . . . . . ."),
    ("fmi2EnterInitializationMode", "x . . . . . ."),
    ("fmi2ExitInitializationMode", ". x . . . . ."),
    ("fmi2Terminate", ". . x x . . ."),
    ("fmi2Reset", "x x x x x x ."),
    ("fmi2GetReal", ". 2 x x x 7 ."),
    ("fmi2GetInteger", ". 2 x x x 7 ."),
    ("fmi2GetBoolean", ". 2 x x x 7 ."),
    ("fmi2GetString", ". 2 x x x 7 ."),
    ("fmi2SetReal", "1 3 4 5 . . ."),
    ("fmi2SetInteger", "1 3 4 . . . ."),
    ("fmi2SetBoolean", "1 3 4 . . . ."),
    ("fmi2SetString", "1 3 4 . . . ."),
    ("fmi2GetFMUstate", "x x x x x 7 ."),
    ("fmi2SetFMUstate", "x x x x x x ."),
    ("fmi2FreeFMUstate", "x x x x x x ."),
    ("fmi2SerializedFMUstateSize", "x x x x x x ."),
    ("fmi2SerializeFMUstate", "x x x x x x ."),
    ("fmi2DeSerializeFMUstate", "x x x x x x ."),
    ("fmi2GetDirectionalDerivative", ". x x x x 7 ."),
    ("fmi2EnterEventMode", ". . x x . . ."),
    ("fmi2NewDiscreteStates", ". . x . . . ."),
    ("fmi2EnterContinuousTimeMode", ". . x . . . ."),
    ("fmi2CompletedIntegratorStep", ". . . x . . ."),
    ("fmi2SetTime", ". . 8 x . . ."),
    ("fmi2SetContinuousStates", ". . . x . . ."),
    ("fmi2GetEventIndicators", ". x x x x 7 ."),
    ("fmi2GetContinuousStates", ". x x x x 7 ."),
    ("fmi2GetDerivatives", ". x x x x 7 ."),
    ("fmi2GetNominalsOfContinuousStates", "x x x x x 7 ."),
];
const ME_MODES: [Mode; 7] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::EventMode,
    Mode::ContinuousTimeMode,
    Mode::Terminated,
    Mode::Error,
    Mode::Fatal,
];

/// Call every function of `table` (and every function of the other interface) in every mode
/// of `modes` on a fresh instance of `fmu_type`: a blank cell must be refused as an illegal
/// call sequence (and leave the instance in error, or fatal), any other cell must not be
/// refused for its calling sequence. Returns the number of refused pairs.
fn check_table(
    fmu_type: fmi2Type,
    table: &[(&str, &str)],
    other: &[(&str, &str)],
    modes: &[Mode],
) -> usize {
    let mut refused = 0;
    let own: Vec<&str> = table.iter().map(|(f, _)| *f).collect();
    let foreign = other
        .iter()
        .filter(|(f, _)| !own.contains(f))
        .map(|(f, _)| (*f, None));
    let rows = table.iter().map(|(f, row)| (*f, Some(*row))).chain(foreign);
    for (func, row) in rows {
        let cells: Vec<&str> = row
            .map(|r| r.split_whitespace().collect())
            .unwrap_or_default();
        for (k, &mode) in modes.iter().enumerate() {
            let fmu = Fmu::in_mode(fmu_type, mode);
            let own = fmu.inst().snapshot();
            let time = fmu.inst().time;
            let before = fmu.count();
            let status = unsafe { call_by_name(func, fmu.c, time, &own) };
            let logged: Vec<String> = fmu.messages.lock().unwrap()[before..]
                .iter()
                .map(|m| m.2.clone())
                .collect();
            let allowed = cells.get(k).is_some_and(|c| *c != ".");
            if allowed {
                assert!(
                    logged.iter().all(|m| !m.contains("illegal call sequence")),
                    "{func} in {mode}: {logged:?}"
                );
            } else {
                refused += 1;
                assert_eq!(status, Status::Error, "{func} in {mode}");
                let illegal = format!("{func}: illegal call sequence");
                assert!(
                    logged.iter().any(|m| m.starts_with(&illegal)),
                    "{func} in {mode}: {logged:?}"
                );
                let expected = if mode == Mode::Fatal {
                    Mode::Fatal
                } else {
                    Mode::Error
                };
                assert_eq!(fmu.state(), expected, "{func} in {mode}");
            }
        }
    }
    refused
}

#[test]
fn every_function_refuses_every_state_it_is_illegal_in() {
    let cs = check_table(fmi2CoSimulation, CS_TABLE, ME_TABLE, &CS_MODES);
    // Counted by hand from the standard's table: 30 functions x 9 states minus 134 allowed
    // pairs, plus the 10 Model Exchange functions in each of the 9 states.
    assert_eq!(cs, 136 + 90);
    let me = check_table(fmi2ModelExchange, ME_TABLE, CS_TABLE, &ME_MODES);
    // 31 functions x 7 states minus 120 allowed pairs, plus the 9 Co-Simulation functions in
    // each of the 7 states.
    assert_eq!(me, 97 + 63);
}

#[test]
fn every_function_with_a_null_component_returns_error_without_crashing() {
    for &(func, _) in CS_TABLE.iter().chain(ME_TABLE) {
        assert_eq!(
            unsafe { call_by_name(func, null_mut(), 0.0, &[]) },
            Status::Error,
            "{func}"
        );
    }
    unsafe { fmi2FreeInstance(null_mut()) };
    assert_eq!(ALL_MODES.len(), 11);
}

#[test]
fn lifecycle_through_every_reachable_state() {
    let fmu = Fmu::test();
    assert_eq!(fmu.state(), Mode::Instantiated);
    assert_eq!(fmu.setup(Some(1.0)), Status::OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), Mode::InitializationMode);
    assert_eq!(fmu.set_r(&[R_X_EXACT], &[0.5]), Status::OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), Mode::StepComplete);
    assert_eq!(fmu.get_r(R_Y), 0.5);
    assert_eq!(fmu.step(0.0, 0.25), Status::OK);
    // y' = u + p_tunable = 2
    assert_eq!(fmu.get_r(R_Y), 1.0);
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut t) },
        Status::OK
    );
    assert_eq!(t, 0.25);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), Mode::Terminated);
    assert_eq!(fmu.get_r(R_Y), 1.0);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status::OK);
    assert_eq!(fmu.state(), Mode::Instantiated);
    fmu.init();
    assert_eq!(fmu.get_r(R_Y), 0.0, "reset recreates the model");
}

#[test]
fn model_errors_go_to_the_error_state_and_reset_recovers() {
    let fmu = Fmu::test();
    assert_eq!(fmu.set_r(&[R_P_FIXED], &[7.0]), Status::OK);
    assert_eq!(fmu.setup(None), Status::OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, Status::OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, Status::Error);
    assert_eq!(
        fmu.last_message(),
        "fmi2ExitInitializationMode: p_fixed = 7 is refused by the model"
    );
    assert_eq!(fmu.last().0, Status::Error);
    assert_eq!(fmu.state(), Mode::Error);
    assert_eq!(fmu.step(0.0, 0.1), Status::Error);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, Status::OK);
    fmu.init();
    assert_eq!(fmu.set_r(&[R_U], &[-200.0]), Status::OK);
    assert_eq!(fmu.step(0.0, 0.1), Status::Error);
    assert!(fmu.last_message().contains("below -100"));
    assert_eq!(fmu.state(), Mode::Error);
}
