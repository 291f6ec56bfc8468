//! Box2D 2.3's `Box2D/Dynamics/Joints/b2RevoluteJoint.cpp` (the version pybox2d 2.3.10
//! bundles, what Gymnasium runs): `b2LimitState`, `InitVelocityConstraints` (the limit
//! state chosen from the joint angle at the start of the step, point and limit sharing
//! one 3×3 effective mass), `SolveVelocityConstraints` (motor, then point and limit by a
//! 3×3 block solve with the 2×2 fallback) and `SolvePositionConstraints` (limit
//! correction by the limit state, then the point). `b2Mat33::Solve33` / `Solve22` are
//! restated with their determinants hoisted out of the iterations (the same operations on
//! the same values, so the same bits).

use box2d_rs::b2_common::{B2_ANGULAR_SLOP, B2_LINEAR_SLOP, B2_MAX_ANGULAR_CORRECTION};
use box2d_rs::b2_math::{
    B2Mat22, B2Rot, B2Vec3, B2vec2, b2_abs, b2_clamp, b2_cross, b2_cross_scalar_by_vec,
    b2_cross_vec3, b2_dot_vec3, b2_mul_rot_by_vec2,
};

use super::revolute_joint::RevoluteJoint;
use super::time_step::{Position, StepInfo, Velocity};
use super::world::Core;

/// Box2D 2.3's `b2LimitState`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) enum LimitState {
    #[default]
    Inactive,
    AtLower,
    AtUpper,
    Equal,
}

impl Core {
    /// Box2D 2.3's `b2RevoluteJoint::InitVelocityConstraints` (what pybox2d 2.3.10 runs):
    /// the limit state is chosen from the joint angle at the start of the step, and the
    /// point and limit constraints share one 3×3 effective mass.
    pub(super) fn joint_init_velocity_23(&mut self, k: usize, step: &StepInfo) {
        let (ba, bb) = (self.joints[k].body_a, self.joints[k].body_b);
        let j = &mut self.joints[k];
        let (body_a, body_b) = (&self.bodies[ba], &self.bodies[bb]);
        j.index_a = body_a.island_index;
        j.index_b = body_b.island_index;
        j.local_center_a = body_a.sweep.local_center;
        j.local_center_b = body_b.sweep.local_center;
        j.inv_mass_a = body_a.inv_mass;
        j.inv_mass_b = body_b.inv_mass;
        j.inv_ia = body_a.inv_i;
        j.inv_ib = body_b.inv_i;
        let a_a = self.positions[j.index_a].a;
        let a_b = self.positions[j.index_b].a;
        let Velocity {
            v: mut v_a,
            w: mut w_a,
        } = self.velocities[j.index_a];
        let Velocity {
            v: mut v_b,
            w: mut w_b,
        } = self.velocities[j.index_b];
        let (q_a, q_b) = (B2Rot::new(a_a), B2Rot::new(a_b));
        j.r_a = b2_mul_rot_by_vec2(q_a, j.local_anchor_a - j.local_center_a);
        j.r_b = b2_mul_rot_by_vec2(q_b, j.local_anchor_b - j.local_center_b);
        let (m_a, m_b, i_a, i_b) = (j.inv_mass_a, j.inv_mass_b, j.inv_ia, j.inv_ib);
        let fixed_rotation = i_a + i_b == 0.0;
        let (r_a, r_b) = (j.r_a, j.r_b);
        j.mass3.ex.x = m_a + m_b + r_a.y * r_a.y * i_a + r_b.y * r_b.y * i_b;
        j.mass3.ey.x = -r_a.y * r_a.x * i_a - r_b.y * r_b.x * i_b;
        j.mass3.ez.x = -r_a.y * i_a - r_b.y * i_b;
        j.mass3.ex.y = j.mass3.ey.x;
        j.mass3.ey.y = m_a + m_b + r_a.x * r_a.x * i_a + r_b.x * r_b.x * i_b;
        j.mass3.ez.y = r_a.x * i_a + r_b.x * i_b;
        j.mass3.ex.z = j.mass3.ez.x;
        j.mass3.ey.z = j.mass3.ez.y;
        j.mass3.ez.z = i_a + i_b;
        j.mass3_eyez = b2_cross_vec3(j.mass3.ey, j.mass3.ez);
        let mut det = b2_dot_vec3(j.mass3.ex, j.mass3_eyez);
        if det != 0.0 {
            det = 1.0 / det;
        }
        j.mass3_det_inv = det;
        let (a11, a12, a21, a22) = (j.mass3.ex.x, j.mass3.ey.x, j.mass3.ex.y, j.mass3.ey.y);
        let mut det2 = a11 * a22 - a12 * a21;
        if det2 != 0.0 {
            det2 = 1.0 / det2;
        }
        j.mass2_det_inv = det2;
        j.axial_mass = i_a + i_b; // m_motorMass
        if j.axial_mass > 0.0 {
            j.axial_mass = 1.0 / j.axial_mass;
        }
        if fixed_rotation {
            j.motor_impulse = 0.0;
        }
        if j.enable_limit && !fixed_rotation {
            let joint_angle = a_b - a_a - j.reference_angle;
            if b2_abs(j.upper_angle - j.lower_angle) < 2.0 * B2_ANGULAR_SLOP {
                j.limit_state = LimitState::Equal;
            } else if joint_angle <= j.lower_angle {
                if j.limit_state != LimitState::AtLower {
                    j.impulse3.z = 0.0;
                }
                j.limit_state = LimitState::AtLower;
            } else if joint_angle >= j.upper_angle {
                if j.limit_state != LimitState::AtUpper {
                    j.impulse3.z = 0.0;
                }
                j.limit_state = LimitState::AtUpper;
            } else {
                j.limit_state = LimitState::Inactive;
                j.impulse3.z = 0.0;
            }
        } else {
            j.limit_state = LimitState::Inactive;
        }
        if step.warm_starting {
            j.impulse3 *= step.dt_ratio;
            j.motor_impulse *= step.dt_ratio;
            let p = B2vec2::new(j.impulse3.x, j.impulse3.y);
            v_a -= m_a * p;
            w_a -= i_a * (b2_cross(j.r_a, p) + j.motor_impulse + j.impulse3.z);
            v_b += m_b * p;
            w_b += i_b * (b2_cross(j.r_b, p) + j.motor_impulse + j.impulse3.z);
        } else {
            j.impulse3 = B2Vec3::new(0.0, 0.0, 0.0);
            j.motor_impulse = 0.0;
        }
        self.velocities[j.index_a] = Velocity { v: v_a, w: w_a };
        self.velocities[j.index_b] = Velocity { v: v_b, w: w_b };
    }

    /// Box2D 2.3's `b2RevoluteJoint::SolvePositionConstraints`.
    pub(super) fn joint_solve_position_23(&mut self, k: usize) -> bool {
        let j = &self.joints[k];
        let Position {
            c: mut c_a,
            a: mut a_a,
        } = self.positions[j.index_a];
        let Position {
            c: mut c_b,
            a: mut a_b,
        } = self.positions[j.index_b];
        let mut angular_error = 0.0f32;
        let fixed_rotation = j.inv_ia + j.inv_ib == 0.0;
        if j.enable_limit && j.limit_state != LimitState::Inactive && !fixed_rotation {
            let angle = a_b - a_a - j.reference_angle;
            let mut limit_impulse = 0.0f32;
            match j.limit_state {
                LimitState::Equal => {
                    let c = b2_clamp(
                        angle - j.lower_angle,
                        -B2_MAX_ANGULAR_CORRECTION,
                        B2_MAX_ANGULAR_CORRECTION,
                    );
                    limit_impulse = -j.axial_mass * c;
                    angular_error = b2_abs(c);
                }
                LimitState::AtLower => {
                    let mut c = angle - j.lower_angle;
                    angular_error = -c;
                    c = b2_clamp(c + B2_ANGULAR_SLOP, -B2_MAX_ANGULAR_CORRECTION, 0.0);
                    limit_impulse = -j.axial_mass * c;
                }
                LimitState::AtUpper => {
                    let mut c = angle - j.upper_angle;
                    angular_error = c;
                    c = b2_clamp(c - B2_ANGULAR_SLOP, 0.0, B2_MAX_ANGULAR_CORRECTION);
                    limit_impulse = -j.axial_mass * c;
                }
                LimitState::Inactive => {}
            }
            a_a -= j.inv_ia * limit_impulse;
            a_b += j.inv_ib * limit_impulse;
        }
        let position_error;
        {
            let q_a = B2Rot::new(a_a);
            let q_b = B2Rot::new(a_b);
            let r_a = b2_mul_rot_by_vec2(q_a, j.local_anchor_a - j.local_center_a);
            let r_b = b2_mul_rot_by_vec2(q_b, j.local_anchor_b - j.local_center_b);
            let c = c_b + r_b - c_a - r_a;
            position_error = c.length();
            let (m_a, m_b, i_a, i_b) = (j.inv_mass_a, j.inv_mass_b, j.inv_ia, j.inv_ib);
            let mut k = B2Mat22::default();
            k.ex.x = m_a + m_b + i_a * r_a.y * r_a.y + i_b * r_b.y * r_b.y;
            k.ex.y = -i_a * r_a.x * r_a.y - i_b * r_b.x * r_b.y;
            k.ey.x = k.ex.y;
            k.ey.y = m_a + m_b + i_a * r_a.x * r_a.x + i_b * r_b.x * r_b.x;
            let impulse = -k.solve(c);
            c_a -= m_a * impulse;
            a_a -= i_a * b2_cross(r_a, impulse);
            c_b += m_b * impulse;
            a_b += i_b * b2_cross(r_b, impulse);
        }
        self.positions[j.index_a] = Position { c: c_a, a: a_a };
        self.positions[j.index_b] = Position { c: c_b, a: a_b };
        position_error <= B2_LINEAR_SLOP && angular_error <= B2_ANGULAR_SLOP
    }
}

/// `j.mass3.solve33(b)` with the hoisted determinant.
#[inline(always)]
fn solve33(j: &RevoluteJoint, b: B2Vec3) -> B2Vec3 {
    let (m, det) = (&j.mass3, j.mass3_det_inv);
    B2Vec3 {
        x: det * b2_dot_vec3(b, j.mass3_eyez),
        y: det * b2_dot_vec3(m.ex, b2_cross_vec3(b, m.ez)),
        z: det * b2_dot_vec3(m.ex, b2_cross_vec3(m.ey, b)),
    }
}

/// `j.mass3.solve22(b)` with the hoisted determinant.
#[inline(always)]
fn solve22(j: &RevoluteJoint, b: B2vec2) -> B2vec2 {
    let (m, det) = (&j.mass3, j.mass2_det_inv);
    let (a11, a12, a21, a22) = (m.ex.x, m.ey.x, m.ex.y, m.ey.y);
    B2vec2 {
        x: det * (a22 * b.x - a12 * b.y),
        y: det * (a11 * b.y - a21 * b.x),
    }
}

/// Box2D 2.3's `b2RevoluteJoint::SolveVelocityConstraints`: the motor, then point and
/// limit together (3×3 block solve, with the 2×2 fallback when the limit impulse would
/// change sign), or the point alone while the limit is inactive.
#[inline(always)]
pub(super) fn revolute_solve_velocity_23(
    j: &mut RevoluteJoint,
    step: &StepInfo,
    a: &mut Velocity,
    b: &mut Velocity,
) {
    let Velocity {
        v: mut v_a,
        w: mut w_a,
    } = *a;
    let Velocity {
        v: mut v_b,
        w: mut w_b,
    } = *b;
    let (m_a, m_b, i_a, i_b) = (j.inv_mass_a, j.inv_mass_b, j.inv_ia, j.inv_ib);
    let fixed_rotation = i_a + i_b == 0.0;
    if j.limit_state != LimitState::Equal && !fixed_rotation {
        let cdot = w_b - w_a - j.motor_speed;
        let mut impulse = -j.axial_mass * cdot;
        let old_impulse = j.motor_impulse;
        let max_impulse = step.dt * j.max_motor_torque;
        j.motor_impulse = b2_clamp(j.motor_impulse + impulse, -max_impulse, max_impulse);
        impulse = j.motor_impulse - old_impulse;
        w_a -= i_a * impulse;
        w_b += i_b * impulse;
    }
    if j.enable_limit && j.limit_state != LimitState::Inactive && !fixed_rotation {
        let cdot1 =
            v_b + b2_cross_scalar_by_vec(w_b, j.r_b) - v_a - b2_cross_scalar_by_vec(w_a, j.r_a);
        let cdot2 = w_b - w_a;
        let cdot = B2Vec3::new(cdot1.x, cdot1.y, cdot2);
        let mut impulse = -solve33(j, cdot);
        let reduce = match j.limit_state {
            LimitState::AtLower => j.impulse3.z + impulse.z < 0.0,
            LimitState::AtUpper => j.impulse3.z + impulse.z > 0.0,
            _ => false,
        };
        if reduce {
            let rhs = -cdot1 + j.impulse3.z * B2vec2::new(j.mass3.ez.x, j.mass3.ez.y);
            let reduced = solve22(j, rhs);
            impulse.x = reduced.x;
            impulse.y = reduced.y;
            impulse.z = -j.impulse3.z;
            j.impulse3.x += reduced.x;
            j.impulse3.y += reduced.y;
            j.impulse3.z = 0.0;
        } else {
            j.impulse3 += impulse;
        }
        let p = B2vec2::new(impulse.x, impulse.y);
        v_a -= m_a * p;
        w_a -= i_a * (b2_cross(j.r_a, p) + impulse.z);
        v_b += m_b * p;
        w_b += i_b * (b2_cross(j.r_b, p) + impulse.z);
    } else {
        let cdot =
            v_b + b2_cross_scalar_by_vec(w_b, j.r_b) - v_a - b2_cross_scalar_by_vec(w_a, j.r_a);
        let impulse = solve22(j, -cdot);
        j.impulse3.x += impulse.x;
        j.impulse3.y += impulse.y;
        v_a -= m_a * impulse;
        w_a -= i_a * b2_cross(j.r_a, impulse);
        v_b += m_b * impulse;
        w_b += i_b * b2_cross(j.r_b, impulse);
    }
    *a = Velocity { v: v_a, w: w_a };
    *b = Velocity { v: v_b, w: w_b };
}
