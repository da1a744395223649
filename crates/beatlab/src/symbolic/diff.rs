//! Symbolic differentiation, substitution and dependency queries on a [`Graph`].
//!
//! Rules (a′ = ∂a/∂v):
//!
//! ```text
//! (a + b)′ = a′ + b′          (a·b)′ = a′·b + a·b′        (−a)′ = −a′
//! (a/b)′   = a′/b − a·b′/b²   (aᵏ)′  = k·aᵏ⁻¹·a′
//! (aᵇ)′    = aᵇ·(b′·ln a + b·a′/a)
//! √a′ = a′/(2√a)   |a|′ = sign(a)·a′   exp′ = exp·a′   ln′ = a′/a
//! log10′ = a′/(a·ln 10)   sin′ = cos·a′   cos′ = −sin·a′   tan′ = a′/cos²
//! asin′ = a′/√(1−a²)   acos′ = −a′/√(1−a²)   atan′ = a′/(1+a²)
//! sinh′ = cosh·a′   cosh′ = sinh·a′   tanh′ = a′/cosh²   sign′ = 0
//! ```
//!
//! Each result is built with the simplifying constructors, so a factor that
//! does not depend on v vanishes exactly; derivatives are memoised per
//! (node, variable), so repeated and higher derivatives share their work.

use super::{Func, Graph, Id, Node};
use std::collections::HashMap;

impl Graph {
    /// ∂(id)/∂v_var, exact.
    pub fn derivative(&mut self, id: Id, var: usize) -> Id {
        // Operands first, in a loop (no recursion over long chains).
        let todo = self.needed(id, |x| self.derivatives.contains_key(&(x, var)));
        for x in todo {
            let d = self.derivative_of_node(x, var);
            self.derivatives.insert((x, var), d);
        }
        self.derivatives[&(id, var)]
    }

    /// ∂(id)/∂v_var, the derivatives of its operands already memoised.
    fn derivative_of_node(&mut self, id: Id, var: usize) -> Id {
        let d = |g: &Self, x: Id| g.derivatives[&(x, var)];
        match self.node(id) {
            Node::Const(_) => self.constant(0.0),
            Node::Var(i) => self.constant(if i == var { 1.0 } else { 0.0 }),
            Node::Add(a, b) => {
                let (da, db) = (d(self, a), d(self, b));
                self.add(da, db)
            }
            Node::Mul(a, b) => {
                let (da, db) = (d(self, a), d(self, b));
                let l = self.mul(da, b);
                let r = self.mul(a, db);
                self.add(l, r)
            }
            Node::Neg(a) => {
                let da = d(self, a);
                self.neg(da)
            }
            Node::Div(a, b) => {
                let (da, db) = (d(self, a), d(self, b));
                let l = self.div(da, b);
                let ab = self.mul(a, db);
                let b2 = self.powi(b, 2);
                let r = self.div(ab, b2);
                self.sub(l, r)
            }
            Node::PowI(a, k) => {
                let da = d(self, a);
                let p = self.powi(a, k - 1);
                let kp = self.scale_by(f64::from(k), p);
                self.mul(kp, da)
            }
            Node::Pow(a, b) => {
                let (da, db) = (d(self, a), d(self, b));
                let ln_a = self.call(Func::Ln, a);
                let t1 = self.mul(db, ln_a);
                let bda = self.mul(b, da);
                let t2 = self.div(bda, a);
                let s = self.add(t1, t2);
                self.mul(id, s)
            }
            Node::Call(f, a) => {
                let da = d(self, a);
                let outer = self.outer_derivative(f, a, id);
                self.mul(outer, da)
            }
        }
    }

    fn scale_by(&mut self, c: f64, x: Id) -> Id {
        let k = self.constant(c);
        self.mul(k, x)
    }

    /// f′(a), given the node `fa` = f(a).
    fn outer_derivative(&mut self, f: Func, a: Id, fa: Id) -> Id {
        let one = self.constant(1.0);
        match f {
            Func::Sqrt => {
                let two_fa = self.scale_by(2.0, fa);
                self.div(one, two_fa)
            }
            Func::Abs => self.call(Func::Sign, a),
            Func::Exp => fa,
            Func::Ln => self.div(one, a),
            Func::Log10 => {
                let s = self.scale_by(std::f64::consts::LN_10, a);
                self.div(one, s)
            }
            Func::Sin => self.call(Func::Cos, a),
            Func::Cos => {
                let s = self.call(Func::Sin, a);
                self.neg(s)
            }
            Func::Tan => {
                let c = self.call(Func::Cos, a);
                let c2 = self.powi(c, 2);
                self.div(one, c2)
            }
            Func::Asin | Func::Acos => {
                let a2 = self.powi(a, 2);
                let r = self.sub(one, a2);
                let s = self.call(Func::Sqrt, r);
                let d = self.div(one, s);
                if f == Func::Acos {
                    self.neg(d)
                } else {
                    d
                }
            }
            Func::Atan => {
                let a2 = self.powi(a, 2);
                let r = self.add(one, a2);
                self.div(one, r)
            }
            Func::Sinh => self.call(Func::Cosh, a),
            Func::Cosh => self.call(Func::Sinh, a),
            Func::Tanh => {
                let c = self.call(Func::Cosh, a);
                let c2 = self.powi(c, 2);
                self.div(one, c2)
            }
            Func::Sign => self.constant(0.0),
        }
    }

    /// `id` with variable `var` replaced by the node `by`, simplified.
    pub fn substitute(&mut self, id: Id, var: usize, by: Id) -> Id {
        let map = |v: usize| (v == var).then_some(by);
        self.substitute_all(&[id], &map)[0]
    }

    /// `ids` with every variable v for which `by(v)` is `Some(node)`
    /// replaced by that node, simplified (one pass shared by all of them;
    /// operands first, in a loop).
    pub fn substitute_all(&mut self, ids: &[Id], by: &dyn Fn(usize) -> Option<Id>) -> Vec<Id> {
        let mut memo: HashMap<Id, Id> = HashMap::new();
        for &id in ids {
            for x in self.needed(id, |x| memo.contains_key(&x)) {
                let s = |y: Id| memo[&y];
                let r = match self.node(x) {
                    Node::Const(_) => x,
                    Node::Var(i) => by(i).unwrap_or(x),
                    Node::Add(a, b) => self.add(s(a), s(b)),
                    Node::Mul(a, b) => self.mul(s(a), s(b)),
                    Node::Neg(a) => self.neg(s(a)),
                    Node::Div(a, b) => self.div(s(a), s(b)),
                    Node::PowI(a, k) => self.powi(s(a), k),
                    Node::Pow(a, b) => self.pow(s(a), s(b)),
                    Node::Call(f, a) => self.call(f, s(a)),
                };
                memo.insert(x, r);
            }
        }
        ids.iter().map(|id| memo[id]).collect()
    }

    /// The variables `id` depends on, ascending.
    pub fn variables(&self, id: Id) -> Vec<usize> {
        let mut seen = vec![false; id.index() + 1];
        let mut stack = vec![id];
        let mut vars = Vec::new();
        while let Some(x) = stack.pop() {
            if std::mem::replace(&mut seen[x.index()], true) {
                continue;
            }
            match self.node(x) {
                Node::Const(_) => {}
                Node::Var(i) => vars.push(i),
                Node::Neg(a) | Node::PowI(a, _) | Node::Call(_, a) => stack.push(a),
                Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) | Node::Pow(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
            }
        }
        vars.sort_unstable();
        vars.dedup();
        vars
    }

    /// Whether a constant that is not finite (a 0/0 or x/0 folded while
    /// substituting, e.g. √(q̇²)'s derivative at q̇ = 0) is part of `id`.
    pub fn has_undefined(&self, id: Id) -> bool {
        let mut seen = vec![false; id.index() + 1];
        let mut stack = vec![id];
        while let Some(x) = stack.pop() {
            if std::mem::replace(&mut seen[x.index()], true) {
                continue;
            }
            match self.node(x) {
                Node::Const(v) if !v.is_finite() => return true,
                Node::Const(_) | Node::Var(_) => {}
                Node::Neg(a) | Node::PowI(a, _) | Node::Call(_, a) => stack.push(a),
                Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) | Node::Pow(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
            }
        }
        false
    }

    /// Whether `id` depends on any variable in `vars`.
    pub fn depends_on_any(&self, id: Id, vars: impl IntoIterator<Item = usize>) -> bool {
        let used = self.variables(id);
        vars.into_iter().any(|v| used.binary_search(&v).is_ok())
    }
}
