//! Errors of an analysis' options ([`crate::facade`]): a value of one
//! option that the layer below refused (tagged with the option, so that a
//! front end can name its own flag or argument), and the combinations of
//! options that the facade's rules refuse. The messages name the options by
//! their fields in the options structs; a front end that spells them
//! differently (`--force`, `forces=`) matches the variant and words it.

use super::Error;

/// An option, or a combination of options, of an analysis that cannot be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OptionError {
    /// The value of option `option` was refused; the cause says why.
    #[error("{option}")]
    Invalid {
        /// The option's field (`input`, `outputs`, `frequencies`, `grid`,
        /// `mode`, `tolerances`, `loads`, `run`).
        option: &'static str,
        /// What the layer below said.
        #[source]
        cause: Box<Error>,
    },
    /// Forces or base motions with the nonlinear equations (they apply to
    /// the linear equations of motion only).
    #[error("forces and base motions apply to the linear equations; a nonlinear run is a free vibration (give initial conditions)")]
    LoadsOnNonlinear,
    /// The exact (modal, free) method with forces or base motions.
    #[error("method exact is the free response; with forces or base motions use rk45 (the default), verlet or newmark")]
    ExactWithLoads,
    /// A method other than rk45 for the nonlinear equations.
    #[error(
        "method {method} cannot integrate the nonlinear equations: use rk45 (the default for them)"
    )]
    NonlinearNeedsRk45 {
        /// The method asked for.
        method: &'static str,
    },
    /// rtol or atol with a method other than rk45.
    #[error("rtol and atol apply only to method rk45 (got {method})")]
    TolerancesNeedRk45 {
        /// The method asked for.
        method: &'static str,
    },
    /// max_steps with a method other than rk45 (which takes one step per sample).
    #[error(
        "max_steps applies only to method rk45 (got {method}, which takes one step per sample)"
    )]
    MaxStepsNeedRk45 {
        /// The method asked for.
        method: &'static str,
    },
    /// max_steps = 0.
    #[error("max_steps = 0: give at least 1 step")]
    ZeroMaxSteps,
}

impl OptionError {
    /// `cause` as the refused value of `option`.
    pub(crate) fn invalid(option: &'static str) -> impl FnOnce(Error) -> Error {
        move |cause| {
            OptionError::Invalid {
                option,
                cause: Box::new(cause),
            }
            .into()
        }
    }
}
