//! Property tests of every parser that reads user text: model files,
//! expressions, quantities with units and parameter ranges. On any input
//! they return `Ok` or an `Err` whose message is non-empty and names the
//! field; they never panic, hang or overflow the stack, and what they
//! return is finite where it must be.
//!
//! `cargo test` runs each property for proptest's default number of cases
//! (256, or `PROPTEST_CASES`). A long run repeats each property with fresh
//! random seeds for `BEATLAB_FUZZ_SECONDS` seconds (see docs/FUZZING.md):
//!
//! ```text
//! BEATLAB_FUZZ_SECONDS=600 nice -n 19 cargo test --release -p beatlab-tests \
//!     --test all fuzz_parsers::expressions -- --test-threads=1
//! ```
//!
//! Inputs that once failed, and tricky ones, are replayed from
//! `tests/corpus/` by [`corpus_replays`].

use beatlab::expr::Expr;
use beatlab::model::Model;
use beatlab::study::{ParamRange, Spacing};
use beatlab::units::parse_quantity;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestError, TestRunner};
use std::fmt::Debug;
use std::time::{Duration, Instant};

/// No single case may take longer than this (a hang shows as a failure).
const CASE_LIMIT: Duration = Duration::from_secs(2);

/// Runs `test` on values of `strategy`: once with the default config, or
/// again and again with fresh seeds for `BEATLAB_FUZZ_SECONDS` seconds.
fn run<S>(name: &str, strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>)
where
    S: Strategy,
    S::Value: Debug,
{
    let seconds: Option<u64> = std::env::var("BEATLAB_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok());
    let timed = |v: S::Value| {
        let t = Instant::now();
        let r = test(v);
        prop_assert!(t.elapsed() < CASE_LIMIT, "took {:?}", t.elapsed());
        r
    };
    let Some(seconds) = seconds else {
        report(
            name,
            TestRunner::new(Config::default()).run(&strategy, timed),
        );
        return;
    };
    let end = Instant::now() + Duration::from_secs(seconds);
    let (mut rounds, mut cases) = (0u64, 0u64);
    while Instant::now() < end {
        let config = Config {
            cases: 2000,
            failure_persistence: None,
            ..Config::default()
        };
        report(name, TestRunner::new(config).run(&strategy, timed));
        rounds += 1;
        cases += 2000;
    }
    eprintln!("{name}: {cases} cases in {rounds} rounds, {seconds} s, no failure");
}

fn report<V: Debug>(name: &str, r: Result<(), TestError<V>>) {
    if let Err(e) = r {
        panic!("{name}: {e}");
    }
}

/// The error's whole chain, checked non-empty and naming `field`.
fn check_err(e: &beatlab::Error, field: &str) -> Result<(), TestCaseError> {
    let msg = e.report();
    prop_assert!(!msg.trim().is_empty(), "empty message");
    prop_assert!(
        msg.contains(field),
        "message does not name {field:?}: {msg}"
    );
    Ok(())
}

// ---------------------------------------------------------------- expressions

const NAMES: &[&str] = &["x", "y", "m3"];
const VALUES: &[f64] = &[3.0, -0.5, 8.0];

/// The expression parser on any text over its alphabet.
fn expression_prop(text: &str) -> Result<(), TestCaseError> {
    match Expr::parse("fld", text, NAMES) {
        Ok(e) => {
            let _ = e.eval(VALUES); // may be NaN or inf (e.g. 1/0): never a panic
        }
        Err(e) => check_err(&e, "fld")?,
    }
    Ok(())
}

/// A random expression tree with its direct value.
#[derive(Debug, Clone)]
enum Tree {
    Num(f64),
    Var(usize),
    Neg(Box<Tree>),
    Bin(char, Box<Tree>, Box<Tree>),
    Call(&'static str, Box<Tree>),
}

fn tree() -> impl Strategy<Value = Tree> {
    let leaf = prop_oneof![
        prop_oneof![
            Just(0.0),
            Just(0.5),
            Just(1.0),
            Just(2.0),
            Just(3.0),
            0.0..100.0f64
        ]
        .prop_map(Tree::Num),
        (0..NAMES.len()).prop_map(Tree::Var),
    ];
    leaf.prop_recursive(6, 48, 2, |inner| {
        prop_oneof![
            inner.clone().prop_map(|a| Tree::Neg(Box::new(a))),
            (
                prop::sample::select(vec!['+', '-', '*', '/', '^']),
                inner.clone(),
                inner.clone()
            )
                .prop_map(|(op, a, b)| Tree::Bin(op, Box::new(a), Box::new(b))),
            (
                prop::sample::select(vec!["sqrt", "abs", "exp", "sin", "cos"]),
                inner
            )
                .prop_map(|(f, a)| Tree::Call(f, Box::new(a))),
        ]
    })
}

/// The value by the rules of mathematics (the same floating-point steps
/// as the library, so the comparison is exact).
fn value(t: &Tree) -> f64 {
    match t {
        Tree::Num(v) => *v,
        Tree::Var(i) => VALUES[*i],
        Tree::Neg(a) => -value(a),
        Tree::Call(f, a) => {
            let x = value(a);
            match *f {
                "sqrt" => x.sqrt(),
                "abs" => x.abs(),
                "exp" => x.exp(),
                "sin" => x.sin(),
                _ => x.cos(),
            }
        }
        Tree::Bin(op, a, b) => {
            let (x, y) = (value(a), value(b));
            match op {
                '+' => x + y,
                '-' => x - y,
                '*' => x * y,
                '/' => x / y,
                _ if y == y.trunc() && y.abs() <= 64.0 => x.powi(y as i32),
                _ => x.powf(y),
            }
        }
    }
}

/// The text with the fewest parentheses the grammar allows, and its
/// precedence (1 sum, 2 term, 3 unary, 4 power, 5 atom): `-x^2` is
/// written bare and must read as −(x²).
fn render(t: &Tree) -> (String, u8) {
    let at_least = |t: &Tree, p: u8| {
        let (s, q) = render(t);
        if q >= p {
            s
        } else {
            format!("({s})")
        }
    };
    match t {
        Tree::Num(v) => (format!("{v}"), 5),
        Tree::Var(i) => (NAMES[*i].to_string(), 5),
        Tree::Call(f, a) => (format!("{f}({})", render(a).0), 5),
        Tree::Neg(a) => (format!("-{}", at_least(a, 3)), 3),
        Tree::Bin('^', a, b) => (format!("{}^{}", at_least(a, 5), at_least(b, 3)), 4),
        Tree::Bin(op @ ('*' | '/'), a, b) => {
            (format!("{} {op} {}", at_least(a, 2), at_least(b, 3)), 2)
        }
        Tree::Bin(op, a, b) => (format!("{} {op} {}", at_least(a, 1), at_least(b, 2)), 1),
    }
}

fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

#[test]
fn expressions_over_their_alphabet() {
    run(
        "expressions_over_their_alphabet",
        "[0-9a-z_.()+*/^ eE-]{0,40}|(sqrt|pi|x|m3|[-+*/^()]|[0-9.eE]{1,6}| ){0,30}",
        |text| expression_prop(&text),
    );
}

#[test]
fn expressions_any_text() {
    run("expressions_any_text", any::<String>(), |text| {
        expression_prop(&text)
    });
}

#[test]
fn expressions_evaluate_as_mathematics() {
    run("expressions_evaluate_as_mathematics", tree(), |t| {
        let (text, _) = render(&t);
        let e = Expr::parse("fld", &text, NAMES)
            .map_err(|e| TestCaseError::fail(format!("{text}: {}", e.report())))?;
        let (got, want) = (e.eval(VALUES), value(&t));
        prop_assert!(same(got, want), "{text}: {got} ≠ {want}");
        Ok(())
    });
}

// ------------------------------------------------------------------ quantities

/// (symbol, SI factor) of a few known units.
const UNITS: &[(&str, f64)] = &[
    ("kg", 1.0),
    ("g", 1e-3),
    ("cm", 1e-2),
    ("mm", 1e-3),
    ("ms", 1e-3),
    ("min", 60.0),
    ("kN", 1e3),
    ("kHz", 1e3),
    ("GPa", 1e9),
    ("rad", 1.0),
];

fn quantity_prop(text: &str) -> Result<(), TestCaseError> {
    match parse_quantity("fld", text, None) {
        Ok(q) => prop_assert!(q.si.is_finite(), "{text:?} gave {}", q.si),
        Err(e) => check_err(&e, "fld")?,
    }
    Ok(())
}

#[test]
fn quantities_over_their_alphabet() {
    run(
        "quantities_over_their_alphabet",
        "[-+ ]?[0-9.eE]{0,8}( |inf|nan|NaN)?((kg|g|m|cm|km|s|ms|N|kN|Hz|rad|deg|µm|°|xx|[*/^· ²³]|-?[0-9]{1,4}| )){0,8}",
        |text| quantity_prop(&text),
    );
}

#[test]
fn quantities_any_text() {
    run("quantities_any_text", any::<String>(), |text| {
        quantity_prop(&text)
    });
}

#[test]
fn quantities_round_trip_known_units() {
    let unit = prop::sample::select(UNITS.to_vec());
    run(
        "quantities_round_trip_known_units",
        (-1e6..1e6f64, unit.clone(), unit, 1i32..4),
        |(v, (a, fa), (b, fb), p)| {
            let text = format!("{v} {a}/{b}^{p}");
            let q = parse_quantity("fld", &text, None)
                .map_err(|e| TestCaseError::fail(format!("{text}: {}", e.report())))?;
            let want = v * fa * fb.powi(-p);
            prop_assert!(
                (q.si - want).abs() <= 1e-14 * want.abs(),
                "{text}: {} ≠ {want}",
                q.si
            );
            Ok(())
        },
    );
}

// ---------------------------------------------------------------------- ranges

fn range_prop(model: &Model, text: &str, spacing: Spacing) -> Result<(), TestCaseError> {
    match ParamRange::parse(text, spacing, model) {
        Ok(r) => {
            prop_assert!(r.count() >= 2);
            for i in [0, 1, r.count() / 2, r.count() - 1] {
                prop_assert!(r.value(i).is_finite(), "{text}: value {i} = {}", r.value(i));
            }
        }
        Err(e) => {
            let name = text.split_once('=').map_or("", |(n, _)| n.trim());
            check_err(&e, if name.is_empty() { "" } else { name })?;
        }
    }
    Ok(())
}

#[test]
fn ranges_over_their_alphabet() {
    let model = Model::load("paper").unwrap();
    let end = "[-+ ]?[0-9.eE]{0,6}( ?(N/cm|kg|N/m|m|s|xx))?|-?1e30[0-9]|inf|nan|";
    let text = (
        "(c1|c3|m1|R|cc| c1 |)",
        "=?",
        end,
        ":?",
        end,
        ":?",
        "[0-9 ]{0,8}|-1|18446744073709551616",
        "(:[0-9]{0,3})?",
    )
        .prop_map(|t| format!("{}{}{}{}{}{}{}{}", t.0, t.1, t.2, t.3, t.4, t.5, t.6, t.7));
    let spacing = prop_oneof![Just(Spacing::Linear), Just(Spacing::Log)];
    run("ranges_over_their_alphabet", (text, spacing), |(t, s)| {
        range_prop(&model, &t, s)
    });
}

#[test]
fn ranges_any_text() {
    let model = Model::load("paper").unwrap();
    run("ranges_any_text", any::<String>(), |t| {
        range_prop(&model, &t, Spacing::Linear)
    });
}

// ------------------------------------------------------------------ model files

/// The model parser on `text`: `Ok`, whose assembly is `Ok` with finite
/// matrices or a named error, or a named error.
fn model_prop(text: &str) -> Result<(), TestCaseError> {
    match Model::from_toml(text) {
        Ok(m) => match m.assemble() {
            Ok(s) => {
                let n = m.dof();
                for i in 0..n {
                    for j in 0..n {
                        prop_assert!(
                            s.mass_matrix[(i, j)].is_finite()
                                && s.stiffness_matrix[(i, j)].is_finite()
                        );
                    }
                }
            }
            Err(e) => check_err(&e, "")?,
        },
        Err(e) => check_err(&e, "")?,
    }
    Ok(())
}

const GOOD: &str = r#"name = "t"
coordinates = ["x1", "x2"]
[parameters]
m1 = "2 kg"
m2 = 3
k = "1 kN/m"
[[inertia]]
value = "m1"
velocity = { x1 = 1 }
[[inertia]]
value = "m2*1"
velocity = { x2 = "1/2" }
[[spring]]
value = "k"
stretch = { x1 = 1, x2 = -1 }
mass_matrix = [[1, 0], [0, "m1"]]
"#;

/// GOOD with a few bytes replaced, inserted or deleted.
fn mutated() -> impl Strategy<Value = String> {
    let edit = (
        0..GOOD.len(),
        0usize..3,
        "[\\[\\]{}\"'=,.#\n a-z0-9_+*/^()-]{0,4}|\u{0}|\u{feff}|é",
    );
    prop::collection::vec(edit, 1..6).prop_map(|edits| {
        let mut s = GOOD.as_bytes().to_vec();
        for (at, del, ins) in edits {
            let at = at.min(s.len());
            let del = del.min(s.len() - at);
            s.splice(at..at + del, ins.bytes());
        }
        String::from_utf8_lossy(&s).into_owned()
    })
}

/// A structured random model: random coordinates, parameters (numbers,
/// quantities, junk) and elements with random expressions.
fn random_model() -> impl Strategy<Value = String> {
    let value = prop_oneof![
        "[0-9]{1,4}(\\.[0-9]{1,3})?",
        "\"[0-9]{1,3} (kg|g|N/m|N/cm|m|cm|rad|xx)\"",
        "\"[-0-9.e]{0,6}\"",
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("\"1e308 km\"".to_string()),
        Just("true".to_string()),
        Just("[1, 2]".to_string()),
    ];
    let expr = "[pqrx1+*/^()0-9. -]{1,12}|p|q|r|1|p\\*q";
    let coords = prop::collection::vec("x[1-4]|y", 1..4);
    let params = prop::collection::vec(("[pqr]|x1|pi|1a", value), 0..4);
    let elems = prop::collection::vec(
        (
            prop::bool::ANY,
            expr,
            prop::collection::vec(("x[1-4]|y|z", expr), 0..3),
        ),
        0..5,
    );
    (coords, params, elems, prop::bool::ANY).prop_map(|(coords, params, elems, named)| {
        let mut s = String::new();
        if named {
            s.push_str("name = \"r\"\n");
        }
        let c: Vec<String> = coords.iter().map(|c| format!("\"{c}\"")).collect();
        s.push_str(&format!("coordinates = [{}]\n[parameters]\n", c.join(", ")));
        for (k, v) in params {
            s.push_str(&format!("{k} = {v}\n"));
        }
        for (inertia, value, map) in elems {
            let (head, key) = if inertia {
                ("inertia", "velocity")
            } else {
                ("spring", "stretch")
            };
            let m: Vec<String> = map.iter().map(|(c, e)| format!("{c} = \"{e}\"")).collect();
            s.push_str(&format!(
                "[[{head}]]\nvalue = \"{value}\"\n{key} = {{ {} }}\n",
                m.join(", ")
            ));
        }
        s
    })
}

#[test]
fn model_files_toml_ish_text() {
    run(
        "model_files_toml_ish_text",
        "([\\[\\]{}\"'=,.#\n a-z0-9_+*/^()-]|name|coordinates|inertia|spring|value|\"\"\"){0,80}",
        |text| model_prop(&text),
    );
}

#[test]
fn model_files_mutated() {
    run("model_files_mutated", mutated(), |text| model_prop(&text));
}

#[test]
fn model_files_structured() {
    run("model_files_structured", random_model(), |text| {
        model_prop(&text)
    });
}

// ---------------------------------------------------------------------- corpus

/// Every file in `tests/corpus/`: `expressions.txt`, `quantities.txt` and
/// `ranges.txt` hold one input a line (`\n` written as `\\n`); each
/// `models/*.toml` is one model text. Each must keep the properties above.
#[test]
fn corpus_replays() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let lines = |name: &str| -> Vec<String> {
        std::fs::read_to_string(dir.join(name))
            .unwrap()
            .lines()
            .map(|l| l.replace("\\n", "\n"))
            .collect()
    };
    let paper = Model::load("paper").unwrap();
    let mut n = 0;
    for l in lines("expressions.txt") {
        expression_prop(&l).unwrap_or_else(|e| panic!("{l:?}: {e}"));
        n += 1;
    }
    for l in lines("quantities.txt") {
        quantity_prop(&l).unwrap_or_else(|e| panic!("{l:?}: {e}"));
        n += 1;
    }
    for l in lines("ranges.txt") {
        for s in [Spacing::Linear, Spacing::Log] {
            range_prop(&paper, &l, s).unwrap_or_else(|e| panic!("{l:?}: {e}"));
        }
        n += 1;
    }
    let mut files: Vec<_> = std::fs::read_dir(dir.join("models"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    for f in files {
        let text = String::from_utf8_lossy(&std::fs::read(&f).unwrap()).into_owned();
        model_prop(&text).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        n += 1;
    }
    assert!(n >= 40, "corpus has only {n} inputs");
}
