//! The library's own tests of its modules' internals, moved out of
//! `crates/beatlab/src` (issue 27): as `#[cfg(test)]` modules they made
//! `cargo test` compile the whole library a second time, as its unit-test
//! harness; here they link the library the first build made. Each file is the
//! test module of one library module (named by its path, `sparse_kernels` for
//! `sparse::kernels`) and reaches that module's tested items through
//! `beatlab::__internals` (not a stable API) or the public API.
//! `tests_stay_out_of_the_library` (below) fails on any test left in `src/`.

#[path = "unit/alloc.rs"]
mod alloc;
#[path = "unit/buffer.rs"]
mod buffer;
#[path = "unit/damping_rayleigh.rs"]
mod damping_rayleigh;
#[path = "unit/error_number.rs"]
mod error_number;
#[path = "unit/expr.rs"]
mod expr;
#[path = "unit/expr_lower_tests.rs"]
mod expr_lower_tests;
#[path = "unit/facade_frf.rs"]
mod facade_frf;
#[path = "unit/facade_map.rs"]
mod facade_map;
#[path = "unit/facade_modes.rs"]
mod facade_modes;
#[path = "unit/facade_modes_shift.rs"]
mod facade_modes_shift;
#[path = "unit/facade_response.rs"]
mod facade_response;
#[path = "unit/facade_sweep.rs"]
mod facade_sweep;
#[path = "unit/facade_sweep_dense.rs"]
mod facade_sweep_dense;
#[path = "unit/facade_sweep_points.rs"]
mod facade_sweep_points;
#[path = "unit/facade_sweep_stream.rs"]
mod facade_sweep_stream;
#[path = "unit/facade_sweep_valleys.rs"]
mod facade_sweep_valleys;
#[path = "unit/facade_test_models.rs"]
pub(crate) mod facade_test_models;
#[path = "unit/frf_scaled.rs"]
mod frf_scaled;
#[path = "unit/grid.rs"]
mod grid;
#[path = "unit/integrate_budget.rs"]
mod integrate_budget;
#[path = "unit/linalg.rs"]
mod linalg;
#[path = "unit/linalg_band.rs"]
mod linalg_band;
#[path = "unit/linalg_csr.rs"]
mod linalg_csr;
#[path = "unit/linalg_eigh.rs"]
mod linalg_eigh;
#[path = "unit/linalg_pow2.rs"]
mod linalg_pow2;
#[path = "unit/linalg_profile.rs"]
mod linalg_profile;
#[path = "unit/linalg_small.rs"]
mod linalg_small;
#[path = "unit/linalg_small_testing.rs"]
mod linalg_small_testing;
#[path = "unit/modal_beat.rs"]
mod modal_beat;
#[path = "unit/modal_charpoly.rs"]
mod modal_charpoly;
#[path = "unit/modal_compensated.rs"]
mod modal_compensated;
#[path = "unit/modal_eigen.rs"]
mod modal_eigen;
#[path = "unit/modal_factor.rs"]
mod modal_factor;
#[path = "unit/modal_probes.rs"]
mod modal_probes;
#[path = "unit/modal_products.rs"]
mod modal_products;
#[path = "unit/modal_scale_tests.rs"]
mod modal_scale_tests;
#[path = "unit/model_coordinates.rs"]
mod model_coordinates;
#[path = "unit/model_energy.rs"]
mod model_energy;
#[cfg(unix)]
#[path = "unit/model_input_file.rs"]
mod model_input_file;
#[path = "unit/model_matrix_file.rs"]
mod model_matrix_file;
#[path = "unit/model_matrix_file_mtx.rs"]
mod model_matrix_file_mtx;
#[path = "unit/model_matrix_file_mtx_parallel.rs"]
mod model_matrix_file_mtx_parallel;
#[path = "unit/model_matrix_file_npy.rs"]
mod model_matrix_file_npy;
#[cfg(unix)]
#[path = "unit/model_matrix_file_read.rs"]
mod model_matrix_file_read;
#[path = "unit/model_parameters.rs"]
mod model_parameters;
#[path = "unit/model_sparse_assembly.rs"]
mod model_sparse_assembly;
#[path = "unit/model_system.rs"]
mod model_system;
#[path = "unit/model_walk_tests.rs"]
mod model_walk_tests;
#[path = "unit/npy.rs"]
mod npy;
#[path = "unit/npy_read.rs"]
mod npy_read;
#[path = "unit/rules.rs"]
mod rules;
#[path = "unit/simd.rs"]
mod simd;
#[path = "unit/simulation_balance.rs"]
mod simulation_balance;
#[path = "unit/simulation_lines.rs"]
mod simulation_lines;
#[path = "unit/sparse.rs"]
mod sparse;
#[path = "unit/sparse_band.rs"]
mod sparse_band;
#[path = "unit/sparse_checks.rs"]
mod sparse_checks;
#[path = "unit/sparse_columns.rs"]
mod sparse_columns;
#[path = "unit/sparse_matrix_csr.rs"]
mod sparse_matrix_csr;
#[path = "unit/sparse_omega.rs"]
mod sparse_omega;
#[path = "unit/sparse_residual.rs"]
mod sparse_residual;
#[path = "unit/sparse_twisted.rs"]
mod sparse_twisted;
#[path = "unit/spectrum.rs"]
mod spectrum;
#[path = "unit/spectrum_nyquist.rs"]
mod spectrum_nyquist;
#[path = "unit/spectrum_peaks.rs"]
mod spectrum_peaks;
#[path = "unit/spectrum_phase.rs"]
mod spectrum_phase;
#[path = "unit/study_cell.rs"]
mod study_cell;
#[path = "unit/study_coalescence.rs"]
mod study_coalescence;
#[path = "unit/study_coalescence_seeds.rs"]
mod study_coalescence_seeds;
#[path = "unit/study_engine_assembly.rs"]
mod study_engine_assembly;
#[path = "unit/study_engine_pencil.rs"]
mod study_engine_pencil;
#[path = "unit/study_engine_rows.rs"]
mod study_engine_rows;
#[path = "unit/study_kernels_scan.rs"]
mod study_kernels_scan;
#[path = "unit/study_kernels_sym3.rs"]
mod study_kernels_sym3;
#[path = "unit/study_kernels_trig.rs"]
mod study_kernels_trig;
#[path = "unit/study_range.rs"]
mod study_range;
#[path = "unit/symbolic.rs"]
mod symbolic;
#[path = "unit/text.rs"]
mod text;
#[path = "unit/units.rs"]
mod units;

/// No test may live in `src/` again: `[lib] test = false` (Cargo.toml) means
/// such a test would never be compiled or run.
#[test]
fn tests_stay_out_of_the_library() {
    // Also the other crates built with `[lib] test = false` (beatlab-paper,
    // beatlab-explore, beatlab-plot, and beatlab-cli, whose binary has
    // `test = false` too), where a unit test would silently never run.
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = 0;
    let mut stack = vec![
        here.join("../beatlab/src"),
        here.join("../beatlab-paper/src"),
        here.join("../beatlab-explore/src"),
        here.join("../beatlab-plot/src"),
        here.join("../beatlab-cli/src"),
    ];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files += 1;
                let text = std::fs::read_to_string(&path).unwrap();
                for (i, line) in text.lines().enumerate() {
                    let l = line.trim_start();
                    let test_attr = l.starts_with("#[test]")
                        || ((l.starts_with("#[cfg") || l.starts_with("#![cfg"))
                            && l.contains("test"));
                    assert!(
                        !test_attr,
                        "{}:{}: `{l}`: a library's tests go to its tests/ (issue 27)",
                        path.display(),
                        i + 1
                    );
                }
            }
        }
    }
    assert!(files > 100, "only {files} source files under src/");
}

/// Every file of `tests/unit/` is compiled: named by a `#[path]` here or in
/// another file of `tests/unit/` (a test module's own submodule).
#[test]
fn every_unit_test_file_is_a_module() {
    crate::listed::every_unit_file_is_listed(env!("CARGO_MANIFEST_DIR"), 50);
}
