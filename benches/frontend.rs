//! Front-end speed: preprocess + parse of a 2,000-line shader (goal: under 20 ms).

use criterion::{Criterion, criterion_group, criterion_main};
use rsl::frontend::{driver, preprocess};

#[path = "support/synth.rs"]
mod synth;

fn frontend(c: &mut Criterion) {
    let text = synth::synth_shader(2000);
    let opts = preprocess::Options::default();
    let mut group = c.benchmark_group("frontend");
    group.bench_function("preprocess_parse_2000_lines", |b| {
        b.iter(|| {
            let parsed =
                driver::parse_text("synth.sl", text.clone(), &opts, &mut preprocess::FsLoader);
            assert!(!parsed.has_errors());
            parsed
        })
    });
    group.finish();
}

criterion_group!(benches, frontend);
criterion_main!(benches);
