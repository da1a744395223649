//! Tests of [`commit_all`]: rollback after a failed
//! rename, a previous version that cannot be kept, a folder appearing at a
//! target, symlinked targets.
//!
//! Moved from `crates/beatlab-cli/src/output/commit_tests.rs` (issue 27: the CLI compiles once).

use beatlab_cli::__internals::output::atomic::{hidden_name, AtomicFile};
use beatlab_cli::__internals::output::commit::commit_all;
use std::path::Path;

mod tests {
    use super::*;
    use std::collections::BTreeMap;
    use std::io::Write;

    /// Every file in `dir` (hidden ones too) with its contents.
    fn contents(dir: &Path) -> BTreeMap<String, String> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                let name = e.file_name().to_string_lossy().into_owned();
                (name, std::fs::read_to_string(e.path()).unwrap())
            })
            .collect()
    }

    fn staged(dir: &Path, name: &str, text: &str) -> AtomicFile {
        let mut f = AtomicFile::create(&dir.join(name)).unwrap();
        f.writer().write_all(text.as_bytes()).unwrap();
        f
    }

    fn before(dir: &Path) -> BTreeMap<String, String> {
        for (name, text) in [("a.csv", "old a"), ("b.csv", "old b"), ("c.csv", "old c")] {
            std::fs::write(dir.join(name), text).unwrap();
        }
        contents(dir)
    }

    /// A failure in the middle of a multi-file commit, after earlier files
    /// were already renamed over their targets: the temporary of the third
    /// of four files is removed behind the committer's back, so its rename
    /// fails. Every earlier file is rolled back (a new one removed, a
    /// replaced one restored from its hidden hard link), the failing one
    /// keeps its previous version, the last is never committed, and no
    /// temporary or hidden link is left.
    #[test]
    fn a_failed_commit_rolls_back_every_file() {
        let dir = tempfile::tempdir().unwrap();
        let old = before(dir.path());
        let files = vec![
            staged(dir.path(), "new.csv", "new file"),
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
            staged(dir.path(), "c.csv", "new c"),
        ];
        std::fs::remove_file(hidden_name(&dir.path().join("b.csv"), "tmp")).unwrap();
        let err = commit_all(files).unwrap_err();
        assert!(
            format!("{err:#}").contains(&format!(
                "cannot write {}",
                dir.path().join("b.csv").display()
            )),
            "{err:#}"
        );
        assert_eq!(contents(dir.path()), old);
    }

    /// The same when the failing target had no previous file.
    #[test]
    fn a_failed_commit_of_a_new_file_rolls_back_the_others() {
        let dir = tempfile::tempdir().unwrap();
        let old = before(dir.path());
        let files = vec![
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
            staged(dir.path(), "d.csv", "new d"),
            staged(dir.path(), "c.csv", "new c"),
        ];
        std::fs::remove_file(hidden_name(&dir.path().join("d.csv"), "tmp")).unwrap();
        assert!(commit_all(files).is_err());
        assert_eq!(contents(dir.path()), old);
    }

    /// A folder appearing at a target after its file was created stops the
    /// commit before anything is renamed, and the temporaries are removed.
    /// (A folder already there is refused by `AtomicFile::create`.)
    #[test]
    fn a_folder_in_the_way_touches_nothing() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("a.csv"), "old a").unwrap();
        let files = vec![
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
        ];
        std::fs::create_dir(dir.path().join("b.csv")).unwrap();
        let err = commit_all(files).unwrap_err();
        assert!(format!("{err:#}").contains("a folder of that name is in the way"));
        let names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect();
        assert_eq!(names, ["a.csv", "b.csv"]);
        assert_eq!(
            std::fs::read_to_string(dir.path().join("a.csv")).unwrap(),
            "old a"
        );
    }

    /// A successful commit replaces every file and leaves no hidden link.
    #[test]
    fn a_commit_replaces_every_file() {
        let dir = tempfile::tempdir().unwrap();
        before(dir.path());
        let files = vec![
            staged(dir.path(), "a.csv", "new a"),
            staged(dir.path(), "b.csv", "new b"),
            staged(dir.path(), "d.csv", "new d"),
        ];
        commit_all(files).unwrap();
        let want: BTreeMap<String, String> = [
            ("a.csv", "new a"),
            ("b.csv", "new b"),
            ("c.csv", "old c"),
            ("d.csv", "new d"),
        ]
        .map(|(n, t)| (n.to_string(), t.to_string()))
        .into_iter()
        .collect();
        assert_eq!(contents(dir.path()), want);
    }
}

mod backup_tests {
    use super::*;
    use std::io::Write;

    /// When the previous version of the second file cannot be kept (a
    /// folder holds its hidden name), nothing is replaced and the hidden
    /// link already made for the first file is removed.
    #[test]
    fn a_previous_version_that_cannot_be_kept_stops_the_commit() {
        let dir = tempfile::tempdir().unwrap();
        for name in ["a.csv", "b.csv"] {
            std::fs::write(dir.path().join(name), format!("old {name}")).unwrap();
        }
        let blocker = hidden_name(&dir.path().join("b.csv"), "old");
        std::fs::create_dir(&blocker).unwrap();
        std::fs::write(blocker.join("x"), "x").unwrap();
        let files: Vec<AtomicFile> = ["a.csv", "b.csv"]
            .iter()
            .map(|name| {
                let mut f = AtomicFile::create(&dir.path().join(name)).unwrap();
                f.writer().write_all(b"new").unwrap();
                f
            })
            .collect();
        let err = commit_all(files).unwrap_err();
        assert!(
            format!("{err:#}").contains("cannot keep its previous version"),
            "{err:#}"
        );
        let mut names: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        let blocker_name = blocker.file_name().unwrap().to_string_lossy().into_owned();
        assert_eq!(names, [blocker_name.as_str(), "a.csv", "b.csv"]);
        for name in ["a.csv", "b.csv"] {
            let text = std::fs::read_to_string(dir.path().join(name)).unwrap();
            assert_eq!(text, format!("old {name}"));
        }
    }
}

mod symlink_tests {
    use super::*;
    use std::io::Write;

    /// A commit through a symlink replaces the link's target (in the
    /// target's folder) and keeps the link; a rolled-back one restores the
    /// target's previous version.
    #[test]
    fn a_symlink_keeps_and_its_target_is_replaced_or_restored() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real");
        std::fs::create_dir(&real).unwrap();
        std::fs::write(real.join("a.csv"), "old a").unwrap();
        std::os::unix::fs::symlink(real.join("a.csv"), dir.path().join("a.csv")).unwrap();
        let stage = |text: &str| {
            let mut f = AtomicFile::create(&dir.path().join("a.csv")).unwrap();
            f.writer().write_all(text.as_bytes()).unwrap();
            f
        };
        // Rolled back: a second file's temporary is gone.
        let mut other = AtomicFile::create(&dir.path().join("b.csv")).unwrap();
        other.writer().write_all(b"b").unwrap();
        std::fs::remove_file(hidden_name(&dir.path().join("b.csv"), "tmp")).unwrap();
        assert!(commit_all(vec![stage("new a"), other]).is_err());
        assert_eq!(
            std::fs::read_to_string(real.join("a.csv")).unwrap(),
            "old a"
        );
        assert_eq!(std::fs::read_dir(&real).unwrap().count(), 1);
        // Committed.
        commit_all(vec![stage("new a")]).unwrap();
        assert!(std::fs::symlink_metadata(dir.path().join("a.csv"))
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(
            std::fs::read_to_string(real.join("a.csv")).unwrap(),
            "new a"
        );
        assert_eq!(std::fs::read_dir(&real).unwrap().count(), 1);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    }
}

mod lock_tests {
    use super::*;
    use std::io::Write;
    use std::time::Duration;

    /// A commit waits while another open description of its folder holds
    /// an exclusive flock (as another process's commit does), and completes
    /// once it is released: commits into one folder take turns.
    #[test]
    fn a_commit_waits_for_the_folders_lock() {
        let dir = tempfile::tempdir().unwrap();
        let holder = std::fs::File::open(dir.path()).unwrap();
        holder.lock().unwrap();
        let path = dir.path().join("a.csv");
        let mut f = AtomicFile::create(&path).unwrap();
        f.writer().write_all(b"new").unwrap();
        let committer = std::thread::spawn(move || commit_all(vec![f]).unwrap());
        std::thread::sleep(Duration::from_millis(300));
        assert!(!path.exists(), "committed while the folder was locked");
        drop(holder);
        committer.join().unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
    }
}
