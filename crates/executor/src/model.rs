//! The value-iteration pretraining model: encoder -> processor -> max over actions ->
//! decoder, and the batched graph tensors it runs on.

use crate::ExecutorError;
use crate::processor::{Processor, ProcessorConfig};
use burn::config::Config;
use burn::module::Module;
use burn::nn::{Linear, LinearConfig};
use burn::tensor::activation::relu;
use burn::tensor::{Device, Int, Tensor, TensorData};
use xlvin_graph::Mdp;

/// Configuration of the [`ExecutorModel`].
#[derive(Config, Debug)]
pub struct ExecutorModelConfig {
    /// The processor (kept by the agent).
    pub processor: ProcessorConfig,
    /// Whether the node encoder `(v_t(s), R(s, a)) -> R^k` is followed by a ReLU.
    #[config(default = false)]
    pub encoder_relu: bool,
    /// Hidden width of the decoder (0: a single linear map `R^k -> R`).
    #[config(default = 0)]
    pub decoder_hidden: usize,
    /// Processor applications per value-iteration step.
    #[config(default = 1)]
    pub processor_steps: usize,
}

impl Default for ExecutorModelConfig {
    fn default() -> Self {
        Self::new(ProcessorConfig::default())
    }
}

impl ExecutorModelConfig {
    /// Initialises the model on `device`.
    pub fn init(&self, device: &Device) -> ExecutorModel {
        let k = self.processor.latent;
        let (decoder_hidden, decoder) = if self.decoder_hidden > 0 {
            (
                Some(LinearConfig::new(k, self.decoder_hidden).init(device)),
                LinearConfig::new(self.decoder_hidden, 1).init(device),
            )
        } else {
            (None, LinearConfig::new(k, 1).init(device))
        };
        ExecutorModel {
            encoder: LinearConfig::new(2, k).init(device),
            processor: self.processor.init(device),
            decoder_hidden,
            decoder,
            encoder_relu: self.encoder_relu,
            processor_steps: self.processor_steps.max(1),
        }
    }
}

/// Encode-process-decode network trained to predict `v_{t+1} - v_t` of value iteration.
///
/// For every action `a` the graph over states has an edge `s' -> s` (sender = successor
/// `s'`, receiver = `s`) with features `(P(s'|s, a), gamma)`; node `(s, a)` has the
/// embedding `x[s, a] = enc(v_t(s), R(s, a))` and the sender's embedding is `x[s', a]`.
/// After the processor, `max_a` over the embeddings of a state feeds the decoder.
#[derive(Module, Debug)]
pub struct ExecutorModel {
    /// Node encoder, `2 -> k`.
    pub encoder: Linear,
    /// The processor.
    pub processor: Processor,
    /// Optional hidden layer of the decoder.
    pub decoder_hidden: Option<Linear>,
    /// Decoder output layer, `-> 1`.
    pub decoder: Linear,
    /// ReLU after the encoder.
    encoder_relu: bool,
    /// Processor applications per VI step.
    processor_steps: usize,
}

/// Host-side arrays describing many graphs (sharing the action count `A`) as one batch:
/// the disjoint union, padded to a common fan-in `F` (the largest successor count).
#[derive(Debug, Clone, PartialEq)]
pub struct GraphBatch {
    /// Total number of states `N`.
    pub num_states: usize,
    /// Actions `A`.
    pub num_actions: usize,
    /// Fan-in `F` per (s, a).
    pub fan_in: usize,
    /// `R(s, a)`, `[N * A]`.
    pub rewards: Vec<f32>,
    /// For receiver `(s, a)` (row `s * A + a`) and slot `j`, the row `s' * A + a` of its
    /// `j`-th successor (padding points at the receiver itself), `[N * A * F]`.
    pub senders: Vec<i64>,
    /// Edge features `(P, gamma)` per slot, `[N * A * F * 2]` (padding: zeros).
    pub edges: Vec<f32>,
    /// `[N * A * F]`, 1 for a real successor; `None` when no slot is padding.
    pub mask: Option<Vec<f32>>,
    /// State offsets of the graphs in the batch (length graphs + 1).
    pub state_offsets: Vec<usize>,
}

impl GraphBatch {
    /// Lays out `graphs` (all with the same action count) for discount `gamma`.
    pub fn new(graphs: &[&Mdp], gamma: f64) -> Result<Self, ExecutorError> {
        let first = graphs.first().ok_or(ExecutorError::EmptyBatch)?;
        let a = first.num_actions();
        if let Some(g) = graphs.iter().find(|g| g.num_actions() != a) {
            return Err(ExecutorError::Graph(
                xlvin_graph::MdpError::ActionMismatch {
                    expected: a,
                    got: g.num_actions(),
                },
            ));
        }
        let f = graphs
            .iter()
            .map(|g| g.max_fan_in())
            .max()
            .unwrap_or(1)
            .max(1);
        let n: usize = graphs.iter().map(|g| g.num_states()).sum();
        let mut b = GraphBatch {
            num_states: n,
            num_actions: a,
            fan_in: f,
            rewards: Vec::with_capacity(n * a),
            senders: Vec::with_capacity(n * a * f),
            edges: Vec::with_capacity(n * a * f * 2),
            mask: None,
            state_offsets: Vec::with_capacity(graphs.len() + 1),
        };
        let mut mask = Vec::with_capacity(n * a * f);
        let mut padded = false;
        let mut base = 0usize;
        for g in graphs {
            b.state_offsets.push(base);
            b.rewards.extend(g.rewards().iter().map(|&r| r as f32));
            for s in 0..g.num_states() {
                for act in 0..a {
                    let (succ, probs) = g.successors(s, act);
                    for (&s2, &p) in succ.iter().zip(probs) {
                        b.senders.push(((base + s2) * a + act) as i64);
                        b.edges.extend([p as f32, gamma as f32]);
                        mask.push(1.0);
                    }
                    for _ in succ.len()..f {
                        padded = true;
                        b.senders.push(((base + s) * a + act) as i64);
                        b.edges.extend([0.0, 0.0]);
                        mask.push(0.0);
                    }
                }
            }
            base += g.num_states();
        }
        b.state_offsets.push(base);
        if padded {
            b.mask = Some(mask);
        }
        Ok(b)
    }

    /// Uploads the batch to `device`.
    pub fn to_tensors(&self, device: &Device) -> BatchTensors {
        let (n, a, f) = (self.num_states, self.num_actions, self.fan_in);
        BatchTensors {
            num_states: n,
            num_actions: a,
            fan_in: f,
            rewards: Tensor::from_data(TensorData::new(self.rewards.clone(), [n * a, 1]), device),
            senders: Tensor::from_data(TensorData::new(self.senders.clone(), [n * a * f]), device),
            edges: Tensor::from_data(TensorData::new(self.edges.clone(), [n * a, f, 2]), device),
            mask: self
                .mask
                .as_ref()
                .map(|m| Tensor::from_data(TensorData::new(m.clone(), [n * a, f]), device)),
        }
    }
}

/// A [`GraphBatch`] on a device.
#[derive(Debug, Clone)]
pub struct BatchTensors {
    /// Total states `N`.
    pub num_states: usize,
    /// Actions `A`.
    pub num_actions: usize,
    /// Fan-in `F`.
    pub fan_in: usize,
    /// `[N * A, 1]`.
    pub rewards: Tensor<2>,
    /// `[N * A * F]` sender rows.
    pub senders: Tensor<1, Int>,
    /// `[N * A, F, 2]`.
    pub edges: Tensor<3>,
    /// `[N * A, F]` or `None`.
    pub mask: Option<Tensor<2>>,
}

impl ExecutorModel {
    /// The device the parameters live on (inputs must be created there).
    pub fn device(&self) -> Device {
        self.encoder.weight.val().device()
    }

    /// Predicts `v_{t+1} - v_t` from `v_t`: `v` is `[N]`, the result `[N]`.
    pub fn forward(&self, g: &BatchTensors, v: Tensor<1>) -> Tensor<1> {
        let (n, a, f) = (g.num_states, g.num_actions, g.fan_in);
        let k = self.processor.latent();
        let v_sa = v.reshape([n, 1]).expand([n, a]).reshape([n * a, 1]); // [N*A, 1]
        let input = Tensor::cat(vec![v_sa, g.rewards.clone()], 1); // [N*A, 2]
        let mut x = self.encoder.forward(input); // [N*A, k]
        if self.encoder_relu {
            x = relu(x);
        }
        for _ in 0..self.processor_steps {
            let senders = x
                .clone()
                .select(0, g.senders.clone())
                .reshape([n * a, f, k]); // [N*A, F, k]
            x = self
                .processor
                .step(x, senders, g.edges.clone(), g.mask.clone()); // [N*A, k]
        }
        let h: Tensor<2> = x.reshape([n, a, k]).max_dim(1).reshape([n, k]); // [N, k]
        let h = match &self.decoder_hidden {
            Some(hidden) => relu(hidden.forward(h)),
            None => h,
        };
        self.decoder.forward(h).reshape([n]) // [N]
    }

    /// The authors' chained pretraining forward (`SparseMPNN.forward` of their
    /// `gnn_executor/sparse_models.py`): from the encoded inputs `enc = enc(v_t, R)`, `steps`
    /// processor steps, each followed by the max over actions and the decoder, with the
    /// encoded inputs re-added before every step after the first:
    /// `x_1 = enc`, `h_i = max_a P(x_i)`, `x_{i+1} = h_i + enc` (broadcast over actions),
    /// output `i` = `dec(h_i)`, the prediction of `v_{t+i+1} - v_{t+i}`.
    ///
    /// `v`: `[N]`; returns `steps` tensors `[N]`. The first equals [`ExecutorModel::forward`]
    /// with one processor step per VI step (the chain ignores `processor_steps`).
    pub fn forward_chained(&self, g: &BatchTensors, v: Tensor<1>, steps: usize) -> Vec<Tensor<1>> {
        let (n, a, f) = (g.num_states, g.num_actions, g.fan_in);
        let k = self.processor.latent();
        let v_sa = v.reshape([n, 1]).expand([n, a]).reshape([n * a, 1]); // [N*A, 1]
        let input = Tensor::cat(vec![v_sa, g.rewards.clone()], 1); // [N*A, 2]
        let mut enc = self.encoder.forward(input); // [N*A, k]
        if self.encoder_relu {
            enc = relu(enc);
        }
        let mut x = enc.clone();
        let mut outputs = Vec::with_capacity(steps);
        for i in 0..steps {
            if i > 0 {
                x = x + enc.clone();
            }
            let senders = x
                .clone()
                .select(0, g.senders.clone())
                .reshape([n * a, f, k]); // [N*A, F, k]
            let y = self
                .processor
                .step(x, senders, g.edges.clone(), g.mask.clone()); // [N*A, k]
            let h: Tensor<2> = y.reshape([n, a, k]).max_dim(1).reshape([n, k]); // [N, k]
            x = h
                .clone()
                .reshape([n, 1, k])
                .expand([n, a, k])
                .reshape([n * a, k]); // [N*A, k]
            let h = match &self.decoder_hidden {
                Some(hidden) => relu(hidden.forward(h)),
                None => h,
            };
            outputs.push(self.decoder.forward(h).reshape([n])); // [N]
        }
        outputs
    }

    /// The executor's own rollout: `v_0 = 0`, `v_{t+1} = v_t + forward(v_t)`, returning
    /// `v_1..=v_steps` on the host (`steps` vectors of length `N`).
    pub fn rollout(&self, g: &BatchTensors, steps: usize) -> Vec<Vec<f32>> {
        let mut v = Tensor::<1>::zeros([g.num_states], &self.device());
        let mut out = Vec::with_capacity(steps);
        for _ in 0..steps {
            v = v.clone() + self.forward(g, v);
            out.push(tensor_to_vec(v.clone()));
        }
        out
    }
}

/// Reads a tensor back as `f32`s.
pub fn tensor_to_vec<const D: usize>(t: Tensor<D>) -> Vec<f32> {
    t.into_data()
        .convert::<f32>()
        .try_into_vec::<f32>()
        .expect("f32 data")
}
