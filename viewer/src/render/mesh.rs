//! Geometry for the 3D renderer, built on the CPU: translucent surfaces,
//! opaque surfaces and lines, in world coordinates (f32, display units),
//! and which opaque triangles also show, faintly, where something hides
//! them (the probe's rod inside a solid cone).

use glam::Vec3;

/// One vertex: position, normal (zero for unlit lines) and straight RGBA.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    /// Position, world units.
    pub pos: [f32; 3],
    /// Surface normal; zero means unlit.
    pub normal: [f32; 3],
    /// Colour, straight (not premultiplied) alpha.
    pub color: [f32; 4],
}

/// A scene's geometry. Translucent triangles are depth-sorted by the renderer
/// every frame, so they blend correctly from any angle.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// All vertices.
    pub vertices: Vec<Vertex>,
    /// Translucent triangles (indices into `vertices`).
    pub translucent: Vec<[u32; 3]>,
    /// Opaque triangles.
    pub opaque: Vec<[u32; 3]>,
    /// Line segments.
    pub lines: Vec<[u32; 2]>,
    /// Opaque triangles (also in `opaque`) drawn again, faintly, where
    /// something nearer hides them: a rod inside a solid cone still shows.
    pub xray: Vec<[u32; 3]>,
}

fn vertex(p: Vec3, n: Vec3, color: [f32; 4]) -> Vertex {
    Vertex {
        pos: p.to_array(),
        normal: n.to_array(),
        color,
    }
}

impl Mesh {
    fn push(&mut self, v: Vertex) -> u32 {
        self.vertices.push(v);
        u32::try_from(self.vertices.len() - 1).unwrap_or(u32::MAX)
    }

    /// A line segment.
    pub fn line(&mut self, a: Vec3, b: Vec3, color: [f32; 4]) {
        let i = self.push(vertex(a, Vec3::ZERO, color));
        let j = self.push(vertex(b, Vec3::ZERO, color));
        self.lines.push([i, j]);
    }

    /// A polyline through `points`.
    pub fn polyline(&mut self, points: &[Vec3], color: [f32; 4]) {
        for w in points.windows(2) {
            self.line(w[0], w[1], color);
        }
    }

    /// A flat-shaded triangle; translucent when `color`'s alpha is below 1.
    pub fn triangle(&mut self, a: Vec3, b: Vec3, c: Vec3, color: [f32; 4]) {
        let n = (b - a).cross(c - a).normalize_or_zero();
        let i = self.push(vertex(a, n, color));
        let j = self.push(vertex(b, n, color));
        let k = self.push(vertex(c, n, color));
        if color[3] < 1.0 {
            self.translucent.push([i, j, k]);
        } else {
            self.opaque.push([i, j, k]);
        }
    }

    /// A fan of triangles from `apex` through consecutive `rim` points: a
    /// ruled cone face.
    pub fn fan(&mut self, apex: Vec3, rim: &[Vec3], color: [f32; 4]) {
        for w in rim.windows(2) {
            self.triangle(apex, w[0], w[1], color);
        }
    }

    /// An arrow from `a` to `b` with a small opaque head.
    pub fn arrow(&mut self, a: Vec3, b: Vec3, color: [f32; 4]) {
        let d = b - a;
        let len = d.length();
        if len <= 0.0 {
            return;
        }
        let dir = d / len;
        let head = (0.12 * len).min(0.08);
        let base = b - dir * head;
        self.line(a, base, color);
        let side = dir.any_orthonormal_vector() * head * 0.4;
        let side2 = dir.cross(side);
        let solid = [color[0], color[1], color[2], 1.0];
        for (s, t) in [(side, side2), (side2, -side), (-side, -side2), (-side2, side)] {
            self.triangle(base + s, base + t, b, solid);
        }
    }

    /// A solid rod (hexagonal prism) from `a` to `b` with an arrow head
    /// ending exactly at `b`: a line thick enough to find at a glance, for
    /// the probe twist.
    pub fn rod(&mut self, a: Vec3, b: Vec3, radius: f32, color: [f32; 4]) {
        let dir = (b - a).normalize_or_zero();
        if dir == Vec3::ZERO {
            return;
        }
        self.stick(a, b, radius, color);
        // A head that ends exactly at `b` (the probe's tip is on the unit
        // sphere; nothing may poke past it).
        self.arrow(b - dir * 0.08, b, [color[0], color[1], color[2], 1.0]);
    }

    /// A solid hexagonal prism from `a` to `b`, without a head (a cone's
    /// edge).
    pub fn stick(&mut self, a: Vec3, b: Vec3, radius: f32, color: [f32; 4]) {
        let dir = (b - a).normalize_or_zero();
        if dir == Vec3::ZERO {
            return;
        }
        let u = dir.any_orthonormal_vector() * radius;
        let v = dir.cross(u);
        let ring = |k: usize| {
            let t = std::f32::consts::TAU * k as f32 / 6.0;
            u * t.cos() + v * t.sin()
        };
        let solid = [color[0], color[1], color[2], 1.0];
        for k in 0..6 {
            let (p, q) = (ring(k), ring(k + 1));
            self.triangle(a + p, b + p, b + q, solid);
            self.triangle(a + p, b + q, a + q, solid);
        }
    }

    /// An ellipsoid with semi-axes `axes` centred at the origin, as a
    /// latitude–longitude mesh (`rings` × `segments`).
    pub fn ellipsoid(&mut self, axes: Vec3, rings: usize, segments: usize, color: [f32; 4]) {
        let point = |i: usize, j: usize| {
            let lat = std::f32::consts::PI * (i as f32 / rings as f32 - 0.5);
            let lon = std::f32::consts::TAU * j as f32 / segments as f32;
            Vec3::new(lat.cos() * lon.cos(), lat.sin(), lat.cos() * lon.sin()) * axes
        };
        for i in 0..rings {
            for j in 0..segments {
                let (a, b, c, d) = (point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1));
                if i > 0 {
                    self.triangle(a, c, d, color);
                }
                if i + 1 < rings {
                    self.triangle(a, b, c, color);
                }
            }
        }
    }

    /// A flat band of `width` on a surface whose outward normal at `a` is
    /// `normal`, from `a` to `b`: a line that stays visible at any pixel
    /// density (the GPU's lines are one pixel wide). Opaque.
    pub fn band(&mut self, a: Vec3, b: Vec3, normal: Vec3, width: f32, color: [f32; 4]) {
        let side = (b - a).cross(normal).normalize_or_zero() * (width / 2.0);
        if side == Vec3::ZERO {
            return;
        }
        let solid = [color[0], color[1], color[2], 1.0];
        let n = normal.normalize_or_zero();
        let [i, j, k, l] = [a - side, a + side, b + side, b - side].map(|p| self.push(vertex(p, n, solid)));
        self.opaque.push([i, j, k]);
        self.opaque.push([i, k, l]);
    }

    /// Mark the opaque triangles added since the mesh had `from` of them
    /// as also drawn faintly where hidden ([`Mesh::xray`]).
    pub fn show_through(&mut self, from: usize) {
        let added = self.opaque.get(from..).unwrap_or_default().to_vec();
        self.xray.extend(added);
    }

    /// Triangles in total (for tests and stats).
    pub fn triangle_count(&self) -> usize {
        self.translucent.len() + self.opaque.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alpha_decides_translucency_and_fans_have_one_triangle_per_gap() {
        let mut m = Mesh::default();
        let rim = [Vec3::X, Vec3::Y, Vec3::Z, Vec3::X];
        m.fan(Vec3::ZERO, &rim, [1.0, 0.0, 0.0, 0.3]);
        m.triangle(Vec3::X, Vec3::Y, Vec3::Z, [1.0; 4]);
        assert_eq!((m.translucent.len(), m.opaque.len()), (3, 1));
        assert!(
            m.translucent
                .iter()
                .flatten()
                .all(|&i| (i as usize) < m.vertices.len())
        );
    }

    #[test]
    fn ellipsoid_vertices_lie_on_the_ellipsoid() {
        let mut m = Mesh::default();
        let axes = Vec3::new(2.0, 1.0, 0.5);
        m.ellipsoid(axes, 8, 12, [0.5; 4]);
        assert!(m.triangle_count() > 0);
        for v in &m.vertices {
            let p = Vec3::from(v.pos) / axes;
            assert!((p.length() - 1.0).abs() < 1e-5);
        }
    }
}
