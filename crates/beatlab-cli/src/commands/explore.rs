//! `beatlab explore`: args → [`beatlab_explore::ExploreOptions`] → serve
//! until Ctrl-C.

use crate::cli::ExploreArgs;

/// Serves the explorer (skeleton: the server is being built, issue 29).
pub fn run(args: &ExploreArgs) -> anyhow::Result<()> {
    let _options = beatlab_explore::ExploreOptions {
        model: args.model.model.clone(),
        set: args.model.set.clone(),
        bind: args
            .bind
            .unwrap_or(beatlab_explore::ExploreOptions::default().bind),
        port: args.port,
    };
    anyhow::bail!("explore is not built yet (issue 29)")
}
