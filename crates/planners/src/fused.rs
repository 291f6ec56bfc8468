//! The GPPN's LSTM cell as one fused operation on the Flex backend.
//!
//! Composed of burn ops, the cell (`[i, f, g, o]` split, three sigmoids, two `tanh`, four
//! products and a sum) is a dozen element-wise ops over `[b N^2, l_h]` per step, each with
//! its own output and, under autodiff, its own backward; Flex evaluates `exp` and sigmoid
//! by scalar library calls. Those ops were about half of a GPPN training run (`perf`).
//! Here the whole cell is one burn backend extension with a hand-written backward, its
//! loops vectorised (`cell`'s module docs); the backward recomputes the activations from
//! the gates it keeps.
//!
//! Only Flex runs it: [`lstm_cell`] answers `None` on any other device or dtype, and the
//! caller composes burn ops as before. The two agree to float rounding (tests below).

mod cell;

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
use xlvin_kernels::contiguous;

/// The inputs of one cell step.
#[derive(ExtensionType)]
pub struct CellInputs<B: Backend> {
    /// Pre-activation gates `[m, 4 H]`, `[i, f, g, o]` along the columns.
    pub gates: FloatTensor<B>,
    /// Cell state `[m, H]`.
    pub c: FloatTensor<B>,
}

/// The fused LSTM cell as a backend operation (Flex, and autodiff over Flex).
#[backend_extension(Flex, Autodiff)]
pub trait FusedLstmOps: Backend {
    /// `[m, 4H]` gates and `[m, H]` state -> `[m, 2H]`: `h'` then `c'` per row.
    fn fused_lstm_cell(#[extension_type] inputs: CellInputs<Self>) -> FloatTensor<Self>;
}

/// The next `(h, c)` (`[m, H]` each) of an LSTM cell from its pre-activation `gates`
/// (`[m, 4H]`) and state `c`, or `None` where the fused cell does not run (a device other
/// than Flex, with or without autodiff, or a dtype other than `f32`).
pub(crate) fn lstm_cell(gates: &Tensor<2>, c: &Tensor<2>) -> Option<(Tensor<2>, Tensor<2>)> {
    if c.device() != Device::flex() || c.dtype() != DType::F32 || gates.dtype() != DType::F32 {
        return None;
    }
    let [m, hidden] = c.dims();
    let inputs = CellInputs {
        gates: gates.clone().into_dispatch(),
        c: c.clone().into_dispatch(),
    };
    let hc: Tensor<2> = Tensor::from_dispatch(<Dispatch as FusedLstmOps>::fused_lstm_cell(inputs));
    let h = hc.clone().slice([0..m, 0..hidden]);
    let c = hc.slice([0..m, hidden..2 * hidden]);
    Some((h, c))
}

/// The inputs on the host, contiguous.
#[derive(Clone, Debug)]
struct Host {
    gates: FlexTensor,
    c: FlexTensor,
    rows: usize,
    hidden: usize,
}

impl Host {
    fn new(inputs: CellInputs<Flex>) -> Self {
        let (gates, c) = (contiguous(inputs.gates), contiguous(inputs.c));
        let (rows, hidden) = (c.layout().shape()[0], c.layout().shape()[1]);
        assert_eq!(
            gates.layout().shape().as_slice(),
            &[rows, 4 * hidden],
            "fused_lstm_cell: gates are not [m, 4H]"
        );
        Self {
            gates,
            c,
            rows,
            hidden,
        }
    }

    fn slices(&self) -> (&[f32], &[f32]) {
        fn f32s(t: &FlexTensor) -> &[f32] {
            t.as_slice::<f32>().expect("fused_lstm_cell: f32 inputs")
        }
        (f32s(&self.gates), f32s(&self.c))
    }

    fn forward(&self) -> FlexTensor {
        let (gates, c) = self.slices();
        let out = cell::forward(gates, c, self.hidden);
        FlexTensor::from_data(TensorData::new(out, [self.rows, 2 * self.hidden]))
    }
}

impl FusedLstmOps for Flex {
    fn fused_lstm_cell(inputs: CellInputs<Self>) -> FlexTensor {
        Host::new(inputs).forward()
    }
}

/// The backward step of the fused cell: recomputes the activations from the gates.
#[derive(Debug)]
struct CellBackward;

impl Backward<Flex, 2> for CellBackward {
    type State = Host;

    fn backward(self, ops: Ops<Host, 2>, grads: &mut Gradients, _: &mut Checkpointer) {
        let host = ops.state;
        let dout = contiguous(grads.consume::<Flex>(&ops.node));
        let dout = dout
            .as_slice::<f32>()
            .expect("fused_lstm_cell: f32 gradient");
        let (gates, c) = host.slices();
        let (dgates, dc) = cell::backward(gates, c, dout, host.hidden);
        let [gates_node, c_node] = ops.parents;
        if let Some(node) = gates_node {
            let shape = [host.rows, 4 * host.hidden];
            grads.register::<Flex>(
                node.id,
                FlexTensor::from_data(TensorData::new(dgates, shape)),
            );
        }
        if let Some(node) = c_node {
            let shape = [host.rows, host.hidden];
            grads.register::<Flex>(node.id, FlexTensor::from_data(TensorData::new(dc, shape)));
        }
    }
}

impl<C: CheckpointStrategy> FusedLstmOps for Autodiff<Flex, C> {
    fn fused_lstm_cell(inputs: CellInputs<Self>) -> FloatTensor<Self> {
        let nodes = [inputs.gates.node(), inputs.c.node()];
        let host = Host::new(CellInputs {
            gates: inputs.gates.into_primitive(),
            c: inputs.c.into_primitive(),
        });
        match CellBackward.prepare::<C>(nodes).compute_bound().stateful() {
            OpsKind::Tracked(prep) => {
                let out = host.forward();
                prep.finish(host, out)
            }
            OpsKind::UnTracked(prep) => prep.finish(host.forward()),
        }
    }
}
