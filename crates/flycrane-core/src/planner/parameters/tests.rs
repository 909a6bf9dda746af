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

/// Two rows a planner of the tests declares of its own.
static OWN_ROWS: [Parameter; 2] = [
    declared(
        "test_join_radius",
        "r_join",
        2.0,
        (0.0, false),
        f64::MAX,
        "m",
        Some((0.1, 10.0)),
        "a test row",
    ),
    Parameter {
        kind: Kind::Count,
        live: true,
        ..declared(
            "test_neighbours",
            "k",
            10.0,
            (1.0, true),
            1000.0,
            "",
            None,
            "a test count",
        )
    },
];

#[test]
fn declared_rows_join_the_table_and_live_in_the_params() {
    declare(&OWN_ROWS).expect("fresh names");
    declare(&OWN_ROWS).expect("the same rows again: skipped");
    let row = lookup("test_join_radius").expect("declared rows are looked up");
    assert_eq!(row.symbol, "r_join");
    assert!(all().iter().any(|p| p.name == "test_neighbours"));
    assert!(known_names().contains("test_neighbours"));

    let mut s = Settings::default();
    assert_eq!(s.params.declared(&OWN_ROWS[0]), 2.0, "not set: the default");
    assert_eq!(s.get("test_join_radius"), Some(2.0));
    s.set("test_join_radius", 3.5).expect("in range");
    s.set("test_neighbours", 12.0).expect("in range");
    assert_eq!(s.params.declared(&OWN_ROWS[0]), 3.5);
    assert_eq!(s.params.declared(&OWN_ROWS[1]), 12.0);
    assert!(matches!(
        s.set("test_neighbours", 2.5),
        Err(ParameterError::OutOfRange { .. })
    ));
    assert!(matches!(
        s.set("test_join_radius", 0.0),
        Err(ParameterError::OutOfRange { .. })
    ));

    let json = s.to_json();
    assert_eq!(json["test_join_radius"], serde_json::json!(3.5));
    assert_eq!(
        Settings::from_json(&json),
        Ok(s),
        "the path JSON round-trips them"
    );

    // Set in another order, the same values compare equal.
    let mut t = Settings::default();
    t.set("test_neighbours", 12.0).expect("in range");
    t.set("test_join_radius", 3.5).expect("in range");
    assert_eq!(s, t);
}

#[test]
fn a_declared_row_is_refused_for_a_taken_name_a_bad_name_or_default() {
    static TAKEN: [Parameter; 1] = [declared(
        "step",
        "δ",
        0.3,
        (0.0, false),
        f64::MAX,
        "m",
        None,
        "another step",
    )];
    assert_eq!(declare(&TAKEN), Err(DeclareError::Taken("step")));
    static NAME: [Parameter; 1] = [declared(
        "Join-Radius",
        "r",
        1.0,
        (0.0, false),
        2.0,
        "",
        None,
        "",
    )];
    assert_eq!(declare(&NAME), Err(DeclareError::Name("Join-Radius")));
    static DEFAULT: [Parameter; 1] = [declared(
        "test_out_of_range",
        "r",
        5.0,
        (0.0, false),
        2.0,
        "",
        None,
        "",
    )];
    assert!(matches!(
        declare(&DEFAULT),
        Err(DeclareError::Default { .. })
    ));
    assert!(parameter("test_out_of_range").is_none(), "nothing added");
}
