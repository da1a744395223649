//! **Not a stable API: for the crate's own tests** (`tests/unit/`).
//!
//! The unit tests of the CLI live in its integration-test binary (issue 27:
//! as `#[cfg(test)]` modules of the binary they made `cargo test` compile the
//! whole CLI a second time). They reach the items they test through this
//! module: each `__internals::a::b` re-exports the `pub` items of the private
//! module `a::b`. An item is `pub` inside its private module only so that it
//! can be re-exported here; outside the crate it is reachable only through
//! this hidden module, which may change in any release.

pub mod cli {
    pub use crate::cli::*;
}
pub mod commands {
    pub mod modes {
        pub mod extent {
            pub use crate::commands::modes::extent::*;
        }
    }
}
pub mod export {
    pub use crate::export::*;
    pub mod map {
        pub use crate::export::map::*;
    }
}
pub mod figures {
    pub use crate::figures::*;
}
pub mod format {
    pub use crate::format::*;
}
pub mod output {
    pub use crate::output::*;
    pub mod atomic {
        pub use crate::output::atomic::*;
    }
    pub mod commit {
        pub use crate::output::commit::*;
    }
    pub mod stale {
        pub use crate::output::stale::*;
    }
}
