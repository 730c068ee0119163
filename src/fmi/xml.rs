//! What the FMI 2.0 and FMI 3.0 modelDescription.xml writers share: the checks of a
//! [`ModelDescription`] against the rules of the standards that an XSD cannot express (legal
//! causality/variability/initial combinations, required and forbidden start values, units,
//! ModelStructure dependencies, structured names), the attribute spellings, the number
//! format, the unit definitions and a thin quick-xml writer. The rules checked here are the
//! same in both versions for the variables the layer writes.

use std::collections::{HashMap, HashSet};

use quick_xml::Writer;
use quick_xml::events::{BytesEnd, BytesStart, Event};

use super::LAYER_LOG_CATEGORIES;
use super::model::{Causality, Initial, ModelDescription, Value, VarType, Variability, Variable};
use super::units::{UNITS, unit_definition};

/// The flags that say a model computes partial derivatives (FMI 2.0's, FMI 3.0's).
const DERIVATIVE_FLAGS: [&str; 3] = [
    "providesDirectionalDerivative",
    "providesDirectionalDerivatives",
    "providesAdjointDerivatives",
];

/// The attributes of `<ModelExchange>` or `<CoSimulation>`: the model identifier and a
/// version's capability flags, the derivative flags "true" for a model that provides them.
pub fn capability_attributes(
    desc: &ModelDescription,
    flags: &[(&'static str, &'static str)],
) -> Vec<(&'static str, String)> {
    let mut attrs = vec![("modelIdentifier", desc.model_identifier.clone())];
    attrs.extend(flags.iter().map(|&(flag, value)| {
        let value = if desc.provides_derivatives && DERIVATIVE_FLAGS.contains(&flag) {
            "true"
        } else {
            value
        };
        (flag, value.to_owned())
    }));
    attrs
}

/// The `initial` that applies to a variable (the given one, or the standard's default for its
/// causality and variability), or an error if the combination is not allowed (FMI 2.0,
/// section 2.2.7, the tables of causality/variability and initial). `Ok(None)`: the variable
/// has no `initial` (inputs and the independent variable).
pub fn effective_initial(
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
) -> Result<Option<Initial>, String> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    // (allowed initial values, default) per legal causality/variability combination.
    let (allowed, default): (&[I], Option<I>) = match (causality, variability) {
        (C::Parameter, V::Fixed | V::Tunable) => (&[I::Exact], Some(I::Exact)),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => {
            (&[I::Approx, I::Calculated], Some(I::Calculated))
        }
        (C::Input, V::Discrete | V::Continuous) => (&[], None),
        (C::Independent, V::Continuous) => (&[], None),
        (C::Output | C::Local, V::Constant) => (&[I::Exact], Some(I::Exact)),
        (C::Output | C::Local, V::Discrete | V::Continuous) => {
            (&[I::Exact, I::Approx, I::Calculated], Some(I::Calculated))
        }
        (C::Local, V::Fixed | V::Tunable) => (&[I::Approx, I::Calculated], Some(I::Calculated)),
        _ => {
            return Err(format!(
                "causality {causality:?} with variability {variability:?} is not allowed"
            ));
        }
    };
    match initial {
        None => Ok(default),
        Some(i) if allowed.contains(&i) => Ok(Some(i)),
        Some(i) => Err(format!(
            "initial {i:?} is not allowed for causality {causality:?} with variability {variability:?}"
        )),
    }
}

/// Every rule of the standard (and of this writer) that `desc` breaks, one message each.
pub fn check_description(desc: &ModelDescription) -> Vec<String> {
    let mut problems = Vec::new();
    let id = &desc.model_identifier;
    let is_c_identifier = id
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !is_c_identifier {
        problems.push(format!(
            "modelIdentifier {id:?} must be a C identifier (it names the binary and the functions' prefix)"
        ));
    }
    if desc.model_name.is_empty() {
        problems.push("modelName must not be empty".into());
    }

    let e = &desc.default_experiment;
    let all_finite = [e.start_time, e.stop_time, e.tolerance, e.step_size]
        .iter()
        .all(|x| x.is_finite());
    if !(all_finite && e.start_time < e.stop_time && e.tolerance > 0.0 && e.step_size > 0.0) {
        problems.push(format!(
            "DefaultExperiment needs finite startTime < stopTime and positive tolerance and stepSize, got {e:?}"
        ));
    }

    let mut categories = HashSet::new();
    let all_categories = LAYER_LOG_CATEGORIES
        .iter()
        .map(|(n, _)| *n)
        .chain(desc.log_categories.iter().map(|(n, _)| n.as_str()));
    for name in all_categories {
        if !categories.insert(name) {
            problems.push(format!("log category {name:?} is declared twice"));
        }
    }

    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in &desc.variables {
        if v.name.is_empty() {
            problems.push(format!(
                "variable with value reference {} has no name",
                v.vr
            ));
        }
        if !v.name.is_empty() && !is_structured_name(&v.name) {
            problems.push(format!(
                "variable name {:?} does not follow variableNamingConvention=\"structured\"",
                v.name
            ));
        }
        if !names.insert(v.name.as_str()) {
            problems.push(format!("variable name {:?} is not unique", v.name));
        }
        if !vrs.insert((v.ty, v.vr)) {
            problems.push(format!(
                "{:?} value reference {} of {:?} is used twice",
                v.ty, v.vr, v.name
            ));
        }
        check_variable(v, &mut problems);
    }
    if desc
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Independent)
        .count()
        > 1
    {
        problems.push("more than one independent variable".into());
    }
    check_dependencies(desc, &mut problems);
    check_states(desc, &mut problems);
    problems
}

/// Model Exchange: every derivative names a continuous Real output or local as its state,
/// each state has one derivative, and derivatives are continuous Real locals.
fn check_states(desc: &ModelDescription, problems: &mut Vec<String>) {
    let mut seen = HashSet::new();
    for v in &desc.variables {
        let Some(state) = &v.derivative_of else {
            continue;
        };
        if v.ty != VarType::Real || v.variability != Variability::Continuous {
            problems.push(format!("derivative {:?} must be a continuous Real", v.name));
        }
        match desc.variables.iter().find(|s| &s.name == state) {
            None => problems.push(format!(
                "derivative {:?} names the state {state:?}, which is not a variable",
                v.name
            )),
            Some(s) => {
                let kind_ok = s.ty == VarType::Real
                    && s.variability == Variability::Continuous
                    && matches!(s.causality, Causality::Output | Causality::Local);
                if !kind_ok {
                    problems.push(format!(
                        "state {state:?} must be a continuous Real output or local"
                    ));
                }
            }
        }
        if !seen.insert(state.as_str()) {
            problems.push(format!("state {state:?} has two derivatives"));
        }
        if let Some(n) = desc
            .variables
            .iter()
            .find(|s| &s.name == state)
            .and_then(|s| s.nominal)
            .filter(|n| !(n.is_finite() && *n > 0.0))
        {
            problems.push(format!("state {state:?} has nominal {n}, must be > 0"));
        }
    }
}

/// FMI 2.0 structured names (2.2.9): `der(` name [`,` order] `)` or
/// `part[i,j].part'quoted'...` where a part is a C-like identifier or a single-quoted name.
pub fn is_structured_name(name: &str) -> bool {
    if let Some(inner) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        // An optional derivative order after the last comma (not one inside [i,j]).
        let base = match inner.rsplit_once(',') {
            Some((b, o)) if !o.is_empty() && o.bytes().all(|c| c.is_ascii_digit()) => b,
            _ => inner,
        };
        return is_identifier(base);
    }
    is_identifier(name)
}

fn is_identifier(name: &str) -> bool {
    let bytes = name.as_bytes();
    let mut i = 0;
    loop {
        // One part: a quoted name or a nondigit followed by nondigits and digits.
        match bytes.get(i) {
            Some(b'\'') => {
                i += 1;
                let start = i;
                while let Some(&c) = bytes.get(i) {
                    match c {
                        b'\\' if bytes.get(i + 1).is_some() => i += 2,
                        b'\'' => break,
                        _ => i += 1,
                    }
                }
                if i == start || bytes.get(i) != Some(&b'\'') {
                    return false;
                }
                i += 1;
            }
            Some(c) if c.is_ascii_alphabetic() || *c == b'_' => {
                while bytes
                    .get(i)
                    .is_some_and(|c| c.is_ascii_alphanumeric() || *c == b'_')
                {
                    i += 1;
                }
            }
            _ => return false,
        }
        // Optional array indices: [n] or [n,m,...].
        if bytes.get(i) == Some(&b'[') {
            let close = match name[i..].find(']') {
                Some(offset) => i + offset,
                None => return false,
            };
            let indices = &name[i + 1..close];
            let valid = indices
                .split(',')
                .all(|n| !n.is_empty() && n.bytes().all(|c| c.is_ascii_digit()));
            if !valid {
                return false;
            }
            i = close + 1;
        }
        match bytes.get(i) {
            None => return true,
            Some(b'.') => i += 1,
            Some(_) => return false,
        }
    }
}

fn check_variable(v: &Variable, problems: &mut Vec<String>) {
    let mut problem = |msg: String| problems.push(format!("variable {:?}: {msg}", v.name));

    if v.ty != VarType::Real && v.variability == Variability::Continuous {
        problem(format!("a {:?} variable cannot be continuous", v.ty));
    }
    let initial = match effective_initial(v.causality, v.variability, v.initial) {
        Ok(i) => i,
        Err(msg) => {
            problem(msg);
            None
        }
    };
    let needs_start = v.causality == Causality::Input
        || matches!(initial, Some(Initial::Exact | Initial::Approx));
    match (&v.start, needs_start) {
        (None, true) => problem("needs a start value".into()),
        (Some(_), false) => problem(format!(
            "must not have a start value (causality {:?}, initial {initial:?})",
            v.causality
        )),
        _ => {}
    }
    if let Some(start) = &v.start {
        if start.var_type() != v.ty {
            problem(format!("start value {start:?} is not of type {:?}", v.ty));
        }
        if let Value::Real(x) = start
            && !x.is_finite()
        {
            problem(format!("start value {x} is not finite"));
        }
    }

    match v.unit {
        Some(_) if v.ty != VarType::Real => problem("only Real variables have units".into()),
        Some(name) => match unit_definition(name) {
            None => problem(format!(
                "unknown unit {name:?}: add it to fmi::units::UNITS with its SI exponents"
            )),
            Some(def) => {
                if let Some(du) = v.display_unit
                    && !def.display_units.iter().any(|d| d.name == du)
                {
                    problem(format!(
                        "display unit {du:?} is not defined for unit {name:?}"
                    ));
                }
            }
        },
        None => {
            if v.display_unit.is_some() {
                problem("a display unit needs a unit".into());
            }
        }
    }

    if v.min.is_some() || v.max.is_some() {
        if !matches!(v.ty, VarType::Real | VarType::Integer) {
            problem("only Real and Integer variables have min/max".into());
        }
        let lo = v.min.unwrap_or(f64::NEG_INFINITY);
        let hi = v.max.unwrap_or(f64::INFINITY);
        for bound in [v.min, v.max].into_iter().flatten() {
            let integral = bound.fract() == 0.0
                && (f64::from(i32::MIN)..=f64::from(i32::MAX)).contains(&bound);
            if !bound.is_finite() || (v.ty == VarType::Integer && !integral) {
                problem(format!("bound {bound} is not a finite {:?}", v.ty));
            }
        }
        if lo > hi {
            problem(format!("min {lo} > max {hi}"));
        }
        let start = match &v.start {
            Some(Value::Real(x)) => Some(*x),
            Some(Value::Integer(i)) => Some(f64::from(*i)),
            _ => None,
        };
        if let Some(x) = start
            && !(lo..=hi).contains(&x)
        {
            problem(format!("start value {x} is outside [{lo}, {hi}]"));
        }
    }
}

/// Dependencies are written for outputs and state derivatives; what they may depend on are the
/// knowns: inputs, the independent variable and the continuous states (FMI 2.0 and 3.0,
/// ModelStructure).
fn check_dependencies(desc: &ModelDescription, problems: &mut Vec<String>) {
    let by_name: HashMap<&str, (usize, &Variable)> = desc
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.name.as_str(), (i, v)))
        .collect();
    let states = state_indices(desc);
    for v in &desc.variables {
        if v.explicit_time && v.causality != Causality::Output {
            problems.push(format!(
                "variable {:?}: only an output is declared a function of time itself",
                v.name
            ));
        }
        let Some(deps) = &v.dependencies else {
            continue;
        };
        if v.causality != Causality::Output && v.derivative_of.is_none() {
            problems.push(format!(
                "variable {:?}: dependencies are only written for outputs and state derivatives (ModelStructure)",
                v.name
            ));
            continue;
        }
        for dep in deps {
            match by_name.get(dep.as_str()) {
                None => problems.push(format!(
                    "{:?} depends on {dep:?}, which is not a variable",
                    v.name
                )),
                Some((i, d))
                    if !matches!(d.causality, Causality::Input | Causality::Independent)
                        && !states.contains(i) =>
                {
                    problems.push(format!(
                        "{:?} depends on {dep:?}, which is not an input, the independent variable or a continuous state",
                        v.name
                    ));
                }
                Some(_) => {}
            }
        }
    }
}

/// A Real as xs:double: Rust's shortest representation that parses back to the same bits.
pub fn format_real(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "INF".into() } else { "-INF".into() }
    } else {
        format!("{x:?}")
    }
}

pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

pub type Attrs<'a> = Vec<(&'a str, String)>;

/// A thin layer over quick-xml's writer; writing to a `Vec` cannot fail.
pub struct XmlOut {
    pub writer: Writer<Vec<u8>>,
}

impl XmlOut {
    pub fn event(&mut self, event: Event<'_>) {
        self.writer
            .write_event(event)
            .expect("writing XML to memory cannot fail");
    }

    pub fn element(name: &str, attrs: &Attrs<'_>) -> BytesStart<'static> {
        let mut e = BytesStart::new(name.to_owned());
        for (key, value) in attrs {
            // The (&str, &str) conversion escapes the value (quotes, <, &, whitespace).
            e.push_attribute((*key, value.as_str()));
        }
        e
    }

    pub fn start(&mut self, name: &str, attrs: &Attrs<'_>) {
        self.event(Event::Start(Self::element(name, attrs)));
    }

    pub fn empty(&mut self, name: &str, attrs: &Attrs<'_>) {
        self.event(Event::Empty(Self::element(name, attrs)));
    }

    pub fn end(&mut self, name: &str) {
        self.event(Event::End(BytesEnd::new(name)));
    }
}

/// Only the units the variables use, in the order of [`UNITS`], each with all its display units.
pub fn write_units(out: &mut XmlOut, desc: &ModelDescription) {
    let used: HashSet<&str> = desc.variables.iter().filter_map(|v| v.unit).collect();
    if used.is_empty() {
        return;
    }
    out.start("UnitDefinitions", &vec![]);
    for def in UNITS.iter().filter(|u| used.contains(u.name)) {
        out.start("Unit", &vec![("name", def.name.to_owned())]);
        let b = def.base;
        let exponents = [
            ("kg", b.kg),
            ("m", b.m),
            ("s", b.s),
            ("A", b.a),
            ("K", b.k),
            ("mol", b.mol),
            ("cd", b.cd),
            ("rad", b.rad),
        ];
        let base: Attrs = exponents
            .iter()
            .filter(|(_, e)| *e != 0)
            .map(|(n, e)| (*n, e.to_string()))
            .collect();
        out.empty("BaseUnit", &base);
        for du in def.display_units {
            let mut attrs: Attrs = vec![
                ("name", du.name.to_owned()),
                ("factor", format_real(du.factor)),
            ];
            if du.offset != 0.0 {
                attrs.push(("offset", format_real(du.offset)));
            }
            out.empty("DisplayUnit", &attrs);
        }
        out.end("Unit");
    }
    out.end("UnitDefinitions");
}

/// `<LogCategories>`: the layer's, then the model's.
pub fn write_log_categories(out: &mut XmlOut, desc: &ModelDescription) {
    out.start("LogCategories", &vec![]);
    let categories = LAYER_LOG_CATEGORIES.iter().map(|(n, d)| (*n, *d)).chain(
        desc.log_categories
            .iter()
            .map(|(n, d)| (n.as_str(), d.as_str())),
    );
    for (name, description) in categories {
        out.empty(
            "Category",
            &vec![
                ("name", name.to_owned()),
                ("description", description.to_owned()),
            ],
        );
    }
    out.end("LogCategories");
}

pub fn write_default_experiment(out: &mut XmlOut, desc: &ModelDescription) {
    let e = &desc.default_experiment;
    out.empty(
        "DefaultExperiment",
        &vec![
            ("startTime", format_real(e.start_time)),
            ("stopTime", format_real(e.stop_time)),
            ("tolerance", format_real(e.tolerance)),
            ("stepSize", format_real(e.step_size)),
        ],
    );
}

/// The indices of the continuous states in `desc.variables`.
pub fn state_indices(desc: &ModelDescription) -> HashSet<usize> {
    desc.continuous_states()
        .into_iter()
        .map(|(s, _)| s)
        .collect()
}

/// Is variable `i` an initial unknown (both standards): an output or a continuous state or
/// state derivative whose `initial` is approx or calculated, or a calculated parameter.
pub fn is_initial_unknown(desc: &ModelDescription, states: &HashSet<usize>, i: usize) -> bool {
    let v = &desc.variables[i];
    let initial = effective_initial(v.causality, v.variability, v.initial)
        .ok()
        .flatten();
    let calculated = matches!(initial, Some(Initial::Approx | Initial::Calculated));
    let state_or_derivative = states.contains(&i) || v.derivative_of.is_some();
    v.causality == Causality::CalculatedParameter
        || (calculated && (v.causality == Causality::Output || state_or_derivative))
}

/// The knowns a variable depends on (its dependencies), as ascending indices into
/// `desc.variables`. `None`: all knowns.
pub fn dependency_indices(desc: &ModelDescription, v: &Variable) -> Option<Vec<usize>> {
    let deps = v.dependencies.as_ref()?;
    let index_of: HashMap<&str, usize> = desc
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.name.as_str(), i))
        .collect();
    let mut indices: Vec<usize> = deps.iter().map(|d| index_of[d.as_str()]).collect();
    indices.sort_unstable();
    indices.dedup();
    Some(indices)
}
