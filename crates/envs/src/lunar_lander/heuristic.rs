//! Gymnasium's hand-written controller for LunarLander (`heuristic(env, s)` in
//! `gymnasium/envs/box2d/lunar_lander.py`), and a runner that scores it over seeds.
//!
//! The controller steers the angle towards the pad (`angle_targ = 0.5 x + vx`, clipped to
//! ±0.4 rad), holds a hover height proportional to the horizontal offset
//! (`hover_targ = 0.55 |x|`), and once a leg touches only brakes the fall. Gymnasium's
//! own statistics over seeds 0..99 (`lunarlander_heuristic.json` of the Gymnasium
//! reference set, gymnasium 1.4.0 with pybox2d 2.3.10; a trimmed copy is
//! `crates/envs/tests/fixtures/lunar_heuristic.json`): discrete mean 252.8, std 78.5, 91%
//! of episodes ≥ 200; continuous 280.3, 48.4, 99%. Ours on the same seeds: discrete
//! 251.3, 80.4, 90%; continuous 280.5, 47.3, 99% (87 and 99 of the 100 returns within 1.0
//! of Gymnasium's, seed by seed).
//!
//! [`HeuristicReport`] is the full record of a run (what `cargo xtask lunar-heuristic
//! --out DIR` writes), with an SVG bar chart of the returns.

use std::fmt::Write as _;

use crate::core::{Action, Env, EnvError};

use super::{LunarLander, LunarLanderConfig};

/// The heuristic's action for observation `s`: a discrete action in `0..4`, or the
/// continuous `[main, lateral]` in `[-1, 1]²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HeuristicAction {
    /// 0 no-op, 1 left engine, 2 main engine, 3 right engine.
    Discrete(usize),
    /// Main and lateral throttle.
    Continuous([f32; 2]),
}

/// Gymnasium's `heuristic(env, s)`; `continuous` selects the action kind (`env.continuous`).
///
/// The arithmetic is float32, as numpy 2 does it on the float32 observation (Python
/// floats are "weak" scalars under NEP 50, so `s[0] * 0.5` stays float32).
pub fn heuristic(s: &[f32; 8], continuous: bool) -> HeuristicAction {
    let mut angle_targ = s[0] * 0.5 + s[2] * 1.0; // angle should point towards center
    angle_targ = angle_targ.clamp(-0.4, 0.4); // more than 0.4 radians (22 degrees) is bad
    let hover_targ = 0.55 * s[0].abs(); // target y proportional to horizontal offset

    let mut angle_todo = (angle_targ - s[4]) * 0.5 - s[5] * 1.0;
    let mut hover_todo = (hover_targ - s[1]) * 0.5 - s[3] * 0.5;

    if s[6] != 0.0 || s[7] != 0.0 {
        // legs have contact: only reduce the fall speed
        angle_todo = 0.0;
        hover_todo = -s[3] * 0.5;
    }

    if continuous {
        let a = [hover_todo * 20.0 - 1.0, -angle_todo * 20.0];
        HeuristicAction::Continuous([a[0].clamp(-1.0, 1.0), a[1].clamp(-1.0, 1.0)])
    } else {
        let a = if hover_todo > angle_todo.abs() && hover_todo > 0.05 {
            2
        } else if angle_todo < -0.05 {
            3
        } else if angle_todo > 0.05 {
            1
        } else {
            0
        };
        HeuristicAction::Discrete(a)
    }
}

/// One heuristic episode's outcome.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EpisodeResult {
    /// The seed passed to `reset`.
    pub seed: u64,
    /// Sum of rewards.
    pub episode_return: f64,
    /// Steps taken.
    pub length: usize,
    /// Ended by termination (crash, out of view, or asleep after landing).
    pub terminated: bool,
    /// Ended by the 1000-step limit.
    pub truncated: bool,
}

/// Runs one heuristic episode from `reset(Some(seed))` until termination or the
/// `LunarLander-v3` limit of 1000 steps (Gymnasium's `TimeLimit`).
pub fn run_episode(env: &mut LunarLander, seed: u64) -> Result<EpisodeResult, EnvError> {
    let continuous = env.config().continuous;
    let limit = env.max_episode_steps().unwrap_or(usize::MAX);
    let mut s = {
        let o = env.reset(Some(seed))?;
        let mut a = [0.0f32; 8];
        a.copy_from_slice(o);
        a
    };
    let mut total = 0.0;
    let mut length = 0;
    loop {
        let step = match heuristic(&s, continuous) {
            HeuristicAction::Discrete(a) => env.step(Action::Discrete(a))?,
            HeuristicAction::Continuous(a) => env.step(Action::Continuous(&a))?,
        };
        total += step.reward;
        length += 1;
        s.copy_from_slice(step.observation);
        let truncated = length >= limit;
        if step.terminated || truncated {
            return Ok(EpisodeResult {
                seed,
                episode_return: total,
                length,
                terminated: step.terminated,
                truncated: truncated && !step.terminated,
            });
        }
    }
}

/// Summary of heuristic episodes: the JSON object `cargo xtask lunar-heuristic` prints.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HeuristicStats {
    /// Number of episodes.
    pub episodes: usize,
    /// Mean return.
    pub mean: f64,
    /// Standard deviation of the returns (population, ddof 0).
    pub std: f64,
    /// Lowest return.
    pub min: f64,
    /// Fraction of episodes whose return is at least 200 (the "solved" threshold).
    pub frac_ge_200: f64,
}

impl HeuristicStats {
    /// Statistics of a set of returns (`None` when empty).
    pub fn from_returns(returns: &[f64]) -> Option<Self> {
        if returns.is_empty() {
            return None;
        }
        let n = returns.len() as f64;
        let mean = returns.iter().sum::<f64>() / n;
        let var = returns.iter().map(|r| (r - mean) * (r - mean)).sum::<f64>() / n;
        Some(Self {
            episodes: returns.len(),
            mean,
            std: var.sqrt(),
            min: returns.iter().copied().fold(f64::INFINITY, f64::min),
            frac_ge_200: returns.iter().filter(|&&r| r >= 200.0).count() as f64 / n,
        })
    }
}

/// Runs the heuristic on seeds `first_seed .. first_seed + episodes`, calling `progress`
/// after each episode; returns every episode's result.
pub fn evaluate(
    config: LunarLanderConfig,
    first_seed: u64,
    episodes: usize,
    mut progress: impl FnMut(&EpisodeResult),
) -> Result<Vec<EpisodeResult>, EnvError> {
    let mut env = LunarLander::new(config)?;
    let mut out = Vec::with_capacity(episodes);
    for k in 0..episodes as u64 {
        let r = run_episode(&mut env, first_seed + k)?;
        progress(&r);
        out.push(r);
    }
    Ok(out)
}

/// A heuristic run with its summary: the JSON of `lunar_heuristic.json`
/// (`continuous`, `first_seed`, the [`HeuristicStats`] fields, `mean_length`,
/// `terminated`, `truncated`, `episodes_detail`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct HeuristicReport {
    /// Whether the continuous action space was used.
    pub continuous: bool,
    /// Seed of the first episode (the others follow consecutively).
    pub first_seed: u64,
    /// Return statistics (flattened into the JSON object).
    #[serde(flatten)]
    pub stats: HeuristicStats,
    /// Mean episode length, steps.
    pub mean_length: f64,
    /// Episodes ended by termination.
    pub terminated: usize,
    /// Episodes ended by the 1000-step limit.
    pub truncated: usize,
    /// Every episode, in seed order.
    pub episodes_detail: Vec<EpisodeResult>,
}

impl HeuristicReport {
    /// The report of `results` (from [`evaluate`]; `None` when empty).
    pub fn new(continuous: bool, first_seed: u64, results: Vec<EpisodeResult>) -> Option<Self> {
        let returns: Vec<f64> = results.iter().map(|r| r.episode_return).collect();
        let stats = HeuristicStats::from_returns(&returns)?;
        let steps: usize = results.iter().map(|r| r.length).sum();
        Some(Self {
            continuous,
            first_seed,
            stats,
            mean_length: steps as f64 / results.len() as f64,
            terminated: results.iter().filter(|r| r.terminated).count(),
            truncated: results.iter().filter(|r| r.truncated).count(),
            episodes_detail: results,
        })
    }

    /// Steps over all episodes.
    pub fn steps(&self) -> usize {
        self.episodes_detail.iter().map(|r| r.length).sum()
    }

    /// `"continuous"` or `"discrete"`.
    pub fn kind(&self) -> &'static str {
        if self.continuous {
            "continuous"
        } else {
            "discrete"
        }
    }

    /// A bar chart of the returns per seed (green ≥ 200, red below), with the 0 and 200
    /// lines, as a standalone SVG document.
    pub fn returns_svg(&self) -> String {
        let (results, kind) = (&self.episodes_detail, self.kind());
        let (w, h, m) = (900.0, 400.0, 50.0);
        let lo = results
            .iter()
            .map(|r| r.episode_return)
            .fold(0.0f64, f64::min)
            .min(-100.0);
        let hi = results
            .iter()
            .map(|r| r.episode_return)
            .fold(0.0f64, f64::max)
            .max(300.0);
        let y = |v: f64| m + (hi - v) / (hi - lo) * (h - 2.0 * m);
        let bw = (w - 2.0 * m) / results.len() as f64;
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
        );
        let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
        let _ = writeln!(
            s,
            r#"<text x="{m}" y="20">LunarLander-v3 ({kind}) heuristic: return per episode</text>"#
        );
        for (i, r) in results.iter().enumerate() {
            let x = m + i as f64 * bw;
            let (y0, y1) = (y(0.0), y(r.episode_return));
            let colour = if r.episode_return >= 200.0 {
                "rgb(60,160,80)"
            } else {
                "rgb(200,60,60)"
            };
            let _ = writeln!(
                s,
                r#"<rect x="{x:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{colour}"><title>seed {} return {:.1}</title></rect>"#,
                y0.min(y1),
                (bw * 0.9).max(0.5),
                (y1 - y0).abs(),
                r.seed,
                r.episode_return
            );
        }
        for (v, colour) in [(0.0, "black"), (200.0, "rgb(40,40,200)")] {
            let yy = y(v);
            let _ = writeln!(
                s,
                r#"<line x1="{m}" y1="{yy:.2}" x2="{:.2}" y2="{yy:.2}" stroke="{colour}" stroke-dasharray="4 2"/><text x="5" y="{:.2}">{v}</text>"#,
                w - m,
                yy + 4.0,
            );
        }
        s.push_str("</svg>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hovering_below_target_fires_main_engine() {
        // Level, centred, falling fast and low: hover_todo > 0.05 dominates.
        let s = [0.0, 0.2, 0.0, -0.5, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(heuristic(&s, false), HeuristicAction::Discrete(2));
    }

    #[test]
    fn tilted_left_fires_the_correcting_engine() {
        // Tilted by +0.3 rad (counter-clockwise) and high: angle_todo = -0.15 → right engine 3.
        let s = [0.0, 1.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0];
        assert_eq!(heuristic(&s, false), HeuristicAction::Discrete(3));
        let s = [0.0, 1.0, 0.0, 0.0, -0.3, 0.0, 0.0, 0.0];
        assert_eq!(heuristic(&s, false), HeuristicAction::Discrete(1));
    }

    #[test]
    fn leg_contact_only_brakes() {
        // With a leg down, angle errors are ignored and only vy matters.
        let s = [0.0, 0.0, 0.0, 0.0, 0.3, 0.0, 1.0, 0.0];
        assert_eq!(heuristic(&s, false), HeuristicAction::Discrete(0));
        match heuristic(&[0.0, 0.0, 0.0, -0.2, 0.3, 0.0, 1.0, 0.0], true) {
            // hover_todo = 0.1 → main = 0.1*20-1 = 1.0; lateral 0.
            HeuristicAction::Continuous(a) => assert_eq!(a, [1.0, 0.0]),
            other => panic!("expected a continuous action, got {other:?}"),
        }
    }

    #[test]
    fn stats_match_hand_computation() {
        let s = HeuristicStats::from_returns(&[100.0, 200.0, 300.0]).expect("non-empty");
        assert_eq!(s.episodes, 3);
        assert!((s.mean - 200.0).abs() < 1e-12);
        assert!((s.std - (20_000.0f64 / 3.0).sqrt()).abs() < 1e-9);
        assert_eq!(s.min, 100.0);
        assert!((s.frac_ge_200 - 2.0 / 3.0).abs() < 1e-12);
        assert!(HeuristicStats::from_returns(&[]).is_none());
    }

    fn episode(seed: u64, episode_return: f64, length: usize, terminated: bool) -> EpisodeResult {
        EpisodeResult {
            seed,
            episode_return,
            length,
            terminated,
            truncated: !terminated,
        }
    }

    #[test]
    fn the_report_counts_endings_and_averages_lengths() {
        let results = vec![episode(3, 250.0, 200, true), episode(4, -50.0, 1000, false)];
        let r = HeuristicReport::new(true, 3, results.clone()).expect("non-empty");
        assert_eq!((r.first_seed, r.kind(), r.steps()), (3, "continuous", 1200));
        assert_eq!((r.terminated, r.truncated, r.mean_length), (1, 1, 600.0));
        assert_eq!(
            r.stats,
            HeuristicStats::from_returns(&[250.0, -50.0]).unwrap()
        );
        assert_eq!(r.episodes_detail, results);
        assert!(HeuristicReport::new(false, 0, Vec::new()).is_none());
    }

    #[test]
    fn the_report_json_flattens_the_stats_between_the_seed_and_the_lengths() {
        let r = HeuristicReport::new(false, 0, vec![episode(0, 100.0, 10, true)]).unwrap();
        let json = serde_json::to_string(&r).unwrap();
        assert!(
            json.starts_with(
                r#"{"continuous":false,"first_seed":0,"episodes":1,"mean":100.0,"std":0.0,"min":100.0,"frac_ge_200":0.0,"mean_length":10.0,"terminated":1,"truncated":0,"episodes_detail":[{"seed":0,"#
            ),
            "{json}"
        );
    }

    #[test]
    fn the_returns_chart_has_one_bar_per_episode_coloured_by_the_200_line() {
        let r = HeuristicReport::new(
            false,
            0,
            vec![episode(0, 250.0, 10, true), episode(1, -20.0, 10, true)],
        )
        .unwrap();
        let svg = r.returns_svg();
        assert!(svg.starts_with("<svg ") && svg.ends_with("</svg>\n"));
        assert!(svg.contains("LunarLander-v3 (discrete) heuristic"));
        assert_eq!(svg.matches("<title>seed ").count(), 2);
        assert!(svg.contains(r#"fill="rgb(60,160,80)"><title>seed 0 return 250.0"#));
        assert!(svg.contains(r#"fill="rgb(200,60,60)"><title>seed 1 return -20.0"#));
    }
}
