//! The structured secant term of the Levenberg–Marquardt solver
//! (`design/targets/secant.rs`): the secant condition and symmetry as
//! identities, and the convergence it buys where the targets cannot be met
//! (a large residual, where Gauss–Newton alone converges linearly).

use beatlab::design::targets::{Model, RowKind, Rows, Search, Secant, Stop};
use beatlab::facade::{Study, TuneOptions, TuneStatus};

mod common;

/// Rows of a small problem: values e, Jacobian J, unit weights but one.
fn rows(values: Vec<f64>, jacobian: Vec<Vec<f64>>) -> Rows {
    let m = values.len();
    let mut weights = vec![1.0; m];
    weights[0] = 2.0;
    Rows {
        values,
        jacobian,
        weights,
        kinds: vec![RowKind::Equation; m],
        target: (0..m).collect(),
    }
}

/// y# = (J₊ − J)ᵀ W² e₊, computed here independently of the module.
fn y_sharp(old: &Rows, new: &Rows) -> Vec<f64> {
    let n = old.jacobian[0].len();
    (0..n)
        .map(|j| {
            (0..old.values.len())
                .map(|r| {
                    new.weights[r].powi(2)
                        * new.values[r]
                        * (new.jacobian[r][j] - old.jacobian[r][j])
                })
                .sum()
        })
        .collect()
}

#[test]
fn the_update_meets_the_secant_condition_and_stays_symmetric() {
    let r0 = rows(
        vec![0.7, -0.4, 1.3],
        vec![vec![1.0, 0.3], vec![-0.2, 0.9], vec![0.5, -0.6]],
    );
    let r1 = rows(
        vec![0.5, -0.1, 1.1],
        vec![vec![1.2, 0.1], vec![-0.3, 1.1], vec![0.4, -0.2]],
    );
    let r2 = rows(
        vec![0.45, 0.05, 1.0],
        vec![vec![1.25, 0.05], vec![-0.35, 1.2], vec![0.35, -0.1]],
    );
    let mut secant = Secant::new(2);
    assert_eq!(secant.model, Model::GaussNewton);
    // Both steps see positive curvature (yᵀs > 0: y = (−0.66, 0.17), then
    // (−0.2875, 0.18)), so both update S.
    for (step, old, new) in [([-0.2, 0.1], &r0, &r1), ([-0.05, 0.1], &r1, &r2)] {
        secant.update(&step, old, new, 0.1, 0.12);
        let s = &secant.s;
        let ys = y_sharp(old, new);
        let scale = s.iter().flatten().fold(0.0_f64, |a, v| a.max(v.abs()));
        assert!(scale > 0.1, "S was updated: {s:?}");
        for i in 0..2 {
            let si: f64 = (0..2).map(|j| s[i][j] * step[j]).sum();
            assert!(
                (si - ys[i]).abs() <= 16.0 * f64::EPSILON * scale.max(ys[i].abs()),
                "S s = y#: row {i}: {si} vs {}",
                ys[i]
            );
        }
        assert_eq!(s[0][1], s[1][0], "S symmetric");
    }
}

#[test]
fn the_model_that_predicted_better_is_chosen() {
    let r0 = rows(vec![1.0], vec![vec![1.0]]);
    let r1 = rows(vec![0.9], vec![vec![0.5]]);
    let mut secant = Secant::new(1);
    // S = 0: both models predict the same; Gauss–Newton is kept. The step
    // s = −0.1 sees y = g₊ − g = 4·0.9·0.5 − 4·1·1 = −2.2, yᵀs > 0, and
    // y# = 4·0.9·(0.5 − 1) = −1.8: S = y#/s = 18 in one dimension.
    secant.update(&[-0.1], &r0, &r1, 0.04, 0.04);
    assert_eq!(secant.model, Model::GaussNewton);
    assert!((secant.s[0][0] - 18.0).abs() < 1e-12, "{:?}", secant.s);
    // The augmented prediction 0.04 − ½·18·0.01 = −0.05 is nearer an actual
    // −0.03 than Gauss–Newton's 0.04, and farther from an actual 0.12.
    secant.update(&[-0.1], &r0, &r1, -0.03, 0.04);
    assert_eq!(secant.model, Model::Augmented);
    secant.update(&[-0.1], &r0, &r1, 0.12, 0.04);
    assert_eq!(secant.model, Model::GaussNewton);
}

/// The beat period of the paper's model at `c2` and `c3` (N/m), by the
/// paper's closed form (Eq. 11, [`common::eq11_beat_period`]) on its
/// assembled M and K: independent of the eigensolver the tune uses.
fn beat_period_s(c2: f64, c3: f64) -> f64 {
    let study = Study::load("paper")
        .unwrap()
        .with(&format!("c2={c2}"))
        .unwrap()
        .with(&format!("c3={c3}"))
        .unwrap();
    let s = study.model().assemble().unwrap();
    common::eq11_beat_period(&s.mass_matrix, &s.stiffness_matrix)
}

#[test]
fn an_unreachable_beat_period_ends_at_the_maximum_of_t_b_in_few_evaluations() {
    // At c2 = 5000 N/m no c3 in 300 … 30000 N/m gives T_b = 4 s: T_b(c3)
    // peaks at about 3.02 s (c3 ≈ 19 733 N/m), where dT_b/dc3 = 0 — the
    // Jacobian vanishes at the answer while the residual stays at 0.245,
    // the large-residual case Gauss–Newton converges on only linearly.
    let options = TuneOptions {
        vary: vec!["c3=300:30000".into()],
        targets: vec!["beat-period=4s".into()],
        search: Search {
            starts: 1,
            ..Search::default()
        },
    };
    let r = Study::load("paper")
        .unwrap()
        .with("c2=5000")
        .unwrap()
        .tune(&options)
        .unwrap();
    assert_eq!(r.status, TuneStatus::Unmet);
    assert_eq!(r.stop, Stop::Step);
    let c3 = r.answer.parameters_si["c3"];
    let peak = beat_period_s(5000.0, c3);
    // The tune's T_b (its checked modes run) is Eq. 11's to 1e-12.
    assert!((r.answer.beat_period_s.unwrap() / peak - 1.0).abs() < 1e-12);
    // A maximum: a 1e-4 change either way lowers T_b (by ≈ ½ T_b'' δ²,
    // 1e-9 relative, far above rounding).
    for f in [1.0 - 1e-4, 1.0 + 1e-4] {
        assert!(beat_period_s(5000.0, c3 * f) < peak, "c3 × {f}");
    }
    // Stationary: c3 T_b'/T_b from a central difference of relative step
    // 1e-4 (truncation ≈ 2e-7 here, rounding ≈ 1e-10) is below 1e-6.
    let h = 1e-4;
    let slope = (beat_period_s(5000.0, c3 * (1.0 + h)) - beat_period_s(5000.0, c3 * (1.0 - h)))
        / (2.0 * h * peak);
    assert!(slope.abs() < 1e-6, "relative slope {slope:e}");
    // From the model's c3 = 3000 N/m: Gauss–Newton alone took 32
    // evaluations to stop (38 before the rounding stop); with S, 21.
    assert!(r.evaluations <= 24, "{} evaluations", r.evaluations);
}
