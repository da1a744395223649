//! The expression graph: an arena of hash-consed nodes whose constructors
//! simplify exactly (see the module documentation of [`crate::symbolic`]).

use super::Func;
use std::collections::HashMap;

/// A node of a [`Graph`]; ids are in topological order (operands first).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(pub(crate) u32);

impl Id {
    /// The position in the arena.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// One operation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Node {
    /// A number.
    Const(f64),
    /// Variable vᵢ (an index into the inputs).
    Var(usize),
    /// a + b.
    Add(Id, Id),
    /// a · b.
    Mul(Id, Id),
    /// −a.
    Neg(Id),
    /// a / b.
    Div(Id, Id),
    /// aᵏ for an integer k (evaluated with `powi`).
    PowI(Id, i32),
    /// aᵇ (evaluated with `powf`).
    Pow(Id, Id),
    /// f(a).
    Call(Func, Id),
}

impl Node {
    /// The operands (none, one or two).
    pub fn operands(self) -> impl Iterator<Item = Id> {
        let (a, b) = match self {
            Node::Const(_) | Node::Var(_) => (None, None),
            Node::Neg(a) | Node::PowI(a, _) | Node::Call(_, a) => (Some(a), None),
            Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) | Node::Pow(a, b) => {
                (Some(a), Some(b))
            }
        };
        a.into_iter().chain(b)
    }
}

/// The hash key of a node (constants by their bits).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Key {
    Const(u64),
    Var(usize),
    Add(Id, Id),
    Mul(Id, Id),
    Neg(Id),
    Div(Id, Id),
    PowI(Id, i32),
    Pow(Id, Id),
    Call(Func, Id),
}

impl From<Node> for Key {
    fn from(n: Node) -> Self {
        match n {
            Node::Const(v) => Key::Const(v.to_bits()),
            Node::Var(i) => Key::Var(i),
            Node::Add(a, b) => Key::Add(a, b),
            Node::Mul(a, b) => Key::Mul(a, b),
            Node::Neg(a) => Key::Neg(a),
            Node::Div(a, b) => Key::Div(a, b),
            Node::PowI(a, k) => Key::PowI(a, k),
            Node::Pow(a, b) => Key::Pow(a, b),
            Node::Call(f, a) => Key::Call(f, a),
        }
    }
}

/// Integer exponents up to this magnitude become [`Node::PowI`] (as
/// [`crate::expr::Expr`] evaluates them).
const MAX_INTEGER_POWER: f64 = 64.0;

/// An arena of shared, simplified nodes.
#[derive(Debug, Clone, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Key, Id>,
    /// ∂(node)/∂(variable), memoised across calls of [`Graph::derivative`].
    pub(super) derivatives: HashMap<(Id, usize), Id>,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the graph has no nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node `id`.
    ///
    /// # Panics
    /// If `id` is not of this graph.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.index()]
    }

    /// The value of `id` if it is a constant.
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(v) => Some(v),
            _ => None,
        }
    }

    /// Whether `id` is the constant `v`.
    fn is(&self, id: Id, v: f64) -> bool {
        self.as_const(id) == Some(v)
    }

    fn intern(&mut self, node: Node) -> Id {
        let key = Key::from(node);
        if let Some(&id) = self.index.get(&key) {
            return id;
        }
        let id = Id(u32::try_from(self.nodes.len()).expect("fewer than 2³² nodes"));
        self.nodes.push(node);
        self.index.insert(key, id);
        id
    }

    /// The constant `v`.
    pub fn constant(&mut self, v: f64) -> Id {
        self.intern(Node::Const(v))
    }

    /// Variable `i`.
    pub fn var(&mut self, i: usize) -> Id {
        self.intern(Node::Var(i))
    }

    /// a + b.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        match (self.as_const(a), self.as_const(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(0.0), None) => return b,
            (None, Some(0.0)) => return a,
            _ => {}
        }
        if self.node(a) == Node::Neg(b) || self.node(b) == Node::Neg(a) {
            return self.constant(0.0);
        }
        if let (Node::Neg(x), Node::Neg(y)) = (self.node(a), self.node(b)) {
            let s = self.add(x, y);
            return self.neg(s);
        }
        let (a, b) = (a.min(b), a.max(b));
        self.intern(Node::Add(a, b))
    }

    /// a − b.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        if a == b {
            return self.constant(0.0);
        }
        let nb = self.neg(b);
        self.add(a, nb)
    }

    /// −a.
    pub fn neg(&mut self, a: Id) -> Id {
        match self.node(a) {
            Node::Const(v) => self.constant(-v),
            Node::Neg(x) => x,
            _ => self.intern(Node::Neg(a)),
        }
    }

    /// a · b.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        match (self.as_const(a), self.as_const(b)) {
            (Some(x), Some(y)) => return self.constant(x * y),
            (Some(c), None) => return self.scale(c, b),
            (None, Some(c)) => return self.scale(c, a),
            _ => {}
        }
        if a == b {
            return self.powi(a, 2);
        }
        match (self.node(a), self.node(b)) {
            (Node::Neg(x), _) => {
                let p = self.mul(x, b);
                return self.neg(p);
            }
            (_, Node::Neg(y)) => {
                let p = self.mul(a, y);
                return self.neg(p);
            }
            _ => {}
        }
        let (a, b) = (a.min(b), a.max(b));
        self.intern(Node::Mul(a, b))
    }

    /// c · x for a constant c (x not constant).
    fn scale(&mut self, c: f64, x: Id) -> Id {
        if c == 0.0 {
            return self.constant(0.0);
        }
        if c == 1.0 {
            return x;
        }
        if c == -1.0 {
            return self.neg(x);
        }
        match self.node(x) {
            Node::Neg(y) => self.scale(-c, y),
            Node::Mul(p, q) if self.as_const(p).is_some() || self.as_const(q).is_some() => {
                let (k, rest) = match self.as_const(p) {
                    Some(k) => (k, q),
                    None => (self.as_const(q).unwrap_or(1.0), p),
                };
                self.scale(c * k, rest)
            }
            _ => {
                let k = self.constant(c);
                let (a, b) = (k.min(x), k.max(x));
                self.intern(Node::Mul(a, b))
            }
        }
    }

    /// a / b.
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        match (self.as_const(a), self.as_const(b)) {
            (Some(x), Some(y)) => return self.constant(x / y),
            (Some(0.0), None) => return a,
            (None, Some(1.0)) => return a,
            (None, Some(-1.0)) => return self.neg(a),
            _ => {}
        }
        if a == b {
            return self.constant(1.0);
        }
        match (self.node(a), self.node(b)) {
            (Node::Neg(x), _) => {
                let q = self.div(x, b);
                self.neg(q)
            }
            (_, Node::Neg(y)) => {
                let q = self.div(a, y);
                self.neg(q)
            }
            _ => self.intern(Node::Div(a, b)),
        }
    }

    /// aᵏ for an integer k.
    pub fn powi(&mut self, a: Id, k: i32) -> Id {
        if k == 0 {
            return self.constant(1.0);
        }
        if k == 1 {
            return a;
        }
        match self.node(a) {
            Node::Const(v) => self.constant(v.powi(k)),
            Node::PowI(x, j) => match j.checked_mul(k) {
                Some(p) if f64::from(p).abs() <= MAX_INTEGER_POWER => self.powi(x, p),
                _ => self.intern(Node::PowI(a, k)),
            },
            Node::Neg(x) if k % 2 == 0 => self.powi(x, k),
            _ => self.intern(Node::PowI(a, k)),
        }
    }

    /// aᵇ: an integer constant b (|b| ≤ 64) gives [`Graph::powi`].
    /// (x^k)^y with k even and k·y an even integer is x^(k·y) (both sides
    /// are |x|^(k·y)), so `(x'^4)^0.5` is x'^2.
    pub fn pow(&mut self, a: Id, b: Id) -> Id {
        if let Some(y) = self.as_const(b) {
            if y == y.trunc() && y.abs() <= MAX_INTEGER_POWER {
                return self.powi(a, y as i32);
            }
            if let Node::PowI(x, k) = self.node(a) {
                let p = f64::from(k) * y;
                if k % 2 == 0 && p == p.trunc() && p % 2.0 == 0.0 && p.abs() <= MAX_INTEGER_POWER {
                    return self.powi(x, p as i32);
                }
            }
            if let Some(x) = self.as_const(a) {
                return self.constant(x.powf(y));
            }
        }
        if self.is(a, 1.0) {
            return a;
        }
        self.intern(Node::Pow(a, b))
    }

    /// f(a).
    ///
    /// √(x^k) with k a multiple of 4 is x^(k/2) (x^(k/2) ≥ 0), so
    /// `sqrt(x'^4)` is the quadratic x'^2.
    pub fn call(&mut self, f: Func, a: Id) -> Id {
        if let Some(x) = self.as_const(a) {
            return self.constant(f.apply(x));
        }
        if let (Func::Sqrt, Node::PowI(x, k)) = (f, self.node(a)) {
            if k > 0 && k % 4 == 0 {
                return self.powi(x, k / 2);
            }
        }
        self.intern(Node::Call(f, a))
    }

    /// The nodes `root` needs (itself included) that are not `done`, each
    /// once, in ascending id order, operands before the nodes that use
    /// them (the arena is topological). Found with an explicit stack, never
    /// by recursion, so a chain of any length (a sum of 20 000 terms) is
    /// walked in constant stack space; the passes over the graph process
    /// this list in a loop.
    pub(super) fn needed(&self, root: Id, done: impl Fn(Id) -> bool) -> Vec<Id> {
        let mut seen = std::collections::HashSet::new();
        let (mut stack, mut out) = (vec![root], Vec::new());
        while let Some(x) = stack.pop() {
            if done(x) || !seen.insert(x) {
                continue;
            }
            out.push(x);
            stack.extend(self.node(x).operands());
        }
        out.sort_unstable();
        out
    }

    /// The value of `id` at `inputs` by a walk of the graph (for tests and
    /// one-off values; repeated evaluation uses a [`super::Tape`]).
    ///
    /// # Panics
    /// If a variable index is outside `inputs`.
    pub fn eval(&self, id: Id, inputs: &[f64]) -> f64 {
        let mut memo: HashMap<Id, f64> = HashMap::new();
        for x in self.needed(id, |_| false) {
            let e = |y: Id| memo[&y];
            let v = match self.node(x) {
                Node::Const(v) => v,
                Node::Var(i) => inputs[i],
                Node::Add(a, b) => e(a) + e(b),
                Node::Mul(a, b) => e(a) * e(b),
                Node::Neg(a) => -e(a),
                Node::Div(a, b) => e(a) / e(b),
                Node::PowI(a, k) => e(a).powi(k),
                Node::Pow(a, b) => e(a).powf(e(b)),
                Node::Call(f, a) => f.apply(e(a)),
            };
            memo.insert(x, v);
        }
        memo[&id]
    }
}
