//! Box2D 2.4.1's `b2_fixture.h` (box2d-rs `b2_fixture.rs`): a fixture's body, shape,
//! material and broad-phase proxy; the shapes are box2d-rs's own edge and polygon. The
//! distance proxy of a shape is `b2DistanceProxy::Set` of `b2_distance.cpp`, filled into
//! a proxy kept with each possible contact.

use box2d_rs::b2_distance::B2distanceProxy;
use box2d_rs::b2_shape::B2shapeDynTrait;
use box2d_rs::shapes::b2_edge_shape::B2edgeShape;
use box2d_rs::shapes::b2_polygon_shape::B2polygonShape;

#[derive(Debug, Clone)]
pub(super) enum Shape {
    Edge(B2edgeShape),
    Polygon(B2polygonShape),
}

impl Shape {
    pub(super) fn dyn_shape(&self) -> &dyn B2shapeDynTrait {
        match self {
            Shape::Edge(e) => e,
            Shape::Polygon(p) => p,
        }
    }

    pub(super) fn radius(&self) -> f32 {
        self.dyn_shape().get_base().m_radius
    }

    pub(super) fn fill_proxy(&self, proxy: &mut B2distanceProxy) {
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
pub(super) struct Fixture {
    pub(super) body: usize,
    pub(super) shape: Shape,
    pub(super) friction: f32,
    pub(super) restitution: f32,
    pub(super) restitution_threshold: f32,
    pub(super) proxy_id: i32,
}
