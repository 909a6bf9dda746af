//! What each kind of scene looks like: the layer over the core's kinds that draws them and
//! lays out their side panel. A kind of scene the viewer, `--render` and `--record` show
//! implements [`View`] here, in its own module (its frame builder, made once from the
//! problem, with the camera, the tree's points and the frames, and the kind's
//! [`ProblemUi`]); [`Drawn`] holds a problem with its drawing. [`dispatch`] hands a loaded
//! scene's drawn problem to a [`ViewVisit`]: it is made from the core's one list of kinds
//! ([`flycrane_core::for_each_kind!`]), so a kind without a view does not compile.
//!
//! | module | the kind's look |
//! |---|---|
//! | [`flycrane`] | the crane, its cables and robots, the obstacles, the tree and path in 3-D |
//! | [`costmap`] | a 2-D cost map's landscape as a coloured height field |
//! | [`tree`] | the planner's trees as the renderer's segments, for every kind |
//! | [`framing`] | where a picture looks from: framed on the start, goal and paths, named views, an eye and a target |

pub mod costmap;
pub mod flycrane;
pub mod framing;
pub mod tree;

pub use framing::{Framing, NamedView};
pub use tree::{TreeSegments, TreeStyle, share_scale};

use crate::kinds::{Kind, KindError, SceneFile};
use crate::problem::StateOf;
use crate::render::{Camera, FrameDesc};
use glam::Vec3;
use std::ops::Deref;

/// What one frame of a problem shows, beyond the scene itself.
#[derive(Clone, Debug)]
pub struct Moment<'a, St> {
    /// The camera.
    pub camera: Camera,
    /// The configuration drawn solid (the playback's place, or the start).
    pub shown: Option<St>,
    /// The start and goal drawn, each with whether it is valid (an invalid one is drawn red).
    pub ends: [(&'a St, bool); 2],
    /// The tree.
    pub tree: Option<&'a TreeSegments>,
    /// The solution path.
    pub path: Option<&'a [St]>,
    /// The overlay's lines under the scene's name; `None`: no overlay.
    pub status: Option<Vec<String>>,
    /// The picture's height in pixels.
    pub height_px: u32,
    /// The last expansion's points, in step-by-step mode (drawn where the problem can).
    pub step: Option<StepPoints<St>>,
    /// Whether the overlay shows gauges of `shown` (a recording's playback: the FlyCrane's
    /// cable tension ranges), where the problem has them.
    pub gauges: bool,
}

/// The points of one expansion (Algorithm 1): the sample, its nearest node and the new node
/// (`None` where none was made).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepPoints<St> {
    /// q_rand.
    pub q_rand: St,
    /// q_near.
    pub q_near: St,
    /// q_new.
    pub q_new: Option<St>,
}

/// A kind of scene as it is drawn: its frame builder, its camera and its frames. Implemented
/// once per kind, in its module here.
pub trait View: Kind {
    /// What is made once to draw the problem (meshes, a landscape).
    type Drawing: Send + Sync + 'static;

    /// The problem's drawing; an error where it cannot be drawn.
    fn drawing(&self) -> Result<Self::Drawing, KindError>;

    /// Where a tree node in state `s` is drawn (world).
    fn node_point(drawing: &Self::Drawing, s: &StateOf<Self>) -> [f32; 3];

    /// The box the default camera fits (world).
    fn view_box(drawing: &Self::Drawing) -> (Vec3, Vec3);

    /// The default camera for a picture of `aspect` (width / height).
    fn camera(drawing: &Self::Drawing, aspect: f32) -> Camera;

    /// The box a picture frames when `focus` (where the start, the goal and the paths are
    /// drawn) is what matters: by default the whole [`View::view_box`].
    fn focus_box(drawing: &Self::Drawing, _focus: &[[f32; 3]]) -> (Vec3, Vec3) {
        Self::view_box(drawing)
    }

    /// Makes see-through what in `frame` would hide `focus` from its camera (nothing by
    /// default).
    fn reveal(_drawing: &Self::Drawing, _frame: &mut FrameDesc<'_>, _focus: &[[f32; 3]]) {}

    /// The frame of `moment`.
    fn frame<'a>(
        &'a self,
        drawing: &'a Self::Drawing,
        moment: &Moment<'a, StateOf<Self>>,
    ) -> FrameDesc<'a>;
}

/// A problem with its drawing, made once: everything of the problem (through `Deref`) and
/// its frames.
pub struct Drawn<K: View> {
    problem: K,
    drawing: K::Drawing,
}

impl<K: View> Drawn<K> {
    /// `problem` with its drawing; an error where it cannot be drawn.
    pub fn new(problem: K) -> Result<Self, KindError> {
        let drawing = problem.drawing()?;
        Ok(Self { problem, drawing })
    }

    /// The problem.
    pub fn problem(&self) -> &K {
        &self.problem
    }

    /// The drawing.
    pub fn drawing(&self) -> &K::Drawing {
        &self.drawing
    }

    /// Where a tree node in state `s` is drawn (world).
    pub fn node_point(&self, s: &StateOf<K>) -> [f32; 3] {
        K::node_point(&self.drawing, s)
    }

    /// The box the default camera fits (world).
    pub fn view_box(&self) -> (Vec3, Vec3) {
        K::view_box(&self.drawing)
    }

    /// The default camera for a picture of `aspect` (width / height).
    pub fn camera(&self, aspect: f32) -> Camera {
        K::camera(&self.drawing, aspect)
    }

    /// The frame of `moment`.
    pub fn frame<'a>(&'a self, moment: &Moment<'a, StateOf<K>>) -> FrameDesc<'a> {
        self.problem.frame(&self.drawing, moment)
    }

    /// Makes see-through what in `frame` would hide `focus` ([`View::reveal`]).
    pub fn reveal(&self, frame: &mut FrameDesc<'_>, focus: &[[f32; 3]]) {
        K::reveal(&self.drawing, frame, focus);
    }
}

impl<K: View> Deref for Drawn<K> {
    type Target = K;

    fn deref(&self) -> &K {
        &self.problem
    }
}

/// What is done with a drawn problem, whatever its kind: `--render`, `--record`, the viewer.
pub trait ViewVisit {
    /// What it gives back.
    type Output;

    /// Does it on `problem`.
    fn visit<K: View>(self, problem: Drawn<K>) -> Self::Output;
}

/// [`dispatch`] from the core's list of kinds.
macro_rules! view_dispatch {
    ($( $variant:ident => $problem:ty ),+ $(,)?) => {
        /// Hands `scene`'s problem, made by its kind's `from_scene` and drawn by its
        /// [`View`], to `visit`: the views' one match on the kind of scene.
        pub fn dispatch<V: ViewVisit>(scene: SceneFile, visit: V) -> Result<V::Output, KindError> {
            Ok(match scene {
                $(
                    SceneFile::$variant(s) => {
                        visit.visit(Drawn::new(<$problem as Kind>::from_scene(s)?)?)
                    }
                )+
            })
        }
    };
}

flycrane_core::for_each_kind!(view_dispatch);
