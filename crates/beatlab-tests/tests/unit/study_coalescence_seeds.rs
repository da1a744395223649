//! Moved from `crates/beatlab/src/study/coalescence/seeds.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::study::coalescence::seeds::*;
use beatlab::__internals::study::grid::ChunkBuf;

#[test]
fn seeds_are_local_minima_across_chunks() {
    // A 4 × 3 gap field with minima at (1, 1) and (3, 0), split in two
    // chunks of two rows: the minimum on a chunk's last row is confirmed
    // by the next chunk.
    let gaps = [
        [5.0, 4.0, 5.0],
        [3.0, 0.5, 3.0],
        [2.0, 1.0, 2.0],
        [0.1, 3.0, 4.0],
    ];
    let mut seeds = Seeds::new();
    for rows in [0..2, 2..4] {
        let mut chunk = ChunkBuf::new(2, 3);
        chunk.rows = rows.clone();
        for (k, i) in rows.enumerate() {
            chunk.gaps[k * 3..(k + 1) * 3].copy_from_slice(&gaps[i]);
            let row = &gaps[i];
            chunk.stats[k].candidates = (0..3)
                .filter(|&j| (j == 0 || row[j] <= row[j - 1]) && (j == 2 || row[j] <= row[j + 1]))
                .collect();
        }
        seeds.push_chunk(&chunk);
    }
    assert_eq!(seeds.finish(), vec![(3, 0), (1, 1)]);
}
