//! An example renderer host for rsl: two spheres in front of a backdrop, ray-cast from a
//! camera at the origin looking down +z, shaded as two grids and written to an OpenEXR file.
//!
//! - the left sphere's surface, `plastic`, comes from `include_rsl!` (shaders/plastic.sl of
//!   the rsl repository, compiled when this crate is);
//! - the right sphere's surface, `checker`, and both lights, `keylight` and `fill`, come from
//!   this crate's build.rs (`rsl_codegen::compile_dir("shaders")`), the lights picked by name
//!   from the generated `REGISTRY` with parameters set by name.
//!
//! `cargo run -p rsl-example-host -- [OUT.exr] [WIDTH HEIGHT]` (default host.exr, 320 x 160).

use std::sync::Arc;

use rsl_runtime::context::ShadeCtx;
use rsl_runtime::glam::{Mat4, Vec3};
use rsl_runtime::grid::{Grid, Triples};
use rsl_runtime::light::LightInstance;
use rsl_runtime::services::DefaultServices;
use rsl_runtime::shader::SurfaceShader;
use rsl_runtime::value::Value;

rsl_runtime::include_shaders!();

mod plastic {
    rsl_macros::include_rsl!("../../shaders/plastic.sl");
}

/// Where the key light is, in camera space.
const KEY_AT: Vec3 = Vec3::new(-2.5, 3.0, 0.5);

/// A sphere in camera space.
#[derive(Clone, Copy)]
struct Sphere {
    center: Vec3,
    radius: f32,
}

/// The first hit of the ray from the origin along `dir` (unit length) with the sphere.
fn hit(sphere: Sphere, dir: Vec3) -> Option<f32> {
    let b = dir.dot(sphere.center);
    let c = sphere.center.length_squared() - sphere.radius * sphere.radius;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let t = b - disc.sqrt();
    (t > 0.0).then_some(t)
}

/// The grid of an `nu` x `nv` block of pixels starting at column `x0` of a `w` x `h` image:
/// P, N, I and (s, t) where each pixel's ray meets the sphere, or the backdrop at z = 6.
fn grid_for(sphere: Sphere, x0: usize, nu: usize, w: usize, h: usize) -> Grid {
    let mut g = Grid::test_grid(nu, h);
    let n = g.len();
    let aspect = w as f32 / h as f32;
    let (mut p, mut nn) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for k in 0..n {
        let (px, py) = (x0 + k % nu, k / nu);
        let sx = ((px as f32 + 0.5) / w as f32 * 2.0 - 1.0) * aspect * 0.6;
        let sy = -((py as f32 + 0.5) / h as f32 * 2.0 - 1.0) * 0.6;
        let dir = Vec3::new(sx, sy, 1.0).normalize();
        let (pos, normal, s, t) = match hit(sphere, dir) {
            Some(d) => {
                let pos = dir * d;
                let nrm = (pos - sphere.center) / sphere.radius;
                let s = nrm.x.atan2(-nrm.z) / std::f32::consts::TAU + 0.5;
                let t = nrm.y.clamp(-1.0, 1.0).acos() / std::f32::consts::PI;
                (pos, nrm, s, t)
            }
            None => {
                let pos = dir * (6.0 / dir.z);
                (pos, Vec3::new(0.0, 0.0, -1.0), pos.x / 4.0, pos.y / 4.0)
            }
        };
        p.push(pos);
        nn.push(normal);
        g.s[k] = s;
        g.t[k] = t;
    }
    g.p = Triples::from_fn(n, |k| p[k]);
    g.i = g.p.clone();
    g.n = Triples::from_fn(n, |k| nn[k]);
    g.ng = g.n.clone();
    g
}

/// The lights, picked from the build.rs registry by name.
fn lights() -> Vec<LightInstance> {
    let make = |name: &str, params: &[(&str, Value)], at: Mat4| {
        let entry = REGISTRY.get(name).expect("a shader of shaders/");
        let shader = entry.instantiate(params).expect("known parameters");
        let light = shader.into_light().expect("a light shader");
        LightInstance::new(Arc::clone(&light), at)
    };
    vec![
        make("keylight", &[("intensity", Value::Float(14.0))], Mat4::from_translation(KEY_AT)),
        make("fill", &[], Mat4::IDENTITY),
    ]
}

/// Renders the scene: RGBA per pixel, row by row.
fn render(w: usize, h: usize) -> Vec<[f32; 4]> {
    let lights = lights();
    let services = DefaultServices;
    let half = w / 2;
    let left = Sphere { center: Vec3::new(-1.1, 0.0, 4.0), radius: 1.0 };
    let right = Sphere { center: Vec3::new(1.1, 0.0, 4.0), radius: 1.0 };
    let mut image = vec![[0.0; 4]; w * h];
    let plastic = plastic::Plastic::default();
    let checker = checker::Checker::default();
    let blocks: [(Sphere, usize, usize, &dyn SurfaceShader); 2] =
        [(left, 0, half, &plastic), (right, half, w - half, &checker)];
    for (sphere, x0, nu, shader) in blocks {
        if nu == 0 {
            continue;
        }
        let mut g = grid_for(sphere, x0, nu, w, h);
        let mut ctx = ShadeCtx::new(&services, &lights);
        shader.surface(&mut g, &mut ctx);
        for k in 0..g.len() {
            let (c, o) = (g.ci.get(k), g.oi.get(k));
            let alpha = (o.x + o.y + o.z) / 3.0;
            image[(k / nu) * w + x0 + k % nu] = [c.x, c.y, c.z, alpha];
        }
    }
    image
}

fn write_exr(path: &str, w: usize, h: usize, image: &[[f32; 4]]) -> Result<(), exr::error::Error> {
    exr::prelude::write_rgba_file(path, w, h, |x, y| {
        let [r, g, b, a] = image[y * w + x];
        (r, g, b, a)
    })
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args.first().map(String::as_str).unwrap_or("host.exr");
    let size = |i: usize, default: usize| {
        args.get(i).and_then(|a| a.parse::<usize>().ok()).filter(|&n| n > 0).unwrap_or(default)
    };
    let (w, h) = (size(1, 320), size(2, 160));
    let image = render(w, h);
    match write_exr(path, w, h, &image) {
        Ok(()) => {
            println!(
                "wrote {path}: {w} x {h}, shaders {:?} + plastic",
                REGISTRY.names().collect::<Vec<_>>()
            );
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: cannot write {path}: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_meets_a_sphere_at_its_near_side() {
        // Straight ahead into a unit sphere at z = 4: the hit is at z = 3.
        let s = Sphere { center: Vec3::new(0.0, 0.0, 4.0), radius: 1.0 };
        assert!((hit(s, Vec3::Z).unwrap() - 3.0).abs() < 1e-6);
        assert_eq!(hit(s, Vec3::Y), None);
    }

    #[test]
    fn the_spheres_are_lit_from_the_key_light_side() {
        let (w, h) = (64, 32);
        let image = render(w, h);
        assert!(image.iter().all(|p| p.iter().all(|c| c.is_finite() && *c >= 0.0)));
        let lum = |x: usize, y: usize| {
            let [r, g, b, _] = image[y * w + x];
            r + g + b
        };
        // The left sphere spans about columns 6..26: its upper left (towards the key light at
        // upper left) is brighter than its lower right.
        assert!(lum(12, 10) > lum(22, 22), "{} {}", lum(12, 10), lum(22, 22));
        // The plastic sphere is opaque: Oi = Os = 1.
        assert_eq!(image[16 * w + 16][3], 1.0);
    }

    #[test]
    fn the_image_is_written_as_exr_and_reads_back() {
        let (w, h) = (8, 4);
        let image = render(w, h);
        let path = std::env::temp_dir().join(format!("rsl-host-{}.exr", std::process::id()));
        let path_s = path.display().to_string();
        write_exr(&path_s, w, h, &image).unwrap();
        let read = exr::prelude::read_first_rgba_layer_from_file(
            &path,
            |res, _| vec![[0.0f32; 4]; res.width() * res.height()],
            move |px: &mut Vec<[f32; 4]>, pos, (r, g, b, a): (f32, f32, f32, f32)| {
                px[pos.y() * w + pos.x()] = [r, g, b, a];
            },
        )
        .unwrap();
        assert_eq!(read.layer_data.channel_data.pixels, image);
        let _ = std::fs::remove_file(&path);
    }
}
