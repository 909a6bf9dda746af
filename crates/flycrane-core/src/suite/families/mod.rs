//! The families of problems: one module each, behind one trait, [`Family`], and listed once
//! in [`FAMILIES`]. A family draws one problem at a size (0 loosest, 1 tightest) from a
//! seeded generator; each keeps its tunable numbers in one table (`…Params`, with its
//! `DEFAULT`). Whether the drawn ends are valid is checked, and a draw redrawn, above this
//! module ([`super::generate`]); a family only draws.
//!
//! | module | the problems |
//! |---|---|
//! | `open_octahedral` | open space, the shipped octahedral crane, ends across a box |
//! | `open_generic` | open space, a generic crane drawn anew, the start often costlier |
//! | `window` | a window in a wall |
//! | `slot` | a vertical slot in a tall wall |
//! | `forest` | a forest of columns |
//! | `rubble` | rubble under a bridge's deck |
//! | `plate_hole` | a bar threaded through a hole in a plate |
//! | `low_ceiling` | a room with a low ceiling |
//! | `costmap_valley` | 2-D cost maps: hills with a known low valley |

pub(crate) mod common;
pub(crate) mod costmap_valley;
pub(crate) mod forest;
pub(crate) mod low_ceiling;
pub(crate) mod open_generic;
pub(crate) mod open_octahedral;
pub(crate) mod plate_hole;
pub(crate) mod route;
pub(crate) mod rubble;
pub(crate) mod slot;
pub(crate) mod window;

use super::spec::GeneratedScene;
use rand_chacha::ChaCha8Rng;

/// A family of problems.
pub trait Family: Sync {
    /// Its name on the command line, in the manifest and in file names (`window`).
    fn name(&self) -> &'static str;

    /// One line: what its problems are.
    fn summary(&self) -> &'static str;

    /// One line: what its size changes, from 0 (loosest) to 1 (tightest).
    fn size_meaning(&self) -> &'static str;

    /// One problem at `size` in `[0, 1]`, drawn from `rng`.
    fn generate(&self, size: f64, rng: &mut ChaCha8Rng) -> GeneratedScene;
}

/// Every family, in the order suites list them.
pub const FAMILIES: &[&dyn Family] = &[
    &open_octahedral::OpenOctahedral(open_octahedral::DEFAULT),
    &open_generic::OpenGeneric(open_generic::DEFAULT),
    &window::Window(window::DEFAULT),
    &slot::Slot(slot::DEFAULT),
    &forest::Forest(forest::DEFAULT),
    &rubble::Rubble(rubble::DEFAULT),
    &plate_hole::PlateHole(plate_hole::DEFAULT),
    &low_ceiling::LowCeiling(low_ceiling::DEFAULT),
    &costmap_valley::CostMapValley(costmap_valley::DEFAULT),
];

/// The family called `name`.
pub fn family(name: &str) -> Option<&'static dyn Family> {
    FAMILIES.iter().copied().find(|f| f.name() == name)
}

/// Every family's name, in order.
pub fn names() -> Vec<&'static str> {
    FAMILIES.iter().map(|f| f.name()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_distinct_words_found_by_name() {
        let mut n = names();
        for name in &n {
            assert!(name.chars().all(|c| c.is_ascii_lowercase() || c == '_'));
            assert_eq!(family(name).map(|f| f.name()), Some(*name));
        }
        n.sort_unstable();
        n.dedup();
        assert_eq!(n.len(), FAMILIES.len());
        assert!(family("nowhere").is_none());
    }
}
