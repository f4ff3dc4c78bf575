//! The root build script. The code-generation issue makes it compile shaders/ into the `rslc`
//! binary with rsl-codegen; for now it only tells cargo that nothing else affects the build.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
}
