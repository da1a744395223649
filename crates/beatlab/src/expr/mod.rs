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
//! unary signs, `^` chains, and the depth of the tree that sums and products
//! build), so that no input can overflow the stack of the parser, of the
//! evaluation or of dropping the tree; deeper input is a
//! [`ModelError::Expression`] naming the column.

use crate::error::{join_names, Error, ModelError, Result, Suggestion};
use crate::symbolic::{Func, Graph, Id};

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
    Bin(Op, Box<Node>, Box<Node>),
    Call(Func, Box<Node>),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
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
    /// [`ModelError::Expression`] for a syntax error (with its column),
    /// [`ModelError::UnknownParameter`] for a name not in `names`.
    pub fn parse(field: &str, text: &str, names: &[&str]) -> Result<Self> {
        Self::parse_in(field, text, names, Vocabulary::Parameters)
    }

    /// Parses an energy expression (`kinetic`, `potential`): `names` are the
    /// parameters, the coordinates and their velocities (`x1'`), in the order
    /// of the variables of [`Expr::lower`].
    ///
    /// # Errors
    /// [`ModelError::Expression`] for a syntax error, [`ModelError::UnknownName`]
    /// for a name that is none of these.
    pub fn parse_energy(field: &str, text: &str, names: &[&str]) -> Result<Self> {
        Self::parse_in(field, text, names, Vocabulary::Energy)
    }

    fn parse_in(field: &str, text: &str, names: &[&str], vocabulary: Vocabulary) -> Result<Self> {
        let mut p = Parser {
            field,
            text,
            chars: text.char_indices().collect(),
            pos: 0,
            names,
            depth: 0,
            vocabulary,
        };
        let (root, _) = p.sum()?;
        p.skip_ws();
        if p.pos < p.chars.len() {
            return Err(p.error("unexpected character after the end of the expression"));
        }
        Ok(Self {
            root,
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
                Node::Bin(_, a, b) => walk(a, i) || walk(b, i),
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
                Node::Bin(op, a, b) => {
                    let (a, b) = (walk(a, g), walk(b, g));
                    match op {
                        Op::Add => g.add(a, b),
                        Op::Sub => g.sub(a, b),
                        Op::Mul => g.mul(a, b),
                        Op::Div => g.div(a, b),
                        Op::Pow => g.pow(a, b),
                    }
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
        Node::Bin(op, a, b) => {
            let (x, y) = (eval(a, p), eval(b, p));
            match op {
                Op::Add => x + y,
                Op::Sub => x - y,
                Op::Mul => x * y,
                Op::Div => x / y,
                Op::Pow => {
                    if y == y.trunc() && y.abs() <= 64.0 {
                        x.powi(y as i32)
                    } else {
                        x.powf(y)
                    }
                }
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

struct Parser<'a> {
    field: &'a str,
    text: &'a str,
    chars: Vec<(usize, char)>,
    pos: usize,
    names: &'a [&'a str],
    /// Current recursion depth of the parser.
    depth: usize,
    vocabulary: Vocabulary,
}

/// A parsed node with the depth of its tree.
type Parsed = (Node, usize);

impl Parser<'_> {
    fn too_deep(&self) -> Error {
        self.error(&format!(
            "the expression is nested more than {MAX_DEPTH} levels deep"
        ))
    }

    /// Enters one level of recursion, refusing past [`MAX_DEPTH`] levels of
    /// nesting (a parenthesis or a call costs two: a sum and a unary).
    fn enter(&mut self) -> Result<()> {
        if self.depth >= 2 * MAX_DEPTH + 2 {
            return Err(self.too_deep());
        }
        self.depth += 1;
        Ok(())
    }

    /// Joins two operands, refusing a tree deeper than [`MAX_DEPTH`].
    fn bin(&self, op: Op, (a, da): Parsed, (b, db): Parsed) -> Result<Parsed> {
        let d = da.max(db) + 1;
        if d > MAX_DEPTH {
            return Err(self.too_deep());
        }
        Ok((Node::Bin(op, Box::new(a), Box::new(b)), d))
    }

    /// Wraps an operand (negation, function call), refusing past [`MAX_DEPTH`].
    fn wrap(&self, f: impl FnOnce(Box<Node>) -> Node, (a, d): Parsed) -> Result<Parsed> {
        if d + 1 > MAX_DEPTH {
            return Err(self.too_deep());
        }
        Ok((f(Box::new(a)), d + 1))
    }

    fn error(&self, message: &str) -> Error {
        Error::from(ModelError::Expression {
            field: self.field.to_string(),
            expr: abbreviate(self.text),
            column: self.pos + 1,
            message: message.to_string(),
        })
    }

    fn skip_ws(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].1.is_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_ws();
        self.chars.get(self.pos).map(|c| c.1)
    }

    fn sum(&mut self) -> Result<Parsed> {
        self.enter()?;
        let mut lhs = self.term()?;
        while let Some(c @ ('+' | '-')) = self.peek() {
            self.pos += 1;
            let rhs = self.term()?;
            let op = if c == '+' { Op::Add } else { Op::Sub };
            lhs = self.bin(op, lhs, rhs)?;
        }
        self.depth -= 1;
        Ok(lhs)
    }

    fn term(&mut self) -> Result<Parsed> {
        let mut lhs = self.unary()?;
        while let Some(c @ ('*' | '/')) = self.peek() {
            self.pos += 1;
            let rhs = self.unary()?;
            let op = if c == '*' { Op::Mul } else { Op::Div };
            lhs = self.bin(op, lhs, rhs)?;
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Parsed> {
        self.enter()?;
        let out = match self.peek() {
            Some('-') => {
                self.pos += 1;
                let inner = self.unary()?;
                self.wrap(Node::Neg, inner)?
            }
            Some('+') => {
                self.pos += 1;
                self.unary()?
            }
            _ => self.power()?,
        };
        self.depth -= 1;
        Ok(out)
    }

    fn power(&mut self) -> Result<Parsed> {
        let base = self.atom()?;
        if self.peek() == Some('^') {
            self.pos += 1;
            let exp = self.unary()?;
            return self.bin(Op::Pow, base, exp);
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Parsed> {
        match self.peek() {
            None => Err(self.error("expected a number, a name or '('")),
            Some('(') => {
                self.pos += 1;
                let inner = self.sum()?;
                if self.peek() != Some(')') {
                    return Err(self.error("expected ')'"));
                }
                self.pos += 1;
                Ok(inner)
            }
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some(c) if c.is_alphabetic() || c == '_' => self.name(),
            Some(_) => Err(self.error("expected a number, a name or '('")),
        }
    }

    fn number(&mut self) -> Result<Parsed> {
        let start = self.pos;
        let c = |p: &Self, i: usize| p.chars.get(i).map(|c| c.1);
        while matches!(c(self, self.pos), Some(ch) if ch.is_ascii_digit() || ch == '.') {
            self.pos += 1;
        }
        if matches!(c(self, self.pos), Some('e' | 'E')) {
            let mut j = self.pos + 1;
            if matches!(c(self, j), Some('+' | '-')) {
                j += 1;
            }
            if matches!(c(self, j), Some(ch) if ch.is_ascii_digit()) {
                while matches!(c(self, j), Some(ch) if ch.is_ascii_digit()) {
                    j += 1;
                }
                self.pos = j;
            }
        }
        let s: String = self.chars[start..self.pos].iter().map(|c| c.1).collect();
        s.parse::<f64>().map(|v| (Node::Const(v), 1)).map_err(|_| {
            self.pos = start;
            self.error(&format!("`{s}` is not a number"))
        })
    }

    fn name(&mut self) -> Result<Parsed> {
        let start = self.pos;
        while matches!(self.chars.get(self.pos), Some(&(_, ch)) if ch.is_alphanumeric() || ch == '_')
        {
            self.pos += 1;
        }
        if matches!(self.chars.get(self.pos), Some(&(_, '\''))) {
            self.pos += 1;
        }
        let name: String = self.chars[start..self.pos].iter().map(|c| c.1).collect();
        if let Some(f) = Func::from_name(&name) {
            if self.peek() != Some('(') {
                return Err(self.error(&format!("function `{name}` needs '(' and an argument")));
            }
            self.pos += 1;
            let arg = self.sum()?;
            if self.peek() != Some(')') {
                return Err(self.error("expected ')'"));
            }
            self.pos += 1;
            return self.wrap(|a| Node::Call(f, a), arg);
        }
        if name == "pi" {
            return Ok((Node::Const(std::f64::consts::PI), 1));
        }
        let Some(i) = self.names.iter().position(|n| *n == name) else {
            let suggestion = Suggestion::closest(&name, self.names.iter().copied());
            let field = format!("{} = \"{}\"", self.field, abbreviate(self.text));
            let allowed = join_names(self.names.iter().copied());
            return Err(match self.vocabulary {
                Vocabulary::Parameters => ModelError::UnknownParameter {
                    name,
                    field,
                    suggestion,
                    allowed,
                },
                Vocabulary::Energy => ModelError::UnknownName {
                    name,
                    field,
                    suggestion,
                    allowed,
                },
            }
            .into());
        };
        Ok((Node::Var(i), 1))
    }
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod lower_tests;
