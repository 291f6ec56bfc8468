//! The LSTM cell's element-wise arithmetic on plain row-major `f32` slices.
//!
//! Per row, with gates `[i, f, g, o]` (each `H` wide, PyTorch's order) and the cell state
//! `c`:
//!
//! ```text
//! c' = sigmoid(f) c + sigmoid(i) tanh(g)
//! h' = sigmoid(o) tanh(c')
//! ```
//!
//! `tanh` is [`tanh`] (the formula of the composed path's `fast_tanh`), `exp` is [`exp`]:
//! both without library calls, so that the loops vectorise; they run with AVX2 and FMA
//! enabled where the CPU has them ([`simd`]).

use pulp::{Simd, WithSimd};
use xlvin_kernels::simd;

/// `e^x` (Cephes' `expf`): `x` clamped to `[-87, 88]`, `x = n ln 2 + r` with `|r| <= ln 2
/// / 2`, `e^r` by a degree-7 polynomial, `2^n` through the exponent bits. Relative error
/// below `3e-7` against `f32::exp` (test below). No branch and no library call.
#[inline(always)]
pub(crate) fn exp(x: f32) -> f32 {
    const LOG2E: f32 = std::f32::consts::LOG2_E;
    // ln 2 split in two so that `n * LN2_HI` is exact.
    const LN2_HI: f32 = 0.693_359_4;
    const LN2_LO: f32 = -2.121_944_4e-4;
    // Adding and subtracting 1.5 * 2^23 rounds to the nearest integer (no `floor` call).
    const ROUND: f32 = 12_582_912.0;
    let x = x.clamp(-87.0, 88.0);
    let n = (x * LOG2E + ROUND) - ROUND;
    let r = x - n * LN2_HI - n * LN2_LO;
    let mut p = 1.987_569_1e-4;
    p = p * r + 1.398_199_9e-3;
    p = p * r + 8.333_452e-3;
    p = p * r + 4.166_579_6e-2;
    p = p * r + 1.666_666_5e-1;
    p = p * r + 0.5; // Cephes: 5.0000001201e-1, which is 0.5 in f32
    let er = p * r * r + r + 1.0;
    // `n` is in -126..=127 after the clamp; wrapping arithmetic keeps overflow checks (on in
    // the dev profile) out of the loop, which would stop it vectorising.
    f32::from_bits(((n as i32).wrapping_add(127) as u32).wrapping_shl(23)) * er
}

/// `sigmoid(x)`, evaluated as `1 / (1 + e^-x)` for `x >= 0` and `e^x / (1 + e^x)` below
/// (as Flex does), with one [`exp`] of `-|x|`.
#[inline(always)]
pub(crate) fn sigmoid(x: f32) -> f32 {
    let e = exp(-x.abs());
    let s = 1.0 / (1.0 + e);
    if x >= 0.0 { s } else { e * s }
}

/// `tanh(x) = 1 - 2 / (e^(2x) + 1)` on `x` clamped to `[-15, 15]`, the formula of the
/// composed path (`fast_tanh` in gppn.rs).
#[inline(always)]
pub(crate) fn tanh(x: f32) -> f32 {
    1.0 - 2.0 / (exp(2.0 * x.clamp(-15.0, 15.0)) + 1.0)
}

/// The cell for `m` rows: `gates` `[m, 4H]`, `c` `[m, H]` -> `[m, 2H]`, each row `h'` then
/// `c'`.
pub(crate) fn forward(gates: &[f32], c: &[f32], hidden: usize) -> Vec<f32> {
    simd(Forward { gates, c, hidden })
}

struct Forward<'a> {
    gates: &'a [f32],
    c: &'a [f32],
    hidden: usize,
}

impl WithSimd for Forward<'_> {
    type Output = Vec<f32>;

    #[inline(always)]
    fn with_simd<S: Simd>(self, _: S) -> Vec<f32> {
        forward_impl(self.gates, self.c, self.hidden)
    }
}

#[inline(always)]
fn forward_impl(gates: &[f32], c: &[f32], hd: usize) -> Vec<f32> {
    let mut out = vec![0.0; c.len() * 2];
    for ((g, c), out) in gates
        .chunks_exact(4 * hd)
        .zip(c.chunks_exact(hd))
        .zip(out.chunks_exact_mut(2 * hd))
    {
        let (i, rest) = g.split_at(hd);
        let (f, rest) = rest.split_at(hd);
        let (gg, o) = rest.split_at(hd);
        let (h_out, c_out) = out.split_at_mut(hd);
        // Zipped, not indexed: no bounds checks, so the loop vectorises.
        let inputs = i.iter().zip(f).zip(gg).zip(o).zip(c);
        for ((((((&i, &f), &g), &o), &c), h), c_out) in inputs.zip(h_out).zip(c_out) {
            let c_next = sigmoid(f) * c + sigmoid(i) * tanh(g);
            *c_out = c_next;
            *h = sigmoid(o) * tanh(c_next);
        }
    }
    out
}

/// Gradients of `gates` (`[m, 4H]`) and `c` (`[m, H]`) given the output's gradient `dout`
/// (`[m, 2H]`, `h'` then `c'` per row), recomputing the gates' activations.
pub(crate) fn backward(
    gates: &[f32],
    c: &[f32],
    dout: &[f32],
    hidden: usize,
) -> (Vec<f32>, Vec<f32>) {
    simd(Backward {
        gates,
        c,
        dout,
        hidden,
    })
}

struct Backward<'a> {
    gates: &'a [f32],
    c: &'a [f32],
    dout: &'a [f32],
    hidden: usize,
}

impl WithSimd for Backward<'_> {
    type Output = (Vec<f32>, Vec<f32>);

    #[inline(always)]
    fn with_simd<S: Simd>(self, _: S) -> Self::Output {
        backward_impl(self.gates, self.c, self.dout, self.hidden)
    }
}

#[inline(always)]
fn backward_impl(gates: &[f32], c: &[f32], dout: &[f32], hd: usize) -> (Vec<f32>, Vec<f32>) {
    let mut dgates = vec![0.0; gates.len()];
    let mut dc = vec![0.0; c.len()];
    for ((((g, c), d), dg), dc) in gates
        .chunks_exact(4 * hd)
        .zip(c.chunks_exact(hd))
        .zip(dout.chunks_exact(2 * hd))
        .zip(dgates.chunks_exact_mut(4 * hd))
        .zip(dc.chunks_exact_mut(hd))
    {
        let (i, rest) = g.split_at(hd);
        let (f, rest) = rest.split_at(hd);
        let (gg, o) = rest.split_at(hd);
        let (dh, dcn) = d.split_at(hd);
        let (di, rest) = dg.split_at_mut(hd);
        let (df, rest) = rest.split_at_mut(hd);
        let (dgg, d_o) = rest.split_at_mut(hd);
        // Every slice cut to exactly `hd` so that the indexing needs no bounds checks and
        // the loop vectorises (a zip of twelve iterators did not).
        let (i, f, gg, o, c, dh, dcn) = (
            &i[..hd],
            &f[..hd],
            &gg[..hd],
            &o[..hd],
            &c[..hd],
            &dh[..hd],
            &dcn[..hd],
        );
        let (di, df, dgg, d_o, dc) = (
            &mut di[..hd],
            &mut df[..hd],
            &mut dgg[..hd],
            &mut d_o[..hd],
            &mut dc[..hd],
        );
        for j in 0..hd {
            let (si, sf, so) = (sigmoid(i[j]), sigmoid(f[j]), sigmoid(o[j]));
            let tg = tanh(gg[j]);
            let tc = tanh(sf * c[j] + si * tg);
            // d c' in total: its own gradient and the one through h' = so tanh(c').
            let dct = dcn[j] + dh[j] * so * (1.0 - tc * tc);
            d_o[j] = dh[j] * tc * so * (1.0 - so);
            di[j] = dct * tg * si * (1.0 - si);
            df[j] = dct * c[j] * sf * (1.0 - sf);
            dgg[j] = dct * si * (1.0 - tg * tg);
            dc[j] = dct * sf;
        }
    }
    (dgates, dc)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_is_within_3e_7_of_the_library_exp() {
        let mut worst = 0.0f32;
        for k in -87_000..=88_000 {
            let x = k as f32 / 1000.0;
            let (got, want) = (exp(x), x.exp());
            worst = worst.max(((got - want) / want).abs());
        }
        assert!(worst < 3e-7, "worst relative error {worst}");
    }

    #[test]
    fn sigmoid_and_tanh_match_the_library_functions() {
        for k in -4000..=4000 {
            let x = k as f32 / 100.0;
            let s = 1.0 / (1.0 + (-x as f64).exp());
            assert!((sigmoid(x) as f64 - s).abs() < 1e-6, "sigmoid({x})");
            assert!(
                (tanh(x) as f64 - (x as f64).tanh()).abs() < 1e-6,
                "tanh({x})"
            );
        }
    }
}
