//! How the C allocator treats large blocks, set once when `drape` starts.
//!
//! A training step allocates and frees tensors of several megabytes (a batch of feature maps).
//! glibc's `malloc` serves blocks that large with a fresh `mmap` and gives them back with
//! `munmap` on `free`, and it trims the top of its heap back to the system once more than a
//! few megabytes are free there. Either way the next step touches new pages, and the kernel
//! faults in and zeroes every one: measured on the `cpu`-preset training step, 1.6–1.8 million
//! page faults and a quarter of the CPU time in the kernel, on every backend (flex, libtorch)
//! and in PyTorch alike (docs/performance.md, "Memory the allocator gives back").
//! [`keep_freed_memory`] turns both off, so freed memory is reused by the next step instead.
//! Peak memory stays within a few percent (a process keeps what it once needed until it exits).

/// What [`keep_freed_memory`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AllocatorTuning {
    /// Large blocks come from the heap and the heap is never trimmed.
    Applied,
    /// `GLIBC_TUNABLES` names a `glibc.malloc` setting: the user's choice is left as it is.
    LeftToTheUser,
    /// glibc refused a setting (it returns 0 from `mallopt`): its defaults stay.
    Refused,
    /// Not glibc (macOS, musl): nothing to do.
    NotGlibc,
}

/// Makes glibc keep freed memory for reuse instead of returning it to the system on every
/// training step, unless the environment's `GLIBC_TUNABLES` already sets a `glibc.malloc`
/// tunable (e.g. `GLIBC_TUNABLES=glibc.malloc.mmap_max=65536` to get glibc's default back).
pub fn keep_freed_memory() -> AllocatorTuning {
    let user_set = std::env::var("GLIBC_TUNABLES").is_ok_and(|t| t.contains("glibc.malloc."));
    if user_set {
        return AllocatorTuning::LeftToTheUser;
    }
    apply()
}

#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn apply() -> AllocatorTuning {
    // SAFETY: mallopt only changes allocator parameters (glibc takes its own lock), and both
    // values are in the ranges glibc documents.
    let ok = unsafe {
        libc::mallopt(libc::M_MMAP_MAX, 0) == 1
            && libc::mallopt(libc::M_TRIM_THRESHOLD, i32::MAX) == 1
    };
    if ok {
        AllocatorTuning::Applied
    } else {
        AllocatorTuning::Refused
    }
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn apply() -> AllocatorTuning {
    AllocatorTuning::NotGlibc
}

#[cfg(all(test, target_os = "linux", target_env = "gnu"))]
mod tests {
    use super::*;

    /// Minor page faults of the calling thread while `work` runs.
    fn page_faults_of(work: impl FnOnce()) -> i64 {
        let faults = || {
            // SAFETY: getrusage fills the struct it is given.
            let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
            unsafe { libc::getrusage(libc::RUSAGE_THREAD, &mut usage) };
            usage.ru_minflt
        };
        let before = faults();
        work();
        faults() - before
    }

    #[test]
    fn a_freed_block_is_reused_instead_of_faulted_in_again() {
        if keep_freed_memory() == AllocatorTuning::LeftToTheUser {
            eprintln!("GLIBC_TUNABLES sets glibc.malloc: the test does not apply");
            return;
        }
        const BLOCK: usize = 48 << 20; // above the 32 MB up to which glibc adapts its mmap threshold
        const PAGES: i64 = (BLOCK / 4096) as i64;
        let faults = page_faults_of(|| {
            for _ in 0..20 {
                let block = vec![1u8; BLOCK];
                std::hint::black_box(&block);
            }
        });
        // glibc's defaults: every block a fresh mmap, 20 × PAGES faults.
        assert!(
            faults < 3 * PAGES,
            "20 blocks of 48 MB made {faults} page faults; with freed memory kept it is about \
             {PAGES} (the first block), without it {}",
            20 * PAGES
        );
    }
}
