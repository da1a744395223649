//! Parametric studies: sweeps agree with `modes`, veering and crossings are
//! told apart, coalescence points match their closed form, and the n = 2
//! fast path of maps agrees with the general path.

mod common;

use beatlab::linalg::Matrix;
use beatlab::model::{ElementKind, Model};
use beatlab::study::{BeatMap, MapPath, ParamRange, Quantity, Spacing};
use common::assert_rel;

/// The sweep of `range` over `model` by the facade (the dense solver).
fn sweep_of(
    model: &beatlab::model::Model,
    range: &beatlab::facade::ParamRange,
) -> beatlab::Result<beatlab::facade::SweepResult> {
    beatlab::Study::new(model.clone()).sweep(range, &Default::default())
}

fn range(model: &Model, text: &str) -> ParamRange {
    ParamRange::parse(text, Spacing::Linear, model).unwrap()
}

fn paper_with_c3(c3: f64) -> Model {
    let mut m = Model::load("paper").unwrap();
    m.set_parameter("c3", c3).unwrap();
    m
}

/// Two unit masses on springs ka, kb to the ground, coupled by kc.
fn pair(kc: &str) -> Model {
    scaled_pair(["1", "1"], ["100", "400", kc])
}

/// Masses m1, m2 (kg) on springs ka, kb (N/m) to the ground, coupled by kc;
/// every value is a model parameter of that name.
fn scaled_pair(m: [&str; 2], k: [&str; 3]) -> Model {
    let mut model = Model::new("pair", &["x1", "x2"]).unwrap();
    for (name, value) in ["m1", "m2", "ka", "kb", "kc"]
        .into_iter()
        .zip(m.into_iter().chain(k))
    {
        model = model.with_parameter(name, value).unwrap();
    }
    model
        .with_element(ElementKind::Inertia, "m1", "m1", &[("x1", "1")])
        .unwrap()
        .with_element(ElementKind::Inertia, "m2", "m2", &[("x2", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "ka", "ka", &[("x1", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "kb", "kb", &[("x2", "1")])
        .unwrap()
        .with_element(
            ElementKind::Spring,
            "kc",
            "kc",
            &[("x1", "1"), ("x2", "-1")],
        )
        .unwrap()
}

/// ((ω₂ − ω₁)/ω₂)² of a 2-DOF model at parameters `at`, in closed form from
/// Eq. (11) ([`common::eq11`]) with M and K scaled to unit size first (the
/// relative gap does not change under M → αM, K → βK, and λ ≈ 1e±160 would
/// overflow B²): (ω₂ − ω₁)/ω₂ = (λ₂ − λ₁)/(ω₂(ω₁ + ω₂)).
fn squared_gap_closed_form(model: &Model, at: [(&str, f64); 2]) -> f64 {
    let mut m = model.clone();
    for (p, v) in at {
        m.set_parameter(p, v).unwrap();
    }
    let s = m.assemble().unwrap();
    let scaled = |a: &Matrix| {
        let top = a.max_abs();
        Matrix::from_rows(
            &a.to_rows()
                .iter()
                .map(|r| r.iter().map(|v| v / top).collect())
                .collect::<Vec<_>>(),
        )
    };
    let ([l1, l2], diff) = common::eq11(&scaled(&s.mass_matrix), &scaled(&s.stiffness_matrix));
    let (w1, w2) = (l1.max(0.0).sqrt(), l2.sqrt());
    let g = diff / (w2 * (w1 + w2));
    g * g
}

/// Asserts a map's squared relative gap against the closed form: to 1e-12
/// relative, or where the gap is small to the absolute accuracy δ ≈ 64ε of
/// a gap formed from two eigenvalues, i.e. |g − g_ref| ≤ 2·√g_ref·δ.
#[track_caller]
fn assert_squared_gap(got: f64, want: f64, what: &str) {
    let tol = (1e-12 * want).max(2.0 * want.sqrt() * 64.0 * f64::EPSILON);
    assert!(
        (got - want).abs() <= tol,
        "{what}: squared gap {got:e} vs closed form {want:e} (tolerance {tol:e})"
    );
}

#[test]
fn sweep_points_equal_modes_at_the_same_value() {
    let model = Model::load("paper").unwrap();
    let r = ParamRange::parse("c3=1 N/cm:1000 N/cm:37", Spacing::Log, &model).unwrap();
    let sweep = sweep_of(&model, &r).unwrap();
    assert_eq!(sweep.points.len(), 37);
    assert_eq!(sweep.unit, "N/m");
    for p in sweep.points.iter().step_by(6) {
        let mut m = model.clone();
        m.set_parameter("c3", p.value).unwrap();
        let modes = beatlab::Study::new(m.clone())
            .modes(&Default::default())
            .unwrap();
        for (a, b) in p.modes.iter().zip(&modes.modes) {
            assert_rel(a.omega_rad_s, b.omega_rad_s, 1e-12, "ω");
            assert_rel(a.eigenvalue, b.eigenvalue, 1e-12, "k²");
            for (x, y) in a.shape_unit.iter().zip(&b.shape_unit) {
                assert!((x - y).abs() <= 1e-12, "shape {x} vs {y}");
            }
        }
        assert_rel(
            p.beat_period_s.unwrap(),
            modes.beat_period_s.unwrap(),
            1e-12,
            "T_b",
        );
    }
    // The paper's system veers in c3 (no true crossing): below ~1.6e4 N/m
    // mode 2 barely stretches c3 (x1 + x2/2 ≈ 0) and ω1 rises towards it;
    // above, the roles swap. A dense numpy/scipy scan (20001 log points)
    // puts the smallest k² gap at c3 ≈ 15834 N/m, ω2 − ω1 = 1.1501 rad/s.
    assert!(sweep.crossings.is_empty(), "{:?}", sweep.crossings);
    assert_eq!(sweep.veering.len(), 1, "{:?}", sweep.veering);
    let v = &sweep.veering[0];
    assert_rel(
        v.min_gap_value,
        15834.3,
        1e-3,
        "veering of the paper's system",
    );
    assert_rel(v.min_gap_rad_s, 1.1501, 1e-3, "its smallest gap");
    assert!(v.start_value < v.min_gap_value && v.min_gap_value < v.end_value);
}

#[test]
fn a_weakly_coupled_pair_veers_where_the_uncoupled_frequencies_cross() {
    // ka swept through kb = 400 N/m; kc = 4 N/m couples weakly. The gap of
    // k² is √((ka − kb)² + 4kc²): smallest, 2kc, at ka = kb.
    let model = pair("4");
    let r = range(&model, "ka=200:600:81");
    let sweep = sweep_of(&model, &r).unwrap();
    assert!(sweep.crossings.is_empty(), "{:?}", sweep.crossings);
    assert_eq!(sweep.veering.len(), 1, "{:?}", sweep.veering);
    let v = &sweep.veering[0];
    assert_eq!(v.modes, [1, 2]);
    assert!(v.start_value < 400.0 && v.end_value > 400.0, "{v:?}");
    assert!(v.end_value - v.start_value < 100.0, "{v:?}");
    assert_rel(v.min_gap_value, 400.0, 1e-6, "veering centre");
    let (lo, hi) = (20.0, (408.0f64).sqrt());
    assert_rel(v.min_gap_rad_s, hi - lo, 1e-9, "smallest gap");
    assert!(v.exchange_mac > 0.9, "{v:?}");
    // Stronger coupling: the shapes do not exchange within the sweep.
    let strong = sweep_of(&pair("150"), &range(&pair("150"), "ka=350:450:21")).unwrap();
    assert!(strong.veering.is_empty(), "{:?}", strong.veering);
}

#[test]
fn an_uncoupled_pair_truly_crosses() {
    let model = pair("0");
    let sweep = sweep_of(&model, &range(&model, "ka=200:600:80")).unwrap();
    assert!(sweep.veering.is_empty(), "{:?}", sweep.veering);
    assert_eq!(sweep.crossings.len(), 1, "{:?}", sweep.crossings);
    let c = &sweep.crossings[0];
    assert_rel(c.value, 400.0, 1e-9, "crossing");
    assert_rel(c.omega_rad_s, 20.0, 1e-9, "ω at the crossing");
}

#[test]
fn coalescence_of_the_paper_system_is_at_c3_over_6_and_c3_over_4() {
    // K = λM with M = [[14, 6], [6, 6]]: c3/2 = 6λ, c1 + c3 = 14λ, c2 + c3/4 = 6λ,
    // so λ = c3/12, c1 = c3/6, c2 = c3/4.
    for (c3, domain) in [
        (3000.0, ("c1=100:8000:157", "c2=100:8000:211")),
        (1200.0, ("c1=20:4000:90", "c2=10:900:70")),
    ] {
        let model = paper_with_c3(c3);
        let map = BeatMap::new(
            &model,
            range(&model, domain.0),
            range(&model, domain.1),
            Quantity::BeatPeriod,
        )
        .unwrap();
        assert_eq!(map.path(), MapPath::ClosedForm2Dof);
        let s = map.run(|_| Ok::<(), beatlab::Error>(())).unwrap();
        assert_eq!(s.coalescence.len(), 1, "{:?}", s.coalescence);
        let c = s.coalescence[0];
        assert_rel(c.x, c3 / 6.0, 1e-9, "c1 at coalescence");
        assert_rel(c.y, c3 / 4.0, 1e-9, "c2 at coalescence");
        assert_rel(
            c.omega_rad_s,
            (c3 / 12.0f64).sqrt(),
            1e-9,
            "ω at coalescence",
        );
        assert!(c.gap_relative <= 1e-9);
    }
    // Outside the domain: none.
    let model = paper_with_c3(3000.0);
    let map = BeatMap::new(
        &model,
        range(&model, "c1=1000:8000:50"),
        range(&model, "c2=100:8000:50"),
        Quantity::BeatPeriod,
    )
    .unwrap();
    assert!(map
        .run(|_| Ok::<(), beatlab::Error>(()))
        .unwrap()
        .coalescence
        .is_empty());
}

#[test]
fn coalescence_on_the_general_path_of_a_three_dof_model() {
    // The paper's system plus a decoupled, much stiffer third oscillator:
    // ω₁ = ω₂ still at (c1, c2) = (c3/6, c3/4), now found through the
    // projected pencil (n = 3).
    let text = include_str!("../../../models/paper.toml").to_string()
        + "\n[[inertia]]\nvalue = 1\nvelocity = { x3 = 1 }\n[[spring]]\nvalue = 1e6\nstretch = { x3 = 1 }\n";
    let text = text.replace(
        "coordinates = [\"x1\", \"x2\"]",
        "coordinates = [\"x1\", \"x2\", \"x3\"]",
    );
    let model = Model::from_toml(&text).unwrap();
    let map = BeatMap::new(
        &model,
        range(&model, "c1=100:3000:60"),
        range(&model, "c2=100:3000:70"),
        Quantity::Omega1,
    )
    .unwrap();
    assert_eq!(map.path(), MapPath::General);
    let s = map.run(|_| Ok::<(), beatlab::Error>(())).unwrap();
    assert_eq!(s.coalescence.len(), 1, "{:?}", s.coalescence);
    assert_rel(s.coalescence[0].x, 500.0, 1e-9, "c1");
    assert_rel(s.coalescence[0].y, 750.0, 1e-9, "c2");
}

#[test]
fn closed_form_and_general_path_agree() {
    for (name, xs, ys) in [
        ("paper", "c1=100:8000:120", "c2=100:8000:130"),
        ("paper", "m1=0.5:20:40", "R=0.05:2:50"),
        ("pendulums", "k=1:500:60", "L=0.2:3:40"),
    ] {
        let model = Model::load(name).unwrap();
        for q in Quantity::ALL.into_iter().filter(|q| !q.is_damped()) {
            let fast = BeatMap::new(&model, range(&model, xs), range(&model, ys), q).unwrap();
            let general = fast.clone().with_path(MapPath::General);
            let [ny, nx] = fast.shape();
            let (mut a, mut b) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
            let (mut ga, mut gb) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
            fast.compute_rows(0..ny, &mut a, &mut ga).unwrap();
            general.compute_rows(0..ny, &mut b, &mut gb).unwrap();
            // The gaps do not depend on the quantity: checked once.
            if q == Quantity::BeatPeriod {
                let (xr, yr) = fast.ranges();
                for i in 0..ny {
                    for j in 0..nx {
                        let at = [
                            (xr.parameter(), fast.xs()[j]),
                            (yr.parameter(), fast.ys()[i]),
                        ];
                        let want = squared_gap_closed_form(&model, at);
                        let cell = format!("{name} {xs} {ys} cell ({i}, {j})");
                        assert_squared_gap(ga[i * nx + j], want, &format!("fast {cell}"));
                        assert_squared_gap(gb[i * nx + j], want, &format!("general {cell}"));
                    }
                }
            }
            let mut worst = 0.0f64;
            for (x, y) in a.iter().zip(&b) {
                if x != y {
                    worst = worst.max(((x - y) / y).abs());
                }
            }
            assert!(
                worst <= 1e-12,
                "{name} {q:?}: worst relative difference {worst:e}"
            );
        }
    }
}

/// The fast path's reciprocal form overflows (λ ≈ 1e160 rad²/s²) or
/// underflows (λ ≈ 1e-160) its intermediate |Δλ|·Σω·ω₂; such rows must fall
/// back to direct division and still agree with the general path.
#[test]
fn closed_form_at_extreme_eigenvalue_scales_agrees_with_the_general_path() {
    for (mass, k) in [(1e-10, 1e150), (1e10, 1e-150), (1.0, 1.0)] {
        let (m, k2) = (mass.to_string(), (2.0 * mass).to_string());
        let ks = [100.0, 400.0, 30.0].map(|v| (v * k).to_string());
        let model = scaled_pair([&m, &k2], [&ks[0], &ks[1], &ks[2]]);
        let xs = format!("ka={}:{}:7", 50.0 * k, 500.0 * k);
        let ys = format!("kb={}:{}:5", 50.0 * k, 900.0 * k);
        let fast = BeatMap::new(
            &model,
            range(&model, &xs),
            range(&model, &ys),
            Quantity::BeatPeriod,
        )
        .unwrap();
        assert_eq!(fast.path(), MapPath::ClosedForm2Dof);
        let general = fast.clone().with_path(MapPath::General);
        let (mut a, mut b) = (vec![0.0; 35], vec![0.0; 35]);
        let (mut ga, mut gb) = (vec![0.0; 35], vec![0.0; 35]);
        fast.compute_rows(0..5, &mut a, &mut ga).unwrap();
        general.compute_rows(0..5, &mut b, &mut gb).unwrap();
        for (cell, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(
                x.is_finite() && *x > 0.0,
                "mass {mass:e}, k {k:e}: cell {cell} = {x}"
            );
            assert_rel(
                *x,
                *y,
                1e-12,
                &format!("mass {mass:e}, k {k:e}: cell {cell}"),
            );
        }
        let (xr, yr) = fast.ranges();
        for (cell, (x, y)) in ga.iter().zip(&gb).enumerate() {
            let (i, j) = (cell / 7, cell % 7);
            let at = [
                (xr.parameter(), fast.xs()[j]),
                (yr.parameter(), fast.ys()[i]),
            ];
            let want = squared_gap_closed_form(&model, at);
            let what = format!("mass {mass:e}, k {k:e}: cell {cell}");
            assert_squared_gap(*x, want, &format!("fast {what}"));
            assert_squared_gap(*y, want, &format!("general {what}"));
        }
    }
}

/// A free pair has a rigid-body mode at every cell (ω₁ = 0): the n = 2
/// kernel hands such rows to the per-cell path, which cleans the zero
/// eigenvalue; T_b = 2π/ω₂ with ω₂² = k(1/m1 + 1/m2).
#[test]
fn maps_of_a_free_pair_have_the_rigid_body_beat_period() {
    let model = Model::load("free-pair").unwrap();
    let map = BeatMap::new(
        &model,
        range(&model, "k=100:5000:9"),
        range(&model, "m2=0.5:8:7"),
        Quantity::BeatPeriod,
    )
    .unwrap();
    assert_eq!(map.path(), MapPath::ClosedForm2Dof);
    let [ny, nx] = map.shape();
    let (mut v, mut g) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
    map.compute_rows(0..ny, &mut v, &mut g).unwrap();
    let (ks, m2s) = (map.xs(), map.ys());
    for i in 0..ny {
        for j in 0..nx {
            let w2 = (ks[j] * (1.0 / 1.0 + 1.0 / m2s[i])).sqrt();
            let want = 2.0 * std::f64::consts::PI / w2;
            assert_rel(v[i * nx + j], want, 1e-12, &format!("cell ({i}, {j})"));
            // (Δω/ω₂)² = 1 when ω₁ = 0.
            assert_rel(g[i * nx + j], 1.0, 1e-12, "squared relative gap");
        }
    }
}

#[test]
fn degenerate_cells_are_infinite_and_counted() {
    let model = paper_with_c3(3000.0);
    let map = BeatMap::new(
        &model,
        range(&model, "c1=250:750:3"),
        range(&model, "c2=375:1125:3"),
        Quantity::BeatPeriod,
    )
    .unwrap();
    let mut cells = Vec::new();
    let s = map
        .run(|c| {
            cells.extend_from_slice(c.values);
            Ok::<(), beatlab::Error>(())
        })
        .unwrap();
    assert_eq!(cells.len(), 9);
    assert!(cells[4].is_infinite(), "{cells:?}");
    assert_eq!(cells.iter().filter(|v| v.is_infinite()).count(), 1);
    assert_eq!(s.degenerate_cells, 1);
    assert_eq!(s.max, None);
    let at = s.argmax.unwrap();
    assert_eq!(
        (at.row, at.column, at.x, at.y, at.value),
        (1, 1, 500.0, 750.0, None)
    );
    assert!(s.max_finite.unwrap().is_finite());
    let json = serde_json::to_value(&s).unwrap();
    assert!(json["max"].is_null() && json["argmax"]["value"].is_null());
    assert_eq!(json["quantity"], "beat-period");
    assert_eq!(json["unit"], "s");
    assert_eq!(json["x"]["values"].as_array().unwrap().len(), 3);
}

/// A range is bound to the model it was built for: used with another
/// model (whose parameter at that index is another one), it is refused.
#[test]
fn ranges_are_bound_to_their_model() {
    let paper = Model::load("paper").unwrap();
    let chain = Model::load("chain").unwrap();
    let c1 = ParamRange::parse("c1=100:200:3", Spacing::Linear, &paper).unwrap();
    let c2 = ParamRange::parse("c2=100:200:3", Spacing::Linear, &paper).unwrap();
    let e = sweep_of(&chain, &c1).unwrap_err();
    assert!(
        matches!(
            &e,
            beatlab::Error::Study(beatlab::error::StudyError::RangeNotOfModel { parameter, .. })
                if parameter == "c1"
        ),
        "{e}"
    );
    assert!(e.to_string().contains("model `chain`"), "{e}");
    let e = BeatMap::new(&chain, c1.clone(), c2.clone(), Quantity::Omega1).unwrap_err();
    assert!(e.to_string().contains("built for another model"), "{e}");
    // With its own model it is accepted, and `new` derives the unit as `parse` does.
    assert!(sweep_of(&paper, &c1).is_ok());
    let built = ParamRange::new(&paper, "c1", Spacing::Linear, 100.0, 200.0, 3).unwrap();
    assert_eq!(built, c1);
    assert_eq!((built.count(), built.unit()), (3, "N/m"));
}

#[test]
fn map_errors() {
    let model = Model::load("paper").unwrap();
    let e = BeatMap::new(
        &model,
        range(&model, "c1=1:2:3"),
        range(&model, "c1=1:2:3"),
        Quantity::Omega1,
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            beatlab::Error::Study(beatlab::error::StudyError::SameAxis { .. })
        ),
        "{e}"
    );
    let e = BeatMap::new(
        &model,
        range(&model, "c1=1:2:20000"),
        range(&model, "c2=1:2:20000"),
        Quantity::Omega1,
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            beatlab::Error::Study(beatlab::error::StudyError::TooManyPoints { .. })
        ),
        "{e}"
    );
    // A cell where m1 = 0: found while tabulating m1 (before any cell is solved).
    let e = BeatMap::new(
        &model,
        range(&model, "m1=1:-1:3"),
        range(&model, "c2=1:2:3"),
        Quantity::Omega1,
    )
    .unwrap_err();
    assert!(e.report().starts_with("at m1 = 0 kg: "), "{}", e.report());
    // An element that depends on both axes is checked cell by cell.
    let text =
        include_str!("../../../models/paper.toml").replace("value = \"c2\"", "value = \"c2 - c1\"");
    let model = Model::from_toml(&text).unwrap();
    let map = BeatMap::new(
        &model,
        range(&model, "c1=100:3000:30"),
        range(&model, "c2=1000:4000:30"),
        Quantity::Omega1,
    )
    .unwrap();
    let e = map.run(|_| Ok::<(), beatlab::Error>(())).unwrap_err();
    assert!(e.report().contains("must be ≥ 0"), "{}", e.report());
}

/// Every cell of a 3-DOF map (the closed-form 3 × 3 kernel where it accepts,
/// Jacobi elsewhere) equals `modes` (faer) at the same parameters, to 1e-12
/// relative or to the accuracy both backward-stable solvers guarantee when
/// the spectrum is stiff: |δλ| ≤ 16·n·ε·λ3 (T_b amplifies it by 1/(ω2 − ω1)).
#[test]
fn three_dof_maps_equal_modes_cell_by_cell() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/three-mass.toml");
    let shipped = Model::load(path).unwrap();
    // A light first mass and soft springs: λ_min and a gap both near 1e-3·λ_max,
    // where an earlier acceptance rule let the closed form lose 1e-11 (review).
    let mut corner = shipped.clone();
    for (p, v) in [
        ("m1", 0.005),
        ("m2", 1.0),
        ("m3", 1.0),
        ("k1", 1.0),
        ("k2", 1.0),
    ] {
        corner.set_parameter(p, v).unwrap();
    }
    // Wide ranges: k1 from far below to far above the other springs, so that
    // both kernels are used (stiff spectra make the closed form decline).
    for (base, xs, ys) in [
        (&shipped, "k1=100:5000:23", "k2=100:5000:19"),
        (&shipped, "k1=1:1e6:17", "m3=0.001:100:21"),
        (&corner, "k3=0.25:0.35:11", "k4=0.45:0.55:11"),
    ] {
        let cells = |q: Quantity| {
            let map = BeatMap::new(base, range(base, xs), range(base, ys), q).unwrap();
            assert_eq!(map.path(), MapPath::General);
            let [ny, nx] = map.shape();
            let (mut v, mut g) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
            map.compute_rows(0..ny, &mut v, &mut g).unwrap();
            (map, v, g)
        };
        let (map, tb, gaps) = cells(Quantity::BeatPeriod);
        let (_, w1, _) = cells(Quantity::Omega1);
        let (_, w2, _) = cells(Quantity::Omega2);
        let [ny, nx] = map.shape();
        let (xr, yr) = map.ranges();
        for i in 0..ny {
            for j in 0..nx {
                let mut m = base.clone();
                m.set_parameter(xr.parameter(), map.xs()[j]).unwrap();
                m.set_parameter(yr.parameter(), map.ys()[i]).unwrap();
                let r = beatlab::Study::new(m.clone())
                    .modes(&Default::default())
                    .unwrap();
                let at = format!("{xs} {ys} cell ({i}, {j})");
                let (o1, o2, o3) = (
                    r.modes[0].omega_rad_s,
                    r.modes[1].omega_rad_s,
                    r.modes[2].omega_rad_s,
                );
                let k = i * nx + j;
                // Backward-stable solvers: |δλ| ≤ 16·n·ε·λ3, so |δω_i| ≤ δλ/(2ω_i).
                let dl = 16.0 * 3.0 * f64::EPSILON * o3 * o3;
                let (d1, d2) = (dl / (2.0 * o1), dl / (2.0 * o2));
                assert_rel(w1[k], o1, (d1 / o1).max(1e-12), &format!("ω1 {at}"));
                assert_rel(w2[k], o2, (d2 / o2).max(1e-12), &format!("ω2 {at}"));
                let tol = ((d1 + d2) / (o2 - o1)).max(1e-12);
                assert_rel(tb[k], r.beat_period_s.unwrap(), tol, &format!("T_b {at}"));
                // The squared relative gap of modes 1–2, ((ω2 − ω1)/ω2)²:
                // its error is 2·gap·δgap with δgap ≤ (d1 + d2)/ω2 + d2·gap/ω2.
                let gap = (o2 - o1) / o2;
                let dgap = (d1 + d2) / o2 + d2 * gap / o2;
                let tol = (2.0 * dgap / gap).max(1e-12);
                assert_rel(gaps[k], gap * gap, tol, &format!("squared gap {at}"));
            }
        }
    }
}

/// Explicit axis values (NumPy arrays from Python): a map through them
/// equals the map of the range that made them, and `values(rows)` equals
/// the same rows of `compute_rows`, bit for bit, in any blocks.
#[test]
fn explicit_values_and_row_blocks_reproduce_the_map() {
    let model = Model::load("paper").unwrap();
    let x = ParamRange::parse("c1=100:2000:300", Spacing::Linear, &model).unwrap();
    let y = ParamRange::parse("c2=150:3000:1000", Spacing::Log, &model).unwrap();
    let xe = ParamRange::from_values(&model, "c1", &x.values()).unwrap();
    let ye = ParamRange::from_values(&model, "c2", &y.values()).unwrap();
    assert_eq!(xe.spacing(), Spacing::Explicit);
    assert_eq!((xe.unit(), xe.count()), ("N/m", 300));
    let a = BeatMap::new(&model, x, y, Quantity::BeatPeriod).unwrap();
    let b = BeatMap::new(&model, xe, ye, Quantity::BeatPeriod).unwrap();
    let cells = 300 * 1000;
    let (mut va, mut ga) = (vec![0.0; cells], vec![0.0; cells]);
    a.compute_rows(0..1000, &mut va, &mut ga).unwrap();
    let vb = b.values(0..1000).unwrap();
    assert_eq!(va, vb);
    let mut joined = b.values(0..437).unwrap();
    joined.extend(b.values(437..438).unwrap());
    joined.extend(b.values(438..1000).unwrap());
    assert_eq!(joined, va);
    assert!(b.values(5..5).is_err() && b.values(999..1001).is_err());
    let mut short = vec![f64::NAN; 2 * 300 - 1];
    assert!(b.values_into(0..2, &mut short).is_err());
    let mut out = vec![f64::NAN; 2 * 300];
    b.values_into(998..1000, &mut out).unwrap();
    assert_eq!(out, va[998 * 300..]);
    // Values that are not strictly monotone, or not finite, are refused.
    for bad in [
        &[1.0, 2.0, 2.0][..],
        &[3.0, 1.0, 2.0],
        &[1.0, f64::NAN],
        &[1.0],
    ] {
        assert!(
            ParamRange::from_values(&model, "c1", bad).is_err(),
            "{bad:?}"
        );
    }
    let down = ParamRange::from_values(&model, "c1", &[3.0, 2.0, 1.0]).unwrap();
    assert_eq!(down.values(), vec![3.0, 2.0, 1.0]);
}
