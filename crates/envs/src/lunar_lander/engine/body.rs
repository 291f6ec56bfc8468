//! Box2D 2.4.1's `b2_body.h` / `b2_body.cpp` (box2d-rs `private/dynamics/b2_body.rs`)
//! for the four bodies of the scene: the body data the world step reads and writes, and
//! `SetAwake`, `SynchronizeTransform`, `Advance`, `ResetMassData` (one fixture per body)
//! and `SynchronizeFixtures` (with `b2Fixture::Synchronize` of `b2_fixture.cpp`, which it
//! calls for the body's single fixture).

use box2d_rs::b2_broad_phase::B2broadPhase;
use box2d_rs::b2_collision::B2AABB;
use box2d_rs::b2_math::{
    B2Rot, B2Sweep, B2Transform, B2vec2, b2_cross_scalar_by_vec, b2_dot, b2_mul_rot_by_vec2,
    b2_mul_transform_by_vec2,
};
use box2d_rs::b2_shape::B2massData;

use super::N_CONTACTS;
use super::world::Core;

#[derive(Debug, Clone)]
pub(super) struct BodyData {
    pub(super) dynamic: bool,
    pub(super) xf: B2Transform,
    pub(super) sweep: B2Sweep,
    pub(super) v: B2vec2,
    pub(super) w: f32,
    pub(super) force: B2vec2,
    pub(super) torque: f32,
    pub(super) mass: f32,
    pub(super) inv_mass: f32,
    pub(super) i: f32,
    pub(super) inv_i: f32,
    pub(super) awake: bool,
    pub(super) sleep_time: f32,
    pub(super) island_flag: bool,
    pub(super) island_index: usize,
    /// Contact edges, front first (box2d-rs pushes new ones to the front): (slot, other).
    pub(super) contacts: Vec<(usize, usize)>,
    /// Joint edges, front first: (joint, other).
    pub(super) joints: Vec<(usize, usize)>,
    /// Fixtures of the body.
    pub(super) fixture: usize,
}

impl BodyData {
    pub(super) fn new(dynamic: bool, position: B2vec2, angle: f32) -> Self {
        let xf = B2Transform {
            p: position,
            q: B2Rot::new(angle),
        };
        let sweep = B2Sweep {
            local_center: B2vec2::zero(),
            c0: xf.p,
            c: xf.p,
            a0: angle,
            a: angle,
            alpha0: 0.0,
        };
        BodyData {
            dynamic,
            xf,
            sweep,
            v: B2vec2::zero(),
            w: 0.0,
            force: B2vec2::zero(),
            torque: 0.0,
            mass: 0.0,
            inv_mass: 0.0,
            i: 0.0,
            inv_i: 0.0,
            awake: dynamic,
            sleep_time: 0.0,
            island_flag: false,
            island_index: 0,
            contacts: Vec::with_capacity(N_CONTACTS),
            joints: Vec::with_capacity(2),
            fixture: 0,
        }
    }

    /// `b2Body::SetAwake`.
    pub(super) fn set_awake(&mut self, flag: bool) {
        if !self.dynamic {
            return;
        }
        if flag {
            self.awake = true;
            self.sleep_time = 0.0;
        } else {
            self.awake = false;
            self.sleep_time = 0.0;
            self.v = B2vec2::zero();
            self.w = 0.0;
            self.force = B2vec2::zero();
            self.torque = 0.0;
        }
    }

    pub(super) fn synchronize_transform(&mut self) {
        self.xf.q.set(self.sweep.a);
        self.xf.p = self.sweep.c - b2_mul_rot_by_vec2(self.xf.q, self.sweep.local_center);
    }

    pub(super) fn advance(&mut self, alpha: f32) {
        self.sweep.advance(alpha);
        self.sweep.c = self.sweep.c0;
        self.sweep.a = self.sweep.a0;
        self.xf.q.set(self.sweep.a);
        self.xf.p = self.sweep.c - b2_mul_rot_by_vec2(self.xf.q, self.sweep.local_center);
    }

    /// `b2Body::ResetMassData` for one fixture of `density`.
    pub(super) fn reset_mass_data(&mut self, mass_data: &B2massData) {
        self.mass = 0.0;
        self.inv_mass = 0.0;
        self.i = 0.0;
        self.inv_i = 0.0;
        self.sweep.local_center.set_zero();
        let mut local_center = B2vec2::zero();
        self.mass += mass_data.mass;
        local_center += mass_data.mass * mass_data.center;
        self.i += mass_data.i;
        if self.mass > 0.0 {
            self.inv_mass = 1.0 / self.mass;
            local_center *= self.inv_mass;
        }
        if self.i > 0.0 {
            self.i -= self.mass * b2_dot(local_center, local_center);
            self.inv_i = 1.0 / self.i;
        } else {
            self.i = 0.0;
            self.inv_i = 0.0;
        }
        let old_center = self.sweep.c;
        self.sweep.local_center = local_center;
        self.sweep.c0 = b2_mul_transform_by_vec2(self.xf, self.sweep.local_center);
        self.sweep.c = self.sweep.c0;
        self.v += b2_cross_scalar_by_vec(self.w, self.sweep.c - old_center);
    }
}

/// `b2Body::SynchronizeFixtures` for body `b`'s single fixture.
pub(super) fn synchronize_fixtures(core: &mut Core, bp: &mut B2broadPhase<usize>, b: usize) {
    let body = &core.bodies[b];
    let xf1 = if body.awake {
        let mut xf1 = B2Transform::default();
        xf1.q.set(body.sweep.a0);
        xf1.p = body.sweep.c0 - b2_mul_rot_by_vec2(xf1.q, body.sweep.local_center);
        xf1
    } else {
        body.xf
    };
    let f = &core.fixtures[body.fixture];
    let mut aabb1 = B2AABB::default();
    let mut aabb2 = B2AABB::default();
    f.shape.dyn_shape().compute_aabb(&mut aabb1, xf1, 0);
    f.shape.dyn_shape().compute_aabb(&mut aabb2, body.xf, 0);
    let mut aabb = B2AABB::default();
    aabb.combine_two(aabb1, aabb2);
    let displacement = aabb2.get_center() - aabb1.get_center();
    bp.move_proxy(f.proxy_id, aabb, displacement);
}
