//! The camera: orbit, pan and zoom about a target point, Z up, and a fit that frames a box.
//! One type for the window and the headless mode, so both show the same view. It owns the
//! view and projection matrices (wgpu's clip space: depth 0..1) and projecting world points to
//! pixels, which the image tests use to find what they look for.

use glam::{Mat4, Vec3, Vec4Swizzles};

/// The fraction of the picture's half-width (and half-height) kept clear around a fitted box.
pub const FIT_MARGIN: f32 = 0.04;

/// Lowest and highest elevation, radians (short of the poles, where yaw degenerates).
const PITCH_LIMIT: f32 = 1.5;

/// An orbiting camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The point looked at and orbited about (world, m).
    pub target: Vec3,
    /// Distance from the eye to the target, m.
    pub distance: f32,
    /// Azimuth of the eye about the target, radians from +X towards +Y.
    pub yaw: f32,
    /// Elevation of the eye above the target's horizontal plane, radians.
    pub pitch: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            target: Vec3::ZERO,
            distance: 10.0,
            yaw: (-58.0f32).to_radians(),
            pitch: 32.0f32.to_radians(),
            fov_y: 40.0f32.to_radians(),
        }
    }
}

impl Camera {
    /// The default direction of view, placed so that the box `[min, max]` fits the picture
    /// at `aspect` (width / height): its bounding sphere lies inside the view cone.
    pub fn fit(min: Vec3, max: Vec3, aspect: f32) -> Self {
        let mut c = Self::default();
        c.fit_box(min, max, aspect);
        c
    }

    /// Keeps the direction of view, moves the target to the box's centre and the eye as close
    /// as it can be with every corner of `[min, max]` inside the picture (within
    /// [`FIT_MARGIN`] of its edges) at `aspect`.
    pub fn fit_box(&mut self, min: Vec3, max: Vec3, aspect: f32) {
        let radius = ((max - min).length() * 0.5).max(1e-3);
        self.target = (min + max) * 0.5;
        // The bounding sphere always fits at this distance; bisect towards the box.
        let far = radius / self.half_fov_min(aspect).sin();
        let corners: Vec<Vec3> = (0..8)
            .map(|k| {
                Vec3::new(
                    if k & 1 == 0 { min.x } else { max.x },
                    if k & 2 == 0 { min.y } else { max.y },
                    if k & 4 == 0 { min.z } else { max.z },
                )
            })
            .collect();
        let fits = |cam: &Camera| {
            let m = cam.clip_from_world(aspect);
            corners.iter().all(|c| {
                let clip = m * c.extend(1.0);
                clip.z >= 0.0
                    && clip.x.abs() <= (1.0 - FIT_MARGIN) * clip.w
                    && clip.y.abs() <= (1.0 - FIT_MARGIN) * clip.w
            })
        };
        let (mut lo, mut hi) = (0.05 * far, far);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            self.distance = mid;
            if fits(self) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        self.distance = hi;
    }

    /// An eye at `from` looking at `at` with vertical field of view `fov_y` (the elevation
    /// kept short of the poles; an eye on the target stands 1 m back).
    pub fn looking(from: Vec3, at: Vec3, fov_y: f32) -> Self {
        let back = from - at;
        let distance = back.length();
        if distance < 1e-6 {
            return Self {
                target: at,
                distance: 1.0,
                fov_y,
                ..Self::default()
            };
        }
        Self {
            target: at,
            distance,
            yaw: back.y.atan2(back.x),
            pitch: (back.z / distance).asin().clamp(-PITCH_LIMIT, PITCH_LIMIT),
            fov_y,
        }
    }

    /// The smaller of the half fields of view (vertical, horizontal), radians.
    fn half_fov_min(&self, aspect: f32) -> f32 {
        let half_v = self.fov_y * 0.5;
        let half_h = (half_v.tan() * aspect.max(1e-3)).atan();
        half_v.min(half_h)
    }

    /// The unit vector from the target towards the eye.
    pub fn backward(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        Vec3::new(cp * cy, cp * sy, sp)
    }

    /// The eye's position (world).
    pub fn eye(&self) -> Vec3 {
        self.target + self.backward() * self.distance
    }

    /// Turns the eye about the target by `d_yaw` and `d_pitch` radians (the distance is
    /// kept; the elevation stays short of the poles).
    pub fn orbit(&mut self, d_yaw: f32, d_pitch: f32) {
        self.yaw = (self.yaw + d_yaw).rem_euclid(std::f32::consts::TAU);
        self.pitch = (self.pitch + d_pitch).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Moves target and eye together, by fractions of the view's height at the target
    /// (`dx` to the right, `dy` up on the screen).
    pub fn pan(&mut self, dx: f32, dy: f32) {
        let back = self.backward();
        let right = Vec3::Z.cross(back).normalize_or(Vec3::X);
        let up = back.cross(right);
        let height = 2.0 * self.distance * (self.fov_y * 0.5).tan();
        self.target += (right * dx + up * dy) * height;
    }

    /// Multiplies the distance by `factor` (below 1 moves closer).
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance * factor).clamp(1e-2, 1e5);
        }
    }

    /// World → view.
    pub fn view_from_world(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Z)
    }

    /// The near and far planes, m: from the distance, so any scene fits.
    pub fn clip_planes(&self) -> (f32, f32) {
        (self.distance * 0.01, self.distance * 20.0)
    }

    /// View → clip (wgpu: depth 0..1).
    pub fn clip_from_view(&self, aspect: f32) -> Mat4 {
        let (near, far) = self.clip_planes();
        glam::camera::rh::proj::directx::perspective(self.fov_y, aspect.max(1e-3), near, far)
    }

    /// World → clip.
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        self.clip_from_view(aspect) * self.view_from_world()
    }

    /// The pixel (x right, y down, from the top-left corner) where `world` appears in a
    /// `width × height` picture, or `None` behind the eye.
    pub fn project(&self, world: Vec3, width: u32, height: u32) -> Option<[f32; 2]> {
        let clip = self.clip_from_world(width as f32 / height.max(1) as f32) * world.extend(1.0);
        if clip.w <= 1e-6 {
            return None;
        }
        let ndc = clip.xyz() / clip.w;
        Some([
            (ndc.x * 0.5 + 0.5) * width as f32,
            (0.5 - ndc.y * 0.5) * height as f32,
        ])
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn looking_puts_the_eye_where_asked() {
        let (from, at) = (Vec3::new(3.0, -8.0, 5.0), Vec3::new(1.0, 2.0, 0.5));
        let c = Camera::looking(from, at, 0.7);
        assert!((c.eye() - from).length() < 1e-4, "{:?}", c.eye());
        assert_eq!(c.target, at);
        let on = Camera::looking(at, at, 0.7);
        assert!((on.distance - 1.0).abs() < 1e-6);
    }

    use super::*;

    fn corners(min: Vec3, max: Vec3) -> Vec<Vec3> {
        (0..8)
            .map(|k| {
                Vec3::new(
                    if k & 1 == 0 { min.x } else { max.x },
                    if k & 2 == 0 { min.y } else { max.y },
                    if k & 4 == 0 { min.z } else { max.z },
                )
            })
            .collect()
    }

    #[test]
    fn fit_shows_every_corner_of_the_box() {
        let (min, max) = (Vec3::new(-6.0, -7.0, 0.0), Vec3::new(6.0, 4.0, 10.0));
        for (w, h) in [(320, 200), (1280, 720), (400, 800)] {
            let cam = Camera::fit(min, max, w as f32 / h as f32);
            for c in corners(min, max) {
                let [x, y] = cam.project(c, w, h).expect("in front of the eye");
                assert!(
                    (0.0..=w as f32).contains(&x) && (0.0..=h as f32).contains(&y),
                    "{c} at ({x}, {y}) outside {w}x{h}"
                );
            }
            let [x, y] = cam.project((min + max) * 0.5, w, h).expect("centre");
            assert!((x - w as f32 / 2.0).abs() < 0.5 && (y - h as f32 / 2.0).abs() < 0.5);
        }
    }

    #[test]
    fn orbit_keeps_the_distance_and_the_target() {
        let mut cam = Camera::fit(Vec3::splat(-1.0), Vec3::splat(1.0), 1.5);
        let (target, d) = (cam.target, cam.distance);
        for k in 0..50 {
            cam.orbit(0.3, if k % 2 == 0 { 0.7 } else { -0.4 });
            assert_eq!(cam.target, target);
            assert!(((cam.eye() - target).length() - d).abs() < 1e-4 * d);
            assert!(cam.pitch.abs() <= PITCH_LIMIT);
        }
    }

    #[test]
    fn pan_moves_target_and_eye_together_and_zoom_scales_the_distance() {
        let mut cam = Camera::default();
        let offset = cam.eye() - cam.target;
        cam.pan(0.25, -0.1);
        assert!((cam.eye() - cam.target - offset).length() < 1e-4);
        assert!(cam.target.length() > 0.1);
        let [x, _] = cam.project(Vec3::ZERO, 200, 100).expect("in front");
        assert!(x < 100.0, "panning right moves the old target left: {x}");
        cam.zoom(0.5);
        assert!((cam.distance - 5.0).abs() < 1e-4);
        cam.zoom(f32::NAN);
        assert!((cam.distance - 5.0).abs() < 1e-4);
    }

    #[test]
    fn points_behind_the_eye_do_not_project() {
        let cam = Camera::default();
        let behind = cam.eye() + cam.backward() * 5.0;
        assert!(cam.project(behind, 100, 100).is_none());
    }
}
