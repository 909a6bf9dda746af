//! Where a picture (`--render`, `--record`) looks from: the kind's own direction framed on
//! what matters (the start, the goal and the paths: [`View::focus_box`]), a named view
//! (`--view iso|front|side|top`) framed the same way, or an eye and a target given
//! (`--look-from X,Y,Z --look-at X,Y,Z`). Obstacles that would hide what matters are then
//! made see-through by the kind ([`View::reveal`]).

use super::{Drawn, View};
use crate::render::Camera;
use glam::Vec3;

/// A named direction of view.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedView {
    /// From above a corner, 35° up (the isometric direction).
    Iso,
    /// From −y towards +y, slightly above.
    Front,
    /// From +x towards −x, slightly above.
    Side,
    /// From straight above.
    Top,
}

impl NamedView {
    /// Its yaw and pitch, radians (the camera's convention: yaw from +x towards +y of the
    /// direction from the target to the eye).
    fn angles(self) -> (f32, f32) {
        match self {
            Self::Iso => ((-45.0f32).to_radians(), 35.26f32.to_radians()),
            Self::Front => ((-90.0f32).to_radians(), 8.0f32.to_radians()),
            Self::Side => (0.0, 8.0f32.to_radians()),
            // The camera stops short of the pole, where its yaw would be undefined.
            Self::Top => ((-90.0f32).to_radians(), 1.5),
        }
    }
}

/// How a picture's camera is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Framing {
    /// The kind's own direction, framed on its focus.
    #[default]
    Auto,
    /// A named direction, framed on the focus.
    Named(NamedView),
    /// An eye at `from` looking at `at`.
    Look {
        /// The eye (world, m).
        from: Vec3,
        /// The point looked at.
        at: Vec3,
    },
}

impl Framing {
    /// The camera for a picture of `aspect` (width / height) of `drawn`, whose focus points
    /// (start, goal, paths: where the tree nodes of those states are drawn) are `focus`.
    pub fn camera<K: View>(&self, drawn: &Drawn<K>, aspect: f32, focus: &[[f32; 3]]) -> Camera {
        let (lo, hi) = K::focus_box(drawn.drawing(), focus);
        let mut camera = drawn.camera(aspect);
        match *self {
            Self::Auto => camera.fit_box(lo, hi, aspect),
            Self::Named(view) => {
                (camera.yaw, camera.pitch) = view.angles();
                camera.fit_box(lo, hi, aspect);
            }
            Self::Look { from, at } => camera = Camera::looking(from, at, camera.fov_y),
        }
        camera
    }
}

/// The box around `points`, if there are any.
pub fn bounds(points: &[[f32; 3]]) -> Option<(Vec3, Vec3)> {
    let mut it = points.iter().map(|p| Vec3::from(*p));
    let first = it.next()?;
    Some(it.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_hold_every_point() {
        assert_eq!(bounds(&[]), None);
        let (lo, hi) = bounds(&[[1.0, 5.0, -1.0], [-2.0, 3.0, 4.0]]).expect("a box");
        assert_eq!(lo, Vec3::new(-2.0, 3.0, -1.0));
        assert_eq!(hi, Vec3::new(1.0, 5.0, 4.0));
    }

    #[test]
    fn named_views_look_as_named() {
        let (yaw, pitch) = NamedView::Front.angles();
        let c = Camera {
            yaw,
            pitch,
            ..Camera::default()
        };
        // From −y: the eye lies on the −y side of the target, a little above it.
        assert!(c.backward().y < -0.9 && c.backward().z > 0.0);
        let (_, top) = NamedView::Top.angles();
        assert!(top > 1.4);
    }
}
