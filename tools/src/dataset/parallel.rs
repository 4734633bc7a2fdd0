//! Deterministic fan-out over a few threads: item `i` is computed from `i`
//! alone, so the result is the same whatever the thread count.

/// The number of worker threads to use when a config says 0 (auto).
pub fn thread_count(requested: usize) -> usize {
    if requested > 0 { requested } else { std::thread::available_parallelism().map_or(1, |n| n.get()) }
}

/// `(start..end).map(f)` computed on `threads` scoped threads, in order.
pub fn parallel_map<T: Send>(start: usize, end: usize, threads: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = threads.clamp(1, (end - start).max(1));
    if threads == 1 {
        return (start..end).map(f).collect();
    }
    let f = &f;
    let mut parts: Vec<Vec<(usize, T)>> = std::thread::scope(|s| {
        let handles: Vec<_> =
            (0..threads).map(|k| s.spawn(move || (start + k..end).step_by(threads).map(|i| (i, f(i))).collect::<Vec<_>>())).collect();
        handles.into_iter().map(|h| h.join().expect("dataset worker panicked")).collect()
    });
    let mut out: Vec<(usize, T)> = parts.iter_mut().flat_map(std::mem::take).collect();
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, t)| t).collect()
}
