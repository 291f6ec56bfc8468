//! Convolution and dense layers with their ReLU as one fused operation on Flex.
//!
//! burn's `Conv2d` on Flex runs a direct convolution forward and, under autodiff, a
//! transposed convolution for the input's gradient and a dilated convolution of the batch
//! for the weight's; on the Nature-DQN trunk's strided layers (8x8/4, 4x4/2) those cost
//! several times what their multiply-adds need, on one thread. Here each layer is
//! im2col and one matrix product per chunk of samples (`kernel`'s module docs), with a
//! hand-written backward and the chunks spread over [`crate::threads`].
//!
//! [`conv2d_relu`] and [`linear_relu`] answer `None` where the fused path does not run: a
//! device other than Flex (wgpu, NdArray), a dtype other than `f32`, dilation, groups,
//! asymmetric padding or a missing bias. The caller then composes burn's ops, which agree
//! with these to float rounding, forward and gradients (tests).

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
use burn::nn::conv::Conv2d;
use burn::nn::{Linear, PaddingConfig2d};
use burn::prelude::*;
use burn::tensor::DType;
use burn_flex::FlexTensor;

use crate::contiguous;
use kernel::{Geometry, Params};

/// The inputs of one fused layer.
#[derive(ExtensionType)]
pub struct LayerInputs<B: Backend> {
    /// `[B, C, H, W]` (a dense layer: `[B, K]`).
    pub x: FloatTensor<B>,
    /// `[O, C, k, k]` (a dense layer: `[K, O]`).
    pub weight: FloatTensor<B>,
    /// `[O]`.
    pub bias: FloatTensor<B>,
}

impl<B: Backend> std::fmt::Debug for LayerInputs<B> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LayerInputs").finish_non_exhaustive()
    }
}

/// The fused layer as a backend operation (Flex, and autodiff over Flex).
#[backend_extension(Flex, Autodiff)]
pub trait FusedLayerOps: Backend {
    /// `relu(conv(scale x) + b)` with the given stride and symmetric zero padding, or with
    /// `dense` `relu(scale x W + b)`.
    fn fused_layer_relu(
        #[extension_type] inputs: LayerInputs<Self>,
        stride: usize,
        padding: usize,
        scale: f64,
        dense: bool,
    ) -> FloatTensor<Self>;
}

/// `relu(conv(scale * x))` for burn's `conv` (its weight and bias), `x` `[b, C, H, W]` ->
/// `[b, O, Ho, Wo]`, fused; `None` where the fused path does not run (module docs).
pub fn conv2d_relu(conv: &Conv2d, x: &Tensor<4>, scale: f32) -> Option<Tensor<4>> {
    let [kh, kw] = conv.kernel_size;
    let [sh, sw] = conv.stride;
    let padding = match conv.padding {
        PaddingConfig2d::Valid => 0,
        PaddingConfig2d::Explicit(t, l, b, r) if t == l && l == b && b == r => t,
        _ => return None,
    };
    let [_, c, h, w] = x.dims();
    let bias = conv.bias.as_ref()?;
    if kh != kw
        || sh != sw
        || sh == 0
        || conv.dilation != [1, 1]
        || conv.groups != 1
        || conv.weight.dims()[1] != c
        || h + 2 * padding < kh
        || w + 2 * padding < kw
        || !fused_runs(x)
    {
        return None;
    }
    Some(Tensor::from_dispatch(
        <Dispatch as FusedLayerOps>::fused_layer_relu(
            LayerInputs {
                x: x.clone().into_dispatch(),
                weight: conv.weight.val().into_dispatch(),
                bias: bias.val().into_dispatch(),
            },
            sh,
            padding,
            scale as f64,
            false,
        ),
    ))
}

/// A stack of convolutions with their ReLUs, `relu(conv_n(... relu(conv_1(scale * x))))`,
/// fused layer by layer (the scale folded into the first); `None` where a layer's fused path
/// does not run.
pub fn conv_stack_relu(convs: &[Conv2d], x: &Tensor<4>, scale: f32) -> Option<Tensor<4>> {
    let mut x = x.clone();
    let mut scale = scale;
    for conv in convs {
        x = conv2d_relu(conv, &x, scale)?; // [b, c_l, h_l, w_l]
        scale = 1.0;
    }
    Some(x)
}

/// `relu(linear(x))`, `x` `[b, K]` -> `[b, O]`, fused; `None` where the fused path does not
/// run (module docs).
pub fn linear_relu(linear: &Linear, x: &Tensor<2>) -> Option<Tensor<2>> {
    let bias = linear.bias.as_ref()?;
    let weight = linear.weight.val();
    if weight.dims()[0] != x.dims()[1] || !fused_runs(x) {
        return None;
    }
    Some(Tensor::from_dispatch(
        <Dispatch as FusedLayerOps>::fused_layer_relu(
            LayerInputs {
                x: x.clone().into_dispatch(),
                weight: weight.into_dispatch(),
                bias: bias.val().into_dispatch(),
            },
            1,
            0,
            1.0,
            true,
        ),
    ))
}

/// Whether `x` is an `f32` tensor on Flex (with or without autodiff).
fn fused_runs<const D: usize>(x: &Tensor<D>) -> bool {
    x.device() == Device::flex() && x.dtype() == DType::F32
}

/// The inputs on the host, contiguous, with the layer's sizes.
#[derive(Clone, Debug)]
struct Host {
    x: FlexTensor,
    weight: FlexTensor,
    bias: FlexTensor,
    geometry: Geometry,
}

impl Host {
    fn new(
        inputs: LayerInputs<Flex>,
        stride: usize,
        padding: usize,
        scale: f64,
        dense: bool,
    ) -> Self {
        let LayerInputs { x, weight, bias } = inputs;
        let (x, weight, bias) = (contiguous(x), contiguous(weight), contiguous(bias));
        let xs = x.layout().shape().clone();
        let ws = weight.layout().shape().clone();
        let geometry = if dense {
            assert_eq!(ws[0], xs[1], "fused_layer_relu: weight is not [K, O]");
            Geometry {
                batch: xs[0],
                c: xs[1],
                h: 1,
                w: 1,
                o: ws[1],
                k: 1,
                stride: 1,
                pad: 0,
                scale: scale as f32,
                dense: true,
            }
        } else {
            assert_eq!(ws[1], xs[1], "fused_layer_relu: weight is not [O, C, k, k]");
            Geometry {
                batch: xs[0],
                c: xs[1],
                h: xs[2],
                w: xs[3],
                o: ws[0],
                k: ws[2],
                stride,
                pad: padding,
                scale: scale as f32,
                dense: false,
            }
        };
        assert_eq!(
            bias.layout().shape()[0],
            geometry.o,
            "fused_layer_relu: bias is not [O]"
        );
        Self {
            x,
            weight,
            bias,
            geometry,
        }
    }

    fn slice(t: &FlexTensor) -> &[f32] {
        t.as_slice::<f32>()
            .expect("fused_layer_relu: contiguous f32 inputs")
    }

    fn params(&self) -> Params<'_> {
        Params {
            w: Self::slice(&self.weight),
            b: Self::slice(&self.bias),
        }
    }

    fn out_shape(&self) -> Vec<usize> {
        let g = &self.geometry;
        if g.dense {
            vec![g.batch, g.o]
        } else {
            vec![g.batch, g.o, g.ho(), g.wo()]
        }
    }

    fn forward(&self) -> FlexTensor {
        let y = kernel::forward(&self.geometry, self.params(), Self::slice(&self.x));
        FlexTensor::from_data(TensorData::new(y, self.out_shape()))
    }
}

impl FusedLayerOps for Flex {
    fn fused_layer_relu(
        inputs: LayerInputs<Self>,
        stride: usize,
        padding: usize,
        scale: f64,
        dense: bool,
    ) -> FlexTensor {
        Host::new(inputs, stride, padding, scale, dense).forward()
    }
}

/// What the backward pass needs: the inputs and the output (Flex's tensors share their
/// storage when cloned).
#[derive(Clone, Debug)]
struct Saved {
    host: Host,
    y: FlexTensor,
}

/// The backward step of a fused layer.
#[derive(Debug)]
struct LayerBackward;

impl Backward<Flex, 3> for LayerBackward {
    type State = Saved;

    fn backward(self, ops: Ops<Saved, 3>, grads: &mut Gradients, _: &mut Checkpointer) {
        let Saved { host, y } = ops.state;
        let dy = contiguous(grads.consume::<Flex>(&ops.node));
        let want_dx = ops.parents[0].is_some();
        let g = kernel::backward(
            &host.geometry,
            host.params(),
            Host::slice(&host.x),
            Host::slice(&y),
            dy.as_slice::<f32>()
                .expect("fused_layer_relu: f32 gradient"),
            want_dx,
        );
        let values = [g.x, Some(g.w), Some(g.b)];
        let inputs = [&host.x, &host.weight, &host.bias];
        for ((parent, values), input) in ops.parents.into_iter().zip(values).zip(inputs) {
            if let (Some(node), Some(values)) = (parent, values) {
                let shape = input.layout().shape().clone();
                grads.register::<Flex>(
                    node.id,
                    FlexTensor::from_data(TensorData::new(values, shape)),
                );
            }
        }
    }
}

impl<C: CheckpointStrategy> FusedLayerOps for Autodiff<Flex, C> {
    fn fused_layer_relu(
        inputs: LayerInputs<Self>,
        stride: usize,
        padding: usize,
        scale: f64,
        dense: bool,
    ) -> FloatTensor<Self> {
        let LayerInputs { x, weight, bias } = inputs;
        let nodes = [x.node(), weight.node(), bias.node()];
        let host = Host::new(
            LayerInputs {
                x: x.into_primitive(),
                weight: weight.into_primitive(),
                bias: bias.into_primitive(),
            },
            stride,
            padding,
            scale,
            dense,
        );
        match LayerBackward.prepare::<C>(nodes).compute_bound().stateful() {
            OpsKind::Tracked(prep) => {
                let y = host.forward();
                prep.finish(Saved { host, y: y.clone() }, y)
            }
            OpsKind::UnTracked(prep) => prep.finish(host.forward()),
        }
    }
}
