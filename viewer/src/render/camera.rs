//! An orbit camera: drag to orbit, right-drag or shift-drag to pan, scroll to
//! zoom, double-click to reset. World axes are the view's: x right, y up, z
//! toward the viewer at the default angle.

use glam::{Mat4, Vec3};

/// Orbit around `target` at `distance`, looking from `yaw`/`pitch` (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    /// Rotation about the world y axis (rad).
    pub yaw: f32,
    /// Elevation above the x–z plane (rad).
    pub pitch: f32,
    /// Distance from the target.
    pub distance: f32,
    /// The point orbited.
    pub target: Vec3,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            yaw: 0.6,
            pitch: 0.35,
            distance: 4.3,
            target: Vec3::ZERO,
        }
    }
}

/// Vertical field of view (rad).
const FOV_Y: f32 = 0.8;

impl OrbitCamera {
    /// Where the eye is.
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + self.distance * Vec3::new(sy * cp, sp, cy * cp)
    }

    /// World → clip space for a viewport of `aspect` = width / height
    /// (wgpu's depth range 0..1).
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let proj = Mat4::perspective_rh(FOV_Y, aspect.max(1e-3), 0.05, 100.0);
        proj * Mat4::look_at_rh(self.eye(), self.target, Vec3::Y)
    }

    /// Orbit by a mouse drag of `(dx, dy)` points.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * 0.01;
        self.pitch = (self.pitch + dy * 0.01).clamp(-1.55, 1.55);
    }

    /// Pan by a drag of `(dx, dy)` points in a view `height` points tall.
    pub fn pan(&mut self, dx: f32, dy: f32, height: f32) {
        let scale = 2.0 * self.distance * (FOV_Y / 2.0).tan() / height.max(1.0);
        let forward = (self.target - self.eye()).normalize_or_zero();
        let right = forward.cross(Vec3::Y).normalize_or_zero();
        let up = right.cross(forward);
        self.target += (-dx * right + dy * up) * scale;
    }

    /// Zoom by a scroll of `delta` points (positive: closer).
    pub fn zoom(&mut self, delta: f32) {
        self.distance = (self.distance * (-delta * 0.002).exp()).clamp(0.3, 40.0);
    }

    /// Zoom by `factor` (a pinch's or Ctrl+scroll's: above 1 spreads the
    /// fingers, moving the camera closer).
    pub fn zoom_by(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(0.3, 40.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_projects_to_the_centre_and_orbiting_keeps_it_there() {
        let mut c = OrbitCamera::default();
        for _ in 0..3 {
            let p = c.view_proj(1.5).project_point3(c.target);
            assert!(p.x.abs() < 1e-5 && p.y.abs() < 1e-5 && (0.0..1.0).contains(&p.z));
            c.orbit(40.0, -25.0);
        }
    }

    #[test]
    fn panning_moves_the_target_and_zoom_is_bounded() {
        let mut c = OrbitCamera::default();
        c.pan(100.0, 0.0, 500.0);
        assert!(c.target.length() > 0.1);
        c.zoom(1e6);
        assert!(c.distance >= 0.3);
    }
}
