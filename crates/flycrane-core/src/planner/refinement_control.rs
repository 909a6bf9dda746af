//! Refinement control of T-RRT (Algorithm 3): an expansion towards a sample closer than δ to
//! its nearest node refines the explored region; reject it when refinement nodes already
//! exceed ρ · nodes. A refinement node is one whose distance to its parent is below δ.

/// True when the expansion may go ahead.
pub fn refinement_control(
    distance_near_rand: f64,
    step: f64,
    refinement_nodes: usize,
    nodes: usize,
    ratio: f64,
) -> bool {
    !(distance_near_rand < step && refinement_nodes as f64 > ratio * nodes as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_short_expansions_only_when_the_tree_is_over_refined() {
        // 11 refinement nodes of 100 > 0.1 · 100: a short expansion is rejected ...
        assert!(!refinement_control(0.1, 0.3, 11, 100, 0.1));
        // ... a long one is not, and neither is a short one in a tree at exactly ρ.
        assert!(refinement_control(0.5, 0.3, 11, 100, 0.1));
        assert!(refinement_control(0.1, 0.3, 10, 100, 0.1));
    }
}
