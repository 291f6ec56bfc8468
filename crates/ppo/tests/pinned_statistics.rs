//! Fixed-seed PPO updates and iterations reproduce their recorded statistics bit for bit.
//!
//! The pins were recorded on the Flex backend (x86_64 with AVX-512: gemm picks its kernels
//! at run time, so a CPU without AVX-512 computes other bits; re-recorded when Flex's SIMD
//! kernels and gemm's AVX-512 kernels were turned on, issue 17) before the update's
//! statistics became a named struct; they guard refactors of `update.rs` and `learner.rs` against any change
//! in the numbers training produces. A deliberate change of the algorithm re-records them:
//! the failing assertion prints the new values in the form of the pins. x86-64 CPUs without
//! AVX-512 (AVX2 + FMA kernels) compare against their own pins instead,
//! `tests/data/pinned-<run>.avx2.json`, recorded by this code on such a machine (an AMD
//! EPYC) and rewritten by `XLVIN_WRITE_PINNED=1 cargo test --workspace --test
//! pinned_statistics` there.

mod common;

use burn::module::Module;
use burn::tensor::{Device, Tensor};
use common::Corridor;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use xlvin_envs::Env;
use xlvin_ppo::{
    ActorCritic, HostBatch, Learner, MlpActorCritic, MlpActorCriticConfig, PolicyOutput, PpoConfig,
    PpoUpdater, Regime, TransitionBatch, UpdateStats,
};

/// The MLP policy with a made-up auxiliary loss, `0.1 * mean(V(s')^2)`, so that the
/// update's auxiliary-loss path is pinned too.
#[derive(Module, Debug)]
struct WithAuxiliaryLoss {
    inner: MlpActorCritic,
}

impl ActorCritic for WithAuxiliaryLoss {
    fn forward(&self, obs: Tensor<2>) -> PolicyOutput {
        self.inner.forward(obs)
    }

    fn auxiliary_loss(&self, batch: &TransitionBatch) -> Option<Tensor<1>> {
        let next_value = self.inner.forward(batch.next_obs.clone()).value; // [b]
        Some(next_value.powi_scalar(2).mean().mul_scalar(0.1))
    }
}

/// A CartPole-sized random batch of `n` transitions.
fn batch(n: usize) -> HostBatch {
    let mut rng = StdRng::seed_from_u64(1);
    let mut u = |s: f32| rng.random_range(-s..s);
    HostBatch {
        obs_dim: 4,
        obs: (0..n * 4).map(|_| u(1.0)).collect(),
        next_obs: (0..n * 4).map(|_| u(1.0)).collect(),
        actions: (0..n as i64).map(|i| i % 2).collect(),
        log_probs: (0..n).map(|_| 0.5f32.ln() + u(0.05)).collect(),
        values: (0..n).map(|_| u(2.0)).collect(),
        advantages: (0..n).map(|_| u(1.0)).collect(),
        returns: (0..n).map(|_| u(2.0) + 1.0).collect(),
        terminated: (0..n).map(|i| if i % 7 == 0 { 1.0 } else { 0.0 }).collect(),
        rewards: vec![1.0; n],
    }
}

/// `[epochs, minibatch_steps, batch_size]` and the bits of every floating-point statistic
/// (`aux_loss` `None` as `u64::MAX`).
type Fingerprint = ([usize; 3], [u64; 9]);

fn fingerprint(s: &UpdateStats) -> Fingerprint {
    (
        [s.epochs, s.minibatch_steps, s.batch_size],
        [
            s.learning_rate.to_bits(),
            s.policy_loss.to_bits(),
            s.value_loss.to_bits(),
            s.entropy.to_bits(),
            s.approx_kl.to_bits(),
            s.clip_fraction.to_bits(),
            s.explained_variance.to_bits(),
            s.grad_norm.to_bits(),
            s.aux_loss.map_or(u64::MAX, f64::to_bits),
        ],
    )
}

fn weight_bits(model: &MlpActorCritic) -> Vec<u32> {
    let read = |t: Tensor<2>| t.into_data().try_to_vec::<f32>().unwrap();
    let mut w = read(model.actor[0].weight.val());
    w.extend(read(model.critic.last().unwrap().weight.val()));
    w.into_iter().map(f32::to_bits).collect()
}

/// FNV-1a over the weight bits: one number that changes with any weight.
fn digest(bits: &[u32]) -> u64 {
    bits.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The pins of `what` for CPUs without AVX-512: `tests/data/pinned-<what>.avx2.json`
/// (written instead of read under `XLVIN_WRITE_PINNED`).
fn avx2_pins(what: &str, got: &[Fingerprint], got_digest: u64) -> (Vec<Fingerprint>, u64) {
    let slug: String = what
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(format!("pinned-{slug}.avx2.json"));
    if std::env::var_os("XLVIN_WRITE_PINNED").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        let text = serde_json::to_string(&(got, got_digest)).unwrap();
        std::fs::write(&path, text + "\n").unwrap();
    }
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{what}: no pins for this CPU's kernels ({}: {e})",
            path.display()
        )
    });
    serde_json::from_str(&text).unwrap()
}

fn assert_pinned(
    what: &str,
    got: &[Fingerprint],
    got_digest: u64,
    want: &[Fingerprint],
    want_digest: u64,
) {
    let avx2;
    let (want, want_digest) = if xlvin_testkit::has_avx512() {
        (want, want_digest)
    } else {
        avx2 = avx2_pins(what, got, got_digest);
        (avx2.0.as_slice(), avx2.1)
    };
    assert!(
        got == want && got_digest == want_digest,
        "{what}: the statistics changed; recorded now:\n{got:?}\ndigest {got_digest:#x}"
    );
}

const UPDATES_DEFAULT: &[Fingerprint] = &[
    (
        [4, 16, 96],
        [
            4553247309662628348,
            13794271305840721920,
            4610512678459277312,
            4604418291664945152,
            4557218155860066304,
            0,
            9221120237041090560,
            4603946804650704896,
            18446744073709551615,
        ],
    ),
    (
        [4, 16, 96],
        [
            4553247309662628348,
            13797106442206969856,
            4610351533970685952,
            4604416394900013056,
            4559913556002209792,
            0,
            9221120237041090560,
            4603527243791073280,
            18446744073709551615,
        ],
    ),
];
const UPDATES_DEFAULT_DIGEST: u64 = 0xbdadaa5019631071;

#[test]
fn two_default_updates_on_a_fixed_batch_give_the_recorded_statistics() {
    let inner = Device::flex();
    let device = inner.clone().autodiff();
    let data = batch(96).upload(&inner);
    let mut model = MlpActorCriticConfig::new(4, 2).with_seed(3).init(&device);
    let mut updater = PpoUpdater::new(PpoConfig::default());
    let mut rng = StdRng::seed_from_u64(2);
    let mut got = Vec::new();
    for u in 0..2 {
        let (m, stats) = updater.update(model, &data, 2.5e-4, u, &mut rng).unwrap();
        model = m;
        got.push(fingerprint(&stats));
    }
    let d = digest(&weight_bits(&model));
    assert_pinned(
        "default updates",
        &got,
        d,
        UPDATES_DEFAULT,
        UPDATES_DEFAULT_DIGEST,
    );
}

const UPDATES_KL_STOP: &[Fingerprint] = &[
    (
        [1, 3, 50],
        [
            4569063951553953530,
            4557795939556786176,
            4607491128522265941,
            4604416142033813504,
            4560619863731950933,
            0,
            9221120237041090560,
            4607490724437426176,
            18446744073709551615,
        ],
    ),
    (
        [1, 3, 50],
        [
            4569063951553953530,
            13802203461717415253,
            4606500206194720768,
            4604404941474933419,
            4567236814544306176,
            0,
            9221120237041090560,
            4606126582694674432,
            18446744073709551615,
        ],
    ),
];
const UPDATES_KL_STOP_DIGEST: u64 = 0xadcd96fc6cc696b0;

#[test]
fn an_update_stopped_by_target_kl_without_gradient_clipping_gives_the_recorded_statistics() {
    let inner = Device::flex();
    let device = inner.clone().autodiff();
    let data = batch(50).upload(&inner);
    let mut model = MlpActorCriticConfig::new(4, 2).with_seed(5).init(&device);
    let config = PpoConfig {
        target_kl: Some(1e-4),
        max_grad_norm: 0.0,
        clip_value_loss: false,
        num_minibatches: 3,
        update_epochs: 6,
        ..PpoConfig::default()
    };
    let mut updater = PpoUpdater::new(config);
    let mut rng = StdRng::seed_from_u64(7);
    let mut got = Vec::new();
    for u in 0..2 {
        let (m, stats) = updater.update(model, &data, 3e-3, u, &mut rng).unwrap();
        model = m;
        got.push(fingerprint(&stats));
    }
    let d = digest(&weight_bits(&model));
    assert_pinned(
        "target-kl updates",
        &got,
        d,
        UPDATES_KL_STOP,
        UPDATES_KL_STOP_DIGEST,
    );
}

const UPDATES_AUX: &[Fingerprint] = &[
    (
        [2, 8, 64],
        [
            4562254508917369340,
            4567160139714396160,
            4611729715424657408,
            4604416555424415744,
            4558595296321339392,
            0,
            9221120237041090560,
            4603116138648305664,
            4563808744521072640,
        ],
    ),
    (
        [2, 8, 64],
        [
            4562254508917369340,
            13799716002058993664,
            4611640243739688960,
            4604404447374737408,
            4566759252835696640,
            0,
            9221120237041090560,
            4603129025160806400,
            4568100589375848448,
        ],
    ),
];
const UPDATES_AUX_DIGEST: u64 = 0x50c5c16b3ceb372e;

#[test]
fn an_update_with_an_auxiliary_loss_gives_the_recorded_statistics() {
    let inner = Device::flex();
    let device = inner.clone().autodiff();
    let data = batch(64).upload(&inner);
    let mut model = WithAuxiliaryLoss {
        inner: MlpActorCriticConfig::new(4, 2).with_seed(11).init(&device),
    };
    let mut updater = PpoUpdater::new(PpoConfig {
        update_epochs: 2,
        ..PpoConfig::default()
    });
    let mut rng = StdRng::seed_from_u64(13);
    let mut got = Vec::new();
    for u in 0..2 {
        let (m, stats) = updater.update(model, &data, 1e-3, u, &mut rng).unwrap();
        model = m;
        got.push(fingerprint(&stats));
    }
    let d = digest(&weight_bits(&model.inner));
    assert_pinned(
        "auxiliary-loss updates",
        &got,
        d,
        UPDATES_AUX,
        UPDATES_AUX_DIGEST,
    );
}

fn corridors(n: usize, length: usize, limit: usize) -> Vec<Box<dyn Env + Send>> {
    (0..n).map(|_| Corridor::boxed(length, limit)).collect()
}

/// Runs `config` to the end on corridors; the fingerprints of all updates, the episode
/// returns and lengths, and the weight digest.
fn run(config: PpoConfig, lanes: usize, seed: u64) -> (Vec<Fingerprint>, Vec<(u64, usize)>, u64) {
    let device = Device::flex().autodiff();
    let model = MlpActorCriticConfig::new(2, 2)
        .with_hidden(vec![16])
        .with_seed(seed)
        .init(&device);
    let mut learner = Learner::new(model, corridors(lanes, 5, 8), config, seed, &device).unwrap();
    let (mut updates, mut episodes) = (Vec::new(), Vec::new());
    while !learner.is_finished() {
        let report = learner.iterate().unwrap();
        updates.extend(report.updates.iter().map(fingerprint));
        episodes.extend(
            report
                .episodes
                .iter()
                .map(|e| (e.r#return.to_bits(), e.length)),
        );
    }
    (updates, episodes, digest(&weight_bits(learner.model())))
}

const STEPS_UPDATES: &[Fingerprint] = &[
    (
        [3, 6, 24],
        [
            4553247309662628348,
            13791545579113458347,
            4608242717376380928,
            4604418207197254997,
            4537295016618011307,
            0,
            4594905847489264832,
            4610669658798118229,
            18446744073709551615,
        ],
    ),
    (
        [3, 6, 24],
        [
            4550280938708066982,
            13785815625304986965,
            4614171953372419413,
            4604416421206687744,
            4531513051471413248,
            0,
            4589364514761372304,
            4614901333308560725,
            18446744073709551615,
        ],
    ),
    (
        [3, 6, 24],
        [
            4545777339080696486,
            13780492296093608619,
            4607191801871903403,
            4604415450544078848,
            4521961960464799061,
            0,
            4593212480723455664,
            4610099030874827435,
            18446744073709551615,
        ],
    ),
];
const STEPS_EPISODES: &[(u64, usize)] = &[
    (4613937818241073152, 8),
    (4613937818241073152, 8),
    (4617315517961601024, 6),
    (4617315517961601024, 8),
    (4616189618054758400, 8),
    (4617315517961601024, 8),
    (4611686018427387904, 8),
    (4616189618054758400, 8),
];
const STEPS_DIGEST: u64 = 0xff81e6d414367add;

#[test]
fn a_step_regime_run_gives_the_recorded_statistics_and_episodes() {
    let config = PpoConfig {
        regime: Regime::Steps {
            num_envs: 2,
            num_steps: 12,
            total_steps: 72,
        },
        num_minibatches: 2,
        update_epochs: 3,
        target_kl: Some(0.02),
        ..PpoConfig::default()
    };
    let (updates, episodes, d) = run(config, 2, 21);
    assert_eq!(episodes, STEPS_EPISODES, "step-regime episodes changed");
    assert_pinned("step-regime run", &updates, d, STEPS_UPDATES, STEPS_DIGEST);
}

const EPISODES_UPDATES: &[Fingerprint] = &[
    (
        [4, 16, 24],
        [
            4576918229304087675,
            13809456731262025728,
            4608516333636681728,
            4604266627242917888,
            4580731002103529472,
            4599488769257635840,
            4587787927580079360,
            4605179371144085504,
            18446744073709551615,
        ],
    ),
    (
        [4, 16, 24],
        [
            4575957461383581969,
            13810270662461227008,
            4607402013498540032,
            4603348602679459840,
            4588470998101131264,
            4603617069273972736,
            4587787927580079360,
            4605445936141828096,
            18446744073709551615,
        ],
    ),
    (
        [4, 16, 24],
        [
            4574336165517728592,
            13810183296920846336,
            4605587911117635584,
            4602367821664485376,
            4585324506133823488,
            4598738170035568640,
            4587787927580079360,
            4607767237116297216,
            18446744073709551615,
        ],
    ),
    (
        [4, 16, 20],
        [
            4572414629676717179,
            13784368374513401856,
            4612256350892720128,
            4601759375659368448,
            4557195808071483392,
            0,
            4599731411010699232,
            4610167549382885376,
            18446744073709551615,
        ],
    ),
    (
        [4, 16, 20],
        [
            4569832565890358096,
            13806977619767328768,
            4610582217737895936,
            4603063806082416640,
            4569962124838699008,
            4582862980919590912,
            4599731411010699232,
            4609010927574974464,
            18446744073709551615,
        ],
    ),
    (
        [4, 16, 20],
        [
            4565328966262987597,
            13806162803804864512,
            4609623205764661248,
            4603912370287280128,
            4565739427883646976,
            0,
            4599731411010699232,
            4610552506764754944,
            18446744073709551615,
        ],
    ),
];
const EPISODES_EPISODES: &[(u64, usize)] = &[
    (4613937818241073152, 8),
    (4613937818241073152, 8),
    (4616189618054758400, 8),
    (4617315517961601024, 6),
    (4616189618054758400, 8),
    (4617315517961601024, 6),
];
const EPISODES_DIGEST: u64 = 0x8347372962092468;

#[test]
fn an_episode_regime_run_with_refreshed_old_policies_gives_the_recorded_statistics() {
    let config = PpoConfig {
        regime: Regime::Episodes {
            num_envs: 2,
            rollouts: 2,
            episodes_per_rollout: 3,
            ppo_updates: 3,
        },
        refresh_before_update: true,
        learning_rate: 1e-2,
        ..PpoConfig::default()
    };
    let (updates, episodes, d) = run(config, 2, 5);
    assert_eq!(
        episodes, EPISODES_EPISODES,
        "episode-regime episodes changed"
    );
    assert_pinned(
        "episode-regime run",
        &updates,
        d,
        EPISODES_UPDATES,
        EPISODES_DIGEST,
    );
}
