//! Which code path evaluates the right-hand side. The FMUs are built for baseline x86-64
//! (SSE2), so that they load on any importer's machine; where the CPU has AVX2 and FMA
//! (detected at run time) the same code, compiled for them, runs instead.

/// A code path of the right-hand side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CpuPath {
    /// Baseline x86-64 (and any other target).
    Baseline,
    /// AVX2 and FMA: wider vectors and three-operand instructions. Rust never fuses a
    /// multiply and an add on its own, so this path rounds exactly as the baseline does.
    Avx2Fma,
}

impl CpuPath {
    /// The fastest path this CPU runs.
    pub fn detected() -> Self {
        #[cfg(target_arch = "x86_64")]
        if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            return CpuPath::Avx2Fma;
        }
        CpuPath::Baseline
    }

    /// Whether this CPU runs the path.
    pub fn runs_here(self) -> bool {
        self == CpuPath::Baseline || Self::detected() == CpuPath::Avx2Fma
    }
}
