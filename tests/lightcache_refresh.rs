//! `illuminance(..., "lightcache", "refresh")` inside a fused loop: the light cache is cleared
//! and the lights run again, and the body sees the same light as the cached loops.

use std::sync::{Arc, Mutex};

use rsl::runtime::context::{ShadeCtx, WarnOnce};
use rsl::runtime::glam::{Mat4, Vec3};
use rsl::runtime::grid::Grid;
use rsl::runtime::light::LightInstance;
use rsl::runtime::services::Services;
use rsl::runtime::shader::SurfaceShader;

mod counted_light {
    rsl::include_rsl!("tests/fixtures/queries/counted_light.sl");
}
mod refresh_fused {
    rsl::include_rsl!("tests/fixtures/queries/refresh_fused.sl");
}

/// A host that keeps what shaders print.
#[derive(Default)]
struct Printed(Mutex<Vec<String>>);

impl Services for Printed {
    fn print(&self, text: &str) {
        self.0.lock().map(|mut v| v.push(text.to_string())).unwrap_or_default();
    }
}

#[test]
fn a_refresh_runs_the_lights_again() {
    let host = Printed::default();
    let lights =
        vec![LightInstance::new(Arc::new(counted_light::CountedLight::default()), Mat4::IDENTITY)];
    let warnings = WarnOnce::default();
    let mut ctx = ShadeCtx::new(&host, &lights).with_warnings(&warnings);
    let mut g = Grid::test_grid(3, 2);
    refresh_fused::RefreshFused::default().surface(&mut g, &mut ctx);
    // Once for the first two loops (the second hits the cache), once more after the refresh.
    let printed = host.0.lock().map(|v| v.clone()).unwrap_or_default();
    assert_eq!(printed, vec!["ran\n".to_string(), "ran\n".to_string()]);
    for k in 0..g.len() {
        // N = (0, 0, -1) faces I, so Nf = N; the light along +z gives L = (0, 0, -1), so
        // L . Nf = 1 and every loop adds Cl = (1, 0.5, 0.25): Ci = (1 + 2 + 4) Cl.
        let ci = g.ci.get(k);
        assert!((ci - Vec3::new(7.0, 3.5, 1.75)).abs().max_element() < 1e-5, "{ci}");
    }
}
