//! Free response of the paper's system: exact modal superposition at 1e5
//! samples, and Dormand–Prince 5(4) at rtol 1e-10 (same grid), compared by
//! `bench/simulate.sh` with scipy's solve_ivp(method="DOP853", rtol=1e-10).

use beatlab::integrate::{simulate, Method, Rk45Options, StepControl};
use beatlab::modal::ModalAnalysis;
use beatlab::model::{Model, System};
use beatlab::response::TimeGrid;

fn main() {
    divan::main();
}

fn setup() -> (System, ModalAnalysis, TimeGrid) {
    let s = Model::load("paper").unwrap().assemble().unwrap();
    let m = ModalAnalysis::new(&s).unwrap();
    // 10 s at 0.1 ms: 100 001 samples.
    let grid = TimeGrid::new(10.0, 1e-4, 2).unwrap();
    (s, m, grid)
}

#[divan::bench]
fn exact_1e5(bencher: divan::Bencher) {
    let (s, m, grid) = setup();
    bencher.bench(|| {
        simulate(
            &s,
            &m,
            Method::Exact,
            &[0.01, 0.0],
            &[0.0, 0.0],
            divan::black_box(grid),
        )
        .unwrap()
    });
}

#[divan::bench(sample_count = 20)]
fn rk45_rtol_1e10_1e5(bencher: divan::Bencher) {
    let (s, m, grid) = setup();
    let opts = Rk45Options {
        control: StepControl::Adaptive {
            rtol: 1e-10,
            atol: 1e-13,
        },
        ..Default::default()
    };
    bencher.bench(|| {
        simulate(
            &s,
            &m,
            Method::Rk45(opts),
            &[0.01, 0.0],
            &[0.0, 0.0],
            divan::black_box(grid),
        )
        .unwrap()
    });
}

#[divan::bench]
fn modal_analysis_paper(bencher: divan::Bencher) {
    let (s, _, _) = setup();
    bencher.bench(|| ModalAnalysis::new(divan::black_box(&s)).unwrap());
}

#[divan::bench]
fn exact_1e5_reused_buffer(bencher: divan::Bencher) {
    use beatlab::response::{FreeResponse, Trajectory};
    let (s, m, grid) = setup();
    let r = FreeResponse::new(&s, &m, &[0.01, 0.0], &[0.0, 0.0]).unwrap();
    let mut tr = Trajectory::zeros(grid, 2);
    bencher.bench_local(|| r.sample_into(divan::black_box(&mut tr)));
}
