//! Every number the paper prints, beside beatlab's value.
//!
//! A printed value matches when beatlab's value rounds to it at the printed
//! precision: |beatlab − paper| ≤ ½·10^(−decimals) (with 1e-9 relative slack
//! for the binary representation of the printed decimal). Mode shapes are
//! defined up to sign; the paper prints Φ₁ with both components negative and
//! beatlab normalises the first component to be positive, so Φ₁ is compared
//! after flipping the sign (stated in the note).

use beatlab::facade::ModalResult as ModesReport;
use serde::Serialize;

/// One printed number and beatlab's value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperNumber {
    /// What it is (`a11 (kg)`, `ω1 (rad/s)`, …).
    pub quantity: String,
    /// The value as the paper prints it.
    pub paper: f64,
    /// beatlab's value (full precision).
    pub beatlab: f64,
    /// Decimal places the paper prints.
    pub decimals: i32,
    /// Whether beatlab's value rounds to the paper's.
    #[serde(rename = "match")]
    pub matches: bool,
    /// Remarks (sign conventions, typos).
    pub note: String,
}

/// One row: the paper's printed value against beatlab's, matched when
/// beatlab's rounds to the printed one at `decimals` places.
pub fn entry(quantity: &str, paper: f64, beatlab: f64, decimals: i32, note: &str) -> PaperNumber {
    let half = 0.5 * 10f64.powi(-decimals);
    PaperNumber {
        quantity: quantity.to_string(),
        paper,
        beatlab,
        decimals,
        matches: (beatlab - paper).abs() <= half + 1e-9 * paper.abs(),
        note: note.to_string(),
    }
}

/// The table for a modal report of the paper's system (n = 2).
///
/// # Panics
/// If the report is not of a 2-DOF model solved densely.
pub fn paper_numbers(r: &ModesReport) -> Vec<PaperNumber> {
    assert_eq!(
        r.coordinates.len(),
        2,
        "the paper's numbers are for its 2-DOF system"
    );
    let d = r.dense().expect("the paper's modes are solved densely");
    let (m, k) = (&d.mass_matrix, &d.stiffness_matrix);
    let p = d
        .characteristic_polynomial
        .expect("n = 2 has a characteristic polynomial");
    let (m1, m2) = (&r.modes[0], &r.modes[1]);
    let ratio = |m: &beatlab::modal::Mode| m.amplitude_ratios[1].unwrap_or(f64::NAN);
    let flip = "the paper prints Φ₁ = (−0.9765, −0.2154); a shape's sign is arbitrary and beatlab's first component is positive, so −Φ₁ is compared";
    vec![
        entry("a11 = m1 + 3/2·m3 (kg)", 14.0, m[(0, 0)], 0, ""),
        entry("a12 = 3/4·m3 (kg)", 6.0, m[(0, 1)], 0, ""),
        entry("a22 = m2 + 3/8·m3 (kg)", 6.0, m[(1, 1)], 0, ""),
        entry("c11 = c1 + c3 (N/m)", 5000.0, k[(0, 0)], 0, ""),
        entry("c12 = c3/2 (N/m)", 1500.0, k[(0, 1)], 0, ""),
        entry("c22 = c2 + c3/4 (N/m)", 4750.0, k[(1, 1)], 0, ""),
        entry("A (kg²)", 48.0, p.a, 0, "the paper's formula A = a11·c22 − a12² is a typo; its value 48 is a11·a22 − a12² = det M"),
        entry("B (kg·N/m)", 78500.0, p.b, 0, ""),
        entry("C (N²/m²)", 21_500_000.0, p.c, 0, ""),
        entry("k1² (rad²/s²)", 347.88895, m1.eigenvalue, 5, ""),
        entry("k2² (rad²/s²)", 1287.52772, m2.eigenvalue, 5, ""),
        entry("ω1 (rad/s)", 18.6518, m1.omega_rad_s, 4, ""),
        entry("ω2 (rad/s)", 35.8821, m2.omega_rad_s, 4, ""),
        entry("f1 (Hz)", 2.97, m1.frequency_hz, 2, ""),
        entry("f2 (Hz)", 5.71, m2.frequency_hz, 2, ""),
        entry("Φ1[1]", -0.9765, -m1.shape_unit[0], 4, flip),
        entry("Φ1[2]", -0.2154, -m1.shape_unit[1], 4, flip),
        entry("Φ2[1]", 0.4312, m2.shape_unit[0], 4, "unit-length shape"),
        entry("Φ2[2]", -0.9023, m2.shape_unit[1], 4, "unit-length shape"),
        entry("r1 = A2/A1 of mode 1", 0.2206, ratio(m1), 4, ""),
        entry("r2 = A2/A1 of mode 2", -2.09, ratio(m2), 2, ""),
    ]
}
