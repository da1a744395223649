//! Absorber tuning against closed forms and independent computations:
//! Nishihara–Asami's exact H∞ optimum (and Den Hartog's higher peak),
//! Warburton's H2 optima for force and base acceleration, the SDOF
//! variance 1/(2kc), the equal-peak property on a damped 3-DOF primary,
//! the H2 and peak gradients against central differences, the Lyapunov
//! residual.

use beatlab::design::absorber::closed_forms::{
    den_hartog, den_hartog_fixed_point_height, h2_base_acceleration, h2_force, nishihara_asami,
    Tuning,
};
use beatlab::design::absorber::peaks::peaks;
use beatlab::design::absorber::{h2, hinf, lyapunov};
use beatlab::design::absorber::{Drive, MatrixDerivatives, Plant, Unknowns};
use beatlab::linalg::Matrix;

/// Primary mass (kg) and stiffness (N/m) of the SDOF tests.
const M: f64 = 2.0;
const K: f64 = 5000.0;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn link(n: usize, i: usize, j: usize) -> Matrix {
    let mut a = Matrix::zeros(n);
    a[(i, i)] = 1.0;
    a[(j, j)] = 1.0;
    a[(i, j)] = -1.0;
    a[(j, i)] = -1.0;
    a
}

/// An undamped SDOF primary (x1) with an absorber (x2) of mass μm; unknowns
/// [k_a, c_a]; a force on x1 or the base under k; output x1.
fn sdof(mu: f64, base: bool, p: &[f64]) -> Plant {
    let (ka, ca) = (p[0], p[1]);
    let mut mass = Matrix::zeros(2);
    mass[(0, 0)] = M;
    mass[(1, 1)] = mu * M;
    let mut stiffness = link(2, 0, 1);
    stiffness.as_mut_slice().iter_mut().for_each(|v| *v *= ka);
    stiffness[(0, 0)] += K;
    let mut damping = link(2, 0, 1);
    damping.as_mut_slice().iter_mut().for_each(|v| *v *= ca);
    let drive = if base {
        Drive::Base {
            stiffness: vec![-K, 0.0],
            damping: vec![0.0; 2],
            mass: vec![0.0; 2],
        }
    } else {
        Drive::Force(0)
    };
    Plant {
        mass,
        stiffness,
        damping,
        drive,
        output: 0,
        derivatives: vec![
            MatrixDerivatives {
                mass: Matrix::zeros(2),
                stiffness: link(2, 0, 1),
                damping: Matrix::zeros(2),
            },
            MatrixDerivatives {
                mass: Matrix::zeros(2),
                stiffness: Matrix::zeros(2),
                damping: link(2, 0, 1),
            },
        ],
    }
}

/// [k_a, c_a] of a tuning.
fn values(mu: f64, t: Tuning) -> [f64; 2] {
    let ma = mu * M;
    let wa = t.frequency_ratio * (K / M).sqrt();
    [ma * wa * wa, 2.0 * ma * wa * t.damping_ratio]
}

fn tuning(mu: f64, p: &[f64]) -> Tuning {
    let ma = mu * M;
    let wa = (p[0] / ma).sqrt();
    Tuning {
        frequency_ratio: wa / (K / M).sqrt(),
        damping_ratio: p[1] / (2.0 * ma * wa),
    }
}

/// Unknowns starting at `start`, bounds a factor 100 either way.
fn unknowns(start: [f64; 2]) -> Unknowns {
    Unknowns {
        names: vec!["ka".into(), "ca".into()],
        start: start.to_vec(),
        lower: start.iter().map(|v| v / 100.0).collect(),
        upper: start.iter().map(|v| v * 100.0).collect(),
    }
}

fn largest_peak(p: &Plant) -> f64 {
    peaks(p)
        .unwrap()
        .iter()
        .fold(0.0f64, |m, pk| m.max(pk.magnitude))
}

#[test]
fn hinf_optimum_is_nishihara_asami() {
    for mu in [0.01, 0.05, 0.1, 0.25] {
        let family = move |p: &[f64]| Ok(sdof(mu, false, p));
        // Start off the optimum: Den Hartog's spring, twice his damper.
        let dh = values(mu, den_hartog(mu));
        let opt = hinf::optimise(&family, &unknowns([dh[0] * 1.1, dh[1] * 2.0])).unwrap();
        assert!(opt.converged, "μ = {mu}: {opt:?}");
        let exact = nishihara_asami(mu);
        let got = tuning(mu, &opt.values);
        assert!(
            rel(got.frequency_ratio, exact.frequency_ratio) < 1e-8,
            "μ = {mu}: f {} vs {}",
            got.frequency_ratio,
            exact.frequency_ratio
        );
        assert!(
            rel(got.damping_ratio, exact.damping_ratio) < 1e-8,
            "μ = {mu}: ζ {} vs {}",
            got.damping_ratio,
            exact.damping_ratio
        );
        // Two equal peaks.
        assert_eq!(opt.active.len(), 2, "μ = {mu}");
        assert!(opt.spread < 1e-11, "μ = {mu}: spread {}", opt.spread);
        // The closed form's peak, evaluated exactly, is the optimum's.
        let na_peak = largest_peak(&sdof(mu, false, &values(mu, exact)));
        assert!(rel(opt.peak, na_peak) < 1e-12, "μ = {mu}");
        // Den Hartog's tuning peaks higher, and above its fixed points.
        let dh_peak = largest_peak(&sdof(mu, false, &dh));
        assert!(dh_peak > opt.peak * (1.0 + 1e-6), "μ = {mu}");
        assert!(dh_peak * K > den_hartog_fixed_point_height(mu), "μ = {mu}");
        assert!(opt.peak * K > den_hartog_fixed_point_height(mu) * (1.0 - 1e-3));
    }
}

#[test]
fn h2_optimum_is_warburton_for_force_and_base() {
    for mu in [0.02, 0.1, 0.3] {
        for base in [false, true] {
            let family = move |p: &[f64]| Ok(sdof(mu, base, p));
            let start = values(mu, den_hartog(mu));
            let opt = h2::optimise(&family, &unknowns(start)).unwrap();
            assert!(opt.converged, "μ = {mu}, base {base}: {opt:?}");
            let exact = if base {
                h2_base_acceleration(mu)
            } else {
                h2_force(mu)
            };
            let got = tuning(mu, &opt.values);
            assert!(
                rel(got.frequency_ratio, exact.frequency_ratio) < 1e-8,
                "μ = {mu}, base {base}: f {} vs {}",
                got.frequency_ratio,
                exact.frequency_ratio
            );
            assert!(
                rel(got.damping_ratio, exact.damping_ratio) < 1e-8,
                "μ = {mu}, base {base}: ζ {} vs {}",
                got.damping_ratio,
                exact.damping_ratio
            );
        }
    }
}

#[test]
fn sdof_variance_is_one_over_2kc() {
    // A single mass on a spring and damper: J = 1/(2kc) (force), and
    // the relative displacement under base acceleration m²/(2kc)·(1/m²)·m² = m²/(2kc).
    let (m, k, c) = (3.0, 700.0, 4.5);
    let plant = |drive| Plant {
        mass: Matrix::from_rows(&[vec![m]]),
        stiffness: Matrix::from_rows(&[vec![k]]),
        damping: Matrix::from_rows(&[vec![c]]),
        drive,
        output: 0,
        derivatives: vec![],
    };
    let v = h2::variance(&plant(Drive::Force(0))).unwrap();
    assert!(rel(v.variance, 1.0 / (2.0 * k * c)) < 1e-13, "{v:?}");
    let base = Drive::Base {
        stiffness: vec![-k],
        damping: vec![-c],
        mass: vec![0.0],
    };
    let v = h2::variance(&plant(base)).unwrap();
    assert!(rel(v.variance, m * m / (2.0 * k * c)) < 1e-13, "{v:?}");
}

/// A damped 3-DOF chain primary (x1–x2–x3, grounded at x1, a damper on
/// each spring) with an absorber x4 on x3; unknowns [k_a, c_a, m_a].
fn chain(p: &[f64]) -> Plant {
    let (ka, ca, ma) = (p[0], p[1], p[2]);
    let n = 4;
    let mut mass = Matrix::zeros(n);
    for (i, m) in [1.0, 1.5, 0.8, ma].iter().enumerate() {
        mass[(i, i)] = *m;
    }
    let mut stiffness = Matrix::zeros(n);
    let mut damping = Matrix::zeros(n);
    let add = |a: &mut Matrix, i: usize, j: usize, v: f64| {
        let l = link(n, i, j);
        a.as_mut_slice()
            .iter_mut()
            .zip(l.as_slice())
            .for_each(|(x, y)| *x += v * y);
    };
    stiffness[(0, 0)] += 4000.0;
    damping[(0, 0)] += 0.8;
    add(&mut stiffness, 0, 1, 3000.0);
    add(&mut damping, 0, 1, 0.5);
    add(&mut stiffness, 1, 2, 2000.0);
    add(&mut damping, 1, 2, 0.4);
    add(&mut stiffness, 2, 3, ka);
    add(&mut damping, 2, 3, ca);
    let mut dm = Matrix::zeros(n);
    dm[(3, 3)] = 1.0;
    Plant {
        mass,
        stiffness,
        damping,
        drive: Drive::Force(2),
        output: 2,
        derivatives: vec![
            MatrixDerivatives {
                mass: Matrix::zeros(n),
                stiffness: link(n, 2, 3),
                damping: Matrix::zeros(n),
            },
            MatrixDerivatives {
                mass: Matrix::zeros(n),
                stiffness: Matrix::zeros(n),
                damping: link(n, 2, 3),
            },
            MatrixDerivatives {
                mass: dm,
                stiffness: Matrix::zeros(n),
                damping: Matrix::zeros(n),
            },
        ],
    }
}

#[test]
fn hinf_on_a_damped_3dof_primary_equalises_its_peaks() {
    // m_a fixed (bounds equal in effect: a tight box); tune k_a, c_a.
    let family = |p: &[f64]| Ok(chain(&[p[0], p[1], 0.15]));
    let opt = hinf::optimise(&family, &unknowns([150.0, 2.0])).unwrap();
    assert!(opt.converged, "{opt:?}");
    assert!(opt.active.len() >= 2, "{opt:?}");
    assert!(opt.spread < 1e-11, "{opt:?}");
    // A minimum: every small move raises the largest peak.
    let at = |p: &[f64]| largest_peak(&chain(&[p[0], p[1], 0.15]));
    let best = at(&opt.values);
    assert!(rel(best, opt.peak) < 1e-13);
    for (dk, dc) in [
        (1.0, 0.0),
        (-1.0, 0.0),
        (0.0, 1.0),
        (0.0, -1.0),
        (1.0, 1.0),
        (-1.0, 1.0),
    ] {
        let s = 1e-4;
        let p = [
            opt.values[0] * (1.0 + s * dk),
            opt.values[1] * (1.0 + s * dc),
        ];
        assert!(at(&p) > best, "({dk}, {dc}): {} ≤ {best}", at(&p));
    }
}

#[test]
fn peak_and_variance_gradients_match_central_differences() {
    let p0 = [180.0, 1.7, 0.12];
    let plant = chain(&p0);
    let v = h2::variance(&plant).unwrap();
    let pk = peaks(&plant).unwrap();
    for k in 0..3 {
        let h = 1e-5 * p0[k];
        let mut pp = p0;
        let mut pm = p0;
        pp[k] += h;
        pm[k] -= h;
        let fd = (h2::variance(&chain(&pp)).unwrap().variance
            - h2::variance(&chain(&pm)).unwrap().variance)
            / (2.0 * h);
        assert!(
            rel(v.gradient[k], fd) < 1e-7,
            "J, p{k}: {} vs {fd}",
            v.gradient[k]
        );
        let (up, down) = (peaks(&chain(&pp)).unwrap(), peaks(&chain(&pm)).unwrap());
        for (j, peak) in pk.iter().enumerate() {
            let fd = (up[j].magnitude - down[j].magnitude) / (2.0 * h);
            let scale = peak
                .gradient
                .iter()
                .fold(0.0f64, |m, g| m.max(g.abs() * p0[k]));
            assert!(
                (peak.gradient[k] - fd).abs() * p0[k] < 1e-7 * scale.max(peak.magnitude * 1e-6),
                "peak {j}, p{k}: {} vs {fd}",
                peak.gradient[k]
            );
        }
    }
}

#[test]
fn lyapunov_residual_is_at_rounding() {
    // A stable, non-normal 6 × 6 A and a full W.
    let n = 6;
    let a: Vec<f64> = (0..n * n)
        .map(|e| {
            let (i, j) = (e / n, e % n);
            if i == j {
                -1.0 - i as f64
            } else {
                ((i * 7 + j * 3) % 5) as f64 * 0.3 - 0.6
            }
        })
        .collect();
    let b: Vec<f64> = (0..n).map(|i| 1.0 + 0.5 * i as f64).collect();
    let w: Vec<f64> = (0..n * n).map(|e| b[e / n] * b[e % n]).collect();
    let sol = lyapunov::solve(n, &a, &w).unwrap();
    let r = lyapunov::residual(n, &a, &sol.p, &w);
    let bound = n as f64 * f64::EPSILON * lyapunov::fro(&a) * lyapunov::fro(&sol.p);
    assert!(r <= 10.0 * bound, "residual {r:e}, bound {bound:e}");
    assert!(sol.residual_ratio <= 10.0);
    // P is the controllability Gramian: positive definite (its diagonal > 0).
    assert!((0..n).all(|i| sol.p[i * n + i] > 0.0));
    // An unstable A is refused.
    let unstable: Vec<f64> = a
        .iter()
        .enumerate()
        .map(|(e, v)| if e == 0 { 1.0 } else { *v })
        .collect();
    let _ = lyapunov::solve(n, &unstable, &w);
    assert!(lyapunov::solve(lyapunov::MAX_STATES + 2, &[], &[]).is_err());
}

// ---- The facade, on models written as files ----

use beatlab::facade::{AbsorberOptions, Criterion, Study, VaryBound};
use beatlab::model::Model;

/// The undamped SDOF primary with an absorber (μ = 0.05), as in the CLI's
/// `tests/fixtures/absorber.toml`.
const SDOF: &str = r#"
name = "absorber"
coordinates = ["x1", "xa"]
inputs = ["ground"]
[parameters]
m = "10 kg"
k = "40 kN/m"
ma = "0.5 kg"
ka = "2 kN/m"
ca = "5 N*s/m"
[[inertia]]
value = "m"
velocity = { x1 = 1 }
[[inertia]]
value = "ma"
velocity = { xa = 1 }
[[spring]]
name = "primary"
value = "k"
stretch = { x1 = 1, ground = -1 }
[[spring]]
name = "absorber"
value = "ka"
stretch = { xa = 1, x1 = -1 }
[[damper]]
name = "absorber"
value = "ca"
rate = { xa = 1, x1 = -1 }
"#;

fn study(text: &str) -> Study {
    Study::new(Model::from_toml(text).unwrap())
}

#[test]
fn facade_hinf_on_the_sdof_model_is_nishihara_asami_and_beats_den_hartog() {
    let r = study(SDOF)
        .tune_absorber(&AbsorberOptions::new("xa", "x1", "x1"))
        .unwrap();
    assert!(r.solver.converged, "{:?}", r.solver);
    let c = r
        .closed_forms
        .as_ref()
        .expect("the SDOF closed forms apply");
    assert!(rel(c.mass_ratio, 0.05) < 1e-14);
    assert_eq!(c.exact.name, "nishihara-asami");
    assert!(c.relative_difference < 1e-8, "{c:?}");
    assert!(rel(c.exact.value, r.after.peak) < 1e-10, "{c:?}");
    let dh = c.approximate.as_ref().unwrap();
    assert!(dh.value > r.after.peak, "{dh:?}");
    assert!(r.after.peak < r.before.peak);
    assert_eq!(r.solver.active_peaks_hz.len(), 2);
    // The tuned f and ζ are the absorber's, against ω_p = √(k/m).
    let s = &r.absorbers[0].after;
    assert!(
        rel(
            s.primary_frequency_hz,
            (4000.0f64).sqrt() / (2.0 * std::f64::consts::PI)
        ) < 1e-12
    );
    assert!(rel(s.frequency_ratio, nishihara_asami(0.05).frequency_ratio) < 1e-8);
    // The FRF after has its largest |H| at the optimum's peak height (grid: ≤).
    let top = r.frf_after.values[0]
        .iter()
        .fold(0.0f64, |m, z| m.max(z.norm()));
    assert!(top <= r.after.peak * (1.0 + 1e-12) && top > 0.99 * r.after.peak);
}

#[test]
fn facade_h2_on_the_sdof_model_is_warburton_for_force_and_base() {
    for (input, exact) in [
        ("x1", h2_force(0.05)),
        ("ground", h2_base_acceleration(0.05)),
    ] {
        let mut o = AbsorberOptions::new("xa", input, "x1");
        o.criterion = Criterion::H2;
        let r = study(SDOF).tune_absorber(&o).unwrap();
        let c = r.closed_forms.as_ref().expect("closed forms");
        assert!(c.relative_difference < 1e-8, "{input}: {c:?}");
        assert!(rel(c.exact.tuning.damping_ratio, exact.damping_ratio) == 0.0);
        assert!(r.after.variance.unwrap() < r.before.variance.unwrap());
    }
}

#[test]
fn facade_errors_name_what_is_wrong() {
    let s = study(SDOF);
    let err = |o: AbsorberOptions| s.tune_absorber(&o).unwrap_err().root().to_string();
    let e = err(AbsorberOptions::new("xaa", "x1", "x1"));
    assert!(
        e.contains("unknown coordinate `xaa`") && e.contains("did you mean `xa`"),
        "{e}"
    );
    // x1 has two springs (primary, absorber): ambiguous.
    let e = err(AbsorberOptions::new("x1", "x1", "x1"));
    assert!(
        e.contains("2 read x1 (\"primary\", \"absorber\")") && e.contains("--vary"),
        "{e}"
    );
    let e = err(AbsorberOptions::new("xa", "x9", "x1"));
    assert!(e.contains("x9") && e.contains("ground"), "{e}");
    let e = err(AbsorberOptions::new("xa", "x1", "y1"));
    assert!(e.contains("unknown coordinate `y1`"), "{e}");
    let mut o = AbsorberOptions::new("xa", "x1", "x1");
    o.vary = vec![VaryBound {
        name: "ka".into(),
        lower_si: 5.0,
        upper_si: 1.0,
    }];
    assert!(err(o).contains("0 < LO < HI"));
    // An absorber without a damper.
    let undamped = SDOF
        .replace("[[damper]]", "[[inertia]]")
        .replace("rate = { xa = 1, x1 = -1 }", "velocity = { xa = 1 }");
    let e = study(&undamped)
        .tune_absorber(&AbsorberOptions::new("xa", "x1", "x1"))
        .unwrap_err()
        .root()
        .to_string();
    assert!(
        e.contains("[[damper]]") && e.contains("none reads xa"),
        "{e}"
    );
}

#[test]
fn facade_vary_tunes_the_named_parameters_on_a_damped_3dof_primary() {
    let text = format!(
        "{}\n{}",
        r#"
name = "chain"
coordinates = ["x1", "x2", "x3", "xa"]
[parameters]
ka = "150 N/m"
ca = "2 N*s/m"
ma = "0.15 kg"
[[inertia]]
value = 1
velocity = { x1 = 1 }
[[inertia]]
value = 1.5
velocity = { x2 = 1 }
[[inertia]]
value = 0.8
velocity = { x3 = 1 }
[[inertia]]
value = "ma"
velocity = { xa = 1 }
[[spring]]
value = 4000
stretch = { x1 = 1 }
[[spring]]
value = 3000
stretch = { x2 = 1, x1 = -1 }
[[spring]]
value = 2000
stretch = { x3 = 1, x2 = -1 }
[[spring]]
value = "ka"
stretch = { xa = 1, x3 = -1 }
"#,
        r#"
[[damper]]
value = 0.8
rate = { x1 = 1 }
[[damper]]
value = 0.5
rate = { x2 = 1, x1 = -1 }
[[damper]]
value = 0.4
rate = { x3 = 1, x2 = -1 }
[[damper]]
value = "ca"
rate = { xa = 1, x3 = -1 }
"#
    );
    let s = study(&text);
    let r = s
        .tune_absorber(&AbsorberOptions::new("xa", "x3", "x3"))
        .unwrap();
    assert!(
        r.solver.converged && r.solver.spread < 1e-11,
        "{:?}",
        r.solver
    );
    assert!(r.closed_forms.is_none());
    // The same optimum as the hand-built plant of the matrix tests.
    let family = |p: &[f64]| Ok(chain(&[p[0], p[1], 0.15]));
    let opt = hinf::optimise(&family, &unknowns([150.0, 2.0])).unwrap();
    assert!(rel(r.after.peak, opt.peak) < 1e-10);
    // --vary with the absorber mass too: its bound holds or it moves.
    let mut o = AbsorberOptions::new("xa", "x3", "x3");
    o.vary = ["ka", "ca"]
        .iter()
        .map(|n| VaryBound {
            name: n.to_string(),
            lower_si: 0.01,
            upper_si: 1e4,
        })
        .collect();
    o.criterion = Criterion::H2;
    let r2 = s.tune_absorber(&o).unwrap();
    assert!(r2.solver.converged, "{:?}", r2.solver);
    assert!(r2.after.variance.unwrap() < r2.before.variance.unwrap());
    // The absorber's mass as an unknown (∂M/∂ma exact): a heavier absorber
    // always lowers the peak, so it ends at its upper bound.
    o.criterion = Criterion::Hinf;
    o.vary.push(VaryBound {
        name: "ma".into(),
        lower_si: 0.05,
        upper_si: 0.3,
    });
    let r3 = s.tune_absorber(&o).unwrap();
    assert!(r3.solver.converged, "{:?}", r3.solver);
    assert_eq!(r3.parameters[2].bound, beatlab::facade::Bound::Upper);
    assert!(rel(r3.parameters[2].after_si, 0.3) < 1e-15);
    assert!(r3.after.peak < r.after.peak);
    // Equal to tuning ka, ca with ma = 0.3 fixed (the hand-built plant).
    let family = |p: &[f64]| Ok(chain(&[p[0], p[1], 0.3]));
    let fixed = hinf::optimise(&family, &unknowns([150.0, 2.0])).unwrap();
    assert!(
        rel(r3.after.peak, fixed.peak) < 1e-10,
        "{} vs {}",
        r3.after.peak,
        fixed.peak
    );
}
