//! The coordinate body of a large Matrix Market file, parsed in parallel.
//!
//! ```text
//! body = the bytes after the size line = chunk_0 ‖ chunk_1 ‖ …   (cut just after a '\n')
//! each chunk → (rows, columns, values) in file order; concatenated in chunk order
//! ```
//!
//! The fast path of [`super::mtx`] for bodies of at least
//! [`PARALLEL_MIN_BYTES`] bytes: chunks of about [`CHUNK_BYTES`] are parsed
//! on rayon's threads, every line that is neither blank nor a `%` comment
//! by the reader's own entry parser (passed in: `entry`, the field splitter
//! and number parsers of `mtx.rs`), so the entries (in file order) and their
//! values are exactly those of the sequential loop. It only *accepts*: a
//! line `entry` refuses (a wrong field count, a bad number, an index out of
//! range, an upper-triangle entry of a symmetric file) or an entry count
//! other than the announced one gives `None`, and the caller then reads
//! the file sequentially, which names the line, its number and text.
//!
//! Why: reading is a third of `modes --sparse` on a 10⁶-coordinate chain,
//! and its lines are independent once the file is cut at line ends.

use rayon::prelude::*;

/// Bodies from this size on are parsed in parallel.
pub(super) const PARALLEL_MIN_BYTES: usize = 1 << 20;
/// Bytes per chunk (each a rayon task).
const CHUNK_BYTES: usize = 1 << 19;

/// Rows, columns (0-based) and values, in file order.
pub(super) type Entries = (Vec<usize>, Vec<usize>, Vec<f64>);

/// `body` cut into chunks of about `size` bytes, each ending just after a
/// '\n' (the last one at the end of `body`).
fn chunks(body: &str, size: usize) -> Vec<&str> {
    let mut out = Vec::with_capacity(body.len() / size + 1);
    let mut start = 0;
    while start < body.len() {
        let probe = (start + size).min(body.len());
        let end = body.as_bytes()[probe..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(body.len(), |p| probe + p + 1);
        out.push(&body[start..end]);
        start = end;
    }
    out
}

/// The entries of one chunk; `None` at the first line `entry` refuses.
fn chunk_entries(
    chunk: &str,
    entry: &(impl Fn(&str) -> Option<(usize, usize, f64)> + Sync),
) -> Option<Entries> {
    // An entry line takes at least 6 bytes ("1 1 1\n").
    let cap = chunk.len() / 6 + 1;
    let (mut is, mut js, mut vs) = (
        Vec::with_capacity(cap),
        Vec::with_capacity(cap),
        Vec::with_capacity(cap),
    );
    for line in chunk.split('\n') {
        let t = line.trim_ascii_start();
        if t.is_empty() || t.starts_with('%') {
            continue;
        }
        let (i, j, v) = entry(line)?;
        is.push(i);
        js.push(j);
        vs.push(v);
    }
    Some((is, js, vs))
}

/// The `announced` entries of a coordinate body, each line that is not
/// blank or a comment parsed by `entry` (0-based (i, j, value), `None` for
/// a line the sequential reader refuses), in file order; `None` if a line
/// is refused or the count differs (module doc: the caller then reads
/// sequentially).
pub(super) fn coordinates(
    body: &str,
    announced: u64,
    entry: impl Fn(&str) -> Option<(usize, usize, f64)> + Sync,
) -> Option<Entries> {
    in_chunks(body, CHUNK_BYTES, announced, &entry)
}

/// [`coordinates`] with chunks of about `size` bytes.
fn in_chunks(
    body: &str,
    size: usize,
    announced: u64,
    entry: &(impl Fn(&str) -> Option<(usize, usize, f64)> + Sync),
) -> Option<Entries> {
    let parts: Vec<Entries> = chunks(body, size)
        .into_par_iter()
        .map(|c| chunk_entries(c, entry))
        .collect::<Option<_>>()?;
    let total: usize = parts.iter().map(|p| p.2.len()).sum();
    if total as u64 != announced {
        return None;
    }
    let (mut is, mut js, mut vs) = (
        Vec::with_capacity(total),
        Vec::with_capacity(total),
        Vec::with_capacity(total),
    );
    for (i, j, v) in parts {
        is.extend_from_slice(&i);
        js.extend_from_slice(&j);
        vs.extend_from_slice(&v);
    }
    Some((is, js, vs))
}

#[cfg(test)]
mod tests {
    use super::super::{canonical_sparse, parse_matrix_market};
    use super::*;

    /// A body of `lines` entries "i j v" of a symmetric 1000 × 1000 matrix,
    /// with blank and comment lines and CRLF ends here and there.
    fn body(lines: usize) -> String {
        let mut s = String::new();
        for k in 0..lines {
            let (i, j) = (k % 1000 + 1, (k * 7) % (k % 1000 + 1) + 1);
            let end = if k % 5 == 0 { "\r\n" } else { "\n" };
            s.push_str(&format!("{i} {j} {k}.5e-3{end}"));
            if k % 97 == 0 {
                s.push_str("\n% comment\n");
            }
        }
        s
    }

    /// A test entry parser: three fields, 1-based indices ≤ 1000, i ≥ j.
    fn entry(line: &str) -> Option<(usize, usize, f64)> {
        let f: Vec<&str> = line.split_ascii_whitespace().collect();
        let [i, j, v] = f[..] else { return None };
        let (i, j): (usize, usize) = (i.parse().ok()?, j.parse().ok()?);
        if !(1..=1000).contains(&i) || !(1..=i).contains(&j) {
            return None;
        }
        let v: f64 = v.parse().ok()?;
        v.is_finite().then_some((i - 1, j - 1, v))
    }

    #[test]
    fn chunks_cut_after_line_ends_and_cover_the_body() {
        let b = body(5000);
        let parts = chunks(&b, 1000);
        assert!(parts.len() > 10);
        assert_eq!(parts.concat(), b);
        assert!(parts[..parts.len() - 1].iter().all(|p| p.ends_with('\n')));
    }

    #[test]
    fn parallel_entries_are_the_sequential_ones() {
        let b = body(20_000);
        let seq = chunk_entries(&b, &entry).unwrap();
        assert_eq!(seq.0.len(), 20_000);
        assert_eq!(in_chunks(&b, 4096, 20_000, &entry).unwrap(), seq);
        assert_eq!(in_chunks(&b, 64, 20_000, &entry).unwrap(), seq);
    }

    #[test]
    fn a_refused_line_or_a_wrong_count_gives_none() {
        let good = body(3000);
        assert!(in_chunks(&good, 512, 2999, &entry).is_none());
        assert!(in_chunks(&good, 512, 3001, &entry).is_none());
        for bad in [
            "1 2 3\n",
            "1 1\n",
            "1 1 x\n",
            "0 1 1\n",
            "1 1 inf\n",
            "1 1 1 1\n",
        ] {
            let text = format!("{good}{bad}");
            assert!(in_chunks(&text, 512, 3001, &entry).is_none(), "{bad}");
        }
    }

    #[test]
    fn a_large_file_reads_as_the_sequential_reader_reads_it() {
        let head = "%%MatrixMarket matrix coordinate real symmetric\n1000 1000 ";
        let b = body(80_000);
        assert!(b.len() >= PARALLEL_MIN_BYTES);
        let read = |text: String| parse_matrix_market(text.as_bytes(), "k.mtx");
        let fast = read(format!("{head}80000\n{b}")).unwrap();
        let (is, js, vs) = chunk_entries(&b, &entry).unwrap();
        assert_eq!(fast, canonical_sparse(1000, is, js, vs, true));
        // Errors far into the file: the sequential reader names them.
        let lines = b.lines().count() + 3;
        for (count, bad) in [(80_001, "1 2 3"), (80_001, "1 1 1e999"), (80_000, "5 5 5")] {
            let err = read(format!("{head}{count}\n{b}{bad}\n"))
                .unwrap_err()
                .to_string();
            assert!(
                err.contains(&format!("line {lines}")) && err.contains(bad),
                "{err}"
            );
        }
    }
}
