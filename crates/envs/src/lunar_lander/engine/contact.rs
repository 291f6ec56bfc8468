//! Box2D 2.4.1's `b2_contact.cpp` (box2d-rs `private/dynamics/b2_contact.rs`) for the
//! scene's only contact kind, `b2EdgeAndPolygonContact` (`b2_edge_polygon_contact.cpp`):
//! the contact data and `b2Contact::Update` (new manifold, impulses carried over by
//! contact id, wake-up on a touching change, listener calls). The listener is Gymnasium's
//! `ContactDetector` (`lunar_lander.py`): `BeginContact` sets `game_over` when the hull
//! touches and a leg's `ground_contact`; `EndContact` clears the leg's.

use box2d_rs::b2_collision::{B2manifold, b2_collide_edge_and_polygon};
use box2d_rs::b2_distance::B2distanceInput;

use super::LANDER;
use super::fixture::Shape;
use super::world::Core;

/// A contact between ground fixture `fa` and dynamic fixture `fb` (box2d-rs's
/// `b2EdgeAndPolygonContact`: A is always the edge).
#[derive(Debug, Clone)]
pub(super) struct Contact {
    pub(super) live: bool,
    pub(super) fa: usize,
    pub(super) fb: usize,
    pub(super) ba: usize,
    pub(super) bb: usize,
    pub(super) manifold: B2manifold,
    pub(super) enabled: bool,
    pub(super) touching: bool,
    pub(super) island_flag: bool,
    pub(super) toi_flag: bool,
    pub(super) toi: f32,
    pub(super) toi_count: i32,
    pub(super) friction: f32,
    pub(super) restitution: f32,
    pub(super) threshold: f32,
    /// The shapes' distance proxies for time of impact, built with the world.
    pub(super) dist: B2distanceInput,
}

impl Core {
    /// `b2Contact::Update`.
    pub(super) fn update_contact(&mut self, slot: usize) {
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

    pub(super) fn begin_contact(&mut self, slot: usize) {
        let c = &self.contacts[slot];
        if c.bb == LANDER {
            self.listener.game_over = true;
        }
        if c.bb >= 2 {
            self.listener.leg_contact[c.bb - 2] = true;
        }
    }

    pub(super) fn end_contact(&mut self, slot: usize) {
        let c = &self.contacts[slot];
        if c.bb >= 2 {
            self.listener.leg_contact[c.bb - 2] = false;
        }
    }
}
