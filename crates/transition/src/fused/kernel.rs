//! The fused expansion's arithmetic on plain row-major `f32` slices.
//!
//! Shapes: `h` `[n, k]`; `w1` `[k + A, H]` (rows `0..k` are `W_h`, rows `k..k + A` are
//! `W_a`), `b1` `[H]`; `w2` `[H, H]`, `b2` `[H]`; `gamma`, `beta` `[H]`; `w3` `[H, k]`, `b3`
//! `[k]`; output `[n, A, k]`, child `(i, a)` in row `i * A + a`. Per child:
//!
//! ```text
//! r1 = relu(h W_h + (W_a[a] + b1))          [H]
//! z  = r1 W2 + b2                            [H]
//! x  = (z - mean z) / sqrt(var z + eps)      [H]   (biased variance)
//! r2 = relu(x * gamma + beta)                [H]
//! out = (r2 W3 + b3) + h                     [k]
//! ```
//!
//! The parents are processed in chunks of [`CHUNK_ROWS`] children whose activations fit in
//! a core's L2 cache. Of the activations only `z` (`[children, H]`) is kept for the
//! backward pass, which recomputes the rest of a chunk from it and from the parents: the
//! first layer's state part is a `[parents, k] x [k, H]` product and everything else is
//! element-wise, while recomputing `z` would repeat the largest product (`H x H` per
//! child). The element-wise loops run with AVX2 and FMA enabled where the CPU has them
//! (pulp's runtime dispatch: [`simd`]).

use pulp::{Simd, WithSimd};

use xlvin_kernels::matmul::{matmul, rows, transposed};
use xlvin_kernels::simd;

/// Children per chunk: 512 rows of `H = 128` are 256 KiB per activation buffer. Chosen with
/// `cargo xtask bench-planner` on the 2-core machine (maze K = 4 forward + backward, best of
/// three runs: 256 rows 703 ms, 512 693 ms, 1024 674 ms, 2048 746 ms, 4096 825 ms; the
/// runs of one size varied by up to 40%, so 256-1024 are alike).
pub(crate) const CHUNK_ROWS: usize = 512;

/// `sum(f(x))` over `x` in eight independent lanes (a single sequential sum of floats does
/// not vectorise: its additions must stay in order).
#[inline(always)]
fn lane_sum(x: &[f32], f: impl Fn(f32) -> f32) -> f32 {
    let mut acc = [0.0f32; 8];
    let chunks = x.chunks_exact(8);
    let tail: f32 = chunks.remainder().iter().map(|&v| f(v)).sum();
    for c in chunks {
        for (a, &v) in acc.iter_mut().zip(c) {
            *a += f(v);
        }
    }
    acc.iter().sum::<f32>() + tail
}

/// `sum(a * b)` over two equally long slices, in eight lanes as [`lane_sum`].
#[inline(always)]
fn lane_dot(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0.0f32; 8];
    let (ac, bc) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f32 = ac
        .remainder()
        .iter()
        .zip(bc.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (ac, bc) in ac.zip(bc) {
        for ((s, &x), &y) in acc.iter_mut().zip(ac).zip(bc) {
            *s += x * y;
        }
    }
    acc.iter().sum::<f32>() + tail
}

/// Sizes of one expansion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Dims {
    /// Parents `n`.
    pub n: usize,
    /// Latent size `k`.
    pub k: usize,
    /// Actions `A` (children per parent).
    pub a: usize,
    /// Hidden width `H`.
    pub h: usize,
}

impl Dims {
    /// Parents per chunk.
    fn parents_per_chunk(&self) -> usize {
        (CHUNK_ROWS / self.a).max(1)
    }
}

/// The parameters, as slices (shapes in the module docs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Params<'a> {
    pub w1: &'a [f32],
    pub b1: &'a [f32],
    pub w2: &'a [f32],
    pub b2: &'a [f32],
    pub gamma: &'a [f32],
    pub beta: &'a [f32],
    pub w3: &'a [f32],
    pub b3: &'a [f32],
    /// LayerNorm's epsilon.
    pub eps: f32,
}

/// The gradient of every input, shaped as the input.
#[derive(Debug)]
pub(crate) struct Grads {
    pub h: Vec<f32>,
    pub w1: Vec<f32>,
    pub b1: Vec<f32>,
    pub w2: Vec<f32>,
    pub b2: Vec<f32>,
    pub gamma: Vec<f32>,
    pub beta: Vec<f32>,
    pub w3: Vec<f32>,
    pub b3: Vec<f32>,
}

/// One chunk's activations, allocated once per call and reused by every chunk.
struct Scratch {
    /// `h W_h` of the chunk's parents, then (backward) their gradient: `[P, H]`.
    s: Vec<f32>,
    /// `W_a[a] + b1`: `[A, H]`.
    ab: Vec<f32>,
    /// `r1`: `[R, H]`.
    r1: Vec<f32>,
    /// `x` (normalised `z`), then (backward) the gradient at the first layer's
    /// pre-activation: `[R, H]`.
    x: Vec<f32>,
    /// `1 / sqrt(var z + eps)`: `[R]`.
    rstd: Vec<f32>,
    /// `r2`: `[R, H]`.
    r2: Vec<f32>,
    /// Backward only: the gradient at the hidden layers, `[R, H]`.
    d: Vec<f32>,
}

impl Scratch {
    fn new(d: Dims, p: &Params, backward: bool) -> Self {
        let parents = d.parents_per_chunk().min(d.n);
        let rows = parents * d.a;
        let hd = d.h;
        let mut ab = vec![0.0; d.a * hd];
        let wa = &p.w1[d.k * hd..(d.k + d.a) * hd];
        for (row, w) in ab.chunks_exact_mut(hd).zip(wa.chunks_exact(hd)) {
            for ((o, &w), &b) in row.iter_mut().zip(w).zip(p.b1) {
                *o = w + b;
            }
        }
        Self {
            s: vec![0.0; parents * hd],
            ab,
            r1: vec![0.0; rows * hd],
            x: vec![0.0; rows * hd],
            rstd: vec![0.0; rows],
            r2: vec![0.0; rows * hd],
            d: vec![0.0; if backward { rows * hd } else { 0 }],
        }
    }
}

/// `r1` of the children of `np` parents `h_c` (`[np, k]`), into `sc.r1`.
#[inline(always)]
fn first_layer(d: Dims, p: &Params, h_c: &[f32], np: usize, sc: &mut Scratch) {
    let (k, a, hd) = (d.k, d.a, d.h);
    matmul(
        np,
        hd,
        k,
        &mut sc.s,
        false,
        rows(h_c, k),
        rows(&p.w1[..k * hd], hd),
    );
    for (s, children) in sc.s[..np * hd]
        .chunks_exact(hd)
        .zip(sc.r1.chunks_exact_mut(a * hd))
    {
        for (row, ab) in children.chunks_exact_mut(hd).zip(sc.ab.chunks_exact(hd)) {
            for ((o, &s), &ab) in row.iter_mut().zip(s).zip(ab) {
                *o = (s + ab).max(0.0);
            }
        }
    }
}

/// `z = r1 W2 + b2` of `r` children, into `z` (`[r, H]`).
fn second_layer(d: Dims, p: &Params, r: usize, r1: &[f32], z: &mut [f32]) {
    let hd = d.h;
    for row in z.chunks_exact_mut(hd) {
        row.copy_from_slice(p.b2);
    }
    matmul(r, hd, hd, z, true, rows(&r1[..r * hd], hd), rows(p.w2, hd));
}

/// LayerNorm and ReLU of `z` (`[r, H]`): `x`, `rstd` and `r2` into `sc`.
#[inline(always)]
fn norm(d: Dims, p: &Params, z: &[f32], sc: &mut Scratch) {
    let hd = d.h;
    let inv_h = 1.0 / hd as f32;
    for (((z, x), r2), rstd) in z
        .chunks_exact(hd)
        .zip(sc.x.chunks_exact_mut(hd))
        .zip(sc.r2.chunks_exact_mut(hd))
        .zip(&mut sc.rstd)
    {
        let mean = lane_sum(z, |v| v) * inv_h;
        let var = lane_sum(z, |v| (v - mean) * (v - mean)) * inv_h;
        let inv = 1.0 / (var + p.eps).sqrt();
        *rstd = inv;
        for ((((&z, x), o), &g), &b) in z.iter().zip(x).zip(r2).zip(p.gamma).zip(p.beta) {
            *x = (z - mean) * inv;
            *o = (*x * g + b).max(0.0);
        }
    }
}

/// The children of every parent, `h` `[n, k]` -> `[n, A, k]`, and, with `keep`, every
/// child's `z` (`[n * A, H]`) for [`backward`].
pub(crate) fn forward(d: Dims, p: &Params, h: &[f32], keep: bool) -> (Vec<f32>, Vec<f32>) {
    simd(Forward { d, p, h, keep })
}

struct Forward<'a> {
    d: Dims,
    p: &'a Params<'a>,
    h: &'a [f32],
    keep: bool,
}

impl WithSimd for Forward<'_> {
    type Output = (Vec<f32>, Vec<f32>);

    #[inline(always)]
    fn with_simd<S: Simd>(self, _: S) -> Self::Output {
        forward_impl(self.d, self.p, self.h, self.keep)
    }
}

#[inline(always)]
fn forward_impl(d: Dims, p: &Params, h: &[f32], keep: bool) -> (Vec<f32>, Vec<f32>) {
    let (k, a, hd) = (d.k, d.a, d.h);
    let mut out = vec![0.0; d.n * a * k];
    let mut kept = vec![0.0; if keep { d.n * a * hd } else { 0 }];
    let mut sc = Scratch::new(d, p, false);
    let mut z_chunk = vec![0.0; if keep { 0 } else { sc.x.len() }];
    let per = d.parents_per_chunk();
    for start in (0..d.n).step_by(per) {
        let np = per.min(d.n - start);
        let r = np * a;
        let h_c = &h[start * k..(start + np) * k];
        first_layer(d, p, h_c, np, &mut sc);
        let z = if keep {
            &mut kept[start * a * hd..(start + np) * a * hd]
        } else {
            &mut z_chunk[..r * hd]
        };
        second_layer(d, p, r, &sc.r1, z);
        norm(d, p, z, &mut sc);
        let out_c = &mut out[start * a * k..(start + np) * a * k];
        for row in out_c.chunks_exact_mut(k) {
            row.copy_from_slice(p.b3);
        }
        matmul(
            r,
            k,
            hd,
            out_c,
            true,
            rows(&sc.r2[..r * hd], hd),
            rows(p.w3, k),
        );
        for (parent, children) in h_c.chunks_exact(k).zip(out_c.chunks_exact_mut(a * k)) {
            for row in children.chunks_exact_mut(k) {
                for (o, &v) in row.iter_mut().zip(parent) {
                    *o += v;
                }
            }
        }
    }
    (out, kept)
}

/// Adds the column sums of the row-major `m` (`cols` columns) to `acc`.
#[inline(always)]
fn add_column_sums(acc: &mut [f32], m: &[f32], cols: usize) {
    for row in m.chunks_exact(cols) {
        for (a, &v) in acc.iter_mut().zip(row) {
            *a += v;
        }
    }
}

/// Gradients of every input given the output's gradient `dout` (`[n, A, k]`) and the `z`
/// that [`forward`] kept.
pub(crate) fn backward(d: Dims, p: &Params, h: &[f32], z: &[f32], dout: &[f32]) -> Grads {
    simd(Backward { d, p, h, z, dout })
}

struct Backward<'a> {
    d: Dims,
    p: &'a Params<'a>,
    h: &'a [f32],
    z: &'a [f32],
    dout: &'a [f32],
}

impl WithSimd for Backward<'_> {
    type Output = Grads;

    #[inline(always)]
    fn with_simd<S: Simd>(self, _: S) -> Grads {
        backward_impl(self.d, self.p, self.h, self.z, self.dout)
    }
}

#[inline(always)]
fn backward_impl(d: Dims, p: &Params, h: &[f32], z: &[f32], dout: &[f32]) -> Grads {
    let (k, a, hd) = (d.k, d.a, d.h);
    assert_eq!(
        z.len(),
        d.n * a * hd,
        "fused_expand: z kept for every child"
    );
    let mut g = Grads {
        h: vec![0.0; d.n * k],
        w1: vec![0.0; (k + a) * hd],
        b1: vec![0.0; hd],
        w2: vec![0.0; hd * hd],
        b2: vec![0.0; hd],
        gamma: vec![0.0; hd],
        beta: vec![0.0; hd],
        w3: vec![0.0; hd * k],
        b3: vec![0.0; k],
    };
    let mut sc = Scratch::new(d, p, true);
    let per = d.parents_per_chunk();
    let inv_h = 1.0 / hd as f32;
    for start in (0..d.n).step_by(per) {
        let np = per.min(d.n - start);
        let r = np * a;
        let h_c = &h[start * k..(start + np) * k];
        let dout_c = &dout[start * a * k..(start + np) * a * k];
        first_layer(d, p, h_c, np, &mut sc);
        norm(d, p, &z[start * a * hd..(start + np) * a * hd], &mut sc);
        // The residual: every child's gradient reaches its parent.
        let dh_c = &mut g.h[start * k..(start + np) * k];
        for (parent, children) in dh_c.chunks_exact_mut(k).zip(dout_c.chunks_exact(a * k)) {
            add_column_sums(parent, children, k);
        }
        // Third layer.
        add_column_sums(&mut g.b3, dout_c, k);
        let r2 = &sc.r2[..r * hd];
        matmul(
            hd,
            k,
            r,
            &mut g.w3,
            true,
            transposed(r2, hd),
            rows(dout_c, k),
        );
        matmul(
            r,
            hd,
            k,
            &mut sc.d,
            false,
            rows(dout_c, k),
            transposed(p.w3, k),
        );
        // ReLU and LayerNorm: `d` becomes dz.
        for (((dz, r2), x), &rstd) in sc.d[..r * hd]
            .chunks_exact_mut(hd)
            .zip(r2.chunks_exact(hd))
            .zip(sc.x.chunks_exact(hd))
            .zip(&sc.rstd)
        {
            for ((((v, &r2), &x), gg), gb) in dz
                .iter_mut()
                .zip(r2)
                .zip(x)
                .zip(&mut g.gamma)
                .zip(&mut g.beta)
            {
                let dy = if r2 > 0.0 { *v } else { 0.0 };
                *gg += dy * x;
                *gb += dy;
                *v = dy;
            }
            for (v, &gamma) in dz.iter_mut().zip(p.gamma) {
                *v *= gamma;
            }
            let m1 = lane_sum(dz, |v| v) * inv_h;
            let m2 = lane_dot(dz, x) * inv_h;
            for (v, &x) in dz.iter_mut().zip(x) {
                *v = rstd * (*v - m1 - x * m2);
            }
        }
        // Second layer; the gradient at the first layer's pre-activation goes into `x`,
        // which this chunk no longer needs.
        let r1 = &sc.r1[..r * hd];
        add_column_sums(&mut g.b2, &sc.d[..r * hd], hd);
        matmul(
            hd,
            hd,
            r,
            &mut g.w2,
            true,
            transposed(r1, hd),
            rows(&sc.d, hd),
        );
        matmul(
            r,
            hd,
            hd,
            &mut sc.x,
            false,
            rows(&sc.d, hd),
            transposed(p.w2, hd),
        );
        for (v, &r1) in sc.x[..r * hd].iter_mut().zip(r1) {
            if r1 <= 0.0 {
                *v = 0.0;
            }
        }
        // First layer: W_a and b1 per action, W_h and the parents through the sum over
        // each parent's children.
        let (dwh, dwa) = g.w1.split_at_mut(k * hd);
        for (ds, children) in sc.s[..np * hd]
            .chunks_exact_mut(hd)
            .zip(sc.x.chunks_exact(a * hd))
        {
            ds.fill(0.0);
            for (row, dw) in children.chunks_exact(hd).zip(dwa.chunks_exact_mut(hd)) {
                for ((s, w), &v) in ds.iter_mut().zip(dw).zip(row) {
                    *s += v;
                    *w += v;
                }
            }
        }
        let ds = &sc.s[..np * hd];
        matmul(k, hd, np, dwh, true, transposed(h_c, k), rows(ds, hd));
        matmul(
            np,
            k,
            hd,
            dh_c,
            true,
            rows(ds, hd),
            transposed(&p.w1[..k * hd], hd),
        );
    }
    // b1 is shared by every action's row of W_a.
    let dwa = &g.w1[k * hd..];
    add_column_sums(&mut g.b1, dwa, hd);
    g
}
