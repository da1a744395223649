//! The elementary functions of expressions, their values and derivatives.

/// An elementary function of one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Func {
    /// √x.
    Sqrt,
    /// |x|.
    Abs,
    /// eˣ.
    Exp,
    /// ln x.
    Ln,
    /// log₁₀ x.
    Log10,
    /// sin x (x in rad).
    Sin,
    /// cos x.
    Cos,
    /// tan x.
    Tan,
    /// arcsin x (rad).
    Asin,
    /// arccos x (rad).
    Acos,
    /// arctan x (rad).
    Atan,
    /// sinh x.
    Sinh,
    /// cosh x.
    Cosh,
    /// tanh x.
    Tanh,
    /// sign x: −1, 0 or 1 (the derivative of |x|; not written by users).
    Sign,
}

impl Func {
    /// The functions an expression may call, by name.
    pub const NAMED: [(&'static str, Func); 14] = [
        ("sqrt", Self::Sqrt),
        ("abs", Self::Abs),
        ("exp", Self::Exp),
        ("ln", Self::Ln),
        ("log10", Self::Log10),
        ("sin", Self::Sin),
        ("cos", Self::Cos),
        ("tan", Self::Tan),
        ("asin", Self::Asin),
        ("acos", Self::Acos),
        ("atan", Self::Atan),
        ("sinh", Self::Sinh),
        ("cosh", Self::Cosh),
        ("tanh", Self::Tanh),
    ];

    /// The function called `name` in expressions.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::NAMED.iter().find(|(n, _)| *n == name).map(|p| p.1)
    }

    /// The name as written in expressions.
    pub fn name(self) -> &'static str {
        match self {
            Self::Sign => "sign",
            f => Self::NAMED.iter().find(|p| p.1 == f).map_or("?", |p| p.0),
        }
    }

    /// f(x).
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Self::Sqrt => x.sqrt(),
            Self::Abs => x.abs(),
            Self::Exp => x.exp(),
            Self::Ln => x.ln(),
            Self::Log10 => x.log10(),
            Self::Sin => x.sin(),
            Self::Cos => x.cos(),
            Self::Tan => x.tan(),
            Self::Asin => x.asin(),
            Self::Acos => x.acos(),
            Self::Atan => x.atan(),
            Self::Sinh => x.sinh(),
            Self::Cosh => x.cosh(),
            Self::Tanh => x.tanh(),
            Self::Sign => {
                if x > 0.0 {
                    1.0
                } else if x < 0.0 {
                    -1.0
                } else {
                    x // ±0 and NaN
                }
            }
        }
    }

    /// Whether |f(x)| ≤ 1 for every x (sin, cos, tanh, sign): such a
    /// factor counts at its bound in a term's magnitude ([`crate::symbolic::Tape::magnitudes`]).
    pub(crate) fn bounded_by_one(self) -> bool {
        matches!(self, Self::Sin | Self::Cos | Self::Tanh | Self::Sign)
    }
}
