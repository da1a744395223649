//! The crossover between the allocation-free Jacobi kernel of
//! `beatlab::linalg::small` and faer's symmetric eigensolver: eigenvalues of
//! one symmetric positive definite n × n matrix (a fixed well-conditioned
//! one per n), per call, as the map engine makes them once per grid cell.
//! `JACOBI_MAX_DOF` is set from this measurement (see bench/README.md).

use beatlab::linalg::small::{jacobi_eigen, jacobi_eigenvalues};

fn main() {
    divan::main();
}

const SIZES: [usize; 10] = [2, 3, 4, 5, 6, 8, 12, 16, 24, 32];

/// B Bᵀ + n·I with B from a fixed linear congruential sequence.
fn matrix(n: usize) -> Vec<f64> {
    let mut state = 12345u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let b: Vec<f64> = (0..n * n).map(|_| next()).collect();
    let mut a = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            a[i * n + j] = (0..n).map(|p| b[i * n + p] * b[j * n + p]).sum();
        }
        a[i * n + i] += n as f64;
    }
    a
}

#[divan::bench(args = SIZES)]
fn jacobi(bencher: divan::Bencher, n: usize) {
    let a = matrix(n);
    let mut work = a.clone();
    let mut ev = vec![0.0; n];
    bencher.bench_local(|| {
        work.copy_from_slice(&a);
        jacobi_eigenvalues(divan::black_box(&mut work), n, &mut ev).unwrap();
        divan::black_box(ev[0])
    });
}

#[divan::bench(args = SIZES)]
fn faer_self_adjoint(bencher: divan::Bencher, n: usize) {
    let a = matrix(n);
    bencher.bench_local(|| {
        let m = faer::Mat::from_fn(n, n, |i, j| a[i * n + j]);
        let ev = divan::black_box(m)
            .self_adjoint_eigenvalues(faer::Side::Lower)
            .unwrap();
        divan::black_box(ev[0])
    });
}

/// Eigenvalues and eigenvectors by Jacobi (the rotations accumulated): the
/// small-n path of the modal analysis's reduced eigenproblem.
#[divan::bench(args = SIZES)]
fn jacobi_with_vectors(bencher: divan::Bencher, n: usize) {
    let a = matrix(n);
    let mut work = a.clone();
    let (mut ev, mut v, mut scratch) = (vec![0.0; n], vec![0.0; n * n], vec![0.0; n * n]);
    bencher.bench_local(|| {
        work.copy_from_slice(&a);
        jacobi_eigen(
            divan::black_box(&mut work),
            n,
            &mut ev,
            &mut v,
            &mut scratch,
        )
        .unwrap();
        divan::black_box(v[0])
    });
}

/// faer's eigenvalues and eigenvectors (allocates).
#[divan::bench(args = SIZES)]
fn faer_self_adjoint_with_vectors(bencher: divan::Bencher, n: usize) {
    let a = matrix(n);
    bencher.bench_local(|| {
        let m = faer::Mat::from_fn(n, n, |i, j| a[i * n + j]);
        let evd = divan::black_box(m)
            .self_adjoint_eigen(faer::Side::Lower)
            .unwrap();
        divan::black_box(evd.U()[(0, 0)])
    });
}
