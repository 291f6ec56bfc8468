//! The console's RAM and what the AtariARI benchmark says is in it.
//!
//! An Atari 2600 has 128 bytes of RAM (addresses `0x80..=0xFF`); [`AtariEnv::ram`] copies
//! them out of ALE (`getRAM()`, the array ale-py's `env.unwrapped.ale.getRAM()` returns:
//! index `i` is address `0x80 + i`).
//!
//! [`RamAnnotation`]s name some of those bytes, from the AtariARI benchmark's
//! `atariari/benchmark/ram_annotations.py` (Anand et al. 2019, "Unsupervised State
//! Representation Learning in Atari"), with its variable names, lists flattened as it does
//! (`enemy_car_x` at `range(108, 118)` becomes `enemy_car_x_0` ..= `enemy_car_x_9`). Only
//! Freeway's is here ([`FREEWAY`]): of this crate's games AtariARI annotates Freeway, Pong,
//! Breakout and H.E.R.O., and only Freeway's annotation is used (and checked by tests);
//! [`ram_annotation`] of any other id is an [`AtariError::NoRamAnnotation`].
//!
//! [`AtariEnv::ram`]: crate::AtariEnv::ram

use crate::env::AtariError;
use crate::games;

/// Bytes of the console's RAM.
pub const RAM_SIZE: usize = 128;

/// One annotated RAM byte.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RamVariable {
    /// AtariARI's name of the variable (lists flattened: `enemy_car_x_3`).
    pub name: &'static str,
    /// Index into the RAM array ([`RAM_SIZE`] bytes; address `0x80 + index`).
    pub index: usize,
}

/// The annotated RAM bytes of one game.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RamAnnotation {
    /// The game's id, as in [`games::GAMES`].
    pub id: &'static str,
    /// The variables, in AtariARI's order.
    pub variables: &'static [RamVariable],
}

impl RamAnnotation {
    /// The values of the variables in `ram`, in [`RamAnnotation::variables`] order, written
    /// into `out`.
    ///
    /// # Errors
    /// [`AtariError::InvalidOptions`] when `out` does not have one entry per variable
    /// (nothing is written).
    pub fn values_into(&self, ram: &[u8; RAM_SIZE], out: &mut [u8]) -> Result<(), AtariError> {
        if out.len() != self.variables.len() {
            return Err(AtariError::InvalidOptions(format!(
                "{} has {} annotated RAM variables, the buffer has room for {}",
                self.id,
                self.variables.len(),
                out.len()
            )));
        }
        for (o, v) in out.iter_mut().zip(self.variables) {
            *o = ram[v.index];
        }
        Ok(())
    }

    /// The variable called `name`, if annotated.
    pub fn variable(&self, name: &str) -> Option<&'static RamVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// Freeway's AtariARI annotation: `player_y=14, score=103, enemy_car_x=range(108, 118)`.
pub const FREEWAY: RamAnnotation = RamAnnotation {
    id: "FreewayNoFrameskip-v4",
    variables: &[
        RamVariable {
            name: "player_y",
            index: FreewayRam::PLAYER_Y,
        },
        RamVariable {
            name: "score",
            index: FreewayRam::SCORE,
        },
        RamVariable {
            name: "enemy_car_x_0",
            index: FreewayRam::CAR_X,
        },
        RamVariable {
            name: "enemy_car_x_1",
            index: FreewayRam::CAR_X + 1,
        },
        RamVariable {
            name: "enemy_car_x_2",
            index: FreewayRam::CAR_X + 2,
        },
        RamVariable {
            name: "enemy_car_x_3",
            index: FreewayRam::CAR_X + 3,
        },
        RamVariable {
            name: "enemy_car_x_4",
            index: FreewayRam::CAR_X + 4,
        },
        RamVariable {
            name: "enemy_car_x_5",
            index: FreewayRam::CAR_X + 5,
        },
        RamVariable {
            name: "enemy_car_x_6",
            index: FreewayRam::CAR_X + 6,
        },
        RamVariable {
            name: "enemy_car_x_7",
            index: FreewayRam::CAR_X + 7,
        },
        RamVariable {
            name: "enemy_car_x_8",
            index: FreewayRam::CAR_X + 8,
        },
        RamVariable {
            name: "enemy_car_x_9",
            index: FreewayRam::CAR_X + 9,
        },
    ],
};

/// Every annotation of this crate.
pub const RAM_ANNOTATIONS: &[RamAnnotation] = &[FREEWAY];

/// The RAM annotation of the game registered under `id`.
///
/// # Errors
/// [`AtariError::UnknownEnv`] for an id that is not a game of this crate,
/// [`AtariError::NoRamAnnotation`] for a game without an annotation here.
pub fn ram_annotation(id: &str) -> Result<&'static RamAnnotation, AtariError> {
    if games::game(id).is_none() {
        return Err(AtariError::UnknownEnv {
            id: id.to_string(),
            known: games::ids().collect::<Vec<_>>().join(", "),
        });
    }
    RAM_ANNOTATIONS
        .iter()
        .find(|a| a.id == id)
        .ok_or_else(|| AtariError::NoRamAnnotation {
            id: id.to_string(),
            annotated: RAM_ANNOTATIONS
                .iter()
                .map(|a| a.id)
                .collect::<Vec<_>>()
                .join(", "),
        })
}

/// Freeway's annotated state, decoded from its RAM ([`FREEWAY`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FreewayRam {
    /// The chicken's vertical position (`player_y`): low on the bottom sidewalk where it
    /// starts, growing as it crosses upwards (a car that hits it knocks it back down).
    pub player_y: u8,
    /// The score (`score`): crossings so far as two BCD digits, the byte ALE's Freeway
    /// reward reads (`getDecimalScore(103)`); [`FreewayRam::score_value`] decodes it.
    pub score: u8,
    /// The ten cars' horizontal positions (`enemy_car_x_0` ..= `enemy_car_x_9`).
    pub car_x: [u8; FreewayRam::CARS],
}

impl FreewayRam {
    /// RAM index of `player_y`.
    pub const PLAYER_Y: usize = 14;
    /// RAM index of `score`.
    pub const SCORE: usize = 103;
    /// RAM index of the first car's `x`; the cars follow it.
    pub const CAR_X: usize = 108;
    /// Cars (lanes) on the road.
    pub const CARS: usize = 10;

    /// The score as a number: the two BCD digits of [`FreewayRam::score`].
    pub fn score_value(&self) -> u32 {
        u32::from(self.score >> 4) * 10 + u32::from(self.score & 0x0f)
    }

    /// The annotated bytes of `ram`.
    pub fn decode(ram: &[u8; RAM_SIZE]) -> Self {
        let mut car_x = [0; Self::CARS];
        car_x.copy_from_slice(&ram[Self::CAR_X..Self::CAR_X + Self::CARS]);
        Self {
            player_y: ram[Self::PLAYER_Y],
            score: ram[Self::SCORE],
            car_x,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn freeways_table_is_atariaris_indices_in_its_order() {
        let indices: Vec<usize> = FREEWAY.variables.iter().map(|v| v.index).collect();
        let mut want = vec![14, 103];
        want.extend(108..118);
        assert_eq!(indices, want);
        assert_eq!(
            FREEWAY.variable("enemy_car_x_9").map(|v| v.index),
            Some(117)
        );
        assert!(FREEWAY.variables.iter().all(|v| v.index < RAM_SIZE));
    }

    #[test]
    fn decoding_reads_the_annotated_bytes() {
        let ram: [u8; RAM_SIZE] = std::array::from_fn(|i| i as u8);
        let state = FreewayRam::decode(&ram);
        assert_eq!((state.player_y, state.score), (14, 103));
        assert_eq!(state.car_x, std::array::from_fn(|i| 108 + i as u8));
        // 103 = 0x67: BCD digits 6 and 7.
        assert_eq!(state.score_value(), 67);
        let mut values = [0; 12];
        FREEWAY.values_into(&ram, &mut values).unwrap();
        assert_eq!(values[..2], [14, 103]);
        assert!(FREEWAY.values_into(&ram, &mut [0; 3]).is_err());
    }

    #[test]
    fn games_without_an_annotation_and_unknown_ids_are_errors() {
        assert_eq!(ram_annotation("FreewayNoFrameskip-v4").unwrap(), &FREEWAY);
        let err = ram_annotation("AlienNoFrameskip-v4").unwrap_err();
        assert!(matches!(err, AtariError::NoRamAnnotation { .. }), "{err}");
        let msg = err.to_string();
        assert!(
            msg.contains("AlienNoFrameskip-v4") && msg.contains("FreewayNoFrameskip-v4"),
            "{msg}"
        );
        assert!(matches!(
            ram_annotation("Freeway-v5"),
            Err(AtariError::UnknownEnv { .. })
        ));
    }
}
