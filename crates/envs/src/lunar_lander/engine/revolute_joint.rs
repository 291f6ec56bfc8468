//! The members of `b2RevoluteJoint` (`b2_revolute_joint.h`) for both versions the engine
//! runs: box2d-rs's 2.4.1 joint ([`super::revolute_joint_24`]) and Box2D 2.3's
//! ([`super::revolute_joint_23`], the default, what Gymnasium's pybox2d runs). One joint
//! carries the fields of both; `v23` says which version's constraints solve it.

use box2d_rs::b2_math::{B2Mat22, B2Mat33, B2Vec3, B2vec2};

use super::revolute_joint_23::LimitState;

/// The 2.4.1 revolute joint of box2d-rs, with Box2D 2.3's limit state.
#[derive(Debug, Clone, Default)]
pub(super) struct RevoluteJoint {
    pub(super) body_a: usize,
    pub(super) body_b: usize,
    pub(super) local_anchor_a: B2vec2,
    pub(super) local_anchor_b: B2vec2,
    pub(super) reference_angle: f32,
    pub(super) lower_angle: f32,
    pub(super) upper_angle: f32,
    pub(super) max_motor_torque: f32,
    pub(super) motor_speed: f32,
    pub(super) enable_limit: bool,
    pub(super) impulse: B2vec2,
    pub(super) motor_impulse: f32,
    pub(super) lower_impulse: f32,
    pub(super) upper_impulse: f32,
    pub(super) island_flag: bool,
    pub(super) index_a: usize,
    pub(super) index_b: usize,
    pub(super) local_center_a: B2vec2,
    pub(super) local_center_b: B2vec2,
    pub(super) inv_mass_a: f32,
    pub(super) inv_mass_b: f32,
    pub(super) inv_ia: f32,
    pub(super) inv_ib: f32,
    pub(super) r_a: B2vec2,
    pub(super) r_b: B2vec2,
    /// Box2D 2.3's revolute joint (the default); `false`: box2d-rs's 2.4.1 joint.
    pub(super) v23: bool,
    /// 2.3: the limit state chosen at the start of the step.
    pub(super) limit_state: LimitState,
    /// 2.3: accumulated point (x, y) and limit (z) impulse.
    pub(super) impulse3: B2Vec3,
    /// 2.3: the 3×3 effective mass of point + limit.
    pub(super) mass3: B2Mat33,
    /// 2.3: `cross(ey, ez)`, `1 / det` of `mass3` and `1 / det` of its upper 2×2, as
    /// `B2Mat33::solve33` / `solve22` compute them, hoisted out of the iterations (the
    /// same operations on the same values, so the same bits).
    pub(super) mass3_eyez: B2Vec3,
    pub(super) mass3_det_inv: f32,
    pub(super) mass2_det_inv: f32,
    pub(super) k: B2Mat22,
    /// `1 / det(k)` as `B2Mat22::solve` computes it (0 for a singular `k`), hoisted out
    /// of the velocity iterations: the same operations on the same values.
    pub(super) k_det_inv: f32,
    pub(super) angle: f32,
    pub(super) axial_mass: f32,
}
