//! The files `fly --out DIR` writes, as text: the schedule's JSON, the trajectory's and each
//! robot's CSV, the polynomials' CSV, and the simulation's summary and CSV.

use super::FlyArgs;
use flycrane_core::flight::polynomial::{self, Piece, State};
use flycrane_core::flight::{MocapFrame, Sample, Schedule, Stretch};
use flycrane_core::scene::Scene;
use std::fmt::Write as _;

/// `schedule.json`.
pub(super) fn schedule_json(
    scene: &Scene,
    schedule: &Schedule,
    samples: &[Sample],
    binding: &[Stretch],
    args: &FlyArgs,
) -> serde_json::Value {
    let d = &scene.dynamics;
    let ramps: Vec<serde_json::Value> = [&schedule.takeoff, &schedule.landing]
        .into_iter()
        .flatten()
        .map(|r| {
            serde_json::json!({
                "ramp": r.which.name(), "duration_s": r.duration, "z": [r.z.0, r.z.1],
                "binding": r.binding.0.name(), "binding_share": r.binding.1,
            })
        })
        .collect();
    serde_json::json!({
        "scene": scene.name,
        "path": args.path.display().to_string(),
        "kappa": schedule.kappa,
        "frame": args.frame.describe(),
        "yaw": args.yaw.name(),
        "ramps": ramps,
        "path_duration_s": schedule.path_duration(),
        "duration_s": schedule.duration(),
        "constant_speed_duration_s": schedule.constant_speed.duration(),
        "dynamics": {
            "inertia": d.inertia.row_iter().map(|r| [r[0], r[1], r[2]]).collect::<Vec<_>>(),
            "robot_max_speed": d.robot_max_speed,
            "robot_max_acceleration": d.robot_max_acceleration,
        },
        "binding": binding.iter().map(|s| serde_json::json!({
            "constraint": s.bound.name(), "t": [s.t.0, s.t.1], "s": [s.s.0, s.s.1],
        })).collect::<Vec<_>>(),
        "rate_hz": args.rate,
        "samples": samples.iter().map(sample_json).collect::<Vec<_>>(),
    })
}

pub(super) fn sample_json(s: &Sample) -> serde_json::Value {
    let v3 = |v: &flycrane_core::model::Vec3| [v.x, v.y, v.z];
    serde_json::json!({
        "t": s.t,
        "s": s.s,
        "position": v3(&s.q.position),
        "tilt_torsion_deg": s.q.tilt_torsion.to_degrees(),
        "alpha_deg": s.q.alpha_deg(),
        "robots": s.robots.iter().map(|r| v3(&r[0])).collect::<Vec<_>>(),
        "robot_velocities": s.robots.iter().map(|r| v3(&r[1])).collect::<Vec<_>>(),
        "tensions": s.tensions.as_slice(),
        "thrusts": s.thrusts,
        "binding": s.binding.0.name(),
        "binding_share": s.binding.1,
    })
}

/// `trajectory.csv`: the platform's pose, the robots, tensions and thrusts.
pub(super) fn trajectory_csv(samples: &[Sample]) -> String {
    let mut out = String::from("t,s,x,y,z,phi_deg,theta_deg,sigma_deg,a16_deg,a23_deg,a45_deg");
    for k in 1..=3 {
        let _ = write!(out, ",robot{k}_x,robot{k}_y,robot{k}_z");
    }
    for i in 1..=6 {
        let _ = write!(out, ",tension{i}");
    }
    out.push_str(",thrust1,thrust2,thrust3,binding,binding_share\n");
    for s in samples {
        let mut row: Vec<f64> = vec![s.t, s.s];
        row.extend(s.q.position.iter());
        row.extend(s.q.tilt_torsion.to_degrees());
        row.extend(s.q.alpha_deg());
        for r in &s.robots {
            row.extend(r[0].iter());
        }
        row.extend(s.tensions.iter());
        row.extend(s.thrusts);
        // Every digit: a reader differentiating the positions twice needs them.
        let cols: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        let _ = writeln!(
            out,
            "{},{},{:.4}",
            cols.join(","),
            s.binding.0.name(),
            s.binding.1
        );
    }
    out
}

/// `robotK.csv`: time, position, velocity, acceleration, each at `states`' times, and the
/// yaw (degrees) interpolated from `states` (the robot's dense track with its yaw).
pub(super) fn robot_csv(samples: &[Sample], k: usize, states: &[State]) -> String {
    let mut out = String::from("t,x,y,z,vx,vy,vz,ax,ay,az,yaw_deg\n");
    for s in samples {
        let r = &s.robots[k];
        let cols: Vec<String> = std::iter::once(s.t)
            .chain(r.iter().flat_map(|v| v.iter().copied()))
            .chain(std::iter::once(yaw_at(states, s.t).to_degrees()))
            .map(|v| format!("{v}"))
            .collect();
        let _ = writeln!(out, "{}", cols.join(","));
    }
    out
}

/// The yaw of `states` at `t`, rad (linear between the samples around it).
fn yaw_at(states: &[State], t: f64) -> f64 {
    let i = states.partition_point(|s| s.0 < t);
    match (i.checked_sub(1).and_then(|a| states.get(a)), states.get(i)) {
        (Some(a), Some(b)) if b.0 > a.0 => a.4[0] + (b.4[0] - a.4[0]) * (t - a.0) / (b.0 - a.0),
        (_, Some(b)) => b.4[0],
        (Some(a), None) => a.4[0],
        (None, None) => 0.0,
    }
}

/// `robotK_poly.csv`, in `uav_trajectories`' format.
pub(super) fn poly_csv(pieces: &[Piece]) -> String {
    let mut out = polynomial::csv_header();
    out.push('\n');
    for p in pieces {
        out.push_str(&polynomial::csv_row(p));
        out.push('\n');
    }
    out
}

/// The simulation's line.
pub(super) fn simulated(f: &flycrane_sim::Flight) -> String {
    let slack = if f.slack_s > 0.0 {
        format!("slack for {:.3} s", f.slack_s)
    } else {
        "never slack".to_string()
    };
    format!(
        "simulated ({} ms steps, {:.0}x real time): platform tracking RMS {:.1} mm, \
         max {:.1} mm; lowest tension {:.2} N ({slack}); highest thrust {:.2} N (saturated \
         {:.2} s)",
        flycrane_sim::STEP * 1000.0,
        f.real_time_factor,
        1000.0 * f.tracking.0,
        1000.0 * f.tracking.1,
        f.lowest_tension,
        f.highest_thrust.0,
        f.highest_thrust.1
    )
}

/// `simulation.csv`: the simulated platform point beside the scheduled one, the tensions
/// and the thrusts.
/// `frame`: the frame of the robots' files.
pub(super) fn simulation_csv(f: &flycrane_sim::Flight, frame: &MocapFrame) -> String {
    let mut out = String::from("t,x,y,z,x_ref,y_ref,z_ref,error");
    for i in 1..=6 {
        let _ = write!(out, ",tension{i}");
    }
    out.push_str(",thrust1,thrust2,thrust3\n");
    for s in &f.samples {
        let [sim, reference] = [frame.point(&s.platform[0]), frame.point(&s.platform[1])];
        let mut row: Vec<f64> = vec![s.t];
        row.extend(sim.iter());
        row.extend(reference.iter());
        row.push((sim - reference).norm());
        row.extend(s.tensions);
        row.extend(s.thrusts);
        let cols: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        let _ = writeln!(out, "{}", cols.join(","));
    }
    out
}
