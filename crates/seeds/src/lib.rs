//! Every random stream of xlvin-rs, derived from a run's seed in one place.
//!
//! A run is a deterministic function of its seed. Each consumer of randomness (a
//! sub-module's initial weights, the environments' reset seeds, action sampling, the data
//! of a pretraining) asks this crate for its seed instead of inventing an offset, so two
//! streams never collide by accident and a reader finds every derivation on one page.
//!
//! | stream | seed | used by |
//! |---|---|---|
//! | weights of component `c` of a model seeded `s` | [`derive`](fn@derive)`(s, c)` ([`component`]) | `xlvin-transition`, `xlvin-agent`, `xlvin-atreec` |
//! | the `k`-th training reset of run `r` | [`train_env_seed`]`(r, k)` = `r * 10^6 + k` | `xlvin-ppo` |
//! | lane resets after a resume (iteration `i`, `L` lanes) | [`resumed_lane_seed`] | `xlvin-ppo` |
//! | the `i`-th evaluation episode of run `r` | [`eval_env_seed`]`(r, i)` = `2^42 + r * 10^6 + i` | `xlvin-trainer` |
//! | the `i`-th re-evaluation episode of run `r` (the best update's weights, again) | [`reeval_env_seed`]`(r, i)` = `2^43 + r * 10^6 + i` | `xlvin-trainer` |
//! | action sampling of iteration `i` of run `r` | [`iteration_seed`]`(r, i)` | `xlvin-ppo` |
//! | action sampling of the sampled evaluation | [`eval_sample_seed`]`(r)` = `r ^ 0x5EED` | `xlvin-trainer` |
//! | random-policy TransE pretraining data of run `r` | [`transe_pretrain_seed`]`(r)` | `xlvin-trainer` |
//! | minibatch order of a TransE pretraining seeded `s` | [`transe_minibatch_seed`]`(s)` = `s ^ 0x5EED_7A45` | `xlvin-transition` |
//! | executor pretraining: graphs, shuffling and initial weights | [`executor_seed`]`(s)` = `s` | `xlvin-executor` |
//!
//! Training seeds of run `r < 10^6` lie in `[r * 10^6, (r + 1) * 10^6)`; evaluation seeds
//! start at `2^42`, above every training seed, so evaluation never replays a training
//! episode; re-evaluation seeds start at `2^43`, above every evaluation seed, so the
//! re-evaluation of the best update's weights measures them on episodes no earlier
//! evaluation saw. The values are those the project has always used (the published numbers depend
//! on them); this crate only names them.
//!
//! The one stream not drawn from a private generator is the executor's initial weights:
//! executor pretraining seeds burn's generator of its device with [`executor_seed`] right
//! before building the model (`xlvin_executor::pretrain`), which keeps the published
//! executors reproducible. Everything else that the agents initialise is redrawn from
//! private generators (`xlvin_transition::init::seeded`), never from burn's.
//!
//! # Example
//! ```
//! // Run 3's 7th training reset, and its first evaluation episode: disjoint ranges.
//! assert_eq!(xlvin_seeds::train_env_seed(3, 7), 3_000_007);
//! assert_eq!(xlvin_seeds::eval_env_seed(3, 0), (1 << 42) + 3_000_000);
//! ```
#![deny(missing_docs)]

/// The golden-ratio increment of splitmix64.
const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// Training resets of run `r` use seeds `r * TRAIN_SEED_STRIDE + k`, `k < TRAIN_SEED_STRIDE`.
pub const TRAIN_SEED_STRIDE: u64 = 1_000_000;

/// Evaluation seeds start here, far above every training seed of runs with seed < 10^6.
pub const EVAL_SEED_BASE: u64 = 1 << 42;

/// Re-evaluation seeds start here, above every evaluation seed of runs with seed < 10^6
/// (`2^42 + 10^12 < 2^43`).
pub const REEVAL_SEED_BASE: u64 = 1 << 43;

/// The largest run seed (exclusive) for which the streams above stay disjoint.
pub const MAX_RUN_SEED: u64 = TRAIN_SEED_STRIDE;

/// splitmix64 (Steele, Lea, Flood 2014): one step of the generator from state `x`, a
/// bijective mix of 64 bits.
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(GOLDEN);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of component `component` of something seeded `seed`: sub-modules of one model
/// get unrelated streams.
pub fn derive(seed: u64, component: u64) -> u64 {
    splitmix64(seed.wrapping_add(component.wrapping_mul(GOLDEN)))
}

/// The components of a model, as passed to [`derive`](fn@derive). A model's config carries
/// one seed; each part draws its initial weights from `derive(seed, COMPONENT)`.
pub mod component {
    /// The layers of an encoder (within the encoder's own seed).
    pub const ENCODER_LAYERS: u64 = 0;
    /// The encoder of a latent model.
    pub const ENCODER: u64 = 1;
    /// The transition MLP of a latent model.
    pub const TRANSITION: u64 = 2;
    /// The decoder of a pixel-reconstruction model (the VAE of `xlvin-transition`).
    pub const DECODER: u64 = 3;
    /// The latent model (encoder + transition) of an XLVIN agent.
    pub const AGENT_LATENT_MODEL: u64 = 11;
    /// The linear adapter between encoder and executor latents.
    pub const AGENT_ADAPTER: u64 = 12;
    /// An untrained processor built by the agent (tests, ablations).
    pub const AGENT_PROCESSOR: u64 = 13;
    /// The actor and critic heads of an XLVIN agent.
    pub const AGENT_HEADS: u64 = 14;
    /// The frozen random map of an XLVIN agent's random-features control.
    pub const AGENT_RANDOM_FEATURES: u64 = 15;
    /// The encoder of an ATreeC agent (`xlvin-atreec`).
    pub const ATREEC_ENCODER: u64 = 21;
    /// The tree transition (`W_env`, `W_a`) of an ATreeC agent.
    pub const ATREEC_TRANSITION: u64 = 22;
    /// The reward head of an ATreeC agent.
    pub const ATREEC_REWARD: u64 = 23;
    /// The tree's value head and the critic of an ATreeC agent.
    pub const ATREEC_HEADS: u64 = 24;
}

/// The seed of the `k`-th seeded training reset of run `run_seed` (`k` taken modulo
/// [`TRAIN_SEED_STRIDE`]).
pub fn train_env_seed(run_seed: u64, k: u64) -> u64 {
    run_seed
        .wrapping_mul(TRAIN_SEED_STRIDE)
        .wrapping_add(k % TRAIN_SEED_STRIDE)
}

/// The reset seed of `lane` when the lanes are restarted at iteration `iteration > 0`
/// (after a resume), `lanes` lanes in all: from the upper half of the run's training
/// range, so that it never repeats the first iteration's `lane` seeds.
pub fn resumed_lane_seed(run_seed: u64, iteration: usize, lanes: usize, lane: usize) -> u64 {
    let offset = (iteration * lanes) as u64;
    train_env_seed(run_seed, TRAIN_SEED_STRIDE / 2 + offset + lane as u64)
}

/// The seed of the `i`-th evaluation episode of run `run_seed` (disjoint from training).
pub fn eval_env_seed(run_seed: u64, i: u64) -> u64 {
    EVAL_SEED_BASE + run_seed.wrapping_mul(TRAIN_SEED_STRIDE) + i % TRAIN_SEED_STRIDE
}

/// The seed of the `i`-th re-evaluation episode of run `run_seed`: disjoint from training
/// and from every evaluation episode ([`eval_env_seed`]) of every run.
pub fn reeval_env_seed(run_seed: u64, i: u64) -> u64 {
    REEVAL_SEED_BASE + run_seed.wrapping_mul(TRAIN_SEED_STRIDE) + i % TRAIN_SEED_STRIDE
}

/// The seed of the action-sampling generator of iteration `iteration` of run `run_seed`.
pub fn iteration_seed(run_seed: u64, iteration: usize) -> u64 {
    splitmix64(splitmix64(run_seed) ^ iteration as u64)
}

/// The seed of action sampling during the sampled evaluation of run `run_seed` (the
/// greedy evaluation draws nothing).
pub fn eval_sample_seed(run_seed: u64) -> u64 {
    run_seed ^ 0x5EED
}

/// The seed of the random-policy episodes (resets and actions) on which run `run_seed`
/// pretrains its encoder and transition model: training reset `2^20` of the run
/// (`r * 10^6 + 48_576`).
pub fn transe_pretrain_seed(run_seed: u64) -> u64 {
    train_env_seed(run_seed, 1 << 20)
}

/// The seed of the minibatch order of a TransE pretraining whose episodes are seeded
/// `seed` (so the order is not the episodes' stream).
pub fn transe_minibatch_seed(seed: u64) -> u64 {
    seed ^ 0x5EED_7A45
}

/// The seed of an executor pretraining configured with `seed`: its graphs, its shuffling
/// and (through burn's device generator) its initial weights.
pub fn executor_seed(seed: u64) -> u64 {
    seed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_sequence() {
        // The first outputs of splitmix64 from state 0 (Vigna's reference C code: the
        // state advances by the golden increment before each mix).
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(GOLDEN), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn components_of_one_seed_get_different_streams() {
        assert_ne!(derive(0, 0), derive(0, 1));
        assert_ne!(derive(0, 1), derive(1, 1));
        assert_eq!(derive(5, 3), derive(5, 3));
    }

    #[test]
    fn evaluation_seeds_lie_above_every_training_seed() {
        for run in [0, 1, 41, MAX_RUN_SEED - 1] {
            let highest_train = train_env_seed(run, u64::MAX);
            for other in [0, 1, 41, MAX_RUN_SEED - 1] {
                assert!(eval_env_seed(other, 0) > highest_train);
            }
        }
        assert_eq!(train_env_seed(3, 7), 3_000_007);
        assert_eq!(eval_env_seed(2, 5), (1 << 42) + 2_000_005);
    }

    #[test]
    fn reevaluation_seeds_lie_above_every_evaluation_seed() {
        let highest_eval = eval_env_seed(MAX_RUN_SEED - 1, TRAIN_SEED_STRIDE - 1);
        for run in [0, 1, 41, MAX_RUN_SEED - 1] {
            assert!(reeval_env_seed(run, 0) > highest_eval);
            assert!(reeval_env_seed(run, 0) > train_env_seed(run, u64::MAX));
        }
        assert_eq!(reeval_env_seed(2, 5), (1 << 43) + 2_000_005);
    }

    #[test]
    fn resumed_lanes_never_reuse_the_first_iterations_seeds() {
        let first: Vec<u64> = (0..16).map(|l| train_env_seed(4, l)).collect();
        for it in 1..50 {
            for lane in 0..16 {
                assert!(!first.contains(&resumed_lane_seed(4, it, 16, lane)));
            }
        }
        assert_eq!(resumed_lane_seed(0, 1, 2, 1), 500_003);
    }

    #[test]
    fn transe_pretraining_seed_is_the_historical_value() {
        assert_eq!(transe_pretrain_seed(0), 48_576);
        assert_eq!(transe_pretrain_seed(2), 2_048_576);
    }
}
