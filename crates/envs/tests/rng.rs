//! numpy's `Generator(PCG64(SeedSequence(seed)))` against vectors recorded from numpy
//! 2.4.6 (`tests/fixtures/rng_vectors.json`, trimmed from the reference set's
//! `rng_vectors.json`).

use serde_json::Value;
use xlvin_envs::rng::{NumpyRng, SeedSequence};

fn vectors() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/rng_vectors.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn hex_u64s(v: &Value) -> Vec<u64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|h| u64::from_str_radix(h.as_str().unwrap(), 16).unwrap())
        .collect()
}

fn hex_u128(v: &Value) -> u128 {
    u128::from_str_radix(v.as_str().unwrap(), 16).unwrap()
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn seeds(v: &Value) -> Vec<(u64, &Value)> {
    let seeds: Vec<_> = v["seeds"]
        .as_object()
        .unwrap()
        .iter()
        .map(|(k, s)| (k.parse().unwrap(), s))
        .collect();
    assert!(seeds.len() >= 4);
    seeds
}

#[test]
fn seed_sequence_generates_numpys_words() {
    let v = vectors();
    for (seed, s) in seeds(&v) {
        let ss = SeedSequence::new(seed);
        assert_eq!(
            ss.generate_state_u64x4().to_vec(),
            hex_u64s(&s["seedseq_generate_state_u64x4"])
        );
        let w: [u32; 8] = ss.generate_state_u32();
        let want: Vec<u32> = hex_u64s(&s["seedseq_generate_state_u32x8"])
            .into_iter()
            .map(|x| x as u32)
            .collect();
        assert_eq!(w.to_vec(), want, "seed {seed}");
    }
}

#[test]
fn pcg64_state_and_outputs_match_numpy() {
    let v = vectors();
    for (seed, s) in seeds(&v) {
        let mut rng = NumpyRng::from_seed(seed);
        assert_eq!(
            rng.state_and_inc(),
            (
                hex_u128(&s["pcg64_state_after_seed"]),
                hex_u128(&s["pcg64_inc_after_seed"])
            ),
            "seed {seed}"
        );
        let raw: Vec<u64> = (0..8).map(|_| rng.next_u64()).collect();
        assert_eq!(raw, hex_u64s(&s["raw_u64_first8"]), "seed {seed}");
        let mut rng = NumpyRng::from_seed(seed);
        let doubles: Vec<f64> = (0..8).map(|_| rng.random()).collect();
        assert_eq!(doubles, f64s(&s["random_first8"]), "seed {seed}");
    }
}

#[test]
fn reset_style_uniform_draws_match_numpy() {
    let v = vectors();
    for (seed, s) in seeds(&v) {
        let mut rng = NumpyRng::from_seed(seed);
        let cart: Vec<f64> = (0..4).map(|_| rng.uniform(-0.05, 0.05)).collect();
        assert_eq!(cart, f64s(&s["uniform_cartpole_reset"]), "seed {seed}");
        let mut rng = NumpyRng::from_seed(seed);
        let acro: Vec<f64> = (0..4)
            .map(|_| f64::from(rng.uniform(-0.1, 0.1) as f32))
            .collect();
        assert_eq!(acro, f64s(&s["uniform_acrobot_reset_f32"]), "seed {seed}");
        let mut rng = NumpyRng::from_seed(seed);
        assert_eq!(
            rng.uniform(-0.6, -0.4),
            s["uniform_mountaincar_reset"].as_f64().unwrap(),
            "seed {seed}"
        );
    }
}

#[test]
fn integers_match_numpy_per_call_and_batched() {
    let v = vectors();
    for (seed, s) in seeds(&v) {
        for n in [2u64, 3, 4] {
            for key in [
                format!("integers_{n}_per_call_first32"),
                format!("integers_{n}_size32_one_call"),
            ] {
                let want: Vec<u64> = s[&key]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_u64().unwrap())
                    .collect();
                let mut rng = NumpyRng::from_seed(seed);
                let got: Vec<u64> = (0..want.len()).map(|_| rng.integers(n).unwrap()).collect();
                assert_eq!(got, want, "seed {seed} {key}");
            }
        }
    }
}
