//! Hostile output paths through the real binary: `--out` onto a folder, into
//! a parent that cannot be created, into read-only places, onto `/dev/full`,
//! symlinks (followed, the link kept), FIFOs and `/dev/stdout` (written
//! straight into), failures that must keep earlier outputs, and SIGINT /
//! SIGTERM in the middle of a long map. Each failure asserts exit status 2,
//! the path named in the message, nothing on stdout and no file created or
//! changed; each case that must work asserts exit 0 and the bytes written.

mod common;

use common::beatlab;
use std::collections::BTreeMap;
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::{Duration, Instant};

const SWEEP: [&str; 3] = ["sweep", "--param", "c3=100:2000:5"];

/// One entry of a folder tree.
#[derive(Debug, PartialEq, Eq)]
enum Entry {
    File(Vec<u8>),
    Dir,
    Link(PathBuf),
    Special,
}

/// Everything under `dir` (hidden entries too), by relative path.
fn tree(dir: &Path) -> BTreeMap<PathBuf, Entry> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, Entry>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let rel = p.strip_prefix(root).unwrap().to_path_buf();
            let kind = std::fs::symlink_metadata(&p).unwrap().file_type();
            let entry = if kind.is_symlink() {
                Entry::Link(std::fs::read_link(&p).unwrap())
            } else if kind.is_dir() {
                walk(root, &p, out);
                Entry::Dir
            } else if kind.is_file() {
                Entry::File(std::fs::read(&p).unwrap())
            } else {
                Entry::Special
            };
            out.insert(rel, entry);
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Runs `beatlab args` (in `cwd`) and asserts the failure contract: exit
/// status 2, `path` named on stderr, nothing on stdout, and the tree under
/// `cwd` exactly as before.
#[track_caller]
fn fails_touching_nothing(cwd: &Path, args: &[&str], path: &str) -> String {
    let before = tree(cwd);
    let out = beatlab().current_dir(cwd).args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(
        stderr.contains(path),
        "{args:?}: {path} not named in {stderr}"
    );
    assert!(out.stdout.is_empty(), "{args:?}: stdout {:?}", out.stdout);
    assert_eq!(tree(cwd), before, "{args:?} changed files");
    stderr
}

#[track_caller]
fn succeeds(cwd: &Path, args: &[&str]) -> Output {
    let out = beatlab().current_dir(cwd).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Whether /sys is sysfs (which refuses new entries even to root); if not,
/// the read-only cases that use it are skipped, saying so.
fn sysfs() -> bool {
    let ok = Path::new("/sys/kernel").is_dir();
    if !ok {
        eprintln!("skipped: /sys is not sysfs here");
    }
    ok
}

fn args<'a>(head: &[&'a str], tail: &[&'a str]) -> Vec<&'a str> {
    head.iter().chain(tail).copied().collect()
}

/// The CSV `sweep` writes into a plain new file.
fn sweep_csv() -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    succeeds(dir.path(), &args(&SWEEP, &["--out", "plain.csv"]));
    std::fs::read(dir.path().join("plain.csv")).unwrap()
}

#[test]
fn sweep_out_onto_a_folder() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("s.csv")).unwrap();
    let err = fails_touching_nothing(dir.path(), &args(&SWEEP, &["--out", "s.csv"]), "s.csv");
    assert!(err.contains("a folder of that name is in the way"), "{err}");
}

#[test]
fn sweep_out_into_a_parent_that_cannot_be_created() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("plain"), "a file").unwrap();
    fails_touching_nothing(
        dir.path(),
        &args(&SWEEP, &["--out", "plain/sub/s.csv"]),
        "plain/sub/s.csv",
    );
}

/// sysfs refuses new files and folders even to root (tests run as root in
/// CI, where permission bits do not stop anything).
#[test]
fn sweep_out_into_a_read_only_place() {
    if !sysfs() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for out in ["/sys/beatlab-hostile.csv", "/sys/beatlab-hostile/s.csv"] {
        fails_touching_nothing(dir.path(), &args(&SWEEP, &["--out", out]), out);
        assert!(!Path::new(out).exists());
    }
}

/// A folder of mode 0o500 stops an ordinary user; root passes permission
/// bits, so when running as root only the success is checked (the
/// root-proof read-only case is `sweep_out_into_a_read_only_place`).
#[test]
fn sweep_out_into_a_folder_without_write_permission() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let locked = dir.path().join("locked");
    std::fs::create_dir(&locked).unwrap();
    std::fs::write(locked.join("s.csv"), "old").unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o500)).unwrap();
    let run = args(&SWEEP, &["--out", "locked/s.csv"]);
    // SAFETY: geteuid only reads the process's user id.
    if unsafe { libc::geteuid() } == 0 {
        succeeds(dir.path(), &run);
        assert_eq!(std::fs::read(locked.join("s.csv")).unwrap(), sweep_csv());
    } else {
        let err = fails_touching_nothing(dir.path(), &run, "locked/s.csv");
        assert!(err.contains("Permission denied"), "{err}");
    }
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o700)).unwrap();
}

/// Disk full: the write fails at the flush, exit 2, and the device node is
/// still a device (it is written into, never replaced).
#[test]
fn sweep_out_onto_dev_full() {
    let dir = tempfile::tempdir().unwrap();
    let err = fails_touching_nothing(
        dir.path(),
        &args(&SWEEP, &["--out", "/dev/full"]),
        "/dev/full",
    );
    assert!(err.contains("No space left on device"), "{err}");
    let meta = std::fs::symlink_metadata("/dev/full").unwrap();
    assert!(meta.file_type().is_char_device());
}

#[test]
fn sweep_out_through_a_symlink_replaces_its_target() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("data")).unwrap();
    std::fs::write(dir.path().join("data/s.csv"), "old").unwrap();
    std::os::unix::fs::symlink("data/s.csv", dir.path().join("link.csv")).unwrap();
    std::os::unix::fs::symlink("link.csv", dir.path().join("link2.csv")).unwrap();
    succeeds(dir.path(), &args(&SWEEP, &["--out", "link2.csv"]));
    let t = tree(dir.path());
    assert_eq!(t[Path::new("link2.csv")], Entry::Link("link.csv".into()));
    assert_eq!(t[Path::new("link.csv")], Entry::Link("data/s.csv".into()));
    assert_eq!(t[Path::new("data/s.csv")], Entry::File(sweep_csv()));
    assert_eq!(t.len(), 4, "{:?}", t.keys());
}

#[test]
fn sweep_out_through_a_dangling_symlink_creates_its_target() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("data")).unwrap();
    std::os::unix::fs::symlink("data/new.csv", dir.path().join("link.csv")).unwrap();
    succeeds(dir.path(), &args(&SWEEP, &["--out", "link.csv"]));
    let t = tree(dir.path());
    assert_eq!(t[Path::new("link.csv")], Entry::Link("data/new.csv".into()));
    assert_eq!(t[Path::new("data/new.csv")], Entry::File(sweep_csv()));
    assert_eq!(t.len(), 3);
}

/// A dangling link into a folder that does not exist is refused: beatlab
/// does not create folders the user never named.
#[test]
fn sweep_out_through_a_symlink_into_a_missing_folder() {
    let dir = tempfile::tempdir().unwrap();
    std::os::unix::fs::symlink("nowhere/new.csv", dir.path().join("link.csv")).unwrap();
    let err = fails_touching_nothing(
        dir.path(),
        &args(&SWEEP, &["--out", "link.csv"]),
        "link.csv",
    );
    assert!(err.contains("nowhere"), "{err}");
}

#[test]
fn sweep_out_onto_a_symlink_loop() {
    let dir = tempfile::tempdir().unwrap();
    std::os::unix::fs::symlink("b.csv", dir.path().join("a.csv")).unwrap();
    std::os::unix::fs::symlink("a.csv", dir.path().join("b.csv")).unwrap();
    let err = fails_touching_nothing(dir.path(), &args(&SWEEP, &["--out", "a.csv"]), "a.csv");
    assert!(err.contains("symbolic links"), "{err}");
}

/// A device where `--out` expects a folder: refused, the node untouched.
#[test]
fn simulate_out_onto_a_device() {
    let dir = tempfile::tempdir().unwrap();
    let err = fails_touching_nothing(
        dir.path(),
        &["simulate", "--duration", "1", "--out", "/dev/full"],
        "/dev/full",
    );
    assert!(err.contains("not a folder"), "{err}");
    assert!(std::fs::symlink_metadata("/dev/full")
        .unwrap()
        .file_type()
        .is_char_device());
}

/// `--out` a symlink to a folder: the files go into the folder, the link
/// stays.
#[test]
fn map_out_onto_a_symlink_to_a_folder() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("real")).unwrap();
    std::os::unix::fs::symlink("real", dir.path().join("m")).unwrap();
    succeeds(
        dir.path(),
        &[
            "map",
            "--x",
            "c1=100:2000:5",
            "--y",
            "c2=100:2000:5",
            "--out",
            "m",
        ],
    );
    let t = tree(dir.path());
    assert_eq!(t[Path::new("m")], Entry::Link("real".into()));
    let names: Vec<_> = t.keys().map(|k| k.display().to_string()).collect();
    assert_eq!(
        names,
        [
            "m",
            "real",
            "real/map.csv",
            "real/map.npy",
            "real/summary.json"
        ]
    );
}

/// A FIFO read by another thread gets the bytes and stays a FIFO.
#[test]
fn sweep_out_into_a_fifo() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: `c` is a NUL-terminated path that outlives the call.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    succeeds(dir.path(), &args(&SWEEP, &["--out", "pipe"]));
    assert_eq!(reader.join().unwrap(), sweep_csv());
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// `--out /dev/stdout`: the CSV, then the report, on stdout.
#[test]
fn sweep_out_to_dev_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let out = succeeds(dir.path(), &args(&SWEEP, &["--out", "/dev/stdout"]));
    assert!(out.stdout.starts_with(&sweep_csv()));
    assert!(tree(dir.path()).is_empty());
}

/// `| head`: the reader leaves early; head succeeds with the CSV's first
/// lines and beatlab ends by SIGPIPE, silently.
#[test]
fn sweep_out_to_dev_stdout_through_head() {
    let bin = assert_cmd::cargo::cargo_bin("beatlab");
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "'{}' sweep --param c3=100:2000:500 --out /dev/stdout | head -n 2",
            bin.display()
        ))
        .output()
        .unwrap();
    assert!(out.status.success());
    let csv = sweep_csv();
    let first_two: Vec<&[u8]> = csv.split(|&b| b == b'\n').take(2).collect();
    assert_eq!(
        out.stdout,
        [first_two[0], b"\n", first_two[1], b"\n"].concat()
    );
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn map_out_onto_a_file_where_a_folder_is_expected() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("m"), "a file").unwrap();
    fails_touching_nothing(
        dir.path(),
        &[
            "map",
            "--x",
            "c1=100:2000:5",
            "--y",
            "c2=100:2000:5",
            "--out",
            "m",
        ],
        "m/map.npy",
    );
}

#[test]
fn map_out_into_a_read_only_place() {
    if !sysfs() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = "/sys/beatlab-hostile-map";
    fails_touching_nothing(
        dir.path(),
        &[
            "map",
            "--x",
            "c1=100:2000:5",
            "--y",
            "c2=100:2000:5",
            "--out",
            out,
        ],
        out,
    );
}

/// A bad range fails before any folder is created.
#[test]
fn map_with_a_bad_range_creates_no_folder() {
    let dir = tempfile::tempdir().unwrap();
    fails_touching_nothing(
        dir.path(),
        &[
            "map",
            "--x",
            "c1=100:2000:0",
            "--y",
            "c2=100:2000:5",
            "--out",
            "new/dir",
        ],
        "--x",
    );
}

/// summary.json is blocked by a folder, after map.npy and map.csv were
/// streamed: their temporaries go, the previous outputs stay byte for byte.
#[test]
fn map_keeps_earlier_outputs_when_a_late_file_fails() {
    let dir = tempfile::tempdir().unwrap();
    let map = [
        "map",
        "--x",
        "c1=100:2000:5",
        "--y",
        "c2=100:2000:5",
        "--out",
        "m",
    ];
    succeeds(dir.path(), &map);
    std::fs::remove_file(dir.path().join("m/summary.json")).unwrap();
    std::fs::create_dir(dir.path().join("m/summary.json")).unwrap();
    let run = [
        "map",
        "--x",
        "c1=100:3000:7",
        "--y",
        "c2=100:3000:7",
        "--out",
        "m",
    ];
    let err = fails_touching_nothing(dir.path(), &run, "m/summary.json");
    assert!(err.contains("a folder of that name is in the way"), "{err}");
}

/// A new nested folder for a run that fails late (a folder in the way of
/// a file of the second level) is removed again, with everything in it.
#[test]
fn paper_removes_the_folders_of_a_failed_run() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("r")).unwrap();
    std::fs::write(dir.path().join("r/data"), "a file where data/ goes").unwrap();
    fails_touching_nothing(dir.path(), &["paper", "--out", "r"], "r/data");
}

#[test]
fn simulate_keeps_earlier_outputs_when_a_file_is_blocked() {
    let dir = tempfile::tempdir().unwrap();
    succeeds(dir.path(), &["simulate", "--duration", "1", "--out", "s"]);
    std::fs::remove_file(dir.path().join("s/summary.json")).unwrap();
    std::fs::create_dir(dir.path().join("s/summary.json")).unwrap();
    fails_touching_nothing(
        dir.path(),
        &["simulate", "--duration", "2", "--out", "s"],
        "s/summary.json",
    );
}

#[test]
fn simulate_with_a_bad_option_creates_no_folder() {
    let dir = tempfile::tempdir().unwrap();
    fails_touching_nothing(
        dir.path(),
        &["simulate", "--duration", "-1", "--out", "new/dir"],
        "duration",
    );
}

#[test]
fn plot_out_onto_a_folder() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("p.svg")).unwrap();
    fails_touching_nothing(dir.path(), &["plot", "1", "--out", "p.svg"], "p.svg");
}

#[test]
fn plot_out_into_a_read_only_place() {
    if !sysfs() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = "/sys/beatlab-hostile/p.svg";
    fails_touching_nothing(dir.path(), &["plot", "1", "--out", out], out);
}

#[test]
fn plot_out_through_a_symlink_replaces_its_target() {
    let dir = tempfile::tempdir().unwrap();
    succeeds(dir.path(), &["plot", "1", "--out", "plain.svg"]);
    let want = std::fs::read(dir.path().join("plain.svg")).unwrap();
    std::fs::write(dir.path().join("target.svg"), "old").unwrap();
    std::os::unix::fs::symlink("target.svg", dir.path().join("link.svg")).unwrap();
    succeeds(dir.path(), &["plot", "1", "--out", "link.svg"]);
    let t = tree(dir.path());
    assert_eq!(t[Path::new("link.svg")], Entry::Link("target.svg".into()));
    assert_eq!(t[Path::new("target.svg")], Entry::File(want));
    assert_eq!(t.len(), 3);
}

/// Starts a long map into `out` (under `cwd`), waits until its temporaries
/// appear in `watch`, sends `signal`, and returns the exit code.
fn interrupted_map(cwd: &Path, out: &str, watch: &Path, signal: i32) -> Option<i32> {
    let bin = assert_cmd::cargo::cargo_bin("beatlab");
    let mut child = std::process::Command::new(bin)
        .current_dir(cwd)
        .args(["map", "--x", "c1=100:8000:6000", "--y", "c2=100:8000:6000"])
        .args(["--quiet", "--out", out])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let is_temporary = |n: &str| n.starts_with('.') && n.contains(".tmp-");
    let start = Instant::now();
    let seen = loop {
        let found = std::fs::read_dir(watch).ok().is_some_and(|entries| {
            entries
                .flatten()
                .any(|e| is_temporary(&e.file_name().to_string_lossy()))
        });
        if found || start.elapsed() > Duration::from_secs(30) {
            break found;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let pid = child.id() as i32;
    // SAFETY: kill only sends `signal` to our own child `pid`; no memory is touched.
    unsafe { libc::kill(pid, signal) };
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            panic!("beatlab did not exit within 30 s of the signal");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    assert!(seen, "no temporary appeared within 30 s");
    status.code()
}

/// SIGTERM in the middle of a long map over earlier outputs: 143, no
/// temporary left, the earlier files byte-identical.
#[test]
fn sigterm_during_a_map_keeps_earlier_outputs() {
    let dir = tempfile::tempdir().unwrap();
    succeeds(
        dir.path(),
        &[
            "map",
            "--x",
            "c1=100:2000:5",
            "--y",
            "c2=100:2000:5",
            "--out",
            "m",
        ],
    );
    let before = tree(dir.path());
    let code = interrupted_map(dir.path(), "m", &dir.path().join("m"), libc::SIGTERM);
    assert_eq!(code, Some(143));
    assert_eq!(tree(dir.path()), before);
}

/// SIGINT in the middle of a long map into a new folder: 130, and the
/// folders the run created are gone.
#[test]
fn sigint_during_a_map_into_a_new_folder_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let code = interrupted_map(dir.path(), "new/m", &dir.path().join("new/m"), libc::SIGINT);
    assert_eq!(code, Some(130));
    assert!(tree(dir.path()).is_empty(), "{:?}", tree(dir.path()).keys());
}

// ---------------------------------------------------------------------------
// Issue 24 (cliio): concurrent runs into one folder, and the temporaries of
// killed runs.
// ---------------------------------------------------------------------------

/// The three files of a map in `dir`.
fn map_files(dir: &Path) -> [Vec<u8>; 3] {
    ["map.npy", "map.csv", "summary.json"].map(|f| std::fs::read(dir.join(f)).unwrap())
}

/// A small map with c3 = `c3` into `out`.
fn map_args(c3: &str, out: &str) -> Vec<String> {
    [
        "map",
        "--x",
        "c1=100:2000:40",
        "--y",
        "c2=100:2000:40",
        "--quiet",
        "--set",
        &format!("c3={c3}"),
        "--out",
        out,
    ]
    .map(String::from)
    .to_vec()
}

/// Runs into one folder at once leave it holding one run's files, never a
/// mix: 40 rounds of four concurrent maps (two with c3 = 1000, two with
/// c3 = 5000) into the same --out; after each round map.npy, map.csv and
/// summary.json are byte for byte the files of one c3 (as written alone).
/// Before commits took turns, 3 rounds in 60 mixed them on the 2-core VM
/// (so this fails there with probability about 0.87; the lock itself is
/// tested deterministically in `output::commit_tests`).
#[test]
fn concurrent_maps_into_one_folder_never_mix_their_files() {
    let dir = tempfile::tempdir().unwrap();
    let bin = assert_cmd::cargo::cargo_bin("beatlab");
    let alone: Vec<[Vec<u8>; 3]> = ["1000", "5000"]
        .iter()
        .map(|c3| {
            succeeds(
                dir.path(),
                &map_args(c3, c3)
                    .iter()
                    .map(String::as_str)
                    .collect::<Vec<_>>(),
            );
            map_files(&dir.path().join(c3))
        })
        .collect();
    assert_ne!(alone[0][0], alone[1][0], "the two maps must differ");
    assert_ne!(alone[0][2], alone[1][2], "the two summaries must differ");
    let mut mixed = 0;
    for round in 0..40 {
        let out = format!("shared{round}");
        let children: Vec<_> = ["1000", "5000", "1000", "5000"]
            .iter()
            .map(|c3| {
                std::process::Command::new(&bin)
                    .current_dir(dir.path())
                    .args(map_args(c3, &out))
                    .stdout(std::process::Stdio::null())
                    .stderr(std::process::Stdio::null())
                    .spawn()
                    .unwrap()
            })
            .collect();
        for mut c in children {
            assert!(c.wait().unwrap().success());
        }
        let got = map_files(&dir.path().join(&out));
        if !alone.contains(&got) {
            mixed += 1;
        }
        let names: Vec<String> = std::fs::read_dir(dir.path().join(&out))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names.len(), 3, "round {round}: {names:?}");
    }
    assert_eq!(mixed, 0, "{mixed} of 40 rounds mixed two runs' files");
}

/// The PID of a process that has exited.
fn dead_pid() -> u32 {
    let mut c = std::process::Command::new("true").spawn().unwrap();
    let pid = c.id();
    c.wait().unwrap();
    // SAFETY: signal 0 only checks that the process exists; nothing is sent.
    assert_ne!(unsafe { libc::kill(pid as i32, 0) }, 0, "pid {pid} reused");
    pid
}

/// A killed run's hidden temporaries (`.NAME.tmp-PID`, `.NAME.old-PID` of a
/// PID that is gone) are removed by the next run into their folder; those
/// of a live process (this test's), names that only look alike, and
/// another folder's are left alone.
#[test]
fn a_run_removes_the_temporaries_of_killed_runs() {
    let dir = tempfile::tempdir().unwrap();
    let m = dir.path().join("m");
    let other = dir.path().join("other");
    std::fs::create_dir_all(&m).unwrap();
    std::fs::create_dir_all(&other).unwrap();
    let dead = dead_pid();
    let live = std::process::id();
    let stale = [
        format!(".map.csv.tmp-{dead}"),
        format!(".map.npy.old-{dead}"),
        format!(".notes.txt.tmp-{dead}"),
    ];
    let kept = [
        format!(".map.csv.tmp-{live}"),
        format!(".map.csv.tmp-0{dead}"),
        format!(".map.csv.bak-{dead}"),
        format!("map.csv.tmp-{dead}"),
        "notes.txt".to_string(),
    ];
    for name in stale.iter().chain(&kept) {
        std::fs::write(m.join(name), "x").unwrap();
    }
    std::fs::write(other.join(&stale[0]), "x").unwrap();
    succeeds(
        dir.path(),
        &[
            "map",
            "--x",
            "c1=100:2000:5",
            "--y",
            "c2=100:2000:5",
            "--out",
            "m",
        ],
    );
    let mut names: Vec<String> = std::fs::read_dir(&m)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let mut want: Vec<String> = kept
        .iter()
        .cloned()
        .chain(["map.csv", "map.npy", "summary.json"].map(String::from))
        .collect();
    want.sort();
    assert_eq!(names, want);
    assert!(other.join(&stale[0]).exists());
}
