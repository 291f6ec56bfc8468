//! numpy's default random generator, bit for bit: `Generator(PCG64(SeedSequence(seed)))`.
//!
//! Gymnasium seeds every environment with `np_random(seed)`, which is exactly
//! `numpy.random.Generator(numpy.random.PCG64(numpy.random.SeedSequence(seed)))` (and also
//! what `numpy.random.default_rng(seed)` builds). Porting it lets
//! [`Env::reset`](crate::Env::reset)`(Some(seed))` draw the very initial state that
//! Gymnasium draws for the same seed, so a seeded Rust episode *is* the seeded Gymnasium
//! episode.
//!
//! What is ported (numpy 2.x, `numpy/random/bit_generator.pyx`, `_pcg64.pyx`,
//! `src/pcg64/pcg64.h`, `src/distributions/distributions.c`):
//! - [`SeedSequence`] with the default pool size of 4 words and no spawn key;
//! - the PCG64 bit generator (128-bit LCG, XSL-RR output) including numpy's 32-bit output
//!   buffer (a 32-bit draw returns the low half of a fresh 64-bit output and keeps the high
//!   half for the next 32-bit draw);
//! - `Generator.random()` (`(next_u64 >> 11) * 2^-53`), `uniform(low, high)`
//!   (`low + (high - low) * random()`) and `integers(n)` for `1 <= n <= 2^32` (Lemire's
//!   method on 32-bit draws, numpy's `buffered_bounded_lemire_uint32`).
//!
//! Test vectors recorded from numpy 2.4.6 are in `tests/fixtures/rng_vectors.json`.

/// SeedSequence hashing constants (numpy `bit_generator.pyx`).
const INIT_A: u32 = 0x43b0_d7e5;
const MULT_A: u32 = 0x931e_8875;
const INIT_B: u32 = 0x8b51_f9dd;
const MULT_B: u32 = 0x58f3_8ded;
const MIX_MULT_L: u32 = 0xca01_f9dd;
const MIX_MULT_R: u32 = 0x4973_f715;
const XSHIFT: u32 = 16;
/// numpy's default SeedSequence pool size, in 32-bit words.
const POOL_SIZE: usize = 4;

/// PCG64's 128-bit LCG multiplier (`PCG_DEFAULT_MULTIPLIER_128`).
const PCG_MULT: u128 = 0x2360_ed05_1fc6_5da4_4385_df64_9fcc_f645;

/// numpy's `SeedSequence(entropy)` for an integer entropy, pool size 4, no spawn key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SeedSequence {
    pool: [u32; POOL_SIZE],
}

impl SeedSequence {
    /// Mixes a non-negative integer seed into the entropy pool, as numpy does.
    pub fn new(seed: u64) -> Self {
        // `_int_to_uint32_array`: little-endian 32-bit words, `[0]` for zero.
        let mut words = [0u32; 2];
        let mut n_words = 0;
        let mut n = seed;
        if n == 0 {
            n_words = 1;
        }
        while n > 0 {
            words[n_words] = (n & 0xffff_ffff) as u32;
            n_words += 1;
            n >>= 32;
        }
        let entropy = &words[..n_words];

        let mut hash_const = INIT_A;
        let mut hashmix = |value: u32| -> u32 {
            let mut v = value ^ hash_const;
            hash_const = hash_const.wrapping_mul(MULT_A);
            v = v.wrapping_mul(hash_const);
            v ^ (v >> XSHIFT)
        };
        let mix = |x: u32, y: u32| -> u32 {
            let r = MIX_MULT_L
                .wrapping_mul(x)
                .wrapping_sub(MIX_MULT_R.wrapping_mul(y));
            r ^ (r >> XSHIFT)
        };

        let mut pool = [0u32; POOL_SIZE];
        for (i, slot) in pool.iter_mut().enumerate() {
            *slot = hashmix(entropy.get(i).copied().unwrap_or(0));
        }
        for i_src in 0..POOL_SIZE {
            for i_dst in 0..POOL_SIZE {
                if i_src != i_dst {
                    let h = hashmix(pool[i_src]);
                    pool[i_dst] = mix(pool[i_dst], h);
                }
            }
        }
        // Entropy longer than the pool (never the case for a u64 seed and pool size 4).
        for &word in entropy.iter().skip(POOL_SIZE) {
            for slot in pool.iter_mut() {
                let h = hashmix(word);
                *slot = mix(*slot, h);
            }
        }
        Self { pool }
    }

    /// `generate_state(n_words, dtype=np.uint32)`.
    pub fn generate_state_u32<const N: usize>(&self) -> [u32; N] {
        let mut out = [0u32; N];
        let mut hash_const = INIT_B;
        for (i, slot) in out.iter_mut().enumerate() {
            let mut v = self.pool[i % POOL_SIZE] ^ hash_const;
            hash_const = hash_const.wrapping_mul(MULT_B);
            v = v.wrapping_mul(hash_const);
            *slot = v ^ (v >> XSHIFT);
        }
        out
    }

    /// `generate_state(4, dtype=np.uint64)`: pairs of 32-bit words, low word first.
    pub fn generate_state_u64x4(&self) -> [u64; 4] {
        let w: [u32; 8] = self.generate_state_u32();
        let mut out = [0u64; 4];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = u64::from(w[2 * i]) | (u64::from(w[2 * i + 1]) << 32);
        }
        out
    }
}

/// numpy's `Generator(PCG64(SeedSequence(seed)))`: the random number generator behind
/// Gymnasium's `env.np_random` and `numpy.random.default_rng(seed)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NumpyRng {
    state: u128,
    inc: u128,
    /// numpy's buffered upper half of a 64-bit output, for 32-bit draws.
    buffered_u32: Option<u32>,
}

impl NumpyRng {
    /// Seeds exactly as `numpy.random.default_rng(seed)`.
    pub fn from_seed(seed: u64) -> Self {
        let v = SeedSequence::new(seed).generate_state_u64x4();
        let initstate = (u128::from(v[0]) << 64) | u128::from(v[1]);
        let initseq = (u128::from(v[2]) << 64) | u128::from(v[3]);
        // pcg_setseq_128_srandom_r
        let mut rng = Self {
            state: 0,
            inc: (initseq << 1) | 1,
            buffered_u32: None,
        };
        rng.step();
        rng.state = rng.state.wrapping_add(initstate);
        rng.step();
        rng
    }

    /// The generator an environment's `reset(seed)` draws from, kept in `slot`: `Some(seed)`
    /// reseeds it (Gymnasium's `reset(seed=...)`), `None` continues its stream, and a first
    /// `reset()` without a seed seeds it from the operating system's entropy.
    pub fn for_reset(slot: &mut Option<NumpyRng>, seed: Option<u64>) -> &mut NumpyRng {
        match (seed, slot) {
            (Some(s), slot) => slot.insert(NumpyRng::from_seed(s)),
            (None, Some(rng)) => rng,
            (None, slot @ None) => slot.insert(NumpyRng::from_entropy()),
        }
    }

    /// A generator seeded from the operating system's entropy (Gymnasium's behaviour for a
    /// first `reset()` without a seed).
    pub fn from_entropy() -> Self {
        use std::hash::{BuildHasher, Hasher};
        // `RandomState` keys come from the OS random source once per process and are
        // advanced per instance; mix in the time for good measure.
        let mut h = std::collections::hash_map::RandomState::new().build_hasher();
        if let Ok(t) = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH) {
            h.write_u128(t.as_nanos());
        }
        Self::from_seed(h.finish())
    }

    /// The 128-bit LCG state and increment (as numpy's `bit_generator.state`).
    pub fn state_and_inc(&self) -> (u128, u128) {
        (self.state, self.inc)
    }

    #[inline]
    fn step(&mut self) {
        self.state = self.state.wrapping_mul(PCG_MULT).wrapping_add(self.inc);
    }

    /// The next raw 64-bit output (`bit_generator.random_raw()`).
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.step();
        let s = self.state;
        let xored = ((s >> 64) as u64) ^ (s as u64);
        xored.rotate_right((s >> 122) as u32)
    }

    /// The next 32-bit output, with numpy's buffering of the upper half.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        if let Some(v) = self.buffered_u32.take() {
            return v;
        }
        let next = self.next_u64();
        self.buffered_u32 = Some((next >> 32) as u32);
        next as u32
    }

    /// `Generator.random()`: a double in `[0, 1)` with 53 random bits.
    #[inline]
    pub fn random(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// `Generator.uniform(low, high)`: `low + (high - low) * random()`.
    #[inline]
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        let range = high - low;
        low + range * self.random()
    }

    /// `Generator.integers(n)` (int64, `endpoint=False`) for `1 <= n <= 2^32`: a uniform
    /// integer in `0..n`. Returns `None` for `n == 0` or `n > 2^32` (not ported).
    pub fn integers(&mut self, n: u64) -> Option<u64> {
        if n == 0 || n > (1u64 << 32) {
            return None;
        }
        let rng = n - 1; // numpy works with the inclusive range `high - low`.
        if rng == 0 {
            return Some(0);
        }
        if rng == 0xffff_ffff {
            return Some(u64::from(self.next_u32()));
        }
        let rng = rng as u32;
        let rng_excl = rng + 1;
        let mut m = u64::from(self.next_u32()) * u64::from(rng_excl);
        let mut leftover = m as u32;
        if leftover < rng_excl {
            let threshold = (u32::MAX - rng) % rng_excl;
            while leftover < threshold {
                m = u64::from(self.next_u32()) * u64::from(rng_excl);
                leftover = m as u32;
            }
        }
        Some(m >> 32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_seed_pool_is_deterministic_and_nonzero() {
        let a = SeedSequence::new(0);
        assert_eq!(a, SeedSequence::new(0));
        assert_ne!(a, SeedSequence::new(1));
        assert!(a.pool.iter().any(|&w| w != 0));
    }

    #[test]
    fn random_is_in_unit_interval() {
        let mut r = NumpyRng::from_seed(7);
        for _ in 0..10_000 {
            let x = r.random();
            assert!((0.0..1.0).contains(&x));
        }
    }

    #[test]
    fn integers_stay_below_n_and_reject_bad_n() {
        let mut r = NumpyRng::from_seed(3);
        for n in [1u64, 2, 3, 7, 1000, 1 << 32] {
            for _ in 0..200 {
                assert!(r.integers(n).unwrap() < n);
            }
        }
        assert_eq!(r.integers(0), None);
        assert_eq!(r.integers((1 << 32) + 1), None);
    }

    #[test]
    fn u32_draws_split_one_u64_low_half_first() {
        let mut a = NumpyRng::from_seed(11);
        let mut b = a.clone();
        let full = a.next_u64();
        assert_eq!(b.next_u32(), full as u32);
        assert_eq!(b.next_u32(), (full >> 32) as u32);
        assert_eq!(b.next_u64(), a.next_u64());
    }
}
