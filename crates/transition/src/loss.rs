//! The TransE (contrastive, C-SWM style) loss of the transition model.
//!
//! For an observed transition `(s, a, s')` and a negative state `s~` drawn from the same
//! batch:
//!
//! ```text
//! L = d(z(s) + T(z(s), a), z(s')) + max(0, xi - d(z(s~), z(s'))),   d(x, y) = ||x - y||^2 / (2 sigma^2)
//! ```
//!
//! averaged over the batch, with hinge `xi = 1` and `sigma = 0.5` by default. The positive
//! term pulls the predicted next latent onto the encoded next state; the hinge pushes the
//! encodings of unrelated states at least `xi` apart, which keeps the encoder from
//! collapsing every state onto one point.
//!
//! Negatives are other rows of the batch, chosen by [`Negatives`]: a roll by a fixed shift
//! (row `i` is paired with row `(i + shift) mod b`, never itself when `0 < shift < b`) or a
//! seeded permutation (C-SWM's `torch.randperm`; it may pair a row with itself).

use burn::prelude::*;
use burn::tensor::activation::relu;
use rand::SeedableRng;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;

/// Hyper-parameters of the TransE loss.
#[derive(Config, Debug)]
pub struct TransELossConfig {
    /// Hinge margin `xi`.
    #[config(default = 1.0)]
    pub hinge: f64,
    /// Energy scale `sigma`: `d(x, y) = ||x - y||^2 / (2 sigma^2)`.
    #[config(default = 0.5)]
    pub sigma: f64,
}

/// How negative samples are drawn from a batch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Negatives {
    /// Row `i` is paired with row `(i + shift) mod b`.
    Roll(usize),
    /// Rows are paired by a permutation drawn from a generator seeded with this value.
    Permutation(u64),
}

impl Default for Negatives {
    fn default() -> Self {
        Negatives::Roll(1)
    }
}

impl Negatives {
    /// The row index of the negative of each row of a batch of `b`.
    pub fn indices(&self, b: usize) -> Vec<i64> {
        match *self {
            Negatives::Roll(shift) => (0..b).map(|i| ((i + shift) % b.max(1)) as i64).collect(),
            Negatives::Permutation(seed) => {
                let mut idx: Vec<i64> = (0..b as i64).collect();
                idx.shuffle(&mut StdRng::seed_from_u64(seed));
                idx
            }
        }
    }

    /// Selects the negatives of each row of `x` (`[b, k]` -> `[b, k]`).
    pub fn select(&self, x: Tensor<2>) -> Tensor<2> {
        let [b, _] = x.dims();
        let idx = self.indices(b);
        let idx = Tensor::<1, Int>::from_data(TensorData::new(idx, [b]), &x.device());
        x.select(0, idx)
    }
}

impl TransELossConfig {
    /// The energy `d(x, y) = ||x - y||^2 / (2 sigma^2)` of each row.
    ///
    /// `x`, `y`: `[b, k]` -> `[b]`.
    pub fn energy(&self, x: Tensor<2>, y: Tensor<2>) -> Tensor<1> {
        let scale = 1.0 / (2.0 * self.sigma * self.sigma);
        (x - y)
            .square()
            .sum_dim(1)
            .squeeze_dim::<1>(1)
            .mul_scalar(scale)
    }

    /// The batch-mean TransE loss from latents.
    ///
    /// `predicted = z(s) + T(z(s), a)`, `next = z(s')`, `negative = z(s~)`: each `[b, k]`
    /// -> `[1]`.
    pub fn loss(&self, predicted: Tensor<2>, next: Tensor<2>, negative: Tensor<2>) -> Tensor<1> {
        let positive = self.energy(predicted, next.clone()); // [b]
        let negative = self.energy(negative, next); // [b]
        (positive + relu(negative.neg().add_scalar(self.hinge))).mean()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roll_never_pairs_a_row_with_itself() {
        let idx = Negatives::Roll(1).indices(5);
        assert_eq!(idx, vec![1, 2, 3, 4, 0]);
        assert!(idx.iter().enumerate().all(|(i, &j)| i as i64 != j));
    }

    #[test]
    fn permutation_is_a_seeded_permutation() {
        let a = Negatives::Permutation(3).indices(32);
        let b = Negatives::Permutation(3).indices(32);
        assert_eq!(a, b);
        let mut sorted = a.clone();
        sorted.sort();
        assert_eq!(sorted, (0..32).collect::<Vec<i64>>());
        assert_ne!(a, Negatives::Permutation(4).indices(32));
    }

    #[test]
    fn energy_matches_hand_value() {
        let device = Device::flex();
        let cfg = TransELossConfig::new();
        let x = Tensor::<2>::from_data([[1.0, 2.0], [0.0, 0.0]], &device);
        let y = Tensor::<2>::from_data([[0.0, 0.0], [0.5, 0.0]], &device);
        let e: Vec<f32> = cfg.energy(x, y).into_data().try_to_vec().unwrap();
        // (1 + 4) / (2 * 0.25) = 10 ; 0.25 / 0.5 = 0.5
        assert!(
            (e[0] - 10.0).abs() < 1e-6 && (e[1] - 0.5).abs() < 1e-6,
            "{e:?}"
        );
    }
}
