//! The LunarLander scene on `box2d_rs::B2world`, built exactly as Gymnasium's
//! `LunarLander.reset` builds it with pybox2d (same bodies, fixtures, filters, joints,
//! creation order and float32 conversions).
//!
//! The environment runs on [`super::engine`] (the same computation without
//! `Rc<RefCell<..>>`, so `Send`, allocation-free and faster); this module is the
//! reference that the engine is checked against bit for bit in its tests, and holds the
//! plain state types both share.

use std::cell::Cell;
use std::cell::RefCell;
use std::rc::Rc;

use box2d_rs::b2_body::{B2body, B2bodyDef, B2bodyType, BodyPtr};
use box2d_rs::b2_contact::B2contactDynTrait;
use box2d_rs::b2_fixture::{B2filter, B2fixtureDef};
use box2d_rs::b2_joint::{
    B2JointDefEnum, B2jointDef, B2jointPtr, B2jointType, JointAsDerived, JointAsDerivedMut,
};
use box2d_rs::b2_math::B2vec2;
use box2d_rs::b2_world::{B2world, B2worldPtr};
use box2d_rs::b2_world_callbacks::B2contactListener;
use box2d_rs::b2rs_common::UserDataType;
use box2d_rs::joints::b2_revolute_joint::B2revoluteJointDef;
use box2d_rs::shapes::b2_edge_shape::B2edgeShape;
use box2d_rs::shapes::b2_polygon_shape::B2polygonShape;

use super::consts::*;

/// User data of the box2d-rs world: every fixture carries a tag saying which body it
/// belongs to, so the contact listener never has to borrow a body.
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct Ud;

impl UserDataType for Ud {
    type Fixture = u8;
    type Body = u8;
    type Joint = u8;
}

/// Fixture tags.
const TAG_GROUND: u8 = 0;
const TAG_LANDER: u8 = 1;
const TAG_LEG0: u8 = 2;
const TAG_LEG1: u8 = 3;

/// What Gymnasium's `ContactDetector` records.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ContactState {
    /// The lander's body touched something (the ground): `game_over`.
    pub game_over: bool,
    /// `legs[i].ground_contact`.
    pub leg_contact: [bool; 2],
}

/// Gymnasium's `ContactDetector`: `BeginContact` sets `game_over` when the lander body is
/// in the contact and sets a leg's `ground_contact`; `EndContact` clears it.
struct ContactDetector {
    state: Rc<Cell<ContactState>>,
}

impl ContactDetector {
    fn tags(contact: &dyn B2contactDynTrait<Ud>) -> (u8, u8) {
        let base = contact.get_base();
        let a = base
            .get_fixture_a()
            .borrow()
            .get_user_data()
            .unwrap_or(TAG_GROUND);
        let b = base
            .get_fixture_b()
            .borrow()
            .get_user_data()
            .unwrap_or(TAG_GROUND);
        (a, b)
    }
}

impl B2contactListener<Ud> for ContactDetector {
    fn begin_contact(&mut self, contact: &mut dyn B2contactDynTrait<Ud>) {
        let (a, b) = Self::tags(contact);
        let mut s = self.state.get();
        if a == TAG_LANDER || b == TAG_LANDER {
            s.game_over = true;
        }
        for (i, tag) in [TAG_LEG0, TAG_LEG1].into_iter().enumerate() {
            if a == tag || b == tag {
                s.leg_contact[i] = true;
            }
        }
        self.state.set(s);
    }

    fn end_contact(&mut self, contact: &mut dyn B2contactDynTrait<Ud>) {
        let (a, b) = Self::tags(contact);
        let mut s = self.state.get();
        for (i, tag) in [TAG_LEG0, TAG_LEG1].into_iter().enumerate() {
            if a == tag || b == tag {
                s.leg_contact[i] = false;
            }
        }
        self.state.set(s);
    }
}

/// Position, angle and velocities of one body, as Box2D holds them (float32).
#[derive(Debug, Default, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BodyState {
    /// World position of the body origin, metres.
    pub pos: [f32; 2],
    /// Angle, radians.
    pub angle: f32,
    /// Linear velocity of the centre of mass, m/s.
    pub linvel: [f32; 2],
    /// Angular velocity, rad/s.
    pub angvel: f32,
    /// Box2D's awake flag.
    pub awake: bool,
}

/// The world of one episode.
pub(crate) struct Physics {
    world: B2worldPtr<Ud>,
    lander: BodyPtr<Ud>,
    legs: [BodyPtr<Ud>; 2],
    joints: [B2jointPtr<Ud>; 2],
    contacts: Rc<Cell<ContactState>>,
}

impl std::fmt::Debug for Physics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Physics")
            .field("lander", &self.body_state(Body::Lander))
            .field("contacts", &self.contacts.get())
            .finish_non_exhaustive()
    }
}

/// Which body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Body {
    Lander,
    Leg(usize),
}

fn v2(x: f64, y: f64) -> B2vec2 {
    B2vec2::new(x as f32, y as f32)
}

impl Physics {
    /// Builds the world as Gymnasium's `reset` does, from the terrain's chunk x and
    /// smoothed heights (float64, as Python computes them), and applies the initial
    /// force to the lander's centre.
    pub(crate) fn new(
        gravity: f64,
        chunk_x: &[f64; CHUNKS],
        smooth_y: &[f64; CHUNKS],
        force: [f64; 2],
    ) -> Self {
        let world = B2world::<Ud>::new(v2(0.0, gravity));
        let contacts = Rc::new(Cell::new(ContactState::default()));
        world
            .borrow_mut()
            .set_contact_listener(Rc::new(RefCell::new(ContactDetector {
                state: contacts.clone(),
            })));

        let w = VIEWPORT_W / SCALE;
        let h = VIEWPORT_H / SCALE;

        // The moon: a static body whose first fixture is the edge (0,0)-(W,0) with
        // pybox2d's default fixture (density 0, friction 0.2), then one edge per chunk.
        let moon = B2world::create_body(world.clone(), &B2bodyDef::default());
        let mut bottom = B2edgeShape::default();
        bottom.set_two_sided(v2(0.0, 0.0), v2(w, 0.0));
        let fd = B2fixtureDef::<Ud> {
            shape: Some(Rc::new(RefCell::new(bottom))),
            user_data: Some(TAG_GROUND),
            ..Default::default()
        };
        B2body::create_fixture(moon.clone(), &fd);
        for i in 0..CHUNKS - 1 {
            let mut edge = B2edgeShape::default();
            edge.set_two_sided(
                v2(chunk_x[i], smooth_y[i]),
                v2(chunk_x[i + 1], smooth_y[i + 1]),
            );
            let fd = B2fixtureDef::<Ud> {
                shape: Some(Rc::new(RefCell::new(edge))),
                user_data: Some(TAG_GROUND),
                density: 0.0,
                friction: 0.1,
                ..Default::default()
            };
            B2body::create_fixture(moon.clone(), &fd);
        }
        let _ = h;

        // The lander.
        let initial_x = VIEWPORT_W / SCALE / 2.0;
        let initial_y = VIEWPORT_H / SCALE;
        let lander = B2world::create_body(
            world.clone(),
            &B2bodyDef {
                body_type: B2bodyType::B2DynamicBody,
                position: v2(initial_x, initial_y),
                angle: 0.0,
                ..Default::default()
            },
        );
        let mut poly = B2polygonShape::default();
        let verts: Vec<B2vec2> = LANDER_POLY
            .iter()
            .map(|&(x, y)| v2(x / SCALE, y / SCALE))
            .collect();
        poly.set(&verts);
        B2body::create_fixture(
            lander.clone(),
            &B2fixtureDef::<Ud> {
                shape: Some(Rc::new(RefCell::new(poly))),
                user_data: Some(TAG_LANDER),
                density: 5.0,
                friction: 0.1,
                restitution: 0.0,
                filter: B2filter {
                    category_bits: 0x0010,
                    mask_bits: 0x001,
                    group_index: 0,
                },
                ..Default::default()
            },
        );
        lander
            .borrow_mut()
            .apply_force_to_center(v2(force[0], force[1]), true);

        // The legs, each on a revolute joint with a motor and limits.
        let mut legs = Vec::with_capacity(2);
        let mut joints = Vec::with_capacity(2);
        for (k, i) in [-1.0f64, 1.0].into_iter().enumerate() {
            let leg = B2world::create_body(
                world.clone(),
                &B2bodyDef {
                    body_type: B2bodyType::B2DynamicBody,
                    position: v2(initial_x - i * LEG_AWAY / SCALE, initial_y),
                    angle: (i * 0.05) as f32,
                    ..Default::default()
                },
            );
            let mut bx = B2polygonShape::default();
            bx.set_as_box((LEG_W / SCALE) as f32, (LEG_H / SCALE) as f32);
            B2body::create_fixture(
                leg.clone(),
                &B2fixtureDef::<Ud> {
                    shape: Some(Rc::new(RefCell::new(bx))),
                    user_data: Some(if k == 0 { TAG_LEG0 } else { TAG_LEG1 }),
                    density: 1.0,
                    restitution: 0.0,
                    filter: B2filter {
                        category_bits: 0x0020,
                        mask_bits: 0x001,
                        group_index: 0,
                    },
                    ..Default::default()
                },
            );
            let (lower, upper) = if k == 0 {
                (0.9 - 0.5, 0.9)
            } else {
                (-0.9, -0.9 + 0.5)
            };
            let rjd = B2revoluteJointDef::<Ud> {
                base: B2jointDef {
                    jtype: B2jointType::ERevoluteJoint,
                    body_a: Some(lander.clone()),
                    body_b: Some(leg.clone()),
                    ..Default::default()
                },
                local_anchor_a: v2(0.0, 0.0),
                local_anchor_b: v2(i * LEG_AWAY / SCALE, LEG_DOWN / SCALE),
                // pybox2d's joint-def constructor sets `referenceAngle = bodyB.angle -
                // bodyA.angle` when both bodies are given: the leg's initial tilt.
                reference_angle: leg.borrow().get_angle() - lander.borrow().get_angle(),
                enable_motor: true,
                enable_limit: true,
                max_motor_torque: LEG_SPRING_TORQUE as f32,
                motor_speed: (0.3 * i) as f32,
                lower_angle: lower as f32,
                upper_angle: upper as f32,
            };
            let joint = world
                .borrow_mut()
                .create_joint(&B2JointDefEnum::RevoluteJoint(rjd));
            legs.push(leg);
            joints.push(joint);
        }
        let leg1 = legs.pop().expect("two legs");
        let leg0 = legs.pop().expect("two legs");
        let j1 = joints.pop().expect("two joints");
        let j0 = joints.pop().expect("two joints");
        Physics {
            world,
            lander,
            legs: [leg0, leg1],
            joints: [j0, j1],
            contacts,
        }
    }

    /// `ApplyLinearImpulse(impulse, point, wake=True)` on the lander.
    pub(crate) fn apply_impulse(&self, impulse: [f64; 2], point: [f64; 2]) {
        self.lander.borrow_mut().apply_linear_impulse(
            v2(impulse[0], impulse[1]),
            v2(point[0], point[1]),
            true,
        );
    }

    /// `ApplyForceToCenter(force, wake=True)` on the lander.
    pub(crate) fn apply_force(&self, force: [f64; 2]) {
        self.lander
            .borrow_mut()
            .apply_force_to_center(v2(force[0], force[1]), true);
    }

    /// `ApplyTorque(torque, wake=True)` on the lander.
    pub(crate) fn apply_torque(&self, torque: f64) {
        self.lander.borrow_mut().apply_torque(torque as f32, true);
    }

    /// `world.Step(1/FPS, 6*30, 2*30)`.
    ///
    /// Before stepping, each leg joint's limit is switched on only where Box2D 2.3 would
    /// treat it as active: Box2D 2.3 (`b2RevoluteJoint::InitVelocityConstraints`) sets
    /// the limit state from the joint angle at the start of the step (at the lower limit
    /// iff `angle <= lower`, at the upper iff `angle >= upper`, else inactive), and an
    /// active limit only stops the relative rotation (`Cdot >= 0`). Box2D 2.4's limit is
    /// always on and *speculative* (it also stops a joint that would reach the limit
    /// during the step), so left alone box2d-rs halts the legs exactly at the limit,
    /// where Box2D 2.3 lets them overshoot by one step's travel and rest there. With the
    /// limit switched per step the 2.4 solver computes what 2.3 computes.
    pub(crate) fn step(&self) {
        for j in &self.joints {
            let mut j = j.borrow_mut();
            if let JointAsDerivedMut::ERevoluteJoint(r) = j.as_derived_mut() {
                let angle = r.get_joint_angle();
                let active = angle <= r.get_lower_limit() || angle >= r.get_upper_limit();
                r.enable_limit(active);
            }
        }
        self.world
            .borrow_mut()
            .step((1.0 / FPS) as f32, VELOCITY_ITERATIONS, POSITION_ITERATIONS);
    }

    /// The lander's position, angle, velocities and awake flag.
    pub(crate) fn body_state(&self, which: Body) -> BodyState {
        let b = match which {
            Body::Lander => self.lander.borrow(),
            Body::Leg(i) => self.legs[i].borrow(),
        };
        let p = b.get_position();
        let v = b.get_linear_velocity();
        BodyState {
            pos: [p.x, p.y],
            angle: b.get_angle(),
            linvel: [v.x, v.y],
            angvel: b.get_angular_velocity(),
            awake: b.is_awake(),
        }
    }

    /// The revolute joint angle of leg `i`.
    pub(crate) fn joint_angle(&self, i: usize) -> f32 {
        match self.joints[i].borrow().as_derived() {
            JointAsDerived::ERevoluteJoint(j) => j.get_joint_angle(),
            _ => f32::NAN,
        }
    }

    /// Contact flags recorded by the listener.
    pub(crate) fn contacts(&self) -> ContactState {
        self.contacts.get()
    }

    /// Mass and rotational inertia of the lander and of one leg.
    pub(crate) fn masses(&self) -> [f32; 4] {
        let l = self.lander.borrow();
        let g = self.legs[0].borrow();
        [l.get_mass(), l.get_inertia(), g.get_mass(), g.get_inertia()]
    }
}
