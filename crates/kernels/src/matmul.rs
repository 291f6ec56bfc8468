//! The one safe door to `gemm`: strided matrix views and a checked matrix product.
//!
//! Every fused kernel of the workspace multiplies matrices through [`matmul`], which calls
//! `gemm::gemm` (the kernels burn-flex itself uses) on one thread after checking that every
//! element it can reach lies inside its slice.

/// A read-only matrix view: element `(i, j)` at `data[i * rs + j * cs]`.
#[derive(Clone, Copy, Debug)]
pub struct View<'a> {
    /// The elements.
    pub data: &'a [f32],
    /// Row stride.
    pub rs: usize,
    /// Column stride.
    pub cs: usize,
}

/// A row-major matrix with `cols` columns.
pub fn rows(data: &[f32], cols: usize) -> View<'_> {
    View {
        data,
        rs: cols,
        cs: 1,
    }
}

/// The transpose of a row-major matrix with `cols` columns.
pub fn transposed(data: &[f32], cols: usize) -> View<'_> {
    View {
        data,
        rs: 1,
        cs: cols,
    }
}

/// `dst = beta * lhs x rhs`, or `dst += beta * lhs x rhs` with `accumulate`: `lhs` `[m, kk]`,
/// `rhs` `[kk, n]`, `dst` row-major `[m, n]` (its first `m * n` elements).
///
/// # Panics
/// If a view is too short for its shape (a bug in the calling kernel, never bad input: the
/// shapes come from tensors checked by the caller).
#[allow(unsafe_code)]
#[allow(clippy::too_many_arguments)]
pub fn matmul_scaled(
    m: usize,
    n: usize,
    kk: usize,
    dst: &mut [f32],
    accumulate: bool,
    lhs: View,
    rhs: View,
    beta: f32,
) {
    if m == 0 || n == 0 {
        return;
    }
    assert!(
        dst.len() >= m * n,
        "matmul: dst holds {} < {m} x {n}",
        dst.len()
    );
    if kk == 0 {
        if !accumulate {
            dst[..m * n].fill(0.0);
        }
        return;
    }
    let last = |v: View, r: usize, c: usize| (r - 1) * v.rs + (c - 1) * v.cs;
    assert!(last(lhs, m, kk) < lhs.data.len(), "matmul: lhs too short");
    assert!(last(rhs, kk, n) < rhs.data.len(), "matmul: rhs too short");
    // SAFETY: every element gemm reads or writes is inside its slice: `dst` (m x n with row
    // stride n, column stride 1) by the assertion on its length; `lhs` (m x kk) and `rhs`
    // (kk x n) by the assertions on their last reachable index (strides are non-negative,
    // so the last element is the furthest one). `dst` is a unique borrow and cannot
    // overlap the shared borrows `lhs` and `rhs`.
    unsafe {
        gemm::gemm(
            m,
            n,
            kk,
            dst.as_mut_ptr(),
            1,
            n as isize,
            accumulate,
            lhs.data.as_ptr(),
            lhs.cs as isize,
            lhs.rs as isize,
            rhs.data.as_ptr(),
            rhs.cs as isize,
            rhs.rs as isize,
            1.0,
            beta,
            false,
            false,
            false,
            gemm::Parallelism::None,
        );
    }
}

/// `dst = lhs x rhs`, or `dst += lhs x rhs` with `accumulate` ([`matmul_scaled`] with
/// `beta = 1`).
///
/// # Panics
/// As [`matmul_scaled`].
pub fn matmul(
    m: usize,
    n: usize,
    kk: usize,
    dst: &mut [f32],
    accumulate: bool,
    lhs: View,
    rhs: View,
) {
    matmul_scaled(m, n, kk, dst, accumulate, lhs, rhs, 1.0);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_product_of_strided_views_matches_the_hand_computed_one() {
        // lhs [2, 3] row-major, rhs = the transpose of a row-major [2, 3].
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let b = [1.0, 0.0, -1.0, 2.0, 1.0, 0.5];
        let mut dst = [0.0; 4];
        matmul(2, 2, 3, &mut dst, false, rows(&a, 3), transposed(&b, 3));
        // row 0: [1 2 3].[1 0 -1] = -2, [1 2 3].[2 1 .5] = 5.5
        // row 1: [4 5 6].[1 0 -1] = -2, [4 5 6].[2 1 .5] = 16
        assert_eq!(dst, [-2.0, 5.5, -2.0, 16.0]);
        matmul_scaled(2, 2, 3, &mut dst, true, rows(&a, 3), transposed(&b, 3), 0.5);
        assert_eq!(dst, [-3.0, 8.25, -3.0, 24.0]);
    }

    #[test]
    #[should_panic(expected = "rhs too short")]
    fn a_view_shorter_than_its_shape_is_refused() {
        let mut dst = [0.0; 4];
        matmul(
            2,
            2,
            3,
            &mut dst,
            false,
            rows(&[0.0; 6], 3),
            rows(&[0.0; 5], 2),
        );
    }
}
