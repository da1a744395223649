//! Moved from `crates/beatlab/src/facade/mod.rs` (its `test_models` module; issue 27: the library compiles once).
//!
//! The test models the facade's tests share, each with its closed form.

use beatlab::facade::Study;
use beatlab::model::Model;

/// Two unit masses, k = 100 N/m to the ground on each side, k2 = 10 N/m
/// between: ω₁² = k, ω₂² = k + 2k2 (rad²/s²), shapes (1, ±1)/√2.
pub(crate) const PAIR: &str = r#"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "100 N/m"
k2 = "10 N/m"
[[inertia]]
value = "m"
velocity = { x1 = 1 }
[[inertia]]
value = "m"
velocity = { x2 = 1 }
[[spring]]
value = "k"
stretch = { x1 = 1 }
[[spring]]
value = "k"
stretch = { x2 = 1 }
[[spring]]
value = "k2"
stretch = { x1 = 1, x2 = -1 }
"#;

/// m = 2 kg, k = 800 N/m, c = 8 N·s/m: ωₙ = 20 rad/s, ζ = 0.1.
pub(crate) const SDOF: &str = r#"
coordinates = ["x"]
[parameters]
m = "2 kg"
k = "800 N/m"
c = "8 N*s/m"
[[inertia]]
value = "m"
velocity = { x = 1 }
[[spring]]
value = "k"
stretch = { x = 1 }
[[damper]]
value = "c"
rate = { x = 1 }
"#;

/// The study of a model written as TOML.
pub(crate) fn study(text: &str) -> Study {
    Study::new(Model::from_toml(text).unwrap())
}
