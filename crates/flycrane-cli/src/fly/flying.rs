//! `fly`'s flags for flying the robots (docs/usage.md §fly): `--frame` (the motion-capture
//! frame), `--yaw` and the ramps' heights, parsed into the core's types with messages that
//! name what was expected; the ramps added to the schedule with errors naming their flag; and
//! the lines the summary prints about them.

use super::FlyArgs;
use anyhow::{Result, anyhow};
use flycrane_core::flight::ramps::{Ramp, RampError, Which};
use flycrane_core::flight::{MocapFrame, Schedule, YawMode};
use flycrane_core::scene::Scene;
use flycrane_core::validity::Validator;

/// `--frame X,Y,Z,YAW_DEG`.
pub(super) fn frame(text: &str) -> Result<MocapFrame, String> {
    let expected = || {
        format!(
            "expected X,Y,Z,YAW_DEG (the motion-capture frame's origin in m and its yaw in \
             degrees, in the scene's world frame; four numbers), got \"{text}\""
        )
    };
    let numbers: Vec<f64> = text
        .split(',')
        .map(|v| v.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| expected())?;
    let [x, y, z, yaw] = numbers[..] else {
        return Err(expected());
    };
    MocapFrame::new(x, y, z, yaw).map_err(|e| format!("{e} (\"{text}\")"))
}

/// `--yaw fixed[:DEG]` or `--yaw along`.
pub(super) fn yaw(text: &str) -> Result<YawMode, String> {
    let expected = || {
        format!(
            "expected fixed, fixed:DEG (a yaw in degrees, in the frame of the robots' files) or \
             along (facing along the horizontal motion), got \"{text}\""
        )
    };
    match text.trim() {
        "along" => Ok(YawMode::Along),
        "fixed" => Ok(YawMode::Fixed(0.0)),
        other => {
            let deg = other
                .strip_prefix("fixed:")
                .and_then(|d| d.trim().parse::<f64>().ok())
                .filter(|d| d.is_finite())
                .ok_or_else(expected)?;
            Ok(YawMode::Fixed(deg.to_radians()))
        }
    }
}

/// A landing's hover: at a height, or no landing ramp (`off`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Hover {
    /// P's height at the hover, m.
    At(f64),
    /// No ramp.
    Off,
}

/// `--landing-height Z` or `off`.
pub(super) fn hover(text: &str) -> Result<Hover, String> {
    if text.trim() == "off" {
        return Ok(Hover::Off);
    }
    height(text)
        .map(Hover::At)
        .map_err(|e| format!("{e}, or off (no landing ramp)"))
}

/// A height, m: any finite number.
pub(super) fn height(text: &str) -> Result<f64, String> {
    text.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("expected a height in m (P's z at the hover), got \"{text}\""))
}

/// The landing ramp's hover height: `--landing-height`, else `--takeoff-height`'s.
fn landing_height(args: &FlyArgs) -> Option<f64> {
    match args.landing_height {
        Some(Hover::At(z)) => Some(z),
        Some(Hover::Off) => None,
        None => args.takeoff_height,
    }
}

/// `schedule` with the ramps the flags ask for; an error names the flag.
pub(super) fn with_ramps(
    schedule: Schedule,
    scene: &Scene,
    validator: &Validator,
    args: &FlyArgs,
) -> Result<Schedule> {
    schedule
        .with_ramps(scene, validator, args.takeoff_height, landing_height(args))
        .map_err(|e| {
            let which = match &e {
                RampError::NotBelow { which, .. }
                | RampError::Contact { which, .. }
                | RampError::Singular { which }
                | RampError::NoDuration { which } => *which,
            };
            let flag = match which {
                Which::Takeoff => "--takeoff-height",
                Which::Landing if args.landing_height.is_some() => "--landing-height",
                Which::Landing => {
                    "--takeoff-height (the landing's hover too, without --landing-height; \
                     --landing-height off for no landing ramp)"
                }
            };
            anyhow!("{flag}: {e}")
        })
}

/// The summary's line about one ramp.
fn ramp_line(ramp: &Ramp) -> String {
    let (from, to) = ramp.z;
    format!(
        "{} ramp: P from z {from:.3} to {to:.3} m in {:.3} s, at rest at both ends ({} at \
         {:.0}% of its limit)",
        ramp.which.name(),
        ramp.duration,
        ramp.binding.0.name(),
        100.0 * ramp.binding.1
    )
}

/// The summary's lines about the ramps, the frame and the yaw (none where all are defaults).
pub(super) fn summary(schedule: &Schedule, args: &FlyArgs) -> String {
    let mut out = String::new();
    for ramp in [&schedule.takeoff, &schedule.landing].into_iter().flatten() {
        out.push_str(&ramp_line(ramp));
        out.push('\n');
    }
    if schedule.takeoff.is_some() || schedule.landing.is_some() {
        let mut parts = Vec::new();
        if let Some(r) = &schedule.takeoff {
            parts.push(format!("take-off {:.2} s", r.duration));
        }
        parts.push(format!("path {:.2} s", schedule.path_duration()));
        if let Some(r) = &schedule.landing {
            parts.push(format!("landing {:.2} s", r.duration));
        }
        out.push_str(&format!(
            "flight with the ramps {:.2} s: {}\n",
            schedule.duration(),
            parts.join(", ")
        ));
    }
    if !args.frame.is_identity() || args.yaw != YawMode::default() {
        let o = args.frame.origin;
        out.push_str(&format!(
            "robots' files in {}: origin ({}, {}, {}) m, yaw {}° in the scene; yaw {}\n",
            if args.frame.is_identity() {
                "the scene's frame"
            } else {
                "the motion-capture frame"
            },
            o.x,
            o.y,
            o.z,
            args.frame.yaw.to_degrees(),
            args.yaw.name()
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flags_parse_and_name_what_they_expect() {
        let f = frame("1, 2,0,90").unwrap();
        assert_eq!(f.origin.x, 1.0);
        assert!((f.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        for bad in ["1,2,3", "1,2,3,4,5", "a,b,c,d", "", "1,2,3,inf"] {
            let e = frame(bad).unwrap_err();
            assert!(
                e.contains("X,Y,Z,YAW_DEG") || e.contains("finite"),
                "{bad}: {e}"
            );
        }
        assert_eq!(yaw("along").unwrap(), YawMode::Along);
        assert_eq!(yaw("fixed").unwrap(), YawMode::Fixed(0.0));
        assert_eq!(
            yaw("fixed:180").unwrap(),
            YawMode::Fixed(std::f64::consts::PI)
        );
        for bad in ["fixed:", "fixed:x", "sideways", "fixed:nan"] {
            assert!(yaw(bad).unwrap_err().contains("fixed:DEG"), "{bad}");
        }
        assert_eq!(height("0.5").unwrap(), 0.5);
        assert!(height("high").unwrap_err().contains("height"));
        assert_eq!(hover("off").unwrap(), Hover::Off);
        assert_eq!(hover("1.5").unwrap(), Hover::At(1.5));
        assert!(hover("never").unwrap_err().contains("off"));
    }
}
