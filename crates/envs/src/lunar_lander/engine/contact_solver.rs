//! Box2D 2.4.1's `b2_contact_solver.cpp` (box2d-rs `private/dynamics/b2_contact_solver.rs`):
//! the velocity and position constraints of an island's contacts (the `b2ContactSolver`
//! constructor), `InitializeVelocityConstraints`, `WarmStart`, `SolveVelocityConstraints`
//! with the two-point block solver, `StoreImpulses`, `SolvePositionConstraints` and its
//! TOI variant, and `b2PositionSolverManifold::Initialize`.

use box2d_rs::b2_collision::B2worldManifold;
use box2d_rs::b2_common::{
    B2_BAUMGARTE, B2_LINEAR_SLOP, B2_MAX_LINEAR_CORRECTION, B2_TOI_BAUMGARTE,
};
use box2d_rs::b2_math::{
    B2Mat22, B2Transform, B2vec2, b2_clamp, b2_cross, b2_cross_scalar_by_vec,
    b2_cross_vec_by_scalar, b2_dot, b2_max, b2_min, b2_mul, b2_mul_rot_by_vec2,
    b2_mul_transform_by_vec2,
};

use super::time_step::{Position, StepInfo, Velocity};
use super::world::Core;

#[derive(Debug, Clone, Copy, Default)]
pub(super) struct VelocityPoint {
    r_a: B2vec2,
    r_b: B2vec2,
    normal_impulse: f32,
    tangent_impulse: f32,
    normal_mass: f32,
    tangent_mass: f32,
    velocity_bias: f32,
}

#[derive(Debug, Clone, Copy, Default)]
pub(super) struct VelocityConstraint {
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
pub(super) struct PositionConstraint {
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

impl Core {
    /// Builds the contact solver's constraints for the island's contacts
    /// (`b2ContactSolver` constructor).
    pub(super) fn build_constraints(&mut self, step: &StepInfo) {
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
    pub(super) fn initialize_velocity_constraints(&mut self) {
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
    pub(super) fn warm_start(&mut self) {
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
    pub(super) fn solve_velocity_constraints(&mut self) {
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
    pub(super) fn store_impulses(&mut self) {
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
    pub(super) fn solve_position_constraints(&mut self, toi: Option<(usize, usize)>) -> bool {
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
