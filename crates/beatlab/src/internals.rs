//! **Not a stable API: for the crate's own tests** (`tests/unit/`).
//!
//! The tests of the library's internals live in its integration-test binary
//! (issue 27: as `#[cfg(test)]` modules in `src/` they made `cargo test`
//! compile the whole library a second time). They reach the items they test
//! through this module: each `__internals::a::b` re-exports the `pub` items of
//! the private module `a::b`. An item is `pub` inside its private module only
//! so that it can be re-exported here; outside the crate it is reachable only
//! through this hidden module, which may change in any release.

pub mod error {
    pub mod number {
        pub use crate::error::number::*;
    }
}
pub mod facade {
    pub mod frf {
        pub use crate::facade::frf::*;
    }
    pub mod map {
        pub use crate::facade::map::*;
    }
    pub mod modes {
        pub use crate::facade::modes::*;
        pub mod shift {
            pub use crate::facade::modes::shift::*;
        }
    }
    pub mod response {
        pub use crate::facade::response::*;
    }
    pub mod sweep {
        pub use crate::facade::sweep::*;
        pub mod dense {
            pub use crate::facade::sweep::dense::*;
        }
        pub mod points {
            pub use crate::facade::sweep::points::*;
        }
        pub mod stream {
            pub use crate::facade::sweep::stream::*;
        }
        pub mod valleys {
            pub use crate::facade::sweep::valleys::*;
        }
    }
}
pub mod frf {
    pub mod scaled {
        pub use crate::frf::scaled::*;
    }
}
pub mod linalg {
    pub mod band {
        pub use crate::linalg::band::*;
        pub mod reduce {
            pub use crate::linalg::band::reduce::*;
        }
        pub mod storage {
            pub use crate::linalg::band::storage::*;
        }
        pub mod tridiag {
            pub use crate::linalg::band::tridiag::*;
        }
    }
    pub mod csr {
        pub use crate::linalg::csr::*;
    }
    pub mod eigh {
        pub use crate::linalg::eigh::*;
    }
    pub mod pow2 {
        pub use crate::linalg::pow2::*;
    }
    pub mod profile {
        pub mod band {
            pub use crate::linalg::profile::band::*;
        }
        pub mod lanczos {
            pub use crate::linalg::profile::lanczos::*;
        }
        pub mod pattern {
            pub use crate::linalg::profile::pattern::*;
        }
        pub mod rcm {
            pub use crate::linalg::profile::rcm::*;
        }
    }
    pub mod small {
        pub mod jacobi {
            pub use crate::linalg::small::jacobi::*;
        }
    }
}
pub mod buffer {
    pub use crate::buffer::*;
}

pub mod modal {
    pub mod accuracy {
        pub use crate::modal::accuracy::*;
    }
    pub mod beat {
        pub use crate::modal::beat::*;
    }
    pub mod charpoly {
        pub use crate::modal::charpoly::*;
    }
    pub mod checks {
        pub use crate::modal::checks::*;
    }
    pub mod compensated {
        pub use crate::modal::compensated::*;
    }
    pub mod eigen {
        pub use crate::modal::eigen::*;
        pub mod reduce {
            pub use crate::modal::eigen::reduce::*;
        }
        pub mod spectrum {
            pub use crate::modal::eigen::spectrum::*;
        }
    }
    pub mod factor {
        pub use crate::modal::factor::*;
    }
    pub mod graded {
        pub use crate::modal::graded::*;
    }
    pub mod large {
        pub use crate::modal::large::*;
    }
    pub mod probes {
        pub use crate::modal::probes::*;
    }
    pub mod products {
        pub use crate::modal::products::*;
    }
}
pub mod model {
    pub mod assembly {
        pub use crate::model::assembly::*;
    }
    pub mod coordinates {
        pub use crate::model::coordinates::*;
    }
    pub mod input_file {
        pub use crate::model::input_file::*;
    }
    pub mod matrix_file {
        pub mod canonical {
            pub use crate::model::matrix_file::canonical::*;
        }
        pub mod mtx {
            pub use crate::model::matrix_file::mtx::*;
        }
        pub mod mtx_parallel {
            pub use crate::model::matrix_file::mtx_parallel::*;
        }
        pub mod npy {
            pub use crate::model::matrix_file::npy::*;
        }
        pub mod read {
            pub use crate::model::matrix_file::read::*;
        }
    }
    pub mod sparse_assembly {
        pub use crate::model::sparse_assembly::*;
    }
    pub mod system {
        pub use crate::model::system::*;
    }
}
pub mod simd {
    pub use crate::simd::*;
}
pub mod simulation {
    pub mod balance {
        pub use crate::simulation::balance::*;
    }
}
pub mod sparse {
    pub mod band {
        pub use crate::sparse::band::*;
    }
    pub mod checks {
        pub use crate::sparse::checks::*;
    }
    pub mod columns {
        pub use crate::sparse::columns::*;
    }
    pub mod faer_factor {
        pub use crate::sparse::faer_factor::*;
    }
    pub mod kernels {
        pub use crate::sparse::kernels::*;
    }
    pub mod lanczos {
        pub use crate::sparse::lanczos::*;
    }
    pub mod matrix {
        pub use crate::sparse::matrix::*;
        pub mod csr {
            pub use crate::sparse::matrix::csr::*;
        }
    }
    pub mod omega {
        pub use crate::sparse::omega::*;
    }
    pub mod pivot {
        pub use crate::sparse::pivot::*;
    }
    pub mod residual {
        pub use crate::sparse::residual::*;
    }
    pub mod twisted {
        pub use crate::sparse::twisted::*;
    }
}
pub mod study {
    pub mod cell {
        pub use crate::study::cell::*;
    }
    pub mod coalescence {
        pub mod seeds {
            pub use crate::study::coalescence::seeds::*;
        }
    }
    pub mod engine {
        pub mod assembly {
            pub use crate::study::engine::assembly::*;
        }
        pub mod pencil {
            pub use crate::study::engine::pencil::*;
        }
        pub mod rows {
            pub use crate::study::engine::rows::*;
        }
    }
    pub mod grid {
        pub use crate::study::grid::*;
    }
    pub mod kernels {
        pub mod scan {
            pub use crate::study::kernels::scan::*;
        }
        pub mod sym3 {
            pub use crate::study::kernels::sym3::*;
        }
        pub mod trig {
            pub use crate::study::kernels::trig::*;
        }
    }
}
