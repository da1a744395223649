//! Moved from `crates/beatlab/src/facade/sweep/stream.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! The streamed sweep against the whole one ([`Study::sweep`], the dense
//! modal solver): the same columns within the pencils' error bound, the
//! same veering and crossings, chunks that do not change a bit, and a
//! 10⁶-point sweep in chunks of bounded size.

use beatlab::__internals::facade::sweep::stream::*;
use beatlab::__internals::facade::sweep::DampedPoint;
use beatlab::__internals::facade::sweep::SweepOptions;
use beatlab::error::ModelError;
use beatlab::facade::Study;
use beatlab::facade::SweepResult;
use beatlab::linalg::small::extreme_eigenvalues;
use beatlab::model::Model;
use beatlab::rules::zero_eigenvalue_tolerance;
use beatlab::study::range::ParamRange;
use beatlab::study::range::Spacing;
use beatlab::Result;

fn load(name: &str) -> Model {
    if name.ends_with(".toml") {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");
        Model::load(&format!("{dir}{name}")).unwrap()
    } else {
        Model::load(name).unwrap()
    }
}

/// Every chunk's columns, concatenated.
#[derive(Debug, Default, PartialEq)]
struct Columns {
    values: Vec<f64>,
    omega: Vec<f64>,
    frequency: Vec<f64>,
    beat: Vec<Option<f64>>,
    degenerate: Vec<bool>,
    damped: Vec<DampedPoint>,
    chunks: usize,
}

fn streamed(study: &Study, range: &ParamRange, chunk: usize) -> (Columns, SweepSummary) {
    let plan = study.sweep_plan(range, &SweepOptions::default()).unwrap();
    let mut c = Columns::default();
    let summary = plan
        .run(chunk, |k: SweepChunk<'_>| -> Result<()> {
            assert_eq!(k.points.start, c.values.len());
            assert!(k.values.len() <= chunk && k.points.len() == k.values.len());
            c.values.extend_from_slice(k.values);
            c.omega.extend_from_slice(k.omega_rad_s);
            c.frequency.extend_from_slice(k.frequency_hz);
            c.beat.extend_from_slice(k.beat_period_s);
            c.degenerate.extend_from_slice(k.degenerate);
            c.damped.extend_from_slice(k.damped);
            c.chunks += 1;
            Ok(())
        })
        .unwrap();
    (c, summary)
}

/// τ₀ = 64·n·ε·‖K‖_F/λ_min(M) at `value`: the bound of both solvers'
/// eigenvalue error on these pencils (backward stable reductions by the
/// Cholesky factor of M; ε‖K‖‖M⁻¹‖ is the pencil's absolute condition).
fn eigenvalue_bound(model: &Model, range: &ParamRange, value: f64) -> f64 {
    let mut params = model.parameter_values();
    params[range.index()] = value;
    let (m, k) = model.assemble_with(&params).unwrap();
    let n = model.dof();
    let mut a = m.as_slice().to_vec();
    let mut ev = vec![0.0; n];
    let (lo, _) = extreme_eigenvalues(&mut a, n, &mut ev).unwrap();
    let knorm = k.as_slice().iter().map(|v| v * v).sum::<f64>().sqrt();
    zero_eigenvalue_tolerance(n, knorm, lo)
}

const CASES: [(&str, &str); 9] = [
    ("paper", "c3=1000:20000:101"),
    ("paper", "m3=1:40:61"),
    ("chain", "k=50:200:41"),
    ("free-pair", "k=600:2400:21"),
    ("three-mass.toml", "k2=250:1000:81"),
    ("three-mass.toml", "m2=1:4:41"),
    ("double-pendulum.toml", "L2=0.5:2:41"),
    ("paper-damped.toml", "c3=1000:20000:21"),
    ("quarter-car.toml", "ks=8000:32000:21"),
];

#[test]
fn the_streamed_columns_are_the_dense_solvers_within_its_error_bound() {
    for (name, text) in CASES {
        let model = load(name);
        let range = ParamRange::parse(text, Spacing::Linear, &model).unwrap();
        let study = Study::new(model.clone());
        let whole: SweepResult = study.sweep(&range, &SweepOptions::default()).unwrap();
        let (c, _) = streamed(&study, &range, CHUNK_POINTS);
        let n = model.dof();
        assert_eq!(c.values, whole.values, "{name}");
        for (k, p) in whole.points.iter().enumerate() {
            let tol = eigenvalue_bound(&model, &range, p.value);
            for (j, m) in p.modes.iter().enumerate() {
                let w = c.omega[k * n + j];
                assert!(
                    (w * w - m.eigenvalue).abs() <= tol,
                    "{name} at {}: λ{} {} vs {} (τ₀ {tol})",
                    p.value,
                    j + 1,
                    w * w,
                    m.eigenvalue
                );
                assert_eq!(c.frequency[k * n + j], w / (2.0 * std::f64::consts::PI));
            }
            assert_eq!(c.degenerate[k], p.degenerate, "{name} at {}", p.value);
            match (c.beat[k], p.beat_period_s) {
                (Some(a), Some(b)) => {
                    // T_b = 2π/Δω: |ΔT_b|/T_b ≤ |Δ(λ₂ − λ₁)|/(λ₂ − λ₁) + rounding.
                    let gap = p.modes[1].eigenvalue - p.modes[0].eigenvalue;
                    let bound = 2.0 * tol / gap + 16.0 * f64::EPSILON;
                    assert!((a / b - 1.0).abs() <= bound, "{name} at {}", p.value);
                }
                (a, b) => assert_eq!(a, b, "{name} at {}", p.value),
            }
            // Damped models run the dense sweep's own analyses.
            assert_eq!(c.damped.get(k), p.damped.as_ref(), "{name}");
        }
    }
}

#[test]
fn the_streamed_veering_and_crossings_are_the_dense_sweeps() {
    for (name, text) in CASES {
        let model = load(name);
        let range = ParamRange::parse(text, Spacing::Linear, &model).unwrap();
        let study = Study::new(model.clone());
        let whole = study.sweep(&range, &SweepOptions::default()).unwrap();
        let (_, s) = streamed(&study, &range, 7);
        assert_eq!(s.crossings, whole.crossings, "{name}");
        assert_eq!(s.veering.len(), whole.veering.len(), "{name}");
        for (a, b) in s.veering.iter().zip(&whole.veering) {
            // The grid and the refined minimum are the same; the MACs of
            // n = 2 come from the closed-form null vectors.
            assert_eq!(
                (a.modes, a.start_value, a.end_value, a.min_gap_value),
                (b.modes, b.start_value, b.end_value, b.min_gap_value),
                "{name}"
            );
            assert_eq!(
                (a.min_gap_rad_s, a.min_gap_relative),
                (b.min_gap_rad_s, b.min_gap_relative)
            );
            assert!((a.exchange_mac - b.exchange_mac).abs() <= 1e-12, "{name}");
            assert!((a.neighbour_mac_min - b.neighbour_mac_min).abs() <= 1e-12);
        }
        assert_eq!(
            (s.points, s.modes, s.damped),
            (range.count(), model.dof(), model.is_damped())
        );
    }
    // The paper's sweep of c3 veers (modes 1–2), as the dense sweep says.
    let model = load("paper");
    let range = ParamRange::parse("c3=1000:20000:101", Spacing::Linear, &model).unwrap();
    let (_, s) = streamed(&Study::new(model), &range, 10);
    assert_eq!(s.veering.len(), 1);
}

#[test]
fn chunks_change_no_bit() {
    for (name, text) in [
        ("paper", "c3=100:20000:1000"),
        ("three-mass.toml", "k2=250:1000:300"),
    ] {
        let model = load(name);
        let range = ParamRange::parse(text, Spacing::Linear, &model).unwrap();
        let study = Study::new(model);
        let (one, s1) = streamed(&study, &range, CHUNK_POINTS);
        for chunk in [1, 7, BLOCK_POINTS + 3] {
            let (many, s) = streamed(&study, &range, chunk);
            assert_eq!(many.chunks, range.count().div_ceil(chunk));
            assert_eq!(
                Columns {
                    chunks: one.chunks,
                    ..many
                },
                one,
                "{name}, chunks of {chunk}"
            );
            assert_eq!(s, s1);
        }
    }
}

/// 10⁶ points (the streamed limit) in chunks of [`CHUNK_POINTS`]: every
/// point once, in order, and never more than one chunk's columns at a time.
#[test]
fn a_million_points_stream_in_bounded_chunks() {
    let model = load("paper");
    let range = ParamRange::parse(
        &format!("c3=100:20000:{MAX_STREAMED_SWEEP_POINTS}"),
        Spacing::Linear,
        &model,
    )
    .unwrap();
    let study = Study::new(model);
    let plan = study.sweep_plan(&range, &SweepOptions::default()).unwrap();
    let (mut rows, mut chunks, mut largest, mut last) = (0usize, 0usize, 0usize, f64::NEG_INFINITY);
    let summary = plan
        .run(CHUNK_POINTS, |c: SweepChunk<'_>| -> Result<()> {
            assert_eq!(c.points.start, rows);
            assert!(c.values.iter().all(|&v| v > last) || c.values.is_empty());
            last = c.values.last().copied().unwrap_or(last);
            // The columns handed over: at most one chunk's.
            let bytes = std::mem::size_of_val(c.values)
                + std::mem::size_of_val(c.omega_rad_s)
                + std::mem::size_of_val(c.frequency_hz)
                + std::mem::size_of_val(c.beat_period_s)
                + std::mem::size_of_val(c.degenerate);
            largest = largest.max(bytes);
            assert!(c.values.len() <= CHUNK_POINTS);
            rows += c.values.len();
            chunks += 1;
            Ok(())
        })
        .unwrap();
    assert_eq!(rows, 1_000_000);
    assert_eq!(summary.points, 1_000_000);
    assert_eq!(chunks, 1_000_000usize.div_ceil(CHUNK_POINTS));
    // values, 2 ω, 2 f, T_b (16 bytes) and the flag per point.
    assert!(largest <= CHUNK_POINTS * (8 + 4 * 8 + 16 + 1), "{largest}");
    assert_eq!(summary.veering.len(), 1);
    let over = ParamRange::parse("c3=100:20000:1000001", Spacing::Linear, &load("paper"));
    assert!(over.is_err(), "a range axis holds at most 10⁶ points");
}

#[test]
fn the_plan_refuses_the_sparse_solver_and_a_dense_count() {
    let study = Study::new(load("paper"));
    let range = ParamRange::parse("c3=100:2000:3", Spacing::Linear, study.model()).unwrap();
    let field = |o: SweepOptions| match study.sweep_plan(&range, &o) {
        Err(beatlab::Error::Model(ModelError::OutOfRange { field, .. })) => field,
        other => panic!("{other:?}"),
    };
    let sparse = SweepOptions {
        count: Some(1),
        solver: beatlab::facade::SolverChoice::Sparse,
    };
    assert_eq!(field(sparse), "solver");
    let counted = SweepOptions {
        count: Some(1),
        solver: beatlab::facade::SolverChoice::Dense,
    };
    assert_eq!(field(counted), "count");
}

#[test]
fn errors_name_the_point() {
    let study = Study::new(load("paper"));
    let range = ParamRange::parse("m1=1:0:2", Spacing::Linear, study.model()).unwrap();
    let plan = study.sweep_plan(&range, &SweepOptions::default()).unwrap();
    let e = plan
        .run(CHUNK_POINTS, |_| Ok::<(), beatlab::Error>(()))
        .unwrap_err();
    assert_eq!(e.to_string(), "at m1 = 0 kg");
    assert!(matches!(
        e.root(),
        beatlab::Error::Model(ModelError::NonPositiveInertia { .. })
    ));
}
