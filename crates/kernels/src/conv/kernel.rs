//! The fused layers' arithmetic on plain row-major `f32` slices.
//!
//! A convolution layer (`x` `[B, C, H, W]`, weight `[O, C, k, k]`, bias `[O]`, stride `s`,
//! zero padding `p`, input scale `a`) computes, per sample,
//!
//! ```text
//! cols = im2col(a x)              [C k k, P]       P = Ho Wo output positions
//! y    = relu(W cols + b)         [O, P]           W as [O, C k k]
//! ```
//!
//! and its backward pass, from the gradient `dy` of `y`:
//!
//! ```text
//! dz   = dy * (y > 0)             [O, P]
//! db   = sum_positions dz         [O]
//! dW   = dz cols^T                [O, C k k]
//! dx   = a col2im(W^T dz)         [C, H, W]        (only when x needs a gradient)
//! ```
//!
//! A dense layer (`x` `[B, K]`, weight `[K, O]` as burn's `Linear` stores it) is the same
//! with one position and no im2col: `y = relu(a x W + b)`.
//!
//! Samples go in chunks ([`Geometry::chunk`]) of a size fixed by the batch and the layer:
//! a chunk's columns sit side by side (`[C k k, chunk P]`) so that each chunk is one
//! matrix product of a shape gemm runs near its peak. The weight and bias gradients of a
//! convolution are summed per chunk and then over the chunks in chunk order; a dense
//! layer's weight gradient is split by rows of `W` instead (its chunk partials would be
//! `K x O` each). Nothing depends on which thread runs a chunk ([`crate::threads`]).
//! The activations kept for the backward pass are the layer's input and output; `cols` is
//! recomputed there (a copy, against a product `O` times its size).

use crate::matmul::{View, matmul_scaled, rows, transposed};
use crate::threads::for_each;

/// Multiply-adds a chunk aims at: large enough for gemm to run near its peak, small enough
/// that a chunk's columns stay in the last-level cache (conv 32@8x8/4 on 84x84 frames:
/// 9 samples, 3.6 MiB of columns).
const TARGET_MACS: usize = 1 << 25;

/// A batch is split into at least this many chunks when it has that many samples, so that
/// the small batches of acting (8 observations) still spread over the threads.
const MIN_CHUNKS: usize = 4;

/// Rows of a dense layer's weight gradient computed as one block.
const DENSE_GRAD_ROWS: usize = 256;

/// Sizes of one layer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Geometry {
    /// Samples `B`.
    pub batch: usize,
    /// Input channels `C` (a dense layer's input width `K`).
    pub c: usize,
    /// Input height (1 for a dense layer).
    pub h: usize,
    /// Input width (1 for a dense layer).
    pub w: usize,
    /// Output channels `O`.
    pub o: usize,
    /// Kernel side `k` (1 for a dense layer).
    pub k: usize,
    /// Stride `s`.
    pub stride: usize,
    /// Zero padding `p` on every side.
    pub pad: usize,
    /// Input scale `a`.
    pub scale: f32,
    /// A dense layer: weight `[K, O]`, no im2col.
    pub dense: bool,
}

impl Geometry {
    /// Output height.
    pub fn ho(&self) -> usize {
        (self.h + 2 * self.pad - self.k) / self.stride + 1
    }

    /// Output width.
    pub fn wo(&self) -> usize {
        (self.w + 2 * self.pad - self.k) / self.stride + 1
    }

    /// Output positions `P` per channel.
    pub fn positions(&self) -> usize {
        self.ho() * self.wo()
    }

    /// Rows of `cols`, `C k k`.
    pub fn fan_in(&self) -> usize {
        self.c * self.k * self.k
    }

    /// Input elements per sample.
    pub fn in_len(&self) -> usize {
        self.c * self.h * self.w
    }

    /// Output elements per sample.
    pub fn out_len(&self) -> usize {
        self.o * self.positions()
    }

    /// Weight elements.
    pub fn weight_len(&self) -> usize {
        self.o * self.fan_in()
    }

    /// Samples per chunk: about [`TARGET_MACS`] multiply-adds, and at least
    /// [`MIN_CHUNKS`] chunks where the batch allows.
    pub fn chunk(&self) -> usize {
        let per_sample = (self.weight_len() * self.positions()).max(1);
        let by_work = (TARGET_MACS / per_sample).max(1);
        let spread = self.batch.div_ceil(MIN_CHUNKS).max(1);
        by_work.min(spread)
    }

    /// The weight as `[O, C k k]`.
    fn w_ok<'a>(&self, w: &'a [f32]) -> View<'a> {
        if self.dense {
            transposed(w, self.o)
        } else {
            rows(w, self.fan_in())
        }
    }

    /// The weight as `[C k k, O]`.
    fn w_ko<'a>(&self, w: &'a [f32]) -> View<'a> {
        if self.dense {
            rows(w, self.o)
        } else {
            transposed(w, self.fan_in())
        }
    }
}

/// `cols` (`[C k k, nb P]`, sample `b`'s positions in columns `b P..(b + 1) P`) of the `nb`
/// samples in `x`, scaled by `g.scale`.
fn im2col(g: &Geometry, x: &[f32], nb: usize, cols: &mut [f32]) {
    let (ho, wo, p) = (g.ho(), g.wo(), g.positions());
    let ncols = nb * p;
    let (k, s, pad) = (g.k, g.stride, g.pad);
    let in_len = g.in_len();
    let plane = g.h * g.w;
    for c in 0..g.c {
        for ki in 0..k {
            for kj in 0..k {
                let r = (c * k + ki) * k + kj;
                let row = &mut cols[r * ncols..(r + 1) * ncols];
                for b in 0..nb {
                    let img = &x[b * in_len + c * plane..b * in_len + (c + 1) * plane];
                    let out = &mut row[b * p..(b + 1) * p];
                    for oy in 0..ho {
                        let dst = &mut out[oy * wo..(oy + 1) * wo];
                        let iy = (oy * s + ki).wrapping_sub(pad);
                        if iy >= g.h {
                            dst.fill(0.0);
                            continue;
                        }
                        let line = &img[iy * g.w..(iy + 1) * g.w];
                        for (ox, d) in dst.iter_mut().enumerate() {
                            let ix = (ox * s + kj).wrapping_sub(pad);
                            *d = if ix < g.w { g.scale * line[ix] } else { 0.0 };
                        }
                    }
                }
            }
        }
    }
}

/// Adds `g.scale` times the columns `dcols` (laid out as [`im2col`]'s) back onto the input
/// gradient `dx` of the `nb` samples (which must be zeroed first).
fn col2im(g: &Geometry, dcols: &[f32], nb: usize, dx: &mut [f32]) {
    let (ho, wo, p) = (g.ho(), g.wo(), g.positions());
    let ncols = nb * p;
    let (k, s, pad) = (g.k, g.stride, g.pad);
    let in_len = g.in_len();
    let plane = g.h * g.w;
    for c in 0..g.c {
        for ki in 0..k {
            for kj in 0..k {
                let r = (c * k + ki) * k + kj;
                let row = &dcols[r * ncols..(r + 1) * ncols];
                for b in 0..nb {
                    let img = &mut dx[b * in_len + c * plane..b * in_len + (c + 1) * plane];
                    let src = &row[b * p..(b + 1) * p];
                    for oy in 0..ho {
                        let iy = (oy * s + ki).wrapping_sub(pad);
                        if iy >= g.h {
                            continue;
                        }
                        let line = &mut img[iy * g.w..(iy + 1) * g.w];
                        for (ox, &d) in src[oy * wo..(oy + 1) * wo].iter().enumerate() {
                            let ix = (ox * s + kj).wrapping_sub(pad);
                            if ix < g.w {
                                line[ix] += g.scale * d;
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The parameters of one layer.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Params<'a> {
    /// `[O, C, k, k]`, or `[K, O]` for a dense layer.
    pub w: &'a [f32],
    /// `[O]`.
    pub b: &'a [f32],
}

/// The layer's output `y` (`[B, O, Ho, Wo]`, or `[B, O]` dense) for the input `x`.
pub(crate) fn forward(g: &Geometry, p: Params, x: &[f32]) -> Vec<f32> {
    let mut y = vec![0.0f32; g.batch * g.out_len()];
    let nb = g.chunk();
    let items: Vec<_> = x
        .chunks(nb * g.in_len())
        .zip(y.chunks_mut(nb * g.out_len()))
        .collect();
    if g.dense {
        for_each(items, || (), |(x, y), _| dense_forward(g, p, x, y));
    } else {
        for_each(
            items,
            || (Vec::new(), Vec::new()),
            |(x, y), (cols, tmp)| conv_forward(g, p, x, y, cols, tmp),
        );
    }
    y
}

/// `y = relu(a x W + b)` for the rows of `x` (`[nb, K]` -> `[nb, O]`).
fn dense_forward(g: &Geometry, p: Params, x: &[f32], y: &mut [f32]) {
    let nb = x.len() / g.c;
    matmul_scaled(nb, g.o, g.c, y, false, rows(x, g.c), g.w_ko(p.w), g.scale);
    for row in y.chunks_exact_mut(g.o) {
        for (v, &b) in row.iter_mut().zip(p.b) {
            *v = (*v + b).max(0.0);
        }
    }
}

/// One chunk of a convolution's forward pass (`x` `[nb, C, H, W]` -> `y` `[nb, O, P]`),
/// with scratch buffers `cols` and `tmp` grown as needed.
fn conv_forward(
    g: &Geometry,
    p: Params,
    x: &[f32],
    y: &mut [f32],
    cols: &mut Vec<f32>,
    tmp: &mut Vec<f32>,
) {
    let nb = x.len() / g.in_len();
    let (pos, kk) = (g.positions(), g.fan_in());
    let ncols = nb * pos;
    cols.resize(kk * ncols, 0.0);
    tmp.resize(g.o * ncols, 0.0);
    im2col(g, x, nb, cols);
    matmul_scaled(
        g.o,
        ncols,
        kk,
        tmp,
        false,
        g.w_ok(p.w),
        rows(cols, ncols),
        1.0,
    );
    for (b, out) in y.chunks_exact_mut(g.out_len()).enumerate() {
        for (o, (out, &bias)) in out.chunks_exact_mut(pos).zip(p.b).enumerate() {
            let src = &tmp[o * ncols + b * pos..o * ncols + (b + 1) * pos];
            for (v, &t) in out.iter_mut().zip(src) {
                *v = (t + bias).max(0.0);
            }
        }
    }
}

/// The gradients of one layer.
#[derive(Debug)]
pub(crate) struct Grads {
    /// Of the input, when asked for.
    pub x: Option<Vec<f32>>,
    /// Of the weight (its layout).
    pub w: Vec<f32>,
    /// Of the bias.
    pub b: Vec<f32>,
}

/// The backward pass from `dy` (the gradient of the output `y`, both `[B, O, P]`); the
/// input's gradient only with `want_dx`.
pub(crate) fn backward(
    g: &Geometry,
    p: Params,
    x: &[f32],
    y: &[f32],
    dy: &[f32],
    want_dx: bool,
) -> Grads {
    if g.dense {
        dense_backward(g, p, x, y, dy, want_dx)
    } else {
        conv_backward(g, p, x, y, dy, want_dx)
    }
}

/// A convolution's backward pass, chunk by chunk.
fn conv_backward(
    g: &Geometry,
    p: Params,
    x: &[f32],
    y: &[f32],
    dy: &[f32],
    want_dx: bool,
) -> Grads {
    let nb = g.chunk();
    let chunks = g.batch.div_ceil(nb);
    let (wl, o) = (g.weight_len(), g.o);
    let mut dx = want_dx.then(|| vec![0.0f32; g.batch * g.in_len()]);
    let mut dw_parts = vec![0.0f32; chunks * wl];
    let mut db_parts = vec![0.0f32; chunks * o];
    let dx_chunks: Vec<Option<&mut [f32]>> = match dx.as_mut() {
        Some(dx) => dx.chunks_mut(nb * g.in_len()).map(Some).collect(),
        None => (0..chunks).map(|_| None).collect(),
    };
    let items: Vec<_> = x
        .chunks(nb * g.in_len())
        .zip(y.chunks(nb * g.out_len()))
        .zip(dy.chunks(nb * g.out_len()))
        .zip(dx_chunks)
        .zip(dw_parts.chunks_mut(wl).zip(db_parts.chunks_mut(o)))
        .collect();
    for_each(
        items,
        || (Vec::new(), Vec::new(), Vec::new()),
        |((((x, y), dy), dx), (dw, db)), (dz, cols, dcols)| {
            conv_backward_chunk(g, p, x, y, dy, dx, dw, db, dz, cols, dcols);
        },
    );
    Grads {
        x: dx,
        w: sum_parts(&dw_parts, wl),
        b: sum_parts(&db_parts, o),
    }
}

/// The sum of the `len`-long parts of `parts`, in their order.
fn sum_parts(parts: &[f32], len: usize) -> Vec<f32> {
    let mut sum = vec![0.0f32; len];
    for part in parts.chunks_exact(len) {
        for (s, &v) in sum.iter_mut().zip(part) {
            *s += v;
        }
    }
    sum
}

/// One chunk of a convolution's backward pass: its weight and bias gradients into `dw` and
/// `db`, its input gradient into `dx` when given; `dz`, `cols`, `dcols` are scratch.
#[allow(clippy::too_many_arguments)]
fn conv_backward_chunk(
    g: &Geometry,
    p: Params,
    x: &[f32],
    y: &[f32],
    dy: &[f32],
    dx: Option<&mut [f32]>,
    dw: &mut [f32],
    db: &mut [f32],
    dz: &mut Vec<f32>,
    cols: &mut Vec<f32>,
    dcols: &mut Vec<f32>,
) {
    let nb = x.len() / g.in_len();
    let (pos, kk, o) = (g.positions(), g.fan_in(), g.o);
    let ncols = nb * pos;
    dz.resize(o * ncols, 0.0);
    for (b, (y, dy)) in y
        .chunks_exact(g.out_len())
        .zip(dy.chunks_exact(g.out_len()))
        .enumerate()
    {
        for (c, (y, dy)) in y.chunks_exact(pos).zip(dy.chunks_exact(pos)).enumerate() {
            let dst = &mut dz[c * ncols + b * pos..c * ncols + (b + 1) * pos];
            for ((d, &y), &dy) in dst.iter_mut().zip(y).zip(dy) {
                *d = if y > 0.0 { dy } else { 0.0 };
            }
        }
    }
    for (db, row) in db.iter_mut().zip(dz.chunks_exact(ncols)) {
        *db = row.iter().sum();
    }
    cols.resize(kk * ncols, 0.0);
    im2col(g, x, nb, cols);
    matmul_scaled(
        o,
        kk,
        ncols,
        dw,
        false,
        rows(dz, ncols),
        transposed(cols, ncols),
        1.0,
    );
    if let Some(dx) = dx {
        dcols.resize(kk * ncols, 0.0);
        matmul_scaled(
            kk,
            ncols,
            o,
            dcols,
            false,
            g.w_ko(p.w),
            rows(dz, ncols),
            1.0,
        );
        col2im(g, dcols, nb, dx);
    }
}

/// A dense layer's backward pass: `dz` and `dx` by chunks of rows, the weight gradient by
/// blocks of its rows ([`DENSE_GRAD_ROWS`]), the bias gradient as column sums in row order.
fn dense_backward(
    g: &Geometry,
    p: Params,
    x: &[f32],
    y: &[f32],
    dy: &[f32],
    want_dx: bool,
) -> Grads {
    let (kin, o, batch) = (g.c, g.o, g.batch);
    let dz: Vec<f32> = y
        .iter()
        .zip(dy)
        .map(|(&y, &dy)| if y > 0.0 { dy } else { 0.0 })
        .collect();
    let mut db = vec![0.0f32; o];
    for row in dz.chunks_exact(o) {
        for (s, &v) in db.iter_mut().zip(row) {
            *s += v;
        }
    }
    let dx = want_dx.then(|| {
        let nb = g.chunk();
        let mut dx = vec![0.0f32; batch * kin];
        let items: Vec<_> = dz.chunks(nb * o).zip(dx.chunks_mut(nb * kin)).collect();
        for_each(
            items,
            || (),
            |(dz, dx), _| {
                let rows_here = dz.len() / o;
                matmul_scaled(
                    rows_here,
                    kin,
                    o,
                    dx,
                    false,
                    rows(dz, o),
                    g.w_ok(p.w),
                    g.scale,
                );
            },
        );
        dx
    });
    // dW [K, O] = a x^T dz, by blocks of rows r0..r1 of W: x[:, r0..r1]^T [r1 - r0, B].
    let mut dw = vec![0.0f32; kin * o];
    let items: Vec<_> = dw
        .chunks_mut(DENSE_GRAD_ROWS * o)
        .enumerate()
        .map(|(i, block)| (i * DENSE_GRAD_ROWS, block))
        .collect();
    for_each(
        items,
        || (),
        |(r0, block), _| {
            let nrows = block.len() / o;
            matmul_scaled(
                nrows,
                o,
                batch,
                block,
                false,
                transposed(&x[r0..], kin),
                rows(&dz, o),
                g.scale,
            );
        },
    );
    Grads {
        x: dx,
        w: dw,
        b: db,
    }
}
