//! Moved from `crates/beatlab-cli/src/output/stale.rs` (its `tests` module; issue 27: the CLI compiles once).

use beatlab_cli::__internals::output::stale::*;
use std::time::{Duration, SystemTime};

#[test]
fn only_exact_hidden_names_have_an_owner() {
    assert_eq!(owner(".map.csv.tmp-1234"), Some(1234));
    assert_eq!(owner(".summary.json.old-7"), Some(7));
    assert_eq!(owner("..tmp-1"), None);
    for name in [
        "map.csv.tmp-1234",
        ".map.csv.tmp-",
        ".map.csv.tmp-01",
        ".map.csv.tmp-12a",
        ".map.csv.bak-12",
        ".map.csv.tmp-1-x",
        ".map.csv.tmp+12",
    ] {
        assert_eq!(owner(name), None, "{name}");
    }
}

/// This process started before now and after the epoch; a file
/// modified now may be its; one from 1990 is not.
#[test]
fn a_live_process_owns_only_files_newer_than_itself() {
    let me = std::process::id();
    let s = started(me).expect("/proc is readable");
    assert!(s <= SystemTime::now() + Duration::from_secs(START_SLACK_S));
    assert!(written_by_live(me, Some(SystemTime::now())));
    let old = SystemTime::UNIX_EPOCH + Duration::from_secs(631_152_000);
    assert!(!written_by_live(me, Some(old)));
}
