//! Box2D 2.4.1's `b2_revolute_joint.cpp` (box2d-rs `private/dynamics/joints/b2_revolute_joint.rs`):
//! `InitVelocityConstraints`, `SolveVelocityConstraints` and `SolvePositionConstraints`
//! with 2.4's speculative lower and upper limits solved one after the other. Used only
//! with `Engine::box2d_rs_compat` (the differential test against `box2d_rs::B2world`);
//! each entry point hands a 2.3 joint (`v23`) to [`super::revolute_joint_23`].

use box2d_rs::b2_common::{B2_ANGULAR_SLOP, B2_LINEAR_SLOP, B2_MAX_ANGULAR_CORRECTION};
use box2d_rs::b2_math::{
    B2Mat22, B2Rot, B2vec2, b2_abs, b2_clamp, b2_cross, b2_cross_scalar_by_vec, b2_max,
    b2_mul_rot_by_vec2,
};

use super::revolute_joint::RevoluteJoint;
use super::revolute_joint_23::revolute_solve_velocity_23;
use super::time_step::{Position, StepInfo, Velocity};
use super::world::Core;

impl Core {
    /// `b2RevoluteJoint::InitVelocityConstraints` (box2d-rs 2.4.1).
    ///
    /// The limit: Box2D 2.3 decides at the start of each step whether the limit is active
    /// (`angle <= lower` or `angle >= upper`) and then only forbids the relative rotation
    /// from going further; 2.4's limit is always on and speculative (it stops a joint that
    /// would reach the limit during the step). `Engine::step` switches `enable_limit` to
    /// 2.3's state before the step, so the 2.4 equations compute what 2.3 computes (legs
    /// overshoot the limit by one step's travel and rest there, as in Gymnasium).
    pub(super) fn joint_init_velocity(&mut self, k: usize, step: &StepInfo) {
        if self.joints[k].v23 {
            return self.joint_init_velocity_23(k, step);
        }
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
        j.k.ex.x = m_a + m_b + j.r_a.y * j.r_a.y * i_a + j.r_b.y * j.r_b.y * i_b;
        j.k.ey.x = -j.r_a.y * j.r_a.x * i_a - j.r_b.y * j.r_b.x * i_b;
        j.k.ex.y = j.k.ey.x;
        j.k.ey.y = m_a + m_b + j.r_a.x * j.r_a.x * i_a + j.r_b.x * j.r_b.x * i_b;
        let mut det = j.k.ex.x * j.k.ey.y - j.k.ey.x * j.k.ex.y;
        if det != 0.0 {
            det = 1.0 / det;
        }
        j.k_det_inv = det;
        j.axial_mass = i_a + i_b;
        let fixed_rotation = if j.axial_mass > 0.0 {
            j.axial_mass = 1.0 / j.axial_mass;
            false
        } else {
            true
        };
        j.angle = a_b - a_a - j.reference_angle;
        if !j.enable_limit || fixed_rotation {
            j.lower_impulse = 0.0;
            j.upper_impulse = 0.0;
        }
        if fixed_rotation {
            j.motor_impulse = 0.0;
        }
        if step.warm_starting {
            j.impulse *= step.dt_ratio;
            j.motor_impulse *= step.dt_ratio;
            j.lower_impulse *= step.dt_ratio;
            j.upper_impulse *= step.dt_ratio;
            let axial_impulse = j.motor_impulse + j.lower_impulse - j.upper_impulse;
            let p = B2vec2::new(j.impulse.x, j.impulse.y);
            v_a -= m_a * p;
            w_a -= i_a * (b2_cross(j.r_a, p) + axial_impulse);
            v_b += m_b * p;
            w_b += i_b * (b2_cross(j.r_b, p) + axial_impulse);
        } else {
            j.impulse.set_zero();
            j.motor_impulse = 0.0;
            j.lower_impulse = 0.0;
            j.upper_impulse = 0.0;
        }
        self.velocities[j.index_a] = Velocity { v: v_a, w: w_a };
        self.velocities[j.index_b] = Velocity { v: v_b, w: w_b };
    }

    /// `b2RevoluteJoint::SolveVelocityConstraints` (box2d-rs 2.4.1).
    pub(super) fn joint_solve_velocity(&mut self, k: usize, step: &StepInfo) {
        let j = &mut self.joints[k];
        let mut a = self.velocities[j.index_a];
        let mut b = self.velocities[j.index_b];
        revolute_solve_velocity(j, step, &mut a, &mut b);
        self.velocities[j.index_a] = a;
        self.velocities[j.index_b] = b;
    }

    /// `b2RevoluteJoint::SolvePositionConstraints` (box2d-rs 2.4.1).
    pub(super) fn joint_solve_position(&mut self, k: usize) -> bool {
        if self.joints[k].v23 {
            return self.joint_solve_position_23(k);
        }
        let j = &self.joints[k];
        let Position {
            c: mut c_a,
            a: mut a_a,
        } = self.positions[j.index_a];
        let Position {
            c: mut c_b,
            a: mut a_b,
        } = self.positions[j.index_b];
        let (mut q_a, mut q_b) = (B2Rot::new(a_a), B2Rot::new(a_b));
        let mut angular_error = 0.0f32;
        let fixed_rotation = j.inv_ia + j.inv_ib == 0.0;
        if j.enable_limit && !fixed_rotation {
            let angle = a_b - a_a - j.reference_angle;
            let mut c = 0.0f32;
            if b2_abs(j.upper_angle - j.lower_angle) < 2.0 * B2_ANGULAR_SLOP {
                c = b2_clamp(
                    angle - j.lower_angle,
                    -B2_MAX_ANGULAR_CORRECTION,
                    B2_MAX_ANGULAR_CORRECTION,
                );
            } else if angle <= j.lower_angle {
                c = b2_clamp(
                    angle - j.lower_angle + B2_ANGULAR_SLOP,
                    -B2_MAX_ANGULAR_CORRECTION,
                    0.0,
                );
            } else if angle >= j.upper_angle {
                c = b2_clamp(
                    angle - j.upper_angle - B2_ANGULAR_SLOP,
                    0.0,
                    B2_MAX_ANGULAR_CORRECTION,
                );
            }
            let limit_impulse = -j.axial_mass * c;
            a_a -= j.inv_ia * limit_impulse;
            a_b += j.inv_ib * limit_impulse;
            angular_error = b2_abs(c);
        }
        let position_error;
        {
            q_a.set(a_a);
            q_b.set(a_b);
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

/// `b2RevoluteJoint::SolveVelocityConstraints` (box2d-rs 2.4.1) on the velocities of its
/// two bodies, which the caller may keep in registers across iterations.
#[inline(always)]
pub(super) fn revolute_solve_velocity(
    j: &mut RevoluteJoint,
    step: &StepInfo,
    a: &mut Velocity,
    b: &mut Velocity,
) {
    if j.v23 {
        return revolute_solve_velocity_23(j, step, a, b);
    }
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
    if !fixed_rotation {
        let cdot = w_b - w_a - j.motor_speed;
        let mut impulse = -j.axial_mass * cdot;
        let old_impulse = j.motor_impulse;
        let max_impulse = step.dt * j.max_motor_torque;
        j.motor_impulse = b2_clamp(j.motor_impulse + impulse, -max_impulse, max_impulse);
        impulse = j.motor_impulse - old_impulse;
        w_a -= i_a * impulse;
        w_b += i_b * impulse;
    }
    if j.enable_limit && !fixed_rotation {
        {
            let c = j.angle - j.lower_angle;
            let cdot = w_b - w_a;
            let mut impulse = -j.axial_mass * (cdot + b2_max(c, 0.0) * step.inv_dt);
            let old_impulse = j.lower_impulse;
            j.lower_impulse = b2_max(j.lower_impulse + impulse, 0.0);
            impulse = j.lower_impulse - old_impulse;
            w_a -= i_a * impulse;
            w_b += i_b * impulse;
        }
        {
            let c = j.upper_angle - j.angle;
            let cdot = w_a - w_b;
            let mut impulse = -j.axial_mass * (cdot + b2_max(c, 0.0) * step.inv_dt);
            let old_impulse = j.upper_impulse;
            j.upper_impulse = b2_max(j.upper_impulse + impulse, 0.0);
            impulse = j.upper_impulse - old_impulse;
            w_a += i_a * impulse;
            w_b -= i_b * impulse;
        }
    }
    {
        let cdot =
            v_b + b2_cross_scalar_by_vec(w_b, j.r_b) - v_a - b2_cross_scalar_by_vec(w_a, j.r_a);
        // j.k.solve(-cdot), with the determinant's inverse from init.
        let b = -cdot;
        let (a11, a12, a21, a22) = (j.k.ex.x, j.k.ey.x, j.k.ex.y, j.k.ey.y);
        let impulse = B2vec2 {
            x: j.k_det_inv * (a22 * b.x - a12 * b.y),
            y: j.k_det_inv * (a11 * b.y - a21 * b.x),
        };
        j.impulse.x += impulse.x;
        j.impulse.y += impulse.y;
        v_a -= m_a * impulse;
        w_a -= i_a * b2_cross(j.r_a, impulse);
        v_b += m_b * impulse;
        w_b += i_b * b2_cross(j.r_b, impulse);
    }
    *a = Velocity { v: v_a, w: w_a };
    *b = Velocity { v: v_b, w: w_b };
}
