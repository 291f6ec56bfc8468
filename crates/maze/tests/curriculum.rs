//! The continual-maze driver with scripted agents: one that always succeeds, one that
//! succeeds with probability p.

use std::sync::Arc;
use xlvin_maze::curriculum::{EvalLevels, LevelOutcome, run_curriculum_with_observer};
use xlvin_maze::scripted::{BernoulliAgent, ShortestPathAgent};
use xlvin_maze::{CurriculumConfig, Dataset, DatasetConfig, Sampling, Split, run_curriculum};

fn dataset(levels: u32, per_level: usize, seed: u64) -> Arc<Dataset> {
    Arc::new(
        Dataset::generate(&DatasetConfig {
            sampling: Sampling::PerLevel {
                min_difficulty: 1,
                max_difficulty: levels,
                per_level,
            },
            test_fraction: 0.5,
            seed,
            ..DatasetConfig::new(8)
        })
        .unwrap(),
    )
}

#[test]
fn an_always_successful_agent_passes_every_level_after_exactly_one_window() {
    let ds = dataset(5, 40, 1);
    let mut agent = ShortestPathAgent::new();
    let cfg = CurriculumConfig {
        window: 1000,
        ..CurriculumConfig::default()
    };
    let report = run_curriculum(&mut agent, Arc::clone(&ds), &cfg).unwrap();
    assert!(report.completed);
    assert_eq!(report.highest_passed, Some(5));
    assert_eq!(report.levels.len(), 5);
    for (d, rec) in (1..=5).zip(&report.levels) {
        assert_eq!(rec.level, d);
        assert_eq!(rec.outcome, LevelOutcome::Passed);
        assert_eq!((rec.train_episodes, rec.train_successes), (1000, 1000));
        assert_eq!(rec.eval.len(), 1);
        assert_eq!(rec.eval[0].level, d);
        assert_eq!(rec.eval[0].episodes, ds.indices(Split::Test, d).len());
        assert_eq!(rec.eval[0].success_rate, 1.0);
    }
    assert_eq!(report.total_train_episodes, 5000);
    // The driver fed train mazes of the current level only, and never went back.
    assert_eq!(agent.train_difficulties.len(), 5000);
    for (k, d) in agent.train_difficulties.iter().enumerate() {
        assert_eq!(*d as usize, k / 1000 + 1);
    }
    assert_eq!(agent.eval_episodes, 5 * 20);
    assert_eq!(
        report.held_out_success_by_level(),
        vec![(1, 1.0), (2, 1.0), (3, 1.0), (4, 1.0), (5, 1.0)]
    );
}

#[test]
fn an_agent_below_the_threshold_gives_up_at_the_cap() {
    let ds = dataset(3, 20, 2);
    // p = 0.9: a window of 1,000 reaches 950 successes with probability ~1e-8.
    let mut agent = BernoulliAgent::new(0.9, 3);
    let cfg = CurriculumConfig {
        max_trajectories_per_level: 5000,
        ..CurriculumConfig::default()
    };
    let report = run_curriculum(&mut agent, ds, &cfg).unwrap();
    assert!(!report.completed);
    assert_eq!(report.highest_passed, None);
    assert_eq!(report.levels.len(), 1);
    let rec = &report.levels[0];
    assert_eq!(
        (rec.level, rec.outcome, rec.train_episodes),
        (1, LevelOutcome::GaveUp, 5000)
    );
    assert!(rec.eval.is_empty());
    // Binomial(5000, 0.9): mean 4500, sd 21.
    assert!(
        (rec.train_successes as f64 - 4500.0).abs() < 5.0 * 21.2,
        "{}",
        rec.train_successes
    );
}

#[test]
fn an_agent_above_the_threshold_passes_and_evaluates_near_p() {
    let ds = dataset(3, 400, 4);
    let p = 0.99;
    let mut agent = BernoulliAgent::new(p, 5);
    let cfg = CurriculumConfig {
        eval_levels: EvalLevels::UpToPassed,
        ..CurriculumConfig::default()
    };
    let mut events = 0u64;
    let report =
        run_curriculum_with_observer(&mut agent, Arc::clone(&ds), &cfg, &mut |_| events += 1)
            .unwrap();
    assert!(report.completed);
    assert_eq!(events, report.total_train_episodes);
    for (d, rec) in (1..=3).zip(&report.levels) {
        assert_eq!(rec.level, d);
        assert!(rec.train_episodes >= 1000);
        assert!(rec.window_success_rate >= 0.95);
        // Evaluated on every level up to d, one episode per held-out maze (200 each).
        assert_eq!(
            rec.eval.iter().map(|e| e.level).collect::<Vec<_>>(),
            (1..=d).collect::<Vec<_>>()
        );
        for e in &rec.eval {
            assert_eq!(e.episodes, 200);
            // Binomial(200, 0.99): sd 0.007; 5 sd.
            assert!((e.success_rate - p).abs() < 0.036, "{e:?}");
        }
    }
}

#[test]
fn missing_levels_and_bad_settings_are_errors() {
    let ds = dataset(3, 4, 6);
    let mut agent = ShortestPathAgent::new();
    let cfg = CurriculumConfig {
        last_level: Some(9),
        ..CurriculumConfig::default()
    };
    let err = run_curriculum(&mut agent, Arc::clone(&ds), &cfg).unwrap_err();
    assert!(err.to_string().contains("difficulty 4"), "{err}");
    let cfg = CurriculumConfig {
        window: 0,
        ..CurriculumConfig::default()
    };
    assert!(run_curriculum(&mut agent, ds, &cfg).is_err());
}
