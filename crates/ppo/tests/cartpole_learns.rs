//! A short, seeded PPO run on CartPole-v1 improves the return (seconds, not minutes).

use burn::module::Module;
use burn::tensor::Device;
use xlvin_envs::Env;
use xlvin_ppo::{EvalMode, Learner, MlpActorCriticConfig, PpoConfig, Regime, evaluate};

fn envs(n: usize) -> Vec<Box<dyn Env + Send>> {
    (0..n)
        .map(|_| xlvin_envs::make("CartPole-v1").unwrap())
        .collect()
}

#[test]
fn ppo_improves_cartpole_returns_within_a_few_rollouts() {
    let device = Device::flex().autodiff();
    let iterations = 30;
    let cfg = PpoConfig {
        regime: Regime::Steps {
            num_envs: 4,
            num_steps: 128,
            total_steps: (iterations * 512) as u64,
        },
        learning_rate: 1e-3,
        ..PpoConfig::default()
    };
    let model = MlpActorCriticConfig::new(4, 2).with_seed(0).init(&device);
    let seeds: Vec<u64> = (0..20).map(|i| xlvin_seeds::eval_env_seed(0, i)).collect();
    let eval = |m: &xlvin_ppo::MlpActorCritic| {
        evaluate(&m.valid(), envs(10), &seeds, EvalMode::Greedy, 0, &device)
            .unwrap()
            .mean
    };
    let before = eval(&model);
    let mut learner = Learner::new(model, envs(4), cfg, 0, &device).unwrap();
    let mut first = Vec::new();
    let mut last = Vec::new();
    while !learner.is_finished() {
        let r = learner.iterate().unwrap();
        let returns = r.episodes.iter().map(|e| e.r#return);
        if r.iteration < 2 {
            first.extend(returns);
        } else if r.iteration >= iterations - 3 {
            last.extend(returns);
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (early, late) = (mean(&first), mean(&last));
    let after = eval(learner.model());
    assert!(
        late > 2.0 * early && late > 60.0,
        "training return {early:.1} -> {late:.1}"
    );
    assert!(
        after > before + 50.0,
        "greedy evaluation {before:.1} -> {after:.1}"
    );
}
