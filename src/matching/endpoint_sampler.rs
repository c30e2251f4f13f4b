//! The map samples of a scan's endpoints at one pose and level, on one thread or two, seen by
//! the consumer in endpoint order (the normal equations, docs/design.md §6, eq. (19), and the
//! occupancy fit, §8.5).
//!
//! Entry points: [`with_sampler`] (the sampler of one match), [`EndpointSampler::for_each`].
//!
//! **Two threads** (`[matcher] threads = 2`). For each evaluation the calling thread samples
//! chunks of endpoints from the front through its map and a helper thread chunks from the back
//! through an [`InterpolatedMap::fork`] of it, into a buffer, until they meet; the consumer
//! sees the calling thread's samples as they come and then the buffer's. Every sample is the
//! value of [`InterpolatedMap::sample_endpoint`] (a fork's caches are its own, and the caches
//! only save reads), and the consumer sees them in the same order as on one thread, so sums
//! over them have the same bits. Where the two meet depends on timing only (a helper that
//! gets no core takes nothing), and moves little between evaluations, so each endpoint mostly
//! stays with one thread's per-endpoint memo. The helper lives for one match (a scoped thread);
//! both sides wait for each other by spinning briefly, then parking.

use super::{InterpolatedMap, MapSample, PlanarPose, StabilizedScan};
use crate::math::Vec3;
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock, PoisonError};
use std::thread::{self, Thread};
use std::time::{Duration, Instant};

/// Fewest endpoints worth a second thread.
const MIN_ENDPOINTS: usize = 64;

/// Endpoints claimed at a time (≈ 1 µs of sampling).
const CHUNK: usize = 16;

/// Endpoint indices are packed in 24 bits of the claim word.
const MAX_ENDPOINTS: usize = 1 << 24;

/// How long a waiting side spins before parking: longer than one evaluation (≈ 50 µs), so a
/// helper that has a core of its own catches the next request without being woken.
const SPIN_TIME: Duration = Duration::from_micros(100);

/// Spin-loop hints between two looks at the clock while spinning.
const SPINS: u32 = 64;

/// A helper that took less than this share of the endpoints …
const LOW_SHARE: f64 = 0.15;

/// … in this many evaluations in a row, after the first [`WARM_UP`] of its match (the thread
/// is starting), has no core of its own (the machine is busy): it is stopped for the rest of
/// the match, and the next matches run on one thread …
const LOW_SHARE_STREAK: u32 = 3;
const WARM_UP: u32 = 2;

/// … the first this many of them, doubling while helpers keep failing (up to
/// [`MAX_BACKOFF`] matches), so a busy machine pays for a helper only once in a while.
const FIRST_BACKOFF: u32 = 8;
const MAX_BACKOFF: u32 = 256;

/// Matches still to run on one thread, and the backoff after the next failing helper (shared by
/// all matchers of the process: it tracks whether the machine has a free core).
static SKIP_MATCHES: AtomicU32 = AtomicU32::new(0);
static BACKOFF: AtomicU32 = AtomicU32::new(FIRST_BACKOFF);

/// The samples of one match's endpoints (module docs).
pub(super) struct EndpointSampler<'a, M: ?Sized> {
    map: &'a M,
    scan: StabilizedScan<'a>,
    helper: Option<&'a Helper>,
    /// Evaluations with the helper so far, and those in a row in which it took less than
    /// [`LOW_SHARE`].
    evaluations: Cell<u32>,
    low_share: Cell<u32>,
    /// The helper was stopped for lack of a core: the rest of the match runs on one thread.
    retired: Cell<bool>,
}

impl<'a, M: ?Sized> EndpointSampler<'a, M> {
    fn new(map: &'a M, scan: StabilizedScan<'a>, helper: Option<&'a Helper>) -> Self {
        Self {
            map,
            scan,
            helper,
            evaluations: Cell::new(0),
            low_share: Cell::new(0),
            retired: Cell::new(false),
        }
    }
}

/// The logical cores the process may use (1 when unknown), looked up once.
fn cores() -> usize {
    static CORES: OnceLock<usize> = OnceLock::new();
    *CORES.get_or_init(|| thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Whether this match may start a helper (see [`SKIP_MATCHES`]).
fn helper_wanted() -> bool {
    SKIP_MATCHES
        .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |n| n.checked_sub(1))
        .is_err()
}

/// Records how the match's helper fared: a retired one makes the next matches skip theirs.
fn helper_outcome(retired: bool) {
    if retired {
        let backoff = BACKOFF.load(Ordering::Relaxed);
        SKIP_MATCHES.store(backoff, Ordering::Relaxed);
        BACKOFF.store((2 * backoff).min(MAX_BACKOFF), Ordering::Relaxed);
    } else {
        BACKOFF.store(FIRST_BACKOFF, Ordering::Relaxed);
    }
}

/// Runs `body` with the sampler of one match over `scan` on `map`: with `threads` ≥ 2, two
/// cores, a map that forks and enough endpoints, a helper thread samples for the match's
/// duration.
pub(super) fn with_sampler<M: InterpolatedMap + ?Sized, R>(
    map: &M,
    scan: &StabilizedScan<'_>,
    threads: usize,
    body: impl FnOnce(&EndpointSampler<'_, M>) -> R,
) -> R {
    let n = scan.points_in_stabilized.len();
    let wanted = threads >= 2 && (MIN_ENDPOINTS..MAX_ENDPOINTS).contains(&n) && cores() >= 2;
    let fork = match wanted && helper_wanted() {
        true => map.fork(),
        false => None,
    };
    let Some(fork) = fork else {
        return body(&EndpointSampler::new(map, *scan, None));
    };
    let helper = Helper::new(n);
    thread::scope(|s| {
        let shared = &helper;
        let spawned = thread::Builder::new()
            .name("octoslam-sampler".into())
            .spawn_scoped(s, move || shared.serve(fork.as_ref(), scan));
        // No thread to be had (a process limit): this match runs on one thread.
        let Ok(worker) = spawned else {
            return body(&EndpointSampler::new(map, *scan, None));
        };
        helper.worker.get_or_init(|| worker.thread().clone());
        let _stop = StopOnDrop(&helper);
        let sampler = EndpointSampler::new(map, *scan, Some(&helper));
        let result = body(&sampler);
        helper_outcome(sampler.retired.get());
        result
    })
}

impl<M: InterpolatedMap + ?Sized> EndpointSampler<'_, M> {
    /// The map being matched against (on the calling thread).
    pub(super) fn map(&self) -> &M {
        self.map
    }

    /// The scan being matched.
    pub(super) fn scan(&self) -> &StabilizedScan<'_> {
        &self.scan
    }

    /// Calls `f(dᵢ, M(T ⊗ dᵢ))` for every endpoint `dᵢ` in order, the sample `None` where the
    /// map cannot sample the endpoint ([`InterpolatedMap::sample_endpoint`]). On one thread
    /// this is the plain loop, inlined into the consumer (its sums stay in registers).
    #[inline(always)]
    pub(super) fn for_each(
        &self,
        pose: &PlanarPose,
        level: usize,
        mut f: impl FnMut(&Vec3, Option<MapSample>),
    ) {
        if let Some(helper) = self.helper.filter(|_| !self.retired.get()) {
            return self.for_each_split(helper, pose, level, &mut f);
        }
        let t = pose.with_trig();
        let (map, z) = (self.map, self.scan.z);
        for (i, d) in self.scan.points_in_stabilized.iter().enumerate() {
            f(d, map.sample_endpoint(i, &t.apply(d, z), level));
        }
    }

    /// [`EndpointSampler::for_each`] with the helper (module docs).
    #[inline(never)]
    fn for_each_split(
        &self,
        helper: &Helper,
        pose: &PlanarPose,
        level: usize,
        f: &mut impl FnMut(&Vec3, Option<MapSample>),
    ) {
        let t = pose.with_trig();
        let (map, z) = (self.map, self.scan.z);
        let points = self.scan.points_in_stabilized;
        let job = helper.post(*pose, level);
        while let Some((from, to)) = helper.claim_front(job) {
            for (i, d) in points[from..to].iter().enumerate() {
                f(d, map.sample_endpoint(from + i, &t.apply(d, z), level));
            }
        }
        let meet = helper.meeting_point();
        if meet < points.len() {
            let samples = helper.collect(job);
            for (d, m) in points[meet..].iter().zip(&samples[meet..]) {
                f(d, *m);
            }
        }
        self.note_share(helper, meet);
    }
}

impl<M: ?Sized> EndpointSampler<'_, M> {
    /// Counts an evaluation in which the helper took endpoints `meet..` and stops a helper
    /// that keeps taking too few (it has no core of its own).
    fn note_share(&self, helper: &Helper, meet: usize) {
        let evaluations = self.evaluations.get() + 1;
        self.evaluations.set(evaluations);
        let share = (helper.n - meet) as f64 / helper.n as f64;
        let streak = if share < LOW_SHARE && evaluations > WARM_UP {
            self.low_share.get() + 1
        } else {
            0
        };
        self.low_share.set(streak);
        // The unit tests keep every helper, so that the two-thread path is what they check.
        if streak >= LOW_SHARE_STREAK && !cfg!(test) {
            self.retired.set(true);
            helper.stop();
        }
    }
}

/// A request to the helper: the number, pose and level of one evaluation.
#[derive(Clone, Copy)]
struct Request {
    job: u64,
    pose: PlanarPose,
    level: usize,
}

/// The claim word: the request's number (16 bits), the next front index and the back end
/// (24 bits each); `[front, back)` is still unclaimed.
fn pack(job: u64, front: usize, back: usize) -> u64 {
    (job & 0xFFFF) << 48 | (front as u64) << 24 | back as u64
}

fn unpack(word: u64) -> (u64, usize, usize) {
    let mask = (MAX_ENDPOINTS - 1) as u64;
    (
        word >> 48,
        (word >> 24 & mask) as usize,
        (word & mask) as usize,
    )
}

/// What the calling thread and the helper share. Requests are numbered 1, 2, …; the calling
/// thread claims chunks of `[front, back)` from the front and the helper from the back
/// (compare-and-swap on one word), and the helper sets `served` to a request's number once it
/// has stopped claiming for it.
struct Helper {
    n: usize,
    request: Mutex<Request>,
    claims: AtomicU64,
    posted: AtomicU64,
    served: AtomicU64,
    /// The match is over (or the helper died): the helper returns.
    stop: AtomicBool,
    /// The helper's samples, by endpoint index.
    samples: Mutex<Vec<Option<MapSample>>>,
    caller: Thread,
    worker: OnceLock<Thread>,
}

/// Spins until `ready` for up to [`SPIN_TIME`], then parks until it is (the other side unparks
/// after making it so).
fn wait_for(ready: impl Fn() -> bool) {
    let start = Instant::now();
    loop {
        for _ in 0..SPINS {
            if ready() {
                return;
            }
            std::hint::spin_loop();
        }
        if start.elapsed() > SPIN_TIME {
            break;
        }
    }
    while !ready() {
        thread::park();
    }
}

impl Helper {
    fn new(n: usize) -> Self {
        Self {
            n,
            request: Mutex::new(Request {
                job: 0,
                pose: PlanarPose::default(),
                level: 0,
            }),
            claims: AtomicU64::new(pack(0, 0, 0)),
            posted: AtomicU64::new(0),
            served: AtomicU64::new(0),
            stop: AtomicBool::new(false),
            samples: Mutex::new(vec![None; n]),
            caller: thread::current(),
            worker: OnceLock::new(),
        }
    }

    /// Tells the helper to return, and wakes both sides.
    fn stop(&self) {
        self.stop.store(true, Ordering::Release);
        self.unpark_worker();
        self.caller.unpark();
    }

    fn unpark_worker(&self) {
        if let Some(worker) = self.worker.get() {
            worker.unpark();
        }
    }

    /// Offers the next evaluation, all endpoints unclaimed; returns its number.
    fn post(&self, pose: PlanarPose, level: usize) -> u64 {
        let job = self.posted.load(Ordering::Relaxed) + 1;
        *self.request.lock().unwrap_or_else(PoisonError::into_inner) = Request { job, pose, level };
        self.claims.store(pack(job, 0, self.n), Ordering::Release);
        self.posted.store(job, Ordering::Release);
        self.unpark_worker();
        job
    }

    /// Claims the next chunk from the front for the calling thread, if any is left.
    fn claim_front(&self, job: u64) -> Option<(usize, usize)> {
        self.claim(job, true)
    }

    /// Claims the next chunk from the back for the helper, if any is left of request `job`.
    fn claim_back(&self, job: u64) -> Option<(usize, usize)> {
        self.claim(job, false)
    }

    /// Claims a chunk of request `job` at the front or the back of the unclaimed range and
    /// removes it from the range.
    fn claim(&self, job: u64, front_end: bool) -> Option<(usize, usize)> {
        let mut word = self.claims.load(Ordering::Acquire);
        loop {
            let (j, front, back) = unpack(word);
            if j != job & 0xFFFF || front >= back {
                return None;
            }
            let (chunk, next) = match front_end {
                true => {
                    let to = (front + CHUNK).min(back);
                    ((front, to), pack(job, to, back))
                }
                false => {
                    let from = back.saturating_sub(CHUNK).max(front);
                    ((from, back), pack(job, front, from))
                }
            };
            match self
                .claims
                .compare_exchange_weak(word, next, Ordering::AcqRel, Ordering::Acquire)
            {
                Ok(_) => return Some(chunk),
                Err(now) => word = now,
            }
        }
    }

    /// Where the calling thread's range ends and the helper's begins, once all is claimed.
    fn meeting_point(&self) -> usize {
        unpack(self.claims.load(Ordering::Acquire)).2
    }

    /// The helper's samples of request `job`, once it has stopped claiming for it.
    ///
    /// # Panics
    /// If the helper thread panicked (the scope then re-raises its panic).
    fn collect(&self, job: u64) -> std::sync::MutexGuard<'_, Vec<Option<MapSample>>> {
        wait_for(|| {
            self.served.load(Ordering::Acquire) >= job || self.stop.load(Ordering::Acquire)
        });
        assert!(
            self.served.load(Ordering::Acquire) >= job,
            "matching: the sampling thread stopped"
        );
        self.samples.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The helper's loop: for every request, claim chunks from the back and sample them into
    /// the buffer on `map`, until stopped.
    fn serve(&self, map: &(dyn InterpolatedMap + Send + '_), scan: &StabilizedScan<'_>) {
        let _stop = StopOnDrop(self);
        let points = scan.points_in_stabilized;
        let mut seen = 0;
        loop {
            wait_for(|| {
                self.posted.load(Ordering::Acquire) != seen || self.stop.load(Ordering::Acquire)
            });
            if self.stop.load(Ordering::Acquire) {
                return;
            }
            let Request { job, pose, level } =
                *self.request.lock().unwrap_or_else(PoisonError::into_inner);
            let t = pose.with_trig();
            let mut samples = self.samples.lock().unwrap_or_else(PoisonError::into_inner);
            while let Some((from, to)) = self.claim_back(job) {
                for (i, d) in points.iter().enumerate().take(to).skip(from) {
                    samples[i] = map.sample_endpoint(i, &t.apply(d, scan.z), level);
                }
            }
            drop(samples);
            seen = job;
            self.served.store(job, Ordering::Release);
            self.caller.unpark();
        }
    }
}

/// Stops the helper when dropped: at the end of the match, or when either side unwinds (so
/// neither waits for the other for ever).
struct StopOnDrop<'a>(&'a Helper);

impl Drop for StopOnDrop<'_> {
    fn drop(&mut self) {
        self.0.stop();
    }
}

#[cfg(test)]
#[path = "endpoint_sampler_tests.rs"]
mod tests;
