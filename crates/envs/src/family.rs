//! [`EnvFamily`]: which family of environments an id names, the one place that reads an
//! id's shape.
//!
//! The project's environments come from three crates: the Gymnasium ports of this crate
//! (`CartPole-v0`, ...), the grid mazes of `xlvin-maze` (`Maze{n}x{n}-v0`) and the Atari
//! games of `xlvin-atari` (`<Game>NoFrameskip-v4`). The agents pick their encoder by
//! family and the trainer its environment source; both ask [`EnvFamily::of`]. Whether the
//! id names an environment that exists (a registered id, a known game) is for the crate
//! that makes it to say: this type reads only the shape of the id, so that it can live
//! below every crate that needs it, the optional, GPL-licensed `xlvin-atari` included.

/// Shape of an Atari observation, `[frames, height, width]`: `FrameStackObservation(4)`
/// over `AtariPreprocessing(screen_size=84, grayscale_obs=True)` (Gymnasium's wrappers,
/// as the DQN papers preprocess). `xlvin-atari` builds its frames to this shape.
pub const ATARI_OBS_SHAPE: [usize; 3] = [4, 84, 84];

/// Length of a flat Atari observation, `4 * 84 * 84` = 28,224 values.
pub const ATARI_OBS_LEN: usize = ATARI_OBS_SHAPE[0] * ATARI_OBS_SHAPE[1] * ATARI_OBS_SHAPE[2];

/// The family an environment id belongs to, read from the id alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnvFamily {
    /// A Gymnasium id served by this crate's registry (`CartPole-v0`, `LunarLander-v3`),
    /// or any id of no other family (the registry then says whether it exists).
    Gymnasium,
    /// A grid maze of `xlvin-maze`, `Maze{n}x{n}-v0`, with its side `n` (at least 2).
    Maze {
        /// Side of the square grid.
        size: usize,
    },
    /// An Atari game of `xlvin-atari`, `<Game>NoFrameskip-v4`; its observation is
    /// [`ATARI_OBS_SHAPE`].
    Atari,
}

impl EnvFamily {
    /// The family of `id`: `Maze{n}x{n}-v0` (both sides equal, `n >= 2`) is a maze, an id
    /// ending in `NoFrameskip-v4` an Atari game, anything else Gymnasium.
    pub fn of(id: &str) -> Self {
        if let Some(size) = maze_side(id) {
            Self::Maze { size }
        } else if id.ends_with("NoFrameskip-v4") {
            Self::Atari
        } else {
            Self::Gymnasium
        }
    }

    /// The side of the maze, for a maze.
    pub fn maze_size(self) -> Option<usize> {
        match self {
            Self::Maze { size } => Some(size),
            _ => None,
        }
    }

    /// Whether this is a maze.
    pub fn is_maze(self) -> bool {
        matches!(self, Self::Maze { .. })
    }

    /// Whether this is an Atari game.
    pub fn is_atari(self) -> bool {
        self == Self::Atari
    }
}

/// The side `n` of `Maze{n}x{n}-v0`.
fn maze_side(id: &str) -> Option<usize> {
    let rest = id.strip_prefix("Maze")?.strip_suffix("-v0")?;
    let (a, b) = rest.split_once('x')?;
    let n: usize = a.parse().ok()?;
    (b.parse::<usize>().ok()? == n && n >= 2).then_some(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maze_ids_name_their_side_and_malformed_ones_are_no_maze() {
        assert_eq!(EnvFamily::of("Maze8x8-v0"), EnvFamily::Maze { size: 8 });
        assert_eq!(EnvFamily::of("Maze16x16-v0").maze_size(), Some(16));
        for bad in [
            "Maze8x9-v0",
            "Maze1x1-v0",
            "Maze8x8-v1",
            "Mazex8-v0",
            "maze8x8-v0",
        ] {
            assert_eq!(EnvFamily::of(bad), EnvFamily::Gymnasium, "{bad}");
        }
    }

    #[test]
    fn atari_ids_end_in_no_frameskip_v4_and_everything_else_is_gymnasium() {
        assert!(EnvFamily::of("PongNoFrameskip-v4").is_atari());
        assert!(EnvFamily::of("FreewayNoFrameskip-v4").is_atari());
        assert_eq!(EnvFamily::of("CartPole-v0"), EnvFamily::Gymnasium);
        assert_eq!(EnvFamily::of("Pong-v4"), EnvFamily::Gymnasium);
        assert_eq!(ATARI_OBS_LEN, 28_224);
    }
}
