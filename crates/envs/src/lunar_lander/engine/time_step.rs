//! Box2D 2.4.1's `b2_time_step.h` (box2d-rs `b2_time_step.rs`): `b2TimeStep` (the step's
//! `dt`, its inverse, the warm-starting ratio and the iteration counts) and the island
//! solver's `b2Position` and `b2Velocity`.

use box2d_rs::b2_math::B2vec2;

#[derive(Debug, Clone, Copy)]
pub(super) struct StepInfo {
    pub(super) dt: f32,
    pub(super) inv_dt: f32,
    pub(super) dt_ratio: f32,
    pub(super) velocity_iterations: i32,
    pub(super) position_iterations: i32,
    pub(super) warm_starting: bool,
}

#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Position {
    pub(super) c: B2vec2,
    pub(super) a: f32,
}

#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Velocity {
    pub(super) v: B2vec2,
    pub(super) w: f32,
}
