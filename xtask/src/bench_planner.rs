//! `cargo xtask bench-planner [--backend B] [--threads N] [--pytorch PYTHON] [--only KEY..]
//! [--out FILE] [--json]`: the planner alone (tree expansion + executor + heads, from
//! latents) at the paper's shapes and batch, forward and forward + backward + Adam step, in
//! ms per call, keyed as the PyTorch reference script `xtask/reference/planner_torch.py`
//! keys them (`cartpole_K2_fwd`, ...).
//!
//! With `--pytorch PYTHON` the script runs first, with the same thread count, and the
//! report gives per key the ratio ours / PyTorch and their geometric mean. Every key also
//! gets its multiply-add count and the fraction of the backend's measured matrix-product
//! throughput it reaches. The measurements are `xlvin_agent::bench`; this command parses,
//! runs the script and prints.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{Context, bail};
use serde::Serialize;
use xlvin_agent::bench::{self, Mode, PAPER_SHAPES};
use xlvin_trainer::BackendChoice;

use crate::util::{print_json_line, run_reference_script};

/// Arguments of `bench-planner`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Backend: `cpu`, `flex`, `ndarray` or `wgpu`.
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
    /// CPU threads of the PyTorch reference (`set_num_threads`). Our CPU backend runs on
    /// one thread (Flex is built without rayon), so only 1 compares like with like.
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// Also run the PyTorch reference with this Python (which must have `torch`).
    #[arg(long)]
    pub pytorch: Option<String>,
    /// Time only these keys' shapes and depths (e.g. `maze_K4`); default all.
    #[arg(long, num_args = 1..)]
    pub only: Vec<String>,
    /// Also write the JSON result to this file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON object as the last stdout line.
    #[arg(long)]
    pub json: bool,
}

/// One key's measurement.
#[derive(Debug, Serialize)]
struct Entry {
    ms: f64,
    macs: u64,
    /// Multiply-adds per second over the backend's measured matmul throughput.
    peak_fraction: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pytorch_ms: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    ratio: Option<f64>,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.threads == 0 {
        bail!("--threads must be at least 1");
    }
    let known: Vec<String> = PAPER_SHAPES
        .iter()
        .flat_map(|s| s.depths.iter().map(move |d| format!("{}_K{d}", s.name)))
        .collect();
    if let Some(bad) = args.only.iter().find(|o| !known.contains(o)) {
        bail!(
            "--only {bad:?} is not a shape of the bench (known: {})",
            known.join(", ")
        );
    }
    let device = args.backend.device()?;
    let selected = |name: &str, depth: usize| {
        args.only.is_empty() || args.only.iter().any(|o| o == &format!("{name}_K{depth}"))
    };
    let pytorch = match &args.pytorch {
        Some(python) => {
            let (mut keys, _) = run_reference_script(python, "planner_torch.py", args.threads)?;
            keys.retain(|k, _| k.contains("_K"));
            Some(keys)
        }
        None => None,
    };
    // The dominant product of the largest shape: the transition's [H, H] layer.
    let gmacs = bench::matmul_throughput(16_384, 128, &device) / 1e9;
    eprintln!(
        "bench-planner: backend {} = {} (one thread), matmul [16384,128]x[128,128] {gmacs:.1} GMAC/s",
        args.backend,
        args.backend.resolve(),
    );
    let mut results: BTreeMap<String, Entry> = BTreeMap::new();
    let mut order = Vec::new();
    for shape in &PAPER_SHAPES {
        for &depth in shape.depths {
            if !selected(shape.name, depth) {
                continue;
            }
            let macs = bench::planner_macs(shape, depth, bench::BATCH);
            for mode in Mode::ALL {
                let key = bench::key(shape, depth, mode);
                let ms = bench::time_planner(shape, depth, mode, &device)?;
                let macs = match mode {
                    Mode::Forward => macs.forward,
                    Mode::ForwardBackward => macs.forward_backward,
                };
                let pytorch_ms = pytorch.as_ref().and_then(|p| p.get(&key).copied());
                let entry = Entry {
                    ms,
                    macs,
                    peak_fraction: macs as f64 / (ms * 1e-3) / (gmacs * 1e9),
                    pytorch_ms,
                    ratio: pytorch_ms.map(|p| ms / p),
                };
                println!(
                    "{key:<20} {ms:>10.3} ms  {:>8.3} GMAC  {:>5.1}% of matmul{}",
                    macs as f64 / 1e9,
                    100.0 * entry.peak_fraction,
                    match (entry.pytorch_ms, entry.ratio) {
                        (Some(p), Some(r)) => format!("  PyTorch {p:.3} ms  ratio {r:.3}"),
                        _ => String::new(),
                    }
                );
                order.push(key.clone());
                results.insert(key, entry);
            }
        }
    }
    // Projected planner hours per million PPO transitions, per shape and depth.
    let mut projections = BTreeMap::new();
    for shape in &PAPER_SHAPES {
        for &depth in shape.depths {
            let fwd = results.get(&bench::key(shape, depth, Mode::Forward));
            let bwd = results.get(&bench::key(shape, depth, Mode::ForwardBackward));
            if let (Some(fwd), Some(bwd)) = (fwd, bwd) {
                let hours = bench::projected_hours_per_million(fwd.ms, bwd.ms);
                println!(
                    "{}_K{depth}: {hours:.2} planner hours per million PPO transitions ({} epochs)",
                    shape.name,
                    bench::PROJECTION_EPOCHS
                );
                projections.insert(format!("{}_K{depth}", shape.name), hours);
            }
        }
    }
    let ratios: Vec<f64> = order.iter().filter_map(|k| results[k].ratio).collect();
    let geomean = (!ratios.is_empty())
        .then(|| (ratios.iter().map(|r| r.ln()).sum::<f64>() / ratios.len() as f64).exp());
    if let Some(g) = geomean {
        println!(
            "geometric mean of ours / PyTorch over {} keys: {g:.3}",
            ratios.len()
        );
    }
    let mut json = serde_json::Map::new();
    json.insert("backend".into(), args.backend.resolve().as_str().into());
    json.insert("threads".into(), 1.into());
    json.insert("pytorch_threads".into(), args.threads.into());
    json.insert("batch".into(), bench::BATCH.into());
    json.insert("matmul_gmacs_per_s".into(), gmacs.into());
    for key in &order {
        json.insert(key.clone(), results[key].ms.into());
    }
    json.insert("detail".into(), serde_json::to_value(&results)?);
    json.insert(
        "planner_hours_per_million_transitions".into(),
        serde_json::to_value(&projections)?,
    );
    if let Some(g) = geomean {
        json.insert("geomean_ratio_vs_pytorch".into(), g.into());
    }
    if let Some(p) = &pytorch {
        json.insert("pytorch".into(), serde_json::to_value(p)?);
    }
    let json = serde_json::Value::Object(json);
    if let Some(out) = &args.out {
        std::fs::write(out, serde_json::to_string_pretty(&json)?)
            .with_context(|| format!("writing {}", out.display()))?;
    }
    if args.json {
        print_json_line(&json)?;
    }
    Ok(())
}
