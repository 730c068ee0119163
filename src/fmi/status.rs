//! The status of a layer call, ordered by severity so that `max` gives the worst. FMI 2.0
//! returns it as `fmi2Status` (same values); FMI 3.0 converts it to `fmi3Status`, which has no
//! `Pending` (the layer never produces `Pending`: every step is synchronous).

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    OK = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}
