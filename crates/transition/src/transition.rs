//! The TransE latent transition model `h' = h + T(h, a)`.
//!
//! `T` is an MLP on `[h ; onehot(a)]`:
//! `Linear(k + |A| -> H) -> ReLU -> Linear(H -> H) -> LayerNorm(H) -> ReLU -> Linear(H -> k)`.
//!
//! [`Transition::expand_all`] applies every action to every latent at once. It splits the
//! first layer's weight `W = [W_h ; W_a]` (rows for `h`, rows for the one-hot action): the
//! pre-activation of `(h, a)` is `h W_h + W_a[a] + b`, so one `[n, k] x [k, H]` product
//! serves all `|A|` actions and the `[n*|A|, k+|A|]` concatenated input is never built.
//! On Flex the whole expansion is one fused operation (`crate::fused`);
//! [`Transition::expand_all_composed`] is the same function in burn ops, which every other
//! backend runs.

use burn::nn::{LayerNorm, LayerNormConfig, Linear, LinearConfig};
use burn::prelude::*;
use burn::tensor::activation::relu;

use crate::init::seeded;

/// Configuration of a [`Transition`].
#[derive(Config, Debug)]
pub struct TransitionConfig {
    /// Latent size `k`.
    pub latent: usize,
    /// Number of discrete actions `|A|`.
    pub actions: usize,
    /// Hidden width `H` (64 CartPole, 32 Acrobot, 16 MountainCar, 128 maze).
    pub hidden: usize,
    /// Seed of the initial weights.
    #[config(default = 0)]
    pub seed: u64,
}

impl TransitionConfig {
    /// Builds the transition model on `device`.
    pub fn init(&self, device: &Device) -> Transition {
        let model = Transition {
            l1: LinearConfig::new(self.latent + self.actions, self.hidden).init(device),
            l2: LinearConfig::new(self.hidden, self.hidden).init(device),
            norm: LayerNormConfig::new(self.hidden)
                .with_epsilon(NORM_EPSILON)
                .init(device),
            l3: LinearConfig::new(self.hidden, self.latent).init(device),
            latent: self.latent,
            actions: self.actions,
        };
        seeded(model, self.seed)
    }
}

/// LayerNorm's epsilon (burn's default), named once for the fused expansion.
const NORM_EPSILON: f64 = 1e-5;

/// The TransE transition model; see the module docs.
#[derive(Module, Debug)]
pub struct Transition {
    l1: Linear,
    l2: Linear,
    norm: LayerNorm,
    l3: Linear,
    latent: usize,
    actions: usize,
}

impl Transition {
    /// Latent size `k`.
    pub fn latent(&self) -> usize {
        self.latent
    }

    /// Number of actions `|A|`.
    pub fn actions(&self) -> usize {
        self.actions
    }

    /// Layers after the first linear one: `ReLU -> Linear -> LayerNorm -> ReLU -> Linear`.
    ///
    /// `pre`: `[m, H]` -> `[m, k]`.
    fn tail(&self, pre: Tensor<2>) -> Tensor<2> {
        let x = self.l2.forward(relu(pre)); // [m, H]
        let x = relu(self.norm.forward(x)); // [m, H]
        self.l3.forward(x) // [m, k]
    }

    /// The translation `T(h, a)` of a batch of latents by their actions.
    ///
    /// `h`: `[n, k]`, `actions`: `[n]` (values in `0..|A|`) -> `[n, k]`.
    pub fn delta(&self, h: Tensor<2>, actions: Tensor<1, Int>) -> Tensor<2> {
        let onehot: Tensor<2> = actions.one_hot::<2>(self.actions).float(); // [n, A]
        let x = Tensor::cat(vec![h, onehot], 1); // [n, k + A]
        self.tail(self.l1.forward(x))
    }

    /// The next latents `h + T(h, a)`.
    ///
    /// `h`: `[n, k]`, `actions`: `[n]` -> `[n, k]`.
    pub fn forward(&self, h: Tensor<2>, actions: Tensor<1, Int>) -> Tensor<2> {
        h.clone() + self.delta(h, actions)
    }

    /// Every action applied to every latent: `out[i, a] = h[i] + T(h[i], a)`.
    ///
    /// `h`: `[n, k]` -> `[n, |A|, k]`. On Flex one fused operation with its own backward
    /// (`crate::fused`); elsewhere [`Transition::expand_all_composed`].
    pub fn expand_all(&self, h: Tensor<2>) -> Tensor<3> {
        self.expand_fused(&h)
            .unwrap_or_else(|| self.expand_all_composed(h))
    }

    /// The fused expansion, or `None` where it does not run (not Flex, not `f32`, or a
    /// layer without its bias).
    fn expand_fused(&self, h: &Tensor<2>) -> Option<Tensor<3>> {
        let (Some(b1), Some(beta), Some(b2), Some(b3)) =
            (&self.l1.bias, &self.norm.beta, &self.l2.bias, &self.l3.bias)
        else {
            return None;
        };
        let params = crate::fused::ExpandParams {
            w1: self.l1.weight.val(),
            b1: b1.val(),
            w2: self.l2.weight.val(),
            b2: b2.val(),
            gamma: self.norm.gamma.val(),
            beta: beta.val(),
            w3: self.l3.weight.val(),
            b3: b3.val(),
        };
        crate::fused::expand(h, &params, self.actions, NORM_EPSILON)
    }

    /// [`Transition::expand_all`] composed of burn ops, on any backend (and the fused
    /// operation's reference in tests).
    ///
    /// `h`: `[n, k]` -> `[n, |A|, k]`. Tensor ops only (no loop over nodes or actions).
    /// Large inputs are processed in chunks of [`EXPAND_CHUNK_ROWS`] children, so that the
    /// `[rows, H]` intermediates of the MLP stay in cache and are reused by the allocator
    /// instead of being fresh pages (row by row, the result is the same).
    pub fn expand_all_composed(&self, h: Tensor<2>) -> Tensor<3> {
        let [n, k] = h.dims();
        let a = self.actions;
        let parents = (EXPAND_CHUNK_ROWS / a).max(1);
        if n <= parents {
            return self.expand_chunk(h);
        }
        let chunks: Vec<Tensor<3>> = (0..n)
            .step_by(parents)
            .map(|start| {
                let end = (start + parents).min(n);
                self.expand_chunk(h.clone().slice([start..end, 0..k]))
            })
            .collect();
        Tensor::cat(chunks, 0)
    }

    /// [`Transition::expand_all`] of one chunk: `[n, k]` -> `[n, |A|, k]`.
    fn expand_chunk(&self, h: Tensor<2>) -> Tensor<3> {
        let [n, k] = h.dims();
        let a = self.actions;
        let w = self.l1.weight.val(); // [k + A, H]
        let [_, hidden] = w.dims();
        let w_h = w.clone().slice([0..k, 0..hidden]); // [k, H]
        let w_a = w.slice([k..k + a, 0..hidden]); // [A, H]
        let action_part = match &self.l1.bias {
            Some(b) => w_a + b.val().unsqueeze_dim::<2>(0), // [A, H]
            None => w_a,
        };
        let state_part: Tensor<3> = h.clone().matmul(w_h).unsqueeze_dim(1); // [n, 1, H]
        let pre = state_part + action_part.unsqueeze_dim::<3>(0); // [n, A, H]
        let delta: Tensor<3> = self.tail(pre.reshape([n * a, hidden])).reshape([n, a, k]);
        delta + h.unsqueeze_dim::<3>(1) // [n, A, k]
    }
}

/// Children per chunk of [`Transition::expand_all`]: 2048 rows of a hidden width of 128
/// are 1 MiB per intermediate, a core's L2 cache on the 2-core machine. Chosen with
/// `cargo xtask bench-planner` (maze K = 4 forward + backward: 512 rows 2.45 s, 1024
/// 2.16 s, 2048 2.18 s, 4096 2.58 s, 16384 2.75 s; see `docs/agent.md`).
pub const EXPAND_CHUNK_ROWS: usize = 2048;

#[cfg(test)]
mod tests {
    use super::*;
    use xlvin_testkit::{assert_close, to_vec};

    fn ids(v: &[i64], device: &Device) -> Tensor<1, Int> {
        Tensor::from_data(TensorData::new(v.to_vec(), [v.len()]), device)
    }

    #[test]
    fn forward_is_residual_translation() {
        let device = Device::flex();
        let t = TransitionConfig::new(6, 3, 16).init(&device);
        let h = Tensor::<2>::random([4, 6], burn::tensor::Distribution::Default, &device);
        let a = ids(&[0, 1, 2, 1], &device);
        let next = t.forward(h.clone(), a.clone());
        let delta = t.delta(h.clone(), a);
        assert_eq!(next.dims(), [4, 6]);
        let diff: f32 = (next - h - delta).abs().max().into_scalar();
        assert!(diff < 1e-6);
    }

    #[test]
    fn expand_all_has_one_child_per_action() {
        let device = Device::flex();
        let t = TransitionConfig::new(5, 4, 8).init(&device);
        let out = t.expand_all(Tensor::zeros([3, 5], &device));
        assert_eq!(out.dims(), [3, 4, 5]);
        // Different actions translate the same latent differently.
        let a0 = out.clone().slice([0..1, 0..1, 0..5]);
        let a1 = out.slice([0..1, 1..2, 0..5]);
        let gap: f32 = (a0 - a1).abs().sum().into_scalar();
        assert!(gap > 1e-4);
    }

    #[test]
    fn expand_all_in_chunks_equals_each_action_applied_row_by_row() {
        // More parents than one chunk holds (and a ragged last chunk): every child equals
        // `forward` of its parent and action.
        let device = Device::flex();
        let (k, a) = (3, 3);
        let t = TransitionConfig::new(k, a, 8).with_seed(5).init(&device);
        let n = 2 * (EXPAND_CHUNK_ROWS / a) + 7;
        let values: Vec<f32> = (0..n * k)
            .map(|i| ((i * 37 % 101) as f32) / 50.0 - 1.0)
            .collect();
        let h = Tensor::<2>::from_data(TensorData::new(values, [n, k]), &device);
        let all: Vec<f32> = t.expand_all(h.clone()).into_data().try_to_vec().unwrap();
        for action in 0..a {
            let actions = ids(&vec![action as i64; n], &device);
            let one: Vec<f32> = t
                .forward(h.clone(), actions)
                .into_data()
                .try_to_vec()
                .unwrap();
            for row in 0..n {
                for j in 0..k {
                    let (g, w) = (all[(row * a + action) * k + j], one[row * k + j]);
                    assert!(
                        (g - w).abs() < 1e-5,
                        "row {row} action {action}: {g} vs {w}"
                    );
                }
            }
        }
    }

    /// `n` parents whose values vary (a fixed pattern in `[-1, 1)`).
    fn parents(n: usize, k: usize, device: &Device) -> Tensor<2> {
        let values: Vec<f32> = (0..n * k)
            .map(|i| ((i * 37 % 101) as f32) / 50.0 - 1.0)
            .collect();
        Tensor::from_data(TensorData::new(values, [n, k]), device)
    }

    #[test]
    fn fused_expansion_equals_the_composed_one_without_autodiff() {
        let device = Device::flex();
        let (k, a) = (4, 3);
        let t = TransitionConfig::new(k, a, 16).with_seed(2).init(&device);
        let h = parents(2 * (crate::fused::CHUNK_ROWS / a) + 5, k, &device);
        let fused = t.expand_fused(&h).expect("Flex runs the fused expansion");
        let composed = t.expand_all_composed(h);
        assert_eq!(fused.dims(), composed.dims());
        assert_close(&to_vec(fused), &to_vec(composed), 1e-5, "children");
    }

    #[test]
    fn fused_expansion_equals_the_composed_one_forward_and_gradients() {
        // Several chunks with a ragged last one; a loss weighting every output differently,
        // so that each gradient (parents and all eight parameters) is exercised.
        let device = Device::flex().autodiff();
        let (k, a, hidden) = (5, 3, 16);
        let t = TransitionConfig::new(k, a, hidden)
            .with_seed(7)
            .init(&device);
        let n = 2 * (crate::fused::CHUNK_ROWS / a) + 5;
        let h = parents(n, k, &device).require_grad();
        let weights: Vec<f32> = (0..n * a * k)
            .map(|i| ((i * 53 % 97) as f32) / 48.0 - 1.0)
            .collect();
        let weights = Tensor::<3>::from_data(TensorData::new(weights, [n, a, k]), &device);
        let fused = t.expand_fused(&h).expect("Flex runs the fused expansion");
        let composed = t.expand_all_composed(h.clone());
        assert_close(
            &to_vec(fused.clone()),
            &to_vec(composed.clone()),
            1e-5,
            "children",
        );
        let gf = (fused * weights.clone()).sum().backward();
        let gc = (composed * weights).sum().backward();
        let pair = |p: &burn::module::Param<Tensor<2>>, what: &str| {
            let (f, c) = (p.grad(&gf).unwrap(), p.grad(&gc).unwrap());
            assert_close(&to_vec(f), &to_vec(c), 1e-4, what);
        };
        pair(&t.l1.weight, "l1.weight");
        pair(&t.l2.weight, "l2.weight");
        pair(&t.l3.weight, "l3.weight");
        let vector = |p: &burn::module::Param<Tensor<1>>, what: &str| {
            let (f, c) = (p.grad(&gf).unwrap(), p.grad(&gc).unwrap());
            assert_close(&to_vec(f), &to_vec(c), 1e-4, what);
        };
        vector(t.l1.bias.as_ref().unwrap(), "l1.bias");
        vector(t.l2.bias.as_ref().unwrap(), "l2.bias");
        vector(t.l3.bias.as_ref().unwrap(), "l3.bias");
        vector(&t.norm.gamma, "norm.gamma");
        vector(t.norm.beta.as_ref().unwrap(), "norm.beta");
        assert_close(
            &to_vec(h.grad(&gf).unwrap()),
            &to_vec(h.grad(&gc).unwrap()),
            1e-4,
            "parents",
        );
    }
}
