//! A tiny pretraining pinned to the exact numbers the code produced before pretraining was
//! split into modules (issue 11): the same config must give bit-identical losses,
//! evaluations, held-out graphs, `eval-executor` report and `pretrain-executor` summary.
//!
//! The fixtures in `tests/data/pinned-*` were written by the original code on the Flex
//! backend (x86-64), and re-written when Flex's SIMD kernels and gemm's AVX-512 kernels
//! were turned on (issue 17: the last bits of the losses moved, ~1e-10). gemm picks its
//! kernels at run time, so a CPU without AVX-512 computes other last bits: those machines
//! (AVX2 + FMA) have their own fixtures, `pinned-*.avx2.*`, written by this code on such a
//! machine (an AMD EPYC) and pinning it from then on; the AVX-512 set is the one that
//! links back to the original code. The held-out graphs do not depend on the kernels and
//! have one fixture. A deliberate change of the numbers (a new recipe, another seed
//! derivation) regenerates them: `XLVIN_WRITE_PINNED=1 cargo test --workspace --test
//! pinned_pretraining` on each kind of machine, and the diff shows what moved.

use burn::tensor::Device;
use std::path::{Path, PathBuf};
use xlvin_executor::{
    EvalSet, ExecutorModelConfig, PretrainConfig, PretrainSummary, ProcessorConfig, ViDataset,
    evaluate, evaluate_graph_file, pretrain,
};
use xlvin_graph::{ErdosRenyi, GraphFamily, GraphFile, GraphKind, RandomDeterministic};

fn tiny() -> PretrainConfig {
    PretrainConfig {
        graphs: GraphKind::Random(RandomDeterministic {
            num_states: 6,
            num_actions: 2,
        }),
        train_graphs: 8,
        val_graphs: 3,
        epochs: 2,
        batch_size: 8,
        lr: 3e-3,
        lr_final: Some(1e-4),
        max_vi_steps: 30,
        seed: 3,
        model: ExecutorModelConfig::new(ProcessorConfig {
            latent: 8,
            layer_norm: false,
            ..Default::default()
        }),
        eval: vec![EvalSet {
            name: "er-5".into(),
            graphs: GraphKind::ErdosRenyi(ErdosRenyi {
                num_states: 5,
                num_actions: 2,
                ..Default::default()
            }),
            count: 2,
        }],
        ..Default::default()
    }
}

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// The fixture set of this CPU's matrix kernels: `""` with AVX-512 (gemm's `x86-v4`
/// kernels), `".avx2"` on other x86-64 CPUs, `".other"` elsewhere (no fixtures yet).
fn kernels() -> &'static str {
    if xlvin_testkit::has_avx512() {
        ""
    } else if cfg!(target_arch = "x86_64") {
        ".avx2"
    } else {
        ".other"
    }
}

/// `name` with this CPU's kernel set before its extension (`pinned-metrics.avx2.json`).
fn for_kernels(name: &str) -> String {
    match name.rsplit_once('.') {
        Some((stem, ext)) => format!("{stem}{}.{ext}", kernels()),
        None => format!("{name}{}", kernels()),
    }
}

/// Compares `got` with the fixture `name` (or rewrites it under `XLVIN_WRITE_PINNED`).
fn check(name: &str, got: &str) {
    let path = fixture(name);
    if std::env::var_os("XLVIN_WRITE_PINNED").is_some() {
        std::fs::write(&path, got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path).unwrap();
    assert!(got == want, "{name} changed:\n got {got}\nwant {want}");
}

#[test]
fn tiny_pretraining_reproduces_the_pinned_numbers_bit_for_bit() {
    let cfg = tiny();
    let (model, mut m) = pretrain(&cfg, &Device::flex(), |_| {}).unwrap();
    m.train_seconds = 0.0;
    for e in &mut m.epochs {
        e.elapsed_s = 0.0;
    }
    // The headline: the last epoch's losses, exactly (computed by the original code, on
    // AVX-512; the AVX2 fixture below holds its own).
    let last = m.epochs.last().unwrap();
    if kernels().is_empty() {
        assert_eq!(last.train_loss.to_bits(), 0.10526207399864991f64.to_bits());
        assert_eq!(last.val_loss.to_bits(), 0.17740325835914175f64.to_bits());
    }
    check(
        &for_kernels("pinned-metrics.json"),
        &(serde_json::to_string_pretty(&m).unwrap() + "\n"),
    );

    // `pretrain-executor --json` and its per-set lines.
    let summary = PretrainSummary::new(Path::new("runs/tiny"), "cpu", GraphFamily::Random, &m);
    check(
        &for_kernels("pinned-summary.json"),
        &(serde_json::to_string(&summary).unwrap() + "\n"),
    );
    let lines: String = m.eval.iter().map(|r| format!("{r}\n")).collect();
    check(&for_kernels("pinned-report-lines.txt"), &lines);

    // `--dump`: the held-out graphs are those pretraining validated on: evaluating the
    // final model on them reproduces the held-out report exactly.
    let held_out = cfg.held_out_graphs().unwrap();
    let dump = GraphFile::from_mdps(cfg.gamma, &held_out);
    check(
        "pinned-held-out.json",
        &(serde_json::to_string(&dump).unwrap() + "\n"),
    );
    let data = ViDataset::from_graphs(held_out, &cfg.vi()).unwrap();
    let again = evaluate(&model, &data, &m.eval[0].name, cfg.horizon_factor).unwrap();
    assert_eq!(again, m.eval[0]);
    assert_eq!(
        data.graphs.len(),
        cfg.val_graphs,
        "the dump holds val_graphs graphs"
    );

    // `eval-executor --json` on the dumped file, T = 7.
    let (gamma, graphs) = GraphFile::read(&fixture("pinned-held-out.json")).unwrap();
    let report = evaluate_graph_file(&model, gamma, &graphs, 7).unwrap();
    check(
        &for_kernels("pinned-eval-executor.json"),
        &(serde_json::to_string(&report).unwrap() + "\n"),
    );
}
