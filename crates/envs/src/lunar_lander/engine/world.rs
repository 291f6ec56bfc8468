//! Box2D 2.4.1's `b2_world.cpp` (box2d-rs `private/dynamics/b2_world.rs`): the world of
//! one episode ([`Engine`]), built as Gymnasium's `reset` builds it (`CreateBody`,
//! `CreateFixture`, `CreateJoint` in Gymnasium's order), the lander's force, impulse and
//! torque calls (`b2Body::ApplyForceToCenter`, `ApplyLinearImpulse`, `ApplyTorque` of
//! `b2_body.h`), and `b2World::Step`, `Solve` (island search from each awake body, newest
//! first) and `SolveTOI` (time-of-impact events, earliest first, each solved as a
//! sub-step island).

use box2d_rs::b2_broad_phase::B2broadPhase;
use box2d_rs::b2_collision::{B2AABB, B2manifold};
use box2d_rs::b2_common::{B2_EPSILON, B2_MAX_SUB_STEPS};
use box2d_rs::b2_distance::B2distanceInput;
use box2d_rs::b2_math::{B2vec2, b2_cross, b2_dot, b2_max, b2_min};
use box2d_rs::b2_shape::B2massData;
use box2d_rs::b2_time_of_impact::B2toioutputState;
use box2d_rs::shapes::b2_edge_shape::B2edgeShape;
use box2d_rs::shapes::b2_polygon_shape::B2polygonShape;

use super::body::{BodyData, synchronize_fixtures};
use super::contact::Contact;
use super::contact_manager::PairAdder;
use super::contact_solver::{PositionConstraint, VelocityConstraint};
use super::fixture::{Fixture, Shape};
use super::revolute_joint::RevoluteJoint;
use super::time_of_impact::time_of_impact;
use super::time_step::{Position, StepInfo, Velocity};
use super::{LANDER, N_BODIES, N_CONTACTS, N_FIXTURES, N_GROUND, v2};
use crate::lunar_lander::consts::*;
use crate::lunar_lander::physics::{Body as Which, BodyState, ContactState};

/// Everything but the broad-phase (so a broad-phase callback can borrow it mutably).
#[derive(Debug, Clone)]
pub(super) struct Core {
    pub(super) gravity: B2vec2,
    pub(super) bodies: Vec<BodyData>,
    pub(super) fixtures: Vec<Fixture>,
    pub(super) contacts: Vec<Contact>,
    /// The world's contact list, front first.
    pub(super) contact_list: Vec<usize>,
    pub(super) joints: [RevoluteJoint; 2],
    pub(super) listener: ContactState,
    pub(super) inv_dt0: f32,
    pub(super) step_complete: bool,
    pub(super) compat: bool,
    /// TOI sub-steps solved so far (for tests: the differential test must exercise them).
    pub(super) toi_events: u64,
    // Island and solver scratch space, allocated once.
    pub(super) island_bodies: Vec<usize>,
    pub(super) island_contacts: Vec<usize>,
    pub(super) island_joints: Vec<usize>,
    pub(super) stack: Vec<usize>,
    pub(super) positions: [Position; N_BODIES],
    pub(super) velocities: [Velocity; N_BODIES],
    pub(super) vcs: Vec<VelocityConstraint>,
    pub(super) pcs: Vec<PositionConstraint>,
    pub(super) to_destroy: Vec<usize>,
}

/// The LunarLander world of one episode (see the module docs).
#[derive(Debug)]
pub(crate) struct Engine {
    pub(super) core: Core,
    pub(super) broad_phase: B2broadPhase<usize>,
}

impl Engine {
    /// Builds the world as Gymnasium's `reset` does (see `physics::Physics::new`, the same
    /// construction on `box2d_rs::B2world`).
    pub(crate) fn new(
        gravity: f64,
        chunk_x: &[f64; CHUNKS],
        smooth_y: &[f64; CHUNKS],
        force: [f64; 2],
    ) -> Self {
        let w = VIEWPORT_W / SCALE;
        let mut bodies = Vec::with_capacity(N_BODIES);
        let mut fixtures = Vec::with_capacity(N_FIXTURES);
        let mut broad_phase = B2broadPhase::<usize>::new();

        let mut add_fixture = |bodies: &mut Vec<BodyData>,
                               fixtures: &mut Vec<Fixture>,
                               body: usize,
                               shape: Shape,
                               density: f32,
                               friction: f32| {
            let index = fixtures.len();
            let mut aabb = B2AABB::default();
            shape
                .dyn_shape()
                .compute_aabb(&mut aabb, bodies[body].xf, 0);
            let proxy_id = broad_phase.create_proxy(aabb, &index);
            if density > 0.0 {
                let mut md = B2massData::default();
                shape.dyn_shape().compute_mass(&mut md, density);
                bodies[body].reset_mass_data(&md);
            }
            bodies[body].fixture = index;
            fixtures.push(Fixture {
                body,
                shape,
                friction,
                restitution: 0.0,
                restitution_threshold: 1.0,
                proxy_id,
            });
        };

        // The moon.
        bodies.push(BodyData::new(false, B2vec2::zero(), 0.0));
        let mut bottom = B2edgeShape::default();
        bottom.set_two_sided(v2(0.0, 0.0), v2(w, 0.0));
        add_fixture(&mut bodies, &mut fixtures, 0, Shape::Edge(bottom), 0.0, 0.2);
        for i in 0..CHUNKS - 1 {
            let mut edge = B2edgeShape::default();
            edge.set_two_sided(
                v2(chunk_x[i], smooth_y[i]),
                v2(chunk_x[i + 1], smooth_y[i + 1]),
            );
            add_fixture(&mut bodies, &mut fixtures, 0, Shape::Edge(edge), 0.0, 0.1);
        }

        // The lander, its initial force, the legs.
        let initial_x = VIEWPORT_W / SCALE / 2.0;
        let initial_y = VIEWPORT_H / SCALE;
        bodies.push(BodyData::new(true, v2(initial_x, initial_y), 0.0));
        let mut poly = B2polygonShape::default();
        let verts = LANDER_POLY.map(|(x, y)| v2(x / SCALE, y / SCALE));
        poly.set(&verts);
        add_fixture(
            &mut bodies,
            &mut fixtures,
            LANDER,
            Shape::Polygon(poly),
            5.0,
            0.1,
        );
        bodies[LANDER].force += v2(force[0], force[1]);

        let mut joints: [RevoluteJoint; 2] = Default::default();
        for (k, i) in [-1.0f64, 1.0].into_iter().enumerate() {
            let b = bodies.len();
            bodies.push(BodyData::new(
                true,
                v2(initial_x - i * LEG_AWAY / SCALE, initial_y),
                (i * 0.05) as f32,
            ));
            let mut bx = B2polygonShape::default();
            bx.set_as_box((LEG_W / SCALE) as f32, (LEG_H / SCALE) as f32);
            add_fixture(&mut bodies, &mut fixtures, b, Shape::Polygon(bx), 1.0, 0.2);
            let (lower, upper) = if k == 0 {
                (0.9 - 0.5, 0.9)
            } else {
                (-0.9, -0.9 + 0.5)
            };
            joints[k] = RevoluteJoint {
                body_a: LANDER,
                body_b: b,
                local_anchor_a: v2(0.0, 0.0),
                local_anchor_b: v2(i * LEG_AWAY / SCALE, LEG_DOWN / SCALE),
                reference_angle: bodies[b].sweep.a - bodies[LANDER].sweep.a,
                lower_angle: lower as f32,
                upper_angle: upper as f32,
                max_motor_torque: LEG_SPRING_TORQUE as f32,
                motor_speed: (0.3 * i) as f32,
                enable_limit: true,
                v23: true,
                ..Default::default()
            };
            // box2d-rs pushes joint edges to the front of both bodies' lists.
            bodies[LANDER].joints.insert(0, (k, b));
            bodies[b].joints.insert(0, (k, LANDER));
        }

        let contacts = (0..N_CONTACTS)
            .map(|slot| {
                let (g, d) = (slot / 3, N_GROUND + slot % 3);
                let mut dist = B2distanceInput::default();
                fixtures[g].shape.fill_proxy(&mut dist.proxy_a);
                fixtures[d].shape.fill_proxy(&mut dist.proxy_b);
                Contact {
                    live: false,
                    fa: g,
                    fb: d,
                    ba: 0,
                    bb: fixtures[d].body,
                    manifold: B2manifold::default(),
                    enabled: true,
                    touching: false,
                    island_flag: false,
                    toi_flag: false,
                    toi: 0.0,
                    toi_count: 0,
                    friction: (fixtures[g].friction * fixtures[d].friction).sqrt(),
                    restitution: b2_max(fixtures[g].restitution, fixtures[d].restitution),
                    threshold: b2_min(
                        fixtures[g].restitution_threshold,
                        fixtures[d].restitution_threshold,
                    ),
                    dist,
                }
            })
            .collect();

        let mut core = Core {
            gravity: v2(0.0, gravity),
            bodies,
            fixtures,
            contacts,
            contact_list: Vec::with_capacity(N_CONTACTS),
            joints,
            listener: ContactState::default(),
            inv_dt0: 0.0,
            step_complete: true,
            compat: false,
            toi_events: 0,
            island_bodies: Vec::with_capacity(N_BODIES),
            island_contacts: Vec::with_capacity(N_CONTACTS),
            island_joints: Vec::with_capacity(2),
            stack: Vec::with_capacity(N_BODIES),
            positions: Default::default(),
            velocities: Default::default(),
            vcs: Vec::with_capacity(N_CONTACTS),
            pcs: Vec::with_capacity(N_CONTACTS),
            to_destroy: Vec::with_capacity(N_CONTACTS),
        };
        // Fixtures were added: the first step looks for new contacts first.
        broad_phase.update_pairs(&mut PairAdder(&mut core));
        Engine { core, broad_phase }
    }

    /// Reproduce box2d-rs exactly, including its wake-up when a joint limit is switched
    /// (for the differential test against `box2d_rs::B2world`).
    #[cfg(test)]
    pub(crate) fn box2d_rs_compat(&mut self) {
        self.core.compat = true;
        for j in &mut self.core.joints {
            j.v23 = false;
        }
    }

    /// `ApplyLinearImpulse(impulse, point, wake=True)` on the lander.
    pub(crate) fn apply_impulse(&mut self, impulse: [f64; 2], point: [f64; 2]) {
        let b = &mut self.core.bodies[LANDER];
        let (impulse, point) = (v2(impulse[0], impulse[1]), v2(point[0], point[1]));
        if !b.awake {
            b.set_awake(true);
        }
        if b.awake {
            b.v += b.inv_mass * impulse;
            b.w += b.inv_i * b2_cross(point - b.sweep.c, impulse);
        }
    }

    /// `ApplyForceToCenter(force, wake=True)` on the lander.
    pub(crate) fn apply_force(&mut self, force: [f64; 2]) {
        let b = &mut self.core.bodies[LANDER];
        if !b.awake {
            b.set_awake(true);
        }
        if b.awake {
            b.force += v2(force[0], force[1]);
        }
    }

    /// `ApplyTorque(torque, wake=True)` on the lander.
    pub(crate) fn apply_torque(&mut self, torque: f64) {
        let b = &mut self.core.bodies[LANDER];
        if !b.awake {
            b.set_awake(true);
        }
        if b.awake {
            b.torque += torque as f32;
        }
    }

    /// `world.Step(1/FPS, 180, 60)`: box2d-rs's `b2World::Step`.
    pub(crate) fn step(&mut self) {
        let dt = (1.0 / FPS) as f32;
        // The leg joints' limit state, as Box2D 2.3 sets it (see RevoluteJoint).
        for k in 0..2 {
            let j = &self.core.joints[k];
            if j.v23 {
                continue; // 2.3 chooses its limit state in InitVelocityConstraints
            }
            let angle = self.core.bodies[j.body_b].sweep.a
                - self.core.bodies[j.body_a].sweep.a
                - j.reference_angle;
            let active = angle <= j.lower_angle || angle >= j.upper_angle;
            if active != j.enable_limit {
                let (a, b) = (j.body_a, j.body_b);
                let j = &mut self.core.joints[k];
                j.enable_limit = active;
                j.lower_impulse = 0.0;
                j.upper_impulse = 0.0;
                if self.core.compat {
                    self.core.bodies[a].set_awake(true);
                    self.core.bodies[b].set_awake(true);
                }
            }
        }
        let step = StepInfo {
            dt,
            inv_dt: 1.0 / dt,
            dt_ratio: self.core.inv_dt0 * dt,
            velocity_iterations: VELOCITY_ITERATIONS,
            position_iterations: POSITION_ITERATIONS,
            warm_starting: true,
        };
        self.collide();
        if self.core.step_complete {
            self.solve(&step);
        }
        self.solve_toi(&step);
        self.core.inv_dt0 = step.inv_dt;
        for b in &mut self.core.bodies {
            b.force.set_zero();
            b.torque = 0.0;
        }
    }

    /// `b2World::Solve`.
    fn solve(&mut self, step: &StepInfo) {
        let core = &mut self.core;
        for b in &mut core.bodies {
            b.island_flag = false;
        }
        for &slot in &core.contact_list {
            core.contacts[slot].island_flag = false;
        }
        for j in &mut core.joints {
            j.island_flag = false;
        }
        // box2d-rs's body list is newest first: leg1, leg0, lander, moon.
        for seed in (0..N_BODIES).rev() {
            {
                let s = &core.bodies[seed];
                if s.island_flag || !s.awake || !s.dynamic {
                    continue;
                }
            }
            core.island_bodies.clear();
            core.island_contacts.clear();
            core.island_joints.clear();
            core.stack.clear();
            core.stack.push(seed);
            core.bodies[seed].island_flag = true;
            while let Some(b) = core.stack.pop() {
                core.bodies[b].island_index = core.island_bodies.len();
                core.island_bodies.push(b);
                if !core.bodies[b].dynamic {
                    continue;
                }
                core.bodies[b].awake = true;
                for e in 0..core.bodies[b].contacts.len() {
                    let (slot, other) = core.bodies[b].contacts[e];
                    let c = &mut core.contacts[slot];
                    if c.island_flag || !c.enabled || !c.touching {
                        continue;
                    }
                    core.island_contacts.push(slot);
                    c.island_flag = true;
                    if core.bodies[other].island_flag {
                        continue;
                    }
                    core.stack.push(other);
                    core.bodies[other].island_flag = true;
                }
                for e in 0..core.bodies[b].joints.len() {
                    let (j, other) = core.bodies[b].joints[e];
                    if core.joints[j].island_flag {
                        continue;
                    }
                    core.island_joints.push(j);
                    core.joints[j].island_flag = true;
                    if core.bodies[other].island_flag {
                        continue;
                    }
                    core.stack.push(other);
                    core.bodies[other].island_flag = true;
                }
            }
            core.solve_island(step);
            for i in 0..core.island_bodies.len() {
                let b = core.island_bodies[i];
                if !core.bodies[b].dynamic {
                    core.bodies[b].island_flag = false;
                }
            }
        }
        for b in (0..N_BODIES).rev() {
            if !core.bodies[b].island_flag || !core.bodies[b].dynamic {
                continue;
            }
            synchronize_fixtures(core, &mut self.broad_phase, b);
        }
        self.broad_phase
            .update_pairs(&mut PairAdder(&mut self.core));
    }

    /// `b2World::SolveTOI`.
    fn solve_toi(&mut self, step: &StepInfo) {
        if self.core.step_complete {
            for b in &mut self.core.bodies {
                b.island_flag = false;
                b.sweep.alpha0 = 0.0;
            }
            for i in 0..self.core.contact_list.len() {
                let c = &mut self.core.contacts[self.core.contact_list[i]];
                c.toi_flag = false;
                c.island_flag = false;
                c.toi_count = 0;
                c.toi = 1.0;
            }
        }
        loop {
            let core = &mut self.core;
            let mut min_contact = None;
            let mut min_alpha = 1.0f32;
            for idx in 0..core.contact_list.len() {
                let slot = core.contact_list[idx];
                let (enabled, toi_count, toi_flag, ba, bb) = {
                    let c = &core.contacts[slot];
                    (c.enabled, c.toi_count, c.toi_flag, c.ba, c.bb)
                };
                if !enabled || toi_count > B2_MAX_SUB_STEPS as i32 {
                    continue;
                }
                let alpha;
                if toi_flag {
                    alpha = core.contacts[slot].toi;
                } else {
                    let (da, db) = (core.bodies[ba].dynamic, core.bodies[bb].dynamic);
                    let active_a = core.bodies[ba].awake && da;
                    let active_b = core.bodies[bb].awake && db;
                    if !active_a && !active_b {
                        continue;
                    }
                    // Non-bullet dynamic pairs are skipped; here A is the static moon.
                    let (collide_a, collide_b) = (!da, !db);
                    if !collide_a && !collide_b {
                        continue;
                    }
                    let mut alpha0 = core.bodies[ba].sweep.alpha0;
                    if core.bodies[ba].sweep.alpha0 < core.bodies[bb].sweep.alpha0 {
                        alpha0 = core.bodies[bb].sweep.alpha0;
                        core.bodies[ba].sweep.advance(alpha0);
                    } else if core.bodies[bb].sweep.alpha0 < core.bodies[ba].sweep.alpha0 {
                        alpha0 = core.bodies[ba].sweep.alpha0;
                        core.bodies[bb].sweep.advance(alpha0);
                    }
                    let (sweep_a, sweep_b) = (core.bodies[ba].sweep, core.bodies[bb].sweep);
                    let c = &mut core.contacts[slot];
                    let (state, beta) = time_of_impact(&mut c.dist, sweep_a, sweep_b, 1.0);
                    alpha = if state == B2toioutputState::ETouching {
                        b2_min(alpha0 + (1.0 - alpha0) * beta, 1.0)
                    } else {
                        1.0
                    };
                    c.toi = alpha;
                    c.toi_flag = true;
                }
                if alpha < min_alpha {
                    min_contact = Some(slot);
                    min_alpha = alpha;
                }
            }
            let Some(slot) = min_contact.filter(|_| 1.0 - 10.0 * B2_EPSILON >= min_alpha) else {
                core.step_complete = true;
                break;
            };

            core.toi_events += 1;
            let (ba, bb) = (core.contacts[slot].ba, core.contacts[slot].bb);
            let backup1 = core.bodies[ba].sweep;
            let backup2 = core.bodies[bb].sweep;
            core.bodies[ba].advance(min_alpha);
            core.bodies[bb].advance(min_alpha);
            core.update_contact(slot);
            core.contacts[slot].toi_flag = false;
            core.contacts[slot].toi_count += 1;
            if !core.contacts[slot].enabled || !core.contacts[slot].touching {
                core.contacts[slot].enabled = false;
                core.bodies[ba].sweep = backup1;
                core.bodies[bb].sweep = backup2;
                core.bodies[ba].synchronize_transform();
                core.bodies[bb].synchronize_transform();
                continue;
            }
            core.bodies[ba].set_awake(true);
            core.bodies[bb].set_awake(true);

            core.island_bodies.clear();
            core.island_contacts.clear();
            core.island_joints.clear();
            for b in [ba, bb] {
                core.bodies[b].island_index = core.island_bodies.len();
                core.island_bodies.push(b);
                core.bodies[b].island_flag = true;
            }
            core.island_contacts.push(slot);
            core.contacts[slot].island_flag = true;

            for body in [ba, bb] {
                if !core.bodies[body].dynamic {
                    continue;
                }
                for e in 0..core.bodies[body].contacts.len() {
                    let (cslot, other) = core.bodies[body].contacts[e];
                    if core.contacts[cslot].island_flag {
                        continue;
                    }
                    // Only static, kinematic or bullet others: here the moon.
                    if core.bodies[other].dynamic {
                        continue;
                    }
                    let backup = core.bodies[other].sweep;
                    if !core.bodies[other].island_flag {
                        core.bodies[other].advance(min_alpha);
                    }
                    core.update_contact(cslot);
                    if !core.contacts[cslot].enabled || !core.contacts[cslot].touching {
                        core.bodies[other].sweep = backup;
                        core.bodies[other].synchronize_transform();
                        continue;
                    }
                    core.contacts[cslot].island_flag = true;
                    core.island_contacts.push(cslot);
                    if core.bodies[other].island_flag {
                        continue;
                    }
                    core.bodies[other].island_flag = true;
                    if core.bodies[other].dynamic {
                        core.bodies[other].set_awake(true);
                    }
                    core.bodies[other].island_index = core.island_bodies.len();
                    core.island_bodies.push(other);
                }
            }

            let dt = (1.0 - min_alpha) * step.dt;
            let sub_step = StepInfo {
                dt,
                inv_dt: 1.0 / dt,
                dt_ratio: 1.0,
                position_iterations: 20,
                velocity_iterations: step.velocity_iterations,
                warm_starting: false,
            };
            let (ia, ib) = (core.bodies[ba].island_index, core.bodies[bb].island_index);
            core.solve_island_toi(&sub_step, ia, ib);

            for i in 0..core.island_bodies.len() {
                let b = core.island_bodies[i];
                core.bodies[b].island_flag = false;
                if !core.bodies[b].dynamic {
                    continue;
                }
                synchronize_fixtures(core, &mut self.broad_phase, b);
                for e in 0..core.bodies[b].contacts.len() {
                    let (cslot, _) = core.bodies[b].contacts[e];
                    core.contacts[cslot].toi_flag = false;
                    core.contacts[cslot].island_flag = false;
                }
            }
            self.broad_phase
                .update_pairs(&mut PairAdder(&mut self.core));
            // Sub-stepping is off (the default): keep looking for TOI events.
        }
    }

    /// A body's state.
    pub(crate) fn body_state(&self, which: Which) -> BodyState {
        let b = &self.core.bodies[match which {
            Which::Lander => LANDER,
            Which::Leg(i) => 2 + i,
        }];
        BodyState {
            pos: [b.xf.p.x, b.xf.p.y],
            angle: b.sweep.a,
            linvel: [b.v.x, b.v.y],
            angvel: b.w,
            awake: b.awake,
        }
    }

    /// The revolute joint angle of leg `i`.
    pub(crate) fn joint_angle(&self, i: usize) -> f32 {
        let j = &self.core.joints[i];
        self.core.bodies[j.body_b].sweep.a - self.core.bodies[j.body_a].sweep.a - j.reference_angle
    }

    /// Contact flags recorded by the listener.
    pub(crate) fn contacts(&self) -> ContactState {
        self.core.listener
    }

    /// Mass and rotational inertia of the lander and of one leg.
    pub(crate) fn masses(&self) -> [f32; 4] {
        // About the body origin, as `b2Body::GetInertia` reports it.
        let inertia =
            |b: &BodyData| b.i + b.mass * b2_dot(b.sweep.local_center, b.sweep.local_center);
        let (l, g) = (&self.core.bodies[LANDER], &self.core.bodies[2]);
        [l.mass, inertia(l), g.mass, inertia(g)]
    }
}
