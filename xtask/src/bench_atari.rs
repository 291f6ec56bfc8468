//! `cargo xtask bench-atari [--threads N..] [--pytorch PYTHON] [--out FILE] [--json]`: the
//! Atari learner, PPO's Nature CNN and XLVIN-R on the same trunk, timed at each thread
//! count (default 1 and 2), keyed as the PyTorch reference script
//! `xtask/reference/atari_ppo_torch.py` keys them: `rollout_fwd_b8_t<N>`,
//! `update_b256_t<N>`, `learner_steps_per_s_t<N>`, and the same with an `xlvin_` prefix.
//!
//! With `--pytorch PYTHON` the script runs first at each thread count and the report gives
//! per key PyTorch's time and the ratio ours / PyTorch (under 1: ours is faster; for the
//! steps per second over 1). Every key also gets its multiply-add count and the fraction
//! of the machine's measured matrix-product rate (one thread, Flex) it reaches. The
//! measurements are `xlvin_agent::bench_atari`; this command parses, runs the script and
//! prints.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{Context, bail};
use serde::Serialize;
use xlvin_agent::bench;
use xlvin_agent::bench_atari::{self, AtariLearner};
use xlvin_trainer::BackendChoice;

use crate::util::{parse_threads, print_json_line, run_reference_script};

/// Arguments of `bench-atari`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Thread counts to time (ours: `xlvin_kernels::threads`; PyTorch: `set_num_threads`).
    #[arg(long, num_args = 1.., default_values_t = [1, 2], value_parser = parse_threads)]
    pub threads: Vec<usize>,
    /// Also run the PyTorch reference with this Python (which must have `torch`).
    #[arg(long)]
    pub pytorch: Option<String>,
    /// Backend: `cpu`, `flex`, `ndarray` or `wgpu` (the fused layers run on Flex only).
    #[arg(long, default_value = "cpu")]
    pub backend: BackendChoice,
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
    value: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    macs: Option<u64>,
    /// Multiply-adds per second over the measured one-thread matmul rate.
    #[serde(skip_serializing_if = "Option::is_none")]
    peak_fraction: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pytorch: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    ratio: Option<f64>,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    if args.threads.is_empty() {
        bail!("--threads needs at least one thread count");
    }
    let device = args.backend.device()?;
    xlvin_kernels::threads::set_threads(1)?;
    // The trunk's dominant product: the 3136 -> 512 layer on a minibatch.
    let gmacs = bench::matmul_throughput(256, 3136, &device) / 1e9;
    eprintln!(
        "bench-atari: backend {} = {}, matmul [256,3136]x[3136,3136] {gmacs:.1} GMAC/s on one thread",
        args.backend,
        args.backend.resolve(),
    );
    let mut results: BTreeMap<String, Entry> = BTreeMap::new();
    let mut pytorch_version = None;
    for &threads in &args.threads {
        let pytorch = match &args.pytorch {
            Some(python) => {
                let (keys, version) = run_reference_script(python, "atari_ppo_torch.py", threads)?;
                pytorch_version = version.or(pytorch_version);
                Some(keys)
            }
            None => None,
        };
        xlvin_kernels::threads::set_threads(threads)?;
        for learner in AtariLearner::ALL {
            let t = bench_atari::time_atari(learner, &device)
                .with_context(|| format!("timing {learner:?} on {threads} threads"))?;
            let macs = bench_atari::macs(learner);
            let p = learner.prefix();
            let keyed = [
                (
                    format!("{p}rollout_fwd_b8_t{threads}"),
                    t.rollout_fwd_b8_ms,
                    Some(macs.rollout_fwd_b8),
                ),
                (
                    format!("{p}update_b256_t{threads}"),
                    t.update_b256_ms,
                    Some(macs.update_b256),
                ),
                (
                    format!("{p}learner_steps_per_s_t{threads}"),
                    t.learner_steps_per_s,
                    None,
                ),
            ];
            for (key, value, macs) in keyed {
                let pytorch = pytorch.as_ref().and_then(|p| p.get(&key).copied());
                let peak_fraction = macs.map(|m| m as f64 / (value * 1e-3) / (gmacs * 1e9));
                let entry = Entry {
                    value,
                    macs,
                    peak_fraction,
                    pytorch,
                    ratio: pytorch.map(|p| value / p),
                };
                let unit = if macs.is_some() { "ms" } else { "steps/s" };
                println!(
                    "{key:<32} {value:>10.2} {unit:<7}{}{}",
                    match (macs, peak_fraction) {
                        (Some(m), Some(f)) => format!(
                            "  {:>7.3} GMAC  {:>5.1}% of one thread's matmul",
                            m as f64 / 1e9,
                            100.0 * f
                        ),
                        _ => String::new(),
                    },
                    match (entry.pytorch, entry.ratio) {
                        (Some(p), Some(r)) => format!("  PyTorch {p:.2}  ours/PyTorch {r:.3}"),
                        _ => String::new(),
                    }
                );
                results.insert(key, entry);
            }
        }
    }
    xlvin_kernels::threads::set_threads(1)?;
    let mut json = serde_json::Map::new();
    json.insert("backend".into(), args.backend.resolve().as_str().into());
    json.insert("threads".into(), serde_json::to_value(&args.threads)?);
    json.insert("matmul_gmacs_per_s_t1".into(), gmacs.into());
    json.insert("actions".into(), bench_atari::ACTIONS.into());
    json.insert("xlvin_depth".into(), bench_atari::XLVIN_DEPTH.into());
    for (key, entry) in &results {
        json.insert(key.clone(), entry.value.into());
    }
    json.insert("detail".into(), serde_json::to_value(&results)?);
    if let Some(v) = pytorch_version {
        json.insert("pytorch_torch_version".into(), v.into());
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
