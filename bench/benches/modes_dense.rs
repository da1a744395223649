//! In-process timings of the dense modal analysis at n ≈ 1000 (issue 26),
//! without process start-up, files or output: the counterpart of
//! `bench/python/compare_modes_dense.py`, which times `scipy.linalg.eigh`
//! in one Python process on the same matrices and prints the ratios.
//!
//! The matrices are the cases of `bench/python/large_cases.py` (scikit-fem
//! plate with consistent and with lumped mass, in scikit-fem's node order;
//! a dense SPD pencil), written as `fe.toml`, `fe-lumped.toml` and
//! `dense.toml` (n ≈ 1000, or `--size N`) by
//! `python3 bench/python/compare_modes_dense.py --write-only` into
//! `$BEATLAB_BENCH_DATA` (default `target/bench-data/modes-dense`). Without
//! them this bench prints how to make them and measures nothing.
//!
//! - `modal_analysis`: `ModalAnalysis::new` on the assembled system — the
//!   solve, every self-check and the relative-accuracy certificate;
//! - `study_modes`: the facade's `Study::modes` with `Shapes::Omit` —
//!   assembly of M and K from the file data in memory, the analysis and the
//!   result (what `beatlab modes --no-shapes` computes before writing).

use beatlab::facade::{ModesOptions, Shapes};
use beatlab::modal::ModalAnalysis;
use beatlab::Study;
use std::path::PathBuf;

/// The model files the bench reads (see the module doc).
const CASES: [&str; 3] = ["fe", "fe-lumped", "dense"];

fn data_dir() -> PathBuf {
    std::env::var_os("BEATLAB_BENCH_DATA").map_or_else(
        || {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../target/bench-data/modes-dense"
            ))
        },
        PathBuf::from,
    )
}

fn model_path(case: &str) -> String {
    data_dir()
        .join(format!("{case}.toml"))
        .to_string_lossy()
        .into_owned()
}

fn main() {
    let missing: Vec<String> = CASES
        .iter()
        .map(|c| model_path(c))
        .filter(|p| !std::path::Path::new(p).exists())
        .collect();
    if !missing.is_empty() {
        eprintln!(
            "modes_dense: no matrices ({} missing); make them with\n  \
             python3 bench/python/compare_modes_dense.py --write-only\n\
             (or set BEATLAB_BENCH_DATA to a folder holding them). Nothing measured.",
            missing.join(", ")
        );
        return;
    }
    divan::main();
}

#[divan::bench(args = CASES, sample_count = 5, sample_size = 1)]
fn modal_analysis(bencher: divan::Bencher, case: &str) {
    let system = Study::load(&model_path(case))
        .unwrap()
        .model()
        .assemble()
        .unwrap();
    bencher.bench(|| ModalAnalysis::new(divan::black_box(&system)).unwrap());
}

#[divan::bench(args = CASES, sample_count = 5, sample_size = 1)]
fn study_modes(bencher: divan::Bencher, case: &str) {
    let study = Study::load(&model_path(case)).unwrap();
    let options = ModesOptions {
        shapes: Shapes::Omit,
        ..ModesOptions::default()
    };
    bencher.bench(|| divan::black_box(&study).modes(&options).unwrap());
}
