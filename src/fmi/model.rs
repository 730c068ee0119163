//! What a model supplies to the FMI layer: a static description (its variable table and
//! experiment defaults) and the [`Model`] trait (its [`Behaviour`] in time and its variables). The layer does everything else, for FMI 2.0
//! and FMI 3.0, Co-Simulation and Model Exchange: the C ABI, the state machines, argument
//! checks, logging, FMU state framing and the modelDescription.xml. Nothing here knows what
//! the model computes, and nothing here is specific to one FMI version.

/// Base type of a variable: FMI 2.0 `Real`, `Integer`, `Boolean`, `String`; FMI 3.0
/// `Float64`, `Int32`, `Boolean`, `String`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    pub const COUNT: usize = 4;

    /// Its position in the order above, for tables per base type.
    pub fn index(self) -> usize {
        self as usize
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A start value (and, for the layer, any scalar value).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }
}

/// The FMI interface an instance was made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Interface {
    /// The importer's solver integrates the model's continuous states.
    ModelExchange,
    /// The model integrates itself from one communication point to the next.
    CoSimulation,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "Model Exchange",
            Interface::CoSimulation => "Co-Simulation",
        }
    }
}

/// One scalar variable of the model. Value references (`vr`) are the FMI 2.0 ones, unique per
/// base type; FMI 3.0 numbers all variables of a description together (each version's
/// [`Version::value_reference`](super::version::Version::value_reference)).
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` leaves the attribute out (the standard's default for the combination applies).
    pub initial: Option<Initial>,
    pub description: String,
    /// Unit name, e.g. `"rad"`; must be one the description writer knows.
    pub unit: Option<&'static str>,
    /// Display unit, e.g. `"deg"` for `"rad"`.
    pub display_unit: Option<&'static str>,
    /// Required for inputs, parameters and `initial="exact"|"approx"` variables.
    pub start: Option<Value>,
    /// Real and Integer bounds; the layer rejects values outside them.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For outputs and state derivatives: the knowns (inputs, continuous states) this one
    /// depends on (ModelStructure). `None`: depends on every known (attribute left out);
    /// `Some(vec![])`: depends on nothing.
    pub dependencies: Option<Vec<String>>,
    /// An output that is a function of time itself, not only through the continuous states
    /// and inputs (a planner's sample of its plan): FMI 3.0 lists `time` among its
    /// dependencies. A model's outputs that depend on time only through its states do not.
    pub explicit_time: bool,
    /// Model Exchange: this variable is the time derivative of the continuous state named here
    /// (FMI `derivative`). The order of these variables in the description is the order of the
    /// state vector `x`.
    pub derivative_of: Option<String>,
    /// Nominal value of a continuous state (`None`: 1).
    pub nominal: Option<f64>,
}

impl Variable {
    /// A variable with every optional attribute empty; fill in with struct-update syntax.
    pub fn new(
        name: impl Into<String>,
        vr: u32,
        ty: VarType,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        Variable {
            name: name.into(),
            vr,
            ty,
            causality,
            variability,
            initial: None,
            description: String::new(),
            unit: None,
            display_unit: None,
            start: None,
            min: None,
            max: None,
            dependencies: None,
            explicit_time: false,
            derivative_of: None,
            nominal: None,
        }
    }
}

impl Variable {
    /// An output that depends on no input at the same communication point.
    pub fn no_feedthrough(self) -> Self {
        Variable {
            dependencies: Some(Vec::new()),
            ..self
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// Everything the layer needs to know about a model, independent of any instance.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub model_name: String,
    pub model_identifier: String,
    pub description: String,
    pub version: String,
    pub default_experiment: DefaultExperiment,
    /// Model-specific log categories `(name, description)`; the layer adds its own
    /// (`logStatusError`, `logStatusWarning`, `logCalls`, ...).
    pub log_categories: Vec<(String, String)>,
    pub variables: Vec<Variable>,
    /// What identifies the model beyond the description (e.g. the normalized robot it was
    /// built from); part of the GUID, not of the XML.
    pub identity: String,
    /// The model computes partial derivatives ([`Behaviour::directional_derivative`]): FMI 2.0
    /// `providesDirectionalDerivative`, FMI 3.0 `providesDirectionalDerivatives` and
    /// `providesAdjointDerivatives`.
    pub provides_derivatives: bool,
}

impl ModelDescription {
    /// Model Exchange: `(index of the state, index of its derivative)` in `variables`, in the
    /// order of the state vector.
    pub fn continuous_states(&self) -> Vec<(usize, usize)> {
        self.variables
            .iter()
            .enumerate()
            .filter_map(|(d, v)| {
                let state = v.derivative_of.as_deref()?;
                let s = self.variables.iter().position(|s| s.name == state)?;
                Some((s, d))
            })
            .collect()
    }
}

/// Severity of a message a model sends to the layer's logger.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    Info,
    Warning,
}

/// Where a model sends messages that are not errors (errors travel as `Err(String)`).
pub trait Log {
    fn log(&mut self, severity: Severity, category: &str, message: &str);
}

/// What a model does in time, the one list of these methods for both the layer's [`Model`]
/// and a declared model ([`super::variables::DeclaredModel`]): the experiment settings,
/// initialization, a communication step and the Model Exchange equations. The layer has
/// already checked the call sequence; a method returns `Err(message)` for anything it refuses
/// (the layer turns it into `fmi2Error` / `fmi3Error` with the message) and then leaves the
/// model's state unchanged.
///
/// Model Exchange: the layer checks the lengths of the state vectors against the description
/// (the variables with `derivative_of`) and that every state set is finite; the defaults serve
/// a model without continuous states.
pub trait Behaviour: Send {
    /// `fmi2SetupExperiment`: the importer's tolerance (if defined) and start time.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64);

    /// `fmi2ExitInitializationMode`: check every parameter and start value, build the
    /// simulation state, make the outputs consistent.
    fn exit_initialization(&mut self, log: &mut dyn Log) -> Result<(), String>;

    /// Advance from `t` to `t + h` with the inputs as they are now.
    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), String>;

    /// The interface of the instance (called on every fresh model: after `create`, after
    /// every reset and restore).
    fn set_interface(&mut self, _interface: Interface) {}

    /// Model Exchange: the importer's time (`fmi2SetTime` / `fmi3SetTime`).
    fn set_time(&mut self, _time: f64) {}

    /// Model Exchange: the continuous states, in the order of the description.
    fn get_continuous_states(&mut self, _x: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    /// Model Exchange: new continuous states (all finite, of the declared length).
    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), String> {
        Ok(())
    }

    /// Model Exchange: the time derivatives of the continuous states at the current time,
    /// states and inputs.
    fn get_derivatives(&mut self, _dx: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    /// Model Exchange: the importer accepted an integrator step at the current time and states.
    fn completed_integrator_step(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// Partial derivatives at the current time, states and inputs (a model whose description
    /// says `provides_derivatives`): `sensitivity = J seed`, `J[i][j]` the partial derivative
    /// of `unknowns[i]` with respect to `knowns[j]`, both given by the Real value references
    /// the model numbers its variables with. The layer has checked the lengths, that every
    /// unknown is an output or (Model Exchange) a state derivative, and that every known is an
    /// input or (Model Exchange) a continuous state.
    fn directional_derivative(
        &mut self,
        _unknowns: &[u32],
        _knowns: &[u32],
        _seed: &[f64],
        _sensitivity: &mut [f64],
    ) -> Result<(), String> {
        Err("this model provides no partial derivatives".into())
    }
}

/// A model behind the FMI layer: its [`Behaviour`] and its variables by value reference. The
/// layer has already checked that the value reference exists with this base type, that the
/// variable may be set now (causality, variability, state) and that a Real is finite and
/// within min/max.
pub trait Model: Behaviour {
    /// Getters take `&mut self` so that a model may compute its outputs lazily (e.g. only
    /// when an input changed since the last read).
    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        Err(format!("no Integer variable with value reference {vr}"))
    }
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), String> {
        Err(format!("no Integer variable with value reference {vr}"))
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        Err(format!("no Boolean variable with value reference {vr}"))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), String> {
        Err(format!("no Boolean variable with value reference {vr}"))
    }
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        Err(format!("no String variable with value reference {vr}"))
    }
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), String> {
        Err(format!("no String variable with value reference {vr}"))
    }

    /// The model's complete state as bytes (the layer adds framing, GUID and checksum).
    fn save_state(&mut self) -> Vec<u8>;

    /// Restore from bytes made by `save_state` of the same model; all or nothing.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String>;
}

/// A model type a library can instantiate: its description and fresh instances (a new
/// instance and `fmi2Reset` start from `create()`).
pub trait ModelFactory: Send + Sync {
    fn description(&self) -> &ModelDescription;
    fn create(&self) -> Box<dyn Model>;
}

/// One kind of model a library serves. `load` makes its model type from the FMU's unpacked
/// `resources/` folder (`None` when the importer gave no usable location); a model without
/// resources ignores it. `Err` says why this entry serves nothing for these resources.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    pub name: &'static str,
    pub load: LoadFn,
}

/// How a [`ModelEntry`] makes its model type from the FMU's resources folder.
pub type LoadFn =
    fn(resources: Option<&std::path::Path>) -> Result<std::sync::Arc<dyn ModelFactory>, String>;
