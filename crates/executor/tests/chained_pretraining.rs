//! The authors' chained pretraining (`PretrainConfig::chained_steps`): its loss falls, it
//! is deterministic, and its outputs chain as their code does.
//!
//! In their own binary, one at a time (a lock): pretraining seeds burn's generator of the
//! device right before building the model, so a test initialising a module on the same
//! device at the same moment would change the weights it draws.

use std::sync::Mutex;

use burn::tensor::{Device, Tensor, TensorData};
use xlvin_executor::{
    Aggregation, ExecutorModelConfig, PretrainConfig, ProcessorConfig, ViDataset, pretrain,
};

/// Held by every test that draws weights from the device's generator.
static DEVICE_RNG: Mutex<()> = Mutex::new(());
use xlvin_graph::{GraphKind, RandomDeterministic};

/// The authors' recipe in small: sum, linear messages, no LayerNorm, 2 chained steps.
fn chained(steps: usize) -> PretrainConfig {
    PretrainConfig {
        graphs: GraphKind::Random(RandomDeterministic {
            num_states: 6,
            num_actions: 3,
        }),
        train_graphs: 12,
        val_graphs: 3,
        epochs: 6,
        batch_size: 8,
        lr: 5e-3,
        lr_final: None,
        max_vi_steps: 40,
        seed: 5,
        model: ExecutorModelConfig::new(ProcessorConfig {
            latent: 8,
            aggregation: Aggregation::Sum,
            message_relu: false,
            layer_norm: false,
            ..Default::default()
        }),
        eval: Vec::new(),
        chained_steps: steps,
        ..Default::default()
    }
}

#[test]
fn chained_pretraining_lowers_its_loss_and_is_deterministic() {
    let _lock = DEVICE_RNG.lock().unwrap_or_else(|e| e.into_inner());
    let device = Device::flex();
    let (_, m) = pretrain(&chained(2), &device, |_| {}).unwrap();
    let first = m.epochs.first().unwrap();
    let last = m.epochs.last().unwrap();
    assert!(
        last.train_loss < 0.5 * first.train_loss,
        "{} -> {}",
        first.train_loss,
        last.train_loss
    );
    assert!(last.val_loss < first.val_loss);
    let (_, again) = pretrain(&chained(2), &device, |_| {}).unwrap();
    assert_eq!(
        again.epochs.last().unwrap().train_loss.to_bits(),
        last.train_loss.to_bits()
    );
    // A different objective from the one-step loss on the same data and weights.
    let (_, one) = pretrain(&chained(1), &device, |_| {}).unwrap();
    assert_ne!(one.epochs[0].train_loss, first.train_loss);
}

#[test]
fn chained_steps_are_validated() {
    let zero = PretrainConfig {
        chained_steps: 0,
        ..chained(1)
    };
    assert_eq!(
        zero.validate().unwrap_err().to_string(),
        "invalid pretraining config: chained_steps = 0 must be at least 1"
    );
    let mut both = chained(2);
    both.model.processor_steps = 2;
    assert!(
        both.validate()
            .unwrap_err()
            .to_string()
            .contains("processor_steps")
    );
    // Missing from a file: the one-step loss of today's configs.
    let cfg: PretrainConfig = toml::from_str("epochs = 1").unwrap();
    assert_eq!(cfg.chained_steps, 1);
    let cfg: PretrainConfig = toml::from_str("chained_steps = 2").unwrap();
    assert_eq!(cfg.chained_steps, 2);
}

#[test]
fn the_first_chained_output_is_the_one_step_forward_and_later_ones_chain() {
    let _lock = DEVICE_RNG.lock().unwrap_or_else(|e| e.into_inner());
    let device = Device::flex();
    let cfg = chained(3);
    let model = cfg.model.init(&device);
    let data = ViDataset::generate(
        &cfg.graphs,
        2,
        &cfg.vi(),
        &mut <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(cfg.seed),
    )
    .unwrap();
    let (gb, v, _) = data.batch(&[(0, 1), (1, 0)]).unwrap();
    let bt = gb.to_tensors(&device);
    let v = Tensor::<1>::from_data(TensorData::new(v, [gb.num_states]), &device);
    let outs = model.forward_chained(&bt, v.clone(), 3);
    assert_eq!(outs.len(), 3);
    let one = model
        .forward(&bt, v.clone())
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    assert_eq!(
        outs[0].clone().into_data().try_to_vec::<f32>().unwrap(),
        one
    );
    // Step 2 by hand: x = max_a P(enc) broadcast + enc, then P, max, decode.
    let (n, a, k) = (gb.num_states, gb.num_actions, cfg.model.processor.latent);
    let v_sa = v.reshape([n, 1]).expand([n, a]).reshape([n * a, 1]);
    let enc = model
        .encoder
        .forward(Tensor::cat(vec![v_sa, bt.rewards.clone()], 1));
    let step = |x: Tensor<2>| {
        let s = x
            .clone()
            .select(0, bt.senders.clone())
            .reshape([n * a, bt.fan_in, k]);
        let y = model
            .processor
            .step(x, s, bt.edges.clone(), bt.mask.clone());
        y.reshape([n, a, k]).max_dim(1).reshape([n, k])
    };
    let h1 = step(enc.clone());
    let x2 = h1.reshape([n, 1, k]).expand([n, a, k]).reshape([n * a, k]) + enc;
    let want = model
        .decoder
        .forward(step(x2))
        .reshape([n])
        .into_data()
        .try_to_vec::<f32>()
        .unwrap();
    let got = outs[1].clone().into_data().try_to_vec::<f32>().unwrap();
    let diff = got
        .iter()
        .zip(&want)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f32::max);
    assert!(diff < 1e-6, "{diff}");
}
