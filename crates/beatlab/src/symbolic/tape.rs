//! A compiled straight-line program: the nodes some outputs need, in
//! topological order, evaluated in one pass over a work array.
//!
//! Instruction k writes register k; its operands are earlier registers, so
//! evaluation is a single forward loop with no recursion, no lookups and no
//! allocation (the [`Work`] array is made once by [`Tape::work`], which
//! also stores the constants: they come first and are not re-evaluated).
//!
//! [`Tape::magnitudes`] evaluates, beside each value, the *magnitude of its
//! terms*: |c| for a constant, |vᵢ| for a variable, m(a) + m(b) for a ± b,
//! m(a)·m(b) for a·b, m(a)/|b| for a/b, m(a)ᵏ for aᵏ with k > 0, and for a
//! function 1 if it is bounded by 1 (sin, cos, tanh) and |f(a)| otherwise.
//! A value that is the cancellation of large terms (k·x − m·g at a spring's
//! static deflection) has a magnitude much larger than itself; a bounded
//! factor counts at its bound, so m·g·L·sin θ has magnitude m·g·L at any θ.
//! It is the scale against which a residual is judged "zero"
//! ([`crate::rules::equilibrium_tolerance`]).

use super::{Func, Graph, Id, Node};

#[derive(Debug, Clone, Copy, PartialEq)]
enum Instr {
    Const(f64),
    Var(usize),
    Add(usize, usize),
    Mul(usize, usize),
    Neg(usize),
    Div(usize, usize),
    PowI(usize, i32),
    Pow(usize, usize),
    Call(Func, usize),
}

/// Outputs of a [`Graph`] compiled for repeated evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Tape {
    /// The constants first (registers `0..constants`), then the operations.
    code: Vec<Instr>,
    /// How many leading instructions are constants: [`Tape::work`] stores
    /// them once, and [`Tape::eval`] starts after them.
    constants: usize,
    outputs: Vec<usize>,
    inputs: usize,
}

/// The registers of one evaluation of a [`Tape`].
#[derive(Debug, Clone, PartialEq)]
pub struct Work {
    values: Vec<f64>,
    magnitudes: Vec<f64>,
}

impl Tape {
    /// Compiles `outputs` of `graph` (only the nodes they need).
    pub fn compile(graph: &Graph, outputs: &[Id]) -> Self {
        let top = outputs.iter().map(|o| o.index() + 1).max().unwrap_or(0);
        let mut needed = vec![false; top];
        let mut stack: Vec<Id> = outputs.to_vec();
        while let Some(x) = stack.pop() {
            if std::mem::replace(&mut needed[x.index()], true) {
                continue;
            }
            match graph.node(x) {
                Node::Const(_) | Node::Var(_) => {}
                Node::Neg(a) | Node::PowI(a, _) | Node::Call(_, a) => stack.push(a),
                Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) | Node::Pow(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
            }
        }
        let mut register = vec![usize::MAX; top];
        let mut code = Vec::new();
        let mut inputs = 0;
        let used: Vec<usize> = (0..top).filter(|&i| needed[i]).collect();
        let is_const = |i: usize| matches!(graph.node(Id(i as u32)), Node::Const(_));
        for &i in used.iter().filter(|&&i| is_const(i)) {
            if let Node::Const(v) = graph.node(Id(i as u32)) {
                register[i] = code.len();
                code.push(Instr::Const(v));
            }
        }
        let constants = code.len();
        for &i in used.iter().filter(|&&i| !is_const(i)) {
            let r = |id: Id| register[id.index()];
            let ins = match graph.node(Id(i as u32)) {
                Node::Const(v) => Instr::Const(v),
                Node::Var(v) => {
                    inputs = inputs.max(v + 1);
                    Instr::Var(v)
                }
                Node::Add(a, b) => Instr::Add(r(a), r(b)),
                Node::Mul(a, b) => Instr::Mul(r(a), r(b)),
                Node::Neg(a) => Instr::Neg(r(a)),
                Node::Div(a, b) => Instr::Div(r(a), r(b)),
                Node::PowI(a, k) => Instr::PowI(r(a), k),
                Node::Pow(a, b) => Instr::Pow(r(a), r(b)),
                Node::Call(f, a) => Instr::Call(f, r(a)),
            };
            register[i] = code.len();
            code.push(ins);
        }
        let outputs = outputs.iter().map(|o| register[o.index()]).collect();
        Self {
            code,
            constants,
            outputs,
            inputs,
        }
    }

    /// The number of inputs the tape reads (one more than its largest variable).
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs.len()
    }

    /// The number of instructions.
    pub fn len(&self) -> usize {
        self.code.len()
    }

    /// Whether the tape has no instructions (no outputs).
    pub fn is_empty(&self) -> bool {
        self.code.is_empty()
    }

    /// Registers for [`Tape::eval`] and [`Tape::magnitudes`].
    pub fn work(&self) -> Work {
        let mut values = vec![0.0; self.code.len()];
        let mut magnitudes = vec![0.0; self.code.len()];
        for (k, ins) in self.code[..self.constants].iter().enumerate() {
            if let Instr::Const(c) = *ins {
                values[k] = c;
                magnitudes[k] = c.abs();
            }
        }
        Work { values, magnitudes }
    }

    /// Evaluates every output at `inputs` into `out`.
    ///
    /// # Panics
    /// If `inputs` is shorter than [`Tape::inputs`], `out` shorter than
    /// [`Tape::outputs`] or `work` shorter than the tape; `work` must come
    /// from this tape's [`Tape::work`] (it holds the constants).
    pub fn eval(&self, inputs: &[f64], work: &mut Work, out: &mut [f64]) {
        let v = &mut work.values;
        for (k, ins) in self.code.iter().enumerate().skip(self.constants) {
            v[k] = match *ins {
                Instr::Const(c) => c,
                Instr::Var(i) => inputs[i],
                Instr::Add(a, b) => v[a] + v[b],
                Instr::Mul(a, b) => v[a] * v[b],
                Instr::Neg(a) => -v[a],
                Instr::Div(a, b) => v[a] / v[b],
                // x·x and x·x·x round as powi does (the same products).
                Instr::PowI(a, 2) => v[a] * v[a],
                Instr::PowI(a, p) => v[a].powi(p),
                Instr::Pow(a, b) => v[a].powf(v[b]),
                Instr::Call(f, a) => f.apply(v[a]),
            };
        }
        for (o, &r) in out.iter_mut().zip(&self.outputs) {
            *o = v[r];
        }
    }

    /// Evaluates every output and the magnitude of its terms (module
    /// documentation) into `values` and `magnitudes`.
    ///
    /// # Panics
    /// As [`Tape::eval`].
    pub fn magnitudes(
        &self,
        inputs: &[f64],
        work: &mut Work,
        values: &mut [f64],
        magnitudes: &mut [f64],
    ) {
        self.eval(inputs, work, values);
        let (v, m) = (&work.values, &mut work.magnitudes);
        for (k, ins) in self.code.iter().enumerate().skip(self.constants) {
            m[k] = match *ins {
                Instr::Const(_) | Instr::Var(_) => v[k].abs(),
                Instr::Add(a, b) => m[a] + m[b],
                Instr::Mul(a, b) => m[a] * m[b],
                Instr::Neg(a) => m[a],
                Instr::Div(a, b) => m[a] / v[b].abs(),
                Instr::PowI(a, p) if p > 0 => m[a].powi(p),
                Instr::Call(f, _) if f.bounded_by_one() => 1.0,
                Instr::PowI(..) | Instr::Pow(..) | Instr::Call(..) => v[k].abs(),
            };
        }
        for (o, &r) in magnitudes.iter_mut().zip(&self.outputs) {
            *o = m[r];
        }
    }
}
