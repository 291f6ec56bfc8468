//! Box2D 2.4.1's `b2_island.cpp` (box2d-rs `private/dynamics/b2_island.rs`):
//! `b2Island::Solve` (integrate velocities, contact and joint velocity iterations,
//! integrate positions with the translation and rotation caps, position iterations,
//! sleeping) and `b2Island::SolveTOI` (the sub-step after a time-of-impact event). The
//! island's bodies, contacts and joints are the world's scratch lists, filled by
//! [`super::world`].
//!
//! One restructuring, no reordering: in flight (no contact, the two leg joints on one
//! hull) the velocity iterations keep the three bodies' velocities in locals across the
//! iterations; the float operations and their order are those of the general loop.

use box2d_rs::b2_common::{
    B2_ANGULAR_SLEEP_TOLERANCE, B2_LINEAR_SLEEP_TOLERANCE, B2_MAX_ROTATION,
    B2_MAX_ROTATION_SQUARED, B2_MAX_TRANSLATION, B2_MAX_TRANSLATION_SQUARED, B2_TIME_TO_SLEEP,
};
use box2d_rs::b2_math::{b2_abs, b2_dot, b2_min};

use super::revolute_joint_24::revolute_solve_velocity;
use super::time_step::{Position, StepInfo, Velocity};
use super::world::Core;

impl Core {
    /// Whether the island's joints are two joints on one hull and two distinct legs.
    fn two_legs_on_one_hull(&self) -> bool {
        if self.island_joints.len() != 2 {
            return false;
        }
        let (a, b) = (
            &self.joints[self.island_joints[0]],
            &self.joints[self.island_joints[1]],
        );
        a.index_a == b.index_a
            && a.index_b != b.index_b
            && a.index_a != a.index_b
            && b.index_a != b.index_b
    }

    /// `b2Island::Solve`.
    pub(super) fn solve_island(&mut self, step: &StepInfo) {
        let h = step.dt;
        for (i, &b) in self.island_bodies.iter().enumerate() {
            let body = &mut self.bodies[b];
            let c = body.sweep.c;
            let a = body.sweep.a;
            let mut v = body.v;
            let mut w = body.w;
            body.sweep.c0 = body.sweep.c;
            body.sweep.a0 = body.sweep.a;
            if body.dynamic {
                v += h * body.inv_mass * (1.0 * body.mass * self.gravity + body.force);
                w += h * body.inv_i * body.torque;
                v *= 1.0 / (1.0 + h * 0.0);
                w *= 1.0 / (1.0 + h * 0.0);
            }
            self.positions[i] = Position { c, a };
            self.velocities[i] = Velocity { v, w };
        }
        self.build_constraints(step);
        self.initialize_velocity_constraints();
        if step.warm_starting {
            self.warm_start();
        }
        for k in 0..self.island_joints.len() {
            let j = self.island_joints[k];
            self.joint_init_velocity(j, step);
        }
        if self.vcs.is_empty() && self.two_legs_on_one_hull() {
            // In flight: no contacts, the two leg joints share the hull. The same
            // operations in the same order, with the three velocities held in locals
            // across the iterations (no store/load round trip per joint).
            let (k0, k1) = (self.island_joints[0], self.island_joints[1]);
            let (mut j0, mut j1) = (self.joints[k0].clone(), self.joints[k1].clone());
            let mut hull = self.velocities[j0.index_a];
            let mut leg0 = self.velocities[j0.index_b];
            let mut leg1 = self.velocities[j1.index_b];
            for _ in 0..step.velocity_iterations {
                revolute_solve_velocity(&mut j0, step, &mut hull, &mut leg0);
                revolute_solve_velocity(&mut j1, step, &mut hull, &mut leg1);
            }
            self.velocities[j0.index_a] = hull;
            self.velocities[j0.index_b] = leg0;
            self.velocities[j1.index_b] = leg1;
            self.joints[k0] = j0;
            self.joints[k1] = j1;
        } else {
            for _ in 0..step.velocity_iterations {
                for k in 0..self.island_joints.len() {
                    let j = self.island_joints[k];
                    self.joint_solve_velocity(j, step);
                }
                self.solve_velocity_constraints();
            }
        }
        self.store_impulses();
        for i in 0..self.island_bodies.len() {
            let Position { mut c, mut a } = self.positions[i];
            let Velocity { mut v, mut w } = self.velocities[i];
            let translation = h * v;
            if b2_dot(translation, translation) > B2_MAX_TRANSLATION_SQUARED {
                let ratio = B2_MAX_TRANSLATION / translation.length();
                v *= ratio;
            }
            let rotation = h * w;
            if rotation * rotation > B2_MAX_ROTATION_SQUARED {
                let ratio = B2_MAX_ROTATION / b2_abs(rotation);
                w *= ratio;
            }
            c += h * v;
            a += h * w;
            self.positions[i] = Position { c, a };
            self.velocities[i] = Velocity { v, w };
        }
        let mut position_solved = false;
        for _ in 0..step.position_iterations {
            let contacts_okay = self.solve_position_constraints(None);
            let mut joints_okay = true;
            for k in 0..self.island_joints.len() {
                let j = self.island_joints[k];
                let ok = self.joint_solve_position(j);
                joints_okay = joints_okay && ok;
            }
            if contacts_okay && joints_okay {
                position_solved = true;
                break;
            }
        }
        for (i, &b) in self.island_bodies.iter().enumerate() {
            let body = &mut self.bodies[b];
            body.sweep.c = self.positions[i].c;
            body.sweep.a = self.positions[i].a;
            body.v = self.velocities[i].v;
            body.w = self.velocities[i].w;
            body.synchronize_transform();
        }
        let mut min_sleep_time = f32::MAX;
        let lin_tol_sqr = B2_LINEAR_SLEEP_TOLERANCE * B2_LINEAR_SLEEP_TOLERANCE;
        let ang_tol_sqr = B2_ANGULAR_SLEEP_TOLERANCE * B2_ANGULAR_SLEEP_TOLERANCE;
        for &b in &self.island_bodies {
            let body = &mut self.bodies[b];
            if !body.dynamic {
                continue;
            }
            if body.w * body.w > ang_tol_sqr || b2_dot(body.v, body.v) > lin_tol_sqr {
                body.sleep_time = 0.0;
                min_sleep_time = 0.0;
            } else {
                body.sleep_time += h;
                min_sleep_time = b2_min(min_sleep_time, body.sleep_time);
            }
        }
        if min_sleep_time >= B2_TIME_TO_SLEEP && position_solved {
            for &b in &self.island_bodies {
                self.bodies[b].set_awake(false);
            }
        }
    }

    /// `b2Island::SolveTOI`.
    pub(super) fn solve_island_toi(&mut self, sub_step: &StepInfo, toi_a: usize, toi_b: usize) {
        for (i, &b) in self.island_bodies.iter().enumerate() {
            let body = &self.bodies[b];
            self.positions[i] = Position {
                c: body.sweep.c,
                a: body.sweep.a,
            };
            self.velocities[i] = Velocity {
                v: body.v,
                w: body.w,
            };
        }
        self.build_constraints(sub_step);
        for _ in 0..sub_step.position_iterations {
            if self.solve_position_constraints(Some((toi_a, toi_b))) {
                break;
            }
        }
        let (ba, bb) = (self.island_bodies[toi_a], self.island_bodies[toi_b]);
        self.bodies[ba].sweep.c0 = self.positions[toi_a].c;
        self.bodies[ba].sweep.a0 = self.positions[toi_a].a;
        self.bodies[bb].sweep.c0 = self.positions[toi_b].c;
        self.bodies[bb].sweep.a0 = self.positions[toi_b].a;
        self.initialize_velocity_constraints();
        for _ in 0..sub_step.velocity_iterations {
            self.solve_velocity_constraints();
        }
        let h = sub_step.dt;
        for i in 0..self.island_bodies.len() {
            let Position { mut c, mut a } = self.positions[i];
            let Velocity { mut v, mut w } = self.velocities[i];
            let translation = h * v;
            if b2_dot(translation, translation) > B2_MAX_TRANSLATION_SQUARED {
                let ratio = B2_MAX_TRANSLATION / translation.length();
                v *= ratio;
            }
            let rotation = h * w;
            if rotation * rotation > B2_MAX_ROTATION_SQUARED {
                let ratio = B2_MAX_ROTATION / b2_abs(rotation);
                w *= ratio;
            }
            c += h * v;
            a += h * w;
            self.positions[i] = Position { c, a };
            self.velocities[i] = Velocity { v, w };
            let body = &mut self.bodies[self.island_bodies[i]];
            body.sweep.c = c;
            body.sweep.a = a;
            body.v = v;
            body.w = w;
            body.synchronize_transform();
        }
    }
}
