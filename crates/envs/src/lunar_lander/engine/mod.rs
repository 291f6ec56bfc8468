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
//! default the leg joints are Box2D 2.3's revolute joint
//! ([`RevoluteJoint::v23`](revolute_joint::RevoluteJoint::v23): limit state chosen at the
//! start of each step, point and limit solved together by a 3×3 block solve, 2.3's
//! position correction). With `box2d_rs_compat` (tests only) they are box2d-rs's 2.4.1
//! joint, with the limit switched per step by 2.3's rule exactly as `physics::Physics`
//! does it on the `B2world` (including the wake-up that switching a box2d-rs limit
//! causes), and the engine then matches that world bit for bit.
//!
//! Time of impact is box2d-rs's `b2_time_of_impact` restated too (it clones both shape
//! proxies on every call); here each possible contact keeps its distance input, built
//! with the world.
//!
//! Allocation: none per step. `Engine::new` (each reset) allocates the world.
//!
//! # One file per Box2D source file
//!
//! Each file restates one source file of Box2D, so the "line for line" claim can be
//! checked file by file against box2d-rs 0.0.4 (`src/private/...`, a port of Box2D 2.4.1
//! whose files keep Box2D's names) or, for the 2.3 joint, against Box2D 2.3:
//!
//! | file | restates |
//! |---|---|
//! | [`world`] | `b2_world.cpp` (2.4.1): `b2World::Step`, `Solve` (island search), `SolveTOI`; the scene built as Gymnasium's `reset` builds it |
//! | [`island`] | `b2_island.cpp` (2.4.1): `b2Island::Solve` (integration, solver iterations, sleeping) and `SolveTOI` |
//! | [`contact_solver`] | `b2_contact_solver.cpp` (2.4.1): `b2ContactSolver` (constraints, warm start, velocity block solver, position correction) and `b2PositionSolverManifold` |
//! | [`contact_manager`] | `b2_contact_manager.cpp` (2.4.1): `AddPair` (the broad-phase callback), `Destroy`, `Collide` |
//! | [`contact`] | `b2_contact.cpp` (2.4.1): `b2Contact::Update` on `b2EdgeAndPolygonContact`; and Gymnasium's `ContactDetector` listener |
//! | [`body`] | `b2_body.cpp` / `b2_body.h` (2.4.1): `SetAwake`, `SynchronizeTransform`, `Advance`, `ResetMassData`, `SynchronizeFixtures` |
//! | [`fixture`] | `b2_fixture.h` (2.4.1): the fixture data; `b2DistanceProxy::Set` of `b2_distance.cpp` for its shape |
//! | [`revolute_joint`] | `b2_revolute_joint.h` (2.3 and 2.4.1): the joint's members, the union of both versions |
//! | [`revolute_joint_24`] | `b2_revolute_joint.cpp` (2.4.1, box2d-rs): velocity and position constraints |
//! | [`revolute_joint_23`] | `Box2D/Dynamics/Joints/b2RevoluteJoint.cpp` (2.3, what pybox2d 2.3.10 bundles): limit state, 3×3 block solve, position correction |
//! | [`time_of_impact`] | `b2_time_of_impact.cpp` (2.4.1): `b2SeparationFunction` and `b2TimeOfImpact` |
//! | [`time_step`] | `b2_time_step.h` (2.4.1): `b2TimeStep`, `b2Position`, `b2Velocity` |
//!
//! Not restated, called in box2d-rs as they are: the shapes (`b2_polygon_shape.cpp`,
//! `b2_edge_shape.cpp`: hull, mass, AABBs), the edge–polygon manifold
//! (`b2_collide_edge.cpp`), the world manifold (`b2_collision.cpp`), GJK distance
//! (`b2_distance.cpp`), the broad phase and its dynamic tree (`b2_broad_phase.cpp`,
//! `b2_dynamic_tree.cpp`) and the math (`b2_math.h`).

mod body;
mod contact;
mod contact_manager;
mod contact_solver;
mod fixture;
mod island;
mod revolute_joint;
mod revolute_joint_23;
mod revolute_joint_24;
mod time_of_impact;
mod time_step;
mod world;

pub(crate) use world::Engine;

use box2d_rs::b2_math::B2vec2;

use super::consts::*;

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

#[cfg(test)]
mod tests;
