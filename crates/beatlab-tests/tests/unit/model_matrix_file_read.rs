//! Moved from `crates/beatlab/src/model/matrix_file/read.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::model::input_file::open_regular;
use beatlab::__internals::model::matrix_file::read::*;
use std::fs::File;
use std::io;
use std::path::Path;

fn read_bytes(path: &Path) -> io::Result<Vec<u8>> {
    read_opened(open_regular(path)?, path)
}

#[test]
fn a_large_file_reads_as_std_reads_it() {
    let dir = std::env::temp_dir().join(format!("beatlab-read-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for len in [
        0,
        1,
        4095,
        SPLIT_MIN_BYTES as usize - 1,
        SPLIT_MIN_BYTES as usize,
        9_000_001,
    ] {
        let path = dir.join(format!("f{len}"));
        let data: Vec<u8> = (0..len).map(|i| (i * 7 + i / 251) as u8).collect();
        std::fs::write(&path, &data).unwrap();
        assert_eq!(read_bytes(&path).unwrap(), data, "len {len}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_file_of_another_length_than_announced_is_not_returned_torn() {
    let dir = std::env::temp_dir().join(format!("beatlab-read2-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("f");
    std::fs::write(&path, vec![3u8; 1000]).unwrap();
    let file = File::open(&path).unwrap();
    // Shorter than said: a part ends early. Longer: bytes past the end.
    assert_eq!(in_parts(&file, 1200).unwrap(), None);
    assert_eq!(in_parts(&file, 800).unwrap(), None);
    assert_eq!(in_parts(&file, 1000).unwrap(), Some(vec![3u8; 1000]));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_missing_file_is_the_error_std_gives() {
    let e = read_bytes(Path::new("/nonexistent/beatlab/k.mtx")).unwrap_err();
    assert_eq!(e.kind(), io::ErrorKind::NotFound);
}
