//! Sweeps and maps of damped models: ζᵢ and the damped beat period against
//! the Rayleigh closed form ζᵢ = α/(2ωᵢ) + βωᵢ/2, ω_dᵢ = ωᵢ√(1 − ζᵢ²);
//! non-classical cells against the damped analysis of the model set there;
//! the numbering of damped modes when a pair splits into real poles; errors.

mod common;

use beatlab::damping::{DampedAnalysis, DampingClass};
use beatlab::model::Model;
use beatlab::study::{BeatMap, MapData, ParamRange, Quantity, Spacing};
use common::damped::*;
use common::{assert_rel, model_path};
use std::f64::consts::PI;

/// The sweep of `range` over `model` by the facade (the dense solver).
fn sweep_of(
    model: &beatlab::model::Model,
    range: &beatlab::facade::ParamRange,
) -> beatlab::Result<beatlab::facade::SweepResult> {
    beatlab::Study::new(model.clone()).sweep(range, &Default::default())
}

const ALPHA: f64 = 0.8;
const BETA: f64 = 2e-4;

/// The paper's system with Rayleigh damping C = αM + βK.
fn paper_rayleigh() -> Model {
    let paper = std::fs::read_to_string(model_path("paper.toml")).unwrap();
    let text = paper.replacen(
        "[parameters]",
        &format!("rayleigh = {{ alpha = {ALPHA}, beta = {BETA} }}\n[parameters]"),
        1,
    );
    Model::from_toml(&text).unwrap()
}

fn range(model: &Model, spec: &str) -> ParamRange {
    ParamRange::parse(spec, Spacing::Linear, model).unwrap()
}

fn rayleigh_zeta(w: f64) -> f64 {
    ALPHA / (2.0 * w) + BETA * w / 2.0
}

/// The whole map of `q` over c1 × c2, row-major.
fn map(model: &Model, q: Quantity) -> (Vec<f64>, beatlab::study::MapSummary) {
    let m = BeatMap::new(
        model,
        range(model, "c1=500:6000:23"),
        range(model, "c2=800:9000:17"),
        q,
    )
    .unwrap();
    let MapData { summary, values } = MapData::compute(&m).unwrap();
    (values, summary)
}

#[test]
fn sweeps_carry_the_damping_ratios() {
    // Rayleigh with fixed α, β: along a c3 sweep ζᵢ = α/(2ωᵢ) + βωᵢ/2 at every point.
    let model = paper_rayleigh();
    let range = ParamRange::parse("c3=100:20000:9", Spacing::Log, &model).unwrap();
    let sweep = sweep_of(&model, &range).unwrap();
    for p in &sweep.points {
        let d = p.damped.as_ref().unwrap();
        assert_eq!(d.damping, DampingClass::Classical);
        assert_eq!(d.damping_ratios.len(), p.modes.len());
        assert!(d.real_poles_per_s.is_empty());
        for (z, m) in d.damping_ratios.iter().zip(&p.modes) {
            let w = m.omega_rad_s;
            assert_rel(z.unwrap(), rayleigh_zeta(w), 1e-12, "ζ along the sweep");
        }
    }
    // Non-classical: each point equals the damped analysis of the model set there.
    let qc = Model::from_path(&model_path("quarter-car.toml")).unwrap();
    let range = ParamRange::parse("cs=200:3000:4", Spacing::Linear, &qc).unwrap();
    let sweep = sweep_of(&qc, &range).unwrap();
    for p in &sweep.points {
        let mut m = qc.clone();
        m.set_parameter("cs", p.value).unwrap();
        let r = run(m);
        let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
        let got = p.damped.as_ref().unwrap();
        assert_eq!(got.damping_ratios.len(), d.numbered().count());
        for (a, b) in got.damping_ratios.iter().zip(d.numbered()) {
            assert_eq!(*a, b.damping_ratio);
        }
        assert_eq!(got.damped_beat_period_s, d.beat_period_s);
    }
}

#[test]
fn a_pair_that_splits_into_real_poles_leaves_the_numbering() {
    // The quarter car's body mode becomes overdamped as cs grows: its pair
    // of complex poles becomes two real poles, counted apart, and the wheel
    // mode stays damped mode 1 — never shifted into another mode's column.
    let qc = Model::from_path(&model_path("quarter-car.toml")).unwrap();
    let range = ParamRange::parse("cs=500:20000:40", Spacing::Log, &qc).unwrap();
    let sweep = sweep_of(&qc, &range).unwrap();
    let mut split = 0;
    for p in &sweep.points {
        let d = p.damped.as_ref().unwrap();
        let pairs = d.damping_ratios.len();
        assert!(pairs <= 2);
        // 2n poles in all: two per oscillatory pair, one per real pole.
        assert_eq!(
            2 * pairs + d.real_poles_per_s.len(),
            4,
            "at cs = {}",
            p.value
        );
        assert!(d.real_poles_per_s.iter().all(|&r| r < 0.0));
        split += usize::from(pairs < 2);
    }
    assert!(
        split > 0 && split < sweep.points.len(),
        "{split} split points"
    );
}

#[test]
fn maps_of_zeta_are_the_rayleigh_closed_form() {
    let model = paper_rayleigh();
    let (w1, _) = map(&model, Quantity::Omega1);
    let (w2, _) = map(&model, Quantity::Omega2);
    let (z1, s) = map(&model, Quantity::Zeta1);
    let (z2, _) = map(&model, Quantity::Zeta2);
    let (tb, _) = map(&model, Quantity::DampedBeatPeriod);
    assert_eq!((s.quantity, s.unit), (Quantity::Zeta1, "1"));
    assert_eq!(z1.len(), 23 * 17);
    for c in 0..z1.len() {
        assert_rel(z1[c], rayleigh_zeta(w1[c]), 1e-12, "ζ1");
        assert_rel(z2[c], rayleigh_zeta(w2[c]), 1e-12, "ζ2");
        let wd = |w: f64| w * (1.0 - rayleigh_zeta(w).powi(2)).sqrt();
        assert_rel(
            tb[c],
            2.0 * PI / (wd(w2[c]) - wd(w1[c])),
            1e-9,
            "damped T_b",
        );
    }
    // The extremes are found over the damped values.
    let zmin = z1.iter().copied().fold(f64::INFINITY, f64::min);
    assert_eq!(s.min, Some(zmin));
}

#[test]
fn non_classical_map_cells_are_the_damped_analysis_there() {
    let qc = Model::from_path(&model_path("quarter-car.toml")).unwrap();
    let (x, y) = (range(&qc, "cs=300:1500:5"), range(&qc, "ks=10000:30000:4"));
    let m = BeatMap::new(&qc, x.clone(), y.clone(), Quantity::Zeta2).unwrap();
    let mut values = vec![0.0; 20];
    let mut gaps = vec![0.0; 20];
    m.compute_rows(0..4, &mut values, &mut gaps).unwrap();
    for (i, &ks) in y.values().iter().enumerate() {
        for (j, &cs) in x.values().iter().enumerate() {
            let mut at = qc.clone();
            at.set_parameter("cs", cs).unwrap();
            at.set_parameter("ks", ks).unwrap();
            let r = run(at);
            let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
            assert_eq!(d.class, DampingClass::NonClassical);
            let want = d.numbered().nth(1).unwrap().damping_ratio.unwrap();
            assert_eq!(values[i * 5 + j], want, "cs = {cs}, ks = {ks}");
            assert!(gaps[i * 5 + j] > 0.0);
        }
    }
}

#[test]
fn damped_quantities_refuse_what_they_cannot_give() {
    // An undamped model.
    let paper = Model::load("paper").unwrap();
    let e = BeatMap::new(
        &paper,
        range(&paper, "c1=500:600:2"),
        range(&paper, "c2=500:600:2"),
        Quantity::Zeta1,
    )
    .unwrap_err();
    assert!(e.to_string().contains("zeta1 needs a damped model"), "{e}");
    // ζ1 where the body mode is overdamped (split into real poles).
    let qc = Model::from_path(&model_path("quarter-car.toml")).unwrap();
    let m = BeatMap::new(
        &qc,
        range(&qc, "cs=3000:3800:2"),
        range(&qc, "ks=11000:12000:2"),
        Quantity::Zeta1,
    )
    .unwrap();
    let e = m.run(|_| Ok::<(), beatlab::Error>(())).unwrap_err();
    let report = e.report();
    assert!(
        report.starts_with("at cs = 3800 N·s/m, ks = 11000 N/m: "),
        "{report}"
    );
    assert!(
        report.contains("damped mode 1 has no damping ratio"),
        "{report}"
    );
}
