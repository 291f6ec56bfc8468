//! Box2D 2.4.1's `b2_contact_manager.cpp` (box2d-rs
//! `private/dynamics/b2_contact_manager.rs`): `AddPair` (the broad phase's callback for a
//! new overlapping pair, with `ShouldCollide` and the default filter of the scene),
//! `Destroy` and `Collide` (update every contact, destroy those whose fat AABBs stopped
//! overlapping). Contacts live in fixed slots, one per ground fixture × dynamic fixture;
//! the world's and the bodies' contact lists keep box2d-rs's front-first order.

use box2d_rs::b2_broad_phase::AddPairTrait;
use box2d_rs::b2_collision::B2manifold;

use super::N_GROUND;
use super::world::{Core, Engine};

pub(super) struct PairAdder<'a>(pub(super) &'a mut Core);

impl AddPairTrait<usize> for PairAdder<'_> {
    fn add_pair(&mut self, a: Option<usize>, b: Option<usize>) {
        if let (Some(a), Some(b)) = (a, b) {
            self.0.add_pair(a, b);
        }
    }
}

impl Engine {
    /// `b2ContactManager::Collide`.
    pub(super) fn collide(&mut self) {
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
}
