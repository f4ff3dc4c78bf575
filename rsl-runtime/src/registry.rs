//! A table of compiled shaders by name, for hosts that pick shaders at run time (a scene file
//! names "plastic" and binds parameters by name). Generated crates and `include_shaders!`
//! build one; `rslc shade` uses the one compiled into it.

use std::sync::Arc;

use crate::info::{ShaderInfo, ShaderType};
use crate::light::LightShader;
use crate::shader::{DisplacementShader, ImagerShader, Shader, SurfaceShader, VolumeShader};
use crate::value::{ParamError, Value};

/// A shader instance of any type.
pub enum AnyShader {
    Surface(Box<dyn SurfaceShader>),
    Displacement(Box<dyn DisplacementShader>),
    Light(Box<dyn LightShader>),
    Volume(Box<dyn VolumeShader>),
    Imager(Box<dyn ImagerShader>),
}

impl AnyShader {
    pub fn shader(&self) -> &dyn Shader {
        match self {
            AnyShader::Surface(s) => s.as_ref(),
            AnyShader::Displacement(s) => s.as_ref(),
            AnyShader::Light(s) => s.as_ref(),
            AnyShader::Volume(s) => s.as_ref(),
            AnyShader::Imager(s) => s.as_ref(),
        }
    }

    pub fn shader_mut(&mut self) -> &mut dyn Shader {
        match self {
            AnyShader::Surface(s) => s.as_mut(),
            AnyShader::Displacement(s) => s.as_mut(),
            AnyShader::Light(s) => s.as_mut(),
            AnyShader::Volume(s) => s.as_mut(),
            AnyShader::Imager(s) => s.as_mut(),
        }
    }

    pub fn info(&self) -> &'static ShaderInfo {
        self.shader().info()
    }

    /// Turns a light instance into the shared form lights are bound with.
    pub fn into_light(self) -> Option<Arc<dyn LightShader>> {
        match self {
            AnyShader::Light(l) => Some(Arc::from(l)),
            _ => None,
        }
    }
}

/// One compiled shader.
#[derive(Clone, Copy)]
pub struct RegistryEntry {
    pub info: &'static ShaderInfo,
    /// A new instance with the RSL defaults.
    pub new: fn() -> AnyShader,
    /// The RSL source the shader was compiled from (lets tools check they run what they read).
    pub source: &'static str,
}

impl RegistryEntry {
    /// A new instance with some parameters set by name.
    pub fn instantiate(&self, params: &[(&str, Value)]) -> Result<AnyShader, ParamError> {
        let mut s = (self.new)();
        for (name, value) in params {
            s.shader_mut().set_param(name, value)?;
        }
        Ok(s)
    }

    pub fn shader_type(&self) -> ShaderType {
        self.info.ty
    }
}

/// Shaders by name.
#[derive(Clone, Copy)]
pub struct Registry {
    pub entries: &'static [RegistryEntry],
}

impl Registry {
    pub fn get(&self, name: &str) -> Option<&'static RegistryEntry> {
        self.entries.iter().find(|e| e.info.name == name)
    }

    pub fn names(&self) -> impl Iterator<Item = &'static str> {
        self.entries.iter().map(|e| e.info.name)
    }
}
