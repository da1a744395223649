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
//! `tan`; constant: `pi`. Names are bound to parameter indices when parsed, so
//! evaluation is a tree walk over a slice of SI values with no lookups.

use crate::error::{join_names, Error, ModelError, Result, Suggestion};

/// Reserved names that cannot be parameters.
pub const RESERVED: &[&str] = &[
    "pi", "sqrt", "abs", "exp", "ln", "log10", "sin", "cos", "tan",
];

#[derive(Debug, Clone, Copy, PartialEq)]
enum Func {
    Sqrt,
    Abs,
    Exp,
    Ln,
    Log10,
    Sin,
    Cos,
    Tan,
}

impl Func {
    fn from_name(s: &str) -> Option<Self> {
        Some(match s {
            "sqrt" => Self::Sqrt,
            "abs" => Self::Abs,
            "exp" => Self::Exp,
            "ln" => Self::Ln,
            "log10" => Self::Log10,
            "sin" => Self::Sin,
            "cos" => Self::Cos,
            "tan" => Self::Tan,
            _ => return None,
        })
    }

    fn apply(self, x: f64) -> f64 {
        match self {
            Self::Sqrt => x.sqrt(),
            Self::Abs => x.abs(),
            Self::Exp => x.exp(),
            Self::Ln => x.ln(),
            Self::Log10 => x.log10(),
            Self::Sin => x.sin(),
            Self::Cos => x.cos(),
            Self::Tan => x.tan(),
        }
    }
}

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
        let mut p = Parser {
            field,
            text,
            chars: text.char_indices().collect(),
            pos: 0,
            names,
        };
        let root = p.sum()?;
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

struct Parser<'a> {
    field: &'a str,
    text: &'a str,
    chars: Vec<(usize, char)>,
    pos: usize,
    names: &'a [&'a str],
}

impl Parser<'_> {
    fn error(&self, message: &str) -> Error {
        Error::from(ModelError::Expression {
            field: self.field.to_string(),
            expr: self.text.to_string(),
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

    fn sum(&mut self) -> Result<Node> {
        let mut lhs = self.term()?;
        while let Some(c @ ('+' | '-')) = self.peek() {
            self.pos += 1;
            let rhs = self.term()?;
            let op = if c == '+' { Op::Add } else { Op::Sub };
            lhs = Node::Bin(op, Box::new(lhs), Box::new(rhs));
        }
        Ok(lhs)
    }

    fn term(&mut self) -> Result<Node> {
        let mut lhs = self.unary()?;
        while let Some(c @ ('*' | '/')) = self.peek() {
            self.pos += 1;
            let rhs = self.unary()?;
            let op = if c == '*' { Op::Mul } else { Op::Div };
            lhs = Node::Bin(op, Box::new(lhs), Box::new(rhs));
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Node> {
        match self.peek() {
            Some('-') => {
                self.pos += 1;
                Ok(Node::Neg(Box::new(self.unary()?)))
            }
            Some('+') => {
                self.pos += 1;
                self.unary()
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Node> {
        let base = self.atom()?;
        if self.peek() == Some('^') {
            self.pos += 1;
            let exp = self.unary()?;
            return Ok(Node::Bin(Op::Pow, Box::new(base), Box::new(exp)));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Node> {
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

    fn number(&mut self) -> Result<Node> {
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
        s.parse::<f64>().map(Node::Const).map_err(|_| {
            self.pos = start;
            self.error(&format!("`{s}` is not a number"))
        })
    }

    fn name(&mut self) -> Result<Node> {
        let start = self.pos;
        while matches!(self.chars.get(self.pos), Some(&(_, ch)) if ch.is_alphanumeric() || ch == '_')
        {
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
            return Ok(Node::Call(f, Box::new(arg)));
        }
        if name == "pi" {
            return Ok(Node::Const(std::f64::consts::PI));
        }
        match self.names.iter().position(|n| *n == name) {
            Some(i) => Ok(Node::Var(i)),
            None => Err(ModelError::UnknownParameter {
                suggestion: Suggestion::closest(&name, self.names.iter().copied()),
                name,
                field: format!("{} = \"{}\"", self.field, self.text),
                allowed: join_names(self.names.iter().copied()),
            }
            .into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(s: &str) -> f64 {
        Expr::parse("t", s, &["x", "R", "m3"])
            .unwrap()
            .eval(&[3.0, 0.4, 8.0])
    }

    #[test]
    fn precedence_is_mathematical() {
        assert_eq!(ev("-x^2"), -9.0);
        assert_eq!(ev("2^3^2"), 512.0);
        assert_eq!(ev("2^-1"), 0.5);
        assert_eq!(ev("-2^2"), -4.0);
        assert_eq!(ev("(-2)^2"), 4.0);
        assert_eq!(ev("1 - 2 - 3"), -4.0);
        assert_eq!(ev("8/4/2"), 1.0);
        assert_eq!(ev("2*-x"), -6.0);
        assert_eq!(ev("1e-3*1E3"), 1.0);
        assert_eq!(ev(".5 + 0.5"), 1.0);
    }

    #[test]
    fn paper_coefficients() {
        assert!((ev("m3*R^2/2") - 0.64).abs() < 1e-15);
        assert_eq!(ev("1/R"), 2.5);
        assert_eq!(ev("sqrt(16) + abs(-1)"), 5.0);
        assert!((ev("cos(pi)") + 1.0).abs() < 1e-15);
    }

    #[test]
    fn errors_name_the_problem() {
        let e = Expr::parse("value", "m4*R", &["m3", "R"]).unwrap_err();
        let s = e.to_string();
        assert!(s.contains("`m4`") && s.contains("did you mean `m3`"), "{s}");
        let e = Expr::parse("value", "2*(x+1", &["x"]).unwrap_err();
        assert!(e.to_string().contains("expected ')'"), "{e}");
        let e = Expr::parse("value", "2 $ 3", &[]).unwrap_err();
        assert!(e.to_string().contains("column 3"), "{e}");
        assert!(Expr::parse("value", "", &[]).is_err());
        assert!(Expr::parse("value", "sqrt 2", &[]).is_err());
        assert!(Expr::parse("value", "1..2", &[]).is_err());
    }

    #[test]
    fn dependency_tracking() {
        let e = Expr::parse("v", "m3*R^2/2", &["x", "R", "m3"]).unwrap();
        assert!(e.depends_on(1) && e.depends_on(2) && !e.depends_on(0));
    }
}
