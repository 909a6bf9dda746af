//! The table's own checks: defaults, round trips, ranges, sliders and the paper's values.

use super::*;

#[test]
fn defaults_round_trip_through_the_table() {
    let s = Settings::default();
    for p in PARAMETERS {
        assert_eq!(s.get(p.name), Some(p.default), "{}", p.name);
        assert!(p.check(p.default).is_ok(), "{}", p.name);
    }
    assert_eq!(s.params, Params::default());
}

#[test]
fn every_row_reads_back_what_it_writes_and_touches_nothing_else() {
    for p in PARAMETERS {
        let (lo, hi) = p.slider.unwrap_or_else(|| {
            let lo = p.min.max(1.0).min(p.max / 2.0);
            (lo, (lo + 1.0).min(p.max))
        });
        let v = if p.kind == Kind::Switch {
            0.0
        } else {
            0.5 * (lo + hi)
        };
        let v = if p.kind == Kind::Count { v.round() } else { v };
        let mut s = Settings::default();
        s.set(p.name, v).unwrap();
        assert_eq!(s.get(p.name), Some(v), "{}", p.name);
        for other in PARAMETERS.iter().filter(|o| o.name != p.name) {
            assert_eq!(
                s.get(other.name),
                Some(other.default),
                "{} moved {}",
                p.name,
                other.name
            );
        }
    }
}

#[test]
fn every_slider_lies_within_its_range_and_is_finite() {
    for p in PARAMETERS {
        let Some((lo, hi)) = p.slider else { continue };
        assert!(lo.is_finite() && hi.is_finite() && lo < hi, "{}", p.name);
        assert!(p.check(lo).is_ok() && p.check(hi).is_ok(), "{}", p.name);
        assert!(!p.log_scale || lo > 0.0, "{}: a log slider from 0", p.name);
    }
}

#[test]
fn the_paper_means_one_tree_and_its_temperature_rate() {
    let mut s = Settings::default();
    s.apply_paper();
    assert!(!s.params.bidirectional);
    assert_eq!(
        s.params.temperature_rate,
        crate::planner::trrt::PAPER_TEMPERATURE_RATE
    );
}

#[test]
fn set_checks_ranges_and_names() {
    let mut s = Settings::default();
    assert!(s.set("step", 0.2).is_ok());
    assert_eq!(s.params.step, 0.2);
    let e = s.set("step", 0.0).unwrap_err();
    assert!(e.to_string().contains("within [0.0001, inf)"), "{e}");
    assert!(
        s.set("edge_resolution", 1e-9).is_err(),
        "a resolution that would never finish"
    );
    assert!(s.set("goal_bias", 1.5).is_err());
    assert!(s.set("max_cost", f64::INFINITY).is_ok());
    assert!(s.set("step", f64::INFINITY).is_err());
    assert!(s.set("max_expansions", 2.5).is_err());
    assert!(s.set("bidirectional", 0.0).is_ok());
    assert!(!s.params.bidirectional);
    assert!(s.set("bidirectional", 2.0).is_err());
    assert!(s.set("nope", 1.0).unwrap_err().to_string().contains("step"));
    s.set("max_expansions", 1000.0).unwrap();
    assert_eq!(s.limits().max_expansions, Some(1000));
}

#[test]
fn parse_reads_numbers_infinity_and_switches() {
    let p = |n| parameter(n).unwrap();
    assert_eq!(p("bidirectional").parse("false"), Ok(0.0));
    assert_eq!(p("max_cost").parse(" inf "), Ok(f64::INFINITY));
    assert_eq!(p("step").parse("0.25"), Ok(0.25));
    assert!(matches!(
        p("step").parse("abc"),
        Err(ParameterError::NotNumeric(_))
    ));
    assert!(matches!(
        p("goal_bias").parse("nan"),
        Err(ParameterError::NaN)
    ));
}

#[test]
fn settings_round_trip_through_json_and_refuse_what_is_wrong() {
    let mut s = Settings::default();
    for (k, p) in PARAMETERS.iter().enumerate() {
        let v = match p.kind {
            Kind::Switch => (k % 2) as f64,
            _ if p.infinite && k % 3 == 0 => f64::INFINITY,
            _ => p.slider.map_or(p.default, |(lo, hi)| lo + (hi - lo) / 3.0),
        };
        let v = if p.kind == Kind::Count && v.is_finite() {
            v.round()
        } else {
            v
        };
        s.set(p.name, v).unwrap();
    }
    assert_eq!(Settings::from_json(&s.to_json()), Ok(s));
    let mut bad = s.to_json();
    bad.insert("no_such".into(), serde_json::json!(1));
    assert!(matches!(
        Settings::from_json(&bad),
        Err(ParameterError::Unknown { .. })
    ));
    let mut bad = s.to_json();
    bad.insert("goal_bias".into(), serde_json::json!(7));
    assert!(matches!(
        Settings::from_json(&bad),
        Err(ParameterError::OutOfRange { .. })
    ));
}
