//! `crazyflies.yaml`, the fragment `fly --out` writes for Crazyswarm2 (docs/usage.md §fly):
//! its `robots:` map in the schema of Crazyswarm2's `crazyflie/config/crazyflies.yaml`, one
//! entry per robot (`cf1` … `cf3`, the robots' numbers) with `enabled`, `uri`,
//! `initial_position` and `type`; the position where the robot stands before take-off, below
//! its place at the flight's start, on the floor of the frame the files are in (z = 0).

use flycrane_core::flight::Sample;
use flycrane_core::flight::upload::Upload;
use std::fmt::Write as _;

/// The radio address Crazyswarm's convention gives robot `k` (from 1): `E7E7E7E7` and its
/// number in hexadecimal.
pub(super) fn uri(k: usize) -> String {
    format!("radio://0/80/2M/E7E7E7E7{k:02X}")
}

/// The fragment, from the flight's first sample (in the robots' frame) and the uploads.
pub(super) fn crazyflies_yaml(first: &Sample, uploads: &[Upload], frame: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# flycrane fly: the three robots for Crazyswarm2's crazyflie/config/crazyflies.yaml\n\
         # (merge into its robots: map; the uri follows Crazyswarm's E7E7E7E7<id> convention:\n\
         # set your own). initial_position: where each robot stands before take-off, below its\n\
         # place at the flight's start, on the floor z = 0 of the files' frame:\n\
         # {frame}.\n\
         # Trajectories: robotK_upload*.csv and uploads.json ({} upload{} each).\n\
         robots:",
        uploads.len(),
        if uploads.len() == 1 { "" } else { "s" }
    );
    for (k, r) in first.robots.iter().enumerate() {
        let p = r[0];
        let _ = writeln!(
            out,
            "  cf{n}:\n    enabled: true\n    uri: {uri}\n    initial_position: [{:.4}, {:.4}, 0.0]\n    \
             type: cf21  # see robot_types\n    # at the flight's start: [{:.4}, {:.4}, {:.4}]",
            p.x,
            p.y,
            p.x,
            p.y,
            p.z,
            n = k + 1,
            uri = uri(k + 1),
        );
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_uris_follow_crazyswarms_convention() {
        assert_eq!(super::uri(1), "radio://0/80/2M/E7E7E7E701");
        assert_eq!(super::uri(10), "radio://0/80/2M/E7E7E7E70A");
    }
}
