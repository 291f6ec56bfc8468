//! Box2D 2.4.1's `b2_time_of_impact.cpp` (box2d-rs `private/collision/b2_time_of_impact.rs`):
//! `b2SeparationFunction` and `b2TimeOfImpact` (conservative advancement with GJK
//! distance, box2d-rs's `b2_distance_fn`). Restated because box2d-rs's version clones both
//! shapes' distance proxies on every call; here each possible contact keeps its distance
//! input, built with the world.

use box2d_rs::b2_common::B2_LINEAR_SLOP;
use box2d_rs::b2_distance::{
    B2distanceInput, B2distanceOutput, B2distanceProxy, B2simplexCache, b2_distance_fn,
};
use box2d_rs::b2_math::{
    B2Sweep, B2Transform, B2vec2, b2_abs, b2_cross_vec_by_scalar, b2_dot, b2_max,
    b2_mul_rot_by_vec2, b2_mul_t_rot_by_vec2, b2_mul_transform_by_vec2,
};
use box2d_rs::b2_settings::B2_MAX_POLYGON_VERTICES;
use box2d_rs::b2_time_of_impact::B2toioutputState;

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
pub(super) fn time_of_impact(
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
