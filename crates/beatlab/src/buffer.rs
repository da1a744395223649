//! Large zeroed `f64` buffers that the kernel may back with 2 MB pages.
//!
//! A buffer of many megabytes written once from start to end (the Monte
//! Carlo's sample columns: 8 MB per quantity at 10⁶ samples) costs one page
//! fault per 4 kB page on first touch. On this project's 2-core VM those
//! faults took as much system time as the whole computation (8 400 faults,
//! 0.05 s, for 10⁶ samples of the paper's system). Where transparent huge
//! pages are enabled only on request (`/sys/kernel/mm/transparent_hugepage/
//! enabled` = `madvise`, Debian's default), [`zeroed`] asks for them with
//! `madvise(MADV_HUGEPAGE)` over the buffer's whole pages, so a 2 MB region
//! faults once.
//!
//! The advice is a hint: it changes how the kernel backs the pages, never
//! their contents (zero until written), and a refusal (no THP, another
//! kernel, another OS) leaves an ordinary buffer. Buffers below
//! [`HUGE_MIN_BYTES`] are not advised (they would round to no huge page).

/// The smallest buffer advised: two huge pages, so that at least one
/// 2 MB-aligned page lies inside it.
pub const HUGE_MIN_BYTES: usize = 4 << 20;

/// `vec![0.0; len]`, advised for huge pages when at least
/// [`HUGE_MIN_BYTES`] long (module documentation).
pub fn zeroed(len: usize) -> Vec<f64> {
    // Zeroed by the allocator (calloc: fresh, untouched pages for a large
    // block), so the advice comes before the first write.
    let mut v = vec![0.0; len];
    if len * std::mem::size_of::<f64>() >= HUGE_MIN_BYTES {
        advise_huge(&mut v);
    }
    v
}

#[cfg(target_os = "linux")]
fn advise_huge(v: &mut [f64]) {
    const PAGE: usize = 4096;
    let start = v.as_mut_ptr() as usize;
    let end = start + std::mem::size_of_val(v);
    let (a, b) = (start.next_multiple_of(PAGE), end / PAGE * PAGE);
    if b > a {
        // SAFETY: [a, b) is a page-aligned range inside `v`'s allocation,
        // which this function borrows mutably; MADV_HUGEPAGE only changes
        // how the kernel backs those pages (their contents stay as they
        // are), and its result is ignored because a refusal is harmless.
        unsafe {
            libc::madvise(a as *mut libc::c_void, b - a, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise_huge(_: &mut [f64]) {}
