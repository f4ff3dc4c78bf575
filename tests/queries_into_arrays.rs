//! attribute(), option() and rendererinfo() into fixed-length uniform arrays: the value is
//! copied when it is an array of the same element type and length, else the call gives 0.

use rsl::runtime::context::{ShadeCtx, WarnOnce};
use rsl::runtime::glam::Vec3;
use rsl::runtime::grid::Grid;
use rsl::runtime::services::Services;
use rsl::runtime::shader::SurfaceShader;
use rsl::runtime::value::Value;

mod option_array {
    rsl::include_rsl!("tests/fixtures/queries/option_array.sl");
}

/// A host with a 640 x 480 frame (pixel aspect 1); everything else is the default.
struct Frame;

impl Services for Frame {
    fn option(&self, name: &str) -> Option<Value> {
        (name == "Format").then(|| Value::FloatArray(vec![640.0, 480.0, 1.0]))
    }
}

fn shade(services: &dyn Services) -> Grid {
    let s = option_array::OptionArray::default();
    let mut g = Grid::test_grid(3, 2);
    let warnings = WarnOnce::default();
    let mut ctx = ShadeCtx::new(services, &[]).with_warnings(&warnings);
    s.surface(&mut g, &mut ctx);
    g
}

#[test]
fn a_known_option_fills_an_array_of_its_length() {
    let g = shade(&Frame);
    for k in 0..g.len() {
        // fmt = {640, 480, 1}; the default rendererinfo "version" is {0, 1, 0, 0}: ver[1] = 1.
        assert_eq!(g.ci.get(k), Vec3::new(640.0, 1480.0, 1.0));
        // f = 1; b = 0 (three floats do not fit bad[2], which keeps 5 + 6); v = 1.
        assert_eq!(g.oi.get(k), Vec3::new(1.0, 0.0, 111.0));
    }
}

#[test]
fn an_unknown_option_leaves_the_array_alone() {
    static NONE: rsl::runtime::services::DefaultServices = rsl::runtime::services::DefaultServices;
    let g = shade(&NONE);
    for k in 0..g.len() {
        assert_eq!(g.ci.get(k), Vec3::new(7.0, 1008.0, 9.0));
        assert_eq!(g.oi.get(k), Vec3::new(0.0, 0.0, 111.0));
    }
}
