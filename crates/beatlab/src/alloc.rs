//! The global allocator of the project's binaries (`beatlab`, the
//! benches): the system allocator, with allocations aligned beyond its own
//! 16 bytes made as ordinary ones.
//!
//! [`System`] hands an alignment above 16 bytes (faer's matrices and
//! scratch buffers ask 64 or 128) to `posix_memalign`, which glibc serves
//! outside its per-thread cache: each call carves an aligned chunk out of a
//! larger one and frees the pieces around it, and the fragments make later
//! requests consolidate the free lists. A small model's analysis makes
//! thousands of such matrices (the explorer's `tune` on the paper's model:
//! ≈ 600 modal evaluations of 2 × 2 matrices a request), and that
//! bookkeeping was a third of its CPU time (bench/README.md, "Explorer").
//! Here an allocation of size `s` and alignment `a` > 16 is an ordinary
//! (16-aligned) one of `s + a` bytes, rounded up to `a`, with the ordinary
//! block's address stored in the 8 bytes before the aligned one. Alignments
//! ≤ 16 are [`System`]'s unchanged (`malloc`, `calloc`, `realloc`).
//!
//! Contract: every pointer returned is aligned to the layout's alignment
//! and valid for its size, [`GlobalAlloc::alloc_zeroed`]'s zeroed,
//! [`GlobalAlloc::realloc`] keeps the contents; where the bytes live is all
//! that changes (no result of the library depends on it). A binary installs
//! it with `#[global_allocator] static A: beatlab::alloc::Allocator =
//! beatlab::alloc::Allocator;` — the library itself installs none.

use std::alloc::{GlobalAlloc, Layout, System};

/// The alignment of [`System`]'s ordinary allocations (`malloc`'s on the
/// 64-bit targets), and of the blocks under the over-aligned ones.
pub const ORDINARY_ALIGN: usize = 16;

/// The allocator (module doc).
#[derive(Debug, Clone, Copy, Default)]
pub struct Allocator;

/// The ordinary block under an over-aligned allocation of `layout`, or
/// `None` when its size overflows.
fn block(layout: Layout) -> Option<Layout> {
    let size = layout.size().checked_add(layout.align())?;
    Layout::from_size_align(size, ORDINARY_ALIGN).ok()
}

/// The aligned pointer inside the ordinary block `base` (null stays
/// null), `base` stored before it.
///
/// # Safety
/// `base` is null or a block of at least `size + align` bytes aligned to
/// [`ORDINARY_ALIGN`], `align` a power of two above it.
unsafe fn inside(base: *mut u8, align: usize) -> *mut u8 {
    if base.is_null() {
        return base;
    }
    // The next multiple of `align` above `base` (16-aligned) is 16 to
    // `align` bytes on: the 8 bytes before it and the `size` after it are
    // inside the block.
    let offset = align - (base as usize & (align - 1));
    // SAFETY: `offset` ≤ `align`, so the pointer stays in the block.
    let aligned = unsafe { base.add(offset) };
    // SAFETY: `aligned − 8` ≥ `base + 8` is in the block and 8-aligned.
    unsafe { aligned.cast::<*mut u8>().sub(1).write(base) };
    aligned
}

/// The ordinary block's address stored before `ptr`.
///
/// # Safety
/// `ptr` came from [`inside`].
unsafe fn base(ptr: *mut u8) -> *mut u8 {
    // SAFETY: `inside` wrote it there.
    unsafe { ptr.cast::<*mut u8>().sub(1).read() }
}

/// `make` (System's `alloc` or `alloc_zeroed`) for `layout`: the layout
/// itself at an ordinary alignment, else a block of `size + align` bytes
/// and the aligned range inside it (null when the size overflows or
/// `make` fails).
///
/// # Safety
/// `layout` has a non-zero size; `make` is one of System's allocation
/// functions.
unsafe fn allocate(layout: Layout, make: impl FnOnce(Layout) -> *mut u8) -> *mut u8 {
    if layout.align() <= ORDINARY_ALIGN {
        return make(layout);
    }
    let Some(block) = block(layout) else {
        return std::ptr::null_mut();
    };
    // SAFETY: `block` has a non-zero size and System's alignment, so
    // `inside`'s conditions hold; a zeroed block stays zeroed in the aligned
    // range (`inside` writes only before it).
    unsafe { inside(make(block), layout.align()) }
}

// SAFETY: alignments ≤ 16 are System's with the caller's layout; a larger
// one is a System block of `size + align` bytes (alloc_zeroed: zeroed by
// System) holding an `align`-aligned range of `size` bytes (`inside`),
// released as that block with the layout it was made with (`block` is a
// function of the layout, which the caller passes unchanged to dealloc).
unsafe impl GlobalAlloc for Allocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract (non-zero size) is passed on.
        unsafe { allocate(layout, |l| System.alloc(l)) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as alloc.
        unsafe { allocate(layout, |l| System.alloc_zeroed(l)) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if layout.align() <= ORDINARY_ALIGN {
            // SAFETY: allocated by System with this layout.
            return unsafe { System.dealloc(ptr, layout) };
        }
        // SAFETY: allocated by alloc or alloc_zeroed with this layout, so
        // `block` succeeded there and `ptr` came from `inside`.
        unsafe { System.dealloc(base(ptr), block(layout).unwrap_unchecked()) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if layout.align() <= ORDINARY_ALIGN {
            // SAFETY: allocated by System with this layout.
            return unsafe { System.realloc(ptr, layout, new_size) };
        }
        let Ok(new_layout) = Layout::from_size_align(new_size, layout.align()) else {
            return std::ptr::null_mut();
        };
        // SAFETY: `new_layout` has a non-zero size (the caller's contract).
        let new = unsafe { self.alloc(new_layout) };
        if !new.is_null() {
            // SAFETY: both are valid for the smaller size, and distinct.
            unsafe { std::ptr::copy_nonoverlapping(ptr, new, layout.size().min(new_size)) };
            // SAFETY: `ptr` was allocated with `layout`.
            unsafe { self.dealloc(ptr, layout) };
        }
        new
    }
}
