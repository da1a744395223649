//! Moved from `crates/beatlab-cli/src/output/atomic.rs` (its `tests` module; issue 27: the CLI compiles once).

use beatlab_cli::__internals::output::atomic::*;
use std::io::Write;
use std::path::Path;

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Dropped uncommitted, a file removes its temporary and the folders
/// its creation made, and keeps the folder that was there.
#[test]
fn a_dropped_file_removes_its_temporary_and_new_folders() {
    let dir = tempfile::tempdir().unwrap();
    let mut f = AtomicFile::create(&dir.path().join("new/deeper/a.csv")).unwrap();
    f.writer().write_all(b"data").unwrap();
    assert!(dir
        .path()
        .join("new/deeper/.a.csv.tmp-".to_string() + &std::process::id().to_string())
        .is_file());
    drop(f);
    assert!(names(dir.path()).is_empty());
}

/// A folder at the target is refused before anything is created.
#[test]
fn a_folder_at_the_target_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("a.csv")).unwrap();
    let err = AtomicFile::create(&dir.path().join("a.csv")).err().unwrap();
    assert!(format!("{err:#}").contains("a folder of that name is in the way"));
    assert_eq!(names(dir.path()), ["a.csv"]);
}

/// A symlink's temporary is made next to its target, not next to the link.
#[test]
fn a_symlink_is_followed_to_its_target_folder() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("real")).unwrap();
    std::fs::write(dir.path().join("real/a.csv"), "old").unwrap();
    std::os::unix::fs::symlink("real/a.csv", dir.path().join("link.csv")).unwrap();
    let f = AtomicFile::create(&dir.path().join("link.csv")).unwrap();
    assert_eq!(f.real, dir.path().join("real/a.csv"));
    assert_eq!(
        f.tmp.as_deref(),
        Some(hidden_name(&f.real, "tmp").as_path())
    );
    assert!(f.tmp.as_ref().unwrap().is_file());
}

/// `start_writeback` and `sync_written` put what was buffered into the
/// temporary (and the commit still writes the rest and replaces the
/// target).
#[test]
fn writeback_and_early_sync_flush_into_the_temporary() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("a.csv");
    std::fs::write(&target, "old").unwrap();
    let mut f = AtomicFile::create(&target).unwrap();
    let tmp = f.tmp.clone().unwrap();
    f.writer().write_all(b"data").unwrap();
    assert_eq!(std::fs::read(&tmp).unwrap(), b"");
    f.start_writeback().unwrap();
    assert_eq!(std::fs::read(&tmp).unwrap(), b"data");
    f.writer().write_all(b",more").unwrap();
    f.sync_written().unwrap();
    assert_eq!(std::fs::read(&tmp).unwrap(), b"data,more");
    f.writer().write_all(b",last").unwrap();
    assert_eq!(std::fs::read(&target).unwrap(), b"old");
    beatlab_cli::__internals::output::commit_all(vec![f]).unwrap();
    assert_eq!(std::fs::read(&target).unwrap(), b"data,more,last");
    assert!(!tmp.exists());
}
