//! Derivatives over the grid, as REYES renderers compute them: finite differences between
//! neighbouring points in u and in v, central inside the grid and one-sided at its edges,
//! divided by du (or dv). A grid of one column has no u neighbours and gives 0 in u (likewise
//! for one row and v). These are the grid barriers of the execution model: a derivative needs
//! the value at the neighbours, so the whole grid must be computed first.

/// `Du(f)` for every point of an `nu x nv` grid, into `out`.
pub fn du_into(f: &[f32], du: &[f32], nu: usize, nv: usize, out: &mut [f32]) {
    diff_into(f, du, nu, nv, 1, nu, out);
}

/// `Dv(f)` for every point of an `nu x nv` grid, into `out`.
pub fn dv_into(f: &[f32], dv: &[f32], nu: usize, nv: usize, out: &mut [f32]) {
    diff_into(f, dv, nv, nu, nu, 1, out);
}

/// Differences along one axis: `len` points per line at distance `stride`, `lines` lines at
/// distance `line_stride`.
fn diff_into(
    f: &[f32],
    step: &[f32],
    len: usize,
    lines: usize,
    stride: usize,
    line_stride: usize,
    out: &mut [f32],
) {
    for line in 0..lines {
        let base = line * line_stride;
        if len < 2 {
            out[base] = 0.0;
            continue;
        }
        for i in 0..len {
            let k = base + i * stride;
            let (lo, hi, span) = if i == 0 {
                (k, k + stride, 1.0)
            } else if i == len - 1 {
                (k - stride, k, 1.0)
            } else {
                (k - stride, k + stride, 2.0)
            };
            let h = step[k] * span;
            out[k] = if h != 0.0 { (f[hi] - f[lo]) / h } else { 0.0 };
        }
    }
}

/// `Du(f)` as a new array.
pub fn du(f: &[f32], du: &[f32], nu: usize, nv: usize) -> Vec<f32> {
    let mut out = vec![0.0; f.len()];
    du_into(f, du, nu, nv, &mut out);
    out
}

/// `Dv(f)` as a new array.
pub fn dv(f: &[f32], dv: &[f32], nu: usize, nv: usize) -> Vec<f32> {
    let mut out = vec![0.0; f.len()];
    dv_into(f, dv, nu, nv, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;

    #[test]
    fn derivatives_of_u_and_v_are_one() {
        let g = Grid::test_grid(5, 4);
        let d = du(&g.u, &g.du, g.nu, g.nv);
        assert!(d.iter().all(|&x| (x - 1.0).abs() < 1e-6), "{d:?}");
        let d = dv(&g.v, &g.dv, g.nu, g.nv);
        assert!(d.iter().all(|&x| (x - 1.0).abs() < 1e-6), "{d:?}");
        // u does not change along v.
        assert!(dv(&g.u, &g.dv, g.nu, g.nv).iter().all(|&x| x == 0.0));
    }

    #[test]
    fn du_of_s_squared_is_central_inside_and_one_sided_at_the_edges() {
        let g = Grid::test_grid(5, 1);
        let f: Vec<f32> = g.s.iter().map(|s| s * s).collect();
        let d = du(&f, &g.du, g.nu, g.nv);
        let h = 0.25;
        // Interior: (s+h)^2 - (s-h)^2 over 2h is exactly 2s.
        for i in 1..4 {
            assert!((d[i] - 2.0 * g.s[i]).abs() < 1e-5, "{i}: {}", d[i]);
        }
        // Left edge, forward difference: ((h)^2 - 0) / h = h = 2*0 + du.
        assert!((d[0] - h).abs() < 1e-6);
        // Right edge, backward difference: (1 - (1-h)^2) / h = 2 - h = 2*s - du.
        assert!((d[4] - (2.0 - h)).abs() < 1e-5);
    }

    #[test]
    fn a_single_column_or_row_has_zero_derivative() {
        let g = Grid::test_grid(1, 3);
        assert_eq!(du(&g.v, &g.du, 1, 3), vec![0.0; 3]);
        let g = Grid::test_grid(3, 1);
        assert_eq!(dv(&g.u, &g.dv, 3, 1), vec![0.0; 3]);
    }
}
