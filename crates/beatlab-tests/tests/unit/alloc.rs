//! `beatlab::alloc::Allocator`: over-aligned blocks are aligned, hold their
//! bytes, come zeroed from alloc_zeroed and keep their contents through
//! realloc (grown and shrunk); ordinary alignments are System's.

use beatlab::alloc::{Allocator, ORDINARY_ALIGN};
use std::alloc::{GlobalAlloc, Layout};

/// Fills `len` bytes at `ptr` with a pattern of `seed` and checks them back.
fn fill_and_check(ptr: *mut u8, len: usize, seed: u8) {
    // SAFETY: the callers pass a live block of at least `len` bytes.
    let bytes = unsafe { std::slice::from_raw_parts_mut(ptr, len) };
    for (i, b) in bytes.iter_mut().enumerate() {
        *b = (i as u8).wrapping_mul(31).wrapping_add(seed);
    }
    assert!(bytes
        .iter()
        .enumerate()
        .all(|(i, &b)| b == (i as u8).wrapping_mul(31).wrapping_add(seed)));
}

#[test]
fn over_aligned_blocks_are_aligned_zeroed_and_kept_through_realloc() {
    let a = Allocator;
    for align in [32, 64, 128, 4096] {
        for size in [1, 8, 24, 100, 1000, 70_000] {
            let layout = Layout::from_size_align(size, align).unwrap();
            // SAFETY: non-zero size; every block is freed with its layout.
            unsafe {
                let p = a.alloc(layout);
                assert!(!p.is_null());
                assert_eq!(p as usize % align, 0, "align {align}, size {size}");
                fill_and_check(p, size, 7);
                a.dealloc(p, layout);

                let z = a.alloc_zeroed(layout);
                assert_eq!(z as usize % align, 0);
                assert!(std::slice::from_raw_parts(z, size).iter().all(|&b| b == 0));
                fill_and_check(z, size, 3);
                // Grown: the first `size` bytes kept.
                let grown = a.realloc(z, layout, size * 3 + 5);
                assert_eq!(grown as usize % align, 0);
                let kept = std::slice::from_raw_parts(grown, size);
                assert!(kept
                    .iter()
                    .enumerate()
                    .all(|(i, &b)| b == (i as u8).wrapping_mul(31).wrapping_add(3)));
                // Shrunk: the first half kept.
                let grown_layout = Layout::from_size_align(size * 3 + 5, align).unwrap();
                let half = size.div_ceil(2);
                let shrunk = a.realloc(grown, grown_layout, half);
                assert_eq!(shrunk as usize % align, 0);
                assert!(std::slice::from_raw_parts(shrunk, half)
                    .iter()
                    .enumerate()
                    .all(|(i, &b)| b == (i as u8).wrapping_mul(31).wrapping_add(3)));
                a.dealloc(shrunk, Layout::from_size_align(half, align).unwrap());
            }
        }
    }
}

#[test]
fn ordinary_alignments_and_many_live_blocks() {
    let a = Allocator;
    // Blocks of both kinds alive at once do not overlap: each keeps its own
    // pattern while the others are written.
    let layouts: Vec<Layout> = (0..200)
        .map(|k| {
            let align = [1, 8, ORDINARY_ALIGN, 64, 128][k % 5];
            Layout::from_size_align(16 + 37 * k, align).unwrap()
        })
        .collect();
    // SAFETY: non-zero sizes; each block freed once with its layout.
    unsafe {
        let blocks: Vec<*mut u8> = layouts.iter().map(|&l| a.alloc(l)).collect();
        for (k, (&p, l)) in blocks.iter().zip(&layouts).enumerate() {
            assert_eq!(p as usize % l.align(), 0);
            fill_and_check(p, l.size(), k as u8);
        }
        for (k, (&p, l)) in blocks.iter().zip(&layouts).enumerate() {
            let bytes = std::slice::from_raw_parts(p, l.size());
            assert!(bytes
                .iter()
                .enumerate()
                .all(|(i, &b)| b == (i as u8).wrapping_mul(31).wrapping_add(k as u8)));
            a.dealloc(p, *l);
        }
    }
}
