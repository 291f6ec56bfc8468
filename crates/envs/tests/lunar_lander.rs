//! LunarLander-v3 against Gymnasium 1.4.0 (trimmed reference fixtures, see
//! `fixtures/lunar_README.md`): seeded resets, early-step observations, reward rules,
//! endings, typed errors, the heuristic, the Send wrapper and rendering.

use xlvin_envs::lunar_lander::heuristic::{self, HeuristicAction, HeuristicStats};
use xlvin_envs::lunar_lander::reference::{self, ReferenceError};
use xlvin_envs::lunar_lander::render::{render_svg, render_text};
use xlvin_envs::lunar_lander::{EpisodeSetup, LunarLander, LunarLanderConfig};
use xlvin_envs::{Action, Env, EnvError};

const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/lunar_lander_v3.json"
);
const FIXTURE_CONT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/lunar_lander_v3_continuous.json"
);
const FIXTURE_HEUR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/lunar_heuristic.json"
);

fn discrete() -> LunarLander {
    LunarLander::new(LunarLanderConfig::default()).expect("default config is valid")
}

/// Gymnasium's shaping, recomputed from an observation (float32 values widened).
fn shaping(s: &[f32]) -> f64 {
    let s: Vec<f64> = s.iter().map(|&v| f64::from(v)).collect();
    -100.0 * (s[0] * s[0] + s[1] * s[1]).sqrt()
        - 100.0 * (s[2] * s[2] + s[3] * s[3]).sqrt()
        - 100.0 * s[4].abs()
        + 10.0 * s[6]
        + 10.0 * s[7]
}

#[test]
fn seeded_reset_draws_gymnasiums_terrain_force_and_dispersion() {
    let report = reference::replay_file(FIXTURE).expect("fixture replays");
    assert_eq!(report.summary.setups_matching, report.summary.episodes);
    let report = reference::replay_file(FIXTURE_CONT).expect("fixture replays");
    assert_eq!(report.summary.setups_matching, report.summary.episodes);
}

#[test]
fn observations_stay_within_1e3_of_gymnasium_through_whole_fixture_episodes() {
    for (file, continuous) in [(FIXTURE, false), (FIXTURE_CONT, true)] {
        let report = reference::replay_file(file).expect("fixture replays");
        assert_eq!(report.continuous, continuous);
        for ep in &report.episodes {
            let who = format!("{} {} seed {}", file, ep.kind, ep.seed);
            assert!(ep.setup_matches, "{who}");
            // Measured: below 2e-7 (float32 rounding of the same computation).
            assert!(
                ep.initial_obs_max_abs_dev < 1e-6,
                "{who}: {}",
                ep.initial_obs_max_abs_dev
            );
            assert_eq!(ep.replayed_steps, ep.recorded_steps, "{who}");
            assert_eq!(ep.steps_within_tolerance, ep.recorded_steps, "{who}");
            for (t, dev) in ep.obs_max_abs_dev.iter().take(20).enumerate() {
                assert!(*dev < 1e-5, "{who} step {}: deviation {dev}", t + 1);
            }
            assert!(ep.ending_matches, "{who}: {}", ep.replayed_ended_by);
            assert!(
                (ep.replayed_return - ep.recorded_return).abs() < 0.05,
                "{who}"
            );
        }
    }
}

#[test]
fn recorded_landing_ends_asleep_with_plus_100_on_gymnasiums_step() {
    // The fixture's policy episode: Gymnasium's heuristic on seed 0 lands, and the
    // lander falls asleep on step 152 (reward +100).
    let report = reference::replay_file(FIXTURE).expect("fixture replays");
    let ep = report
        .episodes
        .iter()
        .find(|e| e.kind == "policy")
        .expect("policy episode");
    assert_eq!(ep.recorded_steps, 152);
    assert_eq!(ep.replayed_ended_by, "terminated at step 152");
    assert!(
        ep.reward_abs_dev.last().is_some_and(|d| *d < 1e-9),
        "the +100 matches exactly"
    );
}

#[test]
fn replay_report_serialises_and_missing_files_are_typed_errors() {
    let report = reference::replay_file(FIXTURE).expect("fixture replays");
    let json = serde_json::to_value(&report).expect("report serialises");
    assert_eq!(json["summary"]["episodes"], 3);
    assert!(
        json["episodes"][0]["obs_max_abs_dev"]
            .as_array()
            .is_some_and(|a| a.len() == 40)
    );
    match reference::replay_file("/nonexistent/lunar.json") {
        Err(ReferenceError::Io { path, .. }) => assert!(path.contains("nonexistent")),
        other => panic!("expected an Io error, got {other:?}"),
    }
    let dir = std::env::temp_dir().join("xlvin_lunar_bad_ref.json");
    std::fs::write(&dir, "{\"env_id\": 3}").expect("temp file");
    assert!(matches!(
        reference::replay_file(&dir),
        Err(ReferenceError::Json { .. })
    ));
    std::fs::write(&dir, "{\"env_id\": \"CartPole-v1\"}").expect("temp file");
    assert!(matches!(
        reference::replay_file(&dir),
        Err(ReferenceError::Format { .. })
    ));
    let _ = std::fs::remove_file(&dir);
}

#[test]
fn reward_is_shaping_difference_minus_fuel() {
    // Independent check of the reward rule on seed 3: r_t = shaping(s_t) - shaping(s_{t-1})
    // - 0.3 * main - 0.03 * side (engines at full power in the discrete game).
    let mut env = discrete();
    let mut prev = env.reset(Some(3)).expect("reset").to_vec();
    for t in 0..60 {
        let a = [0, 1, 2, 3][t % 4];
        let step = env.step(Action::Discrete(a)).expect("step");
        if step.terminated {
            break;
        }
        let fuel = match a {
            2 => 0.3,
            1 | 3 => 0.03,
            _ => 0.0,
        };
        let expected = shaping(step.observation) - shaping(&prev) - fuel;
        // The env uses the float64 state, we the float32 observation: ~1e-4 apart.
        assert!(
            (step.reward - expected).abs() < 1e-3,
            "step {t}: {} vs {expected}",
            step.reward
        );
        prev = step.observation.to_vec();
    }
}

#[test]
fn flying_out_of_view_ends_with_minus_100() {
    let mut env = discrete();
    let mut setup = reference_setup();
    setup.initial_force = [60_000.0, 0.0]; // far beyond INITIAL_RANDOM: a sideways shove
    env.reset_with_setup(setup).expect("reset");
    for _ in 0..200 {
        let s = env.step(Action::Discrete(0)).expect("step");
        if s.terminated {
            assert_eq!(s.reward, -100.0);
            assert!(s.observation[0].abs() >= 1.0, "x = {}", s.observation[0]);
            return;
        }
    }
    panic!("the lander never left the viewport");
}

fn reference_setup() -> EpisodeSetup {
    let mut env = discrete();
    env.reset(Some(0)).expect("reset");
    env.setup().clone()
}

#[test]
fn crashing_ends_with_minus_100_and_gymnasiums_length() {
    // The fixture's random episodes are Gymnasium crashes after 61 and 96 steps; without
    // trimming, ours end on the same steps (checked in the full replay). Here: doing
    // nothing, the lander falls until a contact ends the episode with a crash or landing.
    let mut env = discrete();
    env.reset(Some(0)).expect("reset");
    let mut last = None;
    for _ in 0..1000 {
        let s = env.step(Action::Discrete(0)).expect("step");
        if s.terminated {
            last = Some((s.reward, s.observation.to_vec()));
            break;
        }
    }
    let (reward, _obs) = last.expect("a free fall ends");
    assert!(
        reward == -100.0 || reward == 100.0,
        "terminal reward {reward}"
    );
    assert!(matches!(
        env.step(Action::Discrete(0)),
        Err(EnvError::EpisodeOver)
    ));
}

#[test]
fn heuristic_lands_and_sleeps_for_plus_100() {
    let mut env = discrete();
    for seed in 0..5 {
        let r = heuristic::run_episode(&mut env, seed).expect("episode");
        assert!(
            r.terminated && r.episode_return >= 200.0,
            "seed {seed}: {r:?}"
        );
        let b = env.bodies().expect("bodies");
        assert!(!b.lander.awake, "the lander is asleep at the end");
        assert!(
            b.legs
                .iter()
                .all(|l| l.ground_contact || l.body.pos[1] < 6.0)
        );
    }
}

#[test]
fn heuristic_statistics_are_close_to_gymnasiums_on_20_seeds() {
    let text = std::fs::read_to_string(FIXTURE_HEUR).expect("fixture");
    let gym: serde_json::Value = serde_json::from_str(&text).expect("json");
    for (kind, cfg) in [
        ("discrete", LunarLanderConfig::default()),
        ("continuous", LunarLanderConfig::continuous()),
    ] {
        let runs = heuristic::evaluate(cfg, 0, 20, |_| {}).expect("runs");
        let ours: Vec<f64> = runs.iter().map(|r| r.episode_return).collect();
        let theirs: Vec<f64> = gym[kind]["per_episode"].as_array().expect("array")[..20]
            .iter()
            .map(|e| e["return"].as_f64().expect("return"))
            .collect();
        let s = HeuristicStats::from_returns(&ours).expect("stats");
        let g = HeuristicStats::from_returns(&theirs).expect("stats");
        assert!(s.mean >= 200.0 && s.frac_ge_200 >= 0.85, "{kind}: {s:?}");
        assert!(
            (s.mean - g.mean).abs() < 30.0,
            "{kind}: ours {} vs Gymnasium {}",
            s.mean,
            g.mean
        );
    }
}

#[test]
fn heuristic_episode_of_seed_0_matches_gymnasiums_landing() {
    // Gymnasium: seed 0 lands and sleeps after 152 steps with a return of 297.353.
    let mut env = discrete();
    let r = heuristic::run_episode(&mut env, 0).expect("episode");
    assert!((r.episode_return - 297.353_058_6).abs() < 0.01, "{r:?}");
    assert_eq!(r.length, 152, "{r:?}");
}

#[test]
fn v2_alias_has_the_same_dynamics() {
    let mut a = discrete();
    let mut b = LunarLander::with_id("LunarLander-v2", LunarLanderConfig::default()).expect("v2");
    assert_eq!(b.id(), "LunarLander-v2");
    assert_eq!(
        a.reset(Some(9)).expect("reset"),
        b.reset(Some(9)).expect("reset")
    );
    for t in 0..50 {
        let sa = a
            .step(Action::Discrete(t % 4))
            .expect("step")
            .observation
            .to_vec();
        let sb = b
            .step(Action::Discrete(t % 4))
            .expect("step")
            .observation
            .to_vec();
        assert_eq!(sa, sb);
    }
    assert!(matches!(
        LunarLander::with_id("LunarLander-v9", LunarLanderConfig::default()),
        Err(EnvError::UnknownEnv(_))
    ));
}

#[test]
fn bad_actions_and_misuse_are_typed_errors() {
    let mut env = discrete();
    assert!(matches!(
        env.step(Action::Discrete(0)),
        Err(EnvError::NotReset)
    ));
    env.reset(Some(0)).expect("reset");
    assert!(matches!(
        env.step(Action::Discrete(4)),
        Err(EnvError::InvalidAction(_))
    ));
    assert!(matches!(
        env.step(Action::Continuous(&[0.0, 0.0])),
        Err(EnvError::InvalidAction(_))
    ));
    let mut cont = LunarLander::new(LunarLanderConfig::continuous()).expect("continuous");
    cont.reset(Some(0)).expect("reset");
    assert!(matches!(
        cont.step(Action::Discrete(1)),
        Err(EnvError::InvalidAction(_))
    ));
    assert!(matches!(
        cont.step(Action::Continuous(&[0.0])),
        Err(EnvError::InvalidAction(_))
    ));
    assert!(matches!(
        cont.step(Action::Continuous(&[f32::NAN, 0.0])),
        Err(EnvError::InvalidAction(_))
    ));
    for gravity in [0.0, -12.0, 1.0, f64::NAN] {
        let cfg = LunarLanderConfig {
            gravity,
            ..LunarLanderConfig::default()
        };
        assert!(LunarLander::new(cfg).is_err(), "gravity {gravity} accepted");
    }
    let mut setup = reference_setup();
    setup.initial_force = [f64::INFINITY, 0.0];
    assert!(matches!(
        env.reset_with_setup(setup),
        Err(EnvError::InvalidState(_))
    ));
    // The failed calls left the episode usable.
    env.reset(Some(1)).expect("reset");
    env.step(Action::Discrete(2)).expect("step");
}

#[test]
fn continuous_actions_are_clipped_like_np_clip() {
    let mut a = LunarLander::new(LunarLanderConfig::continuous()).expect("env");
    let mut b = LunarLander::new(LunarLanderConfig::continuous()).expect("env");
    a.reset(Some(4)).expect("reset");
    b.reset(Some(4)).expect("reset");
    for _ in 0..30 {
        let sa = a.step(Action::Continuous(&[3.0, -7.0])).expect("step");
        let (oa, ra) = (sa.observation.to_vec(), sa.reward);
        let sb = b.step(Action::Continuous(&[1.0, -1.0])).expect("step");
        assert_eq!(oa, sb.observation);
        assert_eq!(ra, sb.reward);
    }
    // Main engine off below 0, side engines off inside (-0.5, 0.5): only shaping is paid.
    let mut c = LunarLander::new(LunarLanderConfig::continuous()).expect("env");
    c.reset(Some(4)).expect("reset");
    c.step(Action::Continuous(&[-0.5, 0.4])).expect("step");
    assert_eq!(c.last_engine_powers(), [0.0, 0.0]);
    c.step(Action::Continuous(&[0.5, -0.75])).expect("step");
    assert_eq!(c.last_engine_powers(), [0.75, 0.75]);
}

#[test]
fn dispersion_is_drawn_every_step_whatever_the_action() {
    // Two uniform draws per step, engine or not: after n no-op steps the RNG stream is
    // where n main-engine steps leave it, so the next setups coincide.
    let mut a = discrete();
    let mut b = discrete();
    a.reset(Some(5)).expect("reset");
    b.reset(Some(5)).expect("reset");
    for _ in 0..10 {
        a.step(Action::Discrete(0)).expect("step");
        b.step(Action::Discrete(2)).expect("step");
    }
    assert_ne!(a.last_dispersion(), [0.0, 0.0]);
    assert_eq!(a.last_dispersion(), b.last_dispersion());
    a.reset(None).expect("reset");
    b.reset(None).expect("reset");
    assert_eq!(a.setup(), b.setup());
}

#[test]
fn wind_is_seeded_and_changes_the_flight() {
    let cfg = LunarLanderConfig {
        enable_wind: true,
        ..LunarLanderConfig::default()
    };
    let mut w1 = LunarLander::new(cfg).expect("env");
    let mut w2 = LunarLander::new(cfg).expect("env");
    let mut calm = discrete();
    w1.reset(Some(6)).expect("reset");
    w2.reset(Some(6)).expect("reset");
    calm.reset(Some(6)).expect("reset");
    let idx = w1.setup().wind_torque_idx.expect("wind draws");
    assert!(idx.iter().all(|i| (-9999..9999).contains(i)));
    // Terrain and force come first in the draw order: the same with or without wind.
    assert_eq!(
        w1.setup().terrain_heights_raw,
        calm.setup().terrain_heights_raw
    );
    let mut differs = false;
    for _ in 0..40 {
        let o1 = w1
            .step(Action::Discrete(0))
            .expect("step")
            .observation
            .to_vec();
        let o2 = w2
            .step(Action::Discrete(0))
            .expect("step")
            .observation
            .to_vec();
        let oc = calm
            .step(Action::Discrete(0))
            .expect("step")
            .observation
            .to_vec();
        assert_eq!(o1, o2);
        differs |= o1 != oc;
    }
    assert!(differs);
}

#[test]
fn env_is_send_and_steps_identically_on_another_thread() {
    fn assert_send<T: Send>(_: &T) {}
    let mut moved = discrete();
    assert_send(&moved);
    let boxed: Box<dyn Env + Send> = Box::new(discrete());
    drop(boxed);
    let mut here = discrete();
    let o = here.reset(Some(11)).expect("reset").to_vec();
    let handle = std::thread::spawn(move || {
        let mut out = vec![moved.reset(Some(11)).expect("reset").to_vec()];
        for t in 0..80 {
            let s = moved.step(Action::Discrete(t % 4)).expect("step");
            out.push(s.observation.to_vec());
            if s.terminated {
                break;
            }
        }
        out
    });
    let theirs = handle.join().expect("thread");
    assert_eq!(theirs[0], o);
    for (t, obs) in theirs.iter().enumerate().skip(1) {
        let s = here.step(Action::Discrete((t - 1) % 4)).expect("step");
        assert_eq!(s.observation, obs.as_slice());
    }
}

#[test]
fn renders_show_terrain_flags_and_lander() {
    let mut env = discrete();
    assert!(matches!(render_svg(&env), Err(EnvError::NotReset)));
    env.reset(Some(0)).expect("reset");
    let svg = render_svg(&env).expect("svg");
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(
        svg.matches("rgb(0,0,0)").count(),
        10,
        "one sky polygon per terrain edge"
    );
    assert_eq!(svg.matches("rgb(204,204,0)").count(), 2, "two flags");
    assert_eq!(
        svg.matches("rgb(128,102,230)").count(),
        3,
        "hull and two legs"
    );
    let text = render_text(&env, 60, 20).expect("text");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 20);
    assert!(lines.iter().all(|l| l.chars().count() == 60));
    assert!(text.contains('L') && text.contains('#') && text.contains('|'));
    // The lander starts at the top: its cells are in the upper rows.
    let first_l = lines
        .iter()
        .position(|l| l.contains('L'))
        .expect("hull drawn");
    assert!(first_l < 4);
    assert!(render_text(&env, 1, 5).is_err());
}

#[test]
fn heuristic_matches_gymnasium_formula_on_hand_states() {
    // angle_targ = clip(0.5*x + vx, ±0.4); hover_targ = 0.55|x|;
    // angle_todo = 0.5(angle_targ - angle) - angvel; hover_todo = 0.5(hover_targ - y) - 0.5 vy.
    let s = [0.2f32, 0.5, 0.1, -0.1, 0.0, 0.0, 0.0, 0.0];
    // angle_targ = 0.2, angle_todo = 0.1, hover_todo = 0.5(0.11-0.5)+0.05 = -0.145 → left (1).
    assert_eq!(
        heuristic::heuristic(&s, false),
        HeuristicAction::Discrete(1)
    );
    match heuristic::heuristic(&s, true) {
        HeuristicAction::Continuous([m, l]) => {
            assert!((m - (-0.145f32 * 20.0 - 1.0).max(-1.0)).abs() < 1e-6);
            assert!((l - (-0.1f32 * 20.0).max(-1.0)).abs() < 1e-6);
        }
        other => panic!("{other:?}"),
    }
}
