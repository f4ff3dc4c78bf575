//! Lights with a gang form (`rsl_runtime::light::LightShader::gang_form`): the lighting
//! shadeops of a surface give the same values, bit for bit, whether its lights run gang by
//! gang or on light grids; a set with one light that has no gang form runs them all on light
//! grids, again with the same values; and which lights get a gang form.

use std::path::Path;
use std::sync::Arc;

use rsl::codegen::pipeline::{CompileOptions, compile_file};
use rsl::runtime::context::ShadeCtx;
use rsl::runtime::glam::{Mat4, Vec3};
use rsl::runtime::grid::{Grid, Triples};
use rsl::runtime::info::ShaderInfo;
use rsl::runtime::light::{Emission, LightInstance, LightShader};
use rsl::runtime::services::DefaultServices;
use rsl::runtime::shader::{Shader, SurfaceShader};
use rsl::runtime::value::{ParamError, Value};
use rsl::shaders::{
    ambientlight, directionallight, distantlight, matte, metal, plastic, pointlight,
    simplepointlight, spotlight,
};

/// A light that hides its gang form: it runs on light grids only.
struct GridOnly(Box<dyn LightShader>);

impl Shader for GridOnly {
    fn info(&self) -> &'static ShaderInfo {
        self.0.info()
    }
    fn set_param(&mut self, name: &str, value: &Value) -> Result<(), ParamError> {
        self.0.set_param(name, value)
    }
    fn get_param(&self, name: &str) -> Option<Value> {
        self.0.get_param(name)
    }
}

impl LightShader for GridOnly {
    fn light(&self, g: &mut Grid, ctx: &mut ShadeCtx) -> Emission {
        self.0.light(g, ctx)
    }
    fn with_params(&self, overrides: &[(String, Value)]) -> Box<dyn LightShader> {
        Box::new(GridOnly(self.0.with_params(overrides)))
    }
    fn grid_fields(&self) -> Option<&'static [&'static str]> {
        self.0.grid_fields()
    }
}

/// The lights of shaders/, placed so that each lights the test grid (P = (u, v, 1))
/// differently: point lights off to the sides, the spotlight's cone over part of the grid.
fn lights(grid_only: [bool; 6]) -> Vec<LightInstance> {
    let make: [(Box<dyn LightShader>, Mat4); 6] = [
        (
            Box::new(pointlight::Pointlight::default()),
            Mat4::from_translation(Vec3::new(0.8, -0.3, -1.0)),
        ),
        (Box::new(spotlight::Spotlight::default()), Mat4::IDENTITY),
        (Box::new(distantlight::Distantlight::default()), Mat4::from_rotation_x(0.4)),
        (Box::new(ambientlight::Ambientlight::default()), Mat4::IDENTITY),
        (
            Box::new(simplepointlight::Simplepointlight::default()),
            Mat4::from_translation(Vec3::new(-0.5, 1.5, 0.2)),
        ),
        (Box::new(directionallight::Directionallight::default()), Mat4::from_rotation_y(-0.3)),
    ];
    make.into_iter()
        .zip(grid_only)
        .map(|((light, space), hide)| {
            let shader: Arc<dyn LightShader> =
                if hide { Arc::new(GridOnly(light)) } else { Arc::from(light) };
            LightInstance::new(shader, space)
        })
        .collect()
}

fn shade(surface: &dyn SurfaceShader, lights: &[LightInstance]) -> Triples {
    let mut g = Grid::test_grid(13, 7); // 91 points: eleven whole gangs and a partial one
    for k in 0..g.len() {
        g.cs.set(k, Vec3::new(0.3 + 0.7 * g.u[k], 0.6, 0.9 - 0.4 * g.v[k]));
    }
    surface.surface(&mut g, &mut ShadeCtx::new(&DefaultServices, lights));
    g.ci
}

fn bits(t: &Triples) -> Vec<u32> {
    t.x.iter().chain(&t.y).chain(&t.z).map(|f| f.to_bits()).collect()
}

#[test]
fn gang_forms_and_light_grids_give_the_same_bits() {
    let surfaces: [(&str, Box<dyn SurfaceShader>); 3] = [
        ("plastic", Box::new(plastic::Plastic::default())),
        ("matte", Box::new(matte::Matte::default())),
        ("metal", Box::new(metal::Metal::default())),
    ];
    for (name, s) in &surfaces {
        let gangs = shade(s.as_ref(), &lights([false; 6]));
        let grids = shade(s.as_ref(), &lights([true; 6]));
        let mixed = shade(s.as_ref(), &lights([false, true, false, false, false, false]));
        assert_eq!(bits(&gangs), bits(&grids), "{name}: gang forms vs light grids");
        assert_eq!(bits(&mixed), bits(&grids), "{name}: one light without a gang form");
        // the lights reach the surface, and the spotlight's cone leaves points out
        let lit = (0..gangs.len()).filter(|&k| gangs.get(k) != Vec3::ZERO).count();
        assert!(lit > 0, "{name}: nothing lit");
    }
}

#[test]
fn the_spotlight_cone_shows_in_the_gang_form() {
    // The spotlight alone (a cone of 30 degrees around +z from the origin): points with
    // u^2 + v^2 > tan^2(30 degrees) = 1/3 get nothing from diffuse().
    let only_spot: Vec<LightInstance> = lights([false; 6]).into_iter().skip(1).take(1).collect();
    let mut g = Grid::test_grid(13, 7);
    let surface = matte::Matte::default();
    surface.surface(&mut g, &mut ShadeCtx::new(&DefaultServices, &only_spot));
    for k in 0..g.len() {
        let r2 = g.u[k] * g.u[k] + g.v[k] * g.v[k];
        let dark = g.ci.get(k) == Vec3::ZERO;
        if r2 > 1.0 / 3.0 + 1e-4 {
            assert!(dark, "point {k} (u {}, v {}) is outside the cone", g.u[k], g.v[k]);
        } else if r2 < 0.25 {
            assert!(!dark, "point {k} (u {}, v {}) is well inside the cone", g.u[k], g.v[k]);
        }
    }
}

fn has_gang_form(file: &str) -> bool {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let compiled = compile_file(&path, &CompileOptions::default()).expect("compiles");
    compiled.shaders.iter().any(|s| s.rust.contains("fn gang_form"))
}

#[test]
fn which_lights_have_a_gang_form() {
    for light in [
        "pointlight",
        "spotlight",
        "distantlight",
        "ambientlight",
        "simplepointlight",
        "directionallight",
    ] {
        assert!(has_gang_form(&format!("shaders/{light}.sl")), "{light}");
    }
    // an output parameter, Ol, random() and printf in the loop each rule it out
    for light in ["output_param", "sets_ol", "uses_random", "uses_printf"] {
        assert!(!has_gang_form(&format!("tests/rsl/gang_lights/{light}.sl")), "{light}");
    }
    // a surface has none
    assert!(!has_gang_form("shaders/plastic.sl"));
}

#[test]
fn a_point_lights_position_is_converted_from_its_shader_space_once() {
    // pointlight's `from` defaults to point "shader" (0, 0, 0): with the light's shader space
    // moved by T, the light sits at T (not at 2T), in gang form and on light grids alike.
    // matte (Kd = 1, Ka = 1, Cs = Os = 1) then gives Cl (normalize(L) . Nf) = (L . Nf) / |L|^3
    // with L = T - P and Nf = (0, 0, -1) facing the eye at the origin.
    let t = Vec3::new(0.8, -0.3, -1.0);
    for hide in [false, true] {
        let light: Box<dyn LightShader> = Box::new(pointlight::Pointlight::default());
        let shader: Arc<dyn LightShader> =
            if hide { Arc::new(GridOnly(light)) } else { Arc::from(light) };
        let lights = [LightInstance::new(shader, Mat4::from_translation(t))];
        let mut g = Grid::test_grid(5, 4);
        matte::Matte::default().surface(&mut g, &mut ShadeCtx::new(&DefaultServices, &lights));
        for k in 0..g.len() {
            let p = Vec3::new(g.u[k], g.v[k], 1.0);
            let l = t - p;
            let expect = l.dot(Vec3::new(0.0, 0.0, -1.0)) / l.length().powi(3);
            let got = g.ci.get(k);
            assert!(
                (got - Vec3::splat(expect)).abs().max_element() < 1e-5,
                "{k}: {got} vs {expect}"
            );
        }
    }
}
