//! Variables declared once: each [`Declaration`] holds a variable's name, kind, unit,
//! description, bounds and how it is read and written on the model struct `M`. From the list
//! the layer derives the value references, the start values (read from a freshly made model),
//! the modelDescription variables, `fmi2Get*`/`fmi2Set*` and the FMU state (every settable
//! variable plus the model's own dynamic state). [`Declared`] turns a [`DeclaredModel`] and its
//! declarations into a [`Model`] for the layer.
//!
//! Model Exchange: a declaration marked [`Declaration::state`]`(k)` is the continuous state
//! `x[k]`; the layer adds its derivative `der(<name>)` (a continuous local computed by
//! [`DeclaredModel::get_derivatives`]) after the model's own declarations, in the order of `x`.
//!
//! Nothing here is specific to one FMI version: causality, variability and initial are the
//! concepts both FMI 2.0 and 3.0 share.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::model::*;

type FieldFn<M, T> = Box<dyn Fn(&mut M) -> &mut T + Send + Sync>;
type ComputeFn<M, T> = Box<dyn Fn(&mut M) -> Result<T, String> + Send + Sync>;

/// How a variable's value lives on the model.
enum Access<M, T> {
    /// A field: read and written directly (parameters, inputs, start values).
    Field(FieldFn<M, T>),
    /// Computed from the model's state (outputs, calculated parameters).
    Computed(ComputeFn<M, T>),
    /// A start value until initialization ends, then computed (outputs with
    /// `initial="exact"`, such as the robot's start pose).
    Start(FieldFn<M, T>, ComputeFn<M, T>),
    /// Model Exchange: element `k` of the state derivatives (read through
    /// [`DeclaredModel::get_derivatives`]).
    Derivative(usize),
}

enum Typed<M> {
    Real(Access<M, f64>),
    Integer(Access<M, i32>),
    Boolean(Access<M, bool>),
    String(Access<M, String>),
}

/// A value type of a variable.
pub trait Scalar: Sized + 'static {
    #[doc(hidden)]
    fn typed<M>(access: AccessOf<M, Self>) -> TypedOf<M>;
}

/// Opaque wrappers so that [`Scalar`] can name the private access types.
pub struct AccessOf<M, T>(Access<M, T>);
pub struct TypedOf<M>(Typed<M>);

macro_rules! scalar {
    ($t:ty, $variant:ident) => {
        impl Scalar for $t {
            fn typed<M>(access: AccessOf<M, Self>) -> TypedOf<M> {
                TypedOf(Typed::$variant(access.0))
            }
        }
    };
}
scalar!(f64, Real);
scalar!(i32, Integer);
scalar!(bool, Boolean);
scalar!(String, String);

/// One variable: what the modelDescription says about it and how it is read and written.
pub struct Declaration<M> {
    pub name: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub description: String,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For outputs: the inputs it depends on (`None`: every known; the description adds
    /// every continuous state to a list).
    pub dependencies: Option<Vec<String>>,
    /// An output that is a function of time itself (see [`Variable::explicit_time`]).
    pub explicit_time: bool,
    /// Model Exchange: this variable is the continuous state `x[k]`.
    pub state: Option<usize>,
    pub nominal: Option<f64>,
    typed: Typed<M>,
}

/// The unit of the time derivative of a quantity in `unit` (for `der(x)`), as the unit table
/// names it.
pub fn per_second(unit: &str) -> Option<&'static str> {
    Some(match unit {
        "1" => "1/s",
        "m" => "m/s",
        "m/s" => "m/s2",
        "rad" => "rad/s",
        "rad/s" => "rad/s2",
        "A" => "A/s",
        _ => return None,
    })
}

/// The display unit the layer's unit table pairs with a unit.
fn display_unit(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        "rad/s2" => Some("deg/s2"),
        "rad/s3" => Some("deg/s3"),
        "rad/s4" => Some("deg/s4"),
        _ => None,
    }
}

impl<M: 'static> Declaration<M> {
    fn new<T: Scalar>(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        access: Access<M, T>,
    ) -> Self {
        Declaration {
            name: name.into(),
            causality,
            variability,
            initial: None,
            description: String::new(),
            unit: None,
            min: None,
            max: None,
            dependencies: None,
            explicit_time: false,
            state: None,
            nominal: None,
            typed: T::typed(AccessOf(access)).0,
        }
    }

    /// A continuous local variable computed from the model (e.g. a Model Exchange state that
    /// is no output).
    pub fn local<T: Scalar>(
        name: impl Into<String>,
        compute: impl Fn(&mut M) -> Result<T, String> + Send + Sync + 'static,
    ) -> Self {
        Declaration {
            initial: Some(Initial::Calculated),
            ..Self::new(
                name,
                Causality::Local,
                Variability::Continuous,
                Access::Computed(Box::new(compute)),
            )
        }
    }

    /// Model Exchange: this variable is the continuous state `x[index]` (see the module
    /// documentation). Only Real outputs and locals can be states.
    pub fn state(self, index: usize) -> Self {
        Declaration {
            state: Some(index),
            ..self
        }
    }

    /// The nominal value of a continuous state (default 1).
    pub fn nominal(self, nominal: f64) -> Self {
        Declaration {
            nominal: Some(nominal),
            ..self
        }
    }

    /// A fixed parameter stored in a field.
    pub fn parameter<T: Scalar>(
        name: impl Into<String>,
        field: impl Fn(&mut M) -> &mut T + Send + Sync + 'static,
    ) -> Self {
        Self::new(
            name,
            Causality::Parameter,
            Variability::Fixed,
            Access::Field(Box::new(field)),
        )
    }

    /// A continuous input stored in a field.
    pub fn input<T: Scalar>(
        name: impl Into<String>,
        field: impl Fn(&mut M) -> &mut T + Send + Sync + 'static,
    ) -> Self {
        Self::new(
            name,
            Causality::Input,
            Variability::Continuous,
            Access::Field(Box::new(field)),
        )
    }

    /// A continuous output without direct feedthrough (it depends on no input at the same
    /// instant); see [`Declaration::feedthrough`].
    pub fn output<T: Scalar>(
        name: impl Into<String>,
        compute: impl Fn(&mut M) -> Result<T, String> + Send + Sync + 'static,
    ) -> Self {
        Declaration {
            dependencies: Some(Vec::new()),
            ..Self::new(
                name,
                Causality::Output,
                Variability::Continuous,
                Access::Computed(Box::new(compute)),
            )
        }
    }

    /// An output whose start value is set before initialization (`initial="exact"`), then
    /// computed.
    pub fn start_output<T: Scalar>(
        name: impl Into<String>,
        field: impl Fn(&mut M) -> &mut T + Send + Sync + 'static,
        compute: impl Fn(&mut M) -> Result<T, String> + Send + Sync + 'static,
    ) -> Self {
        Declaration {
            initial: Some(Initial::Exact),
            dependencies: Some(Vec::new()),
            ..Self::new(
                name,
                Causality::Output,
                Variability::Continuous,
                Access::Start(Box::new(field), Box::new(compute)),
            )
        }
    }

    /// A calculated parameter (readable from initialization mode on).
    pub fn calculated<T: Scalar>(
        name: impl Into<String>,
        compute: impl Fn(&mut M) -> Result<T, String> + Send + Sync + 'static,
    ) -> Self {
        Declaration {
            initial: Some(Initial::Calculated),
            ..Self::new(
                name,
                Causality::CalculatedParameter,
                Variability::Fixed,
                Access::Computed(Box::new(compute)),
            )
        }
    }

    pub fn unit(self, unit: &'static str) -> Self {
        Declaration {
            unit: Some(unit),
            ..self
        }
    }

    pub fn describe(self, description: impl Into<String>) -> Self {
        Declaration {
            description: description.into(),
            ..self
        }
    }

    pub fn min(self, min: f64) -> Self {
        Declaration {
            min: Some(min),
            ..self
        }
    }

    pub fn max(self, max: f64) -> Self {
        Declaration {
            max: Some(max),
            ..self
        }
    }

    pub fn initial(self, initial: Initial) -> Self {
        Declaration {
            initial: Some(initial),
            ..self
        }
    }

    pub fn variability(self, variability: Variability) -> Self {
        Declaration {
            variability,
            ..self
        }
    }

    /// An output that is a function of time itself, not only through the states (a sample of
    /// a plan at the current time).
    pub fn explicit_time(self) -> Self {
        Declaration {
            explicit_time: true,
            ..self
        }
    }

    /// An output that depends on the inputs at the same instant.
    pub fn feedthrough(self) -> Self {
        Declaration {
            dependencies: None,
            ..self
        }
    }

    pub fn ty(&self) -> VarType {
        match self.typed {
            Typed::Real(_) => VarType::Real,
            Typed::Integer(_) => VarType::Integer,
            Typed::Boolean(_) => VarType::Boolean,
            Typed::String(_) => VarType::String,
        }
    }
}

impl<M, T: Clone> Access<M, T> {
    fn field(&self) -> Option<&FieldFn<M, T>> {
        match self {
            Access::Field(f) | Access::Start(f, _) => Some(f),
            Access::Computed(_) | Access::Derivative(_) => None,
        }
    }

    /// The value; a derivative is read by [`Declared`] itself.
    fn get(&self, m: &mut M, initialized: bool) -> Result<T, String> {
        match self {
            Access::Field(f) => Ok(f(m).clone()),
            Access::Start(f, _) if !initialized => Ok(f(m).clone()),
            Access::Start(_, c) | Access::Computed(c) => c(m),
            Access::Derivative(_) => Err("a derivative is read through the model".into()),
        }
    }

    fn set(&self, m: &mut M, value: T) -> Result<(), String> {
        match self.field() {
            Some(f) => {
                *f(m) = value;
                Ok(())
            }
            None => Err("a computed variable cannot be set".into()),
        }
    }
}

/// A model whose variables are declared: its [`Behaviour`] and what its FMU state needs
/// beyond the stored variables (the layer has checked the call sequence and every value before
/// any of these is called).
pub trait DeclaredModel: Behaviour + Sized + 'static {
    /// A declared variable of this causality was set (drop what depended on it).
    fn changed(&mut self, causality: Causality);
    /// What the FMU state needs beyond the stored variables (time, integrator state, ...).
    fn save_dynamics(&self) -> Vec<u8>;
    /// Restores `save_dynamics`' bytes on a model whose stored variables are already set.
    fn restore_dynamics(&mut self, bytes: &[u8], initialized: bool) -> Result<(), String>;
}

/// The declarations of one model type, with value references assigned per base type in
/// declaration order.
pub struct Declarations<M> {
    list: Vec<Declaration<M>>,
    /// The number of continuous states.
    states: usize,
    /// Per base type (Real, Integer, Boolean, String): value reference → index in `list`.
    by_vr: [Vec<usize>; 4],
}

impl<M: DeclaredModel> Declarations<M> {
    /// The declarations, followed by the derivative `der(<name>)` of every declaration marked
    /// as a continuous state, in the order of the state vector.
    ///
    /// # Panics
    /// If the states are not numbered `0..n`, each once, or a state is not a continuous Real
    /// (a programming error in the model's declarations, caught by its tests).
    pub fn new(mut list: Vec<Declaration<M>>) -> Self {
        let mut states: Vec<(usize, String, Option<&'static str>, Option<f64>)> = list
            .iter()
            .filter_map(|d| {
                let k = d.state?;
                assert!(
                    matches!(d.typed, Typed::Real(_)) && d.variability == Variability::Continuous,
                    "state {} must be a continuous Real",
                    d.name
                );
                Some((k, d.name.clone(), d.unit, d.nominal))
            })
            .collect();
        states.sort_by_key(|s| s.0);
        for (i, (k, name, _, _)) in states.iter().enumerate() {
            assert_eq!(
                *k, i,
                "continuous states must be numbered 0..n, each once ({name})"
            );
        }
        for (k, name, unit, _) in states {
            let mut d = Declaration::new(
                format!("der({name})"),
                Causality::Local,
                Variability::Continuous,
                Access::<M, f64>::Derivative(k),
            )
            .initial(Initial::Calculated)
            .describe(format!("time derivative of {name}"));
            d.unit = unit
                .map(|u| per_second(u).unwrap_or_else(|| panic!("no unit for der({name}) of {u}")));
            list.push(d);
        }
        let mut by_vr: [Vec<usize>; 4] = Default::default();
        for (i, d) in list.iter().enumerate() {
            by_vr[d.ty().index()].push(i);
        }
        let states = list.iter().filter(|d| d.state.is_some()).count();
        Declarations {
            list,
            states,
            by_vr,
        }
    }

    fn vr_of(&self, index: usize) -> u32 {
        let ty = self.list[index].ty().index();
        self.by_vr[ty]
            .iter()
            .position(|&i| i == index)
            .expect("every declaration has a value reference") as u32
    }

    fn find(&self, ty: VarType, vr: u32) -> Result<&Declaration<M>, String> {
        self.by_vr[ty.index()]
            .get(vr as usize)
            .map(|&i| &self.list[i])
            .ok_or_else(|| format!("no {ty:?} variable with value reference {vr}"))
    }

    /// The description's variables, start values read from `fresh` (a model as made). An
    /// output's declared dependencies (inputs) gain every continuous state.
    pub fn variables(&self, fresh: &mut M) -> Vec<Variable> {
        let state_names: Vec<String> = self
            .list
            .iter()
            .filter(|d| d.state.is_some())
            .map(|d| d.name.clone())
            .collect();
        self.list
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let start = match &d.typed {
                    Typed::Real(a) => a.field().map(|f| Value::Real(*f(fresh))),
                    Typed::Integer(a) => a.field().map(|f| Value::Integer(*f(fresh))),
                    Typed::Boolean(a) => a.field().map(|f| Value::Boolean(*f(fresh))),
                    Typed::String(a) => a.field().map(|f| Value::String(f(fresh).clone())),
                };
                Variable {
                    initial: d.initial,
                    description: d.description.clone(),
                    unit: d.unit,
                    display_unit: d.unit.and_then(display_unit),
                    start,
                    min: d.min,
                    max: d.max,
                    dependencies: d.dependencies.clone().map(|mut deps| {
                        deps.extend(state_names.iter().cloned());
                        deps
                    }),
                    explicit_time: d.explicit_time,
                    derivative_of: match &d.typed {
                        Typed::Real(Access::Derivative(k)) => self
                            .list
                            .iter()
                            .find(|s| s.state == Some(*k))
                            .map(|s| s.name.clone()),
                        _ => None,
                    },
                    nominal: d.nominal,
                    ..Variable::new(
                        d.name.clone(),
                        self.vr_of(i),
                        d.ty(),
                        d.causality,
                        d.variability,
                    )
                }
            })
            .collect()
    }
}

/// A declared model type: its description and how to make a fresh model.
pub struct DeclaredFactory<M> {
    description: ModelDescription,
    declarations: Arc<Declarations<M>>,
    make: Arc<dyn Fn() -> M + Send + Sync>,
}

impl<M: DeclaredModel> DeclaredFactory<M> {
    /// `meta` is the description without variables; they come from `declarations`, with start
    /// values read from `make()`.
    pub fn new(
        mut meta: ModelDescription,
        declarations: Vec<Declaration<M>>,
        make: impl Fn() -> M + Send + Sync + 'static,
    ) -> Self {
        let declarations = Declarations::new(declarations);
        meta.variables = declarations.variables(&mut make());
        DeclaredFactory {
            description: meta,
            declarations: Arc::new(declarations),
            make: Arc::new(make),
        }
    }
}

impl<M> DeclaredFactory<M> {
    /// The description, to refine what the declarations cannot know (exact dependencies).
    pub fn description_mut(&mut self) -> &mut ModelDescription {
        &mut self.description
    }
}

impl<M: DeclaredModel> ModelFactory for DeclaredFactory<M> {
    fn description(&self) -> &ModelDescription {
        &self.description
    }

    fn create(&self) -> Box<dyn Model> {
        let nx = self.declarations.states;
        Box::new(Declared {
            model: (self.make)(),
            make: self.make.clone(),
            declarations: self.declarations.clone(),
            initialized: false,
            interface: None,
            dx: vec![0.0; nx],
        })
    }
}

/// A [`DeclaredModel`] behind the layer's [`Model`] interface.
pub struct Declared<M> {
    model: M,
    make: Arc<dyn Fn() -> M + Send + Sync>,
    declarations: Arc<Declarations<M>>,
    /// Initialization has ended: start values now read as outputs.
    initialized: bool,
    /// Given to every fresh model (a restore makes one).
    interface: Option<Interface>,
    /// Model Exchange: scratch for reading one derivative.
    dx: Vec<f64>,
}

/// The FMU state of a declared model: every stored variable in declaration order, the
/// initialized flag, and the model's own dynamic part.
#[derive(Serialize, Deserialize)]
struct Snapshot {
    reals: Vec<f64>,
    integers: Vec<i32>,
    booleans: Vec<bool>,
    strings: Vec<String>,
    initialized: bool,
    dynamics: Vec<u8>,
}

type Pick<M, T> = fn(&Typed<M>) -> Option<&Access<M, T>>;

fn real<M>(t: &Typed<M>) -> Option<&Access<M, f64>> {
    match t {
        Typed::Real(a) => Some(a),
        _ => None,
    }
}
fn integer<M>(t: &Typed<M>) -> Option<&Access<M, i32>> {
    match t {
        Typed::Integer(a) => Some(a),
        _ => None,
    }
}
fn boolean<M>(t: &Typed<M>) -> Option<&Access<M, bool>> {
    match t {
        Typed::Boolean(a) => Some(a),
        _ => None,
    }
}
fn string<M>(t: &Typed<M>) -> Option<&Access<M, String>> {
    match t {
        Typed::String(a) => Some(a),
        _ => None,
    }
}

impl<M: DeclaredModel> Declared<M> {
    fn get<T: Clone>(&mut self, ty: VarType, vr: u32, pick: Pick<M, T>) -> Result<T, String> {
        let d = self.declarations.find(ty, vr)?;
        let access = pick(&d.typed).expect("indexed by type");
        access.get(&mut self.model, self.initialized)
    }

    fn fresh(&self) -> M {
        let mut fresh = (self.make)();
        if let Some(interface) = self.interface {
            fresh.set_interface(interface);
        }
        fresh
    }

    fn set<T: Clone>(
        &mut self,
        ty: VarType,
        vr: u32,
        value: T,
        pick: Pick<M, T>,
    ) -> Result<(), String> {
        let d = self.declarations.find(ty, vr)?;
        pick(&d.typed)
            .expect("indexed by type")
            .set(&mut self.model, value)?;
        self.model.changed(d.causality);
        Ok(())
    }
}

/// Pops the next saved value of one type.
fn next<T>(values: &mut std::vec::IntoIter<T>, what: &str) -> Result<T, String> {
    values
        .next()
        .ok_or_else(|| format!("FMU state has too few {what} values for this model"))
}

impl<M: DeclaredModel> Model for Declared<M> {
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        if let Typed::Real(Access::Derivative(k)) =
            &self.declarations.find(VarType::Real, vr)?.typed
        {
            let k = *k;
            self.model.get_derivatives(&mut self.dx)?;
            return Ok(self.dx[k]);
        }
        self.get(VarType::Real, vr, real)
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        self.set(VarType::Real, vr, value, real)
    }
    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        self.get(VarType::Integer, vr, integer)
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.set(VarType::Integer, vr, value, integer)
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        self.get(VarType::Boolean, vr, boolean)
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        self.set(VarType::Boolean, vr, value, boolean)
    }
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        self.get(VarType::String, vr, string)
    }
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        self.set(VarType::String, vr, value.to_string(), string)
    }

    fn save_state(&mut self) -> Vec<u8> {
        let mut snapshot = Snapshot {
            reals: Vec::new(),
            integers: Vec::new(),
            booleans: Vec::new(),
            strings: Vec::new(),
            initialized: self.initialized,
            dynamics: self.model.save_dynamics(),
        };
        let model = &mut self.model;
        for d in &self.declarations.list {
            match &d.typed {
                Typed::Real(a) => snapshot.reals.extend(a.field().map(|f| *f(model))),
                Typed::Integer(a) => snapshot.integers.extend(a.field().map(|f| *f(model))),
                Typed::Boolean(a) => snapshot.booleans.extend(a.field().map(|f| *f(model))),
                Typed::String(a) => snapshot.strings.extend(a.field().map(|f| f(model).clone())),
            }
        }
        postcard::to_stdvec(&snapshot).expect("a snapshot always serializes")
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let (snapshot, rest): (Snapshot, _) = postcard::take_from_bytes(bytes)
            .map_err(|e| format!("FMU state does not decode: {e}"))?;
        if !rest.is_empty() {
            return Err(format!(
                "{} trailing bytes after the model's FMU state",
                rest.len()
            ));
        }
        let mut fresh = self.fresh();
        let mut reals = snapshot.reals.into_iter();
        let mut integers = snapshot.integers.into_iter();
        let mut booleans = snapshot.booleans.into_iter();
        let mut strings = snapshot.strings.into_iter();
        for d in &self.declarations.list {
            let stored = match &d.typed {
                Typed::Real(a) => a
                    .field()
                    .map(|f| next(&mut reals, "Real").map(|v| *f(&mut fresh) = v)),
                Typed::Integer(a) => a
                    .field()
                    .map(|f| next(&mut integers, "Integer").map(|v| *f(&mut fresh) = v)),
                Typed::Boolean(a) => a
                    .field()
                    .map(|f| next(&mut booleans, "Boolean").map(|v| *f(&mut fresh) = v)),
                Typed::String(a) => a
                    .field()
                    .map(|f| next(&mut strings, "String").map(|v| *f(&mut fresh) = v)),
            };
            if let Some(result) = stored {
                result?;
                fresh.changed(d.causality);
            }
        }
        if reals.next().is_some()
            || integers.next().is_some()
            || booleans.next().is_some()
            || strings.next().is_some()
        {
            return Err("FMU state has more values than this model declares".into());
        }
        fresh.restore_dynamics(&snapshot.dynamics, snapshot.initialized)?;
        self.model = fresh;
        self.initialized = snapshot.initialized;
        Ok(())
    }
}

/// The model's own behaviour; initialization also ends the start values' time, and the
/// interface is kept for the fresh model a restore makes.
impl<M: DeclaredModel> Behaviour for Declared<M> {
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.model.setup_experiment(tolerance, start_time);
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> Result<(), String> {
        self.model.exit_initialization(log)?;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        self.model.do_step(t, h, log)
    }

    fn set_interface(&mut self, interface: Interface) {
        self.interface = Some(interface);
        self.model.set_interface(interface);
    }

    fn set_time(&mut self, time: f64) {
        self.model.set_time(time);
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        self.model.get_continuous_states(x)
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.model.set_continuous_states(x)
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        self.model.get_derivatives(dx)
    }

    fn completed_integrator_step(&mut self) -> Result<(), String> {
        self.model.completed_integrator_step()
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), String> {
        self.model
            .directional_derivative(unknowns, knowns, seed, sensitivity)
    }
}
