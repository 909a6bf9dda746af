//! The rows of the parameter table ([`PARAMETERS`]): one per parameter, each with all it
//! needs (docs/usage.md lists them; `flycrane plan --list-parameters` prints them).

use super::{Field, Getter, Kind, Parameter, Putter, Readers};

/// A real parameter with a slider over its whole range; rows override what differs.
#[allow(clippy::too_many_arguments)]
const fn real(
    name: &'static str,
    symbol: &'static str,
    default: f64,
    (min, min_inclusive): (f64, bool),
    max: f64,
    unit: &'static str,
    help: &'static str,
    (get, put): (Getter, Putter),
) -> Parameter {
    Parameter {
        name,
        symbol,
        default,
        paper: None,
        min,
        min_inclusive,
        max,
        infinite: false,
        kind: Kind::Real,
        unit,
        log_scale: false,
        slider: Some((min, max)),
        flag: None,
        live: true,
        help,
        read_by: Readers::All,
        field: Field::Of(get, put),
    }
}

/// The default share of path optimisation (docs/decisions/0009-path-optimisation.md).
pub const PATH_OPTIMISATION: f64 = 4.0;

/// The largest share of one narrow-passage sampler: two together leave at least
/// [`crate::planner::narrow_passage::UNIFORM_SHARE_MIN`] of the samples uniform.
pub const SHARE_MAX: f64 = 0.45;

/// The bridge test's default share (docs/decisions/0011-narrow-passages.md).
pub const BRIDGE_SHARE: f64 = 0.0;

/// The bridge test's default σ, m.
pub const BRIDGE_SIGMA: f64 = 1.0;

/// The workspace guide's default share.
pub const GUIDE_SHARE: f64 = 0.3;

/// Dynamic domain's default radius R, m (0: off).
pub const DOMAIN_RADIUS: f64 = 0.0;

/// Every parameter, in the order reports list them.
pub const PARAMETERS: &[Parameter] = &[
    Parameter {
        slider: Some((0.02, 1.5)),
        ..real(
            "step",
            "δ",
            0.3,
            (1e-4, true),
            f64::MAX,
            "m",
            "largest extension of a tree, in the configuration distance",
            (|s| s.params.step, |s, v| s.params.step = v),
        )
    },
    Parameter {
        slider: None,
        ..real(
            "edge_resolution",
            "res",
            0.05,
            (1e-4, true),
            f64::MAX,
            "m",
            "spacing of the configurations checked along an edge and sampled for metrics",
            (
                |s| s.params.edge_resolution,
                |s, v| s.params.edge_resolution = v,
            ),
        )
    },
    real(
        "goal_bias",
        "bias",
        0.05,
        (0.0, true),
        1.0,
        "",
        "probability of aiming at the goal (with two trees: at the other tree's root)",
        (|s| s.params.goal_bias, |s, v| s.params.goal_bias = v),
    ),
    Parameter {
        paper: Some(0.0),
        slider: None,
        read_by: Readers::BuiltIn,
        ..real(
            "bridge_share",
            "p_bridge",
            BRIDGE_SHARE,
            (0.0, true),
            SHARE_MAX,
            "",
            "share of random targets from the bridge test: the valid midpoint of two obstructed configurations (0: uniform only, the paper's)",
            (
                |s| s.params.sampling.bridge,
                |s, v| s.params.sampling.bridge = v,
            ),
        )
    },
    Parameter {
        slider: None,
        read_by: Readers::BuiltIn,
        ..real(
            "bridge_sigma",
            "σ_bridge",
            BRIDGE_SIGMA,
            (0.0, false),
            f64::MAX,
            "m",
            "the bridge test's spread: its second end about |N(0, σ²)| from its first",
            (
                |s| s.params.sampling.sigma,
                |s, v| s.params.sampling.sigma = v,
            ),
        )
    },
    Parameter {
        paper: Some(0.0),
        slider: Some((0.0, SHARE_MAX)),
        read_by: Readers::BuiltIn,
        ..real(
            "guide_share",
            "p_guide",
            GUIDE_SHARE,
            (0.0, true),
            SHARE_MAX,
            "",
            "share of random targets from the scene's workspace guide to its narrow passages (0: uniform only, the paper's)",
            (
                |s| s.params.sampling.guided,
                |s, v| s.params.sampling.guided = v,
            ),
        )
    },
    Parameter {
        paper: Some(0.0),
        slider: None,
        read_by: Readers::BuiltIn,
        ..real(
            "domain_radius",
            "R",
            DOMAIN_RADIUS,
            (0.0, true),
            f64::MAX,
            "m",
            "dynamic domain: a target farther than R from its nearest node, where that node's extension hit an obstacle, is drawn again (0: off, the paper's)",
            (
                |s| s.params.domain_radius,
                |s, v| s.params.domain_radius = v,
            ),
        )
    },
    Parameter {
        read_by: Readers::Transitions,
        slider: Some((0.0, 5.0)),
        paper: Some(crate::planner::trrt::PAPER_TEMPERATURE_RATE),
        ..real(
            "temperature_rate",
            "T_rate",
            1.0,
            (0.0, true),
            f64::MAX,
            "",
            "on a rejected uphill move T is multiplied by 2^T_rate (the paper: 0.1)",
            (
                |s| s.params.temperature_rate,
                |s, v| s.params.temperature_rate = v,
            ),
        )
    },
    Parameter {
        read_by: Readers::Transitions,
        log_scale: true,
        live: false,
        slider: Some((1e-9, 1e-1)),
        ..real(
            "initial_temperature",
            "T_init",
            1e-6,
            (0.0, false),
            f64::MAX,
            "cost",
            "the temperature T each tree starts with",
            (
                |s| s.params.initial_temperature,
                |s, v| s.params.initial_temperature = v,
            ),
        )
    },
    Parameter {
        read_by: Readers::Refinement,
        ..real(
            "refinement_ratio",
            "ρ",
            0.1,
            (0.0, true),
            1.0,
            "",
            "refinement control rejects short expansions once refinement nodes exceed ρ · nodes",
            (
                |s| s.params.refinement_ratio,
                |s, v| s.params.refinement_ratio = v,
            ),
        )
    },
    Parameter {
        read_by: Readers::Transitions,
        infinite: true,
        log_scale: true,
        slider: Some((1e-4, 1e4)),
        ..real(
            "max_cost",
            "c_max",
            f64::INFINITY,
            (0.0, false),
            f64::INFINITY,
            "cost",
            "configurations costlier than c_max are rejected (inf: none)",
            (|s| s.params.max_cost, |s, v| s.params.max_cost = v),
        )
    },
    Parameter {
        read_by: Readers::TwoTrees,
        kind: Kind::Switch,
        live: false,
        slider: None,
        paper: Some(0.0),
        ..real(
            "bidirectional",
            "trees",
            1.0,
            (0.0, true),
            1.0,
            "",
            "grow a second tree from the goal, each tree with its own temperature (0: the paper's one tree)",
            (
                |s| f64::from(u8::from(s.params.bidirectional)),
                |s, v| s.params.bidirectional = v != 0.0,
            ),
        )
    },
    Parameter {
        infinite: true,
        slider: None,
        flag: Some("max-time"),
        ..real(
            "max_time_s",
            "t_max",
            60.0,
            (0.0, false),
            f64::INFINITY,
            "s",
            "wall-clock limit of one run (inf: none)",
            (|s| s.max_time_s, |s, v| s.max_time_s = v),
        )
    },
    Parameter {
        infinite: true,
        kind: Kind::Count,
        slider: None,
        ..real(
            "max_expansions",
            "X_max",
            f64::INFINITY,
            (1.0, true),
            f64::INFINITY,
            "",
            "limit on expansion attempts X (inf: none)",
            (|s| s.max_expansions, |s, v| s.max_expansions = v),
        )
    },
    Parameter {
        read_by: Readers::Rewiring,
        slider: None,
        ..real(
            "rewire_factor",
            "k_f",
            1.1,
            (0.0, false),
            f64::MAX,
            "",
            "RRT*, T-RRT*, AT-RRT: neighbours k = ceil(factor * e * (1 + 1/d) * ln N) for choose-parent and rewiring (1.1: OMPL's)",
            (
                |s| s.params.rewire_factor,
                |s, v| s.params.rewire_factor = v,
            ),
        )
    },
    Parameter {
        read_by: Readers::Anytime,
        slider: None,
        live: false,
        ..real(
            "length_weight",
            "w",
            crate::planner::path_cost::DEFAULT_LENGTH_WEIGHT,
            (0.0, true),
            f64::MAX,
            "cost/m",
            "the optimal planners' path cost: mechanical work + w * length (1e-5: OMPL's)",
            (
                |s| s.params.length_weight,
                |s, v| s.params.length_weight = v,
            ),
        )
    },
    Parameter {
        read_by: Readers::Anytime,
        slider: Some((0.0, 4.0)),
        paper: Some(0.0),
        ..real(
            "path_optimisation",
            "β",
            PATH_OPTIMISATION,
            (0.0, true),
            f64::MAX,
            "",
            "RRT*, T-RRT*, AT-RRT: local moves on the best path (shortcut, perturb, split), in configurations checked per configuration an extension checks (0: the published algorithms)",
            (
                |s| s.params.path_optimisation,
                |s, v| s.params.path_optimisation = v,
            ),
        )
    },
    Parameter {
        read_by: Readers::Anytime,
        infinite: true,
        slider: None,
        ..real(
            "target_cost",
            "c_target",
            0.0,
            (0.0, true),
            f64::INFINITY,
            "cost",
            "an anytime planner stops once its best path costs at most this (0: never; inf: at its first path)",
            (|s| s.target_cost, |s, v| s.target_cost = v),
        )
    },
];
