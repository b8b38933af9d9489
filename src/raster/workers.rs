//! A persistent pool of rasterizer threads: one per core beside the caller
//! (`GEREL_THREADS` sets the total, as `LP_NUM_THREADS` does llvmpipe's).
//!
//! [`run`] hands the pool a job of numbered pieces (a draw's bands of rows)
//! and takes pieces itself too, so a worker that is slow to wake costs only
//! the pieces it would have taken: a job never waits for a worker to start.
//! Workers spin for a short while after a job (a frame's draws follow one
//! another within microseconds; a spinning worker takes a job in ~0.4 µs,
//! see docs/speed-gaps.md) and then park on a condition variable, so an
//! idle program costs nothing. Parked workers are woken for a job of a
//! tenth of a millisecond or more ([`shares`]), steered off the caller's
//! core first ([`Placement`]): a parked worker then starts 50–90 µs after
//! the wake-up on the 2-core CI machine, and the frame's later draws find
//! it still spinning.

use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, OnceLock};
use std::time::{Duration, Instant};

use super::placement::Placement;

/// How long a worker keeps looking for the next job before it parks.
const SPIN: Duration = Duration::from_micros(200);

/// A job as the workers see it: the caller's closure with its lifetime
/// erased. [`run`] does not return (nor unwind) before every worker that
/// took the pointer has let go of it, so it never outlives the closure.
#[derive(Clone, Copy)]
struct JobRef(*const (dyn Fn(usize) + Sync));

// SAFETY: the closure behind the pointer is `Sync`, and it is only called
// while `run` keeps it alive (see `JobRef`).
unsafe impl Send for JobRef {}

/// The job slot, behind the mutex the workers park on.
struct Slot {
    job: Option<JobRef>,
    /// Bumped at each new job, so a worker runs each job once.
    generation: u64,
    /// Workers parked on `Shared::wake`.
    parked: usize,
}

/// What the caller and the workers share.
struct Shared {
    slot: Mutex<Slot>,
    wake: Condvar,
    /// `Slot::generation`, readable without the lock (for spinning workers).
    generation: AtomicU64,
    /// Workers inside the current job (holding its `JobRef`).
    inside: AtomicUsize,
    /// A piece panicked on a worker during the current job.
    panicked: AtomicBool,
    /// `Slot::parked`, readable without the lock.
    parked: AtomicUsize,
    /// One caller at a time: a second context drawing on another thread at
    /// the same moment runs its job alone rather than waiting.
    caller: Mutex<()>,
    /// The workers' threads, steered off the caller's core before a wake-up.
    placement: Placement,
}

/// The pool: its shared state and how many threads draw (the caller included).
struct Pool {
    shared: Arc<Shared>,
    threads: usize,
}

/// The threads that rasterize, the caller included: `GEREL_THREADS` when it
/// is a number from 1 up (at most 64), else the host's cores.
pub fn threads() -> usize {
    pool().map_or(1, |p| p.threads)
}

/// Whether a job (`large`: see [`run`]) would be shared with other threads
/// now: the pool has them, and they are awake or the job is worth waking
/// them for. A caller that prepares a job's pieces (binning, splitting)
/// asks first, so a job that would run alone is not split for nothing.
pub fn shares(large: bool) -> bool {
    pool().is_some_and(|p| large || p.shared.parked.load(Ordering::Relaxed) == 0)
}

/// The pool, started at its first use; `None` with one thread.
fn pool() -> Option<&'static Pool> {
    static POOL: OnceLock<Option<Pool>> = OnceLock::new();
    POOL.get_or_init(|| {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let threads = std::env::var("GEREL_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&n| n >= 1)
            .unwrap_or(cores)
            .min(64);
        (threads > 1).then(|| Pool::start(threads)).flatten()
    })
    .as_ref()
}

impl Pool {
    /// Start `threads - 1` workers; `None` if the system refuses a thread
    /// (then every job runs on its caller).
    fn start(threads: usize) -> Option<Pool> {
        let shared = Arc::new(Shared {
            slot: Mutex::new(Slot { job: None, generation: 0, parked: 0 }),
            wake: Condvar::new(),
            generation: AtomicU64::new(0),
            inside: AtomicUsize::new(0),
            panicked: AtomicBool::new(false),
            parked: AtomicUsize::new(0),
            caller: Mutex::new(()),
            placement: Placement::new(threads - 1),
        });
        for k in 1..threads {
            let shared = Arc::clone(&shared);
            std::thread::Builder::new().name(format!("gerel-raster-{k}")).spawn(move || work(&shared, k)).ok()?;
        }
        Some(Pool { shared, threads })
    }
}

/// Run `piece(0) .. piece(pieces - 1)`, each once, on this thread and the
/// pool's workers; returns when all are done. Pieces may run in any order
/// and at the same time, so each must touch only what is its own.
///
/// Piece `k` belongs first to thread `(home + k) % threads` (the caller is
/// thread 0): a caller that numbers its pieces the same way from job to job
/// (a band of rows by its place in the framebuffer) finds each piece's
/// pixels in the cache of the core that drew them last. A thread that has
/// run its own pieces takes any left over, so none waits for a slow one.
/// `large`: the job is worth waking parked workers for (a tenth of a
/// millisecond of work or more); a smaller one runs on the caller alone
/// unless they are awake.
pub fn run(pieces: usize, home: usize, large: bool, piece: &(dyn Fn(usize) + Sync)) {
    let Some(pool) = pool().filter(|_| pieces > 1) else {
        return (0..pieces).for_each(piece);
    };
    let shared = &*pool.shared;
    // (A caller that panicked in a piece poisoned the lock; it guards no data.)
    let _one_caller = match shared.caller.try_lock() {
        Ok(guard) => guard,
        Err(std::sync::TryLockError::Poisoned(p)) => p.into_inner(),
        Err(std::sync::TryLockError::WouldBlock) => return (0..pieces).for_each(piece),
    };
    // Parked workers are woken only for a large job: one takes 50–90 µs to
    // start (an idle virtual CPU's wake-up on the CI machine), which a
    // small job would not repay. Before `Placement::steer` a woken worker
    // was queued on the caller's own core, and waking it cost the caller
    // about a millisecond (`lecture_sphere`: 0.6 ms a frame on one thread,
    // 1.9 ms when its draws woke the worker); see `placement`.
    if !large && shared.parked.load(Ordering::Relaxed) > 0 {
        return (0..pieces).for_each(piece);
    }
    let claimed: Vec<AtomicBool> = (0..pieces).map(|_| AtomicBool::new(false)).collect();
    let threads = pool.threads;
    let job = |thread: usize| {
        let mut run_if_free = |k: usize| {
            if !claimed[k].swap(true, Ordering::Relaxed) {
                piece(k);
            }
        };
        let first_own = (thread + threads - home % threads) % threads;
        (first_own..pieces).step_by(threads).for_each(&mut run_if_free);
        (0..pieces).for_each(run_if_free);
    };
    let erased: *const (dyn Fn(usize) + Sync + '_) = &job;
    // SAFETY (of the lifetime's erasure): `Retract` below takes the job back
    // and waits for every worker to leave it before this function returns
    // or unwinds, so no worker calls it after `job` is gone.
    let job_ref = JobRef(unsafe {
        std::mem::transmute::<*const (dyn Fn(usize) + Sync + '_), *const (dyn Fn(usize) + Sync + 'static)>(erased)
    });
    if shared.parked.load(Ordering::Relaxed) > 0 {
        // Else a woken worker waits its turn on this core (see `placement`).
        shared.placement.steer();
    }
    {
        let mut slot = lock(&shared.slot);
        slot.job = Some(job_ref);
        slot.generation += 1;
        shared.generation.store(slot.generation, Ordering::Release);
        if slot.parked > 0 {
            shared.wake.notify_all();
        }
    }
    {
        let _retract = Retract(shared);
        job(0);
    }
    // A piece that panicked on a worker left its work undone: the caller
    // must not go on as if it were done (the panic ends at the C ABI's guard).
    if shared.panicked.swap(false, Ordering::Relaxed) {
        panic!("a piece of a parallel job panicked on a rasterizer thread");
    }
}

/// Takes the job out of the slot and waits for the workers inside it, when
/// [`run`] returns or unwinds.
struct Retract<'a>(&'a Shared);

impl Drop for Retract<'_> {
    fn drop(&mut self) {
        lock(&self.0.slot).job = None;
        while self.0.inside.load(Ordering::Acquire) != 0 {
            std::hint::spin_loop();
        }
    }
}

/// Worker `thread` (from 1): wait for a job, take its pieces, and again.
fn work(shared: &Shared, thread: usize) {
    shared.placement.register(thread - 1);
    let mut seen = 0u64;
    loop {
        wait_for_new_job(shared, seen);
        let (job, generation) = {
            let mut slot = lock(&shared.slot);
            while slot.generation == seen {
                slot.parked += 1;
                shared.parked.store(slot.parked, Ordering::Relaxed);
                slot = shared.wake.wait(slot).unwrap_or_else(|e| e.into_inner());
                slot.parked -= 1;
                shared.parked.store(slot.parked, Ordering::Relaxed);
            }
            if slot.job.is_some() {
                shared.inside.fetch_add(1, Ordering::Acquire);
            }
            (slot.job, slot.generation)
        };
        seen = generation;
        let Some(job) = job else { continue };
        // SAFETY: the caller keeps the closure alive until `inside` is back
        // to zero (`Retract`).
        let job = unsafe { &*job.0 };
        // A panicking piece must not leave `inside` raised (the caller would
        // wait for ever); the caller panics in its place.
        if std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| job(thread))).is_err() {
            shared.panicked.store(true, Ordering::Relaxed);
        }
        shared.inside.fetch_sub(1, Ordering::Release);
    }
}

/// Spin until a job newer than `seen` is published or [`SPIN`] has passed.
fn wait_for_new_job(shared: &Shared, seen: u64) {
    let start = Instant::now();
    loop {
        for _ in 0..64 {
            if shared.generation.load(Ordering::Acquire) != seen {
                return;
            }
            std::hint::spin_loop();
        }
        if start.elapsed() > SPIN {
            return;
        }
    }
}

/// A mutex's guard, also after a panic elsewhere poisoned it (the slot's
/// data stays consistent: every change to it is a single store).
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_piece_runs_once() {
        for pieces in [0, 1, 2, 7, 64] {
            let counts: Vec<AtomicUsize> = (0..pieces).map(|_| AtomicUsize::new(0)).collect();
            for _ in 0..50 {
                run(pieces, 0, true, &|k| {
                    counts[k].fetch_add(1, Ordering::Relaxed);
                });
            }
            assert!(counts.iter().all(|c| c.load(Ordering::Relaxed) == 50), "{pieces} pieces");
        }
    }

    #[test]
    fn callers_on_two_threads_each_get_all_their_pieces() {
        std::thread::scope(|s| {
            for _ in 0..2 {
                s.spawn(|| {
                    for _ in 0..200 {
                        let sum = AtomicUsize::new(0);
                        run(10, 1, true, &|k| {
                            sum.fetch_add(k + 1, Ordering::Relaxed);
                        });
                        assert_eq!(sum.load(Ordering::Relaxed), 55);
                    }
                });
            }
        });
    }

    #[test]
    fn a_panicking_piece_does_not_hang_the_caller() {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            run(8, 0, true, &|k| {
                if k == 3 {
                    panic!("piece 3");
                }
            })
        }));
        // Whoever ran piece 3 stopped taking pieces (how many of the others
        // ran depends on which thread took it); the job still ended, and the
        // caller learnt of the panic.
        assert!(result.is_err());
        let sum = AtomicUsize::new(0);
        run(4, 3, true, &|k| {
            sum.fetch_add(k, Ordering::Relaxed);
        });
        assert_eq!(sum.load(Ordering::Relaxed), 6, "the pool still works");
    }
}
