//! Gymnasium's module constants (`gymnasium/envs/box2d/lunar_lander.py`), with units.
//! Lengths in the world are metres = pixels / [`SCALE`].

/// Simulation (and render) frames per second: one step is `1 / FPS` = 0.02 s.
pub const FPS: f64 = 50.0;
/// Pixels per metre; "affects how fast-paced the game is".
pub const SCALE: f64 = 30.0;
/// Main engine impulse scale (N·s per metre of nozzle offset, see `step`).
pub const MAIN_ENGINE_POWER: f64 = 13.0;
/// Side engine impulse scale.
pub const SIDE_ENGINE_POWER: f64 = 0.6;
/// Bound of each component of the initial random force on the lander, N.
pub const INITIAL_RANDOM: f64 = 1000.0;
/// Lander hull polygon, pixels (x right, y up), relative to the body origin.
pub const LANDER_POLY: [(f64, f64); 6] = [
    (-14.0, 17.0),
    (-17.0, 0.0),
    (-17.0, -10.0),
    (17.0, -10.0),
    (17.0, 0.0),
    (14.0, 17.0),
];
/// Horizontal distance of each leg from the body origin, pixels.
pub const LEG_AWAY: f64 = 20.0;
/// Vertical drop of the leg joint anchor, pixels.
pub const LEG_DOWN: f64 = 18.0;
/// Leg box half-width, pixels.
pub const LEG_W: f64 = 2.0;
/// Leg box half-height, pixels.
pub const LEG_H: f64 = 8.0;
/// Maximum torque of each leg's joint motor, N·m.
pub const LEG_SPRING_TORQUE: f64 = 40.0;
/// Height of the side engines' thrust point above the origin, pixels.
pub const SIDE_ENGINE_HEIGHT: f64 = 14.0;
/// Horizontal offset of the side engines, pixels.
pub const SIDE_ENGINE_AWAY: f64 = 12.0;
/// Vertical offset of the main engine below the origin, pixels.
pub const MAIN_ENGINE_Y_LOCATION: f64 = 4.0;
/// Viewport width, pixels (the world is `VIEWPORT_W / SCALE` = 20 m wide).
pub const VIEWPORT_W: f64 = 600.0;
/// Viewport height, pixels (`VIEWPORT_H / SCALE` = 13.33 m).
pub const VIEWPORT_H: f64 = 400.0;
/// Number of terrain chunk boundaries (`CHUNKS` in `reset`); 10 edges.
pub const CHUNKS: usize = 11;
/// Box2D velocity iterations per step (`6 * 30`).
pub const VELOCITY_ITERATIONS: i32 = 180;
/// Box2D position iterations per step (`2 * 30`).
pub const POSITION_ITERATIONS: i32 = 60;
/// Gymnasium's `TimeLimit` for `LunarLander-v3`.
pub const MAX_EPISODE_STEPS: usize = 1000;
