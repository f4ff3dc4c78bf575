//! `rslc shade`: runs one shader on the canonical test grid of TESTGRID.md and prints its
//! outputs as JSON. Shaders compiled into rslc (shaders/) run from the compiled-in code.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use rsl::runtime::context::ShadeCtx;
use rsl::runtime::glam::Mat4;
use rsl::runtime::grid::{Grid, Triples};
use rsl::runtime::info::ShaderType;
use rsl::runtime::light::LightInstance;
use rsl::runtime::registry::{AnyShader, RegistryEntry};
use rsl::runtime::services::Services;
use rsl::runtime::value::Value;

use super::common::PreprocessorFlags;
use super::shade_output::{Column, json};
use super::shade_values::{parse_matrix, parse_param};
use super::{EXIT_ERRORS, EXIT_USAGE};

#[derive(clap::Args)]
pub(crate) struct Args {
    /// The shader to run.
    #[arg(value_name = "FILE")]
    file: PathBuf,
    /// Grid size WxH (default 4x4).
    #[arg(long, value_name = "WxH", default_value = "4x4")]
    grid: String,
    /// Set a shader parameter: floats `0.5`, triples `r,g,b`, matrices 16 numbers, strings.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
    /// Add a light source shader, with parameter overrides separated by `:`.
    #[arg(long = "light", value_name = "FILE.sl[:NAME=VALUE...]")]
    lights: Vec<String>,
    /// Declare a co-shader instance under HANDLE.
    #[arg(long = "coshader", value_name = "HANDLE=FILE.sl[:NAME=VALUE...]")]
    coshaders: Vec<String>,
    /// The matrix from coordinate system NAME to current space (16 numbers, row-major).
    #[arg(long = "space", value_name = "NAME=m00,...,m33")]
    spaces: Vec<String>,
    /// The variables to report (default: the outputs of the shader's type).
    #[arg(long, value_name = "VAR[,VAR...]", value_delimiter = ',')]
    print: Vec<String>,
    /// Output format: json (default) or exr.
    #[arg(long, default_value = "json")]
    format: String,
    /// Output file (required for exr).
    #[arg(long, value_name = "PATH")]
    out: Option<PathBuf>,
    #[command(flatten)]
    pp: PreprocessorFlags,
}

/// A usage problem (exit 2) or a shader problem (exit 1), with its message.
enum Failure {
    Usage(String),
    Shader(String),
}

pub(crate) fn run(args: Args) -> u8 {
    match shade(&args) {
        Ok(text) => {
            print!("{text}");
            0
        }
        Err(Failure::Usage(m)) => {
            eprintln!("error: {m}");
            EXIT_USAGE
        }
        Err(Failure::Shader(m)) => {
            eprintln!("error: {m}");
            EXIT_ERRORS
        }
    }
}

fn parse_grid(text: &str) -> Result<(usize, usize), Failure> {
    let bad = || Failure::Usage(format!("--grid takes WxH with W, H >= 1, not `{text}`"));
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (usize, usize) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if w == 0 || h == 0 {
        return Err(bad());
    }
    Ok((w, h))
}

/// Finds the compiled-in shader for `file`; it must be the same source that was compiled.
fn compiled(file: &Path) -> Result<&'static RegistryEntry, Failure> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| Failure::Usage(format!("cannot read `{}`: {e}", file.display())))?;
    let registry = rsl::shaders::registry();
    let found = registry.entries.iter().find(|e| normalize(e.source) == normalize(&text));
    found.ok_or_else(|| {
        Failure::Shader(format!(
            "`{}` is not one of the shaders compiled into rslc (shaders/); running other \
             files is not supported yet",
            file.display()
        ))
    })
}

fn normalize(s: &str) -> String {
    s.replace("\r\n", "\n")
}

/// Splits `FILE.sl:NAME=VALUE:NAME=VALUE`.
fn split_overrides(spec: &str) -> (&str, Vec<&str>) {
    let mut parts = spec.split(':');
    let file = parts.next().unwrap_or("");
    (file, parts.collect())
}

fn instantiate(entry: &RegistryEntry, assignments: &[&str]) -> Result<AnyShader, Failure> {
    let mut values = Vec::new();
    for a in assignments {
        let (name, text) = a
            .split_once('=')
            .ok_or_else(|| Failure::Usage(format!("expected NAME=VALUE, not `{a}`")))?;
        let info = entry.info.param(name).ok_or_else(|| {
            Failure::Usage(format!("shader `{}` has no parameter `{name}`", entry.info.name))
        })?;
        let value = parse_param(info, text).map_err(Failure::Usage)?;
        values.push((name, value));
    }
    entry.instantiate(&values).map_err(|e| Failure::Usage(e.to_string()))
}

/// The coordinate systems given with --space (all others are the identity).
struct TestServices {
    spaces: Vec<(String, Mat4)>,
}

impl Services for TestServices {
    fn space_to_current(&self, name: &str) -> Option<Mat4> {
        if let Some((_, m)) = self.spaces.iter().find(|(n, _)| n == name) {
            return Some(*m);
        }
        // Every space is the identity on the test grid unless given; an unknown user space is
        // a warning and the identity too (TESTGRID.md).
        match name {
            "current" | "camera" | "object" | "shader" | "world" => Some(Mat4::IDENTITY),
            _ => None,
        }
    }
}

fn shade(args: &Args) -> Result<String, Failure> {
    let (w, h) = parse_grid(&args.grid)?;
    if !args.coshaders.is_empty() {
        return Err(Failure::Shader("--coshader: co-shaders are not supported yet".into()));
    }
    if args.format != "json" {
        return Err(Failure::Usage(format!(
            "--format {}: only json is supported yet",
            args.format
        )));
    }
    let mut spaces = Vec::new();
    for s in &args.spaces {
        let (name, m) = s
            .split_once('=')
            .ok_or_else(|| Failure::Usage(format!("--space takes NAME=16 numbers, not `{s}`")))?;
        spaces.push((name.to_string(), parse_matrix(m).map_err(Failure::Usage)?));
    }
    let services = TestServices { spaces };

    let entry = compiled(&args.file)?;
    let params: Vec<&str> = args.params.iter().map(String::as_str).collect();
    let shader = instantiate(entry, &params)?;

    let mut lights = Vec::new();
    for spec in &args.lights {
        let (file, overrides) = split_overrides(spec);
        let light_entry = compiled(Path::new(file))?;
        let inst = instantiate(light_entry, &overrides)?;
        let light = inst.into_light().ok_or_else(|| {
            Failure::Usage(format!(
                "--light {file}: `{}` is not a light shader",
                light_entry.info.name
            ))
        })?;
        lights.push(LightInstance::new(Arc::clone(&light), Mat4::IDENTITY));
    }

    let mut g = Grid::test_grid(w, h);
    let mut ctx = ShadeCtx::new(&services, &lights);
    let default_print: &[&str] = match entry.info.ty {
        ShaderType::Surface | ShaderType::Volume | ShaderType::Class => &["Ci", "Oi"],
        ShaderType::Displacement => &["P", "N"],
        ShaderType::Light => &["Cl", "L"],
        ShaderType::Imager => &["Ci", "alpha"],
    };
    match &shader {
        AnyShader::Surface(s) => s.surface(&mut g, &mut ctx),
        AnyShader::Displacement(s) => s.displacement(&mut g, &mut ctx),
        AnyShader::Volume(s) => s.volume(&mut g, &mut ctx),
        AnyShader::Imager(s) => s.imager(&mut g, &mut ctx),
        AnyShader::Light(s) => {
            // A light runs over the grid with Ps = P (TESTGRID.md).
            g.ps = g.p.clone();
            s.light(&mut g, &mut ctx);
        }
    }

    let names: Vec<String> = if args.print.is_empty() {
        default_print.iter().map(|s| s.to_string()).collect()
    } else {
        args.print.clone()
    };
    let mut outputs = Vec::new();
    for name in names {
        let col = global_column(&g, &name)
            .or_else(|| param_column(&g, &shader, &name))
            .ok_or_else(|| {
                Failure::Usage(format!("--print {name}: no such variable of `{}`", entry.info.name))
            })?;
        outputs.push((name, col));
    }
    Ok(json(entry.info.name, entry.info.ty.name(), (w, h), &outputs))
}

fn triples(t: &Triples) -> Column {
    Column::Triples((0..t.len()).map(|k| t.get(k)).collect())
}

fn global_column(g: &Grid, name: &str) -> Option<Column> {
    let n = g.len();
    Some(match name {
        "Ci" => triples(&g.ci),
        "Oi" => triples(&g.oi),
        "Cs" => triples(&g.cs),
        "Os" => triples(&g.os),
        "P" => triples(&g.p),
        "N" => triples(&g.n),
        "Ng" => triples(&g.ng),
        "I" => triples(&g.i),
        "Ps" => triples(&g.ps),
        "L" => triples(&g.l),
        "Cl" => triples(&g.cl),
        "Ol" => triples(&g.ol),
        "s" => Column::Floats(g.s.clone()),
        "t" => Column::Floats(g.t.clone()),
        "u" => Column::Floats(g.u.clone()),
        "v" => Column::Floats(g.v.clone()),
        "alpha" => Column::Floats(vec![g.alpha; n]),
        _ => return None,
    })
}

/// An output parameter's value after the shader ran, spread over the grid when it is uniform.
fn param_column(g: &Grid, shader: &AnyShader, name: &str) -> Option<Column> {
    let info = shader.info().param(name)?;
    if !info.output {
        return None;
    }
    let n = g.len();
    let value = match g.outputs.iter().find(|(k, _)| k == name) {
        Some((_, v)) => v.clone(),
        None => shader.shader().get_param(name)?,
    };
    Some(match value {
        Value::Float(f) => Column::Floats(vec![f; n]),
        Value::Triple(t) => Column::Triples(vec![t; n]),
        Value::Matrix(m) => Column::Matrices(vec![m; n]),
        Value::String(s) => Column::Strings(vec![s; n]),
        Value::VaryingFloat(v) => Column::Floats(v),
        Value::VaryingTriple(t) => triples(&t),
        _ => return None,
    })
}
