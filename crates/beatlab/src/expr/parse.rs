//! The recursive-descent parser of the grammar in the parent module's doc:
//! one method per rule (`sum`, `term`, `unary`, `power`, `atom`), each
//! returning the node with the depth of its tree, so that nesting beyond
//! [`MAX_DEPTH`] is refused as it is read.
//!
//! Names are bound here: a parameter (or, for energies, a coordinate or a
//! velocity `x1'`) becomes `Node::Var(index)` into `names`; `pi` a constant;
//! a function name a `Node::Call`.
//!
//! # Errors
//! [`ModelError::Expression`] with the 1-based column of the character that
//! stopped the parser; [`ModelError::UnknownParameter`] or
//! [`ModelError::UnknownName`] (by [`Vocabulary`]) with the closest name.

use super::{abbreviate, Node, Op, Vocabulary, MAX_DEPTH};
use crate::error::{join_names, Error, ModelError, Result, Suggestion};
use crate::symbolic::Func;

/// The tree of `text` (the whole of it), with names bound to indices into
/// `names`.
///
/// # Errors
/// As the module doc says; `field` names the column in messages.
pub(super) fn parse(
    field: &str,
    text: &str,
    names: &[&str],
    vocabulary: Vocabulary,
) -> Result<Node> {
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
    Ok(root)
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

    /// `base ^ exponent`, refusing a tree deeper than [`MAX_DEPTH`].
    fn pow(&self, (a, da): Parsed, (b, db): Parsed) -> Result<Parsed> {
        let d = da.max(db) + 1;
        if d > MAX_DEPTH {
            return Err(self.too_deep());
        }
        Ok((Node::Pow(Box::new(a), Box::new(b)), d))
    }

    /// A sum or product of `first` and the `rest`: one level above its
    /// deepest term, however many terms (length is not nesting).
    fn chain(&self, first: Parsed, rest: Vec<(Op, Parsed)>) -> Result<Parsed> {
        if rest.is_empty() {
            return Ok(first);
        }
        let d = rest.iter().map(|(_, (_, d))| *d).fold(first.1, usize::max) + 1;
        if d > MAX_DEPTH {
            return Err(self.too_deep());
        }
        let rest = rest.into_iter().map(|(op, (n, _))| (op, n)).collect();
        Ok((Node::Chain(Box::new(first.0), rest), d))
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
        let first = self.term()?;
        let mut rest = Vec::new();
        while let Some(c @ ('+' | '-')) = self.peek() {
            self.pos += 1;
            let op = if c == '+' { Op::Add } else { Op::Sub };
            rest.push((op, self.term()?));
        }
        self.depth -= 1;
        self.chain(first, rest)
    }

    fn term(&mut self) -> Result<Parsed> {
        let first = self.unary()?;
        let mut rest = Vec::new();
        while let Some(c @ ('*' | '/')) = self.peek() {
            self.pos += 1;
            let op = if c == '*' { Op::Mul } else { Op::Div };
            rest.push((op, self.unary()?));
        }
        self.chain(first, rest)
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
            return self.pow(base, exp);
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
