//! Arithmetic expressions over named parameters: `m3*R^2/2`, `1/R`, `sqrt(g/L)`.
//!
//! Grammar (usual precedence, lowest first):
//!
//! ```text
//! sum   := term (('+' | '-') term)*
//! term  := unary (('*' | '/') unary)*
//! unary := ('-' | '+') unary | power
//! power := atom ('^' unary)?            -- right associative
//! atom  := number | name | func '(' sum ')' | '(' sum ')'
//! ```
//!
//! so `-x^2` is −(x²), `2^3^2` is 2⁹ = 512 and `2^-1` is 0.5, as in
//! mathematics (and unlike some expression crates, which is why this parser is
//! hand-written). Functions: `sqrt`, `abs`, `exp`, `ln`, `log10`, `sin`, `cos`,
//! `tan`, `asin`, `acos`, `atan`, `sinh`, `cosh`, `tanh`; constant: `pi`.
//! Names are bound to parameter indices when parsed, so evaluation is a tree
//! walk over a slice of SI values with no lookups. A name may end in `'`
//! (`x1'`, the velocity of coordinate `x1` in an energy expression: see
//! [`Expr::parse_energy`]). [`Expr::lower`] turns the tree into a node of a
//! [`Graph`] for exact differentiation.
//!
//! Nesting is limited to [`MAX_DEPTH`] levels (parentheses, function calls,
//! unary signs, `^` chains), so that no input can overflow the stack of the
//! parser, of the evaluation or of dropping the tree; deeper input is a
//! [`ModelError::Expression`](crate::error::ModelError::Expression) naming the column.
//! Length is not nesting: a sum or product of any number of terms
//! (`a + b + … `, 20 000 of them) is one node holding its terms in a list,
//! one level deep, evaluated and lowered left to right (so `a − b + c` is
//! (a − b) + c, rounded as written); the graph passes of
//! [`crate::symbolic`] walk the left-leaning chain it lowers to without
//! recursion.

use crate::error::Result;
use crate::symbolic::{Func, Graph, Id};

mod parse;

/// Reserved names that cannot be parameters or coordinates: `pi` and the
/// functions ([`Func::NAMED`]).
pub const RESERVED: &[&str] = &[
    "pi", "sqrt", "abs", "exp", "ln", "log10", "sin", "cos", "tan", "asin", "acos", "atan", "sinh",
    "cosh", "tanh",
];

/// The deepest nesting an expression may have (see the module documentation).
pub const MAX_DEPTH: usize = 256;

#[derive(Debug, Clone, PartialEq)]
enum Node {
    Const(f64),
    Var(usize),
    Neg(Box<Node>),
    /// `first op₁ t₁ op₂ t₂ …`, folded left to right: a sum (`+`, `−`) or a
    /// product (`*`, `/`) of any length at one level of nesting.
    Chain(Box<Node>, Vec<(Op, Node)>),
    /// `base ^ exponent`.
    Pow(Box<Node>, Box<Node>),
    Call(Func, Box<Node>),
}

/// The operator joining a term to the chain before it.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
}

/// A parsed expression whose names are bound to parameter indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    root: Node,
    text: String,
}

impl Expr {
    /// A constant expression.
    pub fn constant(v: f64) -> Self {
        Self {
            root: Node::Const(v),
            text: format!("{v}"),
        }
    }

    /// Parses `text`, binding names to their index in `names`.
    ///
    /// # Errors
    /// [`ModelError::Expression`](crate::error::ModelError::Expression) for a syntax error (with its column),
    /// [`ModelError::UnknownParameter`](crate::error::ModelError::UnknownParameter) for a name not in `names`.
    pub fn parse(field: &str, text: &str, names: &[&str]) -> Result<Self> {
        Self::parse_in(field, text, names, Vocabulary::Parameters)
    }

    /// Parses an energy expression (`kinetic`, `potential`): `names` are the
    /// parameters, the coordinates and their velocities (`x1'`), in the order
    /// of the variables of [`Expr::lower`].
    ///
    /// # Errors
    /// [`ModelError::Expression`](crate::error::ModelError::Expression) for a syntax error, [`ModelError::UnknownName`](crate::error::ModelError::UnknownName)
    /// for a name that is none of these.
    pub fn parse_energy(field: &str, text: &str, names: &[&str]) -> Result<Self> {
        Self::parse_in(field, text, names, Vocabulary::Energy)
    }

    fn parse_in(field: &str, text: &str, names: &[&str], vocabulary: Vocabulary) -> Result<Self> {
        Ok(Self {
            root: parse::parse(field, text, names, vocabulary)?,
            text: text.to_string(),
        })
    }

    /// Evaluates with parameter values `params` (indexed as bound at parse time).
    ///
    /// # Panics
    /// If `params` is shorter than the largest bound index.
    pub fn eval(&self, params: &[f64]) -> f64 {
        eval(&self.root, params)
    }

    /// The parameter index when the expression is one bare parameter name
    /// (its value is then that parameter's, bit for bit).
    pub fn bare_parameter(&self) -> Option<usize> {
        match self.root {
            Node::Var(i) => Some(i),
            _ => None,
        }
    }

    /// The expression as written.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Whether the expression mentions parameter `index`.
    pub fn depends_on(&self, index: usize) -> bool {
        fn walk(n: &Node, i: usize) -> bool {
            match n {
                Node::Const(_) => false,
                Node::Var(j) => *j == i,
                Node::Neg(a) | Node::Call(_, a) => walk(a, i),
                Node::Chain(a, rest) => walk(a, i) || rest.iter().any(|(_, b)| walk(b, i)),
                Node::Pow(a, b) => walk(a, i) || walk(b, i),
            }
        }
        walk(&self.root, index)
    }

    /// The expression as a node of `graph`, name `i` (as bound at parse
    /// time) becoming variable `i`.
    pub fn lower(&self, graph: &mut Graph) -> Id {
        fn walk(n: &Node, g: &mut Graph) -> Id {
            match n {
                Node::Const(v) => g.constant(*v),
                Node::Var(i) => g.var(*i),
                Node::Neg(a) => {
                    let a = walk(a, g);
                    g.neg(a)
                }
                Node::Call(f, a) => {
                    let a = walk(a, g);
                    g.call(*f, a)
                }
                Node::Chain(first, rest) => {
                    let mut acc = walk(first, g);
                    for (op, b) in rest {
                        let b = walk(b, g);
                        acc = match op {
                            Op::Add => g.add(acc, b),
                            Op::Sub => g.sub(acc, b),
                            Op::Mul => g.mul(acc, b),
                            Op::Div => g.div(acc, b),
                        };
                    }
                    acc
                }
                Node::Pow(a, b) => {
                    let (a, b) = (walk(a, g), walk(b, g));
                    g.pow(a, b)
                }
            }
        }
        walk(&self.root, graph)
    }
}

/// What the names of an expression may be, for the message about an unknown one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Vocabulary {
    /// Parameters only.
    Parameters,
    /// Parameters, coordinates and velocities.
    Energy,
}

fn eval(n: &Node, p: &[f64]) -> f64 {
    match n {
        Node::Const(v) => *v,
        Node::Var(i) => p[*i],
        Node::Neg(a) => -eval(a, p),
        Node::Call(f, a) => f.apply(eval(a, p)),
        Node::Chain(first, rest) => rest.iter().fold(eval(first, p), |x, (op, b)| {
            let y = eval(b, p);
            match op {
                Op::Add => x + y,
                Op::Sub => x - y,
                Op::Mul => x * y,
                Op::Div => x / y,
            }
        }),
        Node::Pow(a, b) => {
            let (x, y) = (eval(a, p), eval(b, p));
            if y == y.trunc() && y.abs() <= 64.0 {
                x.powi(y as i32)
            } else {
                x.powf(y)
            }
        }
    }
}

/// The text for a message: whole up to 80 characters, else its first 60
/// and `…` (the column still counts in the whole text).
pub(crate) fn abbreviate(text: &str) -> String {
    if text.chars().count() <= 80 {
        text.to_string()
    } else {
        let head: String = text.chars().take(60).collect();
        format!("{head}…")
    }
}
