//! Moved from `crates/beatlab/src/model/input_file.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::model::input_file::*;
use std::io;
use std::path::Path;

#[test]
fn devices_and_folders_are_refused_and_files_read() {
    for (path, kind) in [
        ("/dev/zero", "a character device"),
        ("/dev/null", "a character device"),
        ("/", "a directory"),
    ] {
        let e = open_regular(Path::new(path)).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput, "{path}");
        assert_eq!(
            e.to_string(),
            format!("not a regular file ({kind}); only regular files are read")
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("m.toml");
    std::fs::write(&f, "name = \"x\"\n").unwrap();
    assert_eq!(read_regular_to_string(&f).unwrap(), "name = \"x\"\n");
    let e = open_regular(&dir.path().join("missing")).unwrap_err();
    assert_eq!(e.kind(), io::ErrorKind::NotFound);
}
