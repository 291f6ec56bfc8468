//! The LunarLander scene's rigid-body dynamics: box2d-rs's world step, specialised to one
//! static moon, three dynamic bodies and two revolute joints, in plain index-based data.
//!
//! Why not `box2d_rs::B2world` itself: its bodies, fixtures, joints and contacts are
//! `Rc<RefCell<..>>` nodes, so a world is not `Send` (and `unsafe` is forbidden here), every
//! access pays a dynamic borrow check and a virtual call, and each step allocates (island
//! arrays, contact-solver arrays, the list of contacts to destroy). This module keeps
//! box2d-rs for everything that is plain data and pure functions — vectors, rotations,
//! sweeps, polygon and edge shapes (hull, mass, AABBs), the edge–polygon collision
//! manifold, the world manifold, the broad-phase dynamic tree (so pairs are found in the
//! same order), time of impact — and re-states, line for line, box2d-rs's `b2World::Step`:
//! contact update and destruction, island search, `b2Island::Solve` (integration, the
//! sequential-impulse contact solver with its two-point block solver, warm starting,
//! position correction, sleeping) and `SolveTOI`, and the 2.4.1 revolute joint. The float
//! operations are the same and in the same order, so with [`Engine::box2d_rs_compat`] the
//! trajectories equal box2d-rs's bit for bit (a test checks this against
//! `physics::Physics`, the same scene built on `box2d_rs::B2world`).
//!
//! One deliberate difference from box2d-rs, towards Box2D 2.3 (what Gymnasium runs): by
//! default the leg joints are Box2D 2.3's revolute joint ([`RevoluteJoint::v23`]: limit
//! state chosen at the start of each step, point and limit solved together by a 3×3
//! block solve, 2.3's position correction). With `box2d_rs_compat` (tests only) they are
//! box2d-rs's 2.4.1 joint, with the limit switched per step by 2.3's rule exactly as
//! `physics::Physics` does it on the `B2world` (including the wake-up that switching a
//! box2d-rs limit causes), and the engine then matches that world bit for bit.
//!
//! Time of impact is box2d-rs's `b2_time_of_impact` restated too (it clones both shape
//! proxies on every call); here each possible contact keeps its distance input, built
//! with the world.
//!
//! Allocation: none per step. `Engine::new` (each reset) allocates the world.

use box2d_rs::b2_broad_phase::{AddPairTrait, B2broadPhase};
use box2d_rs::b2_collision::{B2AABB, B2manifold, B2worldManifold, b2_collide_edge_and_polygon};
use box2d_rs::b2_common::{
    B2_ANGULAR_SLEEP_TOLERANCE, B2_ANGULAR_SLOP, B2_BAUMGARTE, B2_EPSILON,
    B2_LINEAR_SLEEP_TOLERANCE, B2_LINEAR_SLOP, B2_MAX_ANGULAR_CORRECTION, B2_MAX_LINEAR_CORRECTION,
    B2_MAX_ROTATION, B2_MAX_ROTATION_SQUARED, B2_MAX_SUB_STEPS, B2_MAX_TRANSLATION,
    B2_MAX_TRANSLATION_SQUARED, B2_TIME_TO_SLEEP, B2_TOI_BAUMGARTE,
};
use box2d_rs::b2_distance::{
    B2distanceInput, B2distanceOutput, B2distanceProxy, B2simplexCache, b2_distance_fn,
};
use box2d_rs::b2_math::{
    B2Mat22, B2Mat33, B2Rot, B2Sweep, B2Transform, B2Vec3, B2vec2, b2_abs, b2_clamp, b2_cross,
    b2_cross_scalar_by_vec, b2_cross_vec_by_scalar, b2_cross_vec3, b2_dot, b2_dot_vec3, b2_max,
    b2_min, b2_mul, b2_mul_rot_by_vec2, b2_mul_t_rot_by_vec2, b2_mul_transform_by_vec2,
};
use box2d_rs::b2_settings::B2_MAX_POLYGON_VERTICES;
use box2d_rs::b2_shape::{B2massData, B2shapeDynTrait};
use box2d_rs::b2_time_of_impact::B2toioutputState;
use box2d_rs::shapes::b2_edge_shape::B2edgeShape;
use box2d_rs::shapes::b2_polygon_shape::B2polygonShape;

use super::consts::*;
use super::physics::{Body as Which, BodyState, ContactState};

/// Bodies: 0 the moon (static), 1 the lander, 2 and 3 the legs.
const N_BODIES: usize = 4;
const LANDER: usize = 1;
/// Fixtures: 0 the moon's bottom edge, 1..=10 the terrain edges, 11 hull, 12 and 13 legs.
const N_GROUND: usize = CHUNKS;
const N_FIXTURES: usize = N_GROUND + 3;
/// Every possible contact: ground fixture × dynamic fixture.
const N_CONTACTS: usize = N_GROUND * 3;

fn v2(x: f64, y: f64) -> B2vec2 {
    B2vec2::new(x as f32, y as f32)
}

#[derive(Debug, Clone, Copy, Default)]
struct Position {
    c: B2vec2,
    a: f32,
}

#[derive(Debug, Clone, Copy, Default)]
struct Velocity {
    v: B2vec2,
    w: f32,
}

#[derive(Debug, Clone)]
struct BodyData {
    dynamic: bool,
    xf: B2Transform,
    sweep: B2Sweep,
    v: B2vec2,
    w: f32,
    force: B2vec2,
    torque: f32,
    mass: f32,
    inv_mass: f32,
    i: f32,
    inv_i: f32,
    awake: bool,
    sleep_time: f32,
    island_flag: bool,
    island_index: usize,
    /// Contact edges, front first (box2d-rs pushes new ones to the front): (slot, other).
    contacts: Vec<(usize, usize)>,
    /// Joint edges, front first: (joint, other).
    joints: Vec<(usize, usize)>,
    /// Fixtures of the body.
    fixture: usize,
}

impl BodyData {
    fn new(dynamic: bool, position: B2vec2, angle: f32) -> Self {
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
    fn set_awake(&mut self, flag: bool) {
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

    fn synchronize_transform(&mut self) {
        self.xf.q.set(self.sweep.a);
        self.xf.p = self.sweep.c - b2_mul_rot_by_vec2(self.xf.q, self.sweep.local_center);
    }

    fn advance(&mut self, alpha: f32) {
        self.sweep.advance(alpha);
        self.sweep.c = self.sweep.c0;
        self.sweep.a = self.sweep.a0;
        self.xf.q.set(self.sweep.a);
        self.xf.p = self.sweep.c - b2_mul_rot_by_vec2(self.xf.q, self.sweep.local_center);
    }

    /// `b2Body::ResetMassData` for one fixture of `density`.
    fn reset_mass_data(&mut self, mass_data: &B2massData) {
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

#[derive(Debug, Clone)]
enum Shape {
    Edge(B2edgeShape),
    Polygon(B2polygonShape),
}

impl Shape {
    fn dyn_shape(&self) -> &dyn B2shapeDynTrait {
        match self {
            Shape::Edge(e) => e,
            Shape::Polygon(p) => p,
        }
    }

    fn radius(&self) -> f32 {
        self.dyn_shape().get_base().m_radius
    }

    fn fill_proxy(&self, proxy: &mut B2distanceProxy) {
        proxy.m_vertices.clear();
        match self {
            Shape::Edge(e) => proxy
                .m_vertices
                .extend_from_slice(&[e.m_vertex1, e.m_vertex2]),
            Shape::Polygon(p) => proxy
                .m_vertices
                .extend_from_slice(&p.m_vertices[..p.m_count]),
        }
        proxy.m_radius = self.radius();
    }
}

#[derive(Debug, Clone)]
struct Fixture {
    body: usize,
    shape: Shape,
    friction: f32,
    restitution: f32,
    restitution_threshold: f32,
    proxy_id: i32,
}

/// A contact between ground fixture `fa` and dynamic fixture `fb` (box2d-rs's
/// `b2EdgeAndPolygonContact`: A is always the edge).
#[derive(Debug, Clone)]
struct Contact {
    live: bool,
    fa: usize,
    fb: usize,
    ba: usize,
    bb: usize,
    manifold: B2manifold,
    enabled: bool,
    touching: bool,
    island_flag: bool,
    toi_flag: bool,
    toi: f32,
    toi_count: i32,
    friction: f32,
    restitution: f32,
    threshold: f32,
    /// The shapes' distance proxies for time of impact, built with the world.
    dist: B2distanceInput,
}

/// The 2.4.1 revolute joint of box2d-rs, with Box2D 2.3's limit state.
#[derive(Debug, Clone, Default)]
struct RevoluteJoint {
    body_a: usize,
    body_b: usize,
    local_anchor_a: B2vec2,
    local_anchor_b: B2vec2,
    reference_angle: f32,
    lower_angle: f32,
    upper_angle: f32,
    max_motor_torque: f32,
    motor_speed: f32,
    enable_limit: bool,
    impulse: B2vec2,
    motor_impulse: f32,
    lower_impulse: f32,
    upper_impulse: f32,
    island_flag: bool,
    index_a: usize,
    index_b: usize,
    local_center_a: B2vec2,
    local_center_b: B2vec2,
    inv_mass_a: f32,
    inv_mass_b: f32,
    inv_ia: f32,
    inv_ib: f32,
    r_a: B2vec2,
    r_b: B2vec2,
    /// Box2D 2.3's revolute joint (the default); `false`: box2d-rs's 2.4.1 joint.
    v23: bool,
    /// 2.3: the limit state chosen at the start of the step.
    limit_state: LimitState,
    /// 2.3: accumulated point (x, y) and limit (z) impulse.
    impulse3: B2Vec3,
    /// 2.3: the 3×3 effective mass of point + limit.
    mass3: B2Mat33,
    /// 2.3: `cross(ey, ez)`, `1 / det` of `mass3` and `1 / det` of its upper 2×2, as
    /// `B2Mat33::solve33` / `solve22` compute them, hoisted out of the iterations (the
    /// same operations on the same values, so the same bits).
    mass3_eyez: B2Vec3,
    mass3_det_inv: f32,
    mass2_det_inv: f32,
    k: B2Mat22,
    /// `1 / det(k)` as `B2Mat22::solve` computes it (0 for a singular `k`), hoisted out
    /// of the velocity iterations: the same operations on the same values.
    k_det_inv: f32,
    angle: f32,
    axial_mass: f32,
}

/// Box2D 2.3's `b2LimitState`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
enum LimitState {
    #[default]
    Inactive,
    AtLower,
    AtUpper,
    Equal,
}

#[derive(Debug, Clone, Copy)]
struct StepInfo {
    dt: f32,
    inv_dt: f32,
    dt_ratio: f32,
    velocity_iterations: i32,
    position_iterations: i32,
    warm_starting: bool,
}

#[derive(Debug, Clone, Copy, Default)]
struct VelocityPoint {
    r_a: B2vec2,
    r_b: B2vec2,
    normal_impulse: f32,
    tangent_impulse: f32,
    normal_mass: f32,
    tangent_mass: f32,
    velocity_bias: f32,
}

#[derive(Debug, Clone, Copy, Default)]
struct VelocityConstraint {
    points: [VelocityPoint; 2],
    normal: B2vec2,
    normal_mass: B2Mat22,
    k: B2Mat22,
    index_a: usize,
    index_b: usize,
    inv_mass_a: f32,
    inv_mass_b: f32,
    inv_ia: f32,
    inv_ib: f32,
    friction: f32,
    restitution: f32,
    threshold: f32,
    point_count: usize,
    contact: usize,
}

#[derive(Debug, Clone, Copy)]
struct PositionConstraint {
    local_points: [B2vec2; 2],
    local_normal: B2vec2,
    local_point: B2vec2,
    index_a: usize,
    index_b: usize,
    inv_mass_a: f32,
    inv_mass_b: f32,
    local_center_a: B2vec2,
    local_center_b: B2vec2,
    inv_ia: f32,
    inv_ib: f32,
    mtype: box2d_rs::b2_collision::B2manifoldType,
    radius_a: f32,
    radius_b: f32,
    point_count: usize,
}

/// Everything but the broad-phase (so a broad-phase callback can borrow it mutably).
#[derive(Debug, Clone)]
struct Core {
    gravity: B2vec2,
    bodies: Vec<BodyData>,
    fixtures: Vec<Fixture>,
    contacts: Vec<Contact>,
    /// The world's contact list, front first.
    contact_list: Vec<usize>,
    joints: [RevoluteJoint; 2],
    listener: ContactState,
    inv_dt0: f32,
    step_complete: bool,
    compat: bool,
    /// TOI sub-steps solved so far (for tests: the differential test must exercise them).
    toi_events: u64,
    // Island and solver scratch space, allocated once.
    island_bodies: Vec<usize>,
    island_contacts: Vec<usize>,
    island_joints: Vec<usize>,
    stack: Vec<usize>,
    positions: [Position; N_BODIES],
    velocities: [Velocity; N_BODIES],
    vcs: Vec<VelocityConstraint>,
    pcs: Vec<PositionConstraint>,
    to_destroy: Vec<usize>,
}

/// The LunarLander world of one episode (see the module docs).
#[derive(Debug)]
pub(crate) struct Engine {
    core: Core,
    broad_phase: B2broadPhase<usize>,
}

struct PairAdder<'a>(&'a mut Core);

impl AddPairTrait<usize> for PairAdder<'_> {
    fn add_pair(&mut self, a: Option<usize>, b: Option<usize>) {
        if let (Some(a), Some(b)) = (a, b) {
            self.0.add_pair(a, b);
        }
    }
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

    /// `b2ContactManager::Collide`.
    fn collide(&mut self) {
        let core = &mut self.core;
        core.to_destroy.clear();
        for idx in 0..core.contact_list.len() {
            let slot = core.contact_list[idx];
            let c = &core.contacts[slot];
            let (ba, bb) = (c.ba, c.bb);
            let active_a = core.bodies[ba].awake && core.bodies[ba].dynamic;
            let active_b = core.bodies[bb].awake && core.bodies[bb].dynamic;
            if !active_a && !active_b {
                continue;
            }
            let overlap = self
                .broad_phase
                .test_overlap(core.fixtures[c.fa].proxy_id, core.fixtures[c.fb].proxy_id);
            if !overlap {
                core.to_destroy.push(slot);
                continue;
            }
            core.update_contact(slot);
        }
        for i in 0..core.to_destroy.len() {
            let slot = core.to_destroy[i];
            core.destroy_contact(slot);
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

/// `b2Body::SynchronizeFixtures` for body `b`'s single fixture.
fn synchronize_fixtures(core: &mut Core, bp: &mut B2broadPhase<usize>, b: usize) {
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

impl Core {
    /// `b2ContactManager::AddPair` for fixtures `a` and `b`.
    fn add_pair(&mut self, fa: usize, fb: usize) {
        let (ba, bb) = (self.fixtures[fa].body, self.fixtures[fb].body);
        if ba == bb {
            return;
        }
        // Does a contact already exist?
        for &(slot, other) in &self.bodies[bb].contacts {
            if other == ba {
                let c = &self.contacts[slot];
                if (c.fa == fa && c.fb == fb) || (c.fa == fb && c.fb == fa) {
                    return;
                }
            }
        }
        // `ShouldCollide`: one body dynamic, not connected by a joint.
        if !self.bodies[ba].dynamic && !self.bodies[bb].dynamic {
            return;
        }
        if self.bodies[bb].joints.iter().any(|&(_, other)| other == ba) {
            return;
        }
        // The default filter: only ground (category 1) collides with the others.
        let (g, d) = if fa < N_GROUND { (fa, fb) } else { (fb, fa) };
        if g >= N_GROUND || d < N_GROUND {
            return;
        }
        let slot = g * 3 + (d - N_GROUND);
        let c = &mut self.contacts[slot];
        c.live = true;
        c.manifold = B2manifold::default();
        c.manifold.point_count = 0;
        c.enabled = true;
        c.touching = false;
        c.island_flag = false;
        c.toi_flag = false;
        c.toi = 0.0;
        c.toi_count = 0;
        self.contact_list.insert(0, slot);
        let (cba, cbb) = (c.ba, c.bb);
        self.bodies[cba].contacts.insert(0, (slot, cbb));
        self.bodies[cbb].contacts.insert(0, (slot, cba));
    }

    /// `b2ContactManager::Destroy`.
    fn destroy_contact(&mut self, slot: usize) {
        let c = &self.contacts[slot];
        if c.touching {
            self.end_contact(slot);
        }
        let c = &mut self.contacts[slot];
        c.live = false;
        let (ba, bb, points) = (c.ba, c.bb, c.manifold.point_count);
        if let Some(p) = self.contact_list.iter().position(|&s| s == slot) {
            self.contact_list.remove(p);
        }
        for b in [ba, bb] {
            if let Some(p) = self.bodies[b].contacts.iter().position(|&(s, _)| s == slot) {
                self.bodies[b].contacts.remove(p);
            }
        }
        if points > 0 {
            self.bodies[ba].set_awake(true);
            self.bodies[bb].set_awake(true);
        }
    }

    fn begin_contact(&mut self, slot: usize) {
        let c = &self.contacts[slot];
        if c.bb == LANDER {
            self.listener.game_over = true;
        }
        if c.bb >= 2 {
            self.listener.leg_contact[c.bb - 2] = true;
        }
    }

    fn end_contact(&mut self, slot: usize) {
        let c = &self.contacts[slot];
        if c.bb >= 2 {
            self.listener.leg_contact[c.bb - 2] = false;
        }
    }

    /// `b2Contact::Update`.
    fn update_contact(&mut self, slot: usize) {
        let (ba, bb, fa, fb) = {
            let c = &mut self.contacts[slot];
            c.enabled = true;
            (c.ba, c.bb, c.fa, c.fb)
        };
        let old_manifold = self.contacts[slot].manifold;
        let was_touching = self.contacts[slot].touching;
        let xf_a = self.bodies[ba].xf;
        let xf_b = self.bodies[bb].xf;
        let mut new_manifold = B2manifold::default();
        if let (Shape::Edge(edge), Shape::Polygon(poly)) =
            (&self.fixtures[fa].shape, &self.fixtures[fb].shape)
        {
            b2_collide_edge_and_polygon(&mut new_manifold, edge, &xf_a, poly, &xf_b);
        }
        let touching = new_manifold.point_count > 0;
        for i in 0..new_manifold.point_count {
            let mp2 = &mut new_manifold.points[i];
            mp2.normal_impulse = 0.0;
            mp2.tangent_impulse = 0.0;
            let id2 = mp2.id;
            for j in 0..old_manifold.point_count {
                let mp1 = &old_manifold.points[j];
                if mp1.id.cf == id2.cf {
                    mp2.normal_impulse = mp1.normal_impulse;
                    mp2.tangent_impulse = mp1.tangent_impulse;
                    break;
                }
            }
        }
        self.contacts[slot].manifold = new_manifold;
        if touching != was_touching {
            self.bodies[ba].set_awake(true);
            self.bodies[bb].set_awake(true);
        }
        self.contacts[slot].touching = touching;
        if !was_touching && touching {
            self.begin_contact(slot);
        }
        if was_touching && !touching {
            self.end_contact(slot);
        }
    }

    /// Builds the contact solver's constraints for the island's contacts
    /// (`b2ContactSolver` constructor).
    fn build_constraints(&mut self, step: &StepInfo) {
        self.vcs.clear();
        self.pcs.clear();
        for (i, &slot) in self.island_contacts.iter().enumerate() {
            let c = &self.contacts[slot];
            let (body_a, body_b) = (&self.bodies[c.ba], &self.bodies[c.bb]);
            let manifold = &c.manifold;
            let point_count = manifold.point_count;
            let mut vc = VelocityConstraint {
                friction: c.friction,
                restitution: c.restitution,
                threshold: c.threshold,
                index_a: body_a.island_index,
                index_b: body_b.island_index,
                inv_mass_a: body_a.inv_mass,
                inv_mass_b: body_b.inv_mass,
                inv_ia: body_a.inv_i,
                inv_ib: body_b.inv_i,
                contact: i,
                point_count,
                ..Default::default()
            };
            let mut pc = PositionConstraint {
                local_points: [B2vec2::zero(); 2],
                local_normal: manifold.local_normal,
                local_point: manifold.local_point,
                index_a: body_a.island_index,
                index_b: body_b.island_index,
                inv_mass_a: body_a.inv_mass,
                inv_mass_b: body_b.inv_mass,
                local_center_a: body_a.sweep.local_center,
                local_center_b: body_b.sweep.local_center,
                inv_ia: body_a.inv_i,
                inv_ib: body_b.inv_i,
                mtype: manifold.manifold_type,
                radius_a: self.fixtures[c.fa].shape.radius(),
                radius_b: self.fixtures[c.fb].shape.radius(),
                point_count,
            };
            for j in 0..point_count {
                let cp = manifold.points[j];
                let vcp = &mut vc.points[j];
                if step.warm_starting {
                    vcp.normal_impulse = step.dt_ratio * cp.normal_impulse;
                    vcp.tangent_impulse = step.dt_ratio * cp.tangent_impulse;
                }
                pc.local_points[j] = cp.local_point;
            }
            self.vcs.push(vc);
            self.pcs.push(pc);
        }
    }

    /// `b2ContactSolver::InitializeVelocityConstraints`.
    fn initialize_velocity_constraints(&mut self) {
        for i in 0..self.vcs.len() {
            let vc = &mut self.vcs[i];
            let pc = &self.pcs[i];
            let manifold = &self.contacts[self.island_contacts[vc.contact]].manifold;
            let (m_a, m_b, i_a, i_b) = (vc.inv_mass_a, vc.inv_mass_b, vc.inv_ia, vc.inv_ib);
            let pa = self.positions[vc.index_a];
            let pb = self.positions[vc.index_b];
            let va = self.velocities[vc.index_a];
            let vb = self.velocities[vc.index_b];
            let mut xf_a = B2Transform::default();
            let mut xf_b = B2Transform::default();
            xf_a.q.set(pa.a);
            xf_b.q.set(pb.a);
            xf_a.p = pa.c - b2_mul_rot_by_vec2(xf_a.q, pc.local_center_a);
            xf_b.p = pb.c - b2_mul_rot_by_vec2(xf_b.q, pc.local_center_b);
            let mut wm = B2worldManifold::default();
            wm.initialize(manifold, xf_a, pc.radius_a, xf_b, pc.radius_b);
            vc.normal = wm.normal;
            for j in 0..vc.point_count {
                let vcp = &mut vc.points[j];
                vcp.r_a = wm.points[j] - pa.c;
                vcp.r_b = wm.points[j] - pb.c;
                let rn_a = b2_cross(vcp.r_a, vc.normal);
                let rn_b = b2_cross(vcp.r_b, vc.normal);
                let k_normal = m_a + m_b + i_a * rn_a * rn_a + i_b * rn_b * rn_b;
                vcp.normal_mass = if k_normal > 0.0 { 1.0 / k_normal } else { 0.0 };
                let tangent = b2_cross_vec_by_scalar(vc.normal, 1.0);
                let rt_a = b2_cross(vcp.r_a, tangent);
                let rt_b = b2_cross(vcp.r_b, tangent);
                let k_tangent = m_a + m_b + i_a * rt_a * rt_a + i_b * rt_b * rt_b;
                vcp.tangent_mass = if k_tangent > 0.0 {
                    1.0 / k_tangent
                } else {
                    0.0
                };
                vcp.velocity_bias = 0.0;
                let v_rel = b2_dot(
                    vc.normal,
                    vb.v + b2_cross_scalar_by_vec(vb.w, vcp.r_b)
                        - va.v
                        - b2_cross_scalar_by_vec(va.w, vcp.r_a),
                );
                if v_rel < -vc.threshold {
                    vcp.velocity_bias = -vc.restitution * v_rel;
                }
            }
            if vc.point_count == 2 {
                let (vcp1, vcp2) = (vc.points[0], vc.points[1]);
                let rn1_a = b2_cross(vcp1.r_a, vc.normal);
                let rn1_b = b2_cross(vcp1.r_b, vc.normal);
                let rn2_a = b2_cross(vcp2.r_a, vc.normal);
                let rn2_b = b2_cross(vcp2.r_b, vc.normal);
                let k11 = m_a + m_b + i_a * rn1_a * rn1_a + i_b * rn1_b * rn1_b;
                let k22 = m_a + m_b + i_a * rn2_a * rn2_a + i_b * rn2_b * rn2_b;
                let k12 = m_a + m_b + i_a * rn1_a * rn2_a + i_b * rn1_b * rn2_b;
                const K_MAX_CONDITION_NUMBER: f32 = 1000.0;
                if k11 * k11 < K_MAX_CONDITION_NUMBER * (k11 * k22 - k12 * k12) {
                    vc.k.ex.set(k11, k12);
                    vc.k.ey.set(k12, k22);
                    vc.normal_mass = vc.k.get_inverse();
                } else {
                    vc.point_count = 1;
                }
            }
        }
    }

    /// `b2ContactSolver::WarmStart`.
    fn warm_start(&mut self) {
        for vc in &self.vcs {
            let (m_a, i_a, m_b, i_b) = (vc.inv_mass_a, vc.inv_ia, vc.inv_mass_b, vc.inv_ib);
            let Velocity {
                v: mut v_a,
                w: mut w_a,
            } = self.velocities[vc.index_a];
            let Velocity {
                v: mut v_b,
                w: mut w_b,
            } = self.velocities[vc.index_b];
            let normal = vc.normal;
            let tangent = b2_cross_vec_by_scalar(normal, 1.0);
            for vcp in &vc.points[..vc.point_count] {
                let p = vcp.normal_impulse * normal + vcp.tangent_impulse * tangent;
                w_a -= i_a * b2_cross(vcp.r_a, p);
                v_a -= m_a * p;
                w_b += i_b * b2_cross(vcp.r_b, p);
                v_b += m_b * p;
            }
            self.velocities[vc.index_a] = Velocity { v: v_a, w: w_a };
            self.velocities[vc.index_b] = Velocity { v: v_b, w: w_b };
        }
    }

    /// `b2ContactSolver::SolveVelocityConstraints` (with the two-point block solver).
    fn solve_velocity_constraints(&mut self) {
        for vc in &mut self.vcs {
            let (m_a, i_a, m_b, i_b) = (vc.inv_mass_a, vc.inv_ia, vc.inv_mass_b, vc.inv_ib);
            let Velocity {
                v: mut v_a,
                w: mut w_a,
            } = self.velocities[vc.index_a];
            let Velocity {
                v: mut v_b,
                w: mut w_b,
            } = self.velocities[vc.index_b];
            let normal = vc.normal;
            let tangent = b2_cross_vec_by_scalar(normal, 1.0);
            let friction = vc.friction;
            let point_count = vc.point_count;
            for vcp in &mut vc.points[..point_count] {
                let dv = v_b + b2_cross_scalar_by_vec(w_b, vcp.r_b)
                    - v_a
                    - b2_cross_scalar_by_vec(w_a, vcp.r_a);
                let vt = b2_dot(dv, tangent) - 0.0;
                let mut lambda = vcp.tangent_mass * (-vt);
                let max_friction = friction * vcp.normal_impulse;
                let new_impulse =
                    b2_clamp(vcp.tangent_impulse + lambda, -max_friction, max_friction);
                lambda = new_impulse - vcp.tangent_impulse;
                vcp.tangent_impulse = new_impulse;
                let p = lambda * tangent;
                v_a -= m_a * p;
                w_a -= i_a * b2_cross(vcp.r_a, p);
                v_b += m_b * p;
                w_b += i_b * b2_cross(vcp.r_b, p);
            }
            if point_count == 1 {
                let vcp = &mut vc.points[0];
                let dv = v_b + b2_cross_scalar_by_vec(w_b, vcp.r_b)
                    - v_a
                    - b2_cross_scalar_by_vec(w_a, vcp.r_a);
                let vn = b2_dot(dv, normal);
                let mut lambda = -vcp.normal_mass * (vn - vcp.velocity_bias);
                let new_impulse = b2_max(vcp.normal_impulse + lambda, 0.0);
                lambda = new_impulse - vcp.normal_impulse;
                vcp.normal_impulse = new_impulse;
                let p = lambda * normal;
                v_a -= m_a * p;
                w_a -= i_a * b2_cross(vcp.r_a, p);
                v_b += m_b * p;
                w_b += i_b * b2_cross(vcp.r_b, p);
            } else {
                let (cp1, tail) = vc.points.split_first_mut().expect("two points");
                let cp2 = &mut tail[0];
                let a = B2vec2::new(cp1.normal_impulse, cp2.normal_impulse);
                let dv1 = v_b + b2_cross_scalar_by_vec(w_b, cp1.r_b)
                    - v_a
                    - b2_cross_scalar_by_vec(w_a, cp1.r_a);
                let dv2 = v_b + b2_cross_scalar_by_vec(w_b, cp2.r_b)
                    - v_a
                    - b2_cross_scalar_by_vec(w_a, cp2.r_a);
                let vn1 = b2_dot(dv1, normal);
                let vn2 = b2_dot(dv2, normal);
                let mut b = B2vec2 {
                    x: vn1 - cp1.velocity_bias,
                    y: vn2 - cp2.velocity_bias,
                };
                b -= b2_mul(vc.k, a);
                let mut apply = |x: B2vec2| {
                    let d = x - a;
                    let p1 = d.x * normal;
                    let p2 = d.y * normal;
                    v_a -= m_a * (p1 + p2);
                    w_a -= i_a * (b2_cross(cp1.r_a, p1) + b2_cross(cp2.r_a, p2));
                    v_b += m_b * (p1 + p2);
                    w_b += i_b * (b2_cross(cp1.r_b, p1) + b2_cross(cp2.r_b, p2));
                    cp1.normal_impulse = x.x;
                    cp2.normal_impulse = x.y;
                };
                // Case 1: both points active.
                let x = -b2_mul(vc.normal_mass, b);
                if x.x >= 0.0 && x.y >= 0.0 {
                    apply(x);
                } else {
                    // Case 2: point 1 only.
                    let x = B2vec2::new(-cp1.normal_mass * b.x, 0.0);
                    let vn2 = vc.k.ex.y * x.x + b.y;
                    if x.x >= 0.0 && vn2 >= 0.0 {
                        apply(x);
                    } else {
                        // Case 3: point 2 only.
                        let x = B2vec2::new(0.0, -cp2.normal_mass * b.y);
                        let vn1 = vc.k.ey.x * x.y + b.x;
                        if x.y >= 0.0 && vn1 >= 0.0 {
                            apply(x);
                        } else if b.x >= 0.0 && b.y >= 0.0 {
                            // Case 4: none.
                            apply(B2vec2::new(0.0, 0.0));
                        }
                    }
                }
            }
            self.velocities[vc.index_a] = Velocity { v: v_a, w: w_a };
            self.velocities[vc.index_b] = Velocity { v: v_b, w: w_b };
        }
    }

    /// `b2ContactSolver::StoreImpulses`.
    fn store_impulses(&mut self) {
        for vc in &self.vcs {
            let m = &mut self.contacts[self.island_contacts[vc.contact]].manifold;
            for j in 0..vc.point_count {
                m.points[j].normal_impulse = vc.points[j].normal_impulse;
                m.points[j].tangent_impulse = vc.points[j].tangent_impulse;
            }
        }
    }

    /// `b2ContactSolver::SolvePositionConstraints` (or the TOI variant when `toi` is
    /// `Some((index_a, index_b))`).
    fn solve_position_constraints(&mut self, toi: Option<(usize, usize)>) -> bool {
        let mut min_separation = 0.0f32;
        for pc in &self.pcs {
            let (mut m_a, mut i_a, mut m_b, mut i_b) =
                (pc.inv_mass_a, pc.inv_ia, pc.inv_mass_b, pc.inv_ib);
            if let Some((ta, tb)) = toi {
                if !(pc.index_a == ta || pc.index_a == tb) {
                    m_a = 0.0;
                    i_a = 0.0;
                }
                if !(pc.index_b == ta || pc.index_b == tb) {
                    m_b = 0.0;
                    i_b = 0.0;
                }
            }
            let baumgarte = if toi.is_some() {
                B2_TOI_BAUMGARTE
            } else {
                B2_BAUMGARTE
            };
            let Position {
                c: mut c_a,
                a: mut a_a,
            } = self.positions[pc.index_a];
            let Position {
                c: mut c_b,
                a: mut a_b,
            } = self.positions[pc.index_b];
            for j in 0..pc.point_count {
                let mut xf_a = B2Transform::default();
                let mut xf_b = B2Transform::default();
                xf_a.q.set(a_a);
                xf_b.q.set(a_b);
                xf_a.p = c_a - b2_mul_rot_by_vec2(xf_a.q, pc.local_center_a);
                xf_b.p = c_b - b2_mul_rot_by_vec2(xf_b.q, pc.local_center_b);
                let (normal, point, separation) = position_manifold(pc, &xf_a, &xf_b, j);
                let r_a = point - c_a;
                let r_b = point - c_b;
                min_separation = b2_min(min_separation, separation);
                let c = b2_clamp(
                    baumgarte * (separation + B2_LINEAR_SLOP),
                    -B2_MAX_LINEAR_CORRECTION,
                    0.0,
                );
                let rn_a = b2_cross(r_a, normal);
                let rn_b = b2_cross(r_b, normal);
                let k = m_a + m_b + i_a * rn_a * rn_a + i_b * rn_b * rn_b;
                let impulse = if k > 0.0 { -c / k } else { 0.0 };
                let p = impulse * normal;
                c_a -= m_a * p;
                a_a -= i_a * b2_cross(r_a, p);
                c_b += m_b * p;
                a_b += i_b * b2_cross(r_b, p);
            }
            self.positions[pc.index_a] = Position { c: c_a, a: a_a };
            self.positions[pc.index_b] = Position { c: c_b, a: a_b };
        }
        if toi.is_some() {
            min_separation >= -1.5 * B2_LINEAR_SLOP
        } else {
            min_separation >= -3.0 * B2_LINEAR_SLOP
        }
    }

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
    fn solve_island(&mut self, step: &StepInfo) {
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
    fn solve_island_toi(&mut self, sub_step: &StepInfo, toi_a: usize, toi_b: usize) {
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

    /// `b2RevoluteJoint::InitVelocityConstraints` (box2d-rs 2.4.1).
    ///
    /// The limit: Box2D 2.3 decides at the start of each step whether the limit is active
    /// (`angle <= lower` or `angle >= upper`) and then only forbids the relative rotation
    /// from going further; 2.4's limit is always on and speculative (it stops a joint that
    /// would reach the limit during the step). `Engine::step` switches `enable_limit` to
    /// 2.3's state before the step, so the 2.4 equations compute what 2.3 computes (legs
    /// overshoot the limit by one step's travel and rest there, as in Gymnasium).
    fn joint_init_velocity(&mut self, k: usize, step: &StepInfo) {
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
    fn joint_solve_velocity(&mut self, k: usize, step: &StepInfo) {
        let j = &mut self.joints[k];
        let mut a = self.velocities[j.index_a];
        let mut b = self.velocities[j.index_b];
        revolute_solve_velocity(j, step, &mut a, &mut b);
        self.velocities[j.index_a] = a;
        self.velocities[j.index_b] = b;
    }

    /// Box2D 2.3's `b2RevoluteJoint::InitVelocityConstraints` (what pybox2d 2.3.10 runs):
    /// the limit state is chosen from the joint angle at the start of the step, and the
    /// point and limit constraints share one 3×3 effective mass.
    fn joint_init_velocity_23(&mut self, k: usize, step: &StepInfo) {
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
    fn joint_solve_position_23(&mut self, k: usize) -> bool {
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

    /// `b2RevoluteJoint::SolvePositionConstraints` (box2d-rs 2.4.1).
    fn joint_solve_position(&mut self, k: usize) -> bool {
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

/// `b2PositionSolverManifold::Initialize`: (normal, point, separation) of point `index`.
fn position_manifold(
    pc: &PositionConstraint,
    xf_a: &B2Transform,
    xf_b: &B2Transform,
    index: usize,
) -> (B2vec2, B2vec2, f32) {
    use box2d_rs::b2_collision::B2manifoldType;
    match pc.mtype {
        B2manifoldType::ECircles => {
            let point_a = b2_mul_transform_by_vec2(*xf_a, pc.local_point);
            let point_b = b2_mul_transform_by_vec2(*xf_b, pc.local_points[0]);
            let mut normal = point_b - point_a;
            normal.normalize();
            let point = 0.5 * (point_a + point_b);
            let separation = b2_dot(point_b - point_a, normal) - pc.radius_a - pc.radius_b;
            (normal, point, separation)
        }
        B2manifoldType::EFaceA => {
            let normal = b2_mul_rot_by_vec2(xf_a.q, pc.local_normal);
            let plane_point = b2_mul_transform_by_vec2(*xf_a, pc.local_point);
            let clip_point = b2_mul_transform_by_vec2(*xf_b, pc.local_points[index]);
            let separation = b2_dot(clip_point - plane_point, normal) - pc.radius_a - pc.radius_b;
            (normal, clip_point, separation)
        }
        B2manifoldType::EFaceB => {
            let normal = b2_mul_rot_by_vec2(xf_b.q, pc.local_normal);
            let plane_point = b2_mul_transform_by_vec2(*xf_b, pc.local_point);
            let clip_point = b2_mul_transform_by_vec2(*xf_a, pc.local_points[index]);
            let separation = b2_dot(clip_point - plane_point, normal) - pc.radius_a - pc.radius_b;
            (-normal, clip_point, separation)
        }
    }
}

/// `b2RevoluteJoint::SolveVelocityConstraints` (box2d-rs 2.4.1) on the velocities of its
/// two bodies, which the caller may keep in registers across iterations.
#[inline(always)]
fn revolute_solve_velocity(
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
fn revolute_solve_velocity_23(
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

/// The kind of a TOI separation function (box2d-rs `B2separationFunctionType`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum SeparationKind {
    Points,
    FaceA,
    FaceB,
}

/// box2d-rs's `B2separationFunction` (time of impact).
struct SeparationFunction<'a> {
    proxy_a: &'a B2distanceProxy,
    proxy_b: &'a B2distanceProxy,
    sweep_a: B2Sweep,
    sweep_b: B2Sweep,
    kind: SeparationKind,
    local_point: B2vec2,
    axis: B2vec2,
}

impl<'a> SeparationFunction<'a> {
    fn new(
        cache: &B2simplexCache,
        proxy_a: &'a B2distanceProxy,
        sweep_a: &B2Sweep,
        proxy_b: &'a B2distanceProxy,
        sweep_b: &B2Sweep,
        t1: f32,
    ) -> Self {
        let mut f = SeparationFunction {
            proxy_a,
            proxy_b,
            sweep_a: *sweep_a,
            sweep_b: *sweep_b,
            kind: SeparationKind::Points,
            local_point: B2vec2::zero(),
            axis: B2vec2::zero(),
        };
        let mut xf_a = B2Transform::default();
        let mut xf_b = B2Transform::default();
        f.sweep_a.get_transform(&mut xf_a, t1);
        f.sweep_b.get_transform(&mut xf_b, t1);
        if cache.count == 1 {
            let local_point_a = proxy_a.get_vertex(cache.index_a[0] as usize);
            let local_point_b = proxy_b.get_vertex(cache.index_b[0] as usize);
            let point_a = b2_mul_transform_by_vec2(xf_a, local_point_a);
            let point_b = b2_mul_transform_by_vec2(xf_b, local_point_b);
            f.axis = point_b - point_a;
            f.axis.normalize();
        } else if cache.index_a[0] == cache.index_a[1] {
            f.kind = SeparationKind::FaceB;
            let local_point_b1 = proxy_b.get_vertex(cache.index_b[0] as usize);
            let local_point_b2 = proxy_b.get_vertex(cache.index_b[1] as usize);
            f.axis = b2_cross_vec_by_scalar(local_point_b2 - local_point_b1, 1.0);
            f.axis.normalize();
            let normal = b2_mul_rot_by_vec2(xf_b.q, f.axis);
            f.local_point = 0.5 * (local_point_b1 + local_point_b2);
            let point_b = b2_mul_transform_by_vec2(xf_b, f.local_point);
            let local_point_a = proxy_a.get_vertex(cache.index_a[0] as usize);
            let point_a = b2_mul_transform_by_vec2(xf_a, local_point_a);
            if b2_dot(point_a - point_b, normal) < 0.0 {
                f.axis = -f.axis;
            }
        } else {
            f.kind = SeparationKind::FaceA;
            let local_point_a1 = proxy_a.get_vertex(cache.index_a[0] as usize);
            let local_point_a2 = proxy_a.get_vertex(cache.index_a[1] as usize);
            f.axis = b2_cross_vec_by_scalar(local_point_a2 - local_point_a1, 1.0);
            f.axis.normalize();
            let normal = b2_mul_rot_by_vec2(xf_a.q, f.axis);
            f.local_point = 0.5 * (local_point_a1 + local_point_a2);
            let point_a = b2_mul_transform_by_vec2(xf_a, f.local_point);
            let local_point_b = proxy_b.get_vertex(cache.index_b[0] as usize);
            let point_b = b2_mul_transform_by_vec2(xf_b, local_point_b);
            if b2_dot(point_b - point_a, normal) < 0.0 {
                f.axis = -f.axis;
            }
        }
        f
    }

    fn transforms(&self, t: f32) -> (B2Transform, B2Transform) {
        let mut xf_a = B2Transform::default();
        let mut xf_b = B2Transform::default();
        self.sweep_a.get_transform(&mut xf_a, t);
        self.sweep_b.get_transform(&mut xf_b, t);
        (xf_a, xf_b)
    }

    fn find_min_separation(&self, index_a: &mut i32, index_b: &mut i32, t: f32) -> f32 {
        let (xf_a, xf_b) = self.transforms(t);
        match self.kind {
            SeparationKind::Points => {
                let axis_a = b2_mul_t_rot_by_vec2(xf_a.q, self.axis);
                let axis_b = b2_mul_t_rot_by_vec2(xf_b.q, -self.axis);
                *index_a = self.proxy_a.get_support(axis_a) as i32;
                *index_b = self.proxy_b.get_support(axis_b) as i32;
                let point_a =
                    b2_mul_transform_by_vec2(xf_a, self.proxy_a.get_vertex(*index_a as usize));
                let point_b =
                    b2_mul_transform_by_vec2(xf_b, self.proxy_b.get_vertex(*index_b as usize));
                b2_dot(point_b - point_a, self.axis)
            }
            SeparationKind::FaceA => {
                let normal = b2_mul_rot_by_vec2(xf_a.q, self.axis);
                let point_a = b2_mul_transform_by_vec2(xf_a, self.local_point);
                let axis_b = b2_mul_t_rot_by_vec2(xf_b.q, -normal);
                *index_a = -1;
                *index_b = self.proxy_b.get_support(axis_b) as i32;
                let point_b =
                    b2_mul_transform_by_vec2(xf_b, self.proxy_b.get_vertex(*index_b as usize));
                b2_dot(point_b - point_a, normal)
            }
            SeparationKind::FaceB => {
                let normal = b2_mul_rot_by_vec2(xf_b.q, self.axis);
                let point_b = b2_mul_transform_by_vec2(xf_b, self.local_point);
                let axis_a = b2_mul_t_rot_by_vec2(xf_a.q, -normal);
                *index_b = -1;
                *index_a = self.proxy_a.get_support(axis_a) as i32;
                let point_a =
                    b2_mul_transform_by_vec2(xf_a, self.proxy_a.get_vertex(*index_a as usize));
                b2_dot(point_a - point_b, normal)
            }
        }
    }

    fn evaluate(&self, index_a: i32, index_b: i32, t: f32) -> f32 {
        let (xf_a, xf_b) = self.transforms(t);
        match self.kind {
            SeparationKind::Points => {
                let point_a =
                    b2_mul_transform_by_vec2(xf_a, self.proxy_a.get_vertex(index_a as usize));
                let point_b =
                    b2_mul_transform_by_vec2(xf_b, self.proxy_b.get_vertex(index_b as usize));
                b2_dot(point_b - point_a, self.axis)
            }
            SeparationKind::FaceA => {
                let normal = b2_mul_rot_by_vec2(xf_a.q, self.axis);
                let point_a = b2_mul_transform_by_vec2(xf_a, self.local_point);
                let point_b =
                    b2_mul_transform_by_vec2(xf_b, self.proxy_b.get_vertex(index_b as usize));
                b2_dot(point_b - point_a, normal)
            }
            SeparationKind::FaceB => {
                let normal = b2_mul_rot_by_vec2(xf_b.q, self.axis);
                let point_b = b2_mul_transform_by_vec2(xf_b, self.local_point);
                let point_a =
                    b2_mul_transform_by_vec2(xf_a, self.proxy_a.get_vertex(index_a as usize));
                b2_dot(point_a - point_b, normal)
            }
        }
    }
}

/// box2d-rs's `b2_time_of_impact` (conservative advancement), on a distance input whose
/// proxies were built once with the contact, so that no vertex vector is copied per call
/// (box2d-rs clones both proxies on every call). Returns the output state and time.
fn time_of_impact(
    dist: &mut B2distanceInput,
    sweep_a: B2Sweep,
    sweep_b: B2Sweep,
    t_max: f32,
) -> (B2toioutputState, f32) {
    let mut sweep_a = sweep_a;
    let mut sweep_b = sweep_b;
    sweep_a.normalize();
    sweep_b.normalize();
    let total_radius = dist.proxy_a.m_radius + dist.proxy_b.m_radius;
    let target = b2_max(B2_LINEAR_SLOP, total_radius - 3.0 * B2_LINEAR_SLOP);
    let tolerance = 0.25 * B2_LINEAR_SLOP;
    let mut t1 = 0.0f32;
    const K_MAX_ITERATIONS: i32 = 20;
    let mut iter = 0;
    let mut cache = B2simplexCache {
        count: 0,
        ..Default::default()
    };
    dist.use_radii = false;
    loop {
        let mut xf_a = B2Transform::default();
        let mut xf_b = B2Transform::default();
        sweep_a.get_transform(&mut xf_a, t1);
        sweep_b.get_transform(&mut xf_b, t1);
        dist.transform_a = xf_a;
        dist.transform_b = xf_b;
        let mut distance_output = B2distanceOutput::default();
        b2_distance_fn(&mut distance_output, &mut cache, dist);
        if distance_output.distance <= 0.0 {
            return (B2toioutputState::EOverlapped, 0.0);
        }
        if distance_output.distance < target + tolerance {
            return (B2toioutputState::ETouching, t1);
        }
        let fcn =
            SeparationFunction::new(&cache, &dist.proxy_a, &sweep_a, &dist.proxy_b, &sweep_b, t1);
        let mut t2 = t_max;
        let mut push_back_iter = 0;
        loop {
            let (mut index_a, mut index_b) = (0i32, 0i32);
            let mut s2 = fcn.find_min_separation(&mut index_a, &mut index_b, t2);
            if s2 > target + tolerance {
                return (B2toioutputState::ESeparated, t_max);
            }
            if s2 > target - tolerance {
                t1 = t2;
                break;
            }
            let mut s1 = fcn.evaluate(index_a, index_b, t1);
            if s1 < target - tolerance {
                return (B2toioutputState::EFailed, t1);
            }
            if s1 <= target + tolerance {
                return (B2toioutputState::ETouching, t1);
            }
            let mut root_iter_count = 0;
            let (mut a1, mut a2) = (t1, t2);
            loop {
                let t = if (root_iter_count & 1) == 1 {
                    a1 + (target - s1) * (a2 - a1) / (s2 - s1)
                } else {
                    0.5 * (a1 + a2)
                };
                root_iter_count += 1;
                let s = fcn.evaluate(index_a, index_b, t);
                if b2_abs(s - target) < tolerance {
                    t2 = t;
                    break;
                }
                if s > target {
                    a1 = t;
                    s1 = s;
                } else {
                    a2 = t;
                    s2 = s;
                }
                if root_iter_count == 50 {
                    break;
                }
            }
            push_back_iter += 1;
            if push_back_iter == B2_MAX_POLYGON_VERTICES {
                break;
            }
        }
        iter += 1;
        if iter == K_MAX_ITERATIONS {
            return (B2toioutputState::EFailed, t1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::physics::Physics;
    use super::*;

    /// A terrain like Gymnasium's (heights drawn from a fixed LCG, helipad flattened).
    fn terrain(seed: u64) -> ([f64; CHUNKS], [f64; CHUNKS]) {
        let mut x = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let mut h = [0.0; CHUNKS + 1];
        for v in h.iter_mut() {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *v = (x >> 11) as f64 / (1u64 << 53) as f64 * (VIEWPORT_H / SCALE / 2.0);
        }
        for v in &mut h[CHUNKS / 2 - 2..=CHUNKS / 2 + 2] {
            *v = VIEWPORT_H / SCALE / 4.0;
        }
        let mut cx = [0.0; CHUNKS];
        let mut sy = [0.0; CHUNKS];
        for i in 0..CHUNKS {
            cx[i] = VIEWPORT_W / SCALE / (CHUNKS as f64 - 1.0) * i as f64;
            let prev = if i == 0 { h[CHUNKS] } else { h[i - 1] };
            sy[i] = 0.33 * (prev + h[i] + h[i + 1]);
        }
        (cx, sy)
    }

    #[test]
    fn engine_reproduces_box2d_rs_world_bit_for_bit() {
        // Random engine pulses, both worlds driven by the same impulses (computed from
        // each world's own lander state, so any divergence would feed back and grow).
        let mut steps_compared = 0;
        let mut touched_ground = 0;
        let mut toi_events = 0;
        for seed in 0..12u64 {
            let (cx, sy) = terrain(seed);
            let force = [
                (seed as f64 * 337.0) % 2000.0 - 1000.0,
                (seed as f64 * 711.0) % 2000.0 - 1000.0,
            ];
            let reference = Physics::new(-10.0, &cx, &sy, force);
            let mut engine = Engine::new(-10.0, &cx, &sy, force);
            engine.box2d_rs_compat();
            assert_eq!(reference.masses(), engine.masses());
            let mut x = seed + 99;
            for t in 0..600 {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let action = (x >> 60) % 4;
                let l = engine.body_state(Which::Lander);
                assert_eq!(
                    reference.body_state(Which::Lander),
                    l,
                    "seed {seed} step {t}"
                );
                let angle = f64::from(l.angle);
                let (tip, side) = ((angle.sin(), angle.cos()), (-angle.cos(), angle.sin()));
                let d = [
                    ((x >> 20) % 1000) as f64 / 30_000.0,
                    ((x >> 30) % 1000) as f64 / 30_000.0,
                ];
                let pos = (f64::from(l.pos[0]), f64::from(l.pos[1]));
                if action == 2 {
                    let ox = tip.0 * (4.0 / SCALE + 2.0 * d[0]) + side.0 * d[1];
                    let oy = -tip.1 * (4.0 / SCALE + 2.0 * d[0]) - side.1 * d[1];
                    let imp = [-ox * MAIN_ENGINE_POWER, -oy * MAIN_ENGINE_POWER];
                    reference.apply_impulse(imp, [pos.0 + ox, pos.1 + oy]);
                    engine.apply_impulse(imp, [pos.0 + ox, pos.1 + oy]);
                } else if action != 0 {
                    let dir = action as f64 - 2.0;
                    let ox = tip.0 * d[0] + side.0 * (3.0 * d[1] + dir * SIDE_ENGINE_AWAY / SCALE);
                    let oy = -tip.1 * d[0] - side.1 * (3.0 * d[1] + dir * SIDE_ENGINE_AWAY / SCALE);
                    let imp = [-ox * SIDE_ENGINE_POWER, -oy * SIDE_ENGINE_POWER];
                    let p = [
                        pos.0 + ox - tip.0 * 17.0 / SCALE,
                        pos.1 + oy + tip.1 * SIDE_ENGINE_HEIGHT / SCALE,
                    ];
                    reference.apply_impulse(imp, p);
                    engine.apply_impulse(imp, p);
                }
                if t % 7 == 3 {
                    // Wind and turbulence go through these two.
                    let (f, tq) = (
                        [((x >> 40) % 30) as f64 - 15.0, 0.0],
                        ((x >> 50) % 30) as f64 / 10.0 - 1.5,
                    );
                    reference.apply_force(f);
                    engine.apply_force(f);
                    reference.apply_torque(tq);
                    engine.apply_torque(tq);
                }
                reference.step();
                engine.step();
                steps_compared += 1;
                for which in [Which::Lander, Which::Leg(0), Which::Leg(1)] {
                    assert_eq!(
                        reference.body_state(which),
                        engine.body_state(which),
                        "seed {seed} step {t} {which:?}"
                    );
                }
                for i in 0..2 {
                    assert_eq!(
                        reference.joint_angle(i).to_bits(),
                        engine.joint_angle(i).to_bits()
                    );
                }
                assert_eq!(
                    reference.contacts(),
                    engine.contacts(),
                    "seed {seed} step {t}"
                );
                let c = engine.contacts();
                if c.leg_contact.iter().any(|&b| b) {
                    touched_ground += 1;
                }
                if c.game_over || !engine.body_state(Which::Lander).awake || l.pos[0].abs() > 30.0 {
                    break;
                }
            }
            toi_events += engine.core.toi_events;
        }
        assert!(steps_compared > 500, "{steps_compared}");
        assert!(toi_events > 0, "no time-of-impact event was compared");
        assert!(touched_ground > 0, "no episode reached the ground");
    }
}
