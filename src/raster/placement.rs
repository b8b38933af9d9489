//! Where the rasterizer's workers run: on another core than the thread that
//! hands them a job.
//!
//! Measured on the 2-core CI machine (a Firecracker VM, Linux 6.1): a thread
//! woken from a condition variable is queued on its waker's core (the
//! scheduler's wake-affine choice) and stays there for the rest of a job of
//! a millisecond — the two threads take turns on one core, and a job split
//! in two halves takes as long as on one thread (1,071 µs against 1,038 in a
//! C test of two 520 µs halves). With the parked worker's affinity set to
//! exclude the waker's core before the wake-up, the halves overlap: 643 µs,
//! the worker starting 50–90 µs after the wake-up (an idle virtual CPU's
//! wake). So before waking parked workers the caller steers them away from
//! the core it is on ([`Placement::steer`]): a mask of the cores the process
//! may use at the pool's start, less the caller's. The caller's own affinity
//! is the program's and is never touched.

/// The workers' thread ids and the cores they may use.
#[cfg(target_os = "linux")]
pub struct Placement {
    /// The cores the thread that started the pool could use then (a later
    /// change to the process's affinity is not followed).
    allowed: libc::cpu_set_t,
    /// The process that started the workers: a child forked from it has
    /// its `tids` but not its threads, and steers nothing.
    owner: libc::pid_t,
    /// Each worker's thread id, 0 until the worker has started.
    tids: Vec<std::sync::atomic::AtomicI32>,
    /// The core the workers were last steered away from (−1: none).
    avoided: std::sync::atomic::AtomicI32,
}

#[cfg(target_os = "linux")]
impl Placement {
    /// Room for `workers` thread ids.
    pub fn new(workers: usize) -> Placement {
        // SAFETY: a zeroed cpu_set_t is an empty set; sched_getaffinity
        // writes at most its size.
        let mut allowed: libc::cpu_set_t = unsafe { std::mem::zeroed() };
        let size = std::mem::size_of::<libc::cpu_set_t>();
        // SAFETY: `allowed` is a valid set of `size` bytes.
        if unsafe { libc::sched_getaffinity(0, size, &mut allowed) } != 0 {
            // Unknown: steer nowhere (an empty mask is never applied).
            // SAFETY: as above.
            allowed = unsafe { std::mem::zeroed() };
        }
        Placement {
            allowed,
            // SAFETY: getpid has no preconditions.
            owner: unsafe { libc::getpid() },
            tids: (0..workers).map(|_| std::sync::atomic::AtomicI32::new(0)).collect(),
            avoided: std::sync::atomic::AtomicI32::new(-1),
        }
    }

    /// Called by worker `k` (from 0) on its own thread when it starts.
    pub fn register(&self, k: usize) {
        // SAFETY: gettid has no preconditions.
        let tid = unsafe { libc::gettid() };
        if let Some(slot) = self.tids.get(k) {
            slot.store(tid, std::sync::atomic::Ordering::Relaxed);
        }
    }

    /// Before parked workers are woken: let them run anywhere the process
    /// may but on the caller's core. A no-op when the caller is on the core
    /// they already avoid, or when no other core is allowed. Only speed
    /// depends on it: a failed call leaves the worker where it was.
    pub fn steer(&self) {
        use std::sync::atomic::Ordering;
        // SAFETY: sched_getcpu and getpid have no preconditions (−1 on failure).
        let (cpu, pid) = unsafe { (libc::sched_getcpu(), libc::getpid()) };
        // A core past the set's size (CPU_CLR would index out of it), or one
        // the workers already avoid, or a forked child: nothing to do.
        let past_set = cpu as usize >= libc::CPU_SETSIZE as usize;
        if cpu < 0 || past_set || cpu == self.avoided.load(Ordering::Relaxed) || pid != self.owner {
            return;
        }
        let mut others = self.allowed;
        // SAFETY: plain bit operations on a set held by value, `cpu` inside it.
        if unsafe {
            libc::CPU_CLR(cpu as usize, &mut others);
            libc::CPU_COUNT(&others)
        } == 0
        {
            return;
        }
        let mut all_steered = true;
        for tid in &self.tids {
            let tid = tid.load(Ordering::Relaxed);
            // 0 would be the caller itself: a worker not yet started is skipped.
            if tid == 0 {
                all_steered = false;
                continue;
            }
            // SAFETY: `others` is a valid set of its size; `tid` is one of
            // the pool's threads (this is the process that started them),
            // which live as long as it.
            all_steered &=
                unsafe { libc::sched_setaffinity(tid, std::mem::size_of::<libc::cpu_set_t>(), &others) } == 0;
        }
        // Asked again at the next wake-up until every worker has been moved.
        if all_steered {
            self.avoided.store(cpu, Ordering::Relaxed);
        }
    }
}

/// Elsewhere the scheduler places the workers.
#[cfg(not(target_os = "linux"))]
pub struct Placement;

#[cfg(not(target_os = "linux"))]
impl Placement {
    pub fn new(_workers: usize) -> Placement {
        Placement
    }
    pub fn register(&self, _k: usize) {}
    pub fn steer(&self) {}
}
