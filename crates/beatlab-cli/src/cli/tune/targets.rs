//! `beatlab tune --target`: the targets of a design.

use clap::Args;

/// The targets mode of `beatlab tune`.
#[derive(Debug, Args)]
pub struct TargetArgs {
    /// A target the design must meet: beat-period=4s, frequencyN=3Hz (also
    /// rad/s, rpm), ratioJI=2 (f_J/f_I), separation>=0.5Hz, avoid=5.5:6.0Hz,
    /// frf-peak[IN->OUT]<=2e-4m/N (the largest |H|, damped models; m/(N*s)
    /// for a mobility), transfer[FROM->TO]=0.95 (the largest share of the
    /// energy given to FROM that reaches TO within a beat; default the first
    /// two coordinates); `<=` or `>=` for a one-sided constraint, `@w=W` to
    /// weight it (beat-period=4s@w=2). Repeatable.
    #[arg(long = "target", value_name = "TARGET")]
    pub target: Vec<String>,

    /// Starting points of the multistart, the model's own among them
    /// (default 16).
    #[arg(long, value_name = "N")]
    pub starts: Option<usize>,
}
