//! The transition model's expansion as one fused operation on the Flex backend.
//!
//! [`crate::Transition::expand_all`] composed of burn ops runs op by op: under autodiff every
//! one of its ~15 ops per chunk keeps its `[children, H]` output alive until the backward
//! pass, whose ops each read and write such a tensor again (LayerNorm alone is several).
//! At the maze's depth 4 that is 262,144 leaves x 128 features per op, far beyond the
//! caches, and the backward cost 4-5x the forward where the multiply-adds are 3x.
//!
//! Here the whole MLP of every child — first layer split into a state part and an action
//! part, ReLU, second layer, LayerNorm, ReLU, third layer, residual — is one burn backend
//! extension (`#[backend_extension]`) with a hand-written backward: a chunk of children
//! at a time, in buffers reused across chunks, calling `gemm` directly (with strides for
//! the transposed products and accumulation into the weight gradients). The autodiff graph
//! gets one node per expansion, and the backward recomputes each chunk's activations from
//! its parents instead of keeping them (`kernel`'s module docs).
//!
//! Only Flex runs it: [`expand`] answers `None` on any other device (wgpu, NdArray) or
//! dtype, and the caller composes burn ops as before. The two paths agree to float
//! rounding, forward and gradients (tests below).

mod kernel;

use burn::backend::autodiff::{
    Autodiff,
    checkpoint::{base::Checkpointer, strategy::CheckpointStrategy},
    grads::Gradients,
    ops::{Backward, Ops, OpsKind},
};
use burn::backend::{
    Backend, Dispatch, ExtensionType, Flex, backend_extension, tensor::FloatTensor,
};
use burn::prelude::*;
use burn::tensor::DType;
use burn_flex::FlexTensor;
use std::sync::Arc;

use kernel::{Dims, Params};
use xlvin_kernels::contiguous;

#[cfg(test)]
pub(crate) use kernel::CHUNK_ROWS;

/// The inputs of one expansion: the parents and the MLP's parameters.
#[derive(ExtensionType)]
pub struct ExpandInputs<B: Backend> {
    /// Parents `[n, k]`.
    pub h: FloatTensor<B>,
    /// First layer `[k + A, H]`.
    pub w1: FloatTensor<B>,
    /// `[H]`.
    pub b1: FloatTensor<B>,
    /// Second layer `[H, H]`.
    pub w2: FloatTensor<B>,
    /// `[H]`.
    pub b2: FloatTensor<B>,
    /// LayerNorm's scale `[H]`.
    pub gamma: FloatTensor<B>,
    /// LayerNorm's shift `[H]`.
    pub beta: FloatTensor<B>,
    /// Third layer `[H, k]`.
    pub w3: FloatTensor<B>,
    /// `[k]`.
    pub b3: FloatTensor<B>,
}

impl<B: Backend> ExpandInputs<B> {
    /// The inputs in declaration order (`h` first).
    fn into_array(self) -> [FloatTensor<B>; 9] {
        let Self {
            h,
            w1,
            b1,
            w2,
            b2,
            gamma,
            beta,
            w3,
            b3,
        } = self;
        [h, w1, b1, w2, b2, gamma, beta, w3, b3]
    }

    /// The inverse of [`ExpandInputs::into_array`].
    fn from_array(inputs: [FloatTensor<B>; 9]) -> Self {
        let [h, w1, b1, w2, b2, gamma, beta, w3, b3] = inputs;
        Self {
            h,
            w1,
            b1,
            w2,
            b2,
            gamma,
            beta,
            w3,
            b3,
        }
    }
}

/// The fused expansion as a backend operation (Flex, and autodiff over Flex).
#[backend_extension(Flex, Autodiff)]
pub trait FusedExpandOps: Backend {
    /// Every action applied to every parent: `[n, k]` -> `[n, actions, k]`.
    fn fused_expand(
        #[extension_type] inputs: ExpandInputs<Self>,
        actions: usize,
        epsilon: f64,
    ) -> FloatTensor<Self>;
}

/// The parameters of the fused expansion as burn tensors (see [`ExpandInputs`]).
#[derive(Debug, Clone)]
pub(crate) struct ExpandParams {
    pub w1: Tensor<2>,
    pub b1: Tensor<1>,
    pub w2: Tensor<2>,
    pub b2: Tensor<1>,
    pub gamma: Tensor<1>,
    pub beta: Tensor<1>,
    pub w3: Tensor<2>,
    pub b3: Tensor<1>,
}

/// The fused expansion of `h` (`[n, k]` -> `[n, actions, k]`), or `None` where it does not
/// run: a device other than Flex (with or without autodiff) or a dtype other than `f32`.
pub(crate) fn expand(
    h: &Tensor<2>,
    params: &ExpandParams,
    actions: usize,
    epsilon: f64,
) -> Option<Tensor<3>> {
    if h.device() != Device::flex() || h.dtype() != DType::F32 {
        return None;
    }
    let p = params.clone();
    let inputs = ExpandInputs {
        h: h.clone().into_dispatch(),
        w1: p.w1.into_dispatch(),
        b1: p.b1.into_dispatch(),
        w2: p.w2.into_dispatch(),
        b2: p.b2.into_dispatch(),
        gamma: p.gamma.into_dispatch(),
        beta: p.beta.into_dispatch(),
        w3: p.w3.into_dispatch(),
        b3: p.b3.into_dispatch(),
    };
    Some(Tensor::from_dispatch(
        <Dispatch as FusedExpandOps>::fused_expand(inputs, actions, epsilon),
    ))
}

/// The inputs on the host, contiguous, with the expansion's sizes.
#[derive(Clone, Debug)]
struct Host {
    tensors: [FlexTensor; 9],
    dims: Dims,
    epsilon: f32,
}

impl Host {
    fn new(inputs: ExpandInputs<Flex>, actions: usize, epsilon: f64) -> Self {
        let tensors = inputs.into_array().map(contiguous);
        let dim = |i: usize, d: usize| tensors[i].layout().shape()[d];
        let (n, k, hidden) = (dim(0, 0), dim(0, 1), dim(1, 1));
        assert_eq!(dim(1, 0), k + actions, "fused_expand: w1 is not [k + A, H]");
        assert_eq!(dim(7, 1), k, "fused_expand: w3 is not [H, k]");
        Self {
            tensors,
            dims: Dims {
                n,
                k,
                a: actions,
                h: hidden,
            },
            epsilon: epsilon as f32,
        }
    }

    fn slice(&self, i: usize) -> &[f32] {
        self.tensors[i]
            .as_slice::<f32>()
            .expect("fused_expand: contiguous f32 inputs")
    }

    fn params(&self) -> Params<'_> {
        Params {
            w1: self.slice(1),
            b1: self.slice(2),
            w2: self.slice(3),
            b2: self.slice(4),
            gamma: self.slice(5),
            beta: self.slice(6),
            w3: self.slice(7),
            b3: self.slice(8),
            eps: self.epsilon,
        }
    }

    /// The children, and with `keep` every child's `z` for the backward pass.
    fn forward(&self, keep: bool) -> (FlexTensor, Vec<f32>) {
        let d = self.dims;
        let (out, z) = kernel::forward(d, &self.params(), self.slice(0), keep);
        (
            FlexTensor::from_data(TensorData::new(out, [d.n, d.a, d.k])),
            z,
        )
    }
}

impl FusedExpandOps for Flex {
    fn fused_expand(inputs: ExpandInputs<Self>, actions: usize, epsilon: f64) -> FlexTensor {
        Host::new(inputs, actions, epsilon).forward(false).0
    }
}

/// What the backward pass needs: the inputs and every child's `z`.
#[derive(Clone, Debug)]
struct Saved {
    host: Host,
    z: Arc<Vec<f32>>,
}

/// The backward step of the fused expansion: recomputes the activations chunk by chunk.
#[derive(Debug)]
struct ExpandBackward;

impl Backward<Flex, 9> for ExpandBackward {
    type State = Saved;

    fn backward(self, ops: Ops<Saved, 9>, grads: &mut Gradients, _: &mut Checkpointer) {
        let Saved { host, z } = ops.state;
        let dout = grads.consume::<Flex>(&ops.node);
        let dout = contiguous(dout);
        let dout = dout.as_slice::<f32>().expect("fused_expand: f32 gradient");
        let g = kernel::backward(host.dims, &host.params(), host.slice(0), &z, dout);
        let values = [g.h, g.w1, g.b1, g.w2, g.b2, g.gamma, g.beta, g.w3, g.b3];
        for ((parent, values), input) in ops.parents.into_iter().zip(values).zip(&host.tensors) {
            if let Some(node) = parent {
                let shape = input.layout().shape().clone();
                grads.register::<Flex>(
                    node.id,
                    FlexTensor::from_data(TensorData::new(values, shape)),
                );
            }
        }
    }
}

impl<C: CheckpointStrategy> FusedExpandOps for Autodiff<Flex, C> {
    fn fused_expand(inputs: ExpandInputs<Self>, actions: usize, epsilon: f64) -> FloatTensor<Self> {
        let all = inputs.into_array();
        let nodes = all.each_ref().map(|t| t.node());
        let host = Host::new(
            ExpandInputs::from_array(all.map(|t| t.into_primitive())),
            actions,
            epsilon,
        );
        match ExpandBackward
            .prepare::<C>(nodes)
            .compute_bound()
            .stateful()
        {
            OpsKind::Tracked(prep) => {
                let (out, z) = host.forward(true);
                let z = Arc::new(z);
                prep.finish(Saved { host, z }, out)
            }
            OpsKind::UnTracked(prep) => prep.finish(host.forward(false).0),
        }
    }
}
