//! Maze training throughput of every agent of `cargo xtask reproduce mazes` on 8x8, Flex,
//! one thread: the two parts of a PPO iteration of the quick configs
//! (`configs/maze/<agent>-8x8-quick.toml`: 16 lanes x 64 steps, 4 epochs x 4 minibatches).
//!
//! - `maze_act_16`: one acting step of the 16 lanes (forward pass, log-softmax, read-back),
//!   done 64 times per iteration;
//! - `maze_update_1024`: the PPO update on the iteration's 1,024 transitions (the TransE
//!   loss included for the XLVIN-family agents).
//!
//! Training env steps/s is about `1024 / (64 act + update)` (the maze env itself costs
//! well under 1 microsecond a step: `cargo bench -p xlvin-maze`). The agents: the
//! same-CNN PPO (`ppo-latent`), XLVIN-R at the quick configs' depth K = 2 (an untrained
//! executor: the time does not depend on its weights), both also with the encoder's
//! agent-goal read-out (`-agent-goal`), VIN, GVIN and GPPN (K = 10).
//!
//! `cargo bench --workspace --profile dev --bench maze_training` (add `-- --warm-up-time 1
//! --measurement-time 5` for a quick run); the results are in `docs/maze.md`.

use std::hint::black_box;

use burn::prelude::*;
use burn::tensor::activation::log_softmax;
use criterion::{Criterion, criterion_group, criterion_main};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use xlvin_agent::{AgentSpec, MazeReadout, Variant};
use xlvin_planners::{GppnConfig, GvinConfig, PlannerConfig, VinConfig};
use xlvin_ppo::{ActorCritic, DeviceBatch, HostBatch, PpoConfig, PpoUpdater};

/// Maze side.
const N: usize = 8;
/// Moves.
const ACTIONS: usize = 8;
/// Lanes of a rollout.
const LANES: usize = 16;
/// Transitions of one iteration (16 lanes x 64 steps).
const BATCH: usize = 1024;

/// `count` observations `[3, N, N]` (walls, agent, goal), flat: random walls (a third of
/// the cells), the agent and the goal on random free cells.
fn observations(count: usize, rng: &mut StdRng) -> Vec<f32> {
    let cells = N * N;
    let mut out = vec![0.0f32; count * 3 * cells];
    for one in out.chunks_exact_mut(3 * cells) {
        let agent = rng.random_range(0..cells);
        let goal = (agent + 1 + rng.random_range(0..cells - 1)) % cells;
        for (cell, wall) in one[..cells].iter_mut().enumerate() {
            if cell != agent && cell != goal && rng.random_bool(1.0 / 3.0) {
                *wall = 1.0;
            }
        }
        one[cells + agent] = 1.0;
        one[2 * cells + goal] = 1.0;
    }
    out
}

/// A rollout's transitions with random actions, values and advantages.
fn batch(rng: &mut StdRng) -> HostBatch {
    let obs_dim = 3 * N * N;
    let u = |rng: &mut StdRng, s: f32| rng.random_range(-s..s);
    HostBatch {
        obs_dim,
        obs: observations(BATCH, rng),
        next_obs: observations(BATCH, rng),
        actions: (0..BATCH)
            .map(|_| rng.random_range(0..ACTIONS as i64))
            .collect(),
        log_probs: (0..BATCH)
            .map(|_| (1.0 / ACTIONS as f32).ln() + u(rng, 0.05))
            .collect(),
        values: (0..BATCH).map(|_| u(rng, 2.0)).collect(),
        advantages: (0..BATCH).map(|_| u(rng, 1.0)).collect(),
        returns: (0..BATCH).map(|_| u(rng, 2.0)).collect(),
        terminated: vec![0.0; BATCH],
        rewards: vec![-0.01; BATCH],
    }
}

/// A boxed model of one agent, on `device`.
type Build = fn(&Device) -> Box<dyn AgentModel>;

/// The agents as objects, so one loop benches them all.
trait AgentModel {
    /// Logits and values of `obs`, read back.
    fn act(&self, obs: Tensor<2>) -> (TensorData, TensorData);
    /// One PPO update; returns the policy loss.
    fn update(&mut self, updater: &mut PpoUpdater, data: &DeviceBatch, rng: &mut StdRng) -> f64;
}

impl<M: ActorCritic> AgentModel for M {
    fn act(&self, obs: Tensor<2>) -> (TensorData, TensorData) {
        let out = self.forward(obs);
        (
            log_softmax(out.logits, 1).into_data(),
            out.value.into_data(),
        )
    }

    fn update(&mut self, updater: &mut PpoUpdater, data: &DeviceBatch, rng: &mut StdRng) -> f64 {
        let (model, stats) = updater
            .update(self.clone(), data, 2.5e-3, 0, rng)
            .expect("a valid update");
        *self = model;
        stats.policy_loss
    }
}

fn xlvin(variant: Variant, readout: MazeReadout, device: &Device) -> Box<dyn AgentModel> {
    let spec = AgentSpec {
        latent: 10,
        depth: 2,
        maze_readout: readout,
        ..AgentSpec::default()
    };
    let mut config = spec
        .maze_config(variant, "Maze8x8-v0", N, ACTIONS, 0)
        .expect("a valid maze config");
    // The executor of configs/executor/maze-random.toml: latent 10, LayerNorm every step.
    config.processor.latent = 10;
    config.processor.layer_norm = true;
    Box::new(config.init(device).expect("a valid policy"))
}

fn agents() -> [(&'static str, Build); 7] {
    [
        ("ppo-latent", |d| {
            xlvin(Variant::PpoLatent, MazeReadout::Flatten, d)
        }),
        ("xlvin-r_K2", |d| {
            xlvin(Variant::XlvinR, MazeReadout::Flatten, d)
        }),
        ("ppo-latent-agent-goal", |d| {
            xlvin(Variant::PpoLatent, MazeReadout::AgentGoal, d)
        }),
        ("xlvin-r-agent-goal_K2", |d| {
            xlvin(Variant::XlvinR, MazeReadout::AgentGoal, d)
        }),
        ("vin_K10", |d| {
            let vin = VinConfig {
                k: 10,
                ..VinConfig::new(N, ACTIONS)
            };
            Box::new(PlannerConfig::Vin(vin).init(d))
        }),
        ("gvin_K10", |d| {
            let gvin = GvinConfig::new(N, ACTIONS).with_k(10);
            Box::new(PlannerConfig::Gvin(gvin).init(d))
        }),
        ("gppn_K10", |d| {
            let gppn = GppnConfig {
                k: 10,
                hidden_channels: 32,
                kernel: 3,
                ..GppnConfig::new(N, ACTIONS)
            };
            Box::new(PlannerConfig::Gppn(gppn).init(d))
        }),
    ]
}

fn bench(c: &mut Criterion) {
    let device = Device::flex();
    let mut rng = StdRng::seed_from_u64(0);
    let obs = observations(LANES, &mut rng);

    let mut group = c.benchmark_group("maze_act_16");
    for (name, build) in agents() {
        let model = build(&device);
        group.bench_function(name, |b| {
            b.iter(|| {
                let x = Tensor::<2>::from_data(
                    TensorData::new(obs.clone(), [LANES, 3 * N * N]),
                    &device,
                );
                black_box(model.act(x))
            })
        });
    }
    group.finish();

    let train = device.clone().autodiff();
    let data = batch(&mut rng).upload(&device);
    let config = PpoConfig {
        update_epochs: 4,
        num_minibatches: 4,
        ..PpoConfig::default()
    };
    let mut group = c.benchmark_group("maze_update_1024");
    group.sample_size(10);
    for (name, build) in agents() {
        let mut model = build(&train);
        let mut updater = PpoUpdater::new(config.clone());
        group.bench_function(name, |b| {
            b.iter(|| black_box(model.update(&mut updater, &data, &mut rng)))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
