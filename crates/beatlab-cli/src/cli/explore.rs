//! `beatlab explore`: the explorer's arguments.

use super::ModelArgs;
use clap::Args;

/// `beatlab explore`.
#[derive(Debug, Args)]
pub struct ExploreArgs {
    #[command(flatten)]
    pub model: ModelArgs,

    /// The port to listen on (0: any free port, printed at start).
    #[arg(long, value_name = "N", default_value_t = 8765)]
    pub port: u16,

    /// Open the page in the default browser once the server listens.
    #[arg(long)]
    pub open: bool,

    /// Listen on this address instead of 127.0.0.1. Any address other than
    /// loopback requires the random token printed in the URL on every
    /// request.
    #[arg(long, value_name = "ADDR")]
    pub bind: Option<std::net::IpAddr>,
}
