//! Which planner (RRT, T-RRT, RRT*, T-RRT*, AT-RRT) and its parameters: δ, the edge resolution, the goal bias,
//! T_rate, T_init, ρ and c_max of Algorithms 1–3, the transition mode and the
//! nearest-neighbour strategy (the table of names, ranges and units is
//! [`crate::planner::parameters`]).

use crate::planner::narrow_passage::Mixture;
use crate::planner::nearest::NearestStrategy;
use crate::planner::parameters::{Declared, Parameter};
use crate::planner::transition_test::TransitionMode;

/// Which planner. Each is described once here, by what it does in an iteration; the planner
/// asks these questions and nothing outside `crate::planner` asks which planner it runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// RRT over valid configurations.
    Rrt,
    /// Transition-based RRT (Algorithms 1-3).
    #[default]
    Trrt,
    /// RRT* (anytime): choose-parent and rewiring for the path cost.
    RrtStar,
    /// T-RRT* (anytime): RRT* whose new nodes pass T-RRT's transition test.
    TrrtStar,
    /// AT-RRT (anytime): T-RRT (two trees unless told otherwise) until a first path, then
    /// RRT* improving it.
    AtRrt,
}

impl Algorithm {
    /// Every planner, in the order pickers list them.
    pub const ALL: [Algorithm; 5] = [
        Algorithm::Rrt,
        Algorithm::Trrt,
        Algorithm::RrtStar,
        Algorithm::TrrtStar,
        Algorithm::AtRrt,
    ];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Rrt => "rrt",
            Algorithm::Trrt => "trrt",
            Algorithm::RrtStar => "rrtstar",
            Algorithm::TrrtStar => "trrtstar",
            Algorithm::AtRrt => "atrrt",
        }
    }

    /// The name as the literature writes it (the viewer's labels).
    pub fn label(self) -> &'static str {
        match self {
            Algorithm::Rrt => "RRT",
            Algorithm::Trrt => "T-RRT",
            Algorithm::RrtStar => "RRT*",
            Algorithm::TrrtStar => "T-RRT*",
            Algorithm::AtRrt => "AT-RRT",
        }
    }

    /// What it does, in one line (the command line's help).
    pub fn doc(self) -> &'static str {
        match self {
            Algorithm::Rrt => "RRT over valid configurations",
            Algorithm::Trrt => "transition-based RRT (Algorithms 1-3)",
            Algorithm::RrtStar => "RRT* (anytime): choose-parent and rewiring for the path cost",
            Algorithm::TrrtStar => {
                "T-RRT* (anytime): RRT* whose new nodes pass T-RRT's transition test"
            }
            Algorithm::AtRrt => {
                "AT-RRT (anytime): T-RRT until a first path, then RRT* improving it"
            }
        }
    }

    /// The planner called `name` ([`Algorithm::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|a| a.name() == name)
    }

    /// Anytime: it goes on improving its path after the first one, until a limit.
    pub fn is_anytime(self) -> bool {
        matches!(
            self,
            Algorithm::RrtStar | Algorithm::TrrtStar | Algorithm::AtRrt
        )
    }

    /// Whether it may grow a second tree from the goal: RRT, T-RRT, and T-RRT* and AT-RRT
    /// until their first path (RRT* grows one, as published).
    pub fn may_grow_two_trees(self) -> bool {
        !matches!(self, Algorithm::RrtStar)
    }

    /// Whether new nodes pass the transition test (Algorithm 2), once a path exists or not.
    pub fn tests_transitions(self, solved: bool) -> bool {
        match self {
            Algorithm::Trrt | Algorithm::TrrtStar => true,
            Algorithm::AtRrt => !solved,
            Algorithm::Rrt | Algorithm::RrtStar => false,
        }
    }

    /// Whether refinement control (Algorithm 3) applies. T-RRT* drops it: it caps the
    /// nodes that densify explored regions, which asymptotic optimality needs.
    pub fn controls_refinement(self, solved: bool) -> bool {
        match self {
            Algorithm::Trrt => true,
            Algorithm::AtRrt => !solved,
            _ => false,
        }
    }

    /// Whether new nodes choose their parent and rewire their neighbours (RRT*).
    pub fn rewires(self, solved: bool) -> bool {
        match self {
            Algorithm::RrtStar | Algorithm::TrrtStar => true,
            Algorithm::AtRrt => solved,
            Algorithm::Rrt | Algorithm::Trrt => false,
        }
    }

    /// `params` as this planner runs them: RRT* grows one tree.
    pub fn effective(self, params: Params) -> Params {
        Params {
            bidirectional: params.bidirectional && self.may_grow_two_trees(),
            ..params
        }
    }

    /// Its name as reports give it with `params`: `trrt`, `rrtstar`, with `-1tree` where a
    /// planner that may grow two trees grows one (the paper's), and `-published` for an
    /// anytime planner without path optimisation (the algorithm as published).
    pub fn report_name(self, params: &Params) -> String {
        let one_tree = self.may_grow_two_trees() && !params.bidirectional;
        let published = self.is_anytime() && params.path_optimisation <= 0.0;
        format!(
            "{}{}{}",
            self.name(),
            if one_tree { "-1tree" } else { "" },
            if published { "-published" } else { "" }
        )
    }
}

/// The paper's T_rate. The default is 1.0: with two trees on FlyCrane costs it solved the
/// narrow-passage scene `scenes/slot.toml` 10 times in 10 (median 2.7 s) where 0.1 solved it
/// in none of 4 runs of 20 s, at the same mechanical work elsewhere (README, "Planner").
pub const PAPER_TEMPERATURE_RATE: f64 = 0.1;

/// Planner parameters, with the paper's defaults except T_rate and the second tree (see [`crate::planner::parameters`] for the
/// table of names, ranges and units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Grow a second tree from the goal (fixed when the planner is made).
    pub bidirectional: bool,
    /// δ: the largest extension, in the space's distance.
    pub step: f64,
    /// Spacing of the configurations checked along an edge.
    pub edge_resolution: f64,
    /// Probability of sampling the goal (two trees: of aiming at the other tree's root).
    pub goal_bias: f64,
    /// T_rate.
    pub temperature_rate: f64,
    /// T_init.
    pub initial_temperature: f64,
    /// ρ.
    pub refinement_ratio: f64,
    /// c_max.
    pub max_cost: f64,
    /// How uphill moves are judged.
    pub transition: TransitionMode,
    /// How the nearest node is found (fixed when the planner is made).
    pub nearest: NearestStrategy,
    /// The optimal planners' neighbours: k = ⌈factor · e · (1 + 1/d) · ln N⌉.
    pub rewire_factor: f64,
    /// w: the path cost's weight on length (fixed when the planner is made).
    pub length_weight: f64,
    /// The anytime planners' path optimisation: configurations checked on the best path
    /// per configuration an extension checks (0: the published algorithms).
    pub path_optimisation: f64,
    /// Where random targets come from: the narrow-passage samplers' shares and σ
    /// ([`crate::planner::narrow_passage`]).
    pub sampling: Mixture,
    /// Dynamic-domain RRT's radius R, in the space's distance (0: off, the published
    /// algorithms).
    pub domain_radius: f64,
    /// The values set of the parameters planners declare of their own (a row not set is at
    /// its default): read with [`Params::declared`].
    pub declared: Declared,
}

impl Default for Params {
    /// The parameter table's defaults ([`crate::planner::parameters::PARAMETERS`]).
    fn default() -> Self {
        crate::planner::parameters::Settings::default().params
    }
}

impl Params {
    /// Deterministic transitions and the default nearest-neighbour search, every
    /// field of the parameter table zero (the table's defaults fill them in).
    pub(in crate::planner) fn untabled() -> Self {
        Self {
            bidirectional: false,
            step: 0.0,
            edge_resolution: 0.0,
            goal_bias: 0.0,
            temperature_rate: 0.0,
            initial_temperature: 0.0,
            refinement_ratio: 0.0,
            max_cost: 0.0,
            transition: TransitionMode::Deterministic,
            nearest: NearestStrategy::default(),
            rewire_factor: 0.0,
            length_weight: 0.0,
            path_optimisation: 0.0,
            sampling: Mixture {
                bridge: 0.0,
                guided: 0.0,
                sigma: 0.0,
            },
            domain_radius: 0.0,
            declared: Declared::default(),
        }
    }

    /// The value of `row`, a parameter a planner declares of its own
    /// (`PlannerDef::parameters`): as set, or its default.
    pub fn declared(&self, row: &Parameter) -> f64 {
        self.declared.get(row.name).unwrap_or(row.default)
    }

    /// The paper's parameters: one tree, Algorithms 1–3 as printed, with the paper's
    /// T_rate = 0.1.
    pub fn paper() -> Self {
        let mut s = crate::planner::parameters::Settings::default();
        s.apply_paper();
        s.params
    }
}
