//! random(): range, moments, uniformity, independence and reproducibility.

mod common;

use common::{correlation, mean_var};
use rsl_runtime::ops::random::{Rng, random_at, vrandom_at};

/// Checks that `v` looks like a uniform sample on [0, 1): range, mean 1/2, variance 1/12,
/// 20 equally filled bins, and no correlation between consecutive values.
fn assert_uniform(what: &str, v: &[f64]) {
    assert!(v.iter().all(|x| (0.0..1.0).contains(x)), "{what}: out of [0, 1)");
    let n = v.len() as f64;
    let (mean, var) = mean_var(v);
    // the standard error of the mean is sqrt(1/12/n); allow about five of them
    assert!((mean - 0.5).abs() < 5.0 * (1.0 / 12.0 / n).sqrt(), "{what}: mean {mean}");
    assert!((var - 1.0 / 12.0).abs() < 0.002, "{what}: variance {var}");
    let mut bins = [0usize; 20];
    for x in v {
        bins[(x * 20.0) as usize] += 1;
    }
    let expect = n / 20.0;
    let chi2: f64 = bins.iter().map(|&b| (b as f64 - expect).powi(2) / expect).sum();
    // 19 degrees of freedom: the 99.9% quantile is 43.8
    assert!(chi2 < 43.8, "{what}: chi-square {chi2} over bins {bins:?}");
    let r = correlation(&v[..v.len() - 1], &v[1..]);
    assert!(r.abs() < 0.02, "{what}: lag-1 correlation {r}");
}

#[test]
fn random_at_is_uniform_along_points_sites_and_seeds() {
    let along_points: Vec<f64> = (0..100_000).map(|i| random_at(7, i, 3) as f64).collect();
    assert_uniform("along points", &along_points);
    let along_sites: Vec<f64> = (0..100_000).map(|i| random_at(7, 12, i) as f64).collect();
    assert_uniform("along call sites", &along_sites);
    let along_seeds: Vec<f64> = (0..100_000).map(|i| random_at(i, 12, 3) as f64).collect();
    assert_uniform("along seeds", &along_seeds);
}

#[test]
fn same_inputs_same_value_different_inputs_different_values() {
    for i in 0..1000 {
        assert_eq!(random_at(1, i, 2), random_at(1, i, 2));
        assert_eq!(vrandom_at(1, i, 2), vrandom_at(1, i, 2));
        // neighbours in any argument differ (a tie has probability 2^-24)
        assert_ne!(random_at(1, i, 2), random_at(1, i + 1, 2));
        assert_ne!(random_at(1, i, 2), random_at(1, i, 3));
        assert_ne!(random_at(1, i, 2), random_at(2, i, 2));
        // the arguments are not interchangeable
        assert_ne!(random_at(1, i, 2), random_at(1, 2, i + 1000));
    }
    // Distinct indices give distinct 32-bit hashes, so equal floats only come from the 24-bit
    // rounding: about n²/2^25 ties among n values (298 for n = 10^5). Expect no more than twice.
    let mut v: Vec<u32> =
        (0..100_000).map(|i| (random_at(9, i, 0) * 16_777_216.0) as u32).collect();
    v.sort_unstable();
    let ties = v.windows(2).filter(|w| w[0] == w[1]).count();
    assert!(ties < 600, "{ties} ties");
}

#[test]
fn evaluation_order_does_not_matter() {
    let forward: Vec<f32> = (0..500).map(|i| random_at(5, i, 1)).collect();
    let backward: Vec<f32> = (0..500).rev().map(|i| random_at(5, i, 1)).collect();
    assert!(forward.iter().eq(backward.iter().rev()));
}

#[test]
fn vector_random_has_independent_uniform_channels() {
    let v: Vec<_> = (0..100_000).map(|i| vrandom_at(3, i, 8)).collect();
    let ch: Vec<Vec<f64>> = (0..3).map(|c| v.iter().map(|p| p[c] as f64).collect()).collect();
    for (c, values) in ch.iter().enumerate() {
        assert_uniform(&format!("channel {c}"), values);
    }
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let r = correlation(&ch[i], &ch[j]);
        assert!(r.abs() < 0.02, "channels {i},{j}: {r}");
    }
    assert_eq!(vrandom_at(3, 17, 8).x, random_at(3, 17, 8));
}

#[test]
fn rng_streams() {
    let mut a = Rng::new(1, 2, 3);
    let replay = a;
    let stream: Vec<f64> = (0..100_000).map(|_| a.next_f32() as f64).collect();
    assert_uniform("rng stream", &stream);
    let mut b = replay;
    assert!((0..100).all(|k| b.next_f32() as f64 == stream[k]));
    // other points or call sites give other streams
    let mut c = Rng::new(1, 3, 3);
    let mut d = Rng::new(1, 2, 4);
    let other: Vec<f64> = (0..1000).map(|_| c.next_f32() as f64).collect();
    assert!(correlation(&stream[..1000], &other).abs() < 0.1);
    assert_ne!(d.next_f32() as f64, stream[0]);
    // vectors draw three values
    let mut e = replay;
    let v = e.next_vec3();
    assert_eq!([v.x as f64, v.y as f64, v.z as f64], [stream[0], stream[1], stream[2]]);
    // streams of neighbouring points are uncorrelated value by value
    let firsts: Vec<f64> = (0..50_000).map(|i| Rng::new(4, i, 0).next_f32() as f64).collect();
    assert_uniform("first values over points", &firsts);
}
