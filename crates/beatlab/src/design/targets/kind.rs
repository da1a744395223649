//! What a target of `beatlab tune` is, once parsed (`spec.rs` parses the
//! text, `responses.rs` the frf-peak and transfer forms): its kind, its
//! relation and its value in SI.

/// How a target's quantity must relate to its value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Relation {
    /// `=`: a residual driven to zero.
    Equal,
    /// `<=`: a one-sided constraint, met when the quantity is at most the value.
    AtMost,
    /// `>=`: a one-sided constraint, met when the quantity is at least the value.
    AtLeast,
}

impl Relation {
    /// `=`, `<=` or `>=`.
    pub fn symbol(self) -> &'static str {
        match self {
            Relation::Equal => "=",
            Relation::AtMost => "<=",
            Relation::AtLeast => ">=",
        }
    }
}

/// What a target constrains.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum TargetKind {
    /// T_b = 1/|f_upper − f_lower|, s (modes numbered from 1).
    BeatPeriod {
        /// The higher mode J.
        upper: usize,
        /// The lower mode I.
        lower: usize,
    },
    /// f_mode, Hz (from 1).
    Frequency {
        /// N.
        mode: usize,
    },
    /// f_upper / f_lower.
    Ratio {
        /// J.
        upper: usize,
        /// I.
        lower: usize,
    },
    /// f_{i+1} − f_i ≥ value (Hz) for every neighbouring pair.
    Separation,
    /// No natural frequency in the open band (lower_hz, upper_hz).
    Avoid {
        /// A, Hz.
        lower_hz: f64,
        /// B, Hz.
        upper_hz: f64,
    },
    /// max over f ≥ 0 of |H_output,input(f)| ≤ value (the FRF's unit).
    FrfPeak {
        /// The input coordinate (a unit harmonic force on it).
        input: String,
        /// The output coordinate.
        output: String,
        /// Receptance or mobility, from the value's unit.
        frf: crate::frf::FrfKind,
    },
    /// The largest share of the energy given to `from` that reaches `to`
    /// within a beat (METHODS, "Energy transfer").
    Transfer {
        /// The coordinate displaced (`None` until resolved: the first).
        from: Option<String>,
        /// The coordinate receiving (`None` until resolved: the second).
        to: Option<String>,
    },
}

impl TargetKind {
    /// The SI unit of the quantity it constrains ("" for a pure number):
    /// s, Hz, or the FRF's unit (a unit harmonic force on `input`).
    pub fn unit(&self) -> &'static str {
        match self {
            Self::BeatPeriod { .. } => "s",
            Self::Frequency { .. } | Self::Separation | Self::Avoid { .. } => "Hz",
            Self::Ratio { .. } | Self::Transfer { .. } => "",
            Self::FrfPeak { frf, .. } => crate::frf::unit(crate::frf::Excitation::Force(0), *frf),
        }
    }
}

/// One target of a design.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Target {
    /// The text as given (`beat-period=4s`).
    pub text: String,
    /// What it constrains.
    #[serde(flatten)]
    pub kind: TargetKind,
    /// `=`, `<=` or `>=` (`>=` for separation; `=` for avoid; `<=` for frf-peak).
    pub relation: Relation,
    /// The value in SI (s, Hz, m/N, m/(N·s), or a pure number); for avoid
    /// the band's width, Hz.
    pub value: f64,
    /// The weight W of its residual (default 1).
    pub weight: f64,
}

/// The target kinds, as a user writes them (for messages).
pub const TARGET_KINDS: &[&str] = &[
    "beat-period",
    "frequencyN",
    "ratioJI",
    "separation",
    "avoid",
    "frf-peak",
    "transfer",
];
