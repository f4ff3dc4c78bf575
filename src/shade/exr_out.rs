//! `--format exr --out PATH`: every printed variable as channels of one W x H EXR layer, pixel
//! (i, j) holding grid point k = j * W + i. A float `x` is the channel `x`; a triple `Ci` is
//! `Ci.R`, `Ci.G`, `Ci.B` (whatever its type: the three components in order); a matrix `m` is
//! `m.m00` ... `m.m33` (row-major). Strings cannot be written to EXR.

use std::path::Path;

use exr::prelude::{AnyChannel, AnyChannels, FlatSamples, Image, SmallVec, WritableImage};

use super::output::Column;
use crate::runtime::ops::matrix;

pub(crate) fn write(
    path: &Path,
    size: (usize, usize),
    outputs: &[(String, Column)],
) -> Result<(), String> {
    let mut channels: SmallVec<[AnyChannel<FlatSamples>; 4]> = SmallVec::new();
    let mut add = |name: String, values: Vec<f32>| {
        channels.push(AnyChannel::new(name.as_str(), FlatSamples::F32(values)));
    };
    for (name, column) in outputs {
        match column {
            Column::Floats(v) => add(name.clone(), v.clone()),
            Column::Triples(v) => {
                for (i, suffix) in ["R", "G", "B"].iter().enumerate() {
                    add(format!("{name}.{suffix}"), v.iter().map(|t| t[i]).collect());
                }
            }
            Column::Matrices(v) => {
                for r in 0..4 {
                    for c in 0..4 {
                        let values = v.iter().map(|m| matrix::to_rsl(*m)[r * 4 + c]).collect();
                        add(format!("{name}.m{r}{c}"), values);
                    }
                }
            }
            Column::Strings(_) => {
                return Err(format!(
                    "--print {name}: a string cannot be written to EXR; use --format json"
                ));
            }
        }
    }
    let image = Image::from_channels(size, AnyChannels::sort(channels));
    image.write().to_file(path).map_err(|e| format!("cannot write `{}`: {e}", path.display()))
}
