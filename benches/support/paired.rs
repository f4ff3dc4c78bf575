//! Paired ratios: the generated code and its ceiling timed in alternating rounds, so that the
//! ratio of the two is measured under the same machine conditions. The machine these figures
//! come from is a shared virtual machine whose speed drifts by 10-40% within seconds, more than
//! criterion's one-benchmark-after-the-other order can absorb; criterion gives the absolute
//! figures, this gives the ratios. Off unless `RSL_PAIRED` is set (to `all`, or to a part of
//! the names to measure: `RSL_PAIRED=plastic cargo bench --bench shaders -- plastic`).

use std::time::Instant;

/// Rounds per pair (odd, for a median).
const ROUNDS: usize = 41;
/// The time one batch of the generated code should take.
const BATCH_SECONDS: f64 = 2e-3;

fn wanted(name: &str) -> bool {
    match std::env::var("RSL_PAIRED") {
        Ok(f) => f == "all" || name.contains(&f),
        Err(_) => false,
    }
}

fn time(f: &mut dyn FnMut(), k: usize) -> f64 {
    let t = Instant::now();
    for _ in 0..k {
        f();
    }
    t.elapsed().as_secs_f64()
}

/// Prints the median over alternating rounds of ceiling time / generated time for `name`, and
/// the generated code's speed in shading points per second.
pub fn measure(name: &str, points: usize, mut generated: impl FnMut(), mut ceiling: impl FnMut()) {
    if !wanted(name) {
        return;
    }
    // warm up both, then size the batches
    time(&mut generated, 10);
    time(&mut ceiling, 10);
    let mut k = 1;
    while k < 1 << 20 && time(&mut generated, k) < BATCH_SECONDS {
        k *= 2;
    }
    let mut ratios = Vec::with_capacity(ROUNDS);
    let mut per_grid = Vec::with_capacity(ROUNDS);
    for round in 0..ROUNDS {
        // alternate which goes first, so neither always follows the other
        let (g, c) = if round % 2 == 0 {
            let g = time(&mut generated, k);
            (g, time(&mut ceiling, k))
        } else {
            let c = time(&mut ceiling, k);
            (time(&mut generated, k), c)
        };
        ratios.push(c / g);
        per_grid.push(g / k as f64);
    }
    ratios.sort_by(f64::total_cmp);
    per_grid.sort_by(f64::total_cmp);
    let q = |v: &[f64], f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
    println!(
        "paired {name}: ceiling / generated = {:.2} (median of {ROUNDS} alternating rounds, \
         quartiles {:.2}-{:.2}); generated {:.1} Mpts/s",
        q(&ratios, 0.5),
        q(&ratios, 0.25),
        q(&ratios, 0.75),
        points as f64 / q(&per_grid, 0.5) / 1e6,
    );
}
