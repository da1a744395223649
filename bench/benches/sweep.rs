//! In-process timings of the streamed sweep (no process start, no files):
//! 10⁵ points of the paper's system (c3 swept, n = 2 closed form) and of
//! models/three-mass.toml (k2 swept, n = 3), columns and veering detection,
//! against the whole sweep (`Study::sweep`, the full modal analysis per
//! point) on 10⁴ points. End-to-end timings against numpy are in
//! `bench/sweep.sh`.

use beatlab::facade::{ParamRange, Spacing, SweepChunk, SweepOptions, CHUNK_POINTS};
use beatlab::Study;

fn main() {
    divan::main();
}

fn study_and_range(model: &str, range: &str) -> (Study, ParamRange) {
    let study = Study::load(model).unwrap();
    let range = ParamRange::parse(range, Spacing::Linear, study.model()).unwrap();
    (study, range)
}

fn streamed(study: &Study, range: &ParamRange) -> usize {
    let plan = study.sweep_plan(range, &SweepOptions::default()).unwrap();
    let mut points = 0;
    plan.run(CHUNK_POINTS, |c: SweepChunk<'_>| {
        points += divan::black_box(c.omega_rad_s).len();
        Ok::<(), beatlab::Error>(())
    })
    .unwrap();
    points
}

#[divan::bench(sample_count = 10)]
fn paper_streamed_100k(bencher: divan::Bencher) {
    let (study, range) = study_and_range("paper", "c3=100:20000:100000");
    bencher.bench(|| streamed(&study, &range));
}

#[divan::bench(sample_count = 10)]
fn three_mass_streamed_100k(bencher: divan::Bencher) {
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/three-mass.toml");
    let (study, range) = study_and_range(model, "k2=250:1000:100000");
    bencher.bench(|| streamed(&study, &range));
}

#[divan::bench(sample_count = 5)]
fn paper_whole_10k(bencher: divan::Bencher) {
    let (study, range) = study_and_range("paper", "c3=100:20000:10000");
    bencher.bench(|| {
        study
            .sweep(&range, &SweepOptions::default())
            .unwrap()
            .points
            .len()
    });
}
