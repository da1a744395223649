//! In-process timings of `beatlab map` (no process start, no files): the
//! 2000 × 2000 beat-period map of the paper's system (n = 2 closed form) and
//! of models/three-mass.toml (n = 3, general path), and a 500 × 500 map of the
//! paper's system forced onto the general path. End-to-end timings against
//! the Python baselines are in `bench/map.sh`.

use beatlab::model::Model;
use beatlab::study::{BeatMap, MapPath, ParamRange, Quantity, Spacing};

fn main() {
    divan::main();
}

fn map_of(model: &Model, x: &str, y: &str) -> BeatMap<'static> {
    let model: &'static Model = Box::leak(Box::new(model.clone()));
    let x = ParamRange::parse(x, Spacing::Linear, model).unwrap();
    let y = ParamRange::parse(y, Spacing::Linear, model).unwrap();
    BeatMap::new(model, x, y, Quantity::BeatPeriod).unwrap()
}

fn run(map: &BeatMap<'_>) -> usize {
    let mut cells = 0;
    map.run(|c| {
        cells += divan::black_box(c.values).len();
        Ok::<(), beatlab::Error>(())
    })
    .unwrap();
    cells
}

#[divan::bench(sample_count = 10)]
fn paper_2000x2000_closed_form(bencher: divan::Bencher) {
    let map = map_of(
        &Model::load("paper").unwrap(),
        "c1=100:8000:2000",
        "c2=100:8000:2000",
    );
    bencher.bench(|| run(&map));
}

#[divan::bench(sample_count = 10)]
fn paper_500x500_general(bencher: divan::Bencher) {
    let map = map_of(
        &Model::load("paper").unwrap(),
        "c1=100:8000:500",
        "c2=100:8000:500",
    )
    .with_path(MapPath::General);
    bencher.bench(|| run(&map));
}

#[divan::bench(sample_count = 10)]
fn three_mass_2000x2000_general(bencher: divan::Bencher) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/three-mass.toml");
    let map = map_of(
        &Model::load(path).unwrap(),
        "k1=100:5000:2000",
        "k2=100:5000:2000",
    );
    bencher.bench(|| run(&map));
}
