//! Fused `f32` kernels of xlvin-rs on burn's Flex backend.
//!
//! burn composes a model from its ops, and on Flex (the CPU backend) each op runs on its
//! own, on one thread. Where the composed ops cost far more than the arithmetic needs, the
//! workspace runs a fused burn backend extension instead, with a hand-written backward.
//! This crate holds what those kernels share, and the ones several crates use:
//!
//! - [`conv`]: convolution and dense layers with their ReLU (the Nature-DQN trunk of the
//!   Atari policies, `xlvin-ppo` and `xlvin-transition`), im2col and one matrix product
//!   per chunk of samples, the chunks spread over the worker threads;
//! - [`threads`]: those worker threads (one rayon pool, [`threads::set_threads`]); results
//!   do not depend on how many there are;
//! - [`matmul`]: the one safe door to `gemm`, with strided views;
//! - [`simd`] and [`contiguous`]: runtime SIMD dispatch and contiguous host buffers, for the
//!   transition model's fused expansion and GPPN's cell.
//!
//! Every kernel answers `None` off Flex (wgpu, NdArray), and the caller composes burn's ops
//! as before: models run on every backend, and the fused path is a speed-up only.
//!
//! ```
//! use burn::nn::conv::Conv2dConfig;
//! use burn::prelude::*;
//!
//! let device = Device::flex();
//! let conv = Conv2dConfig::new([4, 32], [8, 8]).with_stride([4, 4]).init(&device);
//! let frames = Tensor::<4>::ones([2, 4, 84, 84], &device);
//! // relu(conv(frames / 255)), fused: [2, 32, 20, 20].
//! let y = xlvin_kernels::conv::conv2d_relu(&conv, &frames, 1.0 / 255.0).expect("runs on Flex");
//! assert_eq!(y.dims(), [2, 32, 20, 20]);
//! ```

pub mod conv;
#[cfg(feature = "wgpu")]
pub mod device;
pub mod matmul;
pub mod param;
pub mod threads;

use burn_flex::FlexTensor;
use pulp::{Simd, WithSimd};

/// Runs `op` with x86-64 v3 (AVX2, FMA) enabled for the code inlined into it, through
/// pulp's safe runtime dispatch; plainly elsewhere. `op` is a [`WithSimd`] (not a closure,
/// which the compiler may leave out of line, compiled for the baseline instruction set)
/// and everything it calls is `#[inline(always)]`, so that the loops are compiled inside
/// the dispatched function; `gemm` dispatches on its own.
pub fn simd<Op: WithSimd>(op: Op) -> Op::Output {
    #[cfg(target_arch = "x86_64")]
    if let Some(v3) = pulp::x86::V3::try_new() {
        return Simd::vectorize(v3, op);
    }
    op.with_simd(pulp::Scalar)
}

/// `t` itself if its elements are one contiguous `f32` slice, else a contiguous copy.
pub fn contiguous(t: FlexTensor) -> FlexTensor {
    if t.as_slice::<f32>().is_some() {
        t
    } else {
        t.to_contiguous()
    }
}
