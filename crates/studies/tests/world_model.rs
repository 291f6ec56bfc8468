//! The world-model module (appendix G): probes against known maps, resuming against an
//! uninterrupted run, and the errors of bad input. The datasets are tiny synthetic files
//! (no emulator), so each test takes seconds.
#![cfg(feature = "atari")]

use std::path::{Path, PathBuf};

use xlvin_atari::dataset::{DatasetWriter, Record};
use xlvin_atari::{FreewayRam, RAM_SIZE};
use xlvin_studies::world_model::{
    EpochLog, FramePolicy, RunControl, WorldModelConfig, WorldModelKind, collapse, linear_probes,
    pretrain_world_model, probe_world_models, ram_targets, record_dataset,
    write_reconstruction_png,
};
use xlvin_testkit::{Lcg, scratch_dir};
use xlvin_trainer::BackendChoice;

const FREEWAY: &str = "FreewayNoFrameskip-v4";

/// A synthetic recording of `steps` steps of `id` (3 actions): one reset then steps, with
/// pseudo-random frames and the player's y in the RAM.
fn synthetic_dataset(path: &Path, id: &str, steps: usize) {
    let mut w = DatasetWriter::create(path, id).unwrap();
    let mut rng = Lcg::new(7);
    for t in 0..=steps {
        let record = if t == 0 {
            Record::reset()
        } else {
            Record::step(t % 3, 0.0, false, false)
        };
        let mut ram = [0u8; RAM_SIZE];
        ram[FreewayRam::PLAYER_Y] = (t * 7 % 200) as u8;
        let frame: Vec<u8> = (0..84 * 84).map(|_| (rng.unit() * 255.0) as u8).collect();
        w.push(&record, &ram, &frame).unwrap();
    }
    w.finish().unwrap();
}

fn tiny_config(kind: WorldModelKind, dataset: PathBuf, epochs: usize) -> WorldModelConfig {
    let mut c = WorldModelConfig::new(FREEWAY, kind, dataset, 12, 3);
    c.max_transitions = Some(6);
    c.epochs = epochs;
    c.latent = 4;
    c.transition_hidden = 8;
    c.batch_size = 3;
    c.learning_rate = 1e-3;
    c
}

fn quiet() -> RunControl {
    RunControl::default()
}

#[test]
fn probes_recover_a_linear_map_and_not_noise() {
    let (n, k) = (600, 5);
    let mut rng = Lcg::new(1);
    let latents: Vec<f64> = (0..n * k).map(|_| f64::from(rng.signed())).collect();
    let linear: Vec<f64> = latents
        .chunks(k)
        .map(|z| 1.0 + 2.0 * z[0] - 3.0 * z[3])
        .collect();
    let noise: Vec<f64> = (0..n).map(|_| f64::from(rng.signed())).collect();
    let scores = linear_probes(
        &latents,
        k,
        &[
            ("linear".into(), linear),
            ("noise".into(), noise),
            ("constant".into(), vec![2.0; n]),
        ],
        0.8,
    )
    .unwrap();
    assert!(scores[0].r_squared.unwrap() > 0.999, "{scores:?}");
    assert!(scores[1].r_squared.unwrap().abs() < 0.1, "{scores:?}");
    assert!(scores[2].r_squared.is_none() && scores[2].note.is_some());
    assert!(linear_probes(&latents, k, &[("x".into(), vec![0.0; n])], 1.0).is_err());
}

#[test]
fn collapse_counts_dimensions_by_their_variance() {
    // Dimension 0: values +-1 (variance 1); 1: +-0.05 (0.0025, below 1e-2 of the max); 2: constant.
    let latents: Vec<f64> = (0..100)
        .flat_map(|i| {
            let s = if i % 2 == 0 { 1.0 } else { -1.0 };
            [s, 0.05 * s, 3.0]
        })
        .collect();
    let c = collapse(&latents, 3).unwrap();
    assert!((c.variance[0] - 1.0).abs() < 1e-12 && (c.variance[1] - 0.0025).abs() < 1e-12);
    assert!(c.variance[2] < 1e-20);
    assert_eq!((c.active, c.active_absolute), (1, 1));
    assert!(collapse(&latents, 0).is_err());
}

fn read_log(dir: &Path) -> Vec<EpochLog> {
    std::fs::read_to_string(dir.join("log.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn resuming_after_an_epoch_gives_the_uninterrupted_log() {
    let device = BackendChoice::Cpu.train_device().unwrap();
    let dir = scratch_dir("world-model-resume");
    let data = dir.join("data.frames");
    synthetic_dataset(&data, FREEWAY, 12);
    for kind in [WorldModelKind::Transe, WorldModelKind::Vae] {
        let whole = dir.join(format!("{}-whole", kind.as_str()));
        let split = dir.join(format!("{}-split", kind.as_str()));
        let full = pretrain_world_model(
            &tiny_config(kind, data.clone(), 2),
            &whole,
            quiet(),
            &device,
        )
        .unwrap();
        pretrain_world_model(
            &tiny_config(kind, data.clone(), 1),
            &split,
            quiet(),
            &device,
        )
        .unwrap();
        let resumed = pretrain_world_model(
            &tiny_config(kind, data.clone(), 2),
            &split,
            RunControl {
                resume: true,
                ..quiet()
            },
            &device,
        )
        .unwrap();
        assert_eq!(resumed.epochs_run_now, 1);
        assert_eq!(full.log, resumed.log, "{kind:?}");
        assert_eq!(read_log(&whole), read_log(&split));
        assert_eq!(full.log.len(), 2);
        assert_eq!(full.transitions, 6);
        assert_eq!(kind == WorldModelKind::Vae, full.log[0].kl.is_some());
        // A finished run is not overwritten without --overwrite.
        let err = pretrain_world_model(
            &tiny_config(kind, data.clone(), 2),
            &whole,
            quiet(),
            &device,
        )
        .unwrap_err();
        assert!(err.to_string().contains("--overwrite"), "{err}");
    }
    // The probe on the trained models and the random network; the VAE's PNG.
    let png = dir.join("fig10.png");
    let probe = probe_world_models(
        &data,
        &[dir.join("vae-whole"), dir.join("transe-whole")],
        &[],
        0,
        Some(&png),
        3,
        &BackendChoice::Cpu.device().unwrap(),
    )
    .unwrap();
    let kinds: Vec<&str> = probe
        .representations
        .iter()
        .map(|r| r.kind.as_str())
        .collect();
    assert_eq!(kinds, ["vae", "transe", "random"]);
    assert_eq!(probe.representations[0].probes.len(), 12);
    assert_eq!((probe.records, probe.train_records), (13, 10));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_input_gets_clear_errors() {
    let device = BackendChoice::Cpu.train_device().unwrap();
    let dir = scratch_dir("world-model-errors");
    let pong = dir.join("pong.frames");
    synthetic_dataset(&pong, "PongNoFrameskip-v4", 12);
    // A game without a RAM annotation.
    let mut c = tiny_config(WorldModelKind::Vae, pong.clone(), 1);
    c.env = "PongNoFrameskip-v4".into();
    let err = pretrain_world_model(&c, &dir.join("a"), quiet(), &device).unwrap_err();
    assert!(format!("{err:#}").contains("RAM annotation"), "{err:#}");
    // A dataset file of another game.
    let c = tiny_config(WorldModelKind::Transe, pong.clone(), 1);
    let err = pretrain_world_model(&c, &dir.join("b"), quiet(), &device).unwrap_err();
    assert!(format!("{err:#}").contains("PongNoFrameskip-v4"), "{err:#}");
    let err = probe_world_models(&pong, &[], &[], 0, None, 1, &device).unwrap_err();
    assert!(format!("{err:#}").contains("RAM annotation"), "{err:#}");
    // Latent width 0.
    let mut c = tiny_config(WorldModelKind::Vae, pong.clone(), 1);
    c.latent = 0;
    let err = pretrain_world_model(&c, &dir.join("c"), quiet(), &device).unwrap_err();
    assert!(err.to_string().contains("latent width"), "{err}");
    // A dataset of another length than the run's steps.
    let free = dir.join("freeway.frames");
    synthetic_dataset(&free, FREEWAY, 5);
    let err = pretrain_world_model(
        &tiny_config(WorldModelKind::Transe, free, 1),
        &dir.join("d"),
        quiet(),
        &device,
    )
    .unwrap_err();
    assert!(format!("{err:#}").contains("5 steps"), "{err:#}");
    // --resume without a run.
    let err = pretrain_world_model(
        &tiny_config(WorldModelKind::Transe, pong, 1),
        &dir.join("e"),
        RunControl {
            resume: true,
            ..quiet()
        },
        &device,
    )
    .unwrap_err();
    assert!(err.to_string().contains("no run"), "{err}");
    // The PNG writer refuses frames of the wrong size.
    assert!(write_reconstruction_png(&[vec![0; 3]], &[vec![0; 3]], &dir.join("x.png")).is_err());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn ram_targets_decode_freeway() {
    let dir = scratch_dir("world-model-ram");
    let path = dir.join("d.frames");
    synthetic_dataset(&path, FREEWAY, 4);
    let data = xlvin_atari::dataset::FrameDataset::read(&path, FREEWAY).unwrap();
    let t = ram_targets(&data);
    assert_eq!(t.len(), 12);
    assert_eq!(t[0].0, "player_y");
    assert_eq!(t[0].1, vec![0.0, 7.0, 14.0, 21.0, 28.0]);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_trained_agents_encoder_is_probed_beside_the_random_network() {
    use xlvin_trainer::{ExperimentConfig, RunOptions, run_experiment};
    let dir = scratch_dir("world-model-agent");
    // A few seconds of ppo-latent on Freeway (games cut at 200 frames, 256 steps).
    let cfg = ExperimentConfig::from_toml_str(
        "env = \"FreewayNoFrameskip-v4\"\nagent = \"ppo-latent\"\nseeds = [3]\n\
         [model]\nlatent = 16\n[atari]\nmax_episode_frames = 200\n\
         [ppo]\nupdate_epochs = 1\nnum_minibatches = 2\n\
         [ppo.regime]\nkind = \"steps\"\nnum_envs = 2\nnum_steps = 32\ntotal_steps = 128\n\
         [eval]\nepisodes = 2\nlanes = 2\nsampled = false\n",
        &[],
    )
    .unwrap();
    let summary = run_experiment(
        &cfg,
        &RunOptions {
            out_dir: dir.join("runs"),
            progress: false,
            ..RunOptions::default()
        },
    )
    .unwrap();
    let run = PathBuf::from(&summary.runs[0].run_dir);
    let data = dir.join("d.frames");
    synthetic_dataset(&data, FREEWAY, 12);
    let device = BackendChoice::Cpu.device().unwrap();
    let probe =
        probe_world_models(&data, &[], std::slice::from_ref(&run), 0, None, 1, &device).unwrap();
    let kinds: Vec<&str> = probe
        .representations
        .iter()
        .map(|r| r.kind.as_str())
        .collect();
    assert_eq!(kinds, ["ppo-latent (trained)", "random"]);
    assert_eq!(probe.representations[0].latent, 16);
    assert_eq!(probe.representations[0].probes.len(), 12);
    // The trained policy plays a dataset: every step recorded, the file reread with its
    // RAM, and kept (not re-recorded) when asked again.
    let played = dir.join("played.frames");
    let policy = FramePolicy::Trained(run.clone());
    let d = record_dataset(FREEWAY, 40, 1, &policy, &played, &device).unwrap();
    assert_eq!(d.transitions().count(), 40);
    assert_eq!(d.len(), 41);
    let modified = std::fs::metadata(&played).unwrap().modified().unwrap();
    record_dataset(FREEWAY, 40, 1, &policy, &played, &device).unwrap();
    assert_eq!(
        std::fs::metadata(&played).unwrap().modified().unwrap(),
        modified
    );
    let err = record_dataset(FREEWAY, 41, 1, &policy, &played, &device).unwrap_err();
    assert!(format!("{err:#}").contains("40 steps"), "{err:#}");
    // A directory that is no run.
    let err = probe_world_models(&data, &[], std::slice::from_ref(&dir), 0, None, 1, &device)
        .unwrap_err();
    assert!(
        format!("{err:#}").contains("is not a run directory"),
        "{err:#}"
    );
    let _ = std::fs::remove_dir_all(dir);
}
